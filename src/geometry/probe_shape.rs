//! The probe as a shape: a straight capsule of a length and a radius.

use serde::{Deserialize, Serialize};

/// A straight probe: a capsule from the end joint to the tip.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ProbeShape {
    /// Distance from the end joint to the extreme point of the tip, metres.
    pub length_m: f64,
    /// Capsule radius, metres (0 is the paper's zero-thickness probe).
    pub radius_m: f64,
}
