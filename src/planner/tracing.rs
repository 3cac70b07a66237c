//! The final state of the local concave point search (Definition 5) and the tracing directions
//! and torques of Theorem 4.
//!
//! Conventions: code angles and torques are counter-clockwise positive; the paper's torque is
//! clockwise positive, so `tau_code = -tau_paper`, converted in [`TraceChoice::torque_sign`] only.
//! `sgn(v, t*)` is the sign of `cross(v, t*)`.

use super::area::Destination;
use crate::geometry::{Vec2, cross};
use crate::probe::{Face, RotationFreedom, Sensors};

/// `Y1`: how many points touch at the end of the search.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ContactMode {
    /// `Y1 = 1`: only the tip.
    TipOnly,
    /// `Y1 = 2`: the tip and another point, on the given face.
    Multiple(Face),
}

/// `Y2`: the rotational constraint about the end joint, in the paper's sense of rotation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Constraint {
    /// `Y2 = 0`: blocked both ways.
    Full,
    /// `Y2 = +1`: blocked clockwise only.
    Clockwise,
    /// `Y2 = -1`: blocked counter-clockwise only.
    CounterClockwise,
    /// Free both ways (the search has not converged).
    None,
}

/// The final state `(Y1, Y2)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FinalState {
    /// `Y1`.
    pub mode: ContactMode,
    /// `Y2`.
    pub constraint: Constraint,
}

/// Classify the final state from the sensors and the rotation-freedom probe.
pub fn final_state(s: &Sensors, free: RotationFreedom) -> FinalState {
    let other = s
        .contacts
        .iter()
        .find(|c| c.face != Face::Tip)
        .map(|c| c.face);
    let mode = match (s.tip(), other) {
        (Some(_), Some(face)) => ContactMode::Multiple(face),
        _ => ContactMode::TipOnly,
    };
    let constraint = match (free.ccw_free, free.cw_free) {
        (false, false) => Constraint::Full,
        (true, false) => Constraint::Clockwise,
        (false, true) => Constraint::CounterClockwise,
        (true, true) => Constraint::None,
    };
    FinalState { mode, constraint }
}

/// One tracing motion: the joint direction `v`, the torque sign (code convention) and where it
/// heads.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TraceChoice {
    /// Unit direction of the end joint.
    pub v: Vec2,
    /// `+1` counter-clockwise, `-1` clockwise (code convention).
    pub torque_sign: f64,
    /// `P_fin`.
    pub dest: Destination,
}

/// The two pulling directions at `lean` radians from `-t*`: `v ∈ K1 ∩ K2` (towards `B`) and
/// `v ∈ K1 ∩ !K2` (towards `A`).
pub fn pulling_directions(t: Vec2, lean: f64) -> (TraceChoice, TraceChoice) {
    let back = -t;
    let side = Vec2::new(-t.y, t.x); // cross(side, t) = -1: the K2 side
    let (c, s) = (lean.cos(), lean.sin());
    let to_b = back * c + side * s;
    let to_a = back * c - side * s;
    (choice(to_b, t), choice(to_a, t))
}

fn choice(v: Vec2, t: Vec2) -> TraceChoice {
    let sgn = cross(v, t).signum();
    // tau_paper = tau0 · sgn(v, t*) (clockwise positive) → tau_code = -sgn · tau0.
    TraceChoice {
        v,
        torque_sign: -sgn,
        dest: if sgn > 0.0 {
            Destination::A
        } else {
            Destination::B
        },
    }
}

/// The wall-hugging variant of a pulling choice made at probe direction `t`: the same torque
/// and destination, the joint moving `hug` radians off `-t` away from the side the torque
/// presses the tip to, so that a probe lying along a wall pulls its tip up the wall without its
/// side or joint closing on it.
pub fn hugging(choice: TraceChoice, t: Vec2, hug: f64) -> TraceChoice {
    let t = t.normalize();
    // A counter-clockwise torque turns the tip towards `(-t.y, t.x)`.
    let press = Vec2::new(-t.y, t.x) * choice.torque_sign;
    TraceChoice {
        v: -t * hug.cos() - press * hug.sin(),
        ..choice
    }
}

/// Where the pushing twin's follower starts from a pulling choice made at probe direction `t`:
/// `v` across the probe towards the side `choice` heads for, the torque turning the tip that way
/// (ahead), the same destination. The follower then turns the probe to lean ahead.
pub fn pushing_start(t: Vec2, choice: TraceChoice) -> TraceChoice {
    let t = t.normalize();
    let lateral = choice.v - t * choice.v.dot(&t);
    let v = if lateral.norm() > 1e-9 {
        lateral.normalize()
    } else {
        Vec2::new(-t.y, t.x)
    };
    TraceChoice {
        v,
        torque_sign: cross(t, v).signum(),
        dest: choice.dest,
    }
}

/// The tracing motions Theorem 4 allows from a final state (in order: towards `A`, then `B`).
pub fn tracing_plan(state: FinalState, t: Vec2, lean: f64) -> Vec<TraceChoice> {
    let (to_b, to_a) = pulling_directions(t, lean);
    match (state.mode, state.constraint) {
        (ContactMode::TipOnly, Constraint::Full) | (ContactMode::TipOnly, Constraint::None) => {
            vec![to_a, to_b]
        }
        (ContactMode::TipOnly, Constraint::CounterClockwise) => vec![to_b],
        (ContactMode::TipOnly, Constraint::Clockwise) => vec![to_a],
        (ContactMode::Multiple(Face::Left), _) => vec![to_b],
        (ContactMode::Multiple(_), _) => vec![to_a],
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::v2;

    #[test]
    fn directions_pull_and_head_the_right_way() {
        // Probe straight down at a local concave point: towards A is up-left, towards B up-right.
        let t = v2(0.0, -1.0);
        let (to_b, to_a) = pulling_directions(t, std::f64::consts::FRAC_PI_4);
        assert!(to_a.v.dot(&t) < 0.0 && to_b.v.dot(&t) < 0.0, "both pull");
        assert!(to_a.v.x < 0.0 && to_b.v.x > 0.0);
        assert_eq!((to_a.dest, to_b.dest), (Destination::A, Destination::B));
        // Towards A the paper's torque is clockwise (presses the tip to the left wall).
        assert_eq!(to_a.torque_sign, -1.0);
        assert_eq!(to_b.torque_sign, 1.0);
    }

    #[test]
    fn the_pushing_twin_starts_across_the_probe_towards_the_destination_turning_the_tip_ahead() {
        // Probe straight down; the pulling motion towards B goes up-right, towards A up-left.
        let t = v2(0.0, -1.0);
        let (to_b, to_a) = pulling_directions(t, std::f64::consts::FRAC_PI_4);
        let (push_b, push_a) = (pushing_start(t, to_b), pushing_start(t, to_a));
        assert!((push_b.v - v2(1.0, 0.0)).norm() < 1e-12);
        assert!((push_a.v - v2(-1.0, 0.0)).norm() < 1e-12);
        assert_eq!((push_a.dest, push_b.dest), (Destination::A, Destination::B));
        // The tip is turned ahead (counter-clockwise turns a downward tip towards +x), the sense
        // the follower gives a probe standing on the normal.
        assert_eq!((push_b.torque_sign, push_a.torque_sign), (1.0, -1.0));
        assert_eq!(push_b.torque_sign, to_b.torque_sign);
    }

    #[test]
    fn hugging_keeps_the_torque_and_pulls_nearly_along_the_probe_away_from_the_pressed_side() {
        // Probe straight down; towards B the pulling motion goes up-right and presses the tip
        // to the right (counter-clockwise torque).
        let t = v2(0.0, -1.0);
        let (to_b, to_a) = pulling_directions(t, std::f64::consts::FRAC_PI_4);
        let hug = 0.1;
        let hb = hugging(to_b, t, hug);
        let ha = hugging(to_a, t, hug);
        assert_eq!(
            (hb.torque_sign, hb.dest, ha.torque_sign, ha.dest),
            (to_b.torque_sign, to_b.dest, to_a.torque_sign, to_a.dest)
        );
        // It pulls, `hug` off the probe's line ...
        assert!((hb.v.dot(&-t) - hug.cos()).abs() < 1e-12);
        assert!((hb.v.norm() - 1.0).abs() < 1e-12);
        // ... leaning the joint away from the side the tip is pressed to (left for B, right
        // for A), where `pulling_directions` moves it towards that side.
        assert!(hb.v.x < 0.0 && to_b.v.x > 0.0);
        assert!(ha.v.x > 0.0 && to_a.v.x < 0.0);
    }

    #[test]
    fn theorem_4_cases() {
        let t = v2(0.0, -1.0);
        let l = std::f64::consts::FRAC_PI_4;
        let st = |mode, constraint| FinalState { mode, constraint };
        let dests = |s| {
            tracing_plan(s, t, l)
                .iter()
                .map(|c| c.dest)
                .collect::<Vec<_>>()
        };
        assert_eq!(
            dests(st(ContactMode::TipOnly, Constraint::Full)),
            vec![Destination::A, Destination::B]
        );
        assert_eq!(
            dests(st(ContactMode::TipOnly, Constraint::CounterClockwise)),
            vec![Destination::B]
        );
        assert_eq!(
            dests(st(ContactMode::TipOnly, Constraint::Clockwise)),
            vec![Destination::A]
        );
        assert_eq!(
            dests(st(ContactMode::Multiple(Face::Left), Constraint::Full)),
            vec![Destination::B]
        );
        assert_eq!(
            dests(st(ContactMode::Multiple(Face::Right), Constraint::Full)),
            vec![Destination::A]
        );
    }
}
