//! The planner interface: any exploration strategy, built in or a user's, is a [`Planner`]
//! that drives a [`Probe`] from what it may know before it starts ([`Setup`]) and returns an
//! [`Exploration`].
//!
//! The sensor-only rule is in the signature: a planner gets a probe (primitive motions in,
//! sensor readings out) and a setup (the lids, `eps`, the arm and probe geometry, its
//! configuration, a seed); nothing of the world, the oracle or the simulation is reachable from
//! either. The three built-ins ([`PullingPlanner`], [`PushingPlanner`], [`NaivePlanner`]) are
//! written against it like any other.

use super::config::{PlannerConfig, TracingLaw};
use super::exploration::Exploration;
use super::explore::explore;
use super::naive::{NaiveSettings, explore_naive};
use crate::geometry::Vec2;
use crate::probe::{ArmGeometry, Probe};

/// What a planner may know before it starts: the task's known input and its own settings.
#[derive(Debug, Clone, Copy)]
pub struct Setup<'a> {
    /// The lids `(A0, B0)`, each an unknown area to explore (the convex hull's edges that are
    /// not surface), metres.
    pub lids: &'a [(Vec2, Vec2)],
    /// The world's smoothness scale `eps` (paper 3.2), metres.
    pub eps: f64,
    /// The arm and probe geometry (base, link lengths, probe length and radius).
    pub arm: ArmGeometry,
    /// The `[planner]` configuration (the built-ins' parameters; any planner may read it).
    pub config: &'a PlannerConfig,
    /// A seed for planners that draw random numbers (the run's seed): the same seed must give
    /// the same exploration.
    pub seed: u64,
}

/// An exploration strategy.
///
/// ```
/// use pullsense::planner::{Exploration, Planner, Setup};
/// use pullsense::probe::{Insertion, Probe};
///
/// /// Inserts once, straight down at the middle of each lid, and keeps what it touched.
/// struct OnePoke;
///
/// impl Planner for OnePoke {
///     fn name(&self) -> &str {
///         "one-poke"
///     }
///     fn explore(&self, probe: &mut dyn Probe, setup: &Setup<'_>) -> Exploration {
///         let mut out = Exploration::empty();
///         for &(a, b) in setup.lids {
///             let above = (a + b) / 2.0 + pullsense::geometry::v2(0.0, setup.arm.probe_m + 0.01);
///             probe.move_free(0.02, above, -std::f64::consts::FRAC_PI_2);
///             let touch = probe.insert(Insertion::slow(0.5));
///             if let Some(p) = touch.sensors.tip_point() {
///                 out.w1.push(vec![p]);
///             }
///         }
///         out
///     }
/// }
/// ```
pub trait Planner: Send + Sync {
    /// The strategy's name, in records and on the command line (lowercase letters, digits, `-`
    /// and `_`; unique).
    fn name(&self) -> &str;
    /// Explore through `probe`. A motion that fails is data (the outcome says how it ended);
    /// stop with [`Exploration::stop_short`] when the task cannot be finished.
    fn explore(&self, probe: &mut dyn Probe, setup: &Setup<'_>) -> Exploration;
}

/// The pulling-motion planner of Kaneko & Tsuji.
#[derive(Debug, Clone, Copy, Default)]
pub struct PullingPlanner;

/// The pulling planner's twin with the mirrored tracing law (the tip leads): the controlled
/// experiment against pulling.
#[derive(Debug, Clone, Copy, Default)]
pub struct PushingPlanner;

/// The pushing baseline of the paper's Fig. 2(a): one insertion a quarter of the lid from one
/// end, then a surface follower pushed both ways.
#[derive(Debug, Clone, Copy, Default)]
pub struct NaivePlanner;

fn with_law(cfg: &PlannerConfig, law: TracingLaw) -> PlannerConfig {
    PlannerConfig {
        tracing_law: law,
        ..cfg.clone()
    }
}

impl Planner for PullingPlanner {
    fn name(&self) -> &str {
        "pulling"
    }
    fn explore(&self, probe: &mut dyn Probe, s: &Setup<'_>) -> Exploration {
        explore(
            probe,
            s.lids,
            s.eps,
            &with_law(s.config, TracingLaw::Pulling),
        )
    }
}

impl Planner for PushingPlanner {
    fn name(&self) -> &str {
        "pushing"
    }
    fn explore(&self, probe: &mut dyn Probe, s: &Setup<'_>) -> Exploration {
        explore(
            probe,
            s.lids,
            s.eps,
            &with_law(s.config, TracingLaw::Pushing),
        )
    }
}

impl Planner for NaivePlanner {
    fn name(&self) -> &str {
        "naive"
    }
    fn explore(&self, probe: &mut dyn Probe, s: &Setup<'_>) -> Exploration {
        explore_naive(
            probe,
            s.lids,
            &NaiveSettings {
                eps: s.eps,
                approach_clearance_m: s.config.approach_clearance_m,
                lean_rad: s.config.lean_rad,
            },
        )
    }
}
