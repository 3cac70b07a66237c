//! The environment's compact action (`kind`, `stop`, four numbers) to and from the primitive
//! it stands for, and the codes the observation packs a motion's end and a contact's face as.

use pullsense::geometry::v2;
use pullsense::probe::{Command, Face, Insertion, MotionEnd, TraceCommand, TraceStop, Turn};

/// Action kinds, by code: `done` is the agent's own end and is handled by the environment.
pub const KINDS: [&str; 9] = [
    "done",
    "insert",
    "swing",
    "rotate-by",
    "rotation-freedom",
    "trace",
    "move-free",
    "move-through",
    "cruise",
];

pub fn end_code(e: MotionEnd) -> f64 {
    match e {
        MotionEnd::Contact => 1.0,
        MotionEnd::Limit => 2.0,
        MotionEnd::Blocked => 3.0,
        MotionEnd::Timeout => 4.0,
        MotionEnd::Stopped => 5.0,
    }
}

pub fn face_code(f: Face) -> f64 {
    match f {
        Face::Left => 0.0,
        Face::Right => 1.0,
        Face::Tip => 2.0,
    }
}

/// The primitive an action stands for (see `docs/gym.md` for the table).
pub fn command_of(kind: i64, stop: i64, x: [f64; 4]) -> Result<Command, String> {
    if let Some(i) = x.iter().position(|v| !v.is_finite()) {
        return Err(format!(
            "action: x[{i}] = {} is not finite [rule: finite]",
            x[i]
        ));
    }
    let stop = usize::try_from(stop)
        .ok()
        .and_then(|s| TraceStop::ALL.get(s).copied())
        .ok_or_else(|| format!("action: stop {stop} is not 0, 1 or 2 [rule: stop]"))?;
    Ok(match kind {
        1 => {
            let max_m = x[2].max(0.0);
            let fast_from_m = x[0].clamp(0.0, max_m);
            let fast_to_m = x[1].clamp(fast_from_m, max_m);
            Command::Insert(Insertion {
                max_m,
                fast_from_m,
                fast_to_m,
            })
        }
        2 => Command::Swing {
            turn: if x[2].is_sign_negative() {
                Turn::Cw
            } else {
                Turn::Ccw
            },
            max_angle_rad: x[2].abs(),
        },
        3 => Command::RotateBy { angle_rad: x[2] },
        4 => Command::RotationFreedom,
        5 => {
            let d = v2(x[0], x[1]);
            let n = d.norm();
            if n <= 0.0 {
                return Err(
                    "action: a trace's direction (x[0], x[1]) is zero [rule: direction]".into(),
                );
            }
            Command::Trace {
                cmd: TraceCommand {
                    direction: if (n - 1.0).abs() > 1e-12 { d / n } else { d },
                    torque_sign: if x[3].is_sign_negative() { -1.0 } else { 1.0 },
                    max_distance_m: x[2].max(0.0),
                },
                stop,
            }
        }
        6 => Command::MoveFree {
            retract_m: x[3].max(0.0),
            joint: v2(x[0], x[1]),
            angle_rad: x[2],
        },
        7 => Command::MoveThrough {
            retract_m: x[3].max(0.0),
            joint: v2(x[0], x[1]),
            angle_rad: x[2],
        },
        8 => Command::Cruise {
            joint: v2(x[0], x[1]),
            angle_rad: x[2],
        },
        0 => return Err("action: kind 0 (done) is not a primitive [rule: kind]".into()),
        k => return Err(format!("action: kind {k} is not in 0..=8 [rule: kind]")),
    })
}

/// The action that stands for `c` (exact: `command_of` gives `c` back).
pub fn action_of(c: &Command) -> (i64, i64, [f64; 4]) {
    let stop_code = |s: TraceStop| TraceStop::ALL.iter().position(|&t| t == s).unwrap_or(0) as i64;
    match *c {
        Command::Insert(i) => (1, 0, [i.fast_from_m, i.fast_to_m, i.max_m, 0.0]),
        Command::Swing {
            turn,
            max_angle_rad,
        } => {
            let a = match turn {
                Turn::Ccw => max_angle_rad.abs(),
                Turn::Cw => -max_angle_rad.abs(),
            };
            (2, 0, [0.0, 0.0, a, 0.0])
        }
        Command::RotateBy { angle_rad } => (3, 0, [0.0, 0.0, angle_rad, 0.0]),
        Command::RotationFreedom => (4, 0, [0.0; 4]),
        Command::Trace { cmd, stop } => (
            5,
            stop_code(stop),
            [
                cmd.direction.x,
                cmd.direction.y,
                cmd.max_distance_m,
                cmd.torque_sign,
            ],
        ),
        Command::MoveFree {
            retract_m,
            joint,
            angle_rad,
        } => (6, 0, [joint.x, joint.y, angle_rad, retract_m]),
        Command::MoveThrough {
            retract_m,
            joint,
            angle_rad,
        } => (7, 0, [joint.x, joint.y, angle_rad, retract_m]),
        Command::Cruise { joint, angle_rad } => (8, 0, [joint.x, joint.y, angle_rad, 0.0]),
    }
}
