//! `tilted-retry`: inside tracing, a first trace whose tip lifted off at once comes back with the
//! probe tilted along the pulling direction (the search can end with the probe near the
//! surface's normal, where no pulling direction keeps the tip down).

use super::super::exploration::Case;
use super::Info;
use super::hooks::{Direction, Line, Retry, Touch, TraceEnd};

/// The registry's entry.
pub(super) const INFO: Info = Info {
    what: "a first trace whose tip lifted off at once (Case 2-3, nothing traced) comes back with \
           the probe tilted along the pulling direction and traces again.",
    why: "the search can end with the probe near the surface's normal, where no pulling direction \
          keeps the tip down.",
    location: "`planner/rules/tilted_retry.rs`; flown by `explore/trace.rs` `Run::trace_leg`.",
};

/// The retry for `end`, if the rule applies: back to the start with the probe along the
/// trace's own direction reversed (the tip trailing), then pull again towards the same end.
pub fn tilted_retry(end: &TraceEnd) -> Option<Retry> {
    if !(end.case == Case::LeftFree && end.first && end.lifted_at_once) {
        return None;
    }
    let t = -end.choice.v;
    Some(Retry {
        from: end.start,
        t,
        line: Line::Turned,
        touch: Touch::MustHold,
        direction: Direction::Pull { t, dest: end.dest },
    })
}
