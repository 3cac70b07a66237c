//! The motion primitives on the rig, as the [`Probe`] trait: insert, swing, rotate, rotation
//! freedom, trace and free moves. Each is bounded in simulated time and returns an outcome.

use super::Rig;
use super::controller::{Command, EndGoal};
use super::free_move::Arrival;
use crate::geometry::{Vec2, wrap_pi};
use crate::probe::{
    ArmGeometry, Insertion, MotionEnd, MotionOutcome, Probe, RotationFreedom, Sensors,
    TraceCommand, TraceControl, Turn,
};

/// Force at which a lagging set point counts as blocked, N.
const BLOCK_FORCE_N: f64 = 20.0;
/// Time the end joint (or the probe, turning) gets to reach a set point that has stopped, seconds.
const SETTLE_S: f64 = 0.5;
/// Force at which a joint that has settled short of an arrived set point counts as held back
/// (blocked) rather than resting on a compliance offset, N. A tip pressed by the tracing torque
/// or a preload leaves the joint `force / kp` short (about 1 mm at 2 N on the stiff drive).
const ARRIVE_FORCE_N: f64 = 5.0;
/// Joint speed below which a joint short of an arrived set point has settled, m/s.
const SETTLED_MPS: f64 = 1e-3;
/// Probe turning speed below which a probe short of an arrived set angle has settled, rad/s.
const SETTLED_RADPS: f64 = 0.01;
/// Least time after arrival before a settled joint is judged, seconds.
const SETTLE_MIN_S: f64 = 0.02;
/// Turn after which a swing's contacts count as new, radians.
const RELEASE_ANGLE_RAD: f64 = 0.02;
/// Angle error at which a swing counts as blocked, radians.
const BLOCK_ANGLE_RAD: f64 = 0.15;
/// Longest an insertion's preload waits, beyond its own time, for the touch to hold, seconds.
/// On development physics 99.5% of the touches that hold did so within 0.1 s (median 19 ms); a
/// touch that has not held by then has slid off an edge and will not (`docs/ALGORITHM.md`).
const PRELOAD_SETTLE_S: f64 = 0.1;
/// A rotation-freedom probe has turned back once the probe is within this of its start angle,
/// radians, ...
const RESTORED_RAD: f64 = 1e-3;
/// ... turning slower than this, rad/s, ...
const RESTORED_RADPS: f64 = 0.05;
/// ... and at least this many steps after the probing torque ended.
const RESTORE_MIN_STEPS: u64 = 10;
/// Time under the probing torque after which a rotation-freedom probe at rest, less than half
/// its turn from the start, is held, seconds (a free probe turns `free_turn_rad` in 15-40 ms).
const HELD_AFTER_S: f64 = 0.05;
/// Touches that did not hold an insertion or a swing goes past (see [`Rig::insert`]) before
/// it ends on the next one.
const MAX_PHANTOM_TOUCHES: u32 = 10;
/// How long a swing or a free move holds still on a touch, on a skin that can read phantoms,
/// before it counts the touch as one, seconds.
const CONFIRM_HOLD_S: f64 = 0.02;
/// Steps in a row the touch must hold to end the preload.
const PRELOAD_STEADY_STEPS: usize = 10;

impl Rig {
    /// [`Probe::insert`]'s motion (its steps count as an approach for the instruments): the
    /// guarded fast stretch between slow ones; a touch during the fast stretch backs off
    /// [`RigConfig::approach_backoff_m`](super::RigConfig) and comes in again slowly.
    fn insert_along_axis(&mut self, cmd: Insertion) -> MotionOutcome {
        let s0 = Rig::sensors(self).clone();
        let (dir, angle) = (s0.probe_dir, s0.probe_angle());
        let (p0, max_m) = (s0.joint_pos, cmd.max_m);
        let touched = |s: &Sensors, _: f64| s.in_contact().then_some(MotionEnd::Contact);
        let cmd = self.config().insertion(cmd);
        let profile = Profile {
            fast: cmd,
            fast_mps: self.config().approach_mps(),
            slow_mps: self.config().insert_speed_mps,
        };
        let (mut end, mut travelled, set_point) =
            self.profiled(dir, profile, max_m, EndGoal::Angle(angle), touched);
        if end == MotionEnd::Contact && cmd.fast_at(set_point) {
            // Touched at the approach speed: back off and make the touch slowly.
            let back = self.config().approach_backoff_m.min(travelled.max(0.0));
            self.linear(
                -dir,
                profile.fast_mps,
                back,
                EndGoal::Angle(angle),
                |_, _| None,
            );
            (end, travelled) = self.insert_rest_slowly(dir, p0, max_m, angle);
        }
        let mut phantoms = 0;
        loop {
            if end != MotionEnd::Contact {
                self.hold(0.01);
                break;
            }
            // Stop the set point just past where the joint is, so the tip rests on what it
            // touched with the preload force.
            let held = self.preload(dir, angle, 0.02);
            if held || !self.config().reads_phantoms() || phantoms == MAX_PHANTOM_TOUCHES {
                break;
            }
            // On a skin that can read a contact where there is none, a touch that does not
            // hold under the preload is not confirmed (a phantom, or a graze that slipped off):
            // go on, slowly, for the rest of the travel. (On a skin that cannot, a touch gone
            // under the preload slid off, and the insertion ends on it.)
            phantoms += 1;
            (end, travelled) = self.insert_rest_slowly(dir, p0, max_m, angle);
        }
        self.outcome(end, travelled)
    }

    /// The rest of an insertion from `p0` along `dir` (`max_m` in all), at the insertion speed
    /// until a touch: how it ended, and the travel from `p0`.
    fn insert_rest_slowly(
        &mut self,
        dir: Vec2,
        p0: Vec2,
        max_m: f64,
        angle: f64,
    ) -> (MotionEnd, f64) {
        let here = (Rig::sensors(self).joint_pos - p0).dot(&dir);
        let (end, t) = self.linear(
            dir,
            self.config().insert_speed_mps,
            (max_m - here).max(0.0),
            EndGoal::Angle(angle),
            |s: &Sensors, _: f64| s.in_contact().then_some(MotionEnd::Contact),
        );
        (end, here + t)
    }

    /// Whether a touch a swing or a free move felt is one: on a skin that cannot read a contact
    /// where there is none, always; on one that can, when it is still there after the motion has
    /// held its set point (`target`, `end`) still for [`CONFIRM_HOLD_S`] (after
    /// [`MAX_PHANTOM_TOUCHES`] that were not, the next counts as it is). `phantoms` counts the
    /// touches not confirmed.
    pub(super) fn confirmed(&mut self, target: Vec2, end: EndGoal, phantoms: &mut u32) -> bool {
        if !self.config().reads_phantoms() || *phantoms == MAX_PHANTOM_TOUCHES {
            return true;
        }
        let hold = Command {
            target,
            target_vel: Vec2::zeros(),
            end,
        };
        for _ in 0..self.steps_for(CONFIRM_HOLD_S) {
            self.step(hold);
        }
        if self.sensors().in_contact() {
            return true;
        }
        *phantoms += 1;
        false
    }

    fn dt(&self) -> f64 {
        self.config().dt_s
    }

    fn block_lag_m(&self) -> f64 {
        BLOCK_FORCE_N / self.config().gains().kp_n_per_m
    }

    pub(super) fn steps_for(&self, seconds: f64) -> u64 {
        (seconds / self.dt()).ceil() as u64
    }

    /// Hold the end joint where it is and the probe at its current angle for `seconds`.
    pub fn hold(&mut self, seconds: f64) {
        let s = self.sensors().clone();
        let cmd = Command {
            target: s.joint_pos,
            target_vel: Vec2::zeros(),
            end: EndGoal::Angle(s.probe_angle()),
        };
        for _ in 0..self.steps_for(seconds) {
            self.step(cmd);
        }
    }

    /// Hold the set point `preload_n / kp` beyond the joint along `dir` for `seconds`, and on
    /// (up to [`PRELOAD_SETTLE_S`]) until the touch has held for [`PRELOAD_STEADY_STEPS`] steps:
    /// a tip that meets a steep face knocks the arm back, and the drive needs a while to bring
    /// it in again. Whether the probe is still in contact at the end.
    fn preload(&mut self, dir: Vec2, angle: f64, seconds: f64) -> bool {
        let cmd = Command {
            target: self.sensors().joint_pos
                + dir * (self.config().contact_preload_n / self.config().gains().kp_n_per_m),
            target_vel: Vec2::zeros(),
            end: EndGoal::Angle(angle),
        };
        let base = self.steps_for(seconds);
        let most = base + self.steps_for(PRELOAD_SETTLE_S);
        let mut steady = 0;
        for k in 0..most {
            steady = if self.step(cmd).in_contact() {
                steady + 1
            } else {
                0
            };
            if k + 1 >= base && steady >= PRELOAD_STEADY_STEPS {
                break;
            }
        }
        self.sensors().in_contact()
    }

    pub(super) fn outcome(&mut self, end: MotionEnd, travelled: f64) -> MotionOutcome {
        self.record_posture();
        MotionOutcome {
            end,
            travelled,
            sensors: self.sensors().clone(),
        }
    }

    /// Drive the set point along `p0 + dir·d(t)` at `speed` until `done` says so.
    pub(super) fn linear<F>(
        &mut self,
        dir: Vec2,
        speed: f64,
        max_d: f64,
        end: EndGoal,
        done: F,
    ) -> (MotionEnd, f64)
    where
        F: FnMut(&Sensors, f64) -> Option<MotionEnd>,
    {
        let flat = Profile {
            fast: Insertion::slow(max_d),
            fast_mps: speed,
            slow_mps: speed,
        };
        let (e, travelled, _) = self.profiled(dir, flat, max_d, end, done);
        (e, travelled)
    }

    /// Drive the set point along `p0 + dir·d(t)`, at `profile`'s speeds, until `done` says so;
    /// also how far the set point had gone.
    ///
    /// `Blocked` is a jam: the joint fell more than [`BLOCK_FORCE_N`]` / kp` behind the moving
    /// set point, or settled after arrival held back by more than [`ARRIVE_FORCE_N`]` / kp`.
    /// A joint that settles within that of the set point got where it was sent (a pressed tip
    /// keeps it a compliance offset short): `Limit`.
    fn profiled<F>(
        &mut self,
        dir: Vec2,
        profile: Profile,
        max_d: f64,
        end: EndGoal,
        mut done: F,
    ) -> (MotionEnd, f64, f64)
    where
        F: FnMut(&Sensors, f64) -> Option<MotionEnd>,
    {
        let p0 = self.sensors().joint_pos;
        let dt = self.dt();
        let timeout = self.steps_for(self.config().primitive_timeout_s);
        let lag_max = self.block_lag_m();
        let arrive_tol = ARRIVE_FORCE_N / self.config().gains().kp_n_per_m;
        let mut d = 0.0;
        let mut arrived_s = 0.0;
        for _ in 0..timeout {
            let speed = profile.speed_at(d);
            d = (d + speed * dt).min(max_d);
            let moving = d < max_d;
            if !moving {
                arrived_s += dt;
            }
            let target = p0 + dir * d;
            let vel = if moving { dir * speed } else { Vec2::zeros() };
            self.step(Command {
                target,
                target_vel: vel,
                end,
            });
            let s = self.sensors();
            let travelled = (s.joint_pos - p0).dot(&dir);
            if let Some(e) = done(s, travelled) {
                return (e, travelled, d);
            }
            if (target - s.joint_pos).norm() > lag_max {
                return (MotionEnd::Blocked, travelled, d);
            }
            if !moving {
                let short = (target - s.joint_pos).norm();
                if short < 5e-4 {
                    return (MotionEnd::Limit, travelled, d);
                }
                let settled = arrived_s >= SETTLE_MIN_S && s.joint_vel.norm() < SETTLED_MPS;
                if settled || arrived_s > SETTLE_S {
                    // Resting a compliance offset short of the set point is arriving; held
                    // back by more is a jam.
                    let end = if short <= arrive_tol {
                        MotionEnd::Limit
                    } else {
                        MotionEnd::Blocked
                    };
                    return (end, travelled, d);
                }
            }
        }
        let travelled = (self.sensors().joint_pos - p0).dot(&dir);
        (MotionEnd::Timeout, travelled, d)
    }
}

/// A linear motion's speeds: `fast_mps` over the fast stretch of the set point's travel,
/// `slow_mps` elsewhere.
#[derive(Debug, Clone, Copy)]
struct Profile {
    fast: Insertion,
    fast_mps: f64,
    slow_mps: f64,
}

impl Profile {
    fn speed_at(&self, d: f64) -> f64 {
        if self.fast.fast_at(d) {
            self.fast_mps
        } else {
            self.slow_mps
        }
    }
}

impl Rig {
    /// Turn the probe about the held end joint towards `a0 + delta`; `stop_on_contact` ends the
    /// turn at the first new contact. `Blocked`: the probe fell [`BLOCK_ANGLE_RAD`] behind the
    /// turning set angle, or settled short of the arrived one (within [`SETTLE_S`]): a jam.
    fn turn(&mut self, delta: f64, stop_on_contact: bool) -> (MotionEnd, f64) {
        let s0 = self.sensors().clone();
        let (p0, a0) = (s0.joint_pos, s0.probe_angle());
        let w = self.config().swing_speed_radps;
        let dt = self.dt();
        let timeout = self.steps_for(self.config().primitive_timeout_s);
        let sign = delta.signum();
        let mut a = 0.0f64;
        let mut arrived_s = 0.0;
        let mut phantoms = 0;
        for _ in 0..timeout {
            a = (a + w * dt).min(delta.abs());
            let cmd = Command {
                target: p0,
                target_vel: Vec2::zeros(),
                end: EndGoal::Angle(a0 + sign * a),
            };
            self.step(cmd);
            let s = self.sensors();
            let turned = wrap_pi(s.probe_angle() - a0) * sign;
            // Contacts within the first few milliradians are the one the turn started from.
            if stop_on_contact && turned.abs() > RELEASE_ANGLE_RAD && s.in_contact() {
                if self.confirmed(cmd.target, cmd.end, &mut phantoms) {
                    let turned = wrap_pi(self.sensors().probe_angle() - a0) * sign;
                    return (MotionEnd::Contact, turned.abs());
                }
                continue;
            }
            if a - turned > BLOCK_ANGLE_RAD {
                return (MotionEnd::Blocked, turned.abs());
            }
            if a >= delta.abs() {
                if (a - turned).abs() < 2e-3 {
                    return (MotionEnd::Limit, turned.abs());
                }
                // The set angle has arrived and the probe rests short of it: held back (a tip
                // pressed on the surface it started from, friction holding it), a jam.
                arrived_s += dt;
                let settled =
                    arrived_s >= SETTLE_MIN_S && s.probe_rate_radps().abs() < SETTLED_RADPS;
                if settled || arrived_s > SETTLE_S {
                    return (MotionEnd::Blocked, turned.abs());
                }
            }
        }
        let turned = wrap_pi(self.sensors().probe_angle() - a0).abs();
        (MotionEnd::Timeout, turned)
    }
}

impl Probe for Rig {
    fn arm(&self) -> &ArmGeometry {
        Rig::arm(self)
    }

    fn sensors(&self) -> &Sensors {
        Rig::sensors(self)
    }

    fn insert(&mut self, cmd: Insertion) -> MotionOutcome {
        self.approach = true;
        let out = self.insert_along_axis(cmd);
        self.approach = false;
        out
    }

    fn swing(&mut self, turn: Turn, max_angle_rad: f64) -> MotionOutcome {
        let (end, turned) = self.turn(turn.sign() * max_angle_rad.abs(), true);
        self.hold(0.01);
        self.outcome(end, turned)
    }

    fn rotate_by(&mut self, angle_rad: f64) -> MotionOutcome {
        let (end, turned) = self.turn(angle_rad, false);
        self.outcome(end, turned)
    }

    fn rotation_freedom(&mut self) -> RotationFreedom {
        let s0 = Rig::sensors(self).clone();
        let a0 = s0.probe_angle();
        // Hold the joint where the tip rests without pressing: back by the stance the preload
        // compressed. A turn is then stopped by the surface's shape, not by friction under the
        // preload, and the held joint never drives the tip.
        let relief = self.config().contact_preload_n / self.config().gains().kp_n_per_m;
        let p0 = s0.joint_pos - s0.probe_dir * relief;
        let tau = self.config().probe_torque_nm;
        let need = self.config().free_turn_rad;
        let mut free = [false; 2];
        let mut blocked = None;
        let judge_after = self.steps_for(HELD_AFTER_S);
        for (k, sign) in [1.0, -1.0].into_iter().enumerate() {
            for step in 0..self.steps_for(0.15) {
                let s = self.step(Command {
                    target: p0,
                    target_vel: Vec2::zeros(),
                    end: EndGoal::Torque(sign * tau),
                });
                let turned = wrap_pi(s.probe_angle() - a0) * sign;
                if turned >= need {
                    free[k] = true;
                    break;
                }
                // Held: at rest under the torque, well short of the turn (a free probe has
                // turned it by then).
                if step + 1 >= judge_after
                    && turned < 0.5 * need
                    && s.probe_rate_radps().abs() < SETTLED_RADPS
                {
                    break;
                }
            }
            if !free[k] && blocked.is_none() {
                blocked = Some(Rig::sensors(self).clone());
            }
            // Turn back to the start angle: until the probe is there and at rest, at most 0.1 s.
            for k in 0..self.steps_for(0.1) {
                let s = self.step(Command {
                    target: p0,
                    target_vel: Vec2::zeros(),
                    end: EndGoal::Angle(a0),
                });
                if k + 1 >= RESTORE_MIN_STEPS
                    && wrap_pi(s.probe_angle() - a0).abs() < RESTORED_RAD
                    && s.probe_rate_radps().abs() < RESTORED_RADPS
                {
                    break;
                }
            }
        }
        RotationFreedom {
            ccw_free: free[0],
            cw_free: free[1],
            blocked,
        }
    }

    fn trace(
        &mut self,
        cmd: TraceCommand,
        stop: &mut dyn FnMut(&Sensors) -> TraceControl,
    ) -> MotionOutcome {
        let dir = cmd.direction.normalize();
        let speed = self.config().trace_speed_mps;
        let torque = cmd.torque_sign.signum() * self.config().tau0_nm;
        let (end, travelled) = self.linear(
            dir,
            speed,
            cmd.max_distance_m,
            EndGoal::Torque(torque),
            |s, _| (stop(s) == TraceControl::Stop).then_some(MotionEnd::Stopped),
        );
        self.hold(0.005);
        self.outcome(end, travelled)
    }

    fn move_free(&mut self, retract_m: f64, joint: Vec2, angle_rad: f64) -> MotionOutcome {
        self.free_motion(retract_m, joint, angle_rad, Arrival::Rest)
    }

    fn move_through(&mut self, retract_m: f64, joint: Vec2, angle_rad: f64) -> MotionOutcome {
        self.free_motion(retract_m, joint, angle_rad, Arrival::Pass)
    }

    fn cruise(&mut self, joint: Vec2, angle_rad: f64) -> MotionOutcome {
        self.free_motion(0.0, joint, angle_rad, Arrival::Cruise)
    }
}
