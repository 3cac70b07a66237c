//! The fallbacks' hook before a `W3` verdict: the motions the loop lends them ([`AreaMotions`],
//! the [`Motions`] of one area) and the dispatch that tries the fallbacks in use, in the
//! configured order. The rules themselves are files of `planner/rules/`.

use super::super::area::{Area, Posture};
use super::super::config::Fallback;
use super::super::reason::Reason;
use super::super::rules::hooks::{Line, Motions, Rescue, Retry, Touch};
use super::super::rules::passes::PassLine;
use super::super::rules::{end_traces, flush_close, tip_rotation};
use super::Run;
use super::cases::Leg;
use super::entry::{EntryResult, PassOutcome};
use super::evidence::Evidence;
use crate::geometry::{Segment, Vec2};
use crate::probe::{MotionEnd, Probe};

/// One area's motions, as the fallbacks may fly them.
pub(super) struct AreaMotions<'r, 'a> {
    pub run: &'r mut Run<'a>,
    pub lid: Segment,
    pub stack: &'r mut Vec<Area>,
}

impl Motions for AreaMotions<'_, '_> {
    type Mark = Evidence;

    fn probe(&mut self) -> &mut dyn Probe {
        &mut self.run.probe
    }

    fn eps(&self) -> f64 {
        self.run.scale.eps
    }

    fn mark(&self) -> Evidence {
        self.run.evidence
    }

    fn flown(&mut self, failed: Option<MotionEnd>) {
        self.run.evidence.record(failed);
    }

    fn drive_failure_since(&self, mark: Evidence) -> Option<Reason> {
        self.run.evidence.since(&mark).drive_failure()
    }

    fn budget(&self) -> Option<Reason> {
        self.run.budget_reason()
    }

    fn within_reach(&self, joint: Vec2) -> bool {
        self.run.within_reach(joint)
    }

    fn reapproach(&mut self, p: Posture, t: Vec2, line: Line, touch: Touch) -> Option<Posture> {
        self.run.reapproach(self.lid, p, t, line, touch)
    }

    fn enters(&mut self, area: &Area, line: &PassLine) -> Option<Posture> {
        let scale = self.run.scale;
        match self.run.pass(self.lid, line).0 {
            PassOutcome::Tip(p)
                if scale.accepts(area, line, p.contact)
                    && !scale.at_a_lid_end(self.lid, p.surface.unwrap_or(p.contact)) =>
            {
                Some(p)
            }
            _ => None,
        }
    }

    fn trace_from_end(&mut self, area: &Area, retry: Retry) -> Option<bool> {
        let run = &mut *self.run;
        let start = run.reapproach(self.lid, retry.from, retry.t, retry.line, retry.touch)?;
        let choice = retry.direction.choice(run.cfg.lean_rad, start);
        run.out.counters.end_traces += 1;
        Some(run.trace_leg(area, self.lid, start, choice, self.stack, Leg::FromEnd))
    }

    fn count_tip_rotation(&mut self, turned: bool) {
        let c = &mut self.run.out.counters;
        if turned {
            c.tip_rotations += 1;
        } else {
            c.tip_rotations_blocked += 1;
        }
    }
}

impl Run<'_> {
    /// The fallbacks in use, in the configured order, on an area no pass entered: the first
    /// that does not return `Nothing` ends the search (and counts in `found_by`, unless it left
    /// the area undecided).
    pub(super) fn before_w3(
        &mut self,
        area: &Area,
        lid: Segment,
        entry: &EntryResult,
        stack: &mut Vec<Area>,
    ) -> Rescue {
        for f in self.cfg.fallbacks.clone() {
            match self.rescue(f, area, lid, entry, stack) {
                Rescue::Nothing => continue,
                Rescue::Undecided(reason) => return Rescue::Undecided(reason),
                r => {
                    self.out.found_by.fallback(f);
                    return r;
                }
            }
        }
        Rescue::Nothing
    }

    /// Run the fallback `f` on an area the passes did not enter (`Nothing` for those that act
    /// inside a pass or a trace). A `Closed` area is closed here: its touch joins `W1`, the area
    /// `W2`.
    fn rescue(
        &mut self,
        f: Fallback,
        area: &Area,
        lid: Segment,
        entry: &EntryResult,
        stack: &mut Vec<Area>,
    ) -> Rescue {
        let rescue = match f {
            Fallback::Reinsert
            | Fallback::FeltGraze
            | Fallback::TiltedRetry
            | Fallback::WallHug => Rescue::Nothing,
            Fallback::FlushClose => {
                let scale = self.scale;
                flush_close(area, entry.flush, scale.eps, |p| scale.shuts(area, p))
            }
            Fallback::EndTraces => {
                let (k, probe_m) = (self.cfg.rules.end_traces.clone(), self.probe_m());
                let mut m = AreaMotions {
                    run: self,
                    lid,
                    stack,
                };
                end_traces(&mut m, area, probe_m, &k)
            }
            Fallback::TipRotation => self.tip_rotation(area, lid, stack),
        };
        if let Rescue::Closed(p) = rescue {
            self.know_point(p);
            self.out.w2.push([area.a, area.b]);
        }
        rescue
    }

    /// `tip-rotation` on `area`, its motions lent through [`AreaMotions`].
    pub(super) fn tip_rotation(
        &mut self,
        area: &Area,
        lid: Segment,
        stack: &mut Vec<Area>,
    ) -> Rescue {
        let k = self.cfg.rules.tip_rotation.clone();
        let back = self.cfg.motion.reapproach_back_m;
        let tol = self.cfg.motion.reapproach_tol_eps * self.scale.eps;
        let mut m = AreaMotions {
            run: self,
            lid,
            stack,
        };
        tip_rotation(&mut m, area, lid, &k, back, tol)
    }
}
