//! The evidence rule: motions that did not happen are not evidence that an area is out of reach.
//! A probe wrapper makes free moves or insertions fail (as a rig whose drive cannot settle, or
//! an arm that cannot reach, would); the planner must leave the areas unknown, end `incomplete`
//! with the reason, and call nothing `W3` it did not reach. Budgets give their own reasons.

mod common;

use pullsense::geometry::Vec2;
use pullsense::ideal::IdealProbe;
use pullsense::planner::{Exploration, PlannerConfig, Reason, Status, explore};
use pullsense::probe::{
    ArmGeometry, Insertion, MotionEnd, MotionOutcome, Probe, RotationFreedom, Sensors,
    TraceCommand, TraceControl, Turn,
};
use pullsense::sim::RigConfig;
use pullsense::world::World;

/// Which motions fail, how, and after how many of them worked.
#[derive(Clone, Copy)]
struct Fault {
    /// Free moves after the first `moves_ok` end with this, without moving.
    moves: Option<MotionEnd>,
    moves_ok: usize,
    /// Insertions end with this, without moving.
    inserts: Option<MotionEnd>,
}

const NONE: Fault = Fault {
    moves: None,
    moves_ok: 0,
    inserts: None,
};

struct Failing {
    inner: IdealProbe,
    fault: Fault,
    moves: usize,
    injected: usize,
}

impl Failing {
    fn stay(&mut self, end: MotionEnd) -> MotionOutcome {
        self.injected += 1;
        MotionOutcome {
            end,
            travelled: 0.0,
            sensors: self.inner.sensors().clone(),
        }
    }
}

impl Probe for Failing {
    fn arm(&self) -> &ArmGeometry {
        self.inner.arm()
    }
    fn sensors(&self) -> &Sensors {
        self.inner.sensors()
    }
    fn insert(&mut self, cmd: Insertion) -> MotionOutcome {
        match self.fault.inserts {
            Some(end) => self.stay(end),
            None => self.inner.insert(cmd),
        }
    }
    fn swing(&mut self, turn: Turn, max_angle_rad: f64) -> MotionOutcome {
        self.inner.swing(turn, max_angle_rad)
    }
    fn rotate_by(&mut self, angle_rad: f64) -> MotionOutcome {
        self.inner.rotate_by(angle_rad)
    }
    fn rotation_freedom(&mut self) -> RotationFreedom {
        self.inner.rotation_freedom()
    }
    fn trace(
        &mut self,
        cmd: TraceCommand,
        stop: &mut dyn FnMut(&Sensors) -> TraceControl,
    ) -> MotionOutcome {
        self.inner.trace(cmd, stop)
    }
    fn move_free(&mut self, retract_m: f64, joint: Vec2, angle_rad: f64) -> MotionOutcome {
        self.moves += 1;
        match self.fault.moves {
            Some(end) if self.moves > self.fault.moves_ok => self.stay(end),
            _ => self.inner.move_free(retract_m, joint, angle_rad),
        }
    }
}

fn explore_with(world: &str, fault: Fault, cfg: &PlannerConfig) -> (Exploration, usize) {
    explore_on(&common::hand_made(world), fault, cfg)
}

fn explore_on(w: &World, fault: Fault, cfg: &PlannerConfig) -> (Exploration, usize) {
    let mut probe = Failing {
        inner: IdealProbe::new(w, &RigConfig::default()).unwrap(),
        fault,
        moves: 0,
        injected: 0,
    };
    let lids: Vec<_> = w.lids().iter().map(|&l| w.lid_points(l)).collect();
    let out = explore(&mut probe, &lids, w.eps(), cfg);
    (out, probe.injected)
}

/// The run is incomplete for `reason`, with no `W3` verdict and an area left unknown.
fn assert_undecided(out: &Exploration, reason: Reason) {
    assert_eq!(out.status, Status::Incomplete, "{:?}", out.counters);
    assert_eq!(out.reason, Some(reason), "{:?}", out.counters);
    assert!(
        out.w3.is_empty(),
        "W3 from motions that failed: {:?}",
        out.w3
    );
    assert!(!out.unknown.is_empty());
    assert!(out.counters.undecided >= 1 && out.counters.motion_failures >= 1);
}

#[test]
fn free_moves_that_time_out_are_not_w3() {
    let cfg = PlannerConfig::default();
    let fault = Fault {
        moves: Some(MotionEnd::Timeout),
        ..NONE
    };
    let (out, injected) = explore_with("fig17-pit", fault, &cfg);
    assert!(injected > 0);
    assert_undecided(&out, Reason::PrimitiveTimeout);
    assert_eq!(out.counters.insertions, 0);
    // The timeout counter counts every one of them.
    assert_eq!(out.counters.timeouts, injected as u64);
}

#[test]
fn an_approach_the_arm_cannot_reach_is_not_w3() {
    let fault = Fault {
        moves: Some(MotionEnd::Contact),
        ..NONE
    };
    let (out, _) = explore_with("v-groove", fault, &PlannerConfig::default());
    assert_undecided(&out, Reason::ApproachUnreachable);
}

#[test]
fn insertions_that_time_out_or_block_are_not_w3() {
    for (end, reason) in [
        (MotionEnd::Timeout, Reason::PrimitiveTimeout),
        (MotionEnd::Blocked, Reason::MotionBlocked),
    ] {
        let fault = Fault {
            inserts: Some(end),
            ..NONE
        };
        let (out, injected) = explore_with("fig17-pit", fault, &PlannerConfig::default());
        assert!(injected > 0);
        assert_undecided(&out, reason);
        // Only the timeouts count as timeouts.
        let timeouts = if end == MotionEnd::Timeout {
            injected
        } else {
            0
        };
        assert_eq!(out.counters.timeouts, timeouts as u64);
    }
}

#[test]
fn failures_midway_leave_what_was_found_and_claim_no_more_w3() {
    let cfg = PlannerConfig::default();
    let (clean, injected) = explore_with("fig18-complex", NONE, &cfg);
    assert_eq!(injected, 0);
    assert_eq!((clean.status, clean.reason), (Status::Complete, None));
    assert_eq!(clean.counters.timeouts, 0, "no primitive timed out");
    let fault = Fault {
        moves: Some(MotionEnd::Timeout),
        moves_ok: 60,
        ..NONE
    };
    let (out, injected) = explore_with("fig18-complex", fault, &cfg);
    assert!(injected > 0);
    assert_eq!(out.status, Status::Incomplete);
    assert_eq!(out.reason, Some(Reason::PrimitiveTimeout));
    assert!(!out.w1.is_empty(), "what the working moves found is kept");
    // Every W3 verdict of the faulty run was reached before the moves failed: none is new.
    for w in &out.w3 {
        assert!(
            clean.w3.contains(w),
            "a W3 verdict the clean run does not make: {w:?}"
        );
    }
}

#[test]
fn budgets_end_a_run_with_their_reason() {
    type Set = fn(&mut PlannerConfig);
    let cases: [(Set, Reason); 3] = [
        (|c| c.max_primitives = 20, Reason::BudgetPrimitives),
        (|c| c.max_sim_time_s = 5.0, Reason::BudgetSimTime),
        (|c| c.max_areas = 1, Reason::BudgetAreas),
    ];
    for (set, reason) in cases {
        let mut cfg = PlannerConfig::default();
        set(&mut cfg);
        let (out, _) = explore_with("fig17-pit", NONE, &cfg);
        assert_eq!(out.status, Status::Incomplete);
        assert_eq!(out.reason, Some(reason));
        assert!(!out.unknown.is_empty());
    }
}

#[test]
fn an_area_no_motion_was_flown_for_is_not_w3() {
    // A planner left with no pass family and no fallback flies nothing into any area: nothing
    // it did supports a verdict.
    let cfg = PlannerConfig {
        passes: Vec::new(),
        fallbacks: Vec::new(),
        ..PlannerConfig::default()
    };
    let (out, _) = explore_with("fig17-pit", NONE, &cfg);
    assert!(out.w3.is_empty(), "W3 without a motion flown: {:?}", out.w3);
    assert_eq!(out.status, Status::Incomplete);
    assert_eq!(out.reason, Some(Reason::AreaUnflown));
    assert!(!out.unknown.is_empty());
}
