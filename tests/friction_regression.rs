//! Friction regression: the pulling planner on the physics backend over a fixed set of worlds
//! at four `(mu_s, mu_k)` settings, and the pushing baseline beside it.
//!
//! Thresholds come from measured values with a margin (measured on 2026-12-13 with
//! `pullsense batch --worlds worlds/v-groove.toml worlds/round-bowl.toml worlds/sawtooth.toml
//! worlds/fig17-pit.toml random:1@5 random:1@9 random:1@12 --mu-s S --mu-k K`):
//! - every pulling run complete (measured: all 28);
//! - coverage >= 0.95 (measured min 0.995, random-mixed-12 at (0.2, 0.2));
//! - pushing slide <= 1 mm (measured max 0.43 mm) and no jam (measured 0);
//! - shape error max <= 2 mm (measured max 1.19 mm);
//! - the naive baseline at the highest friction covers less than half of what pulling covers
//!   (measured mean coverage 0.04 vs 1.00).

mod common;

use pullsense::batch::{BatchJob, BatchRecord, run_batch};
use pullsense::config::Config;
use pullsense::eval::{Backend, RunRecord, RunSettings, Strategy};
use pullsense::world::{Family, World, generate};
use std::sync::{Arc, Mutex};

const FRICTION: [(f64, f64); 4] = [(0.2, 0.2), (0.5, 0.4), (0.8, 0.6), (1.0, 0.8)];

fn worlds() -> Vec<Arc<World>> {
    let mut w: Vec<World> = ["v-groove", "round-bowl", "sawtooth", "fig17-pit"]
        .into_iter()
        .map(common::hand_made)
        .collect();
    for seed in [5, 9, 12] {
        w.push(World::from_file(&generate(seed, Family::Mixed)).unwrap());
    }
    w.into_iter().map(Arc::new).collect()
}

/// Every world at every friction setting, `strategy`, on the physics backend: records by
/// friction setting, each in world order.
fn runs(strategy: Strategy, friction: &[(f64, f64)]) -> Vec<Vec<RunRecord>> {
    let worlds = worlds();
    let mut jobs = Vec::new();
    for (f, &(mu_s, mu_k)) in friction.iter().enumerate() {
        let mut config = Config::default();
        config.rig.mu_s = mu_s;
        config.rig.mu_k = mu_k;
        for (i, w) in worlds.iter().enumerate() {
            jobs.push(BatchJob {
                index: (f * worlds.len() + i) as u64,
                world: w.clone(),
                settings: RunSettings {
                    backend: Backend::Physics,
                    strategy,
                    config: config.clone(),
                    seed: 0,
                },
            });
        }
    }
    let out: Mutex<Vec<BatchRecord>> = Mutex::new(Vec::new());
    run_batch(&jobs, 0, &|_| false, &|r| out.lock().unwrap().push(r)).unwrap();
    let mut all = out.into_inner().unwrap();
    all.sort_by_key(|r| r.index);
    all.chunks(worlds.len())
        .map(|c| c.iter().map(|r| r.run.clone()).collect())
        .collect()
}

fn mean_coverage(r: &[RunRecord]) -> f64 {
    r.iter().map(|r| r.metrics.coverage).sum::<f64>() / r.len() as f64
}

#[test]
fn pulling_succeeds_at_every_friction_setting() {
    let success = Config::default().success;
    for (records, (mu_s, mu_k)) in runs(Strategy::Pulling, &FRICTION).iter().zip(FRICTION) {
        for r in records {
            let m = &r.metrics;
            let what = format!(
                "{} at ({mu_s}, {mu_k}): {} coverage {:.3} slide {:.2} mm jams {} shape {:.2} mm",
                r.world,
                r.status,
                m.coverage,
                r.pushing_slide_m * 1e3,
                r.jam_events,
                m.shape_error_max_m * 1e3
            );
            println!("{what}");
            assert_eq!((r.mu_s, r.mu_k), (mu_s, mu_k));
            assert_eq!(r.status, pullsense::eval::RunStatus::Complete, "{what}");
            assert!(m.coverage >= 0.95, "{what}");
            assert!(r.pushing_slide_m <= 1e-3, "{what}");
            assert_eq!(r.jam_events, 0, "{what}");
            assert!(m.shape_error_max_m <= 2e-3, "{what}");
            assert!(r.succeeded(&success), "{what}");
        }
    }
}

#[test]
fn pushing_baseline_falls_behind_with_friction() {
    let high = [FRICTION[3]];
    let naive = runs(Strategy::Naive, &high);
    let pulling = runs(Strategy::Pulling, &high);
    let (n, p) = (mean_coverage(&naive[0]), mean_coverage(&pulling[0]));
    println!(
        "mean coverage at {:?}: naive {n:.3}, pulling {p:.3}",
        high[0]
    );
    assert!(
        naive[0]
            .iter()
            .all(|r| r.strategy == pullsense::eval::Strategy::Naive)
    );
    assert!(n < 0.5 * p, "naive {n:.3} vs pulling {p:.3}");
}
