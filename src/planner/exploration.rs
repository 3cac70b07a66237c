//! What an exploration returns: the sensed sets, how the run ended, and how each part of the
//! result was found (counters, the paper's tracing cases, the rules that entered each area).

use super::area::Area;
use super::config::{Fallback, PassFamily};
use super::primitive_time::PrimitiveTime;
use super::reason::Reason;
use crate::geometry::Vec2;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// How a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Status {
    /// No unknown area is left.
    Complete,
    /// Areas are left: a budget ran out, or the motions meant to decide an area failed (see
    /// [`Exploration::reason`]).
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
    /// Every primitive motion, rotation-freedom probes included (what the budget counts).
    pub primitives: u64,
    /// Primitive motions that ran out of their simulated-time budget (`rig.primitive_timeout_s`,
    /// ending `Timeout`): time spent waiting, not sensing (the bench counts them for every
    /// strategy).
    pub timeouts: u64,
    /// Infinite-loop escapes.
    pub escapes: u64,
    /// Areas registered (beyond the initial lids).
    pub areas_registered: u64,
    /// Areas closed as `W2`.
    pub w2_closures: u64,
    /// Areas verified non-reachable (`W3`).
    pub w3_verdicts: u64,
    /// Insertions of a local concave point search that rounded one of the area's ends and met
    /// the surface past it (the search then ends on its last point, or, where no line back holds
    /// the tip, splits the area there).
    pub rounded_ends: u64,
    /// Areas dropped because earlier traces already join their ends (see [`super::known`]).
    pub known_closures: u64,
    /// Pass lines not flown because the sensed contour answers them (they meet traced surface
    /// before the area's chord).
    pub answered_lines: u64,
    /// Tracing motions from an end of an area that no pass reached, before a `W3` verdict.
    pub end_traces: u64,
    /// Get-clear ladders whose rungs all failed and that then moved the joint along the lid
    /// into the lid's column (a joint a trace left under a lip at a lid end).
    pub column_rungs: u64,
    /// Pass lines and re-approaches whose motions did not happen as commanded (a free move that
    /// did not reach its posture, an insertion that timed out or was blocked touching nothing).
    pub motion_failures: u64,
    /// Areas left unknown instead of `W3` because the motions meant to decide them failed or a
    /// budget cut their entry search short (the evidence rule).
    pub undecided: u64,
}

/// How a tracing motion ended, in the paper's terms (section 4.3 of the paper).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Case {
    /// Case 1: the tip reached `P_fin`.
    #[serde(rename = "1")]
    Reached,
    /// Case 2-1: the contact jumped to a point inside the area (`Int(AB)`).
    #[serde(rename = "2-1")]
    JumpInside,
    /// Case 2-2: the contact jumped to a point outside the area.
    #[serde(rename = "2-2")]
    JumpOutside,
    /// Case 2-3: the probe left into free space.
    #[serde(rename = "2-3")]
    LeftFree,
    /// Case 3: the motion would turn into pushing (`v·t > 0`).
    #[serde(rename = "3")]
    Pushing,
    /// Case 4: the joint stopped moving along `v`.
    #[serde(rename = "4")]
    Stalled,
}

/// How often each tracing case occurred (JSON keys `"1"`, `"2-1"`, … `"4"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct CaseCounts {
    /// Case 1.
    #[serde(rename = "1")]
    pub reached: u64,
    /// Case 2-1.
    #[serde(rename = "2-1")]
    pub jump_inside: u64,
    /// Case 2-2.
    #[serde(rename = "2-2")]
    pub jump_outside: u64,
    /// Case 2-3.
    #[serde(rename = "2-3")]
    pub left_free: u64,
    /// Case 3.
    #[serde(rename = "3")]
    pub pushing: u64,
    /// Case 4.
    #[serde(rename = "4")]
    pub stalled: u64,
}

impl CaseCounts {
    /// Count one occurrence of `case`.
    pub fn add(&mut self, case: Case) {
        *match case {
            Case::Reached => &mut self.reached,
            Case::JumpInside => &mut self.jump_inside,
            Case::JumpOutside => &mut self.jump_outside,
            Case::LeftFree => &mut self.left_free,
            Case::Pushing => &mut self.pushing,
            Case::Stalled => &mut self.stalled,
        } += 1;
    }
}

/// Which rule entered or rescued each area: per pass family, the areas whose first contact came
/// from one of its lines; per fallback, the areas (or motions) it rescued.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct FoundBy {
    /// Areas entered by each pass family.
    pub passes: BTreeMap<PassFamily, u64>,
    /// Areas or motions rescued by each fallback.
    pub fallbacks: BTreeMap<Fallback, u64>,
}

impl FoundBy {
    /// Every rule in use at zero.
    pub fn zero(passes: &[PassFamily], fallbacks: &[Fallback]) -> FoundBy {
        FoundBy {
            passes: passes.iter().map(|&p| (p, 0)).collect(),
            fallbacks: fallbacks.iter().map(|&f| (f, 0)).collect(),
        }
    }

    /// Count an area entered by `family`.
    pub fn pass(&mut self, family: PassFamily) {
        *self.passes.entry(family).or_default() += 1;
    }

    /// Count a rescue by `fallback`.
    pub fn fallback(&mut self, fallback: Fallback) {
        *self.fallbacks.entry(fallback).or_default() += 1;
    }
}

/// The planner's output: only what it sensed and decided.
#[derive(Debug, Clone, PartialEq)]
pub struct Exploration {
    /// How it ended.
    pub status: Status,
    /// Why it is incomplete (`None` when complete).
    pub reason: Option<Reason>,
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
    /// Simulated time spent in each kind of primitive.
    pub time: PrimitiveTime,
    /// The tracing cases.
    pub cases: CaseCounts,
    /// The case of each tracing motion, in order (`None` for a trace from an area's end that
    /// gained nothing, which the caller drops); empty for planners that do not classify.
    pub trace_cases: Vec<Option<Case>>,
    /// Which rules entered or rescued the areas.
    pub found_by: FoundBy,
}

impl Exploration {
    /// Mark the run incomplete for `reason`; the first reason given is kept.
    pub fn stop_short(&mut self, reason: Reason) {
        self.status = Status::Incomplete;
        self.reason.get_or_insert(reason);
    }

    /// Nothing sensed yet: `complete` until a budget says otherwise.
    pub fn empty() -> Exploration {
        Exploration {
            status: Status::Complete,
            reason: None,
            w1: Vec::new(),
            w2: Vec::new(),
            w3: Vec::new(),
            registered: Vec::new(),
            unknown: Vec::new(),
            postures: Vec::new(),
            counters: PlannerCounters::default(),
            time: PrimitiveTime::default(),
            cases: CaseCounts::default(),
            trace_cases: Vec::new(),
            found_by: FoundBy::default(),
        }
    }
}
