//! `reinsert`: inside a pass, insert on when the first touch did not hold (the tip grazed an edge
//! and slipped off it, and the face behind is still to be found).

use super::Info;
use crate::probe::{Insertion, MotionEnd, MotionOutcome, Probe};
use serde::{Deserialize, Serialize};

/// The registry's entry.
pub(super) const INFO: Info = Info {
    what: "a pass whose first touch did not hold inserts on, up to `rules.reinsert.tries` (2) \
           times.",
    why: "a tip that grazes an edge slips off it; inserting on finds the face behind.",
    location: "`planner/rules/reinsert.rs`; called from `explore/entry.rs` `Run::pass`.",
};

/// `[planner.rules.reinsert]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Params {
    /// Further insertions of a pass whose first touch did not last.
    pub tries: usize,
}

impl Default for Params {
    fn default() -> Self {
        Params { tries: 2 }
    }
}

/// After a pass's insertion `first` ended on a touch that did not last, insert on slowly (at most
/// `reach` each time) up to `p.tries` times while that keeps happening. The last insertion, and
/// whether any was made.
pub fn reinsert(
    probe: &mut dyn Probe,
    first: MotionOutcome,
    reach: f64,
    p: &Params,
) -> (MotionOutcome, bool) {
    let mut ins = first;
    let mut reinserted = false;
    for _ in 0..p.tries {
        if ins.end != MotionEnd::Contact || probe.sensors().in_contact() {
            break;
        }
        ins = probe.insert(Insertion::slow(reach));
        reinserted = true;
    }
    (ins, reinserted)
}
