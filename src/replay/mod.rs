//! Recording a run for its replay page: a probe wrapper ([`Recorder`]) the planner drives
//! without knowing, the physics rig's step observer ([`watch_rig`]), the [`Tape`] they write,
//! and the [`Timeline`] of when the planner learned what it found.

mod recorder;
mod tape;
mod timeline;
mod watch;

pub use recorder::Recorder;
pub use tape::{ContactMark, Event, EventKind, Frame, RecordConfig, Span, Tape};
pub use timeline::{Timed, Timeline, timeline};
pub use watch::watch_rig;

use crate::probe::ArmGeometry;

/// A finished recording: the tape and what is needed to draw it.
#[derive(Debug, Clone)]
pub struct Recording {
    /// The arm that was driven.
    pub arm: ArmGeometry,
    /// What was recorded.
    pub tape: Tape,
    /// Slip speed below which a contact sticks, m/s (the friction hook's threshold).
    pub slip_threshold_mps: f64,
}
