//! The probe's shape and the rule that sizes it from the task's known input (the lids).

use crate::geometry::ProbeShape;
use crate::world::World;
use serde::{Deserialize, Serialize};

/// The probe: a thin capsule on the end joint.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ProbeConfig {
    /// Probe length (end joint to tip), metres. Absent: sized per world from its lids by
    /// [`ProbeConfig::length_for`].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub length_m: Option<f64>,
    /// Capsule radius, metres.
    pub radius_m: f64,
    /// The sized length is this fraction of the widest lid (before rounding up to whole cm).
    pub lid_width_frac: f64,
    /// The sized length is at least this, metres (before the clearance).
    pub min_length_m: f64,
    /// Added to the sized length, metres, so the end joint clears the lid.
    pub clearance_m: f64,
}

impl Default for ProbeConfig {
    /// ```
    /// let p = pullsense::sim::ProbeConfig::default();
    /// assert_eq!((p.length_m, p.radius_m), (None, 0.001));
    /// assert_eq!((p.lid_width_frac, p.min_length_m, p.clearance_m), (0.5, 0.15, 0.02));
    /// ```
    fn default() -> Self {
        ProbeConfig {
            length_m: None,
            radius_m: 0.001,
            lid_width_frac: 0.5,
            min_length_m: 0.15,
            clearance_m: 0.02,
        }
    }
}

impl ProbeConfig {
    /// The probe length for a task whose widest lid is `widest_lid_m` wide: `lid_width_frac` of
    /// it rounded up to whole centimetres, at least `min_length_m`, plus `clearance_m`. Only the
    /// lids are used (the task's known input), never the hidden contour: a user can size the
    /// probe for a world of their own the same way.
    ///
    /// ```
    /// let p = pullsense::sim::ProbeConfig::default();
    /// assert!((p.length_for_lid(0.2) - 0.17).abs() < 1e-12);   // at least 0.15 m, + 2 cm
    /// assert!((p.length_for_lid(0.7) - 0.37).abs() < 1e-12);   // 0.35 m, + 2 cm
    /// assert!((p.length_for_lid(0.483) - 0.27).abs() < 1e-12); // 0.2415 -> 0.25 m, + 2 cm
    /// ```
    pub fn length_for_lid(&self, widest_lid_m: f64) -> f64 {
        let cm = (self.lid_width_frac * widest_lid_m * 100.0 - 1e-9).ceil() / 100.0;
        cm.max(self.min_length_m) + self.clearance_m
    }

    /// The probe length on `world`: `length_m`, or [`ProbeConfig::length_for_lid`] of its
    /// widest lid.
    pub fn length_for(&self, world: &World) -> f64 {
        self.length_m.unwrap_or_else(|| {
            let widest = world
                .lids()
                .iter()
                .map(|&l| {
                    let (a, b) = world.lid_points(l);
                    (b - a).norm()
                })
                .fold(0.0, f64::max);
            self.length_for_lid(widest)
        })
    }

    /// The probe shape used on `world`.
    pub fn shape_for(&self, world: &World) -> ProbeShape {
        ProbeShape {
            length_m: self.length_for(world),
            radius_m: self.radius_m,
        }
    }

    /// Check the fields; the message names the field and the rule.
    pub fn validate(&self) -> Result<(), String> {
        if !(self.radius_m >= 0.0 && self.radius_m <= 0.01) {
            return Err(format!(
                "field `rig.probe.radius_m`: {} is outside 0 <= radius_m <= 0.01 m [rule: range]",
                self.radius_m
            ));
        }
        if let Some(l) = self.length_m
            && !((0.02..=5.0).contains(&l) && l > 2.0 * self.radius_m)
        {
            return Err(format!(
                "field `rig.probe.length_m`: {l} is outside 0.02 <= length_m <= 5 m (and more than twice radius_m) [rule: range]"
            ));
        }
        if !(self.lid_width_frac > 0.0 && self.lid_width_frac <= 5.0) {
            return Err(format!(
                "field `rig.probe.lid_width_frac`: {} is outside 0 < lid_width_frac <= 5 [rule: range]",
                self.lid_width_frac
            ));
        }
        if !((0.02..=5.0).contains(&self.min_length_m) && self.min_length_m > 2.0 * self.radius_m) {
            return Err(format!(
                "field `rig.probe.min_length_m`: {} is outside 0.02 <= min_length_m <= 5 m (and more than twice radius_m) [rule: range]",
                self.min_length_m
            ));
        }
        if !(0.0..=1.0).contains(&self.clearance_m) {
            return Err(format!(
                "field `rig.probe.clearance_m`: {} is outside 0 <= clearance_m <= 1 m [rule: range]",
                self.clearance_m
            ));
        }
        Ok(())
    }
}
