//! `fan`: lines from across the lid through points all along `AB`, for a pocket behind a corner
//! that only a narrow band of lines reaches.

use super::passes::LineContext;
use super::{Info, Invalid, fractions};
use crate::geometry::Vec2;
use serde::{Deserialize, Serialize};

/// The registry's entry.
pub(super) const INFO: Info = Info {
    what: "3 × 3 lines from lid points 0.1, 0.5, 0.9 through points 0.15, 0.5, 0.85 of `AB` \
           (`rules.fan.lid`, `rules.fan.chord`).",
    why: "a pocket behind a corner is often reachable only on a narrow band of lines.",
    location: "`planner/rules/fan.rs`.",
};

/// `[planner.rules.fan]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Params {
    /// Fractions of the lid (from `A0`) the lines start from, each in 0..=1.
    pub lid: Vec<f64>,
    /// Fractions of `AB` (from `A`) the lines aim at, each in 0..=1.
    pub chord: Vec<f64>,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            lid: vec![0.1, 0.5, 0.9],
            chord: vec![0.15, 0.5, 0.85],
        }
    }
}

impl Params {
    pub(super) fn validate(&self) -> Result<(), Invalid> {
        fractions("lid", &self.lid)?;
        fractions("chord", &self.chord)
    }
}

/// The lines: every lid point times every chord point, `(point on the lid, aim)`.
pub(super) fn lines(ctx: &LineContext, p: &Params) -> Vec<(Vec2, Vec2)> {
    p.lid
        .iter()
        .flat_map(|&f| p.chord.iter().map(move |&g| (ctx.lid.at(f), ctx.on_ab(g))))
        .collect()
}
