//! `above-chord`: straight in above points of the area's own chord, for a chord lying along the
//! lid's line that no slanted line crosses steeply enough.

use super::passes::LineContext;
use super::{Info, Invalid, fractions};
use crate::geometry::Vec2;
use serde::{Deserialize, Serialize};

/// The registry's entry.
pub(super) const INFO: Info = Info {
    what: "straight in above points 0.25, 0.5, 0.75 of `AB` (`rules.above-chord.at`).",
    why: "a chord lying along the lid's line (contour next to a lid end) leaves no other line \
          steep enough to cross it.",
    location: "`planner/rules/above_chord.rs`.",
};

/// `[planner.rules.above-chord]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Params {
    /// Fractions of `AB` (from `A`) above which the straight-in lines start, each in 0..=1.
    pub at: Vec<f64>,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            at: vec![0.25, 0.5, 0.75],
        }
    }
}

impl Params {
    pub(super) fn validate(&self) -> Result<(), Invalid> {
        fractions("at", &self.at)
    }
}

/// The lines: `(point on the lid, aim)`.
pub(super) fn lines(ctx: &LineContext, p: &Params) -> Vec<(Vec2, Vec2)> {
    let down = ctx.down();
    p.at.iter()
        .map(|&g| {
            let above = ctx.lid.closest_point(ctx.on_ab(g));
            (above, above + down)
        })
        .collect()
}
