//! The exploration loop: areas widest first; for each, the `W2` test and the known closure, the
//! initial passes (Theorem 1's, then further lines and traces from the area's ends before a
//! `W3` verdict), the bisection search, tracing towards `A` and `B` with registration of what
//! is left, and the infinite-loop escape. Every run ends: budgets stop it as incomplete.

use super::area::{Area, Destination, Posture, v_side};
use super::known;
use super::regions::{GRegion, InitialPass, g_region, initial_pass, swing_limits};
use super::tracing::{FinalState, TraceChoice, final_state, pulling_directions, tracing_plan};
use crate::geometry::{Segment, Vec2, angle_of, cross, unit};
use crate::probe::{MotionEnd, Probe, Sensors, TraceCommand, TraceControl, Turn};
use serde::{Deserialize, Serialize};

/// The planner's parameters; lengths derive from the world's `eps` unless set.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PlannerConfig {
    /// Lean of the tracing direction from `-t*`, radians (inside `K`, so `v·t* = -cos(lean)`).
    pub lean_rad: f64,
    /// Most swing–divide–insert rounds of one bisection search.
    pub max_bisections: usize,
    /// Convergence of the bisection: the tip moved less than `eps ×` this, fraction.
    pub converge_eps_frac: f64,
    /// A contact point within `eps ×` this of an earlier one is "the same point", fraction.
    pub same_point_eps_frac: f64,
    /// How many times an area may come back before the escape splits it.
    pub repeat_limit: usize,
    /// The tip starts an insertion this far above the lid, metres.
    pub approach_clearance_m: f64,
    /// Most areas processed in one run.
    pub max_areas: usize,
    /// Most primitive motions in one run.
    pub max_primitives: usize,
    /// Simulated-time budget of one run, seconds.
    pub max_sim_time_s: f64,
}

impl Default for PlannerConfig {
    fn default() -> Self {
        PlannerConfig {
            lean_rad: std::f64::consts::FRAC_PI_4,
            max_bisections: 12,
            converge_eps_frac: 0.25,
            same_point_eps_frac: 0.5,
            repeat_limit: 2,
            approach_clearance_m: 0.01,
            max_areas: 400,
            max_primitives: 6000,
            max_sim_time_s: 7200.0,
        }
    }
}

/// How a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Status {
    /// No unknown area is left.
    Complete,
    /// A budget ran out with areas left.
    Incomplete,
}

/// The per-run counters of the algorithm's parts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct PlannerCounters {
    /// Insertions.
    pub insertions: u64,
    /// Swings.
    pub swings: u64,
    /// Tracing motions.
    pub traces: u64,
    /// Infinite-loop escapes.
    pub escapes: u64,
    /// Areas registered (beyond the initial lids).
    pub areas_registered: u64,
    /// Tracing Case 1 (reached `P_fin`).
    pub case1: u64,
    /// Case 2-1 (jump inside the area).
    pub case2_1: u64,
    /// Case 2-2 (jump outside the area).
    pub case2_2: u64,
    /// Case 2-3 (left into free space).
    pub case2_3: u64,
    /// Case 3 (`v·t > 0`).
    pub case3: u64,
    /// Case 4 (no motion along `v`).
    pub case4: u64,
    /// Areas closed as `W2`.
    pub w2_closures: u64,
    /// Areas verified non-reachable (`W3`).
    pub w3_verdicts: u64,
    /// Areas split at a point the probe's side touched when no pass reached them with the tip.
    pub side_splits: u64,
    /// Areas dropped because earlier traces already join their ends (see [`super::known`]).
    pub known_closures: u64,
    /// Tracing motions tried again with the probe tilted after the tip lifted off at once.
    pub tilted_retries: u64,
    /// Tracing motions from an end of an area that no pass reached, before a `W3` verdict.
    pub end_traces: u64,
}

/// The planner's output: only what it sensed and decided.
#[derive(Debug, Clone, PartialEq)]
pub struct Exploration {
    /// How it ended.
    pub status: Status,
    /// `W1`: polylines of sensed tip contact points.
    pub w1: Vec<Vec<Vec2>>,
    /// `W2`: areas closed by their chord.
    pub w2: Vec<[Vec2; 2]>,
    /// `W3`: areas verified non-reachable.
    pub w3: Vec<[Vec2; 2]>,
    /// Every area registered, in order.
    pub registered: Vec<Area>,
    /// Areas still unknown when it stopped.
    pub unknown: Vec<Area>,
    /// `(end joint, tip)` at the end of each primitive.
    pub postures: Vec<(Vec2, Vec2)>,
    /// The counters.
    pub counters: PlannerCounters,
}

impl Exploration {
    /// Nothing sensed yet: `complete` until a budget says otherwise.
    pub fn empty() -> Exploration {
        Exploration {
            status: Status::Complete,
            w1: Vec::new(),
            w2: Vec::new(),
            w3: Vec::new(),
            registered: Vec::new(),
            unknown: Vec::new(),
            postures: Vec::new(),
            counters: PlannerCounters::default(),
        }
    }
}

/// Smallest sine of the angle between an insertion line and the lid for a pass to be tried.
const MIN_PASS_DIVE: f64 = 0.1;

/// Further insertions of a pass whose first touch did not last.
const PASS_REINSERTS: usize = 2;

/// Lid fractions of the fan of passes tried before a `W3` verdict.
const FAN_LID: [f64; 3] = [0.1, 0.5, 0.9];

/// Chord fractions (from `A`) the fan aims at.
const FAN_CHORD: [f64; 3] = [0.15, 0.5, 0.85];

/// Turning steps of a pivot pass line, each moving its far end by this many `eps`.
const PIVOT_STEP_EPS: f64 = 0.75;

/// Distances of the pivot points from each end along the chord, in `eps` (at most a quarter
/// of the chord).
const PIVOT_EPS: [f64; 3] = [1.0, 2.0, 4.0];

/// Turns of the pivot pass lines about each end, in steps.
const PIVOT_STEPS: [f64; 6] = [1.0, 2.0, 3.0, 5.0, 8.0, 13.0];

/// Largest turn of a pivot pass line, radians.
const PIVOT_MAX_RAD: f64 = 0.5;

/// Most Case 2-1 continuations of one tracing motion.
const MAX_CONTINUATIONS: usize = 50;

/// Turns of a posture's line about its contact for the traces from an area's ends, radians.
const END_TRACE_TURNS_RAD: [f64; 3] = [0.0, 0.05, 0.1];

/// A re-approach starts with the tip this far behind the point, metres.
const REAPPROACH_BACK_M: f64 = 0.005;

/// Which line a re-approach comes in on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Line {
    /// The line of the posture that found the point.
    Own,
    /// Another line through the point.
    Turned,
}

/// What a re-approach accepts as being back on the point.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Touch {
    /// A tip contact that holds.
    MustHold,
    /// Also a touch that did not hold (a face met at a grazing angle).
    MayGraze,
}

/// Which tracing motion of a leg this is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Leg {
    /// The first, from the local concave point.
    First,
    /// The retry with the probe tilted along the pulling direction, after a lift-off at once.
    Tilted,
    /// The `n`-th continuation after a Case 2-1 jump.
    Continued(usize),
    /// From an end of an area no pass reached, towards the other end.
    FromEnd,
}

struct Run<'a> {
    probe: &'a mut dyn Probe,
    cfg: PlannerConfig,
    eps: f64,
    out: Exploration,
    primitives: usize,
    seen: Vec<(Vec2, Vec2, usize)>,
    /// The last pass's touch that did not hold (a face met at a grazing angle), if any.
    grazed: Option<Posture>,
}

/// Explore every lid `(A0, B0)` with `probe`; `eps` is the world's smoothness scale.
pub fn explore(
    probe: &mut dyn Probe,
    lids: &[(Vec2, Vec2)],
    eps: f64,
    cfg: &PlannerConfig,
) -> Exploration {
    let mut run = Run {
        probe,
        cfg: *cfg,
        eps,
        out: Exploration::empty(),
        primitives: 0,
        seen: Vec::new(),
        grazed: None,
    };
    for &(a0, b0) in lids {
        let lid = Segment::new(a0, b0);
        let mut stack = vec![Area::lid(a0, b0)];
        let mut processed = 0;
        // Widest area first: the large unknown stretches are explored before the budget can
        // go into a corner that keeps splitting into slivers (ties: the latest registered).
        while let Some(area) = pop_widest(&mut stack) {
            if run.over_budget() || processed >= run.cfg.max_areas {
                stack.push(area);
                run.out.unknown.append(&mut stack);
                run.out.status = Status::Incomplete;
                break;
            }
            processed += 1;
            run.area(area, lid, &mut stack);
        }
    }
    run.out
}

/// `v` turned by `a` radians, counter-clockwise positive.
fn turned(v: Vec2, a: f64) -> Vec2 {
    let (sin, cos) = a.sin_cos();
    Vec2::new(v.x * cos - v.y * sin, v.x * sin + v.y * cos)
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
    fn over_budget(&self) -> bool {
        self.primitives >= self.cfg.max_primitives
            || self.probe.sensors().time_s >= self.cfg.max_sim_time_s
    }

    fn note(&mut self) {
        self.primitives += 1;
        let s = self.probe.sensors();
        let tip = s.joint_pos + s.probe_dir * self.probe.arm().probe_m;
        self.out.postures.push((s.joint_pos, tip));
    }

    fn tip_point(s: &Sensors) -> Option<Vec2> {
        s.tip().map(|t| s.point_at(t.s_m))
    }

    fn same(&self, p: Vec2, q: Vec2) -> bool {
        (p - q).norm() < self.cfg.same_point_eps_frac * self.eps
    }

    /// How often an area with these ends has come up before.
    fn repeats(&mut self, area: &Area) -> usize {
        let tol = self.cfg.same_point_eps_frac * self.eps;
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

    fn area(&mut self, area: Area, lid: Segment, stack: &mut Vec<Area>) {
        if area.closes_below(self.eps) {
            self.out.w2.push([area.a, area.b]);
            self.out.counters.w2_closures += 1;
            return;
        }
        let end_tol = self.cfg.same_point_eps_frac * self.eps;
        if known::joins(&area, &self.out.w1, &self.out.w2, self.eps, end_tol) {
            // Already traced end to end: nothing of it is unknown.
            self.out.counters.known_closures += 1;
            return;
        }
        let repeat = self.repeats(&area);
        let pass = match (initial_pass(&area, lid), g_region(&area)) {
            (Some(p), _) => p,
            (None, GRegion::Segment) => {
                // Area(G) = 0: no other way in (paper 4.2.1).
                self.out.w3.push([area.a, area.b]);
                self.out.counters.w3_verdicts += 1;
                return;
            }
            (None, _) => {
                // The lid misses G ∩ V (the postures leave it barely above the lid): aim at the
                // middle of AB from the lid point nearest to it, and let the passes decide.
                let mid = (area.a + area.b) * 0.5;
                InitialPass {
                    on_lid: lid.closest_point(mid),
                    aim: mid,
                }
            }
        };
        // Theorem 1 aims at the middle of AB; if the pass only finds an end again, aim at the
        // quarter points along AB before calling the area non-reachable.
        // Beyond Theorem 1's line, lines from other points of the lid towards AB's middle: a
        // contact they find counts only if it lies beyond the chord (on Int(AB)).
        let mid = (area.a + area.b) * 0.5;
        let mut tries: Vec<(Vec2, Vec2, bool)> = vec![
            (pass.on_lid, pass.aim, true),
            (pass.on_lid, area.a + (area.b - area.a) * 0.25, true),
            (pass.on_lid, area.a + (area.b - area.a) * 0.75, true),
        ];
        for f in [0.2, 0.5, 0.8] {
            tries.push((lid.at(f), mid, false));
        }
        // Last, straight in from two lid points (what a lid's own area needs when its middle
        // pass fails: its quarter and middle aims lie on the lid itself).
        let down = {
            let d = (lid.b - lid.a).normalize();
            Vec2::new(d.y, -d.x)
        };
        for f in [0.35, 0.65] {
            tries.push((lid.at(f), lid.at(f) + down, false));
        }
        // And straight in above the area's own chord (a chord lying along the lid's line, as a
        // stretch of contour next to a lid end does, leaves no other line steep enough).
        for g in [0.25, 0.5, 0.75] {
            let above = lid.closest_point(area.a + (area.b - area.a) * g);
            tries.push((above, above + down, false));
        }
        // Before a W3 verdict: a fan of lines from across the lid through points all along AB
        // (a pocket behind a corner is often reachable only on a narrow band of lines).
        for f in FAN_LID {
            for g in FAN_CHORD {
                tries.push((lid.at(f), area.a + (area.b - area.a) * g, false));
            }
        }
        // Last, lines turned about a point of the chord next to each end: behind a corner that
        // stopped a probe (its tip on one end, its side on the corner at the other), they reach
        // past where that probe could.
        tries.extend(
            self.pivot_tries(&area, lid)
                .into_iter()
                .map(|(o, a)| (o, a, false)),
        );
        let mut first = None;
        let mut side_hit = None;
        let mut grazed = None;
        for (on_lid, aim, theorem) in tries {
            if (aim - on_lid).norm() < 1e-9 {
                continue;
            }
            let dir = (aim - on_lid).normalize();
            // A contact counts only if it is a new point: not the same point as either end
            // (otherwise a split there, or the escape's, would hand back the same area).
            let clear_of_ends = |p: &Posture| {
                (p.contact - area.a).norm() > end_tol && (p.contact - area.b).norm() > end_tol
            };
            match self.pass(lid, on_lid, dir) {
                Some(p)
                    if clear_of_ends(&p)
                        && (self.crossed_chord(&area, (on_lid, dir), p.contact)
                            || (theorem && self.between_ends(&area, p.contact))) =>
                {
                    first = Some(p);
                    break;
                }
                Some(_) => {}
                None => {
                    if grazed.is_none()
                        && let Some(p) = self.grazed
                        && clear_of_ends(&p)
                        && (self.crossed_chord(&area, (on_lid, dir), p.contact)
                            || (theorem && self.between_ends(&area, p.contact)))
                    {
                        grazed = Some(p);
                    }
                    // The probe's side met the area's own contour: a sensed point of it.
                    if side_hit.is_none()
                        && let Some(p) = self.side_contact()
                        && clear_of_ends(&p)
                        && self.crossed_chord(&area, (on_lid, dir), p.contact)
                    {
                        side_hit = Some(p);
                    }
                }
            }
            if self.over_budget() {
                break;
            }
        }
        // Last resort for a lid's own area, which has no postures to trace from: a pass whose
        // touch did not hold, on a face every line meets at a grazing angle. The tracing torque
        // can hold what the insertion could not.
        let lid_area = area.posture_a.is_none() && area.posture_b.is_none();
        let first = first.or(if side_hit.is_none() && lid_area {
            grazed
        } else {
            None
        });
        let Some(first) = first else {
            if let Some(p) = side_hit {
                // No tip reached the area, but the probe's side touched its contour: that point
                // is known (W1) and splits the area in two smaller ones.
                self.out.counters.side_splits += 1;
                self.out.w1.push(vec![p.contact]);
                let (l, r) = area.split(p);
                self.push_area(r, stack);
                self.push_area(l, stack);
                return;
            }
            if self.trace_from_ends(&area, lid, stack) {
                return;
            }
            self.out.w3.push([area.a, area.b]);
            self.out.counters.w3_verdicts += 1;
            return;
        };
        if repeat >= self.cfg.repeat_limit {
            // Infinite-loop escape: split at the new contact and go on with the halves.
            self.out.counters.escapes += 1;
            self.out.w1.push(vec![first.contact]);
            let (l, r) = area.split(first);
            self.push_area(r, stack);
            self.push_area(l, stack);
            return;
        }
        let (d_posture, state) = self.bisection(&area, first);
        self.trace_from(&area, lid, d_posture, state, stack);
    }

    /// The posture that found the area's end towards `dest`; an initial lid's ends have none, so
    /// a posture straight above the end (in `F`) stands in for it.
    fn end_posture(&self, area: &Area, dest: Destination) -> Posture {
        let (end, p) = match dest {
            Destination::A => (area.a, area.posture_a),
            Destination::B => (area.b, area.posture_b),
        };
        p.unwrap_or_else(|| {
            let d = (area.b - area.a).normalize();
            let up = Vec2::new(-d.y, d.x);
            Posture {
                joint: end + up * self.probe.arm().probe_m,
                contact: end,
            }
        })
    }

    /// Move through `F` to put the end joint at `joint` with the probe at `angle`, the probe wholly
    /// above the lid's line at both ends: back out along the probe until the tip clears the lid
    /// line, rise until no turn can bring the tip below it, cross, turn, and come down. Everything
    /// strictly above the lid's line is in `F` (the lid is an edge of the convex hull).
    fn go_to(&mut self, lid: Segment, joint: Vec2, angle: f64) -> bool {
        let l = self.probe.arm().probe_m;
        let clear = self.cfg.approach_clearance_m;
        let d = (lid.b - lid.a).normalize();
        let up = Vec2::new(-d.y, d.x);
        let height = |p: Vec2| (p - lid.a).dot(&up);
        let mut ok = true;
        // Get clear: retract along the probe until the tip is above the lid's line, then rise
        // along the lid's normal. A probe left lying almost flat after a trace may have no room
        // behind it, or its tip on a wall a rise drags it along: then rise without retracting,
        // or back off by the clearance first, whichever is free.
        for attempt in 0..3 {
            let s = self.probe.sensors().clone();
            let tip = s.joint_pos + s.probe_dir * l;
            if height(tip) >= clear && height(s.joint_pos) >= l + clear {
                break;
            }
            let retract = match attempt {
                0 if s.probe_dir.dot(&up) < -1e-3 => {
                    ((clear - height(tip)) / -s.probe_dir.dot(&up)).max(0.0)
                }
                0 | 1 => 0.0,
                _ => clear,
            };
            let after = s.joint_pos - s.probe_dir * retract;
            let high = after + up * (l + clear - height(after)).max(0.0);
            let end = self.probe.move_free(retract, high, s.probe_angle()).end;
            self.note();
            ok = end == MotionEnd::Limit;
            if ok {
                break;
            }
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
        ok &= self.probe.move_free(0.0, over, angle).end == MotionEnd::Limit;
        self.note();
        if (entry - joint).norm() > 1e-9 {
            ok &= self.probe.move_free(0.0, entry, angle).end == MotionEnd::Limit;
            self.note();
        }
        ok &= self.probe.move_free(0.0, joint, angle).end == MotionEnd::Limit;
        self.note();
        ok
    }

    /// Pass lines turned about the ends: for each end `E`, lines through the chord points 1, 2
    /// and 4 `eps` from `E` (at most a quarter of the chord), starting along the chord towards the other end
    /// and turned so that end moves beyond the chord, by 1, 2, 3, 5, 8 and 13 steps that each
    /// move it `0.75 eps`, and by the steepest turn the lid allows (the line just inside either
    /// lid end). Lines that would cross the lid's line outside the lid are left out. Returned as
    /// `(point on the lid's line, aim)`.
    fn pivot_tries(&self, area: &Area, lid: Segment) -> Vec<(Vec2, Vec2)> {
        let width = area.width();
        if width < 1e-9 {
            return Vec::new();
        }
        let up = {
            let d = (lid.b - lid.a).normalize();
            Vec2::new(-d.y, d.x)
        };
        let height = |p: Vec2| (p - lid.a).dot(&up);
        // The solid side of the chord.
        let chord = (area.b - area.a) / width;
        let mid = (area.a + area.b) * 0.5;
        let normal = Vec2::new(-chord.y, chord.x);
        let beyond = if area.in_v(mid + normal * 1e-6) {
            -normal
        } else {
            normal
        };
        let mut out = Vec::new();
        let pivots = [(area.b, area.a), (area.a, area.b)]
            .into_iter()
            .flat_map(|(end, other)| PIVOT_EPS.map(|m| (end, other, m)));
        for (end, other, m) in pivots {
            // A sensed end lies up to a few `eps` from the corner it stands for.
            let pivot = end + (other - end) / width * (m * self.eps).min(0.25 * width);
            let reach = (other - pivot).norm();
            let step = PIVOT_STEP_EPS * self.eps / reach;
            let d0 = (other - pivot) / reach;
            // The sense of turning that moves the far end beyond the chord.
            let sense = cross(d0, beyond).signum();
            let mut lines: Vec<Vec2> = PIVOT_STEPS
                .iter()
                .map(|&k| step * k)
                .filter(|&a| a <= PIVOT_MAX_RAD)
                .map(|a| turned(d0, sense * a))
                .collect();
            // The steepest turn the lid allows: the line just inside each end of the lid.
            for (l_end, l_other) in [(lid.a, lid.b), (lid.b, lid.a)] {
                let inside = l_end + (l_other - l_end).normalize() * (0.25 * self.eps);
                let d = (pivot - inside).normalize();
                let turn = cross(d0, d).atan2(d0.dot(&d));
                if turn * sense > 0.0 && turn.abs() <= PIVOT_MAX_RAD {
                    lines.push(d);
                }
            }
            for d in lines {
                let dive = -d.dot(&up);
                if dive < MIN_PASS_DIVE {
                    continue;
                }
                let on_lid = pivot + d * (height(pivot) / dive);
                // A line that meets the lid's line outside the lid would cross a shoulder.
                let along = (on_lid - lid.a).dot(&(lid.b - lid.a)) / (lid.b - lid.a).norm_squared();
                if (-1e-9..=1.0 + 1e-9).contains(&along) {
                    out.push((on_lid, pivot));
                }
            }
        }
        out
    }

    /// An initial pass: move above the lid on the line and insert. Returns the tip contact.
    fn pass(&mut self, lid: Segment, on_lid: Vec2, dir: Vec2) -> Option<Posture> {
        self.grazed = None;
        let l = self.probe.arm().probe_m;
        let d = (lid.b - lid.a).normalize();
        let down = Vec2::new(d.y, -d.x);
        let dive = dir.dot(&down);
        if dive < MIN_PASS_DIVE {
            // A line that barely crosses the lid would lay the probe along the shoulders.
            return None;
        }
        // Start with the tip `approach_clearance_m` above the lid's line.
        let joint = on_lid - dir * (l + self.cfg.approach_clearance_m / dive);
        if !self.go_to(lid, joint, angle_of(dir)) {
            return None;
        }
        let mut ins = self.probe.insert(2.0 * l);
        self.out.counters.insertions += 1;
        self.note();
        // A touch that did not last (the tip grazed an edge and slipped off): go on inserting.
        for _ in 0..PASS_REINSERTS {
            if ins.end != MotionEnd::Contact || self.probe.sensors().in_contact() {
                break;
            }
            ins = self.probe.insert(2.0 * l);
            self.out.counters.insertions += 1;
            self.note();
        }
        if ins.end != MotionEnd::Contact {
            return None;
        }
        let s = self.probe.sensors();
        if !s.in_contact() {
            // The tip touched, but the touch did not hold: at the tip's end, as far as known.
            self.grazed = Some(Posture {
                joint: s.joint_pos,
                contact: s.joint_pos + s.probe_dir * l,
            });
            return None;
        }
        let tip = Self::tip_point(s)?;
        if s.contacts.iter().any(|c| c.face != crate::probe::Face::Tip) {
            return None;
        }
        Some(Posture {
            joint: s.joint_pos,
            contact: tip,
        })
    }

    /// After a pass that ended on the probe's side: the side contact nearest the tip.
    fn side_contact(&self) -> Option<Posture> {
        let s = self.probe.sensors();
        s.contacts
            .iter()
            .filter(|c| c.face != crate::probe::Face::Tip)
            .max_by(|a, b| a.s_m.total_cmp(&b.s_m))
            .map(|c| Posture {
                joint: s.joint_pos,
                contact: s.point_at(c.s_m),
            })
    }

    /// Swing–divide–insert until the tip converges; returns the final posture and state.
    fn bisection(&mut self, area: &Area, start: Posture) -> (Posture, FinalState) {
        let mut current = start;
        for _ in 0..self.cfg.max_bisections {
            if self.over_budget() {
                break;
            }
            let free = self.probe.rotation_freedom();
            if !free.ccw_free && !free.cw_free {
                break;
            }
            let s = self.probe.sensors().clone();
            let (lim_ccw, lim_cw) = swing_limits(area, s.joint_pos, s.probe_angle());
            let turn = match (free.ccw_free, free.cw_free) {
                (true, false) => Turn::Ccw,
                (false, true) => Turn::Cw,
                _ => {
                    if lim_ccw >= lim_cw {
                        Turn::Ccw
                    } else {
                        Turn::Cw
                    }
                }
            };
            let limit = if turn == Turn::Ccw { lim_ccw } else { lim_cw };
            if limit < 1e-3 {
                break;
            }
            let sw = self.probe.swing(turn, limit);
            self.out.counters.swings += 1;
            self.note();
            self.probe.rotate_by(-turn.sign() * 0.5 * sw.travelled);
            self.note();
            let ins = self.probe.insert(2.0 * self.probe.arm().probe_m);
            self.out.counters.insertions += 1;
            self.note();
            let s = self.probe.sensors();
            let Some(tip) = Self::tip_point(s).filter(|_| ins.end == MotionEnd::Contact) else {
                break;
            };
            let moved = (tip - current.contact).norm();
            current = Posture {
                joint: s.joint_pos,
                contact: tip,
            };
            if moved < self.cfg.converge_eps_frac * self.eps {
                break;
            }
        }
        let free = self.probe.rotation_freedom();
        (current, final_state(self.probe.sensors(), free))
    }

    fn trace_from(
        &mut self,
        area: &Area,
        lid: Segment,
        d: Posture,
        state: FinalState,
        stack: &mut Vec<Area>,
    ) {
        let t = (d.contact - d.joint).normalize();
        let plan = tracing_plan(state, t, self.cfg.lean_rad);
        let mut first_leg = true;
        for choice in &plan {
            let mut start = d;
            if !first_leg {
                // Back to the local concave point through F for the other direction.
                match self.reapproach(lid, d, t, Line::Own, Touch::MustHold) {
                    Some(p) => start = p,
                    None => {
                        let fin = self.end_posture(area, choice.dest);
                        self.push_area(Area::register(choice.dest, d, fin), stack);
                        continue;
                    }
                }
            }
            first_leg = false;
            self.trace_leg(area, lid, start, *choice, stack, Leg::First);
        }
        if plan.len() == 1 {
            // Theorem 4 traces one way only from this state: the other side stays unknown,
            // an area between the local point and that end.
            let other = if plan[0].dest == Destination::A {
                Destination::B
            } else {
                Destination::A
            };
            let fin = self.end_posture(area, other);
            let a = Area::register(other, d, fin);
            self.push_area(a, stack);
        }
    }

    /// Put the tip back on the point of posture `d` with the probe along `t`: through `F` to
    /// just behind it, then insert. `None` if the way is blocked or the tip lands elsewhere.
    fn reapproach(
        &mut self,
        lid: Segment,
        d: Posture,
        t: Vec2,
        line: Line,
        touch: Touch,
    ) -> Option<Posture> {
        let l = self.probe.arm().probe_m;
        let clear = self.cfg.approach_clearance_m;
        let up = {
            let e = (lid.b - lid.a).normalize();
            Vec2::new(-e.y, e.x)
        };
        // Start `REAPPROACH_BACK_M` behind the point on the probe's line. A line the probe has
        // not lain on may meet the surface anywhere below the lid: start where the tip is
        // `clear` above the lid's line and insert all the way.
        let sink = -t.dot(&up);
        let depth = (lid.a - d.contact).dot(&up);
        let back = if line == Line::Turned && sink > 1e-3 {
            REAPPROACH_BACK_M.max((depth + clear) / sink)
        } else {
            REAPPROACH_BACK_M
        };
        if !self.go_to(lid, d.contact - t * (l + back), angle_of(t)) {
            return None;
        }
        let ins = self.probe.insert(back + 4.0 * self.eps);
        self.out.counters.insertions += 1;
        self.note();
        let s = self.probe.sensors();
        if touch == Touch::MayGraze && ins.end == MotionEnd::Contact && !s.in_contact() {
            // The tip met the face at a grazing angle and slid off the preload: it is back at
            // the point, and the tracing torque will press it there.
            let tip = s.joint_pos + s.probe_dir * l;
            return ((tip - d.contact).norm() < 4.0 * self.eps).then_some(Posture {
                joint: s.joint_pos,
                contact: d.contact,
            });
        }
        let tip = Self::tip_point(s)?;
        let only_tip = s.contacts.iter().all(|c| c.face == crate::probe::Face::Tip);
        ((tip - d.contact).norm() < 4.0 * self.eps && only_tip).then_some(Posture {
            joint: s.joint_pos,
            contact: tip,
        })
    }

    /// One tracing motion from posture `d` along `choice`.
    fn trace_leg(
        &mut self,
        area: &Area,
        lid: Segment,
        d: Posture,
        choice: TraceChoice,
        stack: &mut Vec<Area>,
        leg: Leg,
    ) -> bool {
        let TraceChoice {
            v,
            torque_sign,
            dest,
        } = choice;
        let fin = if dest == Destination::A {
            area.a
        } else {
            area.b
        };
        let eps = self.eps;
        let l = self.probe.arm().probe_m;
        let mut line = vec![d.contact];
        let mut last = d;
        let mut missing = 0usize;
        #[derive(PartialEq)]
        enum Stop {
            None,
            Reached,
            Jump(Option<Posture>),
            Pushing,
        }
        let mut why = Stop::None;
        let jump_tol = 4.0 * eps;
        let max_d = 3.0 * ((area.a - area.b).norm() + l);
        self.probe.trace(
            TraceCommand {
                direction: v,
                torque_sign,
                max_distance_m: max_d,
            },
            &mut |s: &Sensors| {
                // Case 1: the tip has reached P_fin. (The probe's side passing by P_fin is not
                // enough: the stretch between the tip and P_fin would be claimed untouched.)
                if s.tip()
                    .is_some_and(|t| (s.point_at(t.s_m) - fin).norm() < eps)
                {
                    why = Stop::Reached;
                    return TraceControl::Stop;
                }
                if v.dot(&s.probe_dir) > 0.0 {
                    why = Stop::Pushing;
                    return TraceControl::Stop;
                }
                let side = s
                    .contacts
                    .iter()
                    .find(|c| c.face != crate::probe::Face::Tip);
                match (s.tip().map(|t| s.point_at(t.s_m)), side) {
                    (Some(tip), None) if (tip - last.contact).norm() <= jump_tol => {
                        missing = 0;
                        if (tip - *line.last().unwrap()).norm() > 0.25 * eps {
                            line.push(tip);
                        }
                        last = Posture {
                            joint: s.joint_pos,
                            contact: tip,
                        };
                        TraceControl::Continue
                    }
                    (Some(tip), None) => {
                        why = Stop::Jump(Some(Posture {
                            joint: s.joint_pos,
                            contact: tip,
                        }));
                        TraceControl::Stop
                    }
                    (_, Some(c)) => {
                        why = Stop::Jump(Some(Posture {
                            joint: s.joint_pos,
                            contact: s.point_at(c.s_m),
                        }));
                        TraceControl::Stop
                    }
                    (None, None) => {
                        missing += 1;
                        // A brief loss is noise; a lasting one means the probe left into free space.
                        if missing > 20 {
                            why = Stop::Jump(None);
                            TraceControl::Stop
                        } else {
                            TraceControl::Continue
                        }
                    }
                }
            },
        );
        self.out.counters.traces += 1;
        self.note();
        let fin_posture = self.end_posture(area, dest);
        if why == Stop::Reached {
            // The tip is at P_fin: the traced stretch ends there.
            line.push(fin);
        }
        let lifted_at_once = line.len() == 1;
        if leg == Leg::FromEnd && why != Stop::Reached && self.same(last.contact, d.contact) {
            // Nothing gained from the end: the caller goes on to its verdict.
            return false;
        }
        if line.len() >= 2 {
            self.out.w1.push(line);
        }
        match why {
            Stop::Reached => {
                self.out.counters.case1 += 1;
            }
            Stop::Jump(Some(second)) if self.inside(area, second.contact) => {
                // Case 2-1: register (P1st, P2nd) and keep tracing from P2nd.
                self.out.counters.case2_1 += 1;
                let a = Area::register(dest, last, second);
                self.push_area(a, stack);
                let s = self.probe.sensors();
                let on_tip = s.tip().is_some()
                    && s.contacts.iter().all(|c| c.face == crate::probe::Face::Tip);
                let depth = match leg {
                    Leg::First | Leg::Tilted | Leg::FromEnd => 0,
                    Leg::Continued(n) => n,
                };
                if on_tip && depth < MAX_CONTINUATIONS && !self.over_budget() {
                    let next = Leg::Continued(depth + 1);
                    self.trace_leg(area, lid, second, choice, stack, next);
                } else {
                    self.push_area(Area::register(dest, second, fin_posture), stack);
                }
            }
            Stop::Jump(Some(_)) => {
                self.out.counters.case2_2 += 1;
                self.push_area(Area::register(dest, last, fin_posture), stack);
            }
            Stop::Jump(None) => {
                self.out.counters.case2_3 += 1;
                if leg == Leg::First && lifted_at_once && !self.over_budget() {
                    // The tip lifted off at once: the probe stood near the surface's normal,
                    // where no pulling direction keeps it down. Come back to the point with the
                    // probe tilted along the pulling direction (the tip trailing) and try again.
                    let t = -v;
                    if let Some(p) = self.reapproach(lid, d, t, Line::Turned, Touch::MustHold) {
                        let (to_b, to_a) = pulling_directions(t, self.cfg.lean_rad);
                        let again = if dest == Destination::A { to_a } else { to_b };
                        self.out.counters.tilted_retries += 1;
                        self.trace_leg(area, lid, p, again, stack, Leg::Tilted);
                        return true;
                    }
                }
                self.push_area(Area::register(dest, last, fin_posture), stack);
            }
            Stop::Pushing => {
                self.out.counters.case3 += 1;
                self.push_area(Area::register(dest, last, fin_posture), stack);
            }
            Stop::None => {
                // The motion ended by itself: blocked (Case 4) or out of distance/time.
                self.out.counters.case4 += 1;
                self.push_area(Area::register(dest, last, fin_posture), stack);
            }
        }
        true
    }

    /// Before a `W3` verdict: trace from each end that a posture found towards the other,
    /// starting from that posture again. A stretch that no pass line reaches can still be
    /// followed from where the contour is known (a wall met only at grazing angles, which an
    /// insertion cannot hold but the pulling torque can). Whether it gained anything.
    fn trace_from_ends(&mut self, area: &Area, lid: Segment, stack: &mut Vec<Area>) -> bool {
        for (posture, dest) in [
            (area.posture_a, Destination::B),
            (area.posture_b, Destination::A),
        ] {
            let Some(p) = posture else { continue };
            let t0 = (p.contact - p.joint).normalize();
            let l = self.probe.arm().probe_m;
            // The posture's own line first, then that line turned about the contact so the
            // joint moves to the free side (a line that grazed a corner on its way in clears it).
            let side = {
                let v = |a: f64| v_side(area.a, area.b, p.contact - turned(t0, a) * l);
                if v(0.01) >= v(-0.01) { 1.0 } else { -1.0 }
            };
            for turn in END_TRACE_TURNS_RAD {
                if self.over_budget() {
                    return false;
                }
                let t = turned(t0, side * turn);
                let line = if turn == 0.0 { Line::Own } else { Line::Turned };
                let Some(start) = self.reapproach(lid, p, t, line, Touch::MayGraze) else {
                    continue;
                };
                let (to_b, to_a) = pulling_directions(t, self.cfg.lean_rad);
                let choice = if dest == Destination::B { to_b } else { to_a };
                self.out.counters.end_traces += 1;
                if self.trace_leg(area, lid, start, choice, stack, Leg::FromEnd) {
                    return true;
                }
                break;
            }
        }
        false
    }

    /// Whether an insertion along `line` (start, unit direction) crossed the chord between its
    /// ends before its contact `p`, which is not an end: the chord and the contour bound the
    /// pocket the line entered, so the first thing it meets beyond the chord is the contour.
    fn crossed_chord(&self, area: &Area, line: (Vec2, Vec2), p: Vec2) -> bool {
        let d = area.b - area.a;
        let below = -cross(d, p - area.a) / d.norm();
        if below <= -0.5 * self.eps || self.same(p, area.a) || self.same(p, area.b) {
            return false;
        }
        let (start, dir) = line;
        let den = cross(dir, d);
        den.abs() > 1e-12 && {
            // start + t·dir = a + u·d
            let t = cross(area.a - start, d) / den;
            let u = cross(area.a - start, dir) / den;
            (0.0..1.0).contains(&u) && (p - start).dot(&dir) >= t - 0.5 * self.eps
        }
    }

    /// Whether `p` lies between the perpendiculars to the chord at its ends, and is not an end:
    /// a contour bulging over its chord is met before the chord, but still between its ends.
    fn between_ends(&self, area: &Area, p: Vec2) -> bool {
        let d = area.b - area.a;
        let len = d.norm();
        let along = (p - area.a).dot(&d) / len;
        along > 0.0 && along < len && !self.same(p, area.a) && !self.same(p, area.b)
    }

    /// Whether a contact lies on the area's own contour (`Int(AB)`): on the solid side of its
    /// chord, between the rays from the chord's ends.
    fn inside(&self, area: &Area, p: Vec2) -> bool {
        let d = area.b - area.a;
        let len = d.norm();
        let along = (p - area.a).dot(&d) / len;
        let below = -cross(d, p - area.a) / len;
        // Strictly beyond the chord, between its ends, and not one of the ends themselves.
        below > 0.5 * self.eps
            && along > -self.eps
            && along < len + self.eps
            && !self.same(p, area.a)
            && !self.same(p, area.b)
    }
}
