//! The state of one exploration and its bookkeeping: the counting probe, the sensed sets as
//! they grow, the areas seen, the evidence; how an area is queued, split, closed, verified or
//! left undecided; the budgets; and the stretch of a line clear of all the run knows.

use super::super::area::{Area, Posture};
use super::super::config::PlannerConfig;
use super::super::counted::CountingProbe;
use super::super::exploration::{Exploration, FoundBy};
use super::super::known;
use super::super::reason::Reason;
use super::accept::Scale;
use super::evidence::Evidence;
use crate::geometry::{Segment, Vec2};
use crate::probe::Probe;

/// The state of one exploration.
pub(super) struct Run<'a> {
    pub(super) probe: CountingProbe<'a>,
    pub(super) cfg: PlannerConfig,
    pub(super) scale: Scale,
    pub(super) out: Exploration,
    /// Areas seen so far, by their ends, with how often each came back.
    seen: Vec<(Vec2, Vec2, usize)>,
    /// The pass lines and re-approaches flown so far, and how many failed as motions.
    pub(super) evidence: Evidence,
    /// `W1` as the planner plans with it: the traced contact points on the probe's axis
    /// (`out.w1` holds the same contacts on the probe's surface).
    pub(super) w1_axis: Vec<Vec<Vec2>>,
    /// The chords of the areas open when the current one was taken up (it included).
    pub(super) open_chords: Vec<Segment>,
}

impl<'a> Run<'a> {
    /// A run on `probe` with nothing known yet.
    pub(super) fn new(probe: &'a mut dyn Probe, eps: f64, cfg: &PlannerConfig) -> Run<'a> {
        let mut out = Exploration::empty();
        out.found_by = FoundBy::zero(&cfg.passes, &cfg.fallbacks);
        let radius = probe.arm().probe_radius_m;
        Run {
            probe: CountingProbe::new(probe),
            cfg: cfg.clone(),
            scale: Scale::new(cfg, eps, radius),
            out,
            seen: Vec::new(),
            evidence: Evidence::default(),
            w1_axis: Vec::new(),
            open_chords: Vec::new(),
        }
    }

    /// The exploration, with the probe's counts and times.
    pub(super) fn finish(mut self) -> Exploration {
        let mut out = self.out;
        let c = self.probe.counts;
        out.counters.insertions = c.insertions;
        out.counters.swings = c.swings;
        out.counters.traces = c.traces;
        out.counters.primitives = c.primitives;
        out.counters.timeouts = c.timeouts;
        out.counters.motion_failures = self.evidence.failures();
        out.postures = std::mem::take(&mut self.probe.postures);
        out.time = self.probe.time;
        out
    }

    pub(super) fn probe_m(&self) -> f64 {
        self.probe.arm().probe_m
    }

    pub(super) fn over_budget(&self) -> bool {
        self.budget_reason().is_some()
    }

    /// The primitive or simulated-time budget that has run out, if one has.
    pub(super) fn budget_reason(&self) -> Option<Reason> {
        if self.probe.counts.primitives as usize >= self.cfg.max_primitives {
            Some(Reason::BudgetPrimitives)
        } else if self.probe.sensors().time_s >= self.cfg.max_sim_time_s {
            Some(Reason::BudgetSimTime)
        } else {
            None
        }
    }

    /// How often an area with these ends has come up before.
    pub(super) fn repeats(&mut self, area: &Area) -> usize {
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

    pub(super) fn push_area(&mut self, area: Area, stack: &mut Vec<Area>) {
        // The registration rule orders the ends along the contour, which is what keeps the
        // orientation. The joints are not re-tested against `V` here: a joint near the chord's
        // line (a probe lying along a wall) gives that test no reliable sign.
        self.out.counters.areas_registered += 1;
        self.out.registered.push(area);
        stack.push(area);
    }

    pub(super) fn w3(&mut self, area: &Area) {
        self.out.w3.push([area.a, area.b]);
        self.out.counters.w3_verdicts += 1;
    }

    /// No pass or fallback entered `area`: `W3` if the motions flown for it since `before`
    /// happened (the evidence rule) and no budget cut the search short; otherwise the area stays
    /// unknown and the run is incomplete for that reason.
    pub(super) fn w3_on_evidence(&mut self, area: &Area, before: &Evidence) {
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
    pub(super) fn undecided(&mut self, area: &Area, reason: Reason) {
        self.out.unknown.push(*area);
        self.out.counters.undecided += 1;
        self.out.stop_short(reason);
    }

    /// Record `p` as a known point of the contour: in the planner's own (axis) contour, and in
    /// `W1` when it was sensed on the surface (a felt touch's is where its blocked turn sensed it).
    pub(super) fn know_point(&mut self, p: Posture) {
        self.w1_axis.push(vec![p.contact]);
        if let Some(on_surface) = p.surface {
            self.out.w1.push(vec![on_surface]);
        }
    }

    /// Split `area` at `p` (a new known point) and queue both halves.
    pub(super) fn split(&mut self, area: &Area, p: Posture, stack: &mut Vec<Area>) {
        self.know_point(p);
        let (l, r) = area.split(p);
        self.push_area(r, stack);
        self.push_area(l, stack);
    }

    /// The stretch of the tip's line from `tip` along `dir` (at most `max_m`) that keeps
    /// `motion.slow_zone_m` clear of everything known on `lid`'s side ([`known::clear_span`]): the
    /// traced contour, the lid's ends, and the chords of the areas open, closed or verified.
    pub(super) fn clear_span(&self, lid: Segment, tip: Vec2, dir: Vec2, max_m: f64) -> (f64, f64) {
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
}
