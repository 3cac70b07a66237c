//! A probe that counts what passes through it: every primitive by kind, the simulated time each
//! kind took, and the posture after each motion. The planner's loop reads its budget from one;
//! the bench wraps every strategy's probe in one, so a record's counts never rest on what a
//! planner says of itself.

use super::exploration::PlannerCounters;
use super::primitive_time::PrimitiveTime;
use crate::geometry::Vec2;
use crate::probe::{
    ArmGeometry, Insertion, MotionEnd, MotionOutcome, Probe, RotationFreedom, Sensors,
    TraceCommand, TraceControl, Turn,
};

/// A [`Probe`] that counts what passes through it (the counters it fills: insertions, swings,
/// traces, primitives and timeouts).
pub struct CountingProbe<'a> {
    inner: &'a mut dyn Probe,
    /// Insertions, swings, traces and every primitive (rotation-freedom probes included).
    pub counts: PlannerCounters,
    /// Simulated time spent in each kind of primitive.
    pub time: PrimitiveTime,
    /// `(end joint, tip)` after each motion (rotation-freedom probes leave the posture alone).
    pub postures: Vec<(Vec2, Vec2)>,
}

impl<'a> CountingProbe<'a> {
    /// Count what passes through to `inner`.
    pub fn new(inner: &'a mut dyn Probe) -> CountingProbe<'a> {
        CountingProbe {
            inner,
            counts: PlannerCounters::default(),
            time: PrimitiveTime::default(),
            postures: Vec::new(),
        }
    }

    fn now(&self) -> f64 {
        self.inner.sensors().time_s
    }

    fn moved(&mut self, out: MotionOutcome) -> MotionOutcome {
        self.counts.primitives += 1;
        if out.end == MotionEnd::Timeout {
            self.counts.timeouts += 1;
        }
        let s = self.inner.sensors();
        let tip = s.joint_pos + s.probe_dir * self.inner.arm().probe_m;
        self.postures.push((s.joint_pos, tip));
        out
    }
}

impl Probe for CountingProbe<'_> {
    fn arm(&self) -> &ArmGeometry {
        self.inner.arm()
    }
    fn sensors(&self) -> &Sensors {
        self.inner.sensors()
    }
    fn insert(&mut self, cmd: Insertion) -> MotionOutcome {
        self.counts.insertions += 1;
        let t0 = self.now();
        let out = self.inner.insert(cmd);
        self.time.insert_s += self.now() - t0;
        self.moved(out)
    }
    fn swing(&mut self, turn: Turn, max_angle_rad: f64) -> MotionOutcome {
        self.counts.swings += 1;
        let t0 = self.now();
        let out = self.inner.swing(turn, max_angle_rad);
        self.time.swing_s += self.now() - t0;
        self.moved(out)
    }
    fn rotate_by(&mut self, angle_rad: f64) -> MotionOutcome {
        let t0 = self.now();
        let out = self.inner.rotate_by(angle_rad);
        self.time.rotate_s += self.now() - t0;
        self.moved(out)
    }
    fn rotation_freedom(&mut self) -> RotationFreedom {
        self.counts.primitives += 1;
        let t0 = self.now();
        let out = self.inner.rotation_freedom();
        self.time.probe_s += self.now() - t0;
        out
    }
    fn trace(
        &mut self,
        cmd: TraceCommand,
        stop: &mut dyn FnMut(&Sensors) -> TraceControl,
    ) -> MotionOutcome {
        self.counts.traces += 1;
        let t0 = self.now();
        let out = self.inner.trace(cmd, stop);
        self.time.trace_s += self.now() - t0;
        self.moved(out)
    }
    fn move_free(&mut self, retract_m: f64, joint: Vec2, angle_rad: f64) -> MotionOutcome {
        self.free(|p| p.move_free(retract_m, joint, angle_rad))
    }
    fn move_through(&mut self, retract_m: f64, joint: Vec2, angle_rad: f64) -> MotionOutcome {
        self.free(|p| p.move_through(retract_m, joint, angle_rad))
    }
    fn cruise(&mut self, joint: Vec2, angle_rad: f64) -> MotionOutcome {
        self.free(|p| p.cruise(joint, angle_rad))
    }
}

impl CountingProbe<'_> {
    /// One free motion of any kind, its time counted as free-move time.
    fn free(&mut self, motion: impl FnOnce(&mut dyn Probe) -> MotionOutcome) -> MotionOutcome {
        let t0 = self.now();
        let out = motion(&mut *self.inner);
        self.time.free_s += self.now() - t0;
        self.moved(out)
    }
}
