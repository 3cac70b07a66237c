//! Free motion: getting clear of the surface, crossing `F` above the lid, and re-approaching a
//! known point (the ways between the sensing motions, which sense nothing and push nothing).

use super::super::area::{Area, Destination, Posture};
use super::super::rules::hooks::{Line, Touch};
use super::Run;
use crate::geometry::{Segment, Vec2, angle_of, unit};
use crate::probe::Probe as _;
use crate::probe::{Insertion, MotionEnd};

/// The lid's outward normal (towards `F`).
pub(super) fn lid_up(lid: Segment) -> Vec2 {
    let d = (lid.b - lid.a).normalize();
    Vec2::new(-d.y, d.x)
}

impl Run<'_> {
    /// The posture that found the area's end towards `dest` (a stand-in above an initial lid's
    /// end).
    pub(super) fn end_posture(&self, area: &Area, dest: Destination) -> Posture {
        area.end_posture(dest, self.probe_m())
    }

    /// Move through `F` to put the end joint at `joint` with the probe at `angle`, the probe wholly
    /// above the lid's line at both ends: back out along the probe until the tip clears the lid
    /// line, rise until no turn can bring the tip below it, cross, turn, and come down. Everything
    /// strictly above the lid's line is in `F` (the lid is an edge of the convex hull). `Err`
    /// with how the first motion that did not get where it was sent ended.
    pub(super) fn go_to(&mut self, lid: Segment, joint: Vec2, angle: f64) -> Result<(), MotionEnd> {
        let l = self.probe_m();
        let clear = self.cfg.approach_clearance_m;
        let up = lid_up(lid);
        let height = |p: Vec2| (p - lid.a).dot(&up);
        let mut failed = None;
        // The get-clear ladder: retract along the probe until the tip is above the lid's line,
        // then rise along the lid's normal. A probe left lying almost flat after a trace may have
        // no room behind it, or its tip on a wall a rise drags it along: then rise without
        // retracting, or back off by the clearance first, whichever is free. A probe that
        // points up or lies flat cannot lift its tip by retracting; if its tip touches, a rise
        // would drag it along what it touches, so it backs off first (a pull: the tip trails),
        // and no rung repeats the one before it. When every rung fails with the joint under a lip
        // at a lid end, it moves into the lid's column first (`rise_through_the_column`).
        let mut rungs: Vec<f64> = Vec::new();
        for attempt in 0..self.cfg.motion.get_clear_tries {
            let s = self.probe.sensors().clone();
            let tip = s.joint_pos + s.probe_dir * l;
            if height(tip) >= clear && height(s.joint_pos) >= l + clear {
                break;
            }
            if attempt == 0 {
                let sink = s.probe_dir.dot(&up);
                rungs = ladder(sink, clear - height(tip), s.tip().is_some(), clear);
            }
            let retract = rungs[attempt.min(rungs.len() - 1)];
            let after = s.joint_pos - s.probe_dir * retract;
            let high = after + up * (l + clear - height(after)).max(0.0);
            let end = self.probe.move_through(retract, high, s.probe_angle()).end;
            // Only the last rung's failure counts: a later one may succeed.
            failed = (end != MotionEnd::Limit).then_some(end);
            if failed.is_none() {
                break;
            }
        }
        if failed.is_some()
            && let Some(moved) = self.rise_through_the_column(lid)
        {
            // Even a move that ended on a touch has taken the joint some way out from under the
            // lip: the next free move starts from there.
            failed = moved.err();
            self.out.counters.column_rungs += 1;
        }
        // A posture below the lid's line is entered along its own axis, from the point of that
        // axis where the tip is `clear` above the lid's line: the line a sensed posture lay on
        // leads back out of the pit, where a drop along the lid's normal may meet a slanted wall.
        let t = unit(angle);
        let sink = t.dot(&up);
        let entry = if height(joint + t * l) < clear && sink < -1e-3 {
            joint - t * ((height(joint + t * l) - clear) / sink)
        } else {
            joint
        };
        let now = self.probe.sensors().joint_pos;
        let cruise = (l + clear).max(height(now));
        let over = entry + up * (cruise - height(entry)).max(0.0);
        if !(self.within_reach(over) && self.within_reach(entry)) {
            // A probe lying nearly along the lid enters from far out along its axis: where the
            // arm cannot reach, the posture cannot be approached this way (nothing is flown).
            return Err(failed.unwrap_or(MotionEnd::Stopped));
        }
        let mut moved = |end: MotionEnd| {
            if end != MotionEnd::Limit {
                failed.get_or_insert(end);
            }
        };
        // The waypoints above the lid are passed, not rested at. The arm rests where a leg below
        // the lid's line starts (it must come down the posture's own axis, which may run close
        // to a wall) and at the goal, where a sensing motion starts.
        moved(self.probe.cruise(over, angle).end);
        if (entry - joint).norm() > 1e-9 {
            moved(self.probe.move_free(0.0, entry, angle).end);
        }
        moved(self.probe.move_free(0.0, joint, angle).end);
        failed.map_or(Ok(()), Err)
    }

    /// The get-clear ladder's last rung, for an end joint below the lid's line within
    /// `approach_clearance_m` of a lid end's column or outside it, where the ladder failed: a
    /// joint that a trace left under a lip at the lid's end can neither retract nor rise past
    /// the lip. Move it along the lid until it is `approach_clearance_m` inside the column, the
    /// probe's angle kept, then rise until the probe is clear above the lid's line. `None` when
    /// the joint is not there; `Ok` when both moves got there, else how the first that did not
    /// ended.
    fn rise_through_the_column(&mut self, lid: Segment) -> Option<Result<(), MotionEnd>> {
        let l = self.probe_m();
        let clear = self.cfg.approach_clearance_m;
        let up = lid_up(lid);
        let along = (lid.b - lid.a).normalize();
        let s = self.probe.sensors().clone();
        let height = (s.joint_pos - lid.a).dot(&up);
        let x = (s.joint_pos - lid.a).dot(&along);
        let inside = x.clamp(clear, (lid.length() - clear).max(clear));
        if height >= 0.0 || (inside - x).abs() < 1e-9 {
            return None;
        }
        let shifted = s.joint_pos + along * (inside - x);
        let angle = s.probe_angle();
        let end = self.probe.move_through(0.0, shifted, angle).end;
        if end != MotionEnd::Limit {
            return Some(Err(end));
        }
        let high = shifted + up * (l + clear - height);
        Some(match self.probe.move_through(0.0, high, angle).end {
            MotionEnd::Limit => Ok(()),
            end => Err(end),
        })
    }

    /// Put the tip back on the point of posture `d` with the probe along `t`: through `F` to
    /// just behind it, then insert. `None` if the way is blocked or the tip lands elsewhere.
    pub(super) fn reapproach(
        &mut self,
        lid: Segment,
        d: Posture,
        t: Vec2,
        line: Line,
        touch: Touch,
    ) -> Option<Posture> {
        if !(t.x.is_finite() && t.y.is_finite()) {
            // No line: the posture's contact was at its joint (the probe's base touched), so
            // `contact - joint` has no direction to come back along.
            return None;
        }
        let l = self.probe_m();
        let clear = self.cfg.approach_clearance_m;
        let m = &self.cfg.motion;
        let tol = m.reapproach_tol_eps * self.scale.eps;
        let up = lid_up(lid);
        // Start `reapproach_back_m` behind the point on the probe's line. A line the probe has
        // not lain on may meet the surface anywhere below the lid: start where the tip is
        // `clear` above the lid's line and insert all the way.
        let sink = -t.dot(&up);
        let depth = (lid.a - d.contact).dot(&up);
        let back = if line == Line::Turned && sink > 1e-3 {
            m.reapproach_back_m.max((depth + clear) / sink)
        } else {
            m.reapproach_back_m
        };
        if let Err(end) = self.go_to(lid, d.contact - t * (l + back), angle_of(t)) {
            self.evidence.record(Some(end));
            return None;
        }
        let ins = self.probe.insert(Insertion::slow(back + tol));
        let s = self.probe.sensors();
        let stuck = matches!(ins.end, MotionEnd::Timeout | MotionEnd::Blocked) && !s.in_contact();
        self.evidence.record(stuck.then_some(ins.end));
        let s = self.probe.sensors();
        if touch == Touch::MayGraze && ins.end == MotionEnd::Contact && !s.in_contact() {
            // The tip met the face at a grazing angle and slid off the preload: it is back at
            // the point, and the tracing torque will press it there.
            let tip = s.joint_pos + s.probe_dir * l;
            return ((tip - d.contact).norm() < tol).then_some(Posture {
                joint: s.joint_pos,
                ..d
            });
        }
        Posture::tip_alone(s).filter(|tip| (tip.contact - d.contact).norm() < tol)
    }
}

/// The get-clear ladder's retracts, in the order tried: a probe pointing down (`sink`, its
/// direction's component along the lid's upward normal, below 0) first retracts until its tip
/// is `below_m` higher; one that points up or lies flat cannot lift its tip that way, and if the
/// tip touches, it backs off `clear_m` first rather than drag the tip in a rise. Then a rise
/// without retracting, then a back-off by `clear_m`.
fn ladder(sink: f64, below_m: f64, tip_touches: bool, clear_m: f64) -> Vec<f64> {
    let first = if sink < -1e-3 {
        Some((below_m / -sink).max(0.0))
    } else {
        tip_touches.then_some(clear_m)
    };
    first.into_iter().chain([0.0, clear_m]).collect()
}

impl Run<'_> {
    /// Whether the arm can put its end joint at `joint` (1 mm inside its reach either way).
    pub(super) fn within_reach(&self, joint: Vec2) -> bool {
        let arm = self.probe.arm();
        let r = (joint - arm.base).norm();
        let margin = 1e-3;
        r <= arm.link1_m + arm.link2_m - margin && r >= (arm.link1_m - arm.link2_m).abs() + margin
    }
}

#[cfg(test)]
mod tests {
    use super::ladder;

    #[test]
    fn a_probe_pointing_down_retracts_its_tip_above_the_lid_first() {
        // Pointing straight down with the tip 3 cm below where it must be: retract 3 cm.
        let r = ladder(-1.0, 0.03, true, 0.01);
        assert_eq!(r, vec![0.03, 0.0, 0.01]);
    }

    #[test]
    fn a_touching_tip_that_cannot_retract_upwards_backs_off_before_any_rise() {
        // Pointing up (or flat) with the tip on a wall: back off, then rise, never two rises.
        assert_eq!(ladder(0.5, 0.03, true, 0.01), vec![0.01, 0.0, 0.01]);
        assert_eq!(ladder(0.0, 0.03, true, 0.01), vec![0.01, 0.0, 0.01]);
        // A free tip rises at once.
        assert_eq!(ladder(0.5, 0.03, false, 0.01), vec![0.0, 0.01]);
        for r in [
            ladder(0.5, 0.03, true, 0.01),
            ladder(0.5, 0.03, false, 0.01),
        ] {
            assert!(r.windows(2).all(|w| w[0] != w[1]), "{r:?} repeats a rung");
        }
    }
}
