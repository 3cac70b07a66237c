//! The tracing cases' watch, classification and follow-up on hand-made samples.

use super::super::super::rules::hooks::TraceEnd;
use super::super::super::rules::{tilted_retry, wall_hug};
use super::super::super::tracing::TraceChoice;
use super::*;
use crate::geometry::v2;
use crate::probe::TactileContact;

/// How a first trace from a probe pointing straight down ended, for the retries within a trace.
fn trace_end(case: Case, first: bool, t: &Traced) -> TraceEnd {
    TraceEnd {
        case,
        first,
        lifted_at_once: t.lifted_at_once(),
        jump_at_lid_end: t.jump_at_lid_end,
        pulling: true,
        start: Posture::new(v2(0.0, 0.0), v2(0.0, -0.12)),
        choice: TraceChoice {
            v: v2(1.0, 0.0),
            torque_sign: 1.0,
            dest: Destination::A,
        },
        dest: Destination::A,
    }
}

const EPS: f64 = 0.002;

fn scale() -> Scale {
    Scale {
        eps: EPS,
        same_m: 0.5 * EPS,
        chord_tol_m: 0.5 * EPS,
        inside_margin_m: 0.5 * EPS,
        graze_m: 0.002,
    }
}

/// A probe pointing straight down from `joint`, with contacts `(s, face)`.
fn sample(joint: Vec2, contacts: &[(f64, Face)]) -> Sensors {
    Sensors {
        joint_pos: joint,
        probe_dir: v2(0.0, -1.0),
        contacts: contacts
            .iter()
            .map(|&(s_m, face)| TactileContact {
                s_m,
                face,
                normal_force_n: 1.0,
                offset_m: 0.0,
            })
            .collect(),
        ..Sensors::default()
    }
}

/// `P_fin` of the tests: the area's end A, found from straight above.
fn fin() -> Posture {
    Posture::new(v2(-0.05, 0.1), v2(-0.05, -0.1))
}

/// The lid above the tests' area.
fn lid() -> Segment {
    Segment::new(v2(-0.2, 0.0), v2(0.2, 0.0))
}

/// The area under a level chord at y = -0.1 from x = -0.05 to 0.05 (solid below).
fn area() -> Area {
    Area::lid(v2(-0.05, -0.1), v2(0.05, -0.1))
}

/// Trace leftwards, pulling (joint moving up-left), from the floor at x = 0, y = -0.12.
fn watch() -> TraceWatch {
    let start = Posture::new(v2(0.0, 0.0), v2(0.0, -0.12));
    let v = v2(-1.0, 1.0).normalize();
    TraceWatch::new(start, v, fin(), lid(), &PlannerConfig::default(), scale())
}

/// Run a watch over samples; return what it traced and how many samples it read.
fn run(mut w: TraceWatch, samples: &[Sensors]) -> (Traced, usize) {
    let mut n = 0;
    for s in samples {
        n += 1;
        if w.sample(s) == TraceControl::Stop {
            break;
        }
    }
    (w.finish(), n)
}

fn tip_at(x: f64, y: f64) -> Sensors {
    sample(v2(x, 0.0), &[(-y, Face::Tip)])
}

#[test]
fn case_1_reaching_p_fin() {
    let samples: Vec<Sensors> = (0..=50)
        .map(|i| tip_at(-0.001 * i as f64, -0.12 + 0.0004 * i as f64))
        .collect();
    let (t, _) = run(watch(), &samples);
    assert_eq!(t.stop, TraceStop::Reached);
    assert_eq!(*t.line.last().unwrap(), v2(-0.05, -0.1));
    assert_eq!(classify(&t, &area(), &scale()), Case::Reached);
    assert_eq!(follow_up(Case::Reached), FollowUp::Done);
}

#[test]
fn a_tip_that_jumped_to_p_fin_has_not_traced_the_way_there() {
    // Ten samples along the floor from the start (to x = -9 mm), then the tip lands beside
    // P_fin (0.5 mm from it, x = -50 mm) with nothing sensed between: a jump, not Case 1,
    // and the stretch it left out is not part of the line.
    let mut s: Vec<Sensors> = (0..10).map(|i| tip_at(-0.001 * i as f64, -0.12)).collect();
    s.push(tip_at(-0.0495, -0.1));
    let (t, n) = run(watch(), &s);
    assert_eq!(n, s.len());
    assert!(matches!(t.stop, TraceStop::Jumped(_)), "{:?}", t.stop);
    assert!(t.line.iter().all(|p| p.x > -0.01), "{:?}", t.line);
    assert_ne!(classify(&t, &area(), &scale()), Case::Reached);
    // Come on along the floor to the same sample, the tip has reached P_fin.
    let s: Vec<Sensors> = (0..=50)
        .map(|i| tip_at(-0.00099 * i as f64, -0.12 + 0.0004 * i as f64))
        .collect();
    let (t, _) = run(watch(), &s);
    assert_eq!(t.stop, TraceStop::Reached);
}

#[test]
fn a_tip_that_went_by_p_fin_between_samples_has_reached_it() {
    // Along the line from the start to P_fin, to 3.85 mm short of it (outside the reach),
    // a brief loss, then the tip 3 mm past P_fin on the same line: Case 1.
    let at = |d: f64, off: f64| {
        let u = (fin().contact - v2(0.0, -0.12)).normalize();
        let p = v2(0.0, -0.12) + u * d + v2(u.y, -u.x) * off;
        tip_at(p.x, p.y)
    };
    let lost = sample(v2(0.0, 0.0), &[]);
    let mut s: Vec<Sensors> = (0..=25).map(|i| at(0.002 * i as f64, 0.0)).collect();
    s.extend(std::iter::repeat_n(lost, 3));
    s.push(at(0.05685, 0.0));
    let (t, n) = run(watch(), &s.clone());
    assert_eq!(n, s.len());
    assert_eq!(t.stop, TraceStop::Reached);
    assert_eq!(*t.line.last().unwrap(), fin().contact);
    assert_eq!(classify(&t, &area(), &scale()), Case::Reached);
    // Past P_fin but 3 mm off that line is not passing by it: the trace goes on.
    let mut s2 = s[..s.len() - 1].to_vec();
    s2.push(at(0.05685, 0.003));
    let (t, n) = run(watch(), &s2);
    assert_eq!(n, s2.len());
    assert_eq!(t.stop, TraceStop::Ended);
}

#[test]
fn case_2_1_and_2_2_jumps_inside_and_outside() {
    // Steady along the floor, then the tip is far away beyond the chord (inside) ...
    let mut s: Vec<Sensors> = (0..5).map(|i| tip_at(-0.001 * i as f64, -0.12)).collect();
    s.push(tip_at(-0.03, -0.13));
    let (t, n) = run(watch(), &s);
    assert_eq!(n, 6);
    assert!(matches!(t.stop, TraceStop::Jumped(_)));
    assert_eq!(classify(&t, &area(), &scale()), Case::JumpInside);
    assert_eq!(follow_up(Case::JumpInside), FollowUp::Continue);
    // ... or the probe's side touches above the chord (outside the area).
    let mut s: Vec<Sensors> = (0..5).map(|i| tip_at(-0.001 * i as f64, -0.12)).collect();
    s.push(sample(v2(-0.005, 0.0), &[(0.05, Face::Left)]));
    let (t, _) = run(watch(), &s);
    assert_eq!(classify(&t, &area(), &scale()), Case::JumpOutside);
}

#[test]
fn a_jump_behind_the_start_is_not_case_2_1_even_inside_the_area() {
    // Heading for A (left), the tip falls off behind its start and meets the far side of
    // the area at x = +0.03: inside the area, but not in what is left of the way to A.
    let mut s: Vec<Sensors> = (0..5).map(|i| tip_at(-0.001 * i as f64, -0.12)).collect();
    s.push(tip_at(0.03, -0.13));
    let (t, _) = run(watch(), &s);
    assert_eq!(classify(&t, &area(), &scale()), Case::JumpInside);
    let left = left_of_way(Destination::A, &t, fin());
    assert_eq!((left.a, left.b), (fin().contact, t.last.contact));
    assert_eq!(classify(&t, &left, &scale()), Case::JumpOutside);
    // A jump ahead, towards A, is still Case 2-1.
    let mut s: Vec<Sensors> = (0..5).map(|i| tip_at(-0.001 * i as f64, -0.12)).collect();
    s.push(tip_at(-0.03, -0.13));
    let (t, _) = run(watch(), &s);
    let left = left_of_way(Destination::A, &t, fin());
    assert_eq!(classify(&t, &left, &scale()), Case::JumpInside);
}

#[test]
fn case_2_3_a_lasting_loss_but_not_a_brief_one() {
    let lost = sample(v2(0.0, 0.0), &[]);
    // A few samples without contact are noise.
    let mut s = vec![tip_at(0.0, -0.12)];
    s.extend(std::iter::repeat_n(lost.clone(), 10));
    s.push(tip_at(-0.001, -0.12));
    let (t, n) = run(watch(), &s);
    assert_eq!((t.stop, n), (TraceStop::Ended, 12));
    // More than `lost_samples` in a row: left into free space.
    let s: Vec<Sensors> = std::iter::repeat_n(lost, 30).collect();
    let (t, n) = run(watch(), &s);
    assert_eq!((t.stop, n), (TraceStop::Lost, 21));
    assert_eq!(classify(&t, &area(), &scale()), Case::LeftFree);
    assert!(t.lifted_at_once());
    // The paper registers the rest; the tilted retry tries again first, after a first trace only.
    assert_eq!(follow_up(Case::LeftFree), FollowUp::RegisterRest);
    let retry = tilted_retry(&trace_end(Case::LeftFree, true, &t)).expect("tilted");
    assert_eq!(retry.t, v2(-1.0, 0.0));
    assert_eq!(tilted_retry(&trace_end(Case::LeftFree, false, &t)), None);
}

#[test]
fn case_3_the_motion_turning_into_pushing() {
    // The probe now points along the motion (v·t > 0).
    let mut s = tip_at(0.0, -0.12);
    s.probe_dir = v2(-1.0, 0.2).normalize();
    let (t, n) = run(watch(), &[s]);
    assert_eq!((t.stop, n), (TraceStop::Pushing, 1));
    assert_eq!(classify(&t, &area(), &scale()), Case::Pushing);
    // Under the pushing law the same sample goes on.
    let cfg = PlannerConfig {
        tracing_law: TracingLaw::Pushing,
        ..PlannerConfig::default()
    };
    let start = Posture::new(v2(0.0, 0.0), v2(0.0, -0.12));
    let w = TraceWatch::new(
        start,
        v2(-1.0, 1.0).normalize(),
        fin(),
        lid(),
        &cfg,
        scale(),
    );
    // (The same tip point, the probe now leaning along the motion.)
    let mut s = tip_at(0.0, -0.12);
    s.probe_dir = v2(-1.0, -0.2).normalize();
    s.joint_pos = v2(0.0, -0.12) - s.probe_dir * 0.12;
    assert!(w.v.dot(&s.probe_dir) > 0.0);
    let (t, n) = run(w, &[s]);
    assert_eq!((t.stop, n), (TraceStop::Ended, 1));
}

#[test]
fn the_joint_stays_in_the_lids_column() {
    let lid = lid();
    assert!(
        in_column(lid, v2(0.3, 0.01)),
        "anywhere above the lid's line"
    );
    assert!(in_column(lid, v2(0.05, -0.05)));
    assert!(!in_column(lid, v2(0.21, -0.01)), "below, beyond an end");
    assert!(!in_column(lid, v2(-0.21, -0.2)));
    // A trace whose joint goes in under the shoulder stops there (Case 4).
    let mut s = tip_at(-0.001, -0.12);
    s.joint_pos = v2(-0.201, -0.001);
    let (t, n) = run(watch(), &[tip_at(0.0, -0.12), s]);
    assert_eq!((t.stop, n), (TraceStop::LeftColumn, 2));
    assert_eq!(classify(&t, &area(), &scale()), Case::Stalled);
}

#[test]
fn a_tip_that_goes_out_over_a_lid_end_stops_there() {
    let lid = lid();
    assert!(
        out_over_an_end(lid, v2(-0.203, 0.001), EPS),
        "on the top, past A0"
    );
    assert!(
        out_over_an_end(lid, v2(0.21, -0.0004), EPS),
        "on the top, past B0"
    );
    assert!(
        !out_over_an_end(lid, v2(-0.2015, 0.001), EPS),
        "at the end itself"
    );
    assert!(
        !out_over_an_end(lid, v2(-0.205, -0.005), EPS),
        "in a pocket under the end"
    );
    assert!(!out_over_an_end(lid, v2(0.0, 0.001), EPS), "over the lid");
    // A trace that climbs a wall and follows the top past the lid's end stops beyond the end,
    // its last point the last one inside.
    let climb: Vec<Sensors> = (0..=60)
        .map(|i| {
            let x = -0.1505 - 0.001 * i as f64;
            let y = (-0.03 + 0.001 * i as f64).min(0.001);
            tip_at(x, y)
        })
        .collect();
    let start = Posture::new(v2(-0.1505, 0.0), v2(-0.1505, -0.03));
    let w = TraceWatch::new(
        start,
        v2(-1.0, 1.0).normalize(),
        fin(),
        lid,
        &PlannerConfig::default(),
        scale(),
    );
    let (t, n) = run(w, &climb);
    assert_eq!(t.stop, TraceStop::LeftPit);
    assert_eq!(n, 53, "the first sample more than eps past x = -0.2");
    assert!(t.last.contact.x >= -0.2 - EPS);
    assert_eq!(classify(&t, &area(), &scale()), Case::Stalled);
}

#[test]
fn a_jump_to_a_lid_end_is_outside_every_area() {
    // An area whose contour lies above its chord (its free side below): the lid's end at
    // (0, 0) is beyond its chord, between its ends.
    let over = Area::lid(v2(0.05, -0.1), v2(-0.05, -0.1));
    let start = Posture::new(v2(0.0, 0.1), v2(0.0, -0.05));
    let jump = Posture::new(v2(0.0, 0.1), v2(0.0, 0.0));
    let traced = |at_end| Traced {
        line: vec![start.contact],
        surface: vec![],
        last: start,
        stop: TraceStop::Jumped(jump),
        jump_at_lid_end: at_end,
    };
    assert_eq!(classify(&traced(false), &over, &scale()), Case::JumpInside);
    assert_eq!(classify(&traced(true), &over, &scale()), Case::JumpOutside);
}

#[test]
fn a_side_contact_at_once_at_a_lid_end_is_retried_hugging_the_wall() {
    // The probe's side meets the lid's end at once: the wall-hug retry.
    let s = sample(v2(0.0, 0.0), &[(0.0, Face::Left)]);
    let mut at_end = s.clone();
    at_end.joint_pos = v2(-0.2, 0.0);
    let (t, _) = run(watch(), &[at_end]);
    assert!(t.lifted_at_once() && t.jump_at_lid_end);
    assert_eq!(classify(&t, &area(), &scale()), Case::JumpOutside);
    assert_eq!(follow_up(Case::JumpOutside), FollowUp::RegisterRest);
    let hug = super::super::super::rules::RulesConfig::default().wall_hug;
    assert!(wall_hug(&trace_end(Case::JumpOutside, true, &t), &hug).is_some());
    assert_eq!(
        wall_hug(&trace_end(Case::JumpOutside, false, &t), &hug),
        None
    );
    // Not under the pushing law.
    let pushing = TraceEnd {
        pulling: false,
        ..trace_end(Case::JumpOutside, true, &t)
    };
    assert_eq!(wall_hug(&pushing, &hug), None);
    // Elsewhere, or after tracing something, the rest is registered as before.
    let (t, _) = run(watch(), &[s]);
    assert!(t.lifted_at_once() && !t.jump_at_lid_end);
    assert_eq!(
        wall_hug(&trace_end(Case::JumpOutside, true, &t), &hug),
        None
    );
}

#[test]
fn case_4_a_motion_that_ended_by_itself() {
    let s: Vec<Sensors> = (0..5).map(|i| tip_at(-0.001 * i as f64, -0.12)).collect();
    let (t, _) = run(watch(), &s);
    assert_eq!(t.stop, TraceStop::Ended);
    assert_eq!(t.last.contact, v2(-0.004, -0.12));
    // Points are kept a quarter eps apart: five samples 1 mm apart are five points.
    assert_eq!(t.line.len(), 5);
    assert_eq!(classify(&t, &area(), &scale()), Case::Stalled);
    assert_eq!(follow_up(Case::Stalled), FollowUp::RegisterRest);
}
