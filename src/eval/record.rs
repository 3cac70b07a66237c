//! The run record: one line of `--json` output and of batch files (field names are a promise).

use super::Metrics;
use serde::{Deserialize, Serialize};

/// One run, as written by `pullsense run --json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunRecord {
    /// World name.
    pub world: String,
    /// `ideal` or `physics`.
    pub backend: String,
    /// `pulling`.
    pub strategy: String,
    /// Seed (sensor noise).
    pub seed: u64,
    /// Static friction.
    pub mu_s: f64,
    /// Kinetic friction.
    pub mu_k: f64,
    /// Reference torque, N·m.
    pub tau0: f64,
    /// Probe length, metres.
    pub probe_length_m: f64,
    /// Probe radius, metres (0 on the ideal backend).
    pub probe_radius_m: f64,
    /// `complete`, `incomplete`, `diverged` or `error`.
    pub status: String,
    /// The error, when `status` is `error`.
    pub error: Option<String>,
    /// The scores against the oracle (`contour_length_m` … `shape_error_mean_m`, flattened).
    #[serde(flatten)]
    pub metrics: Metrics,
    /// Tip slide while pushing, metres.
    pub pushing_slide_m: f64,
    /// Jam episodes.
    pub jam_events: u64,
    /// Stick-slip cycles.
    pub stick_slip_events: u64,
    /// Deepest penetration, metres.
    pub max_penetration_m: f64,
    /// Insertions.
    pub insertions: u64,
    /// Swings.
    pub swings: u64,
    /// Tracing motions.
    pub traces: u64,
    /// Infinite-loop escapes.
    pub escapes: u64,
    /// Areas registered.
    pub areas_registered: u64,
    /// Simulated time, seconds.
    pub sim_time_s: f64,
    /// Steps (physics steps, or geometric steps on the ideal backend).
    pub steps: u64,
    /// Wall time, seconds.
    pub wall_time_s: f64,
}
