//! `tip-rotation`: the paper's second posture (Definition 1) for an area whose two ends one probe
//! posture found, made by turning the probe about its tip before `Area(G) = 0` is believed.

use super::super::area::{Area, Destination, Posture};
use super::super::config::PassFamily;
use super::super::reason::Reason;
use super::super::regions::one_posture;
use super::Run;
use super::entry::PassOutcome;
use super::fallbacks::Rescue;
use super::motion::{Line, Touch, free_side_turn};
use super::passes::{Acceptance, Entry, PassLine};
use crate::geometry::{Segment, angle_of, turned};
use crate::probe::{Face, Insertion, MotionEnd, Probe as _, Sensors};

impl Run<'_> {
    /// Before `Area(G) = 0` is believed for an area whose two ends one posture found (its tip on
    /// one, its side along the other; [`one_posture`]): the second posture by turning the probe
    /// about its tip ([`Run::second_posture`]), and the Theorem 1 line of the `G` the two
    /// postures bound (or its stand-in when the lid misses `G ∩ V`), flown as a pass.
    /// `Entered` with the contact that line found between the ends; `Nothing` when no posture
    /// found both ends, when the probe cannot turn (it met the surface turning: `Area(G) = 0`,
    /// the verdict stands), or when the line finds nothing new or cannot be flown; `Undecided`
    /// when the motions that should have turned the probe timed out or were blocked touching
    /// nothing (or a budget ran out before it turned).
    pub(super) fn tip_rotation(&mut self, area: &Area, lid: Segment) -> Rescue {
        let Some(end) = one_posture(area, self.probe_m(), self.scale.eps) else {
            return Rescue::Nothing;
        };
        let q = match self.second_posture(area, lid, end) {
            Ok(Some(q)) => q,
            Ok(None) => return Rescue::Nothing,
            Err(reason) => return Rescue::Undecided(reason),
        };
        let rotated = match end {
            Destination::A => Area {
                posture_a: Some(q),
                ..*area
            },
            Destination::B => Area {
                posture_b: Some(q),
                ..*area
            },
        };
        let Some(entry) = super::theorem1_entry(&rotated, lid) else {
            return Rescue::Nothing;
        };
        let (family, pass) = match entry {
            Entry::Theorem1(p) => (PassFamily::Theorem1, p),
            Entry::GvMiss(p) => (PassFamily::GvMiss, p),
        };
        let line = PassLine {
            family,
            on_lid: pass.on_lid,
            aim: pass.aim,
            accept: Acceptance::BetweenEnds,
        };
        // A line the arm cannot fly leaves the first posture's `Area(G) = 0` standing: that
        // verdict rests on the posture flown, not on this line.
        match self.pass(lid, &line).0 {
            PassOutcome::Tip(p)
                if self.scale.accepts(area, &line, p.contact)
                    && !self.scale.at_a_lid_end(lid, p.surface.unwrap_or(p.contact)) =>
            {
                Rescue::Entered(p)
            }
            _ => Rescue::Nothing,
        }
    }

    /// Turn the probe whose tip found `area`'s end `end` about that tip, the joint to the free
    /// side of the chord so its side lifts off the other end, through
    /// `trace.tip_rotation_turns_rad`: the posture at the widest turn whose tip landed on the
    /// end again, touching nothing else. `Ok(None)` when the probe could not turn at all (or
    /// not get back on the end) because it met the surface; `Err(reason)` when the motions that
    /// should have turned it failed as motions (timed out or blocked touching nothing) or a
    /// budget ran out before it turned. The paper rotates until contact; here each
    /// step backs the tip off `motion.reapproach_back_m`, moves the joint round the arc to the
    /// next turn and inserts again, and the first step that meets anything, or whose tip lands
    /// elsewhere, ends it.
    fn second_posture(
        &mut self,
        area: &Area,
        lid: Segment,
        end: Destination,
    ) -> Result<Option<Posture>, Reason> {
        let before = self.evidence;
        let l = self.probe_m();
        let p = self.end_posture(area, end);
        let t0 = (p.contact - p.joint).normalize();
        let side = free_side_turn(area, p, l);
        // Back on the end along the posture's own line, or, where that line's probe meets the
        // other end on the way in (a round probe passes it within its radius), along the line
        // of the first turn.
        let turns = self.cfg.trace.tip_rotation_turns_rad.clone();
        let back = self.cfg.motion.reapproach_back_m;
        let mut entered = None;
        for turn in std::iter::once(0.0).chain(turns.first().copied()) {
            let line = if turn == 0.0 { Line::Own } else { Line::Turned };
            let t = turned(t0, side * turn);
            // A turned posture the arm cannot take is no turn to try.
            if turn != 0.0 && !self.within_reach(p.contact - t * (l + back)) {
                continue;
            }
            if let Some(q) = self.reapproach(lid, p, t, line, Touch::MustHold) {
                entered = Some((q, turn));
                break;
            }
        }
        let tol = self.cfg.motion.reapproach_tol_eps * self.scale.eps;
        // Whether the probe rests against the surface anywhere but on the end it turns about.
        let elsewhere = |s: &Sensors| {
            s.contacts
                .iter()
                .any(|c| c.face != Face::Tip || (s.contact_point(c) - p.contact).norm() >= tol)
        };
        let Some((mut second, first)) = entered else {
            // Met the surface getting back on the end: it cannot turn there.
            if elsewhere(self.probe.sensors()) {
                return Ok(None);
            }
            return match self.evidence.since(&before).drive_failure() {
                Some(reason) => Err(reason),
                None => Ok(None),
            };
        };
        // A pose: end-joint position and probe angle.
        let at = |turn: f64| {
            let t = turned(t0, side * turn);
            (p.contact - t * (l + back), angle_of(t))
        };
        let backed_off = |s: &Sensors| (s.joint_pos - s.probe_dir * back, s.probe_angle());
        // Each turn the tip landed on the end at, from the line the probe came in on: the pose
        // it was inserted from and the pose `back` behind where the tip landed.
        let mut reached = vec![(first, backed_off(self.probe.sensors()))];
        let mut inserted_from = vec![at(first)];
        // Where a failed step left the probe: `None` at the last turn reached, `Some(None)`
        // stopped on the way to the next, `Some(Some(pose))` inserted from `pose` and landed
        // elsewhere.
        let mut failed = None;
        // Why no turn was made, when it was a failed motion or a budget, not the surface.
        let mut not_turned: Option<Reason> = None;
        for turn in turns.into_iter().filter(|&t| t > first) {
            if self.over_budget() {
                not_turned = self.budget_reason();
                break;
            }
            let from = at(turn);
            if !self.within_reach(from.0) {
                // The arm's geometry ends the turn here: it cannot take the next posture.
                break;
            }
            let moved = self.probe.move_free(back, from.0, from.1).end;
            self.evidence
                .record(matches!(moved, MotionEnd::Timeout | MotionEnd::Blocked).then_some(moved));
            if moved != MotionEnd::Limit {
                // A turn that stopped against the surface could not turn; one that stopped
                // touching nothing is a failed motion.
                let touching = elsewhere(self.probe.sensors());
                if matches!(moved, MotionEnd::Timeout | MotionEnd::Blocked) && !touching {
                    not_turned = self.evidence.since(&before).drive_failure();
                }
                failed = Some(None);
                break;
            }
            let ins = self.probe.insert(Insertion::slow(back + tol));
            let s = self.probe.sensors();
            let stuck = matches!(ins.end, MotionEnd::Timeout | MotionEnd::Blocked);
            self.evidence
                .record((stuck && !s.in_contact()).then_some(ins.end));
            let only_tip = s.contacts.iter().all(|c| c.face == Face::Tip);
            match Posture::tip(s) {
                Some(q) if only_tip && (q.contact - p.contact).norm() < tol => {
                    second = q;
                    reached.push((turn, backed_off(s)));
                    inserted_from.push(from);
                }
                _ => {
                    if stuck && !s.in_contact() {
                        not_turned = self.evidence.since(&before).drive_failure();
                    }
                    failed = Some(Some(from));
                    break;
                }
            }
        }
        // Turn back to the line the probe came in on, which it can leave by (the rotated probe
        // may have no way out along its own axis), over the same path reversed: out along the
        // axis to the pose the tip was inserted from, then round to the pose behind the turn
        // before. Any other way back cuts the arc and may drive the tip or the side into the
        // surface. A touch on the way back is no failed motion of the search; a motion that
        // times out or is blocked is.
        let mut way_back = Vec::new();
        if let Some(Some(from)) = failed {
            way_back.push(from);
        }
        way_back.push(reached[reached.len() - 1].1);
        for i in (1..reached.len()).rev() {
            way_back.push(inserted_from[i]);
            way_back.push(reached[i - 1].1);
        }
        for (joint, angle) in way_back {
            let home = self.probe.move_free(0.0, joint, angle).end;
            self.evidence
                .record(matches!(home, MotionEnd::Timeout | MotionEnd::Blocked).then_some(home));
            if home != MotionEnd::Limit {
                break;
            }
        }
        let turned_by = reached[reached.len() - 1].0;
        if turned_by == 0.0 {
            if let Some(reason) = not_turned {
                return Err(reason);
            }
            self.out.counters.tip_rotations_blocked += 1;
            return Ok(None);
        }
        self.out.counters.tip_rotations += 1;
        Ok(Some(second))
    }
}
