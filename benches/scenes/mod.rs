//! The named scene of the step benchmark: a probe pressed on the shallow dish and dragged.
//! Shared by `benches/step.rs` and `examples/step_profile.rs`.

use pullsense::geometry::v2;
use pullsense::probe::{Insertion, Probe};
use pullsense::sim::{Command, EndGoal, Rig, RigConfig};
use pullsense::world::World;

/// A rig on the shallow dish with the tip resting on its floor. One friction coefficient, so that
/// a hook-free replay of its torques sees the very same contacts.
pub fn pressed_rig() -> Rig {
    let text = include_str!("../../worlds/shallow-dish.toml");
    let world = World::from_toml_str(text, "shallow-dish").unwrap();
    let cfg = RigConfig {
        mu_s: 0.5,
        mu_k: 0.5,
        ..RigConfig::default()
    };
    let mut rig = Rig::new(&world, &cfg).unwrap();
    let l = rig.arm().probe_m;
    rig.reset(v2(0.0, l), -std::f64::consts::FRAC_PI_2 + 0.4)
        .unwrap();
    rig.insert(Insertion::slow(0.3));
    rig
}

/// Pull the end joint along the floor at `speed_mps` (away from the tip) under the tracing torque
/// for `steps` steps; returns the joint torques of every step.
pub fn drag(rig: &mut Rig, steps: usize, speed_mps: f64) -> Vec<[f64; 3]> {
    let start = rig.sensors().joint_pos;
    let v = v2(-speed_mps, 0.0);
    let dt = rig.config().dt_s;
    (0..steps)
        .map(|k| {
            rig.step(Command {
                target: start + v * (k as f64 * dt),
                target_vel: v,
                end: EndGoal::Torque(-0.3),
            });
            rig.torques()
        })
        .collect()
}
