//! The pushing baseline of Fig. 2(a) without friction: inserted a quarter of the lid from one
//! end, it traces a V groove to both lid ends (a trace that got where it was sent is not a jam).

mod common;

use pullsense::config::Config;
use pullsense::eval::{Backend, RunSettings, Strategy, run_world};

#[test]
fn naive_traces_the_v_groove_to_both_ends_without_friction() {
    let world = common::hand_made("v-groove");
    let mut config = Config::default();
    config.rig.mu_s = 0.0;
    config.rig.mu_k = 0.0;
    let settings = RunSettings {
        backend: Backend::Physics,
        strategy: Strategy::Naive,
        config,
        seed: 0,
    };
    let r = run_world(&world, &settings).record;
    println!(
        "naive v-groove at mu 0: {} coverage {:.3} jams {} traces {}",
        r.status, r.metrics.coverage, r.jam_events, r.traces
    );
    // Complete: both sides reached their lid end.
    assert_eq!(r.status, pullsense::eval::RunStatus::Complete);
    // Measured 0.743 (the stretch between the insertion and the bottom is jumped over).
    assert!(r.metrics.coverage >= 0.6, "coverage {}", r.metrics.coverage);
}
