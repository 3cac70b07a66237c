//! One physics step: bare rapier (the same bodies, joints and colliders driven by a replay of the
//! rig's own joint torques: no controller, hooks or sensing) against the full rig (controller +
//! friction hook + sensors + counters), over the same 2000-step episode with the probe pressed
//! on a floor. Both report time per episode and steps per second.

use criterion::{BatchSize, Criterion, Throughput, criterion_group, criterion_main};
use pullsense::geometry::v2;
use pullsense::probe::Probe;
use pullsense::sim::{Command, EndGoal, Rig, RigConfig};
use pullsense::world::World;
use std::hint::black_box;

const STEPS: usize = 2000;

fn pressed_rig() -> Rig {
    let text = include_str!("../worlds/shallow-dish.toml");
    let world = World::from_toml_str(text, "shallow-dish").unwrap();
    // One friction coefficient, so that the hook-free replay sees the very same contacts.
    let cfg = RigConfig {
        mu_s: 0.5,
        mu_k: 0.5,
        ..RigConfig::default()
    };
    let mut rig = Rig::new(&world, &cfg).unwrap();
    let l = rig.arm().probe_m;
    rig.reset(v2(0.0, l), -std::f64::consts::FRAC_PI_2 + 0.4)
        .unwrap();
    rig.insert(0.3);
    rig
}

/// Drag the end joint along the floor with the tracing torque on the probe (a pulling trace).
fn dragging(rig: &Rig, k: usize) -> Command {
    let s = rig.sensors();
    let v = v2(-0.1, 0.0);
    Command {
        target: s.joint_pos + v * (k as f64 * 0.001),
        target_vel: v,
        end: EndGoal::Torque(-0.3),
    }
}

fn step(c: &mut Criterion) {
    // The rig's own torques over the episode, for the bare replay.
    let mut rig = pressed_rig();
    let start = rig.sensors().joint_pos;
    let mut torques = Vec::with_capacity(STEPS);
    for k in 0..STEPS {
        let mut cmd = dragging(&rig, 0);
        cmd.target = start + cmd.target_vel * (k as f64 * 0.001);
        rig.step(cmd);
        torques.push(rig.torques());
    }
    let mut g = c.benchmark_group("step");
    g.sample_size(30)
        .throughput(Throughput::Elements(STEPS as u64));
    g.bench_function("bare_rapier", |b| {
        b.iter_batched(
            || pressed_rig().into_scene(),
            |mut scene| {
                for tau in &torques {
                    scene.apply_joint_torques(*tau);
                    scene.physics.step();
                }
                black_box(scene)
            },
            BatchSize::PerIteration,
        )
    });
    g.bench_function("full_rig", |b| {
        b.iter_batched(
            pressed_rig,
            |mut rig| {
                let start = rig.sensors().joint_pos;
                for k in 0..STEPS {
                    let mut cmd = dragging(&rig, 0);
                    cmd.target = start + cmd.target_vel * (k as f64 * 0.001);
                    black_box(rig.step(cmd).contacts.len());
                }
                rig
            },
            BatchSize::PerIteration,
        )
    });
    g.finish();
}

criterion_group!(benches, step);
criterion_main!(benches);
