//! The recording probe: a [`Probe`] that passes every command to the probe it wraps and writes
//! what went by on a [`Tape`]. The planner drives it like any probe and cannot tell.

use super::Tape;
use crate::geometry::Vec2;
use crate::probe::{
    ArmGeometry, Insertion, MotionOutcome, Probe, RotationFreedom, Sensors, TraceCommand,
    TraceControl, Turn,
};
use std::sync::{Arc, Mutex, MutexGuard};

/// A probe wrapper that records primitives and sensor samples.
pub struct Recorder<'a> {
    inner: &'a mut dyn Probe,
    tape: Arc<Mutex<Tape>>,
}

fn lock(tape: &Mutex<Tape>) -> MutexGuard<'_, Tape> {
    tape.lock().unwrap_or_else(|p| p.into_inner())
}

impl<'a> Recorder<'a> {
    /// Record `inner` on `tape` (shared with a backend's step observer, if any).
    pub fn new(inner: &'a mut dyn Probe, tape: Arc<Mutex<Tape>>) -> Recorder<'a> {
        lock(&tape).sensors(inner.sensors(), true);
        Recorder { inner, tape }
    }

    fn motion(
        &mut self,
        kind: &'static str,
        detail: String,
        f: impl FnOnce(&mut dyn Probe) -> MotionOutcome,
    ) -> MotionOutcome {
        lock(&self.tape).begin(kind, detail, self.inner.sensors().time_s);
        let out = f(&mut *self.inner);
        let mut tape = lock(&self.tape);
        tape.sensors(&out.sensors, true);
        tape.end(out.sensors.time_s, format!("{:?}", out.end));
        out
    }
}

impl Probe for Recorder<'_> {
    fn arm(&self) -> &ArmGeometry {
        self.inner.arm()
    }
    fn sensors(&self) -> &Sensors {
        self.inner.sensors()
    }
    fn insert(&mut self, cmd: Insertion) -> MotionOutcome {
        let detail = if cmd.fast_len_m() > 0.0 {
            format!(
                "up to {:.1} mm, fast from {:.1} to {:.1} mm",
                cmd.max_m * 1e3,
                cmd.fast_from_m * 1e3,
                cmd.fast_to_m * 1e3
            )
        } else {
            format!("up to {:.1} mm", cmd.max_m * 1e3)
        };
        self.motion("insert", detail, |p| p.insert(cmd))
    }
    fn swing(&mut self, turn: Turn, max_angle_rad: f64) -> MotionOutcome {
        let detail = format!("{turn:?} up to {:.1}°", max_angle_rad.to_degrees());
        self.motion("swing", detail, |p| p.swing(turn, max_angle_rad))
    }
    fn rotate_by(&mut self, angle_rad: f64) -> MotionOutcome {
        let detail = format!("{:.1}°", angle_rad.to_degrees());
        self.motion("rotate_by", detail, |p| p.rotate_by(angle_rad))
    }
    fn rotation_freedom(&mut self) -> RotationFreedom {
        lock(&self.tape).begin(
            "rotation_freedom",
            String::new(),
            self.inner.sensors().time_s,
        );
        let free = self.inner.rotation_freedom();
        let end = format!(
            "ccw {}, cw {}",
            if free.ccw_free { "free" } else { "blocked" },
            if free.cw_free { "free" } else { "blocked" }
        );
        let s = self.inner.sensors();
        let mut tape = lock(&self.tape);
        tape.sensors(s, true);
        tape.end(s.time_s, end);
        free
    }
    fn trace(
        &mut self,
        cmd: TraceCommand,
        stop: &mut dyn FnMut(&Sensors) -> TraceControl,
    ) -> MotionOutcome {
        let detail = format!(
            "along ({:.2}, {:.2}), torque {}, up to {:.0} mm",
            cmd.direction.x,
            cmd.direction.y,
            if cmd.torque_sign > 0.0 { "ccw" } else { "cw" },
            cmd.max_distance_m * 1e3
        );
        let tape = self.tape.clone();
        self.motion("trace", detail, move |p| {
            p.trace(cmd, &mut |s: &Sensors| {
                lock(&tape).sensors(s, false);
                stop(s)
            })
        })
    }
    fn move_free(&mut self, retract_m: f64, joint: Vec2, angle_rad: f64) -> MotionOutcome {
        let detail = free_detail("to", joint, angle_rad);
        self.motion("move_free", detail, |p| {
            p.move_free(retract_m, joint, angle_rad)
        })
    }
    fn move_through(&mut self, retract_m: f64, joint: Vec2, angle_rad: f64) -> MotionOutcome {
        let detail = free_detail("through", joint, angle_rad);
        self.motion("move_free", detail, |p| {
            p.move_through(retract_m, joint, angle_rad)
        })
    }
    fn cruise(&mut self, joint: Vec2, angle_rad: f64) -> MotionOutcome {
        let detail = free_detail("cruise to", joint, angle_rad);
        self.motion("move_free", detail, |p| p.cruise(joint, angle_rad))
    }
}

/// A free motion's line on the tape: how it goes (`to`, `through`, `cruise to`), where, and at
/// which probe angle.
fn free_detail(how: &str, joint: Vec2, angle_rad: f64) -> String {
    format!(
        "{how} ({:.3}, {:.3}) at {:.1}°",
        joint.x,
        joint.y,
        angle_rad.to_degrees()
    )
}
