//! The pushing baseline of the paper's Fig. 2(a): insert at an arbitrary point, then trace both
//! ways from that first contact with the same torque law.
//!
//! For each lid `(A0, B0)`: the probe comes straight down (along the lid's inward normal) a
//! quarter of the lid from `A0` ([`INSERT_FRAC`]), not at the middle, which in a symmetric pit
//! is the local concave point from which both ways pull (the paper's Fig. 2(b)); from the first
//! contact it traces towards `B0` and then, after going back to the same insertion, towards
//! `A0`. The end joint moves along the surface as the tip feels it: first
//! along the lid, then, segment by segment, along the chord of the last contacts (a surface
//! follower), under the torque `tau = tau0 · sgn(v, t*)` of Theorem 4, which presses the tip
//! towards the side it is heading for. Nothing keeps the motion a pulling one: towards the inside
//! of a concave stretch the probe leans ahead of its joint (`v·t* > 0`) and the tip is pushed
//! into the rise, where friction can jam it. Where the tip leaves the surface, the probe is
//! inserted again along its axis and the trace goes on. A side is done when the tip reaches its
//! lid end, and has failed when a motion is blocked (a jam), the tip cannot find the surface
//! again, or the distance budget runs out; the run is `complete` when both sides of every lid
//! are done.
//! Like the pulling planner, it sees only the probe's sensors.

use super::exploration::Exploration;
use super::reason::Reason;
use crate::geometry::{Segment, Vec2, cross};
use crate::probe::{Insertion, MotionEnd, Probe, Sensors, TraceCommand, TraceControl};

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

/// Explore every lid with the naive strategy; `eps` is the world's smoothness scale.
pub fn explore_naive(
    probe: &mut dyn Probe,
    lids: &[(Vec2, Vec2)],
    eps: f64,
    approach_clearance_m: f64,
) -> Exploration {
    let mut out = Exploration::empty();
    for &(a0, b0) in lids {
        let mut lid = Lid {
            probe: &mut *probe,
            out: &mut out,
            a0,
            b0,
            eps,
            clear: approach_clearance_m,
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
        let mut lines: Vec<Vec<Vec2>> = vec![vec![start]];
        let mut reached = false;
        // The first heading is along the lid towards `end`; after that, along the surface as the
        // last contacts show it (a chord of about one segment), kept pointing the same way.
        let mut v = if (end - self.b0).norm() < (end - self.a0).norm() {
            d
        } else {
            -d
        };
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
            // The same torque law as the pulling planner: tau_paper = tau0 · sgn(v, t*)
            // (clockwise positive) → tau_code = -sgn · tau0; it presses the tip towards `end`.
            let torque_sign = -cross(v, s.probe_dir).signum();
            let mut missing = 0usize;
            let line = lines.last_mut().unwrap();
            let out = self.probe.trace(
                TraceCommand {
                    direction: v,
                    torque_sign,
                    max_distance_m: seg,
                },
                &mut |s: &Sensors| match s.tip_point() {
                    Some(tip) => {
                        missing = 0;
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
            if reached || !matches!(out.end, MotionEnd::Stopped | MotionEnd::Limit) {
                break;
            }
            let tip = match self.probe.sensors().tip_point() {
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
            // Head along the surface: the chord back over about one segment of contacts.
            let line = lines.last().unwrap();
            if let Some(back) = line.iter().rev().find(|&&p| (tip - p).norm() >= 0.5 * seg) {
                let chord = (tip - *back).normalize();
                if chord.dot(&v) > 0.0 {
                    v = chord;
                }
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
