//! Planners written in Python: [`PyPlanner`] is a [`Planner`] that calls the Python object's
//! `explore(probe, setup)`, handing it a [`PyProbe`] — the primitive motions and the sensors,
//! nothing else — valid only during that call.

use pullsense::geometry::{Vec2, v2};
use pullsense::planner::{Exploration, Planner, Reason, Setup, Status};
use pullsense::probe::{
    Command, Insertion, MotionEnd, MotionOutcome, Probe, Reply, Sensors, TraceCommand,
    TraceControl, Turn,
};
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::cell::Cell;
use std::ptr::NonNull;

/// A probe borrowed for one `explore` call.
type ProbePtr = NonNull<dyn Probe + 'static>;

/// The probe a Python planner drives: primitive motions in, sensor readings out. It is valid only
/// inside the `explore(probe, setup)` call it was handed to.
#[pyclass(unsendable, name = "Probe", module = "pullsense")]
pub struct PyProbe {
    ptr: Cell<Option<ProbePtr>>,
    busy: Cell<bool>,
}

/// The pointer, sent to the thread that steps the physics while Python waits.
struct SendPtr(ProbePtr);
// SAFETY: the probe is used by one thread at a time: the Python thread that owns the `PyProbe`
// waits (the interpreter released) while the motion runs, and the `busy` flag keeps any other
// call out.
unsafe impl Send for SendPtr {}

impl PyProbe {
    fn new(probe: &mut dyn Probe) -> PyProbe {
        let raw: *mut (dyn Probe + '_) = probe;
        // SAFETY: the lifetime is erased only for the duration of `explore`; `invalidate` clears
        // the pointer before the borrow ends, and every use checks it.
        let raw: *mut (dyn Probe + 'static) = unsafe { std::mem::transmute(raw) };
        PyProbe {
            ptr: Cell::new(NonNull::new(raw)),
            busy: Cell::new(false),
        }
    }

    fn invalidate(&self) {
        self.ptr.set(None);
    }

    fn with<R>(&self, f: impl FnOnce(&mut dyn Probe) -> R) -> PyResult<R> {
        let Some(p) = self.ptr.get() else {
            return Err(PyRuntimeError::new_err(
                "the probe is only valid inside the explore(probe, setup) call it was handed to",
            ));
        };
        if self.busy.replace(true) {
            return Err(PyRuntimeError::new_err(
                "the probe is moving: a trace's stop callback may read the sensors it is given, not move the probe",
            ));
        }
        // SAFETY: valid (checked) and not aliased (the busy flag).
        let out = f(unsafe { &mut *p.as_ptr() });
        self.busy.set(false);
        Ok(out)
    }

    /// Run a motion with the interpreter released.
    fn motion(
        &self,
        py: Python<'_>,
        f: impl FnOnce(&mut dyn Probe) -> MotionOutcome + Send,
    ) -> PyResult<MotionOutcome> {
        let Some(p) = self.ptr.get() else {
            return self.with(|_| unreachable!());
        };
        if self.busy.replace(true) {
            return Err(PyRuntimeError::new_err(
                "the probe is moving: a trace's stop callback may read the sensors it is given, not move the probe",
            ));
        }
        let send = SendPtr(p);
        let out = py.detach(move || {
            let send = send;
            // SAFETY: see `SendPtr`.
            f(unsafe { &mut *send.0.as_ptr() })
        });
        self.busy.set(false);
        Ok(out)
    }

    /// Fly a motion command (no trace callback) with the interpreter released: its dict.
    fn fly<'py>(&self, py: Python<'py>, cmd: Command) -> PyResult<Bound<'py, PyDict>> {
        let o = self.motion(py, move |p| {
            match cmd.apply(p, &mut |_| TraceControl::Continue) {
                Reply::Motion(m) => m,
                Reply::Freedom(_) => unreachable!("a motion command"),
            }
        })?;
        outcome_dict(py, &o)
    }
}

/// How a motion ended, as Python sees it.
pub fn end_name(e: MotionEnd) -> &'static str {
    match e {
        MotionEnd::Contact => "contact",
        MotionEnd::Limit => "limit",
        MotionEnd::Blocked => "blocked",
        MotionEnd::Timeout => "timeout",
        MotionEnd::Stopped => "stopped",
    }
}

/// A sensor snapshot as a dict, with the tip contact's surface point (`tip_point`, or None).
pub fn sensors_dict<'py>(py: Python<'py>, s: &Sensors) -> PyResult<Bound<'py, PyAny>> {
    let d = pythonize::pythonize(py, s)
        .map_err(|e| PyRuntimeError::new_err(format!("sensors: {e}")))?;
    let tip = s.tip_point().map(|p| (p.x, p.y));
    d.set_item("tip_point", tip)?;
    Ok(d)
}

fn outcome_dict<'py>(py: Python<'py>, o: &MotionOutcome) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("end", end_name(o.end))?;
    d.set_item("travelled", o.travelled)?;
    d.set_item("sensors", sensors_dict(py, &o.sensors)?)?;
    Ok(d)
}

/// What a primitive returned, as a dict: `{"end", "travelled", "sensors"}` for a motion,
/// `{"ccw_free", "cw_free", "blocked"}` for a rotation-freedom answer.
pub fn reply_dict<'py>(py: Python<'py>, r: &Reply) -> PyResult<Bound<'py, PyDict>> {
    let f = match r {
        Reply::Motion(m) => return outcome_dict(py, m),
        Reply::Freedom(f) => f,
    };
    let d = PyDict::new(py);
    d.set_item("ccw_free", f.ccw_free)?;
    d.set_item("cw_free", f.cw_free)?;
    match &f.blocked {
        Some(s) => d.set_item("blocked", sensors_dict(py, s)?)?,
        None => d.set_item("blocked", py.None())?,
    }
    Ok(d)
}

fn point(p: (f64, f64)) -> Vec2 {
    v2(p.0, p.1)
}

#[pymethods]
impl PyProbe {
    /// The arm's geometry: `base` [x, y], `link1_m`, `link2_m`, `probe_m`, `probe_radius_m`.
    #[getter]
    fn arm<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let arm = self.with(|p| *p.arm())?;
        pythonize::pythonize(py, &arm).map_err(|e| PyRuntimeError::new_err(e.to_string()))
    }

    /// The latest sensor snapshot.
    fn sensors<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let s = self.with(|p| p.sensors().clone())?;
        sensors_dict(py, &s)
    }

    /// Move the end joint along the probe towards the tip until it touches or `max_m` is
    /// covered; `fast_from_m..fast_to_m` of the travel may be flown at the approach speed.
    #[pyo3(signature = (max_m, fast_from_m = 0.0, fast_to_m = 0.0))]
    fn insert<'py>(
        &self,
        py: Python<'py>,
        max_m: f64,
        fast_from_m: f64,
        fast_to_m: f64,
    ) -> PyResult<Bound<'py, PyDict>> {
        let cmd = if fast_to_m > fast_from_m {
            Insertion::approach(fast_from_m, fast_to_m, max_m)
        } else {
            Insertion::slow(max_m)
        };
        self.fly(py, Command::Insert(cmd))
    }

    /// Rotate about the end joint, `turn` "ccw" or "cw", until contact or `max_angle_rad`.
    fn swing<'py>(
        &self,
        py: Python<'py>,
        turn: &str,
        max_angle_rad: f64,
    ) -> PyResult<Bound<'py, PyDict>> {
        let t = match turn {
            "ccw" => Turn::Ccw,
            "cw" => Turn::Cw,
            other => {
                return Err(crate::bad(format!(
                    "swing: turn `{other}` is neither ccw nor cw [rule: turn]"
                )));
            }
        };
        self.fly(
            py,
            Command::Swing {
                turn: t,
                max_angle_rad,
            },
        )
    }

    /// Rotate about the end joint by `angle_rad` (counter-clockwise positive).
    fn rotate_by<'py>(&self, py: Python<'py>, angle_rad: f64) -> PyResult<Bound<'py, PyDict>> {
        self.fly(py, Command::RotateBy { angle_rad })
    }

    /// A small torque each way: `{"ccw_free": bool, "cw_free": bool, "blocked": sensors or None}`.
    fn rotation_freedom<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let r = self.with(|p| p.rotation_freedom())?;
        reply_dict(py, &Reply::Freedom(r))
    }

    /// Trace: move the end joint along `direction` under the end-joint torque
    /// `torque_sign · tau0` for at most `max_distance_m`; `stop(sensors) -> bool`, if given, is
    /// called with every sample and ends the trace when it returns True.
    #[pyo3(signature = (direction, torque_sign, max_distance_m, stop = None))]
    fn trace<'py>(
        &self,
        py: Python<'py>,
        direction: (f64, f64),
        torque_sign: f64,
        max_distance_m: f64,
        stop: Option<Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let d = point(direction);
        let n = d.norm();
        if !(n.is_finite() && n > 0.0) {
            return Err(crate::bad(
                "trace: direction must be a non-zero vector [rule: direction]",
            ));
        }
        let cmd = TraceCommand {
            direction: d / n,
            torque_sign: if torque_sign >= 0.0 { 1.0 } else { -1.0 },
            max_distance_m,
        };
        let Some(stop) = stop else {
            let o = self.motion(py, move |p| p.trace(cmd, &mut |_| TraceControl::Continue))?;
            return outcome_dict(py, &o);
        };
        let mut failure: Option<PyErr> = None;
        let o = self.with(|p| {
            p.trace(cmd, &mut |s| {
                let verdict = sensors_dict(py, s)
                    .and_then(|d| stop.call1((d,)))
                    .and_then(|v| v.is_truthy());
                match verdict {
                    Ok(true) => TraceControl::Stop,
                    Ok(false) => TraceControl::Continue,
                    Err(e) => {
                        failure.get_or_insert(e);
                        TraceControl::Stop
                    }
                }
            })
        })?;
        if let Some(e) = failure {
            return Err(e);
        }
        outcome_dict(py, &o)
    }

    /// Retract along the probe by `retract_m`, then move through free space to put the end
    /// joint at `joint` with the probe at `angle_rad`.
    fn move_free<'py>(
        &self,
        py: Python<'py>,
        retract_m: f64,
        joint: (f64, f64),
        angle_rad: f64,
    ) -> PyResult<Bound<'py, PyDict>> {
        self.fly(
            py,
            Command::MoveFree {
                retract_m,
                joint: point(joint),
                angle_rad,
            },
        )
    }

    /// `move_free` to a waypoint another free move continues from (ends as the joint passes).
    fn move_through<'py>(
        &self,
        py: Python<'py>,
        retract_m: f64,
        joint: (f64, f64),
        angle_rad: f64,
    ) -> PyResult<Bound<'py, PyDict>> {
        self.fly(
            py,
            Command::MoveThrough {
                retract_m,
                joint: point(joint),
                angle_rad,
            },
        )
    }

    /// A fast free move wholly above everything the probe could touch.
    fn cruise<'py>(
        &self,
        py: Python<'py>,
        joint: (f64, f64),
        angle_rad: f64,
    ) -> PyResult<Bound<'py, PyDict>> {
        self.fly(
            py,
            Command::Cruise {
                joint: point(joint),
                angle_rad,
            },
        )
    }
}

/// A planner written in Python.
pub struct PyPlanner {
    name: String,
    obj: Py<PyAny>,
}

impl PyPlanner {
    /// The Python object `obj` (with `explore(probe, setup)`) under `name`.
    pub fn new(name: String, obj: Py<PyAny>) -> PyPlanner {
        PyPlanner { name, obj }
    }
}

fn setup_dict<'py>(py: Python<'py>, s: &Setup<'_>) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let lids: Vec<((f64, f64), (f64, f64))> = s
        .lids
        .iter()
        .map(|(a, b)| ((a.x, a.y), (b.x, b.y)))
        .collect();
    d.set_item("lids", lids)?;
    d.set_item("eps", s.eps)?;
    d.set_item(
        "arm",
        pythonize::pythonize(py, &s.arm).map_err(|e| PyRuntimeError::new_err(e.to_string()))?,
    )?;
    d.set_item(
        "config",
        pythonize::pythonize(py, s.config).map_err(|e| PyRuntimeError::new_err(e.to_string()))?,
    )?;
    d.set_item("seed", s.seed)?;
    Ok(d)
}

fn exploration_of(v: &Bound<'_, PyAny>) -> PyResult<Exploration> {
    let mut out = Exploration::empty();
    let get = |k: &str| -> PyResult<Option<Bound<'_, PyAny>>> {
        match v.get_item(k) {
            Ok(x) if !x.is_none() => Ok(Some(x)),
            Ok(_) => Ok(None),
            Err(_) => Ok(None),
        }
    };
    if let Some(w1) = get("w1")? {
        let lines: Vec<Vec<(f64, f64)>> = w1.extract()?;
        out.w1 = lines
            .into_iter()
            .map(|l| l.into_iter().map(point).collect())
            .collect();
    }
    for (key, target) in [("w2", &mut out.w2), ("w3", &mut out.w3)] {
        if let Some(x) = get(key)? {
            let segs: Vec<((f64, f64), (f64, f64))> = x.extract()?;
            *target = segs
                .into_iter()
                .map(|(a, b)| [point(a), point(b)])
                .collect();
        }
    }
    let complete: bool = get("complete")?.map_or(Ok(true), |c| c.extract())?;
    if !complete {
        out.status = Status::Incomplete;
        let reason: Option<String> = get("reason")?.map(|r| r.extract()).transpose()?;
        let r = match reason {
            Some(name) => serde_json::from_value::<Reason>(serde_json::Value::String(name.clone()))
                .map_err(|_| {
                    crate::bad(format!("explore: unknown reason `{name}` [rule: reason]"))
                })?,
            None => Reason::BudgetAreas,
        };
        out.reason = Some(r);
    }
    Ok(out)
}

impl Planner for PyPlanner {
    fn name(&self) -> &str {
        &self.name
    }

    fn explore(&self, probe: &mut dyn Probe, setup: &Setup<'_>) -> Exploration {
        Python::attach(|py| {
            let handle = match Bound::new(py, PyProbe::new(probe)) {
                Ok(h) => h,
                Err(e) => panic!("the Python planner `{}`: {e}", self.name),
            };
            let result = setup_dict(py, setup).and_then(|s| {
                self.obj
                    .bind(py)
                    .call_method1("explore", (handle.clone(), s))
            });
            handle.borrow().invalidate();
            match result.and_then(|v| exploration_of(&v)) {
                Ok(e) => e,
                // A planner that raised is a failed run (the record's `error`), not a crash.
                Err(e) => panic!("the Python planner `{}` raised {e}", self.name),
            }
        })
    }
}
