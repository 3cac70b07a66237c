//! One physics step: bare rapier (the same bodies, joints and colliders driven by a replay of the
//! rig's own joint torques: no controller, hooks or sensing) against the full rig (controller +
//! friction hook + sensors + counters), over the same 2000-step pulling episode with the probe
//! pressed on a floor. Both report time per episode and steps per second.

mod scenes;

use criterion::{BatchSize, Criterion, Throughput, criterion_group, criterion_main};
use scenes::{drag, pressed_rig};
use std::hint::black_box;

const STEPS: usize = 2000;
const SPEED_MPS: f64 = 0.1;

fn step(c: &mut Criterion) {
    let torques = drag(&mut pressed_rig(), STEPS, SPEED_MPS);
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
                black_box(drag(&mut rig, STEPS, SPEED_MPS));
                rig
            },
            BatchSize::PerIteration,
        )
    });
    g.finish();
}

criterion_group!(benches, step);
criterion_main!(benches);
