//! The planner on the ideal backend: what already reaches the figures, and what every run
//! must be (ends, scored, with its record fields).

mod common;

use pullsense::config::Config;
use pullsense::eval::{Backend, RunSettings, run_world};

fn run_ideal(w: &pullsense::world::World) -> pullsense::eval::RunOutput {
    run_world(
        w,
        &RunSettings {
            backend: Backend::Ideal,
            config: Config::default(),
            ..Default::default()
        },
    )
}

#[test]
fn every_hand_made_world_is_traced_by_pulling() {
    for f in common::world_files() {
        let out = run_ideal(&common::load(&f));
        let r = &out.record;
        let name = &r.world;
        let m = &r.metrics;
        assert_eq!(r.status, "complete", "{name}");
        assert!(m.coverage >= 0.99, "{name}: coverage {}", m.coverage);
        assert!(
            m.shape_error_max_m <= 5e-4,
            "{name}: shape error {}",
            m.shape_error_max_m
        );
        assert!(
            m.false_w3_m <= 0.01 * m.touchable_length_m,
            "{name}: false W3 {}",
            m.false_w3_m
        );
        assert!(r.traces >= 2 && r.insertions >= 1, "{name}");
    }
}

#[test]
fn every_hand_made_world_ends_with_a_scored_record() {
    for f in common::world_files() {
        let w = common::load(&f);
        let out = run_ideal(&w);
        let r = &out.record;
        assert!(
            r.status == "complete" || r.status == "incomplete",
            "{}: {}",
            r.world,
            r.status
        );
        assert!((0.0..=1.0).contains(&r.metrics.coverage));
        assert!(
            r.metrics.touchable_length_m > 0.0
                && r.metrics.contour_length_m >= r.metrics.touchable_length_m
        );
        let json = serde_json::to_value(r).unwrap();
        for key in [
            "world",
            "backend",
            "strategy",
            "seed",
            "mu_s",
            "mu_k",
            "tau0",
            "probe_length_m",
            "probe_radius_m",
            "status",
            "error",
            "contour_length_m",
            "touchable_length_m",
            "detected_length_m",
            "coverage",
            "w1_length_m",
            "w2_length_m",
            "w3_length_m",
            "false_w3_m",
            "unknown_left_m",
            "shape_error_max_m",
            "shape_error_mean_m",
            "pushing_slide_m",
            "jam_events",
            "stick_slip_events",
            "max_penetration_m",
            "insertions",
            "swings",
            "traces",
            "escapes",
            "areas_registered",
            "sim_time_s",
            "steps",
            "wall_time_s",
        ] {
            assert!(json.get(key).is_some(), "record lacks {key}");
        }
    }
}

#[test]
fn the_tracing_cases_and_the_escape_occur_across_the_hand_made_and_some_random_worlds() {
    use pullsense::world::{Family, World, generate};
    let mut total = pullsense::planner::explore::PlannerCounters::default();
    let hand = common::world_files().into_iter().map(|f| common::load(&f));
    let random = (0..25).map(|seed| World::from_file(&generate(seed, Family::Mixed)).unwrap());
    for w in hand.chain(random) {
        let out = run_ideal(&w);
        let c = out.exploration.expect("explored").counters;
        total.case1 += c.case1;
        total.case2_1 += c.case2_1;
        total.case2_2 += c.case2_2;
        total.case3 += c.case3;
        total.escapes += c.escapes;
        total.w2_closures += c.w2_closures;
        total.w3_verdicts += c.w3_verdicts;
        total.swings += c.swings;
        total.known_closures += c.known_closures;
    }
    // Cases 2-3 and 4 do not occur on these worlds with the ideal backend (its tip never
    // loses the surface and never stalls).
    assert!(
        total.case1 > 0 && total.case2_1 > 0 && total.case2_2 > 0 && total.case3 > 0,
        "{total:?}"
    );
    assert!(
        total.escapes > 0
            && total.w2_closures > 0
            && total.w3_verdicts > 0
            && total.swings > 0
            && total.known_closures > 0,
        "{total:?}"
    );
}
