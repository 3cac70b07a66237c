//! The rules added for robustness on worlds no rule was tuned on, each on the development world
//! that showed the need (random `mixed` seeds below 1,000,000, copied here point for point so the
//! test does not depend on the generator): on the ideal backend, with the rule the run succeeds,
//! and where the rule can be switched off the failure comes back without it.

mod common;

use pullsense::config::Config;
use pullsense::eval::{Backend, RunOutput, RunSettings, RunStatus, run_world};
use pullsense::planner::{Fallback, PassFamily};
use pullsense::world::World;

fn run(w: &World, config: Config) -> RunOutput {
    run_world(
        w,
        &RunSettings {
            backend: Backend::Ideal,
            config,
            ..Default::default()
        },
    )
}

fn false_w3_frac(o: &RunOutput) -> f64 {
    let m = &o.record.metrics;
    m.false_w3_m / m.touchable_length_m
}

/// A narrow shaft whose walls run straight down from the lid's ends.
fn shaft() -> World {
    common::world_of(&[
        [-0.146766, -0.01626],
        [0.0, 0.0],
        [0.0, -0.138302],
        [-0.113195, -0.138302],
        [-0.113195, -0.180958],
        [0.042827, -0.180958],
        [0.042827, 0.0],
        [0.134275, -0.005033],
    ])
}

#[test]
fn wall_hug_traces_a_wall_the_probe_lies_along() {
    // Every pass into the shaft's walls lands with the probe lying along the wall, and the first
    // trace meets the lid's end with the probe's side at once. Without the retry the area is
    // halved again and again: the walls end up closed as slivers (`W2`) instead of traced
    // (`W1`), at many times the areas and the robot time.
    let with = run(&shaft(), Config::default());
    let r = &with.record;
    assert_eq!(r.status, RunStatus::Complete, "{:?}", r.reason);
    assert!(r.metrics.coverage >= 0.99, "{}", r.metrics.coverage);
    assert!(r.found_by.fallbacks[&Fallback::WallHug] > 0);
    let mut off = Config::default();
    off.planner = off.planner.without_fallback(Fallback::WallHug);
    let without = run(&shaft(), off);
    let w = &without.record;
    assert!(r.areas_registered * 4 < w.areas_registered);
    assert!(r.sim_time_s * 2.0 < w.sim_time_s);
    assert!(w.metrics.w2_length_m > 2.0 * r.metrics.w2_length_m + 0.1);
}

#[test]
fn a_lid_end_is_never_a_new_point() {
    // A pit whose right lip overhangs it: a pass aimed at the bottom corner from the lid's end
    // can meet that end (a known point); were it taken as new, the trace from it would leave
    // the pit over the lip and an area spanning the right wall would be claimed W3.
    let w = common::world_of(&[
        [-0.097648, 0.0],
        [0.0, 0.0],
        [0.045355, -0.190198],
        [0.053431, -0.188022],
        [0.061507, -0.183922],
        [0.069583, -0.180827],
        [0.077659, -0.181575],
        [0.085734, -0.185856],
        [0.09381, -0.1898],
        [0.101886, -0.188882],
        [0.109962, -0.18185],
        [0.118038, -0.172321],
        [0.126114, -0.16646],
        [0.13419, -0.168377],
        [0.142266, -0.176868],
        [0.150342, -0.186169],
        [0.158418, -0.190194],
        [0.166494, -0.186967],
        [0.17457, -0.179814],
        [0.182646, -0.174514],
        [0.190722, -0.174841],
        [0.198798, -0.180064],
        [0.206874, -0.186198],
        [0.21495, -0.189672],
        [0.223026, -0.190148],
        [0.231102, -0.190198],
        [0.231102, -0.022322],
        [0.207202, -0.022322],
        [0.207202, 0.0],
        [0.325556, -0.022811],
    ]);
    let o = run(&w, Config::default());
    assert_eq!(o.record.status, RunStatus::Complete);
    assert!(o.record.metrics.coverage >= 0.99);
    assert!(false_w3_frac(&o) <= 0.01, "{}", false_w3_frac(&o));
}

#[test]
fn the_end_joint_stays_in_the_lids_column_and_a_pass_that_never_started_is_no_evidence() {
    // A wide pit with an undercut pocket under its left lip: a trace along the floor could
    // drive the joint in under the lip, where no free move brings the probe back out, and
    // passes that never started would count as evidence for W3. The trace stops at the edge of
    // the lid's column instead.
    let w = common::world_of(&[
        [-0.081538, 0.0],
        [0.0, 0.0],
        [0.0, -0.02365],
        [-0.064306, -0.02365],
        [-0.064306, -0.096652],
        [-0.056276, -0.095247],
        [-0.048246, -0.093696],
        [-0.040215, -0.092045],
        [-0.032185, -0.090351],
        [-0.024155, -0.088671],
        [-0.016125, -0.087063],
        [-0.008095, -0.085585],
        [-0.000065, -0.08429],
        [0.007965, -0.083222],
        [0.015995, -0.082419],
        [0.024025, -0.081909],
        [0.032056, -0.081705],
        [0.040086, -0.081812],
        [0.048116, -0.08222],
        [0.056146, -0.082908],
        [0.064176, -0.083845],
        [0.072206, -0.084988],
        [0.080236, -0.08629],
        [0.088266, -0.087696],
        [0.096296, -0.089148],
        [0.104327, -0.090591],
        [0.112357, -0.091967],
        [0.120387, -0.093229],
        [0.128417, -0.094331],
        [0.136447, -0.095239],
        [0.144477, -0.09593],
        [0.152507, -0.096391],
        [0.160537, -0.09662],
        [0.168567, -0.09663],
        [0.176597, -0.096441],
        [0.184628, -0.096087],
        [0.192658, -0.095607],
        [0.200688, -0.095049],
        [0.208718, -0.094465],
        [0.216748, -0.093908],
        [0.224778, -0.093429],
        [0.232808, -0.093078],
        [0.240838, -0.092898],
        [0.248868, -0.092924],
        [0.256899, -0.093182],
        [0.264929, -0.093686],
        [0.272959, -0.094441],
        [0.280989, -0.095436],
        [0.289019, -0.096652],
        [0.299797, 0.0],
        [0.447636, -0.010217],
    ]);
    let o = run(&w, Config::default());
    assert_eq!(
        o.record.status,
        RunStatus::Complete,
        "{:?}",
        o.record.reason
    );
    assert!(
        o.record.metrics.coverage >= 0.99,
        "{}",
        o.record.metrics.coverage
    );
    assert!(false_w3_frac(&o) <= 0.01);
    // Below the lid's line (y = 0, from x = 0 to 0.2998) the joint ends every primitive between
    // the normals at the lid's ends (to within the 1 mm a trace takes to stop).
    for &(j, _) in &o.exploration.unwrap().postures {
        assert!(j.y >= 0.0 || (-0.001..=0.3008).contains(&j.x), "{j:?}");
    }
}

#[test]
fn graze_lines_reach_past_a_corner_into_a_pocket() {
    // A development world (mixed, seed 100088) with a stretch behind a corner that only the
    // lines grazing it from inside a lid end reach: without them the run claims more than 2%
    // of the touchable contour as never touchable.
    let w = pullsense::batch::random_worlds(pullsense::batch::RandomSpec {
        count: 1,
        family: pullsense::world::Family::Mixed,
        seed: 100088,
    })
    .remove(0);
    let o = run(&w, Config::default());
    assert_eq!(o.record.status, RunStatus::Complete);
    assert!(false_w3_frac(&o) <= 0.02, "{}", false_w3_frac(&o));
    assert!(o.record.found_by.passes[&PassFamily::Graze] > 0);
    let mut off = Config::default();
    off.planner.passes.retain(|&p| p != PassFamily::Graze);
    let without = run(&w, off);
    assert!(
        false_w3_frac(&without) > 0.02,
        "{}",
        false_w3_frac(&without)
    );
}

#[test]
fn areas_one_posture_found_both_ends_of_are_w3_by_geometry() {
    // fig18-complex: areas one posture found both ends of (`Area(G) = 0`, paper 4.2.1) are W3
    // without a motion of their own, and those are truly out of reach: the run meets the
    // ideal criteria.
    let w = common::hand_made("fig18-complex");
    let o = run(&w, Config::default());
    assert!(o.record.metrics.w3_length_m > 0.0);
    assert_eq!(o.record.status, RunStatus::Complete);
    assert!(false_w3_frac(&o) <= 0.01, "{}", false_w3_frac(&o));
}

#[test]
fn lines_the_sensed_contour_answers_are_not_flown() {
    // A line whose contact would count only beyond an area's chord, and that meets traced
    // surface before the chord, stops on known surface: it is not flown (and counts as evidence).
    let mut answered = 0;
    for name in ["fig18-complex", "stepped-pit", "undercut-pocket"] {
        let o = run(&common::hand_made(name), Config::default());
        assert!(o.record.succeeded(&Default::default()), "{name}");
        answered += o.exploration.unwrap().counters.answered_lines;
    }
    assert!(answered > 0);
}
