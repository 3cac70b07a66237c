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
//! so that the tip moves one segment along the tangent while the probe turns towards `lean_rad`
//! from the tangent (the angle between the probe and the way it moves, as the planner's lean is
//! from the joint's velocity), on the side of the normal it already leans to; the torque `tau0`
//! presses the tip onto the surface (it turns the probe towards the normal). From the insertion
//! the probe stands on the slope, so one way its tip trails (pulled, Theorem 4's motion and
//! torque) and the other way it leads (pushed: `v·t* > 0`), and nothing stops a push: friction
//! can jam it (`tan phi < mu`, `phi` = `90° − lean` from the normal on a straight stretch). Where
//! the tip leaves the surface the probe is inserted again along its axis. A side is done when the tip reaches its lid end, and has failed when a
//! segment jams with the tip less than `eps` further on, the tip cannot find the surface again,
//! or the distance budget runs out; the run is `complete` when both sides of every lid are done.
//! It has no registration, bisection or `W3`. Like the pulling planner, it sees only the probe's
//! sensors.

use super::exploration::Exploration;
use super::follower::{
    SEGMENT_EPS, chord_normal, felt_normal, lean_side, segment, tangent_towards,
};
use super::reason::Reason;
use crate::geometry::{Segment, Vec2};
use crate::probe::{Insertion, MotionEnd, Probe, Sensors, TraceControl};

/// Samples without a tip contact after which a trace counts as having left the surface.
const LOST_SAMPLES: usize = 20;

/// A tip contact farther than `eps ×` this from the last one is a jump.
const JUMP_EPS: f64 = 4.0;

/// Most trace segments of one side.
const MAX_SEGMENTS: usize = 2000;

/// Where along the lid, from `A0`, the probe comes down.
const INSERT_FRAC: f64 = 0.25;

/// What the naive strategy takes from the world and the planner's configuration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NaiveSettings {
    /// The world's smoothness scale, metres: the follower's segments are [`SEGMENT_EPS`] of it.
    pub eps: f64,
    /// Height above a lid's line the probe crosses at, metres.
    pub approach_clearance_m: f64,
    /// The angle the follower holds the probe at from the surface's tangent, radians (the
    /// planner's `lean_rad`).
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
        // probe pushed), -1 with its tip trailing (pulled); the side it leans to when a segment
        // starts, kept while it stands on the normal (`lean_side`).
        let mut side = 1.0;
        let radius = self.probe.arm().probe_radius_m;
        // The surface's inward normal as last felt (the lid's until the tip says otherwise).
        let mut m_prev = -up;
        let mut felt: Option<Vec2> = None;
        let mut travelled = 0.0;
        let budget = 3.0 * ((self.b0 - self.a0).norm() + l);
        // Trace in short segments; where the tip leaves the surface, insert again along the
        // probe and go on. The side ends at its lid end, when a segment jams before the tip got
        // `eps` on, when the tip cannot find the surface again, or when the distance budget is
        // spent.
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
            side = lean_side(t, m, along, side);
            let cmd = segment(t, m, along, side, lean, l, seg);
            let mut missing = 0usize;
            let mut last_tip = None;
            let mut last_normal = None;
            let line = lines.last_mut().unwrap();
            let mut watch = |s: &Sensors| match s.tip_point() {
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
            };
            let flown = cmd.fly(&mut *self.probe, f64::INFINITY, &mut watch);
            self.out.counters.traces += flown.pieces as u64;
            travelled += flown.spent_m;
            let end_of = flown.end;
            self.note();
            // A jam ends the side unless the tip got at least `eps` on before it (then the next
            // segment starts from the surface as the tip feels it there, e.g. past a corner).
            let gained = last_tip.is_some_and(|p| (p - from).norm() >= eps);
            let jammed_on = end_of == MotionEnd::Blocked && gained && missing == 0;
            if reached || !(jammed_on || matches!(end_of, MotionEnd::Stopped | MotionEnd::Limit)) {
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
