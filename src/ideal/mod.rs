//! The ideal backend: the probe's primitives computed geometrically on a [`World`], with exact
//! contacts and no dynamics — the setting of the paper's own simulations.
//!
//! The probe is a zero-thickness segment of the configured length (the paper's probe; evaluate
//! ideal runs against the oracle at radius 0). Motions are quasi-static: insertions and swings go
//! exactly to the first contact; while tracing the end joint advances in steps of `trace_step_m`
//! and after each step the probe turns in the torque's sense to the first contact (or back out of
//! the surface), so the tip follows the surface exactly. Simulated time is distance over the
//! configured speeds, so budgets mean the same as on the physics rig.

mod contact;
mod probe_impl;

pub use probe_impl::IdealProbe;

use crate::world::World;
