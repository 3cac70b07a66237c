//! The planner's parameters: every constant of the exploration loop, with its unit, and the
//! named rules (pass families, fallbacks) in the order they are tried.
//!
//! Lengths are fractions or multiples of the world's `eps` unless their name ends in `_m`.
//! Leaving a pass family or a fallback out of its list is an ablation; an unknown name is a
//! configuration error.

use serde::{Deserialize, Serialize};

/// A closed set of named rules, declared once: the enum (serde names and the order its values
/// sort in), `ALL` (every rule, in the default order) and `name()` all come from one list.
macro_rules! named_rules {
    ($(#[$m:meta])* pub enum $T:ident { $($(#[$vm:meta])* $V:ident => $name:literal,)+ }) => {
        $(#[$m])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
        pub enum $T {
            $($(#[$vm])* #[serde(rename = $name)] $V,)+
        }

        impl $T {
            /// Every one, in the default order.
            pub const ALL: [$T; [$($name),+].len()] = [$($T::$V),+];

            /// The name used in configs and records.
            pub fn name(self) -> &'static str {
                match self {
                    $($T::$V => $name,)+
                }
            }
        }
    };
}

named_rules! {
    /// A family of insertion lines tried when entering an area (see `explore::passes`).
    pub enum PassFamily {
        /// Theorem 1's line: through the middle of `lid ∩ G ∩ V` towards the middle of `AB`.
        Theorem1 => "theorem1",
        /// When the lid misses `G ∩ V`: from the lid point nearest `AB`'s middle towards it.
        GvMiss => "gv-miss",
        /// From Theorem 1's lid point towards the quarter points of `AB`.
        QuarterAims => "quarter-aims",
        /// From points spread along the lid towards `AB`'s middle.
        LidToMiddle => "lid-to-middle",
        /// Straight in (along the lid's inward normal) from points of the lid.
        LidDown => "lid-down",
        /// Straight in above points of the area's own chord.
        AboveChord => "above-chord",
        /// A fan of lines from across the lid through points all along `AB`.
        Fan => "fan",
        /// Lines turned about chord points next to each end (the pivot ladder).
        Pivot => "pivot",
        /// Lines that graze two known corners: from just inside a lid end, past an area end on the
        /// area's side (the deepest lines into a pocket behind that end).
        Graze => "graze",
    }
}

named_rules! {
    /// A rule that rescues an area (or a motion) when the passes alone would not.
    pub enum Fallback {
        /// Inside a pass: insert again when the first touch did not hold (the tip slipped off).
        Reinsert => "reinsert",
        /// Inside a pass: a touch that slid off even after the reinserts is a tip contact when the
        /// rotation-freedom probe finds one side blocked (the tip rests against a face it met at a
        /// grazing angle, without the preload holding it there).
        FeltGraze => "felt-graze",
        /// Before a `W3` verdict on an area whose chord is shorter than two `eps`: a pass's tip
        /// touched the surface on the chord's middle half, so the contour lies along the chord
        /// there; the area is closed like a `W2` area.
        FlushClose => "flush-close",
        /// Before a `W3` verdict: trace from each end's posture towards the other end.
        EndTraces => "end-traces",
        /// Before a `W3` verdict on an area whose two ends one probe posture found (its tip on one,
        /// its side along the other), or when `Area(G) = 0`: the paper's second posture
        /// (Definition 1). The probe turns about its tip, joint to the free side, by the widest of
        /// `trace.tip_rotation_turns_rad` it reaches; Theorem 1's line of the `G` that makes is
        /// flown. No turn reached: `Area(G) = 0` stands if the turn met the surface or the arm
        /// cannot take the posture; a turn whose moves failed leaves the area unknown.
        TipRotation => "tip-rotation",
        /// Inside tracing: a trace whose tip lifted off at once is tried again with the probe tilted.
        TiltedRetry => "tilted-retry",
        /// Inside tracing: a first trace whose probe's side met the surface at once (the probe lay
        /// along a wall) is tried again from the same point with the joint moving nearly along the
        /// probe, turned `trace.hug_rad` away from the side the tip is pressed to.
        WallHug => "wall-hug",
    }
}

/// Which unknown area is taken next.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum AreaOrder {
    /// The widest (by chord) first, the latest registered among equals: large stretches are
    /// explored before the budget can go into a corner that keeps splitting.
    #[default]
    Widest,
    /// The latest registered first (depth-first, the paper's recursion).
    Latest,
}

/// How a tracing motion leans the probe and drives its end joint (Theorem 4, or its mirror).
///
/// Not a configuration key: the run's strategy sets it (`pulling` or `pushing`), so a record's
/// strategy always names the law that ran.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TracingLaw {
    /// Theorem 4: `v` at `lean_rad` from `-t*` (the tip trails the end joint), the torque
    /// `tau0 · sgn(v, t*)`, and Case 3 stops a trace the moment `v·t > 0`.
    #[default]
    Pulling,
    /// The mirror: from the same point towards the same end, the tip leads (`v·t > 0`): the
    /// surface follower ([`crate::planner::follower`]) turns the probe about its tip to
    /// `lean_rad` from the surface's tangent on the far side of the normal and pushes it along
    /// the surface segment by segment, the same constant torque pressing the tip onto the
    /// surface ahead, and no Case 3 stop.
    Pushing,
}

/// The geometry of the pass-line families.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PassLinesConfig {
    /// Smallest sine of the angle between a pass line and the lid for it to be tried, 0..1.
    pub min_dive: f64,
    /// `quarter-aims`: fractions of `AB` (from `A`) aimed at.
    pub quarter_aims: Vec<f64>,
    /// `lid-to-middle`: fractions of the lid (from `A0`) the lines start from.
    pub lid_to_middle: Vec<f64>,
    /// `lid-down`: fractions of the lid the straight-in lines start from.
    pub lid_down: Vec<f64>,
    /// `above-chord`: fractions of `AB` above which the straight-in lines start.
    pub above_chord: Vec<f64>,
    /// `fan`: fractions of the lid the lines start from.
    pub fan_lid: Vec<f64>,
    /// `fan`: fractions of `AB` the lines aim at.
    pub fan_chord: Vec<f64>,
    /// `pivot`: distances of the pivot points from each end along `AB`, in `eps`.
    pub pivot_eps: Vec<f64>,
    /// `pivot`: largest pivot distance, as a fraction of the chord.
    pub pivot_max_chord_frac: f64,
    /// `pivot`: one turning step moves the line's far end this many `eps`.
    pub pivot_step_eps: f64,
    /// `pivot`: the turns tried, in steps.
    pub pivot_steps: Vec<f64>,
    /// `pivot`: largest turn, radians.
    pub pivot_max_rad: f64,
    /// `pivot`: the steepest lines pass this many `eps` inside the lid's ends.
    pub pivot_lid_inset_eps: f64,
    /// `graze`: how far the lines pass an area's end, on the area's side, in `eps` (they start
    /// `pivot_lid_inset_eps` inside a lid end).
    pub graze_offsets_eps: Vec<f64>,
}

impl Default for PassLinesConfig {
    fn default() -> Self {
        PassLinesConfig {
            min_dive: 0.1,
            quarter_aims: vec![0.25, 0.75],
            lid_to_middle: vec![0.2, 0.5, 0.8],
            lid_down: vec![0.35, 0.65],
            above_chord: vec![0.25, 0.5, 0.75],
            fan_lid: vec![0.1, 0.5, 0.9],
            fan_chord: vec![0.15, 0.5, 0.85],
            pivot_eps: vec![1.0, 2.0, 4.0],
            pivot_max_chord_frac: 0.25,
            pivot_step_eps: 0.75,
            pivot_steps: vec![1.0, 2.0, 3.0, 5.0, 8.0, 13.0],
            pivot_max_rad: 0.5,
            pivot_lid_inset_eps: 0.25,
            graze_offsets_eps: vec![0.5, 1.0],
        }
    }
}

/// Tracing and the classification of its end.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TraceConfig {
    /// Case 1: the tip is within this many `eps` of `P_fin`.
    pub reach_eps: f64,
    /// A tip contact farther than this many `eps` from the last one is a jump (Case 2).
    pub jump_eps: f64,
    /// Samples in a row without contact after which the probe has left into free space.
    pub lost_samples: usize,
    /// Traced points are kept this many `eps` apart.
    pub point_spacing_eps: f64,
    /// Case 2-1: a jump lands inside the area when beyond its chord by this many `eps`.
    pub inside_margin_eps: f64,
    /// Most end-joint travel of one trace, in multiples of (chord + probe length).
    pub max_travel_factor: f64,
    /// Most Case 2-1 continuations of one tracing motion.
    pub max_continuations: usize,
    /// `end-traces`: turns of an end's posture line about its contact, radians.
    pub end_trace_turns_rad: Vec<f64>,
    /// `wall-hug`: the joint's direction off the probe's line, away from the pressed side,
    /// radians (0 < hug < `lean_rad`).
    pub hug_rad: f64,
    /// `tip-rotation`: the turns of the one posture about its tip tried, smallest first,
    /// radians (each > 0); the widest the probe reaches makes the second posture.
    pub tip_rotation_turns_rad: Vec<f64>,
}

impl Default for TraceConfig {
    fn default() -> Self {
        TraceConfig {
            reach_eps: 1.0,
            jump_eps: 4.0,
            lost_samples: 20,
            point_spacing_eps: 0.25,
            inside_margin_eps: 0.5,
            max_travel_factor: 3.0,
            max_continuations: 50,
            end_trace_turns_rad: vec![0.0, 0.05, 0.1],
            hug_rad: 0.1,
            tip_rotation_turns_rad: vec![0.1, 0.2, 0.35, 0.5],
        }
    }
}

/// Insertions, bisection and free motion.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MotionConfig {
    /// An insertion goes at most this many probe lengths.
    pub insert_reach_probes: f64,
    /// `reinsert`: further insertions of a pass whose first touch did not last.
    pub reinserts: usize,
    /// Bisection: the fraction of the swing turned back (the "divide" step).
    pub divide_frac: f64,
    /// Bisection: a swing limit below this ends the search, radians.
    pub min_swing_rad: f64,
    /// A pass contact counts as beyond the chord up to this many `eps` before it.
    pub chord_tol_eps: f64,
    /// A re-approach starts with the tip this far behind the point, metres.
    pub reapproach_back_m: f64,
    /// A re-approach inserts this many `eps` past the point, and lands within as many of it.
    pub reapproach_tol_eps: f64,
    /// Tries of the get-clear ladder (retract, rise, back off) before a free move.
    pub get_clear_tries: usize,
    /// A pass's insertion flies its guarded fast approach until the tip comes this near
    /// anything the planner knows (traced contour, a lid's ends, an area's chord), metres.
    pub slow_zone_m: f64,
}

impl Default for MotionConfig {
    fn default() -> Self {
        MotionConfig {
            insert_reach_probes: 2.0,
            reinserts: 2,
            divide_frac: 0.5,
            min_swing_rad: 1e-3,
            chord_tol_eps: 0.5,
            reapproach_back_m: 0.005,
            reapproach_tol_eps: 4.0,
            get_clear_tries: 3,
            slow_zone_m: 0.01,
        }
    }
}

/// The planner's parameters; lengths derive from the world's `eps` unless named `_m`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PlannerConfig {
    /// Lean of the tracing direction from `-t*`, radians (inside `K`, so `v·t* = -cos(lean)`).
    /// The pushing twin and the naive baseline hold the probe at this angle from the surface's
    /// tangent.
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
    /// Most areas processed in one run (per lid).
    pub max_areas: usize,
    /// Most primitive motions in one run (every primitive, rotation-freedom probes included).
    pub max_primitives: usize,
    /// Simulated-time budget of one run, seconds.
    pub max_sim_time_s: f64,
    /// Which area is explored next.
    pub area_order: AreaOrder,
    /// The pass families, in the order they are tried.
    pub passes: Vec<PassFamily>,
    /// The fallbacks in use; `flush-close`, `end-traces` and `tip-rotation` are tried in this
    /// order when no pass entered an area (`reinsert`, `felt-graze`, `tilted-retry` and
    /// `wall-hug` act inside motions).
    pub fallbacks: Vec<Fallback>,
    /// The pass-line families' geometry.
    pub lines: PassLinesConfig,
    /// Tracing.
    pub trace: TraceConfig,
    /// Insertions, bisection and free motion.
    pub motion: MotionConfig,
    /// The tracing law; set by the strategy, never read from a file.
    #[serde(skip)]
    pub tracing_law: TracingLaw,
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
            area_order: AreaOrder::Widest,
            passes: PassFamily::ALL.to_vec(),
            fallbacks: Fallback::ALL.to_vec(),
            lines: PassLinesConfig::default(),
            trace: TraceConfig::default(),
            motion: MotionConfig::default(),
            tracing_law: TracingLaw::Pulling,
        }
    }
}

impl PlannerConfig {
    /// Whether `f` is in use.
    pub fn uses(&self, f: Fallback) -> bool {
        self.fallbacks.contains(&f)
    }

    /// The same configuration with fallback `f` left out (an ablation variant; a test's run
    /// "without the rule").
    pub fn without_fallback(&self, f: Fallback) -> PlannerConfig {
        let mut c = self.clone();
        c.fallbacks.retain(|&g| g != f);
        c
    }

    /// Check the fields; the message names the field and the rule.
    pub fn validate(&self) -> Result<(), String> {
        let field = |name: &str, rule: &str, v: String| {
            // The rule's tag: what kind of bound the field broke.
            let tag = if rule.contains("twice") {
                "unique-names"
            } else if rule.contains("fraction") {
                "fraction"
            } else if rule.contains("at least 1") || rule.contains("> 0") {
                "positive"
            } else {
                "range"
            };
            Err(format!("field `planner.{name}`: {v} {rule} [rule: {tag}]"))
        };
        if !(self.lean_rad > 0.0 && self.lean_rad < std::f64::consts::FRAC_PI_2) {
            return field(
                "lean_rad",
                "is outside 0 < lean_rad < pi/2",
                self.lean_rad.to_string(),
            );
        }
        for (name, v) in [
            ("converge_eps_frac", self.converge_eps_frac),
            ("same_point_eps_frac", self.same_point_eps_frac),
            ("approach_clearance_m", self.approach_clearance_m),
            ("max_sim_time_s", self.max_sim_time_s),
            ("lines.pivot_step_eps", self.lines.pivot_step_eps),
            ("trace.reach_eps", self.trace.reach_eps),
            ("trace.jump_eps", self.trace.jump_eps),
            ("trace.max_travel_factor", self.trace.max_travel_factor),
            (
                "motion.insert_reach_probes",
                self.motion.insert_reach_probes,
            ),
            ("motion.reapproach_back_m", self.motion.reapproach_back_m),
            ("motion.reapproach_tol_eps", self.motion.reapproach_tol_eps),
            ("motion.slow_zone_m", self.motion.slow_zone_m),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return field(name, "must be a finite number > 0", v.to_string());
            }
        }
        if !(self.trace.hug_rad > 0.0 && self.trace.hug_rad < self.lean_rad) {
            return field(
                "trace.hug_rad",
                "is outside 0 < hug_rad < lean_rad",
                self.trace.hug_rad.to_string(),
            );
        }
        if !(0.0..1.0).contains(&self.lines.min_dive) {
            return field(
                "lines.min_dive",
                "is outside 0 <= min_dive < 1",
                self.lines.min_dive.to_string(),
            );
        }
        if !(self.motion.divide_frac > 0.0 && self.motion.divide_frac < 1.0) {
            return field(
                "motion.divide_frac",
                "is outside 0 < divide_frac < 1",
                self.motion.divide_frac.to_string(),
            );
        }
        for (name, list) in [
            ("lines.quarter_aims", &self.lines.quarter_aims),
            ("lines.lid_to_middle", &self.lines.lid_to_middle),
            ("lines.lid_down", &self.lines.lid_down),
            ("lines.above_chord", &self.lines.above_chord),
            ("lines.fan_lid", &self.lines.fan_lid),
            ("lines.fan_chord", &self.lines.fan_chord),
        ] {
            if let Some(v) = list.iter().find(|v| !(0.0..=1.0).contains(*v)) {
                return field(name, "holds a fraction outside 0..=1", v.to_string());
            }
        }
        for (name, list, what) in [
            (
                "lines.graze_offsets_eps",
                &self.lines.graze_offsets_eps,
                "an offset",
            ),
            (
                "trace.tip_rotation_turns_rad",
                &self.trace.tip_rotation_turns_rad,
                "a turn",
            ),
        ] {
            if let Some(v) = list.iter().find(|v| !(v.is_finite() && **v > 0.0)) {
                let rule = format!("holds {what} that is not a finite number > 0");
                return field(name, &rule, v.to_string());
            }
        }
        if self.max_primitives == 0 || self.max_areas == 0 {
            return field(
                "max_primitives",
                "and max_areas must be at least 1",
                "0".into(),
            );
        }
        for (i, p) in self.passes.iter().enumerate() {
            if self.passes[..i].contains(p) {
                return field("passes", "names a family twice", format!("`{}`", p.name()));
            }
        }
        for (i, f) in self.fallbacks.iter().enumerate() {
            if self.fallbacks[..i].contains(f) {
                return field(
                    "fallbacks",
                    "names a fallback twice",
                    format!("`{}`", f.name()),
                );
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests;
