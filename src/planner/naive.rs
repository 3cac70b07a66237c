//! The pushing baseline of the paper's Fig. 2(a): insert at an arbitrary point, then follow the
//! surface both ways from that first contact with one law.
//!
//! For each lid `(A0, B0)`: the probe comes straight down (along the lid's inward normal) a
//! quarter of the lid from `A0` ([`INSERT_FRAC`]), not at the middle, which in a symmetric pit
//! is the local concave point from which both ways pull (the paper's Fig. 2(b)); from the first
//! contact it follows the surface towards `B0` and then, after going back to the same
//! insertion, towards `A0`. The follower works in segments of [`SEGMENT_EPS`]` · eps`: before
//! each it reads the surface's normal where the tip touches (where on the round tip the contact
//! sits; the chord of the last contacts for a probe of no thickness), and drives the end joint
//! so that the tip moves one segment along the tangent while the probe turns towards a lean of
//! `lean_rad` from the normal, on the side it already leans to; the torque `tau0` presses the
//! tip onto the surface (it turns the probe towards the normal). From the insertion the probe
//! stands on the slope, so one way its tip trails (pulled, Theorem 4's motion and torque) and
//! the other way it leads (pushed: `v·t* > 0`), and nothing stops a push: friction can jam it
//! (`tan phi < mu`, `phi` = lean). Where the tip leaves the surface the probe is inserted again
//! along its axis. A side is done when the tip reaches its lid end, and has failed when a
//! segment jams with the tip less than `eps` further on, the tip cannot find the surface again,
//! or the distance budget runs out; the run is `complete` when both sides of every lid are done.
//! It has no registration, bisection or `W3`. Like the pulling planner, it sees only the probe's
//! sensors.

use super::exploration::Exploration;
use super::reason::Reason;
use crate::geometry::{Segment, Vec2, cross};
use crate::probe::{Face, Insertion, MotionEnd, Probe, Sensors, TraceCommand, TraceControl};

/// Samples without a tip contact after which a trace counts as having left the surface.
const LOST_SAMPLES: usize = 20;

/// A tip contact farther than `eps ×` this from the last one is a jump.
const JUMP_EPS: f64 = 4.0;

/// Most trace segments of one side.
const MAX_SEGMENTS: usize = 2000;

/// Length of one trace segment, as a multiple of `eps`: the heading is renewed after each.
/// At 2 mm `eps` and 0.1 m/s a segment lasts 0.2 s, longer than the rig's 50 ms jam window, so
/// a segment that jams can be counted as a jam.
const SEGMENT_EPS: f64 = 10.0;

/// Where along the lid, from `A0`, the probe comes down.
const INSERT_FRAC: f64 = 0.25;

/// A lean from the surface normal below this, radians, does not say which side the probe is on.
const MIN_LEAN_RAD: f64 = 0.035;

/// Most the probe is turned towards its held lean over one segment, radians.
const MAX_TURN_RAD: f64 = 0.3;

/// What the naive strategy takes from the world and the planner's configuration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NaiveSettings {
    /// The world's smoothness scale, metres: the follower's segments are [`SEGMENT_EPS`] of it.
    pub eps: f64,
    /// Height above a lid's line the probe crosses at, metres.
    pub approach_clearance_m: f64,
    /// The lean the follower holds the probe at from the surface normal, radians (the planner's
    /// `lean_rad`).
    pub lean_rad: f64,
}

/// Explore every lid with the naive strategy.
pub fn explore_naive(
    probe: &mut dyn Probe,
    lids: &[(Vec2, Vec2)],
    settings: &NaiveSettings,
) -> Exploration {
    let mut out = Exploration::empty();
    for &(a0, b0) in lids {
        let mut lid = Lid {
            probe: &mut *probe,
            out: &mut out,
            a0,
            b0,
            eps: settings.eps,
            clear: settings.approach_clearance_m,
            lean: settings.lean_rad,
        };
        let to_b = lid.side(b0);
        let to_a = lid.side(a0);
        if !(to_a && to_b) {
            out.stop_short(Reason::EndNotReached);
        }
    }
    out
}

struct Lid<'a> {
    probe: &'a mut dyn Probe,
    out: &'a mut Exploration,
    a0: Vec2,
    b0: Vec2,
    eps: f64,
    clear: f64,
    lean: f64,
}

impl Lid<'_> {
    fn note(&mut self) {
        let s = self.probe.sensors();
        let tip = s.joint_pos + s.probe_dir * self.probe.arm().probe_m;
        self.out.postures.push((s.joint_pos, tip));
    }

    /// Insert straight down a quarter of the lid from `A0` and trace towards `end`; whether the
    /// tip got there.
    fn side(&mut self, end: Vec2) -> bool {
        let l = self.probe.arm().probe_m;
        let d = (self.b0 - self.a0).normalize();
        let up = Vec2::new(-d.y, d.x);
        let mid = self.a0 + (self.b0 - self.a0) * INSERT_FRAC;
        // Rise clear of the lid's line, cross above it, and come down over the insertion point.
        let s = self.probe.sensors().clone();
        let height = |p: Vec2| (p - self.a0).dot(&up);
        let tip = s.joint_pos + s.probe_dir * l;
        let retract = if height(tip) < self.clear && s.probe_dir.dot(&up) < -1e-3 {
            (self.clear - height(tip)) / -s.probe_dir.dot(&up)
        } else {
            0.0
        };
        let cruise = l + self.clear;
        let after = s.joint_pos - s.probe_dir * retract;
        let high = after + up * (cruise - height(after)).max(0.0);
        let angle = (-up).y.atan2((-up).x);
        let above = mid + up * cruise;
        let mut ok = self.probe.move_free(retract, high, s.probe_angle()).end == MotionEnd::Limit;
        self.note();
        ok &= self.probe.move_free(0.0, above, angle).end == MotionEnd::Limit;
        self.note();
        if !ok {
            return false;
        }
        let ins = self.probe.insert(Insertion::slow(2.0 * l + self.clear));
        self.out.counters.insertions += 1;
        self.note();
        let s = self.probe.sensors().clone();
        let Some(start) = s.tip_point().filter(|_| ins.end == MotionEnd::Contact) else {
            return false;
        };
        let eps = self.eps;
        let seg = SEGMENT_EPS * eps;
        let lean = self.lean;
        let mut lines: Vec<Vec<Vec2>> = vec![vec![start]];
        let mut reached = false;
        // The way along the surface towards `end`: along the lid at first, then the surface's
        // tangent as the tip feels it, kept pointing the same way.
        let mut along = if (end - self.b0).norm() < (end - self.a0).norm() {
            d
        } else {
            -d
        };
        // The side of the surface normal the probe is held on: +1 with its tip leading (the
        // probe pushed), -1 with its tip trailing (pulled); set by the posture it meets the
        // surface in, never switched by the law.
        let mut side = 1.0;
        let radius = self.probe.arm().probe_radius_m;
        // The surface's inward normal as last felt (the lid's until the tip says otherwise).
        let mut m_prev = -up;
        let mut felt: Option<Vec2> = None;
        let mut travelled = 0.0;
        let budget = 3.0 * ((self.b0 - self.a0).norm() + l);
        // Trace in short segments; where the tip leaves the surface, insert again along the
        // probe and go on. The side ends at its lid end, when a motion is blocked (a jam), when
        // the tip cannot find the surface again, or when the distance budget is spent.
        for _ in 0..MAX_SEGMENTS {
            if travelled >= budget {
                break;
            }
            let s = self.probe.sensors().clone();
            let t = s.probe_dir;
            let from = *lines.last().unwrap().last().unwrap();
            let m = felt
                .or_else(|| felt_normal(&s, radius, along))
                .or_else(|| chord_normal(lines.last().unwrap(), t, 0.5 * seg))
                .unwrap_or(m_prev);
            m_prev = m;
            along = tangent_towards(m, along);
            let cmd = segment(t, m, along, side, lean, l, seg);
            side = cmd.side;
            let mut missing = 0usize;
            let mut last_tip = None;
            let mut last_normal = None;
            let line = lines.last_mut().unwrap();
            let out = self.probe.trace(
                TraceCommand {
                    direction: cmd.step.normalize(),
                    torque_sign: cmd.torque_sign,
                    max_distance_m: cmd.step.norm(),
                },
                &mut |s: &Sensors| match s.tip_point() {
                    Some(tip) => {
                        missing = 0;
                        last_tip = Some(tip);
                        last_normal = felt_normal(s, radius, along).or(last_normal);
                        let last = *line.last().unwrap();
                        if (tip - last).norm() > JUMP_EPS * eps {
                            // The contact jumped: the stretch between is not traced.
                            return TraceControl::Stop;
                        }
                        if (tip - last).norm() > 0.25 * eps {
                            line.push(tip);
                        }
                        // At the lid end, or just past it (the tip moved across it).
                        if Segment::new(last, tip).distance_to(end) < eps {
                            reached = true;
                            return TraceControl::Stop;
                        }
                        TraceControl::Continue
                    }
                    None => {
                        missing += 1;
                        if missing > LOST_SAMPLES {
                            TraceControl::Stop
                        } else {
                            TraceControl::Continue
                        }
                    }
                },
            );
            self.out.counters.traces += 1;
            self.note();
            travelled += out.travelled.abs();
            // A jam ends the side unless the tip got at least `eps` on before it (then the next
            // segment starts from the surface as the tip feels it there, e.g. past a corner).
            let gained = last_tip.is_some_and(|p| (p - from).norm() >= eps);
            let jammed_on = out.end == MotionEnd::Blocked && gained && missing == 0;
            if reached || !(jammed_on || matches!(out.end, MotionEnd::Stopped | MotionEnd::Limit)) {
                break;
            }
            // A trace that ended on the surface goes on from its last contact (the hold after
            // a motion unloads the tip); one that lost the surface comes down again first.
            let held = last_tip.filter(|_| missing == 0);
            felt = last_normal.filter(|_| missing == 0);
            let tip = match held.or_else(|| self.probe.sensors().tip_point()) {
                Some(t) => Some(t),
                None => {
                    // Contact lost: come down along the probe until the tip touches again.
                    let ins = self.probe.insert(Insertion::slow(l));
                    self.out.counters.insertions += 1;
                    self.note();
                    self.probe
                        .sensors()
                        .tip_point()
                        .filter(|_| ins.end == MotionEnd::Contact)
                }
            };
            let Some(tip) = tip else {
                break;
            };
            let line = lines.last_mut().unwrap();
            if (tip - *line.last().unwrap()).norm() <= JUMP_EPS * eps {
                // Found again next to where it was: the same traced stretch goes on.
                if (tip - *line.last().unwrap()).norm() > 0.25 * eps {
                    line.push(tip);
                }
            } else {
                lines.push(vec![tip]);
            }
        }
        let mut line = lines.pop().unwrap();
        self.out
            .w1
            .extend(lines.into_iter().filter(|l| l.len() >= 2));
        if reached {
            line.push(end);
        }
        if line.len() >= 2 {
            self.out.w1.push(line);
        }
        reached
    }
}

/// The surface's normal at the tip, pointing into the solid, from where on the round tip the
/// contact sits (its lateral offset): none without a tip contact or for a probe of no thickness.
/// Of two tip contacts (a concave corner) it is the one of the wall ahead, the one the motion
/// `along` drives into.
fn felt_normal(s: &Sensors, radius_m: f64, along: Vec2) -> Option<Vec2> {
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
fn chord_normal(line: &[Vec2], t: Vec2, min_m: f64) -> Option<Vec2> {
    let &tip = line.last()?;
    let back = line.iter().rev().find(|&&p| (tip - p).norm() >= min_m)?;
    let c = (tip - *back).normalize();
    let n = Vec2::new(-c.y, c.x);
    Some(if n.dot(&t) >= 0.0 { n } else { -n })
}

/// The surface's tangent at inward normal `m`, pointing the way `along` does.
fn tangent_towards(m: Vec2, along: Vec2) -> Vec2 {
    let tangent = Vec2::new(-m.y, m.x);
    if tangent.dot(&along) >= 0.0 {
        tangent
    } else {
        -tangent
    }
}

/// One segment of the follower, from the probe's direction `t` and the surface as the tip feels
/// it (inward normal `m`, tangent `along` towards the side's end).
#[derive(Debug, Clone, Copy, PartialEq)]
struct SegmentCommand {
    /// The end joint's displacement over the segment.
    step: Vec2,
    /// The torque's sense, counter-clockwise positive.
    torque_sign: f64,
    /// The side of the normal the probe is held on: +1 tip leading (pushed), -1 trailing.
    side: f64,
}

/// The segment from posture `t` on a surface (`m`, `along`): the joint goes where it would be
/// with the tip `seg` on along the tangent and the probe (length `l`) turned towards the held
/// lean `side · lean` from the normal (by at most [`MAX_TURN_RAD`]); the side is the one the
/// probe already leans to (`side` kept while it stands within [`MIN_LEAN_RAD`] of the normal).
/// The torque presses the tip onto the surface: it turns the probe towards the normal (a
/// trailing tip onto the wall it climbs, Theorem 4's torque; a leading one down onto the surface
/// ahead, the pushing twin's); standing on the normal, it turns the tip to the held side.
fn segment(
    t: Vec2,
    m: Vec2,
    along: Vec2,
    side: f64,
    lean: f64,
    l: f64,
    seg: f64,
) -> SegmentCommand {
    // The probe's lean from the normal, positive with the tip ahead.
    let psi = t.dot(&along).atan2(t.dot(&m));
    let side = if psi.abs() > MIN_LEAN_RAD {
        psi.signum()
    } else {
        side
    };
    let goal = m * lean.cos() + along * (side * lean.sin());
    let turn = cross(t, goal)
        .atan2(t.dot(&goal))
        .clamp(-MAX_TURN_RAD, MAX_TURN_RAD);
    let (c, sn) = (turn.cos(), turn.sin());
    let t_next = Vec2::new(c * t.x - sn * t.y, sn * t.x + c * t.y);
    let towards = if side * psi > MIN_LEAN_RAD {
        m
    } else {
        along * side
    };
    SegmentCommand {
        step: along * seg + (t - t_next) * l,
        torque_sign: cross(t, towards).signum(),
        side,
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
        let cmd = segment(unit(-45.0), m, along, 1.0, LEAN, L, SEG);
        assert_eq!(cmd.side, 1.0);
        assert!((cmd.step - along * SEG).norm() < 1e-12, "{:?}", cmd.step);
        // Clockwise: the leading tip turns down onto the floor.
        assert_eq!(cmd.torque_sign, -1.0);
        // Trailing 45° (pulled): the same step, the torque the other way (onto the floor).
        let cmd = segment(unit(-135.0), m, along, 1.0, LEAN, L, SEG);
        assert_eq!(cmd.side, -1.0);
        assert!((cmd.step - along * SEG).norm() < 1e-12);
        assert_eq!(cmd.torque_sign, 1.0);
    }

    #[test]
    fn a_probe_off_its_lean_is_turned_towards_it_about_the_tip() {
        let (m, along) = (v2(0.0, -1.0), v2(1.0, 0.0));
        // Leading by only 10°: the joint closes on the floor and falls back, turning the probe
        // 0.3 rad further ahead about its tip.
        let t = unit(-80.0);
        let cmd = segment(t, m, along, 1.0, LEAN, L, SEG);
        let turned = unit(-80.0 + MAX_TURN_RAD.to_degrees());
        assert!((cmd.step - (along * SEG + (t - turned) * L)).norm() < 1e-12);
        assert!(cmd.step.y < 0.0, "the joint comes down: {:?}", cmd.step);
        // Leaning 60° ahead: the joint rises and the probe stands up towards 45°.
        let cmd = segment(unit(-30.0), m, along, 1.0, LEAN, L, SEG);
        assert!(cmd.step.y > 0.0 && cmd.side == 1.0);
    }

    #[test]
    fn a_probe_on_the_normal_keeps_its_side_and_turns_the_tip_to_it() {
        let (m, along) = (v2(0.0, -1.0), v2(1.0, 0.0));
        for side in [1.0, -1.0] {
            let cmd = segment(m, m, along, side, LEAN, L, SEG);
            assert_eq!(cmd.side, side);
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
