//! The probe's shape and the rule that sizes it for a world.

use crate::geometry::ProbeShape;
use crate::oracle::{OracleConfig, touchability};
use crate::world::World;
use serde::{Deserialize, Serialize};

/// The probe: a thin capsule on the end joint.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ProbeConfig {
    /// Probe length (end joint to tip), metres. Absent: sized per world by
    /// [`ProbeConfig::auto_length`] (the shortest that touches all an unbounded probe can).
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
    /// Clearance added to the searched length, metres, so the joint clears the hull.
    pub const AUTO_MARGIN: f64 = 0.02;

    /// The automatic probe length for `world`: the shortest whole-centimetre length (at least
    /// 0.15 m) whose touchable contour is within 1% of what an unbounded probe can touch, plus a
    /// 2 cm clearance. The unbounded reference is `U = max over unknown-contour vertices p of
    /// max(|p - A0|, |p - B0|) + r`: a ray from `p` that escapes leaves through the lid, whose
    /// points are never farther from `p` than its farther end, so no longer probe touches more.
    /// The search bisects on the oracle at 1 mm resolution.
    pub fn auto_length(&self, world: &World) -> f64 {
        let r = self.radius_m;
        let mut upper: f64 = 0.0;
        for &lid in world.lids() {
            let (a, b) = world.lid_points(lid);
            for &p in world.lid_contour(lid).points() {
                upper = upper.max((p - a).norm()).max((p - b).norm());
            }
        }
        let upper = upper + r + 0.01;
        let coarse = OracleConfig {
            spacing_m: 1e-3,
            bisect_tol_m: 1e-5,
            vertex_normals: 5,
        };
        let touch = |l: f64| {
            touchability(
                world,
                ProbeShape {
                    length_m: l,
                    radius_m: r,
                },
                &coarse,
            )
            .touchable_length_m()
        };
        let target = touch(upper) * 0.99;
        let (mut lo, mut hi) = (
            (Self::MIN_AUTO_LENGTH * 100.0) as u32,
            (upper * 100.0).ceil() as u32,
        );
        if touch(lo as f64 / 100.0) >= target {
            hi = lo;
        }
        // Invariant: `hi` reaches the target, `lo` (once raised) does not.
        while hi > lo + 1 {
            let mid = (lo + hi) / 2;
            if touch(mid as f64 / 100.0) >= target {
                hi = mid
            } else {
                lo = mid
            }
        }
        hi as f64 / 100.0 + Self::AUTO_MARGIN
    }

    /// The probe shape used on `world`.
    pub fn shape_for(&self, world: &World) -> ProbeShape {
        ProbeShape {
            length_m: self.length_m.unwrap_or_else(|| self.auto_length(world)),
            radius_m: self.radius_m,
        }
    }

    /// Check the fields; the message names the field and the rule.
    pub fn validate(&self) -> Result<(), String> {
        if !(self.radius_m >= 0.0 && self.radius_m <= 0.01) {
            return Err(format!(
                "field `rig.probe.radius_m`: {} is outside 0 <= radius_m <= 0.01 m",
                self.radius_m
            ));
        }
        if let Some(l) = self.length_m
            && !((0.02..=5.0).contains(&l) && l > 2.0 * self.radius_m)
        {
            return Err(format!(
                "field `rig.probe.length_m`: {l} is outside 0.02 <= length_m <= 5 m (and more than twice radius_m)"
            ));
        }
        Ok(())
    }
}
