//! The lean-holding surface follower: one segment's command from the surface as the tip feels
//! it (the naive baseline's law, and the pushing twin's tracing legs).
//!
//! Before each segment the surface's inward normal `m` is read where the tip touches
//! ([`felt_normal`]: where on the round tip the contact sits; [`chord_normal`] for a probe of no
//! thickness); the end joint then moves to where it would be with the tip one segment on along
//! the tangent and the probe turned towards `lean` from the tangent (the angle between the probe
//! and the way it moves, as pulling's `lean_rad` is from the joint's velocity; [`segment`]), and
//! the torque presses the tip onto the surface. With the tip leading the probe is pushed
//! (`v·t > 0`), with it trailing pulled.

use crate::geometry::{Vec2, cross};
use crate::probe::{Face, MotionEnd, Probe, Sensors, TraceCommand, TraceControl};

/// Length of one segment, as a multiple of `eps`: the surface is read again after each. At
/// 2 mm `eps` and 0.1 m/s a segment lasts 0.2 s, longer than the rig's 50 ms jam window, so a
/// segment that jams can be counted as a jam.
pub const SEGMENT_EPS: f64 = 10.0;

/// A lean from the surface normal below this, radians, does not say which side the probe is on.
pub const MIN_LEAN_RAD: f64 = 0.035;

/// Most the probe is turned towards its held lean over one segment, radians.
pub const MAX_TURN_RAD: f64 = 0.3;

/// Most the probe turns over one straight piece of a segment, radians: a joint driven in a
/// straight line while the probe turns about its tip comes `L (1 - cos(turn / 2))` closer to the
/// tip midway (0.2 mm for a 0.17 m probe at 0.1 rad), so a segment that turns more is flown as
/// several pieces along the arc.
pub const PIECE_TURN_RAD: f64 = 0.1;

/// The surface's normal at the tip, pointing into the solid, from where on the round tip the
/// contact sits (its lateral offset): none without a tip contact or for a probe of no thickness.
/// Of two tip contacts (a concave corner) it is the one of the wall ahead, the one the motion
/// `along` drives into.
pub fn felt_normal(s: &Sensors, radius_m: f64, along: Vec2) -> Option<Vec2> {
    if radius_m <= 0.0 {
        return None;
    }
    let t = s.probe_dir;
    let left = Vec2::new(-t.y, t.x);
    s.contacts
        .iter()
        .filter(|c| c.face == Face::Tip && c.offset_m != 0.0)
        .map(|c| {
            let sin = (c.offset_m / radius_m).clamp(-1.0, 1.0);
            (t * (1.0 - sin * sin).sqrt() + left * sin).normalize()
        })
        .max_by(|a, b| a.dot(&along).total_cmp(&b.dot(&along)))
}

/// The surface's normal at the end of a traced line, pointing into the solid (the side the probe
/// `t` points to), from the chord back over at least `min_m` of it.
pub fn chord_normal(line: &[Vec2], t: Vec2, min_m: f64) -> Option<Vec2> {
    let &tip = line.last()?;
    let back = line.iter().rev().find(|&&p| (tip - p).norm() >= min_m)?;
    let c = (tip - *back).normalize();
    let n = Vec2::new(-c.y, c.x);
    Some(if n.dot(&t) >= 0.0 { n } else { -n })
}

/// The surface's tangent at inward normal `m`, pointing the way `along` does.
pub fn tangent_towards(m: Vec2, along: Vec2) -> Vec2 {
    let tangent = Vec2::new(-m.y, m.x);
    if tangent.dot(&along) >= 0.0 {
        tangent
    } else {
        -tangent
    }
}

/// The probe's lean from the surface normal `m`, radians, positive with the tip ahead (towards
/// `along`).
pub fn lean_from_normal(t: Vec2, m: Vec2, along: Vec2) -> f64 {
    t.dot(&along).atan2(t.dot(&m))
}

/// The side of the normal a probe leans to: +1 tip leading (pushed), -1 trailing (pulled);
/// `prev` while it stands within [`MIN_LEAN_RAD`] of the normal.
pub fn lean_side(t: Vec2, m: Vec2, along: Vec2, prev: f64) -> f64 {
    let psi = lean_from_normal(t, m, along);
    if psi.abs() > MIN_LEAN_RAD {
        psi.signum()
    } else {
        prev
    }
}

/// One segment of the follower.
#[derive(Debug, Clone, PartialEq)]
pub struct SegmentCommand {
    /// The end joint's displacements over the segment, flown one after the other: the tip
    /// moves on evenly along the tangent while the probe turns at most [`PIECE_TURN_RAD`] over
    /// each.
    pub pieces: Vec<Vec2>,
    /// The torque's sense, counter-clockwise positive.
    pub torque_sign: f64,
}

impl SegmentCommand {
    /// The end joint's whole displacement over the segment.
    pub fn step(&self) -> Vec2 {
        self.pieces.iter().sum()
    }

    /// Fly the pieces one after the other as traces under the segment's torque, `sample`
    /// watching every step, for at most `budget_m` of joint travel (each piece counts at least
    /// 0.1 mm, so a stalled one still spends it); stops after a piece that did not end at its
    /// limit.
    pub fn fly(
        &self,
        probe: &mut dyn Probe,
        budget_m: f64,
        sample: &mut dyn FnMut(&Sensors) -> TraceControl,
    ) -> Flown {
        let mut flown = Flown {
            end: MotionEnd::Limit,
            spent_m: 0.0,
            pieces: 0,
        };
        for piece in &self.pieces {
            let out = probe.trace(
                TraceCommand {
                    direction: piece.normalize(),
                    torque_sign: self.torque_sign,
                    max_distance_m: piece.norm().min(budget_m - flown.spent_m).max(1e-4),
                },
                sample,
            );
            flown.spent_m += out.travelled.abs().max(1e-4);
            flown.pieces += 1;
            flown.end = out.end;
            if flown.end != MotionEnd::Limit || flown.spent_m >= budget_m {
                break;
            }
        }
        flown
    }
}

/// How a flown segment went.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Flown {
    /// How its last piece ended.
    pub end: MotionEnd,
    /// The joint travel it spent, metres (at least 0.1 mm per piece).
    pub spent_m: f64,
    /// How many pieces (traces) it flew.
    pub pieces: usize,
}

/// The segment from posture `t` on a surface (inward normal `m`, tangent `along` towards where
/// the trace heads): the joint goes where it would be with the tip `seg` on along the tangent
/// and the probe (length `l`) turned towards `lean` from the tangent on the `side` of the normal
/// (`90° − lean` from the normal; by at most [`MAX_TURN_RAD`]), in straight pieces along that
/// path. The torque presses the tip onto the surface: it turns the probe towards the normal (a
/// trailing tip onto the wall it climbs, Theorem 4's torque; a leading one down onto the surface
/// ahead, the pushing twin's); a probe on the normal or leaning to the other side has its tip
/// turned towards `side`.
pub fn segment(
    t: Vec2,
    m: Vec2,
    along: Vec2,
    side: f64,
    lean: f64,
    l: f64,
    seg: f64,
) -> SegmentCommand {
    let psi = lean_from_normal(t, m, along);
    // `lean` from the tangent is `90° − lean` from the normal.
    let goal = m * lean.sin() + along * (side * lean.cos());
    let turn = cross(t, goal)
        .atan2(t.dot(&goal))
        .clamp(-MAX_TURN_RAD, MAX_TURN_RAD);
    let n = (turn.abs() / PIECE_TURN_RAD).ceil().max(1.0);
    let rotated = |a: f64| {
        let (c, sn) = (a.cos(), a.sin());
        Vec2::new(c * t.x - sn * t.y, sn * t.x + c * t.y)
    };
    // The joint relative to the tip's start, after the fraction `k / n` of the segment.
    let joint_at = |k: f64| along * (seg * k / n) - rotated(turn * k / n) * l;
    let pieces = (0..n as usize)
        .map(|k| joint_at(k as f64 + 1.0) - joint_at(k as f64))
        .collect();
    let towards = if side * psi > MIN_LEAN_RAD {
        m
    } else {
        along * side
    };
    SegmentCommand {
        pieces,
        torque_sign: cross(t, towards).signum(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::v2;

    const L: f64 = 0.17;
    const SEG: f64 = 0.02;
    const LEAN: f64 = std::f64::consts::FRAC_PI_4;

    fn unit(deg: f64) -> Vec2 {
        let a = deg.to_radians();
        v2(a.cos(), a.sin())
    }

    #[test]
    fn a_probe_held_at_its_lean_goes_along_the_surface_and_is_pressed_onto_it() {
        // Flat floor (solid below), heading +x, probe leaning 45° ahead of the normal: pushed.
        let (m, along) = (v2(0.0, -1.0), v2(1.0, 0.0));
        assert_eq!(lean_side(unit(-45.0), m, along, -1.0), 1.0);
        let cmd = segment(unit(-45.0), m, along, 1.0, LEAN, L, SEG);
        assert!(
            (cmd.step() - along * SEG).norm() < 1e-12,
            "{:?}",
            cmd.step()
        );
        // Clockwise: the leading tip turns down onto the floor.
        assert_eq!(cmd.torque_sign, -1.0);
        // Trailing 45° (pulled): the same step, the torque the other way (onto the floor).
        assert_eq!(lean_side(unit(-135.0), m, along, 1.0), -1.0);
        let cmd = segment(unit(-135.0), m, along, -1.0, LEAN, L, SEG);
        assert!((cmd.step() - along * SEG).norm() < 1e-12);
        assert_eq!(cmd.torque_sign, 1.0);
    }

    #[test]
    fn a_probe_off_its_lean_is_turned_towards_it_about_the_tip() {
        let (m, along) = (v2(0.0, -1.0), v2(1.0, 0.0));
        // Leading by only 10°: the joint closes on the floor and falls back, turning the probe
        // 0.3 rad further ahead about its tip.
        let t = unit(-80.0);
        let cmd = segment(t, m, along, 1.0, LEAN, L, SEG);
        assert_eq!(cmd.pieces.len(), 3, "0.3 rad in pieces of at most 0.1");
        let turned = unit(-80.0 + MAX_TURN_RAD.to_degrees());
        assert!((cmd.step() - (along * SEG + (t - turned) * L)).norm() < 1e-12);
        assert!(cmd.step().y < 0.0, "the joint comes down: {:?}", cmd.step());
        // Leaning 60° ahead: the joint rises and the probe stands up towards 45°.
        let cmd = segment(unit(-30.0), m, along, 1.0, LEAN, L, SEG);
        assert!(cmd.step().y > 0.0);
        // Trailing but held leading (the pushing twin): the tip is turned ahead, the probe
        // towards the leading lean.
        let cmd = segment(unit(-100.0), m, along, 1.0, LEAN, L, SEG);
        assert_eq!(cmd.torque_sign, 1.0);
        assert!(cmd.step().x < 0.0, "the joint falls back: {:?}", cmd.step());
    }

    #[test]
    fn a_probe_on_the_normal_keeps_its_side_and_turns_the_tip_to_it() {
        let (m, along) = (v2(0.0, -1.0), v2(1.0, 0.0));
        for side in [1.0, -1.0] {
            assert_eq!(lean_side(m, m, along, side), side);
            let cmd = segment(m, m, along, side, LEAN, L, SEG);
            // Counter-clockwise turns a downward probe's tip towards +x (ahead).
            assert_eq!(cmd.torque_sign, side);
        }
    }

    #[test]
    fn the_felt_normal_is_the_round_tips_contact_and_of_two_the_wall_ahead() {
        let r = 0.001;
        let contact = |offset_m| crate::probe::TactileContact {
            s_m: L,
            face: Face::Tip,
            normal_force_n: 1.0,
            offset_m,
        };
        // Probe straight down; a contact 30° to its left (+x) of the axis.
        let s = Sensors {
            probe_dir: v2(0.0, -1.0),
            contacts: vec![contact(r * 0.5)],
            ..Default::default()
        };
        let n = felt_normal(&s, r, v2(1.0, 0.0)).unwrap();
        assert!((n - unit(-60.0)).norm() < 1e-9, "{n:?}");
        // A corner: contacts on both sides; the one the motion drives into is the wall ahead.
        let s = Sensors {
            contacts: vec![contact(-r * 0.7), contact(r * 0.7)],
            ..s
        };
        assert!(felt_normal(&s, r, v2(1.0, 0.0)).unwrap().x > 0.0);
        assert!(felt_normal(&s, r, v2(-1.0, 0.0)).unwrap().x < 0.0);
        // No thickness, no reading.
        assert_eq!(felt_normal(&s, 0.0, v2(1.0, 0.0)), None);
    }

    #[test]
    fn the_chord_normal_points_into_the_solid() {
        let line = [v2(0.0, 0.0), v2(0.005, -0.005), v2(0.01, -0.01)];
        let n = chord_normal(&line, v2(0.0, -1.0), 0.01).unwrap();
        assert!((n - unit(-135.0)).norm() < 1e-9, "{n:?}");
        assert_eq!(chord_normal(&line, v2(0.0, -1.0), 0.1), None);
    }
}
