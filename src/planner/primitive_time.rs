//! Where a run's simulated time goes: seconds spent in each kind of primitive.

use serde::{Deserialize, Serialize};

/// Simulated seconds spent in each kind of primitive motion (the bench measures them for every
/// strategy through a `CountingProbe`).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct PrimitiveTime {
    /// Insertions along the probe axis (approach and preload).
    pub insert_s: f64,
    /// Swings about the end joint until contact.
    pub swing_s: f64,
    /// Turns by a given angle.
    pub rotate_s: f64,
    /// Rotation-freedom probes.
    pub probe_s: f64,
    /// Tracing motions.
    pub trace_s: f64,
    /// Free moves (retract, travel, turn).
    pub free_s: f64,
}

impl PrimitiveTime {
    /// The sum over the kinds, seconds.
    pub fn total_s(&self) -> f64 {
        self.parts().iter().map(|(_, s)| s).sum()
    }

    /// `(name, seconds)` for each kind, in a fixed order.
    pub fn parts(&self) -> [(&'static str, f64); 6] {
        [
            ("insert", self.insert_s),
            ("swing", self.swing_s),
            ("rotate", self.rotate_s),
            ("probe", self.probe_s),
            ("trace", self.trace_s),
            ("free", self.free_s),
        ]
    }

    /// Add `other` kind by kind.
    pub fn add(&mut self, other: &PrimitiveTime) {
        self.insert_s += other.insert_s;
        self.swing_s += other.swing_s;
        self.rotate_s += other.rotate_s;
        self.probe_s += other.probe_s;
        self.trace_s += other.trace_s;
        self.free_s += other.free_s;
    }
}
