//! The hand-made worlds: valid, described, sized like a tabletop, and shaped as their names say.

mod common;

use pullsense::config::ProbeConfig;
use pullsense::geometry::{ProbeShape, Segment};
use pullsense::oracle::{OracleConfig, Touchability, touchability};
use pullsense::world::World;

fn oracle(w: &World) -> Touchability {
    touchability(
        w,
        ProbeConfig::default().shape_for(w),
        &OracleConfig::default(),
    )
}

/// Never-touchable stretches longer than 5 mm (corners a 1 mm probe cannot enter are shorter).
fn hidden_areas(t: &Touchability) -> usize {
    t.lids
        .iter()
        .flat_map(|l| &l.untouchable)
        .filter(|iv| iv[1] - iv[0] > 0.005)
        .count()
}

#[test]
fn there_are_enough_and_all_are_valid_and_tabletop_sized() {
    let files = common::world_files();
    assert!(files.len() >= 10);
    for f in &files {
        let w = common::load(f);
        assert!(
            w.description().is_some_and(|d| !d.is_empty()),
            "{}",
            f.display()
        );
        for &lid in w.lids() {
            let (a, b) = w.lid_points(lid);
            let width = (b - a).norm();
            let chord = Segment::new(a, b);
            let depth = w
                .lid_contour(lid)
                .points()
                .iter()
                .map(|&p| chord.distance_to(p))
                .fold(0.0, f64::max);
            assert!((0.05..=0.6).contains(&width), "{}: width {width}", w.name());
            assert!(
                (0.02..=0.25).contains(&depth),
                "{}: depth {depth}",
                w.name()
            );
        }
    }
}

#[test]
fn auto_probe_length_keeps_the_joint_in_free_space() {
    // The default probe reaches everything a very long probe reaches, on every world.
    for f in common::world_files() {
        let w = common::load(&f);
        let auto = oracle(&w).touchable_length_m();
        let long = touchability(
            &w,
            ProbeShape {
                length_m: 5.0,
                radius_m: 0.001,
            },
            &OracleConfig::default(),
        );
        let long = long.touchable_length_m();
        assert!(
            auto >= long * 0.99,
            "{}: auto {auto} vs long {long}",
            w.name()
        );
    }
}

#[test]
fn fig17_is_fully_traceable_with_several_local_concave_points() {
    let w = common::hand_made("fig17-pit");
    let t = touchability(
        &w,
        ProbeShape {
            length_m: 0.5,
            radius_m: 0.0,
        },
        &OracleConfig::default(),
    );
    assert!(t.touchable_length_m() >= t.contour_length_m() - 1e-6);
    let pts = w.lid_contour(w.lids()[0]).points().to_vec();
    let minima = (1..pts.len() - 1)
        .filter(|&i| pts[i].y < pts[i - 1].y && pts[i].y <= pts[i + 1].y)
        .count();
    assert!(minima >= 2, "{minima} local minima");
}

#[test]
fn hidden_surface_where_the_names_say() {
    assert!(hidden_areas(&oracle(&common::hand_made("fig18-complex"))) >= 3);
    assert!(hidden_areas(&oracle(&common::hand_made("undercut-pocket"))) >= 1);
    assert!(hidden_areas(&oracle(&common::hand_made("bent-slot"))) >= 1);
    for name in [
        "v-groove",
        "round-bowl",
        "stepped-pit",
        "sawtooth",
        "slanted-slot",
        "two-lids",
        "shallow-dish",
    ] {
        assert_eq!(hidden_areas(&oracle(&common::hand_made(name))), 0, "{name}");
    }
    assert_eq!(common::hand_made("two-lids").lids().len(), 2);
}
