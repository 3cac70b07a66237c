//! Evaluation: run the planner on a world through a backend and score what it detected against
//! the oracle. The only layer that sees both the planner's output and the ground truth.

mod episode;
mod metrics;
mod record;
mod run;
mod sensed;
mod strategy;

pub use crate::planner::{PrimitiveTime, Reason};
pub use episode::Episode;
pub use metrics::{Metrics, score};
pub use record::{
    RECORD_DIGITS, RunRecord, RunStatus, round_json_floats, round_to_record, with_record_digits,
};
pub use run::{Backend, RunOutput, RunSettings, run_world, run_world_recorded};
pub use sensed::SensedCoverage;
pub use strategy::{Strategy, register, registered};
