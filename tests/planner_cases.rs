//! Tracing Cases 2-3 and 4, which the exact ideal backend never produces (its tip neither loses
//! the surface nor stalls): a probe wrapper injects exactly those sensor histories, and the
//! planner must detect the case, register what is left, and still finish.

mod common;

use pullsense::geometry::Vec2;
use pullsense::ideal::IdealProbe;
use pullsense::planner::{Exploration, PlannerConfig, Status, explore};
use pullsense::probe::{
    ArmGeometry, Insertion, MotionEnd, MotionOutcome, Probe, RotationFreedom, Sensors,
    TraceCommand, TraceControl, Turn,
};
use pullsense::sim::RigConfig;

/// What the wrapper does to the `nth` trace.
#[derive(Clone, Copy)]
enum Fault {
    /// After `after` samples, every further sample reads no contact (the tip lifted off).
    LoseContact { nth: usize, after: usize },
    /// The motion stops by itself after `metres` (blocked), before any stop condition.
    Stall { nth: usize, metres: f64 },
}

struct Faulty {
    inner: IdealProbe,
    fault: Fault,
    traces: usize,
    injected: bool,
}

impl Probe for Faulty {
    fn arm(&self) -> &ArmGeometry {
        self.inner.arm()
    }
    fn sensors(&self) -> &Sensors {
        self.inner.sensors()
    }
    fn insert(&mut self, cmd: Insertion) -> MotionOutcome {
        self.inner.insert(cmd)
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
        let n = self.traces;
        self.traces += 1;
        match self.fault {
            Fault::LoseContact { nth, after } if n == nth => {
                self.injected = true;
                let mut samples = 0;
                self.inner.trace(cmd, &mut |s: &Sensors| {
                    samples += 1;
                    if samples > after {
                        let mut lost = s.clone();
                        lost.contacts.clear();
                        stop(&lost)
                    } else {
                        stop(s)
                    }
                })
            }
            Fault::Stall { nth, metres } if n == nth => {
                self.injected = true;
                let short = TraceCommand {
                    max_distance_m: metres,
                    ..cmd
                };
                let mut out = self.inner.trace(short, stop);
                if out.end == MotionEnd::Limit {
                    out.end = MotionEnd::Blocked;
                }
                out
            }
            _ => self.inner.trace(cmd, stop),
        }
    }
    fn move_free(&mut self, retract_m: f64, joint: Vec2, angle_rad: f64) -> MotionOutcome {
        self.inner.move_free(retract_m, joint, angle_rad)
    }
}

fn explore_with(world: &str, fault: Fault) -> (Exploration, bool) {
    let w = common::hand_made(world);
    let mut probe = Faulty {
        inner: IdealProbe::new(&w, &RigConfig::default()).unwrap(),
        fault,
        traces: 0,
        injected: false,
    };
    let lids: Vec<_> = w.lids().iter().map(|&l| w.lid_points(l)).collect();
    let out = explore(&mut probe, &lids, w.eps(), &PlannerConfig::default());
    (out, probe.injected)
}

#[test]
fn a_tip_that_leaves_the_surface_is_case_2_3_and_the_rest_is_registered() {
    let (clean, _) = explore_with(
        "round-bowl",
        Fault::Stall {
            nth: usize::MAX,
            metres: 0.0,
        },
    );
    let (out, injected) = explore_with("round-bowl", Fault::LoseContact { nth: 0, after: 5 });
    assert!(injected);
    assert!(out.cases.left_free > 0, "{:?}", out.cases);
    // What the lost trace did not reach became an area, and the run went on to finish it.
    assert!(out.counters.areas_registered > clean.counters.areas_registered);
    assert_eq!(out.status, Status::Complete, "{:?}", out.counters);
    assert!(out.unknown.is_empty());
}

#[test]
fn a_trace_that_stops_by_itself_is_case_4_and_the_rest_is_registered() {
    let (clean, _) = explore_with(
        "round-bowl",
        Fault::Stall {
            nth: usize::MAX,
            metres: 0.0,
        },
    );
    let (out, injected) = explore_with(
        "round-bowl",
        Fault::Stall {
            nth: 0,
            metres: 0.01,
        },
    );
    assert!(injected);
    assert!(out.cases.stalled > 0, "{:?}", out.cases);
    assert!(out.counters.areas_registered > clean.counters.areas_registered);
    assert_eq!(out.status, Status::Complete, "{:?}", out.counters);
}
