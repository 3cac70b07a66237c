//! The arm's geometry and forward kinematics from joint angles.

use crate::geometry::{Vec2, unit};
use serde::{Deserialize, Serialize};

/// Forward kinematics at one configuration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Kinematics {
    /// End-joint position, metres.
    pub joint: Vec2,
    /// Columns of the end joint's Jacobian with respect to the shoulder and elbow angles.
    pub jacobian: [Vec2; 2],
    /// Probe direction (unit).
    pub probe_dir: Vec2,
}

impl Kinematics {
    /// End-joint velocity for joint speeds `qd`.
    pub fn joint_velocity(&self, qd: [f64; 3]) -> Vec2 {
        self.jacobian[0] * qd[0] + self.jacobian[1] * qd[1]
    }
}

/// A planar arm: base, two links and the probe (the last link), all revolute.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ArmGeometry {
    /// Shoulder position, metres.
    pub base: Vec2,
    /// Upper-arm length (shoulder to elbow), metres.
    pub link1_m: f64,
    /// Forearm length (elbow to end joint), metres.
    pub link2_m: f64,
    /// Probe length (end joint to tip), metres.
    pub probe_m: f64,
    /// Probe radius, metres.
    pub probe_radius_m: f64,
}

impl ArmGeometry {
    /// Absolute link angles from joint angles.
    pub fn link_angles(&self, q: [f64; 3]) -> [f64; 3] {
        [q[0], q[0] + q[1], q[0] + q[1] + q[2]]
    }
    /// Elbow position.
    pub fn elbow(&self, q: [f64; 3]) -> Vec2 {
        self.base + unit(q[0]) * self.link1_m
    }
    /// End-joint position.
    pub fn joint(&self, q: [f64; 3]) -> Vec2 {
        let a = self.link_angles(q);
        self.base + unit(a[0]) * self.link1_m + unit(a[1]) * self.link2_m
    }
    /// End-joint velocity.
    pub fn joint_velocity(&self, q: [f64; 3], qd: [f64; 3]) -> Vec2 {
        let j = self.jacobian(q);
        j[0] * qd[0] + j[1] * qd[1]
    }
    /// Columns of the end joint's Jacobian with respect to the shoulder and elbow angles.
    pub fn jacobian(&self, q: [f64; 3]) -> [Vec2; 2] {
        let a = self.link_angles(q);
        let perp = |t: f64| Vec2::new(-t.sin(), t.cos());
        let c2 = perp(a[1]) * self.link2_m;
        [perp(a[0]) * self.link1_m + c2, c2]
    }
    /// End-joint position, Jacobian columns and probe direction in one evaluation (one sine and
    /// cosine per link).
    pub fn kinematics(&self, q: [f64; 3]) -> Kinematics {
        let a = self.link_angles(q);
        let (s0, c0) = a[0].sin_cos();
        let (s1, c1) = a[1].sin_cos();
        let (s2, c2) = a[2].sin_cos();
        let j2 = Vec2::new(-s1, c1) * self.link2_m;
        let j1 = Vec2::new(-s0, c0) * self.link1_m + j2;
        Kinematics {
            joint: self.base + Vec2::new(c0, s0) * self.link1_m + Vec2::new(c1, s1) * self.link2_m,
            jacobian: [j1, j2],
            probe_dir: Vec2::new(c2, s2),
        }
    }

    /// Probe direction (unit).
    pub fn probe_dir(&self, q: [f64; 3]) -> Vec2 {
        unit(self.link_angles(q)[2])
    }
    /// Joint angles that put the end joint at `p` with the probe at absolute `angle`, choosing the
    /// elbow that stands higher (away from the world below). `None` if out of reach.
    pub fn inverse_elbow_up(&self, p: Vec2, angle: f64) -> Option<[f64; 3]> {
        let q = [1.0, -1.0]
            .into_iter()
            .filter_map(|s| self.inverse(p, s))
            .max_by(|a, b| {
                self.elbow([a[0], a[1], 0.0])
                    .y
                    .total_cmp(&self.elbow([b[0], b[1], 0.0]).y)
            })?;
        Some([q[0], q[1], crate::geometry::wrap_pi(angle - q[0] - q[1])])
    }

    /// Joint angles (shoulder, elbow) that put the end joint at `p`, elbow on the side `elbow_sign`
    /// (+1: elbow counter-clockwise of the base→joint line). `None` if out of reach.
    pub fn inverse(&self, p: Vec2, elbow_sign: f64) -> Option<[f64; 2]> {
        let d = p - self.base;
        let r2 = d.norm_squared();
        let (l1, l2) = (self.link1_m, self.link2_m);
        let c = (r2 - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
        if !(-1.0..=1.0).contains(&c) {
            return None;
        }
        let q2 = -elbow_sign * c.acos();
        let q1 = d.y.atan2(d.x) - (l2 * q2.sin()).atan2(l1 + l2 * q2.cos());
        Some([q1, q2])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::v2;

    #[test]
    fn inverse_then_forward_is_identity() {
        let arm = ArmGeometry {
            base: v2(0.0, 1.0),
            link1_m: 0.5,
            link2_m: 0.4,
            probe_m: 0.2,
            probe_radius_m: 0.001,
        };
        for sign in [1.0, -1.0] {
            let p = v2(0.3, 0.4);
            let q = arm.inverse(p, sign).unwrap();
            let back = arm.joint([q[0], q[1], 0.3]);
            assert!((back - p).norm() < 1e-12);
            let k = arm.kinematics([q[0], q[1], 0.3]);
            assert!((k.joint - back).norm() < 1e-12);
            assert!((k.probe_dir - arm.probe_dir([q[0], q[1], 0.3])).norm() < 1e-12);
            assert_eq!(k.jacobian, arm.jacobian([q[0], q[1], 0.3]));
        }
        assert!(arm.inverse(v2(5.0, 0.0), 1.0).is_none());
    }
}
