//! Free moves on the rig (`Probe::move_free`, `move_through` and `cruise`): retract, drive
//! the set point straight to the goal, and end at rest there or as the joint passes it.

use super::Rig;
use super::controller::{Command, EndGoal};
use crate::geometry::{Vec2, wrap_pi};
use crate::probe::{MotionEnd, MotionOutcome, WAYPOINT_M, WAYPOINT_RAD};

/// Travel within which a free move that starts touching must come off the contact, metres.
const LEAVE_M: f64 = 0.003;

/// How a free move ends once its set point has arrived.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Arrival {
    /// The arm comes to rest at the goal (within 0.5 mm and 2 mrad, slower than 5 mm/s): what a
    /// sensing motion starts from.
    Rest,
    /// The end joint passes the goal (within [`WAYPOINT_M`] and [`WAYPOINT_RAD`]), still moving:
    /// a waypoint another free move continues from.
    Pass,
    /// As `Pass`, flown at `cruise_speed_mps`: a waypoint of a way that keeps the whole probe
    /// above the lid's line.
    Cruise,
}

impl Rig {
    /// `Probe::move_free`, `Probe::move_through` and `Probe::cruise`: retract, then drive
    /// the set point straight to `joint` and `angle_rad` at the free speed (the cruise speed for
    /// a cruise), then wait for `arrival`.
    pub(super) fn free_motion(
        &mut self,
        retract_m: f64,
        joint: Vec2,
        angle_rad: f64,
        arrival: Arrival,
    ) -> MotionOutcome {
        let s0 = Rig::sensors(self).clone();
        let speed = self.config().free_speed_mps;
        let a0 = s0.probe_angle();
        if retract_m > 0.0 {
            self.linear(
                -s0.probe_dir,
                speed,
                retract_m,
                EndGoal::Angle(a0),
                |_, _| None,
            );
        }
        let p1 = Rig::sensors(self).joint_pos;
        let a1 = Rig::sensors(self).probe_angle();
        let da = wrap_pi(angle_rad - a1);
        let dist = (joint - p1).norm();
        let probe_m = Rig::arm(self).probe_m;
        let move_speed = match arrival {
            Arrival::Cruise => self.config().cruise_speed_mps,
            Arrival::Rest | Arrival::Pass => speed,
        };
        let duration = self.config().move_s(dist, da, probe_m, move_speed);
        let n = self.steps_for(duration);
        let dir = if dist > 0.0 {
            (joint - p1) / dist
        } else {
            Vec2::zeros()
        };
        let mut end = MotionEnd::Limit;
        // A move that starts touching may move off the contact: it counts only once the probe
        // has been free, or if it still touches after LEAVE_M of travel.
        let mut leaving = Rig::sensors(self).in_contact();
        let mut phantoms = 0;
        for i in 1..=n {
            let f = i as f64 / n as f64;
            let vel = if i < n {
                dir * (dist / duration)
            } else {
                Vec2::zeros()
            };
            let target = p1 + (joint - p1) * f;
            let end_goal = EndGoal::Angle(a1 + da * f);
            self.step(Command {
                target,
                target_vel: vel,
                end: end_goal,
            });
            let s = Rig::sensors(self);
            if !s.in_contact() {
                leaving = false;
            } else if !leaving || (s.joint_pos - p1).norm() > LEAVE_M {
                if self.confirmed(target, end_goal, &mut phantoms) {
                    end = MotionEnd::Contact;
                    break;
                }
                leaving = false;
            }
        }
        if end == MotionEnd::Limit {
            let cmd = Command {
                target: joint,
                target_vel: Vec2::zeros(),
                end: EndGoal::Angle(angle_rad),
            };
            let mut settled = false;
            for _ in 0..self.steps_for(1.0) {
                self.step(cmd);
                if Rig::sensors(self).in_contact()
                    && self.confirmed(joint, EndGoal::Angle(angle_rad), &mut phantoms)
                {
                    end = MotionEnd::Contact;
                    break;
                }
                let s = Rig::sensors(self);
                let (off, turn) = (
                    (s.joint_pos - joint).norm(),
                    wrap_pi(s.probe_angle() - angle_rad).abs(),
                );
                let arrived = match arrival {
                    Arrival::Rest => off < 5e-4 && turn < 2e-3 && s.joint_vel.norm() < 5e-3,
                    Arrival::Pass | Arrival::Cruise => off < WAYPOINT_M && turn < WAYPOINT_RAD,
                };
                if arrived {
                    settled = true;
                    break;
                }
            }
            if end == MotionEnd::Limit && !settled {
                end = MotionEnd::Timeout;
            }
        }
        let travelled = (Rig::sensors(self).joint_pos - p1).norm();
        self.outcome(end, travelled)
    }
}
