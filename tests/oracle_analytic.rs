//! The oracle against shapes whose touchable length is known by hand.

mod common;

use common::world_of;
use pullsense::geometry::ProbeShape;
use pullsense::oracle::{OracleConfig, touchability};

const RECT_PIT: [[f64; 2]; 6] = [
    [-0.3, 0.0],
    [-0.1, 0.0],
    [-0.1, -0.1],
    [0.1, -0.1],
    [0.1, 0.0],
    [0.3, 0.0],
];

fn probe(length_m: f64, radius_m: f64) -> ProbeShape {
    ProbeShape { length_m, radius_m }
}

fn touchable(points: &[[f64; 2]], p: ProbeShape) -> (f64, f64, Vec<[f64; 2]>) {
    let t = touchability(&world_of(points), p, &OracleConfig::default());
    let lid = &t.lids[0];
    (
        lid.contour_length_m,
        lid.touchable_length_m,
        lid.untouchable.clone(),
    )
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

#[test]
fn rectangular_pit_is_all_touchable_with_a_thin_long_probe() {
    let (c, t, bad) = touchable(&RECT_PIT, probe(0.5, 0.0));
    assert!(close(c, 0.4, 1e-12));
    assert!(close(t, 0.4, 1e-6), "touchable {t}, untouchable {bad:?}");
}

#[test]
fn rectangular_pit_deeper_than_the_probe() {
    // The joint must leave the hull: only wall points less than L below the lid qualify.
    let (_, t, bad) = touchable(&RECT_PIT, probe(0.06, 0.0));
    assert!(close(t, 0.12, 0.4 * 0.005), "touchable {t}");
    assert!(close(t, 0.12, 1e-5), "touchable {t}");
    assert_eq!(bad.len(), 1);
    assert!(
        close(bad[0][0], 0.06, 1e-5) && close(bad[0][1], 0.34, 1e-5),
        "{bad:?}"
    );
}

#[test]
fn square_corners_cost_one_radius_on_each_side() {
    let r = 0.001;
    let (_, t, bad) = touchable(&RECT_PIT, probe(0.5, r));
    assert!(
        close(t, 0.4 - 4.0 * r, 1e-5),
        "touchable {t}, untouchable {bad:?}"
    );
    assert_eq!(bad.len(), 2);
}

#[test]
fn v_groove_bottom_costs_r_cot_half_angle() {
    let pts = [
        [-0.3, -0.03],
        [-0.1, 0.0],
        [0.0, -0.08],
        [0.1, 0.0],
        [0.3, -0.03],
    ];
    let (c, t0, _) = touchable(&pts, probe(0.3, 0.0));
    assert!(close(t0, c, 1e-6));
    let r = 0.002;
    let half = (0.1f64).atan2(0.08); // half the interior angle at the bottom
    let (_, t, bad) = touchable(&pts, probe(0.3, r));
    assert!(
        close(c - t, 2.0 * r / half.tan(), 1e-5),
        "lost {} vs {}",
        c - t,
        2.0 * r / half.tan()
    );
    assert_eq!(bad.len(), 1);
}

#[test]
fn undercut_pocket_shadow_matches_the_hand_computation() {
    // Shaft 0..0.05 wide down to a ceiling at -0.05; the pocket runs to x = 0.15, floor at -0.1.
    // From the floor, a ray must clear the ceiling's end (0.05, -0.05) and the shaft's left top
    // (0, 0): floor points with x <= 0.1 see out; the far wall, the ceiling and the floor beyond
    // x = 0.1 never do.
    let pts = [
        [-0.2, 0.0],
        [0.0, 0.0],
        [0.0, -0.1],
        [0.15, -0.1],
        [0.15, -0.05],
        [0.05, -0.05],
        [0.05, 0.0],
        [0.2, 0.0],
    ];
    let (c, t, bad) = touchable(&pts, probe(1.0, 0.0));
    assert!(close(c, 0.45, 1e-12));
    assert!(close(t, 0.25, 1e-5), "touchable {t}, untouchable {bad:?}");
    assert_eq!(bad.len(), 1);
    assert!(
        close(bad[0][0], 0.2, 1e-5) && close(bad[0][1], 0.4, 1e-5),
        "{bad:?}"
    );
}

#[test]
fn resolution_does_not_change_the_answer() {
    let w = common::hand_made("fig18-complex");
    let p = probe(0.3, 0.001);
    let fine = touchability(
        &w,
        p,
        &OracleConfig {
            spacing_m: 5e-5,
            ..OracleConfig::default()
        },
    );
    let normal = touchability(&w, p, &OracleConfig::default());
    let (a, b) = (fine.touchable_length_m(), normal.touchable_length_m());
    assert!((a - b).abs() <= 0.001 * a, "fine {a} vs default {b}");
}
