//! The planner on the ideal backend: what already reaches the figures, and what every run
//! must be (ends, scored, with its record fields).

mod common;

use pullsense::config::Config;
use pullsense::eval::{Backend, RunSettings, RunStatus, run_world};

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
        assert_eq!(r.status, pullsense::eval::RunStatus::Complete, "{name}");
        assert!(m.coverage >= 0.99, "{name}: coverage {}", m.coverage);
        assert!(
            m.shape_error_max_m <= 5e-4,
            "{name}: shape error {}",
            m.shape_error_max_m
        );
        // Measured: at most 0.22% (bent-slot); fig18-complex, whose slivers past its convex
        // corners only lines grazing two corners reach, went from 1.12% to 0 with `graze` and
        // the rule that a bulge over a chord lies inside `G`.
        assert!(
            m.false_w3_m <= 0.01 * m.touchable_length_m,
            "{name}: false W3 {}",
            m.false_w3_m
        );
        assert!(r.traces >= 2 && r.insertions >= 1, "{name}");
    }
}

#[test]
fn every_hand_made_world_is_explored_and_scored_in_full() {
    for f in common::world_files() {
        let w = common::load(&f);
        let out = run_ideal(&w);
        let r = &out.record;
        assert_eq!(r.status, RunStatus::Complete, "{}", r.world);
        assert!(
            r.metrics.coverage >= 0.95,
            "{}: coverage {}",
            r.world,
            r.metrics.coverage
        );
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
            "primitives",
            "cases",
            "found_by",
        ] {
            assert!(json.get(key).is_some(), "record lacks {key}");
        }
        // How the result was found: the cases add up to the traces that gained something, and
        // every area a pass entered is counted under its family.
        for key in ["1", "2-1", "2-2", "2-3", "3", "4"] {
            assert!(json["cases"].get(key).is_some(), "cases lacks {key}");
        }
        let k = r.cases;
        let cases =
            k.reached + k.jump_inside + k.jump_outside + k.left_free + k.pushing + k.stalled;
        assert!(
            cases <= r.traces,
            "{}: {cases} cases, {} traces",
            r.world,
            r.traces
        );
        assert!(cases > 0, "{}", r.world);
        let entered: u64 = r.found_by.passes.values().sum();
        assert!(entered > 0, "{}: {:?}", r.world, r.found_by);
        assert_eq!(
            json["found_by"]["passes"].as_object().unwrap().len(),
            pullsense::planner::PassFamily::ALL.len(),
            "every family is listed, even at zero"
        );
        assert!(r.primitives >= r.insertions + r.swings + r.traces);
    }
}

#[test]
fn the_tracing_cases_and_the_escape_occur_across_the_hand_made_and_some_random_worlds() {
    use pullsense::world::{Family, World, generate};
    let mut total = pullsense::planner::PlannerCounters::default();
    let mut cases = pullsense::planner::CaseCounts::default();
    let hand = common::world_files().into_iter().map(|f| common::load(&f));
    let random = (0..25).map(|seed| World::from_file(&generate(seed, Family::Mixed)).unwrap());
    for w in hand.chain(random) {
        let out = run_ideal(&w);
        let exp = out.exploration.expect("explored");
        let (c, k) = (exp.counters, exp.cases);
        cases.reached += k.reached;
        cases.jump_inside += k.jump_inside;
        cases.jump_outside += k.jump_outside;
        cases.pushing += k.pushing;
        total.escapes += c.escapes;
        total.w2_closures += c.w2_closures;
        total.w3_verdicts += c.w3_verdicts;
        total.swings += c.swings;
        total.known_closures += c.known_closures;
    }
    // Cases 2-3 and 4 do not occur on these worlds with the ideal backend (its tip never
    // loses the surface and never stalls).
    assert!(
        cases.reached > 0 && cases.jump_inside > 0 && cases.jump_outside > 0 && cases.pushing > 0,
        "{cases:?}"
    );
    assert!(
        total.escapes > 0 && total.w2_closures > 0 && total.w3_verdicts > 0 && total.swings > 0,
        "{total:?}"
    );
    // The known closure (`known::joins`, unit-tested there) fired on these worlds until a lid
    // end stopped counting as a new point and a bulge over a chord had to lie inside `G`; it
    // now fires on none of them, nor on `mixed` seeds 0..400: the stretches it closed were
    // areas made from such points.
}

#[test]
fn the_fast_approach_saves_insertion_time_and_changes_no_decision() {
    // On exact geometry a touch is the same at any speed, so flying the known-clear stretches
    // fast must leave every sensed point and decision as it was, and only cost less time.
    let mut slow = Config::default();
    slow.rig.approach_speed_mps = 0.0;
    let mut fast = Config::default();
    fast.rig.approach_speed_mps = 0.2;
    let mut saved = 0;
    for name in ["fig17-pit", "stepped-pit", "undercut-pocket"] {
        let w = common::hand_made(name);
        let run = |config: Config| {
            run_world(
                &w,
                &RunSettings {
                    backend: Backend::Ideal,
                    config,
                    ..Default::default()
                },
            )
        };
        let (fast, slow) = (run(fast.clone()), run(slow.clone()));
        let (f, s) = (&fast.record, &slow.record);
        let (ef, es) = (fast.exploration.unwrap(), slow.exploration.unwrap());
        assert_eq!(ef.w1, es.w1, "{name}");
        assert_eq!(ef.registered, es.registered, "{name}");
        assert_eq!(
            (f.insertions, f.primitives),
            (s.insertions, s.primitives),
            "{name}"
        );
        let (tf, ts) = (f.time_by_primitive.insert_s, s.time_by_primitive.insert_s);
        assert!(tf <= ts + 1e-9, "{name}: {tf} s against {ts} s");
        if tf < 0.9 * ts {
            saved += 1;
        }
    }
    assert!(
        saved >= 2,
        "the fast approach saved 10% of insertion time in {saved} of 3 worlds"
    );
}
