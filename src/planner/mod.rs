//! The pulling-motion planner of Kaneko & Tsuji, on the sensor-only [`Probe`](crate::probe::Probe)
//! interface.
//!
//! This module depends on [`crate::geometry`] and [`crate::probe`] only: it never sees a world,
//! the oracle or the simulation (`tests/layering.rs` checks the imports). [`explore`] is the
//! loop, as a folder of parts; [`naive`] the pushing baseline; [`strategy`] the [`Planner`] trait
//! every strategy implements (the three built-ins and a user's); [`exploration`] what both
//! return; [`config`] every parameter and the named rules. The rest are the paper's pure pieces,
//! each a direct reading of a definition or theorem (and one rule of ours, [`known`]):
//! - [`area`]: unknown-area records `(A, B, posture1, posture2)`, the orientation rule (`V`), the
//!   registration rule of 4.3.3 and the `W2` closure;
//! - [`regions`]: `G` (quadrangle, two triangles, single posture), `V`, the wedge `T`, the initial
//!   pass of Theorem 1 and the swing limits of Theorems 2–3;
//! - [`known`]: whether the sensed contour already joins an area's ends;
//! - [`follower`]: the lean-holding surface follower (the naive baseline's law and the pushing
//!   twin's legs);
//! - [`tracing`]: the final state `(Y1, Y2)` of Definition 5 and the choice of `v ∈ K` and of the
//!   torque sign of Theorem 4.

pub mod area;
pub mod config;
mod counted;
pub mod exploration;
pub mod explore;
pub mod follower;
pub mod known;
pub mod naive;
pub mod primitive_time;
pub mod reason;
pub mod regions;
pub mod rules;
mod stepper;
pub mod strategy;
pub mod tracing;

pub use config::{Fallback, PassFamily, PlannerConfig, TracingLaw};
pub use counted::CountingProbe;
pub use exploration::{Case, CaseCounts, Exploration, FoundBy, PlannerCounters, Status};
pub use explore::explore;
pub use primitive_time::PrimitiveTime;
pub use reason::Reason;
pub use stepper::{Next, Stepper};
pub use strategy::{NaivePlanner, Planner, PullingPlanner, PushingPlanner, Setup};
