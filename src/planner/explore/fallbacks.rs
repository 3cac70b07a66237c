//! The fallbacks' hook before a `W3` verdict: the motions the loop lends them ([`AreaMotions`],
//! the [`Motions`] of one area) and the dispatch that tries the fallbacks in use, in the
//! configured order. The rules themselves are files of `planner/rules/`.

use super::super::area::Area;
use super::super::area::Posture;
use super::super::config::Fallback;
use super::super::reason::Reason;
use super::super::rules::hooks::{Motions, Rescue, Retry};
use super::super::rules::passes::PassLine;
use super::super::rules::{end_traces, flush_close, straight_on};
use super::Run;
use super::cases::Leg;
use super::entry::{EntryResult, PassOutcome};
use crate::geometry::Segment;

/// One area's motions, as the fallbacks may fly them.
pub(super) struct AreaMotions<'r, 'a> {
    pub run: &'r mut Run<'a>,
    pub lid: Segment,
    pub stack: &'r mut Vec<Area>,
    /// How many times the area was seen before (the escape's count).
    pub repeat: usize,
}

impl Motions for AreaMotions<'_, '_> {
    fn budget(&self) -> Option<Reason> {
        self.run.budget_reason()
    }

    fn trace_from_end(&mut self, area: &Area, retry: Retry) -> Option<bool> {
        let run = &mut *self.run;
        let start = run.reapproach(self.lid, retry.from, retry.t, retry.line, retry.touch)?;
        let choice = retry.direction.choice(run.cfg.lean_rad, start);
        run.out.counters.end_traces += 1;
        Some(run.trace_leg(area, self.lid, start, choice, self.stack, Leg::FromEnd))
    }

    fn enter_by(&mut self, area: &Area, line: &PassLine, p: Posture) -> bool {
        let run = &mut *self.run;
        let tol = run.cfg.motion.reapproach_tol_eps * run.scale.eps;
        match run.pass(self.lid, line).0 {
            PassOutcome::Tip(q) if (q.contact - p.contact).norm() < tol => {
                run.enter_at(area, self.lid, q, self.repeat, self.stack);
                true
            }
            _ => false,
        }
    }
}

impl Run<'_> {
    /// The fallbacks in use, in the configured order, on an area no pass entered: the first
    /// that does not return `Nothing` ends the search (and counts in `found_by`).
    pub(super) fn before_w3(
        &mut self,
        area: &Area,
        lid: Segment,
        entry: &EntryResult,
        repeat: usize,
        stack: &mut Vec<Area>,
    ) -> Rescue {
        for f in self.cfg.fallbacks.clone() {
            match self.rescue(f, area, lid, entry, repeat, stack) {
                Rescue::Nothing => continue,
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
        repeat: usize,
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
                    repeat,
                };
                end_traces(&mut m, area, probe_m, &k)
            }
            Fallback::StraightOn => {
                let mut m = AreaMotions {
                    run: self,
                    lid,
                    stack,
                    repeat,
                };
                straight_on(&mut m, area, entry.straight)
            }
        };
        if let Rescue::Closed(p) = rescue {
            self.know_point(p);
            self.out.w2.push([area.a, area.b]);
        }
        rescue
    }
}
