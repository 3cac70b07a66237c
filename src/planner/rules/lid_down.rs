//! `lid-down`: straight in along the lid's inward normal, for a lid's own area whose quarter and
//! middle aims lie on the lid itself.

use super::passes::LineContext;
use super::{Info, Invalid, fractions};
use crate::geometry::Vec2;
use serde::{Deserialize, Serialize};

/// The registry's entry.
pub(super) const INFO: Info = Info {
    what: "straight in along the lid's inward normal from lid points 0.35, 0.65 \
           (`rules.lid-down.starts`).",
    why: "in a lid's own area whose middle pass failed, the quarter and middle aims lie on the lid \
          itself.",
    location: "`planner/rules/lid_down.rs`.",
};

/// `[planner.rules.lid-down]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Params {
    /// Fractions of the lid (from `A0`) the straight-in lines start from, each in 0..=1.
    pub starts: Vec<f64>,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            starts: vec![0.35, 0.65],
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
    let down = ctx.down();
    p.starts
        .iter()
        .map(|&f| (ctx.lid.at(f), ctx.lid.at(f) + down))
        .collect()
}
