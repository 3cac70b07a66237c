//! The ideal backend: exact geometric primitives, and agreement with the physics rig.

mod common;

use pullsense::geometry::v2;
use pullsense::ideal::IdealProbe;
use pullsense::probe::{Insertion, MotionEnd, Probe, TraceCommand, TraceControl, Turn};
use pullsense::sim::{Rig, RigConfig};
use std::f64::consts::FRAC_PI_2;

fn ideal(name: &str) -> (pullsense::world::World, IdealProbe) {
    let w = common::hand_made(name);
    let p = IdealProbe::new(&w, &RigConfig::default()).unwrap();
    (w, p)
}

#[test]
fn insert_lands_exactly_on_the_surface() {
    let (_, mut p) = ideal("v-groove");
    let l = p.arm().probe_m;
    p.reset(v2(0.0, l + 0.02), -FRAC_PI_2).unwrap();
    let out = p.insert(Insertion::slow(1.0));
    assert_eq!(out.end, MotionEnd::Contact);
    let tip = out.sensors.tip().expect("tip contact");
    let point = out.sensors.point_at(tip.s_m);
    assert!((point - v2(0.0, -0.08)).norm() < 1e-6, "{point:?}");
}

#[test]
fn rotation_freedom_is_exact() {
    let (_, mut p) = ideal("v-groove");
    let l = p.arm().probe_m;
    p.reset(v2(0.0, l + 0.02), -FRAC_PI_2).unwrap();
    p.insert(Insertion::slow(1.0));
    let f = p.rotation_freedom();
    assert!(!f.ccw_free && !f.cw_free, "{f:?}");
    p.reset(v2(-0.05, l + 0.02), -FRAC_PI_2).unwrap();
    p.insert(Insertion::slow(1.0));
    let f = p.rotation_freedom();
    assert!(f.ccw_free && !f.cw_free, "{f:?}");
    // What stops the blocked way is the tip on the slope; in free space nothing is blocked.
    let stopped = f.blocked.expect("one way was blocked");
    assert!(stopped.tip().is_some(), "{:?}", stopped.contacts);
    p.reset(v2(-0.05, l + 0.05), -FRAC_PI_2).unwrap();
    let f = p.rotation_freedom();
    assert!(f.ccw_free && f.cw_free && f.blocked.is_none(), "{f:?}");
}

#[test]
fn swing_stops_at_the_first_contact_and_keeps_the_joint() {
    let (_, mut p) = ideal("stepped-pit");
    let l = p.arm().probe_m;
    p.reset(v2(0.0, l + 0.02), -FRAC_PI_2).unwrap();
    p.insert(Insertion::slow(1.0));
    let j = p.sensors().joint_pos;
    let out = p.swing(Turn::Ccw, 1.5);
    assert_eq!(out.end, MotionEnd::Contact);
    assert!(out.sensors.in_contact());
    assert_eq!(p.sensors().joint_pos, j);
    let back = p.rotate_by(-0.5 * out.travelled);
    assert_eq!(back.end, MotionEnd::Limit);
    assert!((back.travelled - 0.5 * out.travelled).abs() < 1e-12);
}

#[test]
fn trace_keeps_the_tip_on_the_surface() {
    let (w, mut p) = ideal("round-bowl");
    let l = p.arm().probe_m;
    p.reset(v2(0.0, l), -FRAC_PI_2 - 0.3).unwrap();
    p.insert(Insertion::slow(1.0));
    assert!(p.sensors().tip().is_some());
    let t = p.sensors().probe_dir;
    let dir = v2(-t.x.signum(), 0.0);
    let mut samples = 0;
    let mut worst: f64 = 0.0;
    let out = p.trace(
        TraceCommand {
            direction: dir,
            torque_sign: 1.0,
            max_distance_m: 0.08,
        },
        &mut |s| {
            if let Some(tip) = s.tip() {
                let (_, d) = w.surface().project(s.point_at(tip.s_m));
                worst = worst.max(d);
                samples += 1;
            }
            TraceControl::Continue
        },
    );
    assert_eq!(out.end, MotionEnd::Limit, "{:?}", out.end);
    assert!(samples > 100, "{samples} tip samples");
    assert!(worst < 1e-6, "tip left the surface by {worst}");
}

#[test]
fn move_free_refuses_a_path_through_the_solid() {
    let (_, mut p) = ideal("undercut-pocket");
    let l = p.arm().probe_m;
    p.reset(v2(0.0, l + 0.02), -FRAC_PI_2).unwrap();
    let out = p.move_free(0.0, v2(0.4, -0.2), 0.0);
    assert_eq!(out.end, MotionEnd::Contact);
    let ok = p.move_free(0.0, v2(0.05, l + 0.05), -FRAC_PI_2 + 0.2);
    assert_eq!(ok.end, MotionEnd::Limit);
}

#[test]
fn ideal_and_physics_insertions_agree() {
    for name in ["v-groove", "round-bowl", "fig17-pit", "sawtooth"] {
        let w = common::hand_made(name);
        let cfg = RigConfig::default();
        let mut rig = Rig::new(&w, &cfg).unwrap();
        let mut ide = IdealProbe::new(&w, &cfg).unwrap();
        let l = rig.arm().probe_m;
        let start = v2(0.03, l + 0.02);
        rig.reset(start, -FRAC_PI_2 - 0.2).unwrap();
        ide.reset(start, -FRAC_PI_2 - 0.2).unwrap();
        let a = rig.insert(Insertion::slow(1.0));
        let b = ide.insert(Insertion::slow(1.0));
        assert_eq!(
            (a.end, b.end),
            (MotionEnd::Contact, MotionEnd::Contact),
            "{name}"
        );
        let pa = rig.tip_point();
        let pb = b.sensors.point_at(b.sensors.tip().unwrap().s_m);
        assert!(
            (pa - pb).norm() < 2e-3,
            "{name}: rig tip {pa:?} vs ideal {pb:?}"
        );
    }
}

/// Regression: an insertion starting with the tip already on the surface ignored that contact
/// and slid through the solid to the next edge (found on two-lids).
#[test]
fn insert_from_a_resting_contact_does_not_pass_through() {
    let (_, mut p) = ideal("v-groove");
    let l = p.arm().probe_m;
    p.reset(v2(0.0, l + 0.02), -FRAC_PI_2).unwrap();
    p.insert(Insertion::slow(1.0));
    let again = p.insert(Insertion::slow(1.0));
    assert_eq!(again.end, MotionEnd::Contact);
    assert_eq!(again.travelled, 0.0);
    let tip = again.sensors.point_at(again.sensors.tip().unwrap().s_m);
    assert!((tip - v2(0.0, -0.08)).norm() < 1e-6);
}
