//! `wall-hug`: inside tracing, a first pulling trace whose probe met a lid end at once (it lay
//! along a wall running down from there) comes back and pulls nearly along the probe.

use super::super::exploration::Case;
use super::hooks::{Direction, Line, Retry, Touch, TraceEnd};
use super::{Info, Invalid};
use serde::{Deserialize, Serialize};

/// The registry's entry.
pub(super) const INFO: Info = Info {
    what: "a first pulling trace that met a lid end at once (Case 2-2, nothing traced) comes back \
           to the point as the probe stood and pulls with the same torque and destination, the \
           joint `rules.wall-hug.hug_rad` (0.1 rad) off the probe's line away from the pressed \
           side.",
    why: "for a probe lying along a wall that runs down from a lid end, Theorem 4's direction \
          (`lean_rad` off the probe) drives the joint towards the wall and the side meets the \
          corner above; hugging draws the tip up the wall while the probe leans slowly off it.",
    location: "`planner/rules/wall_hug.rs`; `tracing::hugging`; flown by `explore/trace.rs` \
               `Run::trace_leg`.",
};

/// `[planner.rules.wall-hug]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Params {
    /// The joint's direction off the probe's line, away from the pressed side, radians
    /// (0 < hug < `lean_rad`).
    pub hug_rad: f64,
}

impl Default for Params {
    fn default() -> Self {
        Params { hug_rad: 0.1 }
    }
}

impl Params {
    pub(super) fn validate(&self, lean_rad: f64) -> Result<(), Invalid> {
        if self.hug_rad > 0.0 && self.hug_rad < lean_rad {
            Ok(())
        } else {
            Err(super::config::invalid(
                "hug_rad",
                &self.hug_rad,
                "is outside 0 < hug_rad < lean_rad",
            ))
        }
    }
}

/// The retry for `end`, if the rule applies: back to the point along the probe's line as it
/// stood, then pull with the same torque and destination, hugging the wall.
pub fn wall_hug(end: &TraceEnd, p: &Params) -> Option<Retry> {
    let applies = end.case == Case::JumpOutside
        && end.first
        && end.lifted_at_once
        && end.jump_at_lid_end
        && end.pulling;
    applies.then(|| Retry {
        from: end.start,
        t: (end.start.contact - end.start.joint).normalize(),
        line: Line::Own,
        touch: Touch::MustHold,
        direction: Direction::Hug {
            choice: end.choice,
            hug_rad: p.hug_rad,
        },
    })
}
