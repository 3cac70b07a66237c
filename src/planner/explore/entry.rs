//! The entry search: insert along the candidate lines of the pass families, in order, until one
//! finds a new point of the area. Each pass returns an outcome value; nothing is left behind in
//! the loop's state.

use super::super::area::{Area, Posture};
use super::super::config::{Fallback, PassFamily};
use super::super::known;
use super::super::rules::passes::{Acceptance, LineContext, PassLine, candidate_lines};
use super::super::rules::{felt_graze, reinsert};
use super::Run;
use super::motion::lid_up;
use crate::geometry::{Segment, Vec2, angle_of};
use crate::probe::Probe as _;
use crate::probe::{Face, Insertion, MotionEnd};

/// What one pass found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum PassOutcome {
    /// Only the tip touched, and the touch held.
    Tip(Posture),
    /// The tip touched but the touch did not hold (it slipped off an edge or a grazed face): the
    /// point is the tip's end, as far as known.
    Grazed(Posture),
    /// The probe's side touched (the pass ended on it, or the line could not be flown).
    Side(Posture),
    /// Nothing was touched.
    Miss,
    /// The pass did not happen as commanded: the free move to its start did not get there, or
    /// the insertion timed out or was blocked touching nothing (how it ended). Not evidence that
    /// the area is out of reach.
    MotionFailed(MotionEnd),
}

/// What the entry search found.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(super) struct EntryResult {
    /// The first accepted tip contact, the family of its line, and the fallback inside the
    /// pass that found it (`reinsert` or `felt-graze`), if one did.
    pub first: Option<(Posture, PassFamily, Option<Fallback>)>,
    /// The first tip contact that did not enter the area but lay on its chord's middle half.
    pub flush: Option<Posture>,
    /// The first tip contact refused only because its line passed close by an end, on the
    /// traced face going on straight past that end (`straight-on` enters there).
    pub straight: Option<(Posture, PassLine)>,
}

impl Run<'_> {
    /// Try the lines of the configured families in order; stop at the first accepted contact
    /// or when a budget runs out.
    pub(super) fn enter(&mut self, ctx: &LineContext) -> EntryResult {
        let area = ctx.area;
        let mut found = EntryResult::default();
        for line in candidate_lines(&self.cfg.passes, ctx, &self.cfg.rules) {
            if self.answered(area, &line) {
                // The sensed contour already says where this insertion would stop: a line
                // answered, evidence as good as one flown.
                self.out.counters.answered_lines += 1;
                self.evidence.record(None);
                continue;
            }
            let (outcome, rescued) = match self.pass(ctx.lid, &line) {
                // A lid end is known: a contact there is nothing new, whatever the line.
                (PassOutcome::Tip(p) | PassOutcome::Grazed(p) | PassOutcome::Side(p), _)
                    if self
                        .scale
                        .at_a_lid_end(ctx.lid, p.surface.unwrap_or(p.contact)) =>
                {
                    (PassOutcome::Miss, None)
                }
                o => o,
            };
            if let PassOutcome::Tip(p) = outcome
                && found.flush.is_none()
                && self.scale.on_chord_middle(area, p.contact)
            {
                found.flush = Some(p);
            }
            match outcome {
                PassOutcome::Tip(p) if self.scale.accepts(area, &line, p.contact, [false; 2]) => {
                    found.first = Some((p, line.family, rescued));
                    break;
                }
                PassOutcome::Tip(p) => {
                    if found.straight.is_none()
                        && self.cfg.uses(Fallback::StraightOn)
                        && self.straight_on(area, &line, p.contact)
                    {
                        found.straight = Some((p, line));
                    }
                }
                PassOutcome::Grazed(_)
                | PassOutcome::Side(_)
                | PassOutcome::Miss
                | PassOutcome::MotionFailed(_) => {}
            }
            // A touch on the chord that shuts the area: no other line can find a way in.
            if found
                .flush
                .is_some_and(|p| self.scale.shuts(area, p.contact))
            {
                break;
            }
            if self.over_budget() {
                break;
            }
        }
        found
    }

    /// Whether the tip contact `p` of `line`, refused by [`Scale::accepts`], would enter `area`
    /// where the known contour (`W1` and the ends of the chords closed as `W2`) runs straight
    /// through an end towards it (`straight-on`).
    ///
    /// [`Scale::accepts`]: super::accept::Scale::accepts
    fn straight_on(&self, area: &Area, line: &PassLine, p: Vec2) -> bool {
        let k = &self.cfg.rules.straight_on;
        let (reach, tol) = (k.reach_eps * self.scale.eps, k.tol_eps * self.scale.eps);
        let known: Vec<Vec2> = (self.w1_axis.iter().flatten().copied())
            .chain(self.out.w2.iter().flatten().copied())
            .collect();
        let straight = |end| known::straight_through(&known, end, p, reach, tol);
        let through = [straight(area.a), straight(area.b)];
        through != [false; 2] && self.scale.accepts(area, line, p, through)
    }

    /// Whether `line` is one whose outcome the sensed contour already gives (a line whose contact
    /// counts only beyond the chord and that meets traced surface before it).
    fn answered(&self, area: &Area, line: &PassLine) -> bool {
        line.accept == Acceptance::BeyondChord
            && known::blocked_before(
                line.on_lid,
                line.direction(),
                Segment::new(area.a, area.b),
                &self.w1_axis,
                self.scale.chord_tol_m + self.scale.same_m,
            )
    }

    /// One pass: move above the lid on the line and insert (again, if the touch did not last
    /// and `reinsert` is on; then feel for the face, if `felt-graze` is on). Also which of
    /// those fallbacks made the outcome, if one did.
    pub(super) fn pass(
        &mut self,
        lid: Segment,
        line: &PassLine,
    ) -> (PassOutcome, Option<Fallback>) {
        let l = self.probe_m();
        let dir = line.direction();
        let dive = -dir.dot(&lid_up(lid));
        let reach = self.cfg.motion.insert_reach_probes * l;
        if dive < self.cfg.lines.min_dive {
            // A line that barely crosses the lid would lay the probe along the shoulders.
            return (self.side_or_miss(), None);
        }
        // Start with the tip `approach_clearance_m` above the lid's line.
        let joint = line.on_lid - dir * (l + self.cfg.approach_clearance_m / dive);
        if let Err(end) = self.go_to(lid, joint, angle_of(dir)) {
            // The pass never started: what the probe touches is where the free move stopped
            // (often where the last motion left it), not a point of this line.
            self.evidence.record(Some(end));
            return (PassOutcome::MotionFailed(end), None);
        }
        // Fly fast where the tip keeps `slow_zone_m` clear of all it knows of.
        let s = self.probe.sensors();
        let (from, to) = self.clear_span(lid, s.joint_pos + s.probe_dir * l, s.probe_dir, reach);
        let first = self.probe.insert(Insertion::approach(from, to, reach));
        let (ins, reinserted) = if self.cfg.uses(Fallback::Reinsert) {
            reinsert(&mut self.probe, first, reach, &self.cfg.rules.reinsert)
        } else {
            (first, false)
        };
        let rescued = reinserted.then_some(Fallback::Reinsert);
        if ins.end != MotionEnd::Contact {
            let outcome = match ins.end {
                MotionEnd::Timeout | MotionEnd::Blocked => self.failed_or_side(ins.end),
                _ => {
                    self.evidence.record(None);
                    self.side_or_miss()
                }
            };
            return (outcome, rescued);
        }
        self.evidence.record(None);
        let s = self.probe.sensors();
        if !s.in_contact() {
            let at_tip = Posture::new(s.joint_pos, s.joint_pos + s.probe_dir * l);
            if self.cfg.uses(Fallback::FeltGraze)
                && let Some(touch) = felt_graze(&mut self.probe, at_tip)
            {
                return (PassOutcome::Tip(touch), Some(Fallback::FeltGraze));
            }
            return (PassOutcome::Grazed(at_tip), rescued);
        }
        match Posture::tip_alone(s) {
            Some(tip) => (PassOutcome::Tip(tip), rescued),
            None => (self.side_or_miss(), rescued),
        }
    }

    /// A motion of a pass failed (it ended `end`): the side contact it ended on, if any (that is
    /// a touch of the surface, as [`Self::side_or_miss`]), else a failed pass. Either way the
    /// pass counts in the evidence, as failed unless it touched.
    fn failed_or_side(&mut self, end: MotionEnd) -> PassOutcome {
        let outcome = match self.side_or_miss() {
            PassOutcome::Miss => PassOutcome::MotionFailed(end),
            side => side,
        };
        let failed = matches!(outcome, PassOutcome::MotionFailed(_));
        self.evidence.record(failed.then_some(end));
        outcome
    }

    /// The side contact nearest the tip, as the probe stands, if any.
    fn side_or_miss(&self) -> PassOutcome {
        let s = self.probe.sensors();
        s.contacts
            .iter()
            .filter(|c| c.face != Face::Tip)
            .max_by(|a, b| a.s_m.total_cmp(&b.s_m))
            .map_or(PassOutcome::Miss, |c| {
                PassOutcome::Side(Posture::sensed(s, c))
            })
    }
}
