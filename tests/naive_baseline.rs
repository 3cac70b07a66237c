//! The pushing baseline of Fig. 2(a): inserted a quarter of the lid from one end, it follows
//! the surface to both lid ends holding the probe at its lean, pulled one way and pushed the
//! other. Without friction it traces a V groove and a round bowl (70° rim) to both ends; at
//! (1.0, 0.8) the pushed side jams on both, and the pulled side still reaches its end.

mod common;

use pullsense::config::Config;
use pullsense::eval::{Backend, RunRecord, RunSettings, RunStatus, Strategy, run_world};

fn naive(world: &str, mu_s: f64, mu_k: f64) -> RunRecord {
    let world = common::hand_made(world);
    let mut config = Config::default();
    config.rig.mu_s = mu_s;
    config.rig.mu_k = mu_k;
    let settings = RunSettings {
        backend: Backend::Physics,
        strategy: Strategy::NAIVE,
        config,
        seed: 0,
    };
    let r = run_world(&world, &settings).record;
    println!(
        "naive {} at ({mu_s}, {mu_k}): {} coverage {:.3} jams {} traces {} pushing slide {:.1} mm",
        r.world,
        r.status,
        r.metrics.coverage,
        r.jam_events,
        r.traces,
        r.pushing_slide_m * 1e3
    );
    r
}

#[test]
fn naive_traces_a_v_groove_and_a_round_bowl_to_both_ends_without_friction() {
    for world in ["v-groove", "round-bowl"] {
        let r = naive(world, 0.0, 0.0);
        // Complete: both sides reached their lid end (measured coverage 1.000 on both).
        assert_eq!(r.status, RunStatus::Complete, "{world}");
        assert!(
            r.metrics.coverage >= 0.95,
            "{world}: {}",
            r.metrics.coverage
        );
        // One side is pushed: the probe slid along the surface tip first (measured 68 and
        // 268 mm).
        assert!(r.pushing_slide_m > 0.02, "{world}: {}", r.pushing_slide_m);
    }
}

#[test]
fn with_friction_the_pushed_side_jams_and_the_pulled_side_still_reaches_its_end() {
    for world in ["v-groove", "round-bowl"] {
        let r = naive(world, 1.0, 0.8);
        // Measured: incomplete with 1 and 2 jams, coverage 0.257 and 0.304 (the pulled side,
        // from the insertion to `A0`, and nothing of the pushed one).
        assert_eq!(r.status, RunStatus::Incomplete, "{world}");
        assert!(r.jam_events >= 1, "{world}: no jam");
        assert!(
            (0.15..0.6).contains(&r.metrics.coverage),
            "{world}: {}",
            r.metrics.coverage
        );
    }
}
