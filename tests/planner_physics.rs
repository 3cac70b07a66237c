//! The planner on the physics rig, on the worlds whose physics differs most from the ideal
//! backend's: flat treads a probe ends up standing normal to, and a pocket under an overhang.

mod common;

use pullsense::config::Config;
use pullsense::eval::{Backend, RunSettings, run_world};
use pullsense::planner::Fallback;

fn physics(name: &str) -> pullsense::eval::RunOutput {
    run_world(
        &common::hand_made(name),
        &RunSettings {
            backend: Backend::Physics,
            config: Config::default(),
            ..Default::default()
        },
    )
}

#[test]
fn a_probe_standing_normal_to_a_tread_is_tilted_and_the_steps_are_traced() {
    let out = physics("stepped-pit");
    let r = &out.record;
    let c = out.exploration.expect("explored").counters;
    // On the flat treads the search ends with the probe near the normal, where pulling lifts
    // the tip at once; the tilted retry is what lets the trace hold.
    assert!(c.tilted_retries > 0, "{c:?}");
    assert_eq!(r.status, pullsense::eval::RunStatus::Complete, "{c:?}");
    assert!(
        r.metrics.coverage >= 0.95,
        "coverage {}",
        r.metrics.coverage
    );
    assert!(
        r.pushing_slide_m <= 1e-3,
        "pushing slide {}",
        r.pushing_slide_m
    );
    // The sensed points are the contacts on the probe's surface (axis point plus the lateral
    // offset), not its axis 1 mm off: measured 0.17 mm.
    assert!(
        r.metrics.shape_error_max_m <= 3e-4,
        "shape error {}",
        r.metrics.shape_error_max_m
    );
    assert!(r.areas_registered < 100, "{} areas", r.areas_registered);
}

#[test]
fn a_slot_met_only_at_grazing_angles_is_traced_through_the_graze_rules() {
    let out = physics("slanted-slot");
    let r = &out.record;
    let e = out.exploration.expect("explored");
    // No insertion holds on the slot's walls (every line into the slot meets them at a grazing
    // angle): the touches felt there (`felt-graze`) and the traces from the ends of the areas
    // left there (`end-traces`) are what reach them. Measured: felt-graze 72, end-traces 0-1.
    let graze = |f: Fallback| e.found_by.fallbacks.get(&f).copied().unwrap_or(0);
    let rescued = graze(Fallback::FeltGraze) + graze(Fallback::EndTraces);
    assert!(rescued >= 10, "{:?}", e.found_by);
    assert_eq!(
        r.status,
        pullsense::eval::RunStatus::Complete,
        "{:?}",
        e.counters
    );
    assert!(
        r.metrics.coverage >= 0.95,
        "coverage {}",
        r.metrics.coverage
    );
    assert!(
        r.pushing_slide_m <= 1e-3,
        "pushing slide {}",
        r.pushing_slide_m
    );
}

/// A development world whose left wall every pass line meets within about 15°: the preload
/// slides the tip off it, so no insertion's touch holds there.
fn grazed_wall_world() -> pullsense::world::World {
    pullsense::batch::random_worlds(pullsense::batch::RandomSpec {
        count: 1,
        family: pullsense::world::Family::Mixed,
        seed: 20018,
    })
    .remove(0)
}

fn false_w3_frac(r: &pullsense::eval::RunRecord) -> f64 {
    r.metrics.false_w3_m / r.metrics.touchable_length_m
}

#[test]
fn a_wall_met_only_at_grazing_angles_is_felt_not_claimed_w3() {
    use pullsense::planner::Fallback;
    let w = grazed_wall_world();
    let run = |config: Config| {
        run_world(
            &w,
            &RunSettings {
                backend: Backend::Physics,
                config,
                ..Default::default()
            },
        )
        .record
    };
    let full = run(Config::default());
    let felt = full.found_by.fallbacks[&Fallback::FeltGraze];
    assert!(felt > 0, "felt-graze never fired: {:?}", full.found_by);
    // Measured: false W3 0.5% of the touchable length, coverage 1.000.
    assert!(
        false_w3_frac(&full) <= 0.02,
        "false W3 {:.3}",
        false_w3_frac(&full)
    );
    assert!(
        full.metrics.coverage >= 0.95,
        "coverage {}",
        full.metrics.coverage
    );
    // Without the rule the wall shares an area with the untouchable pocket beyond its lip and
    // is claimed W3 with it (measured: 23% of the touchable length, coverage 0.79).
    let mut without = Config::default();
    without
        .planner
        .fallbacks
        .retain(|&f| f != Fallback::FeltGraze);
    let bare = run(without);
    assert!(
        false_w3_frac(&bare) > 0.05,
        "false W3 {:.3}",
        false_w3_frac(&bare)
    );
}
