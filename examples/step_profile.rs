//! Steps the bench episode for instruction counting: `step_profile setup|bare|rig`.
//! `valgrind --tool=callgrind target/release/examples/step_profile rig` minus `setup` gives the
//! rig's instructions per episode; likewise `bare`.
use pullsense::geometry::v2;
use pullsense::probe::Probe;
use pullsense::sim::{Command, EndGoal, Rig, RigConfig};
use pullsense::world::World;

const STEPS: usize = 5000;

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

fn drag(rig: &mut Rig, steps: usize) -> Vec<[f64; 3]> {
    let start = rig.sensors().joint_pos;
    let v = v2(-0.02, 0.0);
    (0..steps)
        .map(|k| {
            rig.step(Command {
                target: start + v * (k as f64 * 0.001),
                target_vel: v,
                end: EndGoal::Torque(-0.3),
            });
            rig.torques()
        })
        .collect()
}

fn main() {
    let mode = std::env::args().nth(1).unwrap_or_default();
    let torques = drag(&mut pressed_rig(), STEPS);
    let mut rig = pressed_rig();
    match mode.as_str() {
        "bare" => {
            let mut scene = rig.into_scene();
            for tau in &torques {
                scene.apply_joint_torques(*tau);
                scene.physics.step();
            }
            println!("{:?}", scene.physics.bodies[scene.bodies[3]].translation());
        }
        "rig" => {
            drag(&mut rig, STEPS);
            println!("{:?}", rig.sensors().joint_pos);
        }
        "time" => {
            // Interleaved wall-clock timing: the minimum of 15 rounds of each, per step.
            let (mut best_bare, mut best_rig) = (f64::INFINITY, f64::INFINITY);
            for _ in 0..15 {
                let mut scene = pressed_rig().into_scene();
                let t0 = std::time::Instant::now();
                for tau in &torques {
                    scene.apply_joint_torques(*tau);
                    scene.physics.step();
                }
                best_bare = best_bare.min(t0.elapsed().as_secs_f64());
                let mut rig = pressed_rig();
                let t0 = std::time::Instant::now();
                drag(&mut rig, STEPS);
                best_rig = best_rig.min(t0.elapsed().as_secs_f64());
            }
            let per = |t: f64| 1e6 * t / STEPS as f64;
            println!(
                "bare {:.2} µs/step, rig {:.2} µs/step, ratio {:.3}, rig {:.0}x real time",
                per(best_bare),
                per(best_rig),
                best_rig / best_bare,
                0.001 * STEPS as f64 / best_rig
            );
        }
        _ => {}
    }
}
