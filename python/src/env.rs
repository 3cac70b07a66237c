//! The core of the Gymnasium environment: [`EnvCore`] steps an [`Episode`] one primitive per
//! call from a compact action (`kind`, `stop`, four numbers; `action.rs`), returning the
//! observation as packed floats; [`Driver`] is a registered planner driven one primitive at a time through the same
//! actions (the reference agent); [`PyReply`] what a primitive returned.

use crate::action::{KINDS, action_of, command_of, end_code, face_code};
use crate::probe::{end_name, reply_dict, sensors_dict};
use crate::{WorldArg, bad, config_of, strategy_of};
use pullsense::eval::{Backend, Episode};
use pullsense::planner::{Exploration, Next, Stepper};
use pullsense::probe::{Command, Reply, Sensors, TraceControl};
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict};

/// Fixed part of the observation: joint angles (3), joint speeds (3), end-joint torque, joint
/// position (2), joint velocity (2), probe direction (2), time, how the last primitive ended,
/// how far it went, and the rotation-freedom answer (2).
pub const HEAD: usize = 18;

/// What one primitive returned, and the sensors after it.
#[pyclass(frozen, eq, name = "Reply", module = "pullsense")]
#[derive(PartialEq)]
pub struct PyReply {
    reply: Reply,
    after: Sensors,
}

#[pymethods]
impl PyReply {
    /// How the motion ended (`contact`, `limit`, `blocked`, `timeout`, `stopped`), or None for a
    /// rotation-freedom answer.
    #[getter]
    fn end(&self) -> Option<&'static str> {
        self.reply.motion().map(|m| end_name(m.end))
    }

    /// The reply as a dict: `{"end", "travelled", "sensors"}` for a motion, `{"ccw_free",
    /// "cw_free", "blocked"}` for a rotation-freedom answer.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        reply_dict(py, &self.reply)
    }
}

/// What [`EnvCore::step`] returns.
type StepOut<'py> = (Bound<'py, PyBytes>, f64, PyReply, usize, f64, f64, f64);

/// An episode: one world on one backend, stepped one primitive per call.
#[pyclass(unsendable, name = "EnvCore", module = "pullsense")]
pub struct EnvCore {
    ep: Episode,
    max_contacts: usize,
    max_lids: usize,
    last: [f64; 4],
}

impl EnvCore {
    fn pack(&self) -> Vec<f64> {
        let s = self.ep.sensors();
        let mut v = Vec::with_capacity(HEAD + 5 * self.max_contacts + 5 * self.max_lids);
        v.extend_from_slice(&s.joint_angles);
        v.extend_from_slice(&s.joint_speeds);
        v.push(s.end_torque_nm);
        v.extend_from_slice(&[s.joint_pos.x, s.joint_pos.y, s.joint_vel.x, s.joint_vel.y]);
        v.extend_from_slice(&[s.probe_dir.x, s.probe_dir.y, s.time_s]);
        v.extend_from_slice(&self.last);
        let k = self.max_contacts;
        for i in 0..k {
            match s.contacts.get(i) {
                Some(c) => {
                    v.extend_from_slice(&[c.s_m, face_code(c.face), c.normal_force_n, c.offset_m])
                }
                None => v.extend_from_slice(&[0.0; 4]),
            }
        }
        v.extend((0..k).map(|i| if i < s.contacts.len() { 1.0 } else { 0.0 }));
        let lids = self.ep.lids();
        for i in 0..self.max_lids {
            match lids.get(i) {
                Some((a, b)) => v.extend_from_slice(&[a.x, a.y, b.x, b.y]),
                None => v.extend_from_slice(&[0.0; 4]),
            }
        }
        v.extend((0..self.max_lids).map(|i| if i < lids.len() { 1.0 } else { 0.0 }));
        v
    }

    fn bytes<'py>(&self, py: Python<'py>) -> Bound<'py, PyBytes> {
        let v = self.pack();
        let n = std::mem::size_of::<f64>();
        PyBytes::new_with(py, v.len() * n, |buf| {
            for (chunk, f) in buf.chunks_exact_mut(n).zip(&v) {
                chunk.copy_from_slice(&f.to_ne_bytes());
            }
            Ok(())
        })
        .expect("allocating the observation")
    }
}

#[pymethods]
impl EnvCore {
    /// Start an episode on `world` (`backend` "ideal" or "physics"; `seed` seeds the sensor
    /// noise and the planner).
    #[new]
    #[pyo3(signature = (world, backend = "ideal", config = None, seed = 0, max_contacts = 8, max_lids = 4))]
    fn new(
        world: WorldArg<'_>,
        backend: &str,
        config: Option<&Bound<'_, PyAny>>,
        seed: u64,
        max_contacts: usize,
        max_lids: usize,
    ) -> PyResult<EnvCore> {
        let world = world.world()?;
        let backend: Backend = backend.parse().map_err(bad)?;
        let cfg = config_of(config)?;
        if world.lids().len() > max_lids {
            return Err(bad(format!(
                "{}: {} lids, more than max_lids = {max_lids} [rule: max-lids]",
                world.name(),
                world.lids().len()
            )));
        }
        let ep = Episode::new(&world, backend, &cfg, seed)
            .map_err(|e| bad(format!("{}: {e}", world.name())))?;
        Ok(EnvCore {
            ep,
            max_contacts,
            max_lids,
            last: [0.0; 4],
        })
    }

    /// The observation now, as packed native-endian float64s (the environment unpacks it).
    fn observe<'py>(&self, py: Python<'py>) -> Bound<'py, PyBytes> {
        self.bytes(py)
    }

    /// Fly one primitive: `(observation bytes, reward in metres, reply, primitives so far,
    /// simulated seconds so far, covered metres so far, coverage)`. A trace's samples also go to
    /// `stop_fn` (a `Driver`, or a callable `sensors dict -> bool` that ends it on True).
    #[pyo3(signature = (kind, stop, x, stop_fn = None))]
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        kind: i64,
        stop: i64,
        x: [f64; 4],
        stop_fn: Option<Bound<'py, PyAny>>,
    ) -> PyResult<StepOut<'py>> {
        let cmd = command_of(kind, stop, x).map_err(bad)?;
        let mut failure: Option<PyErr> = None;
        let driver = stop_fn.as_ref().and_then(|f| f.cast::<Driver>().ok());
        let (reply, reward) = match (&stop_fn, driver) {
            (_, Some(d)) => {
                let mut d = d.borrow_mut();
                self.ep.step(&cmd, &mut |s| d.sample(py, s))
            }
            (Some(f), None) => self.ep.step(&cmd, &mut |s| {
                if failure.is_some() {
                    return TraceControl::Stop;
                }
                match sensors_dict(py, s)
                    .and_then(|d| f.call1((d,)))
                    .and_then(|v| v.is_truthy())
                {
                    Ok(true) => TraceControl::Stop,
                    Ok(false) => TraceControl::Continue,
                    Err(e) => {
                        failure = Some(e);
                        TraceControl::Stop
                    }
                }
            }),
            (None, None) => self.ep.step(&cmd, &mut |_| TraceControl::Continue),
        };
        if let Some(e) = failure {
            return Err(e);
        }
        self.last = match &reply {
            Reply::Motion(m) => [end_code(m.end), m.travelled, 0.0, 0.0],
            Reply::Freedom(f) => [
                0.0,
                0.0,
                f64::from(u8::from(f.ccw_free)),
                f64::from(u8::from(f.cw_free)),
            ],
        };
        let after = self.ep.sensors().clone();
        let c = self.ep.coverage();
        Ok((
            self.bytes(py),
            reward,
            PyReply { reply, after },
            self.ep.primitives(),
            self.ep.sim_time_s(),
            c.covered_m(),
            c.fraction(),
        ))
    }

    /// A registered strategy (a name, or a Python planner) driven one primitive at a time from
    /// this episode's setup: the reference agent.
    fn drive(&self, strategy: &Bound<'_, PyAny>) -> PyResult<Driver> {
        let s = strategy_of(strategy)?;
        let planner = s
            .planner()
            .ok_or_else(|| bad(format!("strategy `{s}` is not registered [rule: strategy]")))?;
        let stepper = Stepper::start(planner, &self.ep.setup(), self.ep.sensors());
        Ok(Driver {
            stepper,
            outcome: None,
        })
    }

    /// The scores of what a finished driver's planner returned (the run record's `metrics`), or
    /// None while it runs or if it failed.
    fn score<'py>(&self, py: Python<'py>, driver: &Driver) -> PyResult<Option<Bound<'py, PyAny>>> {
        match &driver.outcome {
            Some(Ok(exp)) => Ok(Some(crate::to_py(py, &self.ep.score(exp))?)),
            _ => Ok(None),
        }
    }

    /// Primitives flown so far.
    #[getter]
    fn primitives(&self) -> usize {
        self.ep.primitives()
    }

    /// Simulated time so far, seconds.
    #[getter]
    fn sim_time_s(&self) -> f64 {
        self.ep.sim_time_s()
    }

    /// Touchable length covered by sensed contacts so far, metres.
    #[getter]
    fn covered_m(&self) -> f64 {
        self.ep.coverage().covered_m()
    }

    /// The oracle's touchable length, metres.
    #[getter]
    fn touchable_m(&self) -> f64 {
        self.ep.coverage().touchable_m()
    }

    /// Covered ÷ touchable.
    #[getter]
    fn coverage(&self) -> f64 {
        self.ep.coverage().fraction()
    }

    /// The world's name.
    #[getter]
    fn world(&self) -> String {
        self.ep.world_name().to_string()
    }

    /// The sizes of the observation's parts: `(head, max_contacts, max_lids)`.
    #[getter]
    fn layout(&self) -> (usize, usize, usize) {
        (HEAD, self.max_contacts, self.max_lids)
    }

    /// What a planner may know before it starts: `lids`, `eps`, `arm`.
    fn setup<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let s = self.ep.setup();
        let d = PyDict::new(py);
        let lids: Vec<((f64, f64), (f64, f64))> = s
            .lids
            .iter()
            .map(|(a, b)| ((a.x, a.y), (b.x, b.y)))
            .collect();
        d.set_item("lids", lids)?;
        d.set_item("eps", s.eps)?;
        d.set_item("arm", crate::to_py(py, &s.arm)?)?;
        Ok(d)
    }

    /// The action codes' names, by code.
    #[staticmethod]
    fn kinds() -> Vec<&'static str> {
        KINDS.to_vec()
    }
}

/// A planner driven one primitive at a time: `act(reply)` answers the last primitive and
/// returns the next action `(kind, stop, x)`, or None when the planner has returned; passed as
/// `stop_fn` to a trace it gives the planner's own stop rule.
#[pyclass(unsendable, name = "Driver", module = "pullsense")]
pub struct Driver {
    stepper: Stepper,
    outcome: Option<Result<Exploration, String>>,
}

impl Driver {
    fn sample(&mut self, py: Python<'_>, s: &Sensors) -> TraceControl {
        let stepper = &mut self.stepper;
        py.detach(|| stepper.sample(s))
    }
}

#[pymethods]
impl Driver {
    /// Answer the last primitive with its reply (None before the first) and return the next
    /// action `(kind, stop, x)`, or None when the planner has returned.
    #[pyo3(signature = (reply = None))]
    fn act(
        &mut self,
        py: Python<'_>,
        reply: Option<PyRef<'_, PyReply>>,
    ) -> PyResult<Option<(i64, i64, [f64; 4])>> {
        if self.outcome.is_some() {
            return Ok(None);
        }
        if let Some(r) = reply {
            self.stepper.reply(r.reply.clone(), &r.after);
        }
        let stepper = &mut self.stepper;
        match py.detach(|| stepper.request()) {
            Next::Command(c) => Ok(Some(action_of(&c))),
            Next::Done(e) => {
                self.outcome = Some(Ok(*e));
                Ok(None)
            }
            Next::Failed(m) => {
                self.outcome = Some(Err(m.clone()));
                Err(pyo3::exceptions::PyRuntimeError::new_err(format!(
                    "the driven planner failed: {m}"
                )))
            }
        }
    }

    /// Whether the planner has returned.
    #[getter]
    fn done(&self) -> bool {
        self.outcome.is_some()
    }

    /// Whether the planner's exploration is complete (None while it runs).
    #[getter]
    fn complete(&self) -> Option<bool> {
        match &self.outcome {
            Some(Ok(e)) => Some(e.status == pullsense::planner::Status::Complete),
            Some(Err(_)) => Some(false),
            None => None,
        }
    }
}

/// Fly `actions` (`(kind, stop, x)`, traces by their own stop rule only) from the start of an
/// episode on `world`, twice: on the bare backend probe and through an [`Episode`] (the
/// reward's bookkeeping included). Returns the seconds each took, primitives only, for the
/// crossing-cost benchmark.
#[pyfunction]
#[pyo3(signature = (world, actions, backend = "ideal", config = None, seed = 0))]
pub fn time_actions(
    world: WorldArg<'_>,
    actions: Vec<(i64, i64, [f64; 4])>,
    backend: &str,
    config: Option<&Bound<'_, PyAny>>,
    seed: u64,
) -> PyResult<(f64, f64)> {
    use std::time::Instant;
    let world = world.world()?;
    let backend: Backend = backend.parse().map_err(bad)?;
    let cfg = config_of(config)?;
    let cmds: Vec<Command> = actions
        .iter()
        .map(|&(k, s, x)| command_of(k, s, x))
        .collect::<Result<_, _>>()
        .map_err(bad)?;
    let mut probe = Episode::backend(&world, backend, &cfg, seed).map_err(bad)?;
    let t0 = Instant::now();
    for c in &cmds {
        std::hint::black_box(c.apply(probe.as_mut(), &mut |_| TraceControl::Continue));
    }
    let bare = t0.elapsed().as_secs_f64();
    let mut ep = Episode::new(&world, backend, &cfg, seed).map_err(bad)?;
    let t1 = Instant::now();
    for c in &cmds {
        std::hint::black_box(ep.step(c, &mut |_| TraceControl::Continue));
    }
    Ok((bare, t1.elapsed().as_secs_f64()))
}
