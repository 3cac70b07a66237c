//! Why a run did not end `complete`: one machine-readable reason per incomplete, diverged or
//! error record (a complete run has none).

use serde::{Deserialize, Serialize};

/// Why a run stopped short of `complete` (record field `reason`, kebab-case names).
///
/// The planner sets the first seven from its own sensors and budgets; the naive baseline sets
/// `end-not-reached`; the run harness (`eval`) sets the last four.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Reason {
    /// Free moves to the postures that should have decided an area did not get there (the way
    /// was blocked or the posture is out of the arm's reach), so the area was left unknown
    /// instead of being called `W3`.
    ApproachUnreachable,
    /// Motions that should have decided an area ran out of their simulated-time budget
    /// (`primitive_timeout_s`), so the area was left unknown.
    PrimitiveTimeout,
    /// Motions that should have decided an area stopped making progress without touching
    /// anything (the drive could not follow its set point), so the area was left unknown.
    MotionBlocked,
    /// No motion was flown to decide an area (every line into it too shallow to fly, no
    /// fallback moved), so nothing supports a `W3` verdict and the area was left unknown.
    AreaUnflown,
    /// `max_sim_time_s` ran out with areas left.
    BudgetSimTime,
    /// `max_areas` areas of one lid were processed with areas left.
    BudgetAreas,
    /// `max_primitives` ran out with areas left.
    BudgetPrimitives,
    /// The pushing baseline's trace did not reach a lid's end.
    EndNotReached,
    /// The simulation produced non-finite state.
    Diverged,
    /// The backend could not be built (the rig or the ideal probe refused the world or config).
    RigError,
    /// The run panicked (a bug; `error` holds the message).
    Panic,
    /// The strategy is not registered in this process (`error` names it and the registered
    /// ones).
    UnknownStrategy,
}

impl Reason {
    /// Every reason, in report order.
    pub const ALL: [Reason; 12] = [
        Reason::ApproachUnreachable,
        Reason::PrimitiveTimeout,
        Reason::MotionBlocked,
        Reason::AreaUnflown,
        Reason::BudgetSimTime,
        Reason::BudgetAreas,
        Reason::BudgetPrimitives,
        Reason::EndNotReached,
        Reason::Diverged,
        Reason::RigError,
        Reason::Panic,
        Reason::UnknownStrategy,
    ];

    /// The name in records.
    pub fn name(self) -> &'static str {
        match self {
            Reason::ApproachUnreachable => "approach-unreachable",
            Reason::PrimitiveTimeout => "primitive-timeout",
            Reason::MotionBlocked => "motion-blocked",
            Reason::AreaUnflown => "area-unflown",
            Reason::BudgetSimTime => "budget-sim-time",
            Reason::BudgetAreas => "budget-areas",
            Reason::BudgetPrimitives => "budget-primitives",
            Reason::EndNotReached => "end-not-reached",
            Reason::Diverged => "diverged",
            Reason::RigError => "rig-error",
            Reason::Panic => "panic",
            Reason::UnknownStrategy => "unknown-strategy",
        }
    }
}

impl std::fmt::Display for Reason {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_the_serde_names() {
        for r in Reason::ALL {
            assert_eq!(
                serde_json::to_string(&r).unwrap(),
                format!("\"{}\"", r.name())
            );
            let back: Reason = serde_json::from_str(&format!("\"{r}\"")).unwrap();
            assert_eq!(back, r);
        }
    }
}
