//! `quarter-aims`: from Theorem 1's lid point towards points off the middle of `AB`, for an area
//! whose middle line finds only an end again.

use super::passes::LineContext;
use super::{Info, Invalid, fractions};
use crate::geometry::Vec2;
use serde::{Deserialize, Serialize};

/// The registry's entry.
pub(super) const INFO: Info = Info {
    what: "from Theorem 1's lid point towards points 0.25 and 0.75 of `AB` \
           (`rules.quarter-aims.aims`).",
    why: "a pass aimed at the middle can find only an end again (a convex corner near the middle).",
    location: "`planner/rules/quarter_aims.rs`.",
};

/// `[planner.rules.quarter-aims]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Params {
    /// Fractions of `AB` (from `A`) aimed at, each in 0..=1.
    pub aims: Vec<f64>,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            aims: vec![0.25, 0.75],
        }
    }
}

impl Params {
    pub(super) fn validate(&self) -> Result<(), Invalid> {
        fractions("aims", &self.aims)
    }
}

/// The lines: `(point on the lid, aim)`.
pub(super) fn lines(ctx: &LineContext, p: &Params) -> Vec<(Vec2, Vec2)> {
    let from = ctx.entry.pass().on_lid;
    p.aims.iter().map(|&f| (from, ctx.on_ab(f))).collect()
}
