//! The exploration loop, as the paper's phases: for each unknown area (widest first), the `W2`
//! test and the known closure, the entry search (Theorem 1's pass, then the configured pass
//! families), the fallbacks before a `W3` verdict, the infinite-loop escape, the bisection
//! search, and tracing with registration of what is left. Every run ends: budgets stop it as
//! incomplete.
//!
//! Each part is one file: [`passes`] (the pass-line families, pure), `entry` (running them),
//! `accept` (which contacts count), `bisection`, `cases` (the tracing cases as values),
//! `trace` (tracing legs), `fallbacks`, `rotation` (the turn about the tip for a one-posture
//! area), `motion` (free motion), `evidence` (a `W3` verdict rests on motions that happened) and
//! `counted` (the probe wrapper that counts every primitive).

mod accept;
mod bisection;
mod cases;
mod entry;
mod evidence;
mod fallbacks;
mod motion;
mod push;
mod trace;

use super::area::{Area, Posture};
use super::config::{AreaOrder, Fallback, PlannerConfig};
use super::counted::CountingProbe;
use super::exploration::{Exploration, FoundBy};
use super::known;
use super::reason::Reason;
use super::rules::hooks::Rescue;
use super::rules::passes::{LineContext, entry_of};
use crate::geometry::{Segment, Vec2};
use crate::probe::Probe;
use accept::Scale;
use bisection::Search;
use evidence::Evidence;

/// The state of one exploration.
pub(super) struct Run<'a> {
    probe: CountingProbe<'a>,
    cfg: PlannerConfig,
    scale: Scale,
    out: Exploration,
    /// Areas seen so far, by their ends, with how often each came back.
    seen: Vec<(Vec2, Vec2, usize)>,
    /// The pass lines and re-approaches flown so far, and how many failed as motions.
    evidence: Evidence,
    /// `W1` as the planner plans with it: the traced contact points on the probe's axis
    /// (`out.w1` holds the same contacts on the probe's surface).
    w1_axis: Vec<Vec<Vec2>>,
    /// The chords of the areas open when the current one was taken up (it included).
    open_chords: Vec<Segment>,
}

/// Explore every lid `(A0, B0)` with `probe`; `eps` is the world's smoothness scale.
pub fn explore(
    probe: &mut dyn Probe,
    lids: &[(Vec2, Vec2)],
    eps: f64,
    cfg: &PlannerConfig,
) -> Exploration {
    let mut out = Exploration::empty();
    out.found_by = FoundBy::zero(&cfg.passes, &cfg.fallbacks);
    let radius = probe.arm().probe_radius_m;
    let mut run = Run {
        probe: CountingProbe::new(probe),
        cfg: cfg.clone(),
        scale: Scale::new(cfg, eps, radius),
        out,
        seen: Vec::new(),
        evidence: Evidence::default(),
        w1_axis: Vec::new(),
        open_chords: Vec::new(),
    };
    for &(a0, b0) in lids {
        let lid = Segment::new(a0, b0);
        let mut stack = vec![Area::lid(a0, b0)];
        let mut processed = 0;
        while let Some(area) = run.next_area(&mut stack) {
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
    let mut out = run.out;
    let c = run.probe.counts;
    out.counters.insertions = c.insertions;
    out.counters.swings = c.swings;
    out.counters.traces = c.traces;
    out.counters.primitives = c.primitives;
    out.counters.timeouts = c.timeouts;
    out.counters.motion_failures = run.evidence.failures();
    out.postures = std::mem::take(&mut run.probe.postures);
    out.time = run.probe.time;
    out
}

/// Remove and return the widest area (by chord), the latest registered among equals.
fn pop_widest(stack: &mut Vec<Area>) -> Option<Area> {
    let i = (0..stack.len()).rev().max_by(|&i, &j| {
        stack[i]
            .width()
            .partial_cmp(&stack[j].width())
            .unwrap_or(std::cmp::Ordering::Equal)
            .then(i.cmp(&j))
    })?;
    Some(stack.remove(i))
}

impl Run<'_> {
    fn probe_m(&self) -> f64 {
        self.probe.arm().probe_m
    }

    fn over_budget(&self) -> bool {
        self.budget_reason().is_some()
    }

    /// The primitive or simulated-time budget that has run out, if one has.
    fn budget_reason(&self) -> Option<Reason> {
        if self.probe.counts.primitives as usize >= self.cfg.max_primitives {
            Some(Reason::BudgetPrimitives)
        } else if self.probe.sensors().time_s >= self.cfg.max_sim_time_s {
            Some(Reason::BudgetSimTime)
        } else {
            None
        }
    }

    fn next_area(&self, stack: &mut Vec<Area>) -> Option<Area> {
        match self.cfg.area_order {
            AreaOrder::Widest => pop_widest(stack),
            AreaOrder::Latest => stack.pop(),
        }
    }

    /// How often an area with these ends has come up before.
    fn repeats(&mut self, area: &Area) -> usize {
        let tol = self.scale.same_m;
        for e in &mut self.seen {
            if (e.0 - area.a).norm() < tol && (e.1 - area.b).norm() < tol {
                e.2 += 1;
                return e.2;
            }
        }
        self.seen.push((area.a, area.b, 0));
        0
    }

    fn push_area(&mut self, area: Area, stack: &mut Vec<Area>) {
        // The registration rule orders the ends along the contour, which is what keeps the
        // orientation. The joints are not re-tested against `V` here: a joint near the chord's
        // line (a probe lying along a wall) gives that test no reliable sign.
        self.out.counters.areas_registered += 1;
        self.out.registered.push(area);
        stack.push(area);
    }

    fn w3(&mut self, area: &Area) {
        self.out.w3.push([area.a, area.b]);
        self.out.counters.w3_verdicts += 1;
    }

    /// No pass or fallback entered `area`: `W3` if the motions flown for it since `before`
    /// happened (the evidence rule) and no budget cut the search short; otherwise the area stays
    /// unknown and the run is incomplete for that reason.
    fn w3_on_evidence(&mut self, area: &Area, before: &Evidence) {
        let lacking = self
            .evidence
            .since(before)
            .lacking()
            .or_else(|| self.budget_reason());
        match lacking {
            None => self.w3(area),
            Some(reason) => self.undecided(area, reason),
        }
    }

    /// Leave `area` unknown: nothing flown decides it, for `reason`.
    fn undecided(&mut self, area: &Area, reason: Reason) {
        self.out.unknown.push(*area);
        self.out.counters.undecided += 1;
        self.out.stop_short(reason);
    }

    /// Record `p` as a known point of the contour: in the planner's own (axis) contour, and in
    /// `W1` when it was sensed on the surface (a felt touch's is where its blocked turn sensed it).
    fn know_point(&mut self, p: Posture) {
        self.w1_axis.push(vec![p.contact]);
        if let Some(on_surface) = p.surface {
            self.out.w1.push(vec![on_surface]);
        }
    }

    /// Split `area` at `p` (a new known point) and queue both halves.
    fn split(&mut self, area: &Area, p: Posture, stack: &mut Vec<Area>) {
        self.know_point(p);
        let (l, r) = area.split(p);
        self.push_area(r, stack);
        self.push_area(l, stack);
    }

    /// The stretch of the tip's line from `tip` along `dir` (at most `max_m`) that keeps
    /// `motion.slow_zone_m` clear of everything known on `lid`'s side ([`known::clear_span`]): the
    /// traced contour, the lid's ends, and the chords of the areas open, closed or verified.
    fn clear_span(&self, lid: Segment, tip: Vec2, dir: Vec2, max_m: f64) -> (f64, f64) {
        let closed = self.out.w2.iter().chain(&self.out.w3);
        let chords: Vec<Segment> = self
            .open_chords
            .iter()
            .copied()
            .chain(closed.map(|c| Segment::new(c[0], c[1])))
            .collect();
        let known = known::KnownEdges {
            w1: &self.w1_axis,
            points: &[lid.a, lid.b],
            chords: &chords,
        };
        known::clear_span(tip, dir, max_m, self.cfg.motion.slow_zone_m, known)
    }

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
            // One posture found both ends and `G` is a segment: unless the probe turns about
            // its tip to a second posture that enters the area, `Area(G) = 0` and there is no
            // other way in (paper 4.2.1). The verdict is geometry's when the turn was not tried
            // or the probe met the surface turning; when the turn's motions failed it is none.
            match self.rotated_entry(&area, lid, stack) {
                Rescue::Entered(p) => self.enter_at(&area, lid, p, repeat, stack),
                Rescue::Undecided(reason) => self.undecided(&area, reason),
                Rescue::Closed(_) | Rescue::Done | Rescue::Nothing => self.w3(&area),
            }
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
            None => {
                let mut entered = None;
                for f in self.cfg.fallbacks.clone() {
                    match self.rescue(f, &area, lid, &found, stack) {
                        Rescue::Nothing => continue,
                        Rescue::Closed(_) | Rescue::Done => {
                            self.out.found_by.fallback(f);
                            return;
                        }
                        Rescue::Entered(p) => {
                            self.out.found_by.fallback(f);
                            entered = Some(p);
                            break;
                        }
                        Rescue::Undecided(reason) => {
                            self.undecided(&area, reason);
                            return;
                        }
                    }
                }
                let Some(p) = entered else {
                    self.w3_on_evidence(&area, &before);
                    return;
                };
                p
            }
        };
        self.enter_at(&area, lid, first, repeat, stack);
    }

    /// `tip-rotation` where `Area(G) = 0` (when it is in use): `Entered` with the point its
    /// line found, `Undecided` when its motions failed, else `Nothing`.
    fn rotated_entry(&mut self, area: &Area, lid: Segment, stack: &mut Vec<Area>) -> Rescue {
        if !self.cfg.uses(Fallback::TipRotation) {
            return Rescue::Nothing;
        }
        let r = self.tip_rotation(area, lid, stack);
        if matches!(r, Rescue::Entered(_)) {
            self.out.found_by.fallback(Fallback::TipRotation);
        }
        r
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
