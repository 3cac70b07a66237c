//! The run record: one line of `--json` output and of batch files (field names are a promise).

use super::Metrics;
use crate::config::SuccessCriteria;
use serde::{Deserialize, Serialize};

/// One run, as written by `pullsense run --json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunRecord {
    /// World name.
    pub world: String,
    /// `ideal` or `physics`.
    pub backend: String,
    /// `pulling` or `naive`.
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
    /// Tip slide while pushing along the surface (outside insertions), metres.
    pub pushing_slide_m: f64,
    /// Tip slide while pushing during insertions (the approach and its preload), metres.
    pub approach_slide_m: f64,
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

impl RunRecord {
    /// Whether this run meets `c` (every criterion).
    pub fn succeeded(&self, c: &SuccessCriteria) -> bool {
        let m = &self.metrics;
        let touchable = m.touchable_length_m.max(f64::MIN_POSITIVE);
        (!c.require_complete || self.status == "complete")
            && matches!(self.status.as_str(), "complete" | "incomplete")
            && m.coverage >= c.min_coverage
            && m.shape_error_max_m <= c.max_shape_error_m
            && m.false_w3_m / touchable <= c.max_false_w3_frac
            && self.pushing_slide_m <= c.max_pushing_slide_m
    }
}
