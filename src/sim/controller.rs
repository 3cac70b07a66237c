//! The torque-controlled joint layer: motion goals in, saturated joint torques out.

use super::Gains;
use crate::geometry::{Vec2, wrap_pi};
use crate::probe::ArmGeometry;

/// What the end joint does.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum EndGoal {
    /// Hold the probe at an absolute angle, radians.
    Angle(f64),
    /// Apply a constant torque, N·m (counter-clockwise positive): the tracing law.
    Torque(f64),
}

/// One control command: an end-joint set point (position and velocity) and the end-joint goal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Command {
    /// End-joint set point, metres.
    pub target: Vec2,
    /// Set-point velocity (feed-forward of the damping term), m/s.
    pub target_vel: Vec2,
    /// What the end joint does.
    pub end: EndGoal,
}

/// Joint torques from a command: Jacobian-transpose impedance control of the end joint's
/// position (`tau_12 = Jᵀ (kp (x_d − x) + kd (v_d − v))`) and either a PD on the probe's absolute
/// angle or a constant torque at the end joint, each saturated at its limit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Controller {
    /// Cartesian gains.
    pub gains: Gains,
    /// End-joint angle stiffness, N·m/rad.
    pub angle_kp: f64,
    /// End-joint angle damping, N·m·s/rad.
    pub angle_kd: f64,
    /// Torque limits, N·m.
    pub limits: [f64; 3],
}

impl Controller {
    /// The saturated joint torques for `cmd` given joint angles `q`, speeds `qd` and the probe's
    /// absolute angle and angular speed.
    pub fn torques(
        &self,
        arm: &ArmGeometry,
        cmd: &Command,
        q: [f64; 3],
        qd: [f64; 3],
        probe_angle: f64,
        probe_w: f64,
    ) -> [f64; 3] {
        let x = arm.joint(q);
        let xd = arm.joint_velocity(q, qd);
        let f = (cmd.target - x) * self.gains.kp_n_per_m
            + (cmd.target_vel - xd) * self.gains.kd_ns_per_m;
        let j = arm.jacobian(q);
        let mut tau = [j[0].dot(&f), j[1].dot(&f), 0.0];
        tau[2] = match cmd.end {
            EndGoal::Angle(a) => self.angle_kp * wrap_pi(a - probe_angle) - self.angle_kd * probe_w,
            EndGoal::Torque(t) => t,
        };
        for (t, lim) in tau.iter_mut().zip(self.limits) {
            *t = t.clamp(-lim, lim);
        }
        tau
    }
}
