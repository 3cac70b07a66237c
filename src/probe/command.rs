//! A primitive as data: [`Command`] is one call of the [`Probe`] trait written down, and
//! [`Reply`] what it returned, so a primitive can be chosen by one party (a learned agent, a
//! planner on another thread) and flown by another.

use super::{Insertion, MotionOutcome, Probe, RotationFreedom, Sensors, TraceCommand};
use super::{TraceControl, Turn};
use crate::geometry::Vec2;
use serde::{Deserialize, Serialize};

/// A stop rule for a trace that is data, not a closure: what an agent that cannot hand the probe
/// a callback picks from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum TraceStop {
    /// Only the command's distance ends it (and the backend's own ends: blocked, timed out).
    #[default]
    Distance,
    /// Stop at the first sample without a tip contact.
    TipLost,
    /// Stop at the first sample with a contact on a side of the probe.
    SideContact,
}

impl TraceStop {
    /// Every rule, in the order of their codes (`0, 1, 2`).
    pub const ALL: [TraceStop; 3] = [
        TraceStop::Distance,
        TraceStop::TipLost,
        TraceStop::SideContact,
    ];

    /// The verdict on one sample.
    pub fn check(self, s: &Sensors) -> TraceControl {
        let stop = match self {
            TraceStop::Distance => false,
            TraceStop::TipLost => s.tip().is_none(),
            TraceStop::SideContact => s.contacts.iter().any(|c| c.face != super::Face::Tip),
        };
        if stop {
            TraceControl::Stop
        } else {
            TraceControl::Continue
        }
    }
}

/// One primitive of the [`Probe`] trait, with its arguments.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum Command {
    /// [`Probe::insert`].
    Insert(Insertion),
    /// [`Probe::swing`].
    Swing {
        /// Sense of the turn.
        turn: Turn,
        /// Largest angle, radians.
        max_angle_rad: f64,
    },
    /// [`Probe::rotate_by`].
    RotateBy {
        /// Signed angle, radians (counter-clockwise positive).
        angle_rad: f64,
    },
    /// [`Probe::rotation_freedom`].
    RotationFreedom,
    /// [`Probe::trace`], ended by `stop` (or by the caller's own predicate, see
    /// [`Command::apply`]).
    Trace {
        /// Direction, torque sense and distance.
        cmd: TraceCommand,
        /// The stop rule.
        stop: TraceStop,
    },
    /// [`Probe::move_free`].
    MoveFree {
        /// Retract along the probe first, metres.
        retract_m: f64,
        /// End-joint target, metres.
        joint: Vec2,
        /// Probe angle at the target, radians.
        angle_rad: f64,
    },
    /// [`Probe::move_through`].
    MoveThrough {
        /// Retract along the probe first, metres.
        retract_m: f64,
        /// End-joint waypoint, metres.
        joint: Vec2,
        /// Probe angle at the waypoint, radians.
        angle_rad: f64,
    },
    /// [`Probe::cruise`].
    Cruise {
        /// End-joint waypoint, metres.
        joint: Vec2,
        /// Probe angle at the waypoint, radians.
        angle_rad: f64,
    },
}

/// What a [`Command`] returned.
#[derive(Debug, Clone, PartialEq)]
pub enum Reply {
    /// Every motion's outcome.
    Motion(MotionOutcome),
    /// [`Probe::rotation_freedom`]'s answer.
    Freedom(RotationFreedom),
}

impl Reply {
    /// The motion's outcome (`None` for a rotation-freedom answer).
    pub fn motion(&self) -> Option<&MotionOutcome> {
        match self {
            Reply::Motion(m) => Some(m),
            Reply::Freedom(_) => None,
        }
    }
}

impl Command {
    /// The name of its kind (`insert`, `swing`, `rotate-by`, `rotation-freedom`, `trace`,
    /// `move-free`, `move-through`, `cruise`).
    pub fn kind(&self) -> &'static str {
        match self {
            Command::Insert(_) => "insert",
            Command::Swing { .. } => "swing",
            Command::RotateBy { .. } => "rotate-by",
            Command::RotationFreedom => "rotation-freedom",
            Command::Trace { .. } => "trace",
            Command::MoveFree { .. } => "move-free",
            Command::MoveThrough { .. } => "move-through",
            Command::Cruise { .. } => "cruise",
        }
    }

    /// Fly it on `probe`. A trace stops when its rule says so or when `watch` (called with every
    /// sample) says [`TraceControl::Stop`]; other primitives ignore `watch`.
    pub fn apply(
        &self,
        probe: &mut dyn Probe,
        watch: &mut dyn FnMut(&Sensors) -> TraceControl,
    ) -> Reply {
        let m = match *self {
            Command::Insert(cmd) => probe.insert(cmd),
            Command::Swing {
                turn,
                max_angle_rad,
            } => probe.swing(turn, max_angle_rad),
            Command::RotateBy { angle_rad } => probe.rotate_by(angle_rad),
            Command::RotationFreedom => return Reply::Freedom(probe.rotation_freedom()),
            Command::Trace { cmd, stop } => probe.trace(cmd, &mut |s| {
                let own = stop.check(s);
                let theirs = watch(s);
                if own == TraceControl::Stop || theirs == TraceControl::Stop {
                    TraceControl::Stop
                } else {
                    TraceControl::Continue
                }
            }),
            Command::MoveFree {
                retract_m,
                joint,
                angle_rad,
            } => probe.move_free(retract_m, joint, angle_rad),
            Command::MoveThrough {
                retract_m,
                joint,
                angle_rad,
            } => probe.move_through(retract_m, joint, angle_rad),
            Command::Cruise { joint, angle_rad } => probe.cruise(joint, angle_rad),
        };
        Reply::Motion(m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::probe::{Face, TactileContact};

    fn with(faces: &[Face]) -> Sensors {
        Sensors {
            contacts: faces
                .iter()
                .map(|&face| TactileContact {
                    s_m: 0.1,
                    face,
                    normal_force_n: 1.0,
                    offset_m: 0.0,
                })
                .collect(),
            ..Sensors::default()
        }
    }

    #[test]
    fn stop_rules_read_the_sample() {
        let none = with(&[]);
        let tip = with(&[Face::Tip]);
        let side = with(&[Face::Tip, Face::Left]);
        for s in [&none, &tip, &side] {
            assert_eq!(TraceStop::Distance.check(s), TraceControl::Continue);
        }
        assert_eq!(TraceStop::TipLost.check(&none), TraceControl::Stop);
        assert_eq!(TraceStop::TipLost.check(&tip), TraceControl::Continue);
        assert_eq!(TraceStop::SideContact.check(&tip), TraceControl::Continue);
        assert_eq!(TraceStop::SideContact.check(&side), TraceControl::Stop);
    }

    #[test]
    fn commands_round_trip_as_json() {
        let c = Command::Swing {
            turn: Turn::Cw,
            max_angle_rad: 0.5,
        };
        let j = serde_json::to_string(&c).unwrap();
        assert_eq!(j, r#"{"kind":"swing","turn":"Cw","max_angle_rad":0.5}"#);
        assert_eq!(serde_json::from_str::<Command>(&j).unwrap(), c);
        assert_eq!(c.kind(), "swing");
    }
}
