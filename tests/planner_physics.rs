//! The planner on the physics rig, on the worlds whose physics differs most from the ideal
//! backend's: flat treads a probe ends up standing normal to, and a pocket under an overhang.

mod common;

use pullsense::config::Config;
use pullsense::eval::{Backend, RunSettings, run_world};
use pullsense::planner::Fallback;

/// A physics run of `w` with `config`.
fn run_physics(w: &pullsense::world::World, config: Config) -> pullsense::eval::RunOutput {
    run_world(
        w,
        &RunSettings {
            backend: Backend::Physics,
            config,
            ..Default::default()
        },
    )
}

fn physics(name: &str) -> pullsense::eval::RunOutput {
    run_physics(&common::hand_made(name), Config::default())
}

#[test]
fn a_probe_standing_normal_to_a_tread_is_tilted_and_the_steps_are_traced() {
    let out = physics("stepped-pit");
    let r = &out.record;
    let x = out.exploration.expect("explored");
    let c = x.counters;
    // On the flat treads the search ends with the probe near the normal, where pulling lifts
    // the tip at once; the tilted retry is what lets the trace hold.
    let tilted = x.found_by.fallbacks[&pullsense::planner::Fallback::TiltedRetry];
    assert!(tilted > 0, "{:?}", x.found_by);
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
    development_world(20018)
}

/// The random `mixed` development world of `seed`.
fn development_world(seed: u64) -> pullsense::world::World {
    pullsense::batch::random_worlds(pullsense::batch::RandomSpec {
        count: 1,
        family: pullsense::world::Family::Mixed,
        seed,
    })
    .remove(0)
}

/// A physics run of `w` with insertions at `mps` (the default otherwise).
fn at_insert_speed(w: &pullsense::world::World, mps: f64) -> pullsense::eval::RunOutput {
    let mut config = Config::default();
    config.rig.insert_speed_mps = mps;
    run_physics(w, config)
}

fn physics_world(w: &pullsense::world::World) -> pullsense::eval::RunOutput {
    run_physics(w, Config::default())
}

fn false_w3_frac(r: &pullsense::eval::RunRecord) -> f64 {
    r.metrics.false_w3_m / r.metrics.touchable_length_m
}

/// The batch criteria on false `W3` (at most 2% of the touchable length) and coverage (0.95).
fn assert_meets_w3_and_coverage(r: &pullsense::eval::RunRecord) {
    assert!(false_w3_frac(r) <= 0.02, "false W3 {:.3}", false_w3_frac(r));
    assert!(
        r.metrics.coverage >= 0.95,
        "coverage {}",
        r.metrics.coverage
    );
}

#[test]
fn a_wall_met_only_at_grazing_angles_is_felt_not_claimed_w3() {
    use pullsense::planner::Fallback;
    let w = grazed_wall_world();
    let run = |config: Config| run_physics(&w, config).record;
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
    without.planner = without.planner.without_fallback(Fallback::FeltGraze);
    let bare = run(without);
    assert!(
        false_w3_frac(&bare) > 0.05,
        "false W3 {:.3}",
        false_w3_frac(&bare)
    );
}

#[test]
fn a_search_that_slides_round_a_corner_goes_back_and_the_pocket_past_it_is_not_claimed_w3() {
    // A development world where the local concave point search in an area along a wall closes
    // in on the wall's lower corner, and its insertion along the ray through the corner slides
    // round it onto the surface beyond. Traced from there, the areas would be registered
    // reversed and claimed W3 over traced contour; the search goes back instead. At 0.05 m/s
    // insertions (at the default speed fewer searches round an end).
    let out = at_insert_speed(&development_world(40036), 0.05);
    let rounded = out.exploration.as_ref().unwrap().counters.rounded_ends;
    assert!(rounded > 0, "no search rounded an end");
    let r = &out.record;
    // Measured with the rule: false W3 0, coverage 0.997.
    assert_meets_w3_and_coverage(r);
}

#[test]
fn a_trace_whose_tip_skips_past_its_end_has_reached_it() {
    // A slot bent to a blind end. A trace towards the end A of an area on the branch's floor
    // lost the surface for a few samples as the probe's side met the lid's corner, and its tip
    // came down 2 mm past A; registered from there, the stretch from A to that point was
    // reversed against the contour, and the areas that grew from it were claimed W3 (measured
    // before the rule: 50.9 mm false, 27% of the touchable length).
    let r = &at_insert_speed(&development_world(50078), 0.05).record;
    // Measured with the rule at 0.05 m/s insertions (the default then): false W3 2.5 mm (1.3%),
    // coverage 0.990.
    assert_meets_w3_and_coverage(r);
}

#[test]
fn a_search_that_cannot_get_back_into_its_area_splits_it_instead_of_tracing_from_outside() {
    // At 0.1 m/s insertions. A pocket under the left lip. The search in the area along the wall
    // above the lip's lower corner rounded the corner onto the pocket's floor, and the lines
    // back to its points on the wall lie along that wall: each re-approach touched it on the
    // way in. Traced from the floor, the areas were reversed and one was claimed W3 with the
    // pocket behind it (measured at 0.1 m/s before the rule: 52.5 mm false, 19% of the
    // touchable length).
    let r = &at_insert_speed(&development_world(50013), 0.1).record;
    // Measured with the rule: false W3 1.0 mm (0.4%), coverage 0.999.
    assert_meets_w3_and_coverage(r);
}

#[test]
fn a_jump_behind_the_trace_does_not_split_the_way_ahead() {
    // At 0.1 m/s insertions. A wavy surface whose plateau reaches the lid's line. The first
    // trace, heading for A0 from the plateau's edge, slid off it backwards and met the far side
    // of the valley behind, inside the lid's area; taken as Case 2-1 it made an area reversed
    // against the contour, and the run registered 400 areas, nearly all reversed (incomplete,
    // budget-areas).
    let r = &at_insert_speed(&development_world(50104), 0.1).record;
    // Measured with the rule: complete with 9 areas, coverage 1.000.
    assert_eq!(r.status, pullsense::eval::RunStatus::Complete);
    assert!(r.areas_registered < 40, "{} areas", r.areas_registered);
    assert_meets_w3_and_coverage(r);
}

#[test]
fn a_wall_just_in_front_of_its_chord_is_entered_not_claimed_w3() {
    // At 0.075 m/s insertions. A slanted slot bent to a blind end. The area from the lid's end
    // down to the branch's floor had its chord 0.4 mm behind the slot's straight overhanging
    // wall; every pass met that wall nearly along the chord and reached the chord's line only
    // 10 mm after the touch, so no touch counted, and the wall was claimed W3 with the branch
    // (measured before the rule: 120 mm false, 43% of the touchable length, coverage 0.573).
    let r = &at_insert_speed(&development_world(50002), 0.075).record;
    // Measured with the rule: false W3 1.0 mm (0.4%), coverage 1.000.
    assert_meets_w3_and_coverage(r);
}

#[test]
fn a_tip_that_jumps_to_its_end_has_not_traced_the_way_there() {
    // At 0.075 m/s insertions. Two height-field pits under one lid. A trace down the left
    // pit's right wall sensed no tip contact along the way, and its tip came down beside P_fin
    // at the wall's foot 94 mm away; taken as Case 1, the wall's curved face between was recorded
    // as one straight W1 segment and never explored (measured before the rule: coverage 0.904).
    let r = &at_insert_speed(&development_world(40055), 0.075).record;
    // Measured with the rule: coverage 1.000, no false W3.
    assert_meets_w3_and_coverage(r);
}

#[test]
fn a_felt_touch_is_recorded_where_its_blocked_turn_sensed_the_surface() {
    use pullsense::planner::Fallback;
    // A slanted slot bent to a blind end: its straight overhanging wall is met only at grazing
    // angles, so the passes there end as felt touches, and a run of areas along the wall closes
    // on their points. Without their surface points in W1 the wall was known to the planner but
    // not in the sensed contour (measured with the chord rule of
    // `a_wall_just_in_front_of_its_chord_is_entered_not_claimed_w3` and without this one:
    // coverage 0.937; with neither, 0.958).
    let r = &physics_world(&development_world(40053)).record;
    let felt = r.found_by.fallbacks[&Fallback::FeltGraze];
    assert!(felt > 0, "felt-graze never fired: {:?}", r.found_by);
    // Measured with the rule: coverage 1.000, shape error 0.03 mm (the felt points lie on the
    // surface, not a radius off it).
    assert_meets_w3_and_coverage(r);
    assert!(
        r.metrics.shape_error_max_m <= 3e-4,
        "shape error {}",
        r.metrics.shape_error_max_m
    );
}

#[test]
fn a_joint_left_under_a_lip_at_a_lid_end_gets_clear_through_the_lids_column() {
    // A world whose ledge runs out under the lid from its right end: a trace can leave the end
    // joint just past the lid's end, below the ledge, where retracting along the probe, rising
    // and backing off all meet the ledge's underside. Moved along the lid into the lid's column
    // first, the joint gets out from under the ledge and the passes after it can start.
    let out = physics_world(&development_world(50145));
    let c = out.exploration.as_ref().expect("explored").counters;
    assert!(c.column_rungs > 0, "{c:?}");
    assert_meets_w3_and_coverage(&out.record);
}
