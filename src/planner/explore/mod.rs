//! The exploration loop, as the paper's phases, read top to bottom: for each lid, its unknown
//! areas one at a time (the latest registered first, the paper's recursion) until none is left
//! or a budget runs out; for each area,
//! the `W2` test and the known closure, Theorem 1's line (or `Area(G) = 0`), the entry search
//! over the pass families, the rules before a `W3` verdict, the verdict on evidence, then the
//! infinite-loop escape or the local concave point search (bisection) and tracing with the
//! registration of what is left.
//!
//! The rules beyond the paper are files of `planner/rules/`, called through their hooks: the
//! pass families make the entry search's lines (`entry`), the fallbacks rescue a pass
//! (`entry`), an area before its verdict (`fallbacks`) or a trace (`trace`). The loop's other
//! parts are one file each: `run` (the state and its bookkeeping), `entry`, `accept` (which
//! contacts count), `bisection`, `cases` (the tracing cases as values), `trace`, `push` (the
//! pushing twin's leg), `motion` (free motion) and `evidence` (a `W3` verdict rests on motions
//! that happened).

mod accept;
mod bisection;
mod cases;
mod entry;
mod evidence;
mod fallbacks;
mod motion;
mod push;
mod run;
mod trace;

use super::area::{Area, Posture};
use super::config::PlannerConfig;
use super::exploration::Exploration;
use super::known;
use super::reason::Reason;
use super::rules::hooks::Rescue;
use super::rules::passes::{LineContext, entry_of};
use crate::geometry::{Segment, Vec2};
use crate::probe::Probe;
use bisection::Search;
use run::Run;

/// Explore every lid `(A0, B0)` with `probe`; `eps` is the world's smoothness scale.
pub fn explore(
    probe: &mut dyn Probe,
    lids: &[(Vec2, Vec2)],
    eps: f64,
    cfg: &PlannerConfig,
) -> Exploration {
    let mut run = Run::new(probe, eps, cfg);
    for &(a0, b0) in lids {
        let lid = Segment::new(a0, b0);
        let mut stack = vec![Area::lid(a0, b0)];
        let mut processed = 0;
        while let Some(area) = stack.pop() {
            if run.over_budget() || processed >= run.cfg.max_areas {
                stack.push(area);
                run.out.unknown.append(&mut stack);
                let reason = run.budget_reason().unwrap_or(Reason::BudgetAreas);
                run.out.stop_short(reason);
                break;
            }
            processed += 1;
            run.area(area, lid, &mut stack);
        }
    }
    run.finish()
}

impl Run<'_> {
    /// One unknown area, from its closure tests to tracing.
    fn area(&mut self, area: Area, lid: Segment, stack: &mut Vec<Area>) {
        self.open_chords = stack
            .iter()
            .chain(std::iter::once(&area))
            .map(|a| Segment::new(a.a, a.b))
            .collect();
        if area.closes_below(self.scale.eps) {
            self.out.w2.push([area.a, area.b]);
            self.out.counters.w2_closures += 1;
            return;
        }
        if known::joins(
            &area,
            &self.w1_axis,
            &self.out.w2,
            self.scale.eps,
            self.scale.same_m,
        ) {
            // Already traced end to end: nothing of it is unknown.
            self.out.counters.known_closures += 1;
            return;
        }
        let repeat = self.repeats(&area);
        let Some(entry) = entry_of(&area, lid) else {
            // One posture found both ends and `G` is a segment: `Area(G) = 0`, there is no way
            // in (paper 4.2.1). The verdict is geometry's: the posture that found the ends was
            // flown.
            self.w3(&area);
            return;
        };
        let ctx = LineContext {
            area: &area,
            lid,
            eps: self.scale.eps,
            entry,
            min_dive: self.cfg.lines.min_dive,
        };
        let before = self.evidence;
        let found = self.enter(&ctx);
        let first = match found.first {
            Some((p, family, rescued)) => {
                self.out.found_by.pass(family);
                if let Some(f) = rescued {
                    self.out.found_by.fallback(f);
                }
                p
            }
            // No pass entered: the rules before a `W3` verdict, then the verdict on evidence.
            None => match self.before_w3(&area, lid, &found, repeat, stack) {
                Rescue::Nothing => return self.w3_on_evidence(&area, &before),
                Rescue::Closed(_) | Rescue::Done => return,
            },
        };
        self.enter_at(&area, lid, first, repeat, stack);
    }

    /// Go on from `first`, a new point of `area` (seen `repeat` times before): the escape on
    /// repetition, else the local concave point search and tracing.
    fn enter_at(
        &mut self,
        area: &Area,
        lid: Segment,
        first: Posture,
        repeat: usize,
        stack: &mut Vec<Area>,
    ) {
        if repeat >= self.cfg.repeat_limit {
            // Infinite-loop escape: split at the new contact and go on with the halves.
            self.out.counters.escapes += 1;
            self.split(area, first, stack);
            return;
        }
        match self.bisection(area, lid, first) {
            Search::Found(d_posture, state) => {
                self.trace_from(area, lid, d_posture, state, stack);
            }
            // Back in the area is out of reach from where the tip is: the points the search
            // found there are known, and the area splits at the latest of them.
            Search::LeftArea(p) => self.split(area, p, stack),
        }
    }
}
