//! `lid-to-middle`: lines from points spread along the lid towards `AB`'s middle, to clear a corner
//! that blocks Theorem 1's line.

use super::passes::LineContext;
use super::{Info, Invalid, fractions};
use crate::geometry::Vec2;
use serde::{Deserialize, Serialize};

/// The registry's entry.
pub(super) const INFO: Info = Info {
    what: "from lid points 0.2, 0.5, 0.8 towards `AB`'s middle (`rules.lid-to-middle.starts`).",
    why: "a line from another side clears a corner that blocks Theorem 1's line.",
    location: "`planner/rules/lid_to_middle.rs`.",
};

/// `[planner.rules.lid-to-middle]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Params {
    /// Fractions of the lid (from `A0`) the lines start from, each in 0..=1.
    pub starts: Vec<f64>,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            starts: vec![0.2, 0.5, 0.8],
        }
    }
}

impl Params {
    pub(super) fn validate(&self) -> Result<(), Invalid> {
        fractions("starts", &self.starts)
    }
}

/// The lines: `(point on the lid, aim)`.
pub(super) fn lines(ctx: &LineContext, p: &Params) -> Vec<(Vec2, Vec2)> {
    p.starts
        .iter()
        .map(|&f| (ctx.lid.at(f), ctx.mid()))
        .collect()
}
