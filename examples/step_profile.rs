//! The step benchmark's episode, for steadier measurements than criterion gets on a noisy VM:
//! `step_profile time` interleaves 15 rounds of bare and full stepping and keeps the minimum;
//! `valgrind --tool=callgrind target/release/examples/step_profile bare|rig`, minus the
//! `setup` run, counts the instructions of 5000 steps of each.

#[path = "../benches/scenes/mod.rs"]
mod scenes;

use scenes::{drag, pressed_rig};
use std::time::Instant;

const STEPS: usize = 5000;
const SPEED_MPS: f64 = 0.02;

fn bare(torques: &[[f64; 3]]) -> f64 {
    let mut scene = pressed_rig().into_scene();
    let t0 = Instant::now();
    for tau in torques {
        scene.apply_joint_torques(*tau);
        scene.physics.step();
    }
    t0.elapsed().as_secs_f64()
}

fn full() -> f64 {
    let mut rig = pressed_rig();
    let t0 = Instant::now();
    drag(&mut rig, STEPS, SPEED_MPS);
    t0.elapsed().as_secs_f64()
}

fn main() {
    let mode = std::env::args().nth(1).unwrap_or_default();
    let torques = drag(&mut pressed_rig(), STEPS, SPEED_MPS);
    match mode.as_str() {
        "bare" => {
            bare(&torques);
        }
        "rig" => {
            full();
        }
        "time" => {
            let (mut b, mut r) = (f64::INFINITY, f64::INFINITY);
            for _ in 0..15 {
                b = b.min(bare(&torques));
                r = r.min(full());
            }
            let per = |t: f64| 1e6 * t / STEPS as f64;
            println!(
                "bare {:.2} µs/step, rig {:.2} µs/step, ratio {:.3}, rig {:.0}x real time",
                per(b),
                per(r),
                r / b,
                0.001 * STEPS as f64 / r
            );
        }
        _ => {
            pressed_rig();
        }
    }
}
