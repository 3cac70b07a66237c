//! The planner's parameters: every constant of the exploration loop, with its unit, the named
//! rules (pass families, fallbacks) in the order they are tried, and each rule's own parameters
//! (`[planner.rules.NAME]`, declared beside the rule in `planner/rules/`).
//!
//! Lengths are fractions or multiples of the world's `eps` unless their name ends in `_m`.
//! Leaving a pass family or a fallback out of its list is an ablation; an unknown name is a
//! configuration error.

pub use super::rules::{Fallback, PassFamily, RulesConfig};
use serde::{Deserialize, Serialize};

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

/// What every pass line must satisfy (each family's own geometry is in `[planner.rules.NAME]`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PassLinesConfig {
    /// Smallest sine of the angle between a pass line and the lid for it to be tried, 0..1.
    pub min_dive: f64,
}

impl Default for PassLinesConfig {
    fn default() -> Self {
        PassLinesConfig { min_dive: 0.1 }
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
        }
    }
}

/// Insertions, bisection and free motion.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MotionConfig {
    /// An insertion goes at most this many probe lengths.
    pub insert_reach_probes: f64,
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
    /// The pass families, in the order they are tried.
    pub passes: Vec<PassFamily>,
    /// The fallbacks in use; `flush-close`, `end-traces` and `straight-on` are tried in this
    /// order when no pass entered an area (`reinsert`, `felt-graze`, `tilted-retry` and
    /// `wall-hug` act inside motions).
    pub fallbacks: Vec<Fallback>,
    /// What every pass line must satisfy.
    pub lines: PassLinesConfig,
    /// Each rule's own parameters, `[planner.rules.NAME]`.
    pub rules: RulesConfig,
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
            passes: PassFamily::ALL.to_vec(),
            fallbacks: Fallback::ALL.to_vec(),
            lines: PassLinesConfig::default(),
            rules: RulesConfig::default(),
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
        if let Err(e) = self.rules.validate(self.lean_rad) {
            return field(&e.field, &e.rule, e.value);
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
