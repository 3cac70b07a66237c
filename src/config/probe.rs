//! The probe's shape and the rule that sizes it for a world.

use crate::geometry::ProbeShape;
use crate::world::World;
use serde::{Deserialize, Serialize};

/// The probe: a thin capsule on the end joint.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ProbeConfig {
    /// Probe length (end joint to tip), metres. Absent: sized per world by
    /// [`ProbeConfig::auto_length`].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub length_m: Option<f64>,
    /// Capsule radius, metres.
    pub radius_m: f64,
}

impl Default for ProbeConfig {
    /// ```
    /// let p = pullsense::config::ProbeConfig::default();
    /// assert_eq!((p.length_m, p.radius_m), (None, 0.001));
    /// ```
    fn default() -> Self {
        ProbeConfig {
            length_m: None,
            radius_m: 0.001,
        }
    }
}

impl ProbeConfig {
    /// Shortest automatic probe, metres.
    pub const MIN_AUTO_LENGTH: f64 = 0.15;

    /// The automatic probe length for `world`: `1.3 × D + 0.03 m`, rounded up to the centimetre
    /// and at least 0.15 m, where `D` is the largest distance from an unknown-contour vertex to its
    /// lid chord. The margin lets the tip reach the deepest point with the end joint still in `F`
    /// when the probe leans up to ~40° from the chord's normal.
    pub fn auto_length(world: &World) -> f64 {
        let l = 1.3 * world.max_lid_depth() + 0.03;
        ((l * 100.0).ceil() / 100.0).max(Self::MIN_AUTO_LENGTH)
    }

    /// The probe shape used on `world`.
    pub fn shape_for(&self, world: &World) -> ProbeShape {
        ProbeShape {
            length_m: self.length_m.unwrap_or_else(|| Self::auto_length(world)),
            radius_m: self.radius_m,
        }
    }

    /// Check the fields; the message names the field and the rule.
    pub fn validate(&self) -> Result<(), String> {
        if !(self.radius_m >= 0.0 && self.radius_m <= 0.01) {
            return Err(format!(
                "field `probe.radius_m`: {} is outside 0 <= radius_m <= 0.01 m",
                self.radius_m
            ));
        }
        if let Some(l) = self.length_m {
            if !(l.is_finite() && l >= 0.02 && l <= 5.0 && l > 2.0 * self.radius_m) {
                return Err(format!(
                    "field `probe.length_m`: {l} is outside 0.02 <= length_m <= 5 m (and more than twice radius_m)"
                ));
            }
        }
        Ok(())
    }
}
