//! `end-traces`: before a `W3` verdict, trace from each end's posture towards the other end, so a
//! wall no pass line holds is followed from where the contour is known.

use super::super::area::{Area, Destination};
use super::hooks::{Direction, Line, Motions, Rescue, Retry, Touch, free_side_turn};
use super::{Info, Invalid};
use crate::geometry::turned;
use serde::{Deserialize, Serialize};

/// The registry's entry.
pub(super) const INFO: Info = Info {
    what: "before a `W3` verdict, trace from each end's posture towards the other end: on its own \
           line, then turned 0.05 and 0.1 rad to the free side (`rules.end-traces.turns_rad`).",
    why: "a wall no pass line reaches, or meets only at grazing angles, can still be followed from \
          where the contour is known; the pulling torque holds what an insertion cannot.",
    location: "`planner/rules/end_traces.rs`.",
};

/// `[planner.rules.end-traces]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Params {
    /// Turns of an end's posture line about its contact, to the free side, radians, in the
    /// order tried (0 is the posture's own line).
    pub turns_rad: Vec<f64>,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            turns_rad: vec![0.0, 0.05, 0.1],
        }
    }
}

impl Params {
    pub(super) fn validate(&self) -> Result<(), Invalid> {
        match self
            .turns_rad
            .iter()
            .find(|v| !(v.is_finite() && **v >= 0.0))
        {
            Some(v) => Err(super::config::invalid(
                "turns_rad",
                v,
                "holds a turn that is not a finite number >= 0",
            )),
            None => Ok(()),
        }
    }
}

/// For each end a posture found, the first of its lines (the posture's own, then turned) that
/// puts the tip back on the end is traced from towards the other end; `Done` when a trace gained
/// anything, else `Nothing` (a budget that runs out ends the tries).
pub fn end_traces<M: Motions>(m: &mut M, area: &Area, probe_m: f64, p: &Params) -> Rescue {
    for (posture, dest) in [
        (area.posture_a, Destination::B),
        (area.posture_b, Destination::A),
    ] {
        let Some(from) = posture else { continue };
        let t0 = (from.contact - from.joint).normalize();
        // The posture's own line first, then that line turned about the contact so the joint
        // moves to the free side (a line that grazed a corner on its way in clears it).
        let side = free_side_turn(area, from, probe_m);
        for &turn in &p.turns_rad {
            if m.budget().is_some() {
                return Rescue::Nothing;
            }
            let t = turned(t0, side * turn);
            let retry = Retry {
                from,
                t,
                line: if turn == 0.0 { Line::Own } else { Line::Turned },
                touch: Touch::MayGraze,
                direction: Direction::Pull { t, dest },
            };
            match m.trace_from_end(area, retry) {
                None => continue,
                Some(true) => return Rescue::Done,
                Some(false) => break,
            }
        }
    }
    Rescue::Nothing
}
