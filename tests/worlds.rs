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
fn the_probe_is_sized_from_the_lids_alone() {
    // Half the widest lid, rounded up to whole cm, at least 0.15 m, plus 2 cm: the rule a user
    // can follow for a world of their own. It needs no oracle, so it cannot be tuned to the
    // hidden contour; what it costs in reach is measured against a 5 m probe.
    let mut worst: f64 = 1.0;
    for f in common::world_files() {
        let w = common::load(&f);
        let widest = w
            .lids()
            .iter()
            .map(|&l| {
                let (a, b) = w.lid_points(l);
                (b - a).norm()
            })
            .fold(0.0, f64::max);
        let want = ((0.5 * widest * 100.0 - 1e-9).ceil() / 100.0).max(0.15) + 0.02;
        let got = ProbeConfig::default().length_for(&w);
        assert!((got - want).abs() < 1e-12, "{}: {got} vs {want}", w.name());
        let sized = oracle(&w).touchable_length_m();
        let long = touchability(
            &w,
            ProbeShape {
                length_m: 5.0,
                radius_m: 0.001,
            },
            &OracleConfig::default(),
        )
        .touchable_length_m();
        assert!(sized <= long + 1e-9, "{}", w.name());
        worst = worst.min(sized / long);
    }
    // Measured: undercut-pocket 0.855 (its ceiling needs a longer probe), fig18-complex 0.971,
    // every other hand-made world 1.000.
    assert!((0.85..0.9).contains(&worst), "{worst}");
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
