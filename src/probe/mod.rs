//! The probe interface: what a planner may command and what it may read back, nothing else.
//!
//! A [`Probe`] offers the paper's primitive motions and returns [`Sensors`] snapshots (joint
//! angles and speeds, the end-joint torque sensor, tactile contacts along the probe). This module
//! depends only on [`crate::geometry`]; the physics rig and the ideal geometric backend implement
//! the trait elsewhere, so a planner written against it cannot reach a world, the oracle or the
//! simulation.

mod command;
mod kinematics;
mod sensors;

pub use command::{Command, Reply, TraceStop};
pub use kinematics::{ArmGeometry, Kinematics};
pub use sensors::{Face, Sensors, TactileContact};

use crate::geometry::Vec2;

/// Sense of a rotation about the end joint (code convention: counter-clockwise positive).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum Turn {
    /// Counter-clockwise (positive angle).
    Ccw,
    /// Clockwise (negative angle).
    Cw,
}

impl Turn {
    /// `+1` for counter-clockwise, `-1` for clockwise.
    pub fn sign(self) -> f64 {
        match self {
            Turn::Ccw => 1.0,
            Turn::Cw => -1.0,
        }
    }
    /// The other sense.
    pub fn reverse(self) -> Turn {
        match self {
            Turn::Ccw => Turn::Cw,
            Turn::Cw => Turn::Ccw,
        }
    }
}

/// How a bounded motion ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum MotionEnd {
    /// The probe touched something (force threshold crossed).
    Contact,
    /// The motion's distance or angle limit was reached without contact.
    Limit,
    /// The commanded motion stopped making progress (blocked).
    Blocked,
    /// The motion's simulated-time budget ran out.
    Timeout,
    /// The caller's stop predicate asked to stop.
    Stopped,
}

/// What a primitive motion did.
#[derive(Debug, Clone, PartialEq)]
pub struct MotionOutcome {
    /// Why it ended.
    pub end: MotionEnd,
    /// Distance (metres) or angle (radians) actually moved.
    pub travelled: f64,
    /// The sensors at the end.
    pub sensors: Sensors,
}

/// Free rotation of the probe about the end joint, from probing torques each way.
#[derive(Debug, Clone, PartialEq)]
pub struct RotationFreedom {
    /// The probe turned counter-clockwise under a small counter-clockwise torque.
    pub ccw_free: bool,
    /// The probe turned clockwise under a small clockwise torque.
    pub cw_free: bool,
    /// The sensors as the first turn that did not get free ended: the contacts that stopped it
    /// (on the tip, or on the probe's side), in the posture they stopped it in. `None` when
    /// both ways were free.
    pub blocked: Option<Sensors>,
}

/// The caller's verdict on one tracing sample.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TraceControl {
    /// Keep tracing.
    Continue,
    /// Stop now.
    Stop,
}

/// A tracing command: move the end joint along `direction` at `speed_mps` while the end joint
/// applies a constant torque of `torque_sign · tau0` (code convention, counter-clockwise positive).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct TraceCommand {
    /// Unit direction of the end joint's motion.
    pub direction: Vec2,
    /// `+1.0` counter-clockwise, `-1.0` clockwise.
    pub torque_sign: f64,
    /// Largest end-joint travel, metres.
    pub max_distance_m: f64,
}

/// An insertion along the probe axis: how far it may go, and which stretch of that the caller
/// knows to be clear of the surface (an approach the probe may fly fast).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Insertion {
    /// Largest end-joint travel, metres.
    pub max_m: f64,
    /// Start of the stretch flown at the approach speed (travel from the start), metres.
    pub fast_from_m: f64,
    /// End of that stretch, metres (`fast_from_m <= fast_to_m <= max_m`; equal: none). The
    /// fast stretch is guarded: a contact there ends it, the probe backs off and meets the
    /// surface again at the insertion speed, so what an insertion reports is always a slow touch.
    pub fast_to_m: f64,
}

impl Insertion {
    /// All of it at the insertion speed.
    pub fn slow(max_m: f64) -> Insertion {
        Insertion {
            max_m,
            fast_from_m: 0.0,
            fast_to_m: 0.0,
        }
    }

    /// `from..to` of the travel at the approach speed, the rest at the insertion speed
    /// (clamped to `0..=max_m`).
    pub fn approach(from_m: f64, to_m: f64, max_m: f64) -> Insertion {
        let max = max_m.max(0.0);
        let to = to_m.clamp(0.0, max);
        Insertion {
            max_m,
            fast_from_m: from_m.clamp(0.0, to),
            fast_to_m: to,
        }
    }

    /// Length of the fast stretch, metres.
    pub fn fast_len_m(&self) -> f64 {
        (self.fast_to_m - self.fast_from_m).max(0.0)
    }

    /// Whether the set point at `d` of the travel is in the fast stretch.
    pub fn fast_at(&self, d: f64) -> bool {
        d >= self.fast_from_m && d < self.fast_to_m
    }
}

/// How close the end joint must come to a waypoint of [`Probe::move_through`], metres: the
/// arm may still be moving, and it may overshoot by about as much, which the planner's clearance
/// above the lid's line (1 cm at the defaults) absorbs.
pub const WAYPOINT_M: f64 = 2e-3;
/// How close the probe must turn to a waypoint's angle, radians (2 mm at the tip of a 0.2 m
/// probe).
pub const WAYPOINT_RAD: f64 = 0.01;

/// A probe that a planner can drive: primitive motions in, sensor readings out.
///
/// Every motion is bounded in (simulated) time and returns an outcome; none may panic on any
/// geometry.
pub trait Probe {
    /// The arm's own geometry (base, link lengths, probe length): needed for forward kinematics.
    fn arm(&self) -> &ArmGeometry;
    /// The latest sensor snapshot.
    fn sensors(&self) -> &Sensors;
    /// Move the end joint along the probe axis towards the tip until the tip touches or
    /// `cmd.max_m` is covered (see [`Insertion`] for the fast approach).
    fn insert(&mut self, cmd: Insertion) -> MotionOutcome;
    /// Rotate the probe about the end joint (which stays put) until contact or `max_angle_rad`.
    fn swing(&mut self, turn: Turn, max_angle_rad: f64) -> MotionOutcome;
    /// Rotate the probe about the end joint by exactly `angle_rad` (signed, counter-clockwise
    /// positive), stopping early only if blocked.
    fn rotate_by(&mut self, angle_rad: f64) -> MotionOutcome;
    /// Apply a small torque each way and report whether the probe turns.
    fn rotation_freedom(&mut self) -> RotationFreedom;
    /// Trace: move the end joint along a direction under constant end-joint torque, calling
    /// `stop` with every sensor sample.
    fn trace(
        &mut self,
        cmd: TraceCommand,
        stop: &mut dyn FnMut(&Sensors) -> TraceControl,
    ) -> MotionOutcome;
    /// Retract along the probe axis by `retract_m`, then move through free space to put the end
    /// joint at `joint` with the probe at `angle_rad`, touching nothing.
    fn move_free(&mut self, retract_m: f64, joint: Vec2, angle_rad: f64) -> MotionOutcome;
    /// [`Probe::move_free`] to a waypoint that another free move continues from: it ends as the
    /// end joint passes `joint` (within [`WAYPOINT_M`] and [`WAYPOINT_RAD`]), without waiting
    /// for the arm to come to rest there. A backend whose moves never need settling keeps the
    /// default, which is [`Probe::move_free`].
    fn move_through(&mut self, retract_m: f64, joint: Vec2, angle_rad: f64) -> MotionOutcome {
        self.move_free(retract_m, joint, angle_rad)
    }
    /// Cruise: [`Probe::move_through`] without a retract to a waypoint that the caller keeps,
    /// with the straight way to it, wholly above everything the probe could touch, so a backend
    /// may fly it faster than a free move near the surface.
    fn cruise(&mut self, joint: Vec2, angle_rad: f64) -> MotionOutcome {
        self.move_through(0.0, joint, angle_rad)
    }
}
