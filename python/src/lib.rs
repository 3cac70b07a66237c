//! `pullsense._pullsense`: the Python bindings. Worlds loaded, generated and scored by the
//! oracle; one run or a batch (in parallel, the interpreter released) on either backend with any
//! registered strategy; planners written in Python registered beside the built-ins; results
//! files read as flat tables. Errors are `pullsense.PullsenseError` with the command line's
//! one-line message.

mod action;
mod env;
mod probe;

use probe::PyPlanner;
use pullsense::batch::{
    BatchJob, BatchRecord, BatchTag, Provenance, RandomSpec, ResultsHeader, ResultsKind, Shard,
    cell_text, decode_results_bytes, flat_table, parse_results, random_worlds, results_text,
    run_all,
};
use pullsense::config::Config;
use pullsense::eval::{Backend, RunSettings, Strategy, register as register_strategy};
use pullsense::oracle::touchability;
use pullsense::world::{Family, World, generate};
use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use std::sync::Arc;

create_exception!(
    _pullsense,
    PullsenseError,
    PyValueError,
    "Bad input (a world, a configuration, a results file or an argument): the message is the command line's one line, naming the file, the field and the rule."
);

fn bad(msg: impl Into<String>) -> PyErr {
    PullsenseError::new_err(msg.into())
}

/// A validated world (surface, lids, `eps`).
#[pyclass(frozen, name = "World", module = "pullsense")]
#[derive(Clone)]
struct PyWorld {
    inner: Arc<World>,
}

#[pymethods]
impl PyWorld {
    /// Load and validate a world file (TOML, format 1).
    #[staticmethod]
    fn load(path: &str) -> PyResult<PyWorld> {
        let bytes = std::fs::read(path).map_err(|e| bad(format!("{path}: cannot read: {e}")))?;
        World::from_toml_bytes(&bytes, path)
            .map(|w| PyWorld { inner: Arc::new(w) })
            .map_err(|e| bad(e.to_string()))
    }

    /// Parse and validate a world from TOML text (`origin` names it in errors).
    #[staticmethod]
    #[pyo3(signature = (text, origin = "<string>"))]
    fn from_toml(text: &str, origin: &str) -> PyResult<PyWorld> {
        World::from_toml_str(text, origin)
            .map(|w| PyWorld { inner: Arc::new(w) })
            .map_err(|e| bad(e.to_string()))
    }

    /// The seeded random world of `family` (pits, undercut, mixed, slots, shelves).
    #[staticmethod]
    #[pyo3(signature = (seed, family = "mixed"))]
    fn generate(seed: u64, family: &str) -> PyResult<PyWorld> {
        let f: Family = family.parse().map_err(bad)?;
        World::from_file(&generate(seed, f))
            .map(|w| PyWorld { inner: Arc::new(w) })
            .map_err(|e| bad(e.to_string()))
    }

    /// The world's name.
    #[getter]
    fn name(&self) -> String {
        self.inner.name().to_string()
    }

    /// The smoothness scale, metres.
    #[getter]
    fn eps(&self) -> f64 {
        self.inner.eps()
    }

    /// The lids `((ax, ay), (bx, by))`, metres.
    #[getter]
    fn lids(&self) -> Vec<((f64, f64), (f64, f64))> {
        self.inner
            .lids()
            .iter()
            .map(|&l| {
                let (a, b) = self.inner.lid_points(l);
                ((a.x, a.y), (b.x, b.y))
            })
            .collect()
    }

    /// The surface polyline, left to right, metres.
    #[getter]
    fn surface(&self) -> Vec<(f64, f64)> {
        self.inner
            .surface()
            .points()
            .iter()
            .map(|p| (p.x, p.y))
            .collect()
    }

    /// The world as a format-1 TOML file.
    fn to_toml(&self) -> String {
        self.inner.to_file().to_toml_string()
    }

    fn __repr__(&self) -> String {
        format!(
            "World({:?}, {} lid(s), eps {} m)",
            self.inner.name(),
            self.inner.lids().len(),
            self.inner.eps()
        )
    }
}

/// A world argument: a `World` or a path to a world file.
#[derive(FromPyObject)]
enum WorldArg<'py> {
    World(Bound<'py, PyWorld>),
    Path(String),
}

impl WorldArg<'_> {
    fn world(self) -> PyResult<Arc<World>> {
        match self {
            WorldArg::World(w) => Ok(w.get().inner.clone()),
            WorldArg::Path(p) => PyWorld::load(&p).map(|w| w.inner),
        }
    }
}

/// Worlds from specs, as `pullsense batch --worlds` takes them: `random:N[:family][@seed]` or
/// world files.
#[pyfunction]
fn worlds(specs: Vec<String>) -> PyResult<Vec<PyWorld>> {
    let mut out = Vec::new();
    for spec in specs {
        match RandomSpec::parse(&spec) {
            Some(r) => out.extend(
                random_worlds(r.map_err(|e| bad(format!("worlds: {e}")))?)
                    .into_iter()
                    .map(|w| PyWorld { inner: Arc::new(w) }),
            ),
            None => out.push(PyWorld::load(&spec)?),
        }
    }
    Ok(out)
}

/// The configuration: the default, a mapping overriding any part of it, or TOML text.
fn config_of(config: Option<&Bound<'_, PyAny>>) -> PyResult<Config> {
    let Some(c) = config else {
        return Ok(Config::default());
    };
    if c.is_none() {
        return Ok(Config::default());
    }
    if let Ok(text) = c.extract::<String>() {
        return Config::from_toml_str(&text, "config").map_err(|e| bad(e.to_string()));
    }
    let value: serde_json::Value = pythonize::depythonize(c)
        .map_err(|e| bad(format!("config: not a mapping of settings: {e}")))?;
    let cfg: Config = serde_json::from_value(value)
        .map_err(|e| bad(format!("config: {e} [rule: known-keys]")))?;
    cfg.validate().map_err(|e| bad(format!("config: {e}")))?;
    Ok(cfg)
}

/// A strategy argument: a registered name, or a Python planner (registered on the way).
fn strategy_of(strategy: &Bound<'_, PyAny>) -> PyResult<Strategy> {
    if let Ok(name) = strategy.extract::<String>() {
        return name.parse::<Strategy>().map_err(bad);
    }
    register(strategy).and_then(|n| n.parse::<Strategy>().map_err(bad))
}

fn settings(
    backend: &str,
    strategy: &Bound<'_, PyAny>,
    config: Option<&Bound<'_, PyAny>>,
    seed: u64,
) -> PyResult<RunSettings> {
    Ok(RunSettings {
        backend: backend.parse::<Backend>().map_err(bad)?,
        strategy: strategy_of(strategy)?,
        config: config_of(config)?,
        seed,
    })
}

fn to_py<'py, T: serde::Serialize>(py: Python<'py>, v: &T) -> PyResult<Bound<'py, PyAny>> {
    pythonize::pythonize(py, v).map_err(|e| bad(format!("converting to Python: {e}")))
}

/// Register a Python planner: an object with a `name` (str) and `explore(probe, setup)`.
/// Returns the name, which `run` and `batch` then take like a built-in's.
#[pyfunction]
fn register(planner: &Bound<'_, PyAny>) -> PyResult<String> {
    let name: String = planner
        .getattr("name")
        .and_then(|n| n.extract())
        .map_err(|_| bad("planner: needs a `name` attribute (a string) [rule: planner-name]"))?;
    if !planner.hasattr("explore")? {
        return Err(bad(format!(
            "planner `{name}`: needs an `explore(probe, setup)` method [rule: planner-explore]"
        )));
    }
    let p = PyPlanner::new(name.clone(), planner.clone().unbind());
    register_strategy(Arc::new(p)).map_err(bad)?;
    Ok(name)
}

/// The registered strategies' names (the built-ins first).
#[pyfunction]
fn strategies() -> Vec<String> {
    pullsense::eval::registered()
        .iter()
        .map(|s| s.name().to_string())
        .collect()
}

/// Explore one world and score it: the run record as a dict.
#[pyfunction]
#[pyo3(signature = (world, backend = "physics", strategy = None, config = None, seed = 0))]
fn run<'py>(
    py: Python<'py>,
    world: WorldArg<'py>,
    backend: &str,
    strategy: Option<&Bound<'py, PyAny>>,
    config: Option<&Bound<'py, PyAny>>,
    seed: u64,
) -> PyResult<Bound<'py, PyAny>> {
    let world = world.world()?;
    let default = pyo3::types::PyString::new(py, "pulling").into_any();
    let s = settings(backend, strategy.unwrap_or(&default), config, seed)?;
    let out = py.detach(|| pullsense::eval::run_world(&world, &s));
    to_py(py, &out.record)
}

/// Run many worlds in parallel (the interpreter released while they run): a list of record
/// dicts in the worlds' order, each with its `index`. With `out`, also writes them as a
/// results file (its header first), which `read_results` and the command line read.
#[pyfunction]
#[pyo3(signature = (worlds, backend = "physics", strategy = None, config = None, seed = 0, threads = 0, out = None))]
#[allow(clippy::too_many_arguments)]
fn batch<'py>(
    py: Python<'py>,
    worlds: Vec<WorldArg<'py>>,
    backend: &str,
    strategy: Option<&Bound<'py, PyAny>>,
    config: Option<&Bound<'py, PyAny>>,
    seed: u64,
    threads: usize,
    out: Option<String>,
) -> PyResult<Bound<'py, PyList>> {
    let ws: Vec<Arc<World>> = worlds
        .into_iter()
        .map(WorldArg::world)
        .collect::<PyResult<_>>()?;
    let default = pyo3::types::PyString::new(py, "pulling").into_any();
    let s = settings(backend, strategy.unwrap_or(&default), config, seed)?;
    let jobs = BatchJob::for_worlds(ws.iter().cloned(), &s);
    let records = py.detach(|| run_all(&jobs, threads)).map_err(bad)?;
    if let Some(path) = out {
        let specs: Vec<String> = ws.iter().map(|w| w.name().to_string()).collect();
        let mut how = Provenance::of_this_process(&specs, threads);
        how.command = python_command(py);
        let n = jobs.len() as u64;
        let header = ResultsHeader::of(ResultsKind::Batch, &jobs, n, &[], Shard::WHOLE, &how);
        let tag = BatchTag::of(&jobs, Shard::WHOLE);
        let tagged: Vec<BatchRecord> = records
            .iter()
            .cloned()
            .map(|mut r| {
                r.batch = Some(tag.clone());
                r
            })
            .collect();
        std::fs::write(&path, results_text(Some(&header), &tagged))
            .map_err(|e| bad(format!("{path}: cannot write: {e}")))?;
    }
    let list = PyList::empty(py);
    for r in &records {
        list.append(to_py(py, r)?)?;
    }
    Ok(list)
}

/// `sys.argv`, for a results file's header.
fn python_command(py: Python<'_>) -> Vec<String> {
    py.import("sys")
        .and_then(|s| s.getattr("argv"))
        .and_then(|a| a.extract::<Vec<String>>())
        .map(|mut v| {
            v.insert(0, "python".into());
            v
        })
        .unwrap_or_else(|_| vec!["python".into()])
}

/// A results file's header (or None), column names and rows of cells.
type Table<'py> = (Bound<'py, PyAny>, Vec<String>, Vec<Vec<String>>);

/// A results file as a flat table: `(header, columns, rows)`, nested fields under dotted names
/// (`read_results` makes it a DataFrame). `.gz` files are read compressed.
#[pyfunction]
#[pyo3(signature = (path, with_config = false))]
fn read_results_table<'py>(py: Python<'py>, path: &str, with_config: bool) -> PyResult<Table<'py>> {
    let bytes = std::fs::read(path).map_err(|e| bad(format!("{path}: cannot read: {e}")))?;
    let text = decode_results_bytes(bytes, path).map_err(bad)?;
    let parsed = parse_results(&text, path).map_err(bad)?;
    if with_config && parsed.header.is_none() {
        return Err(bad(format!(
            "{path}: with_config: the file has no header (results schema 1), so no configuration is stored"
        )));
    }
    let records: Vec<BatchRecord> = parsed.records.into_iter().map(|(_, r)| r).collect();
    let table = flat_table(&records, parsed.header.as_ref(), with_config);
    let rows = table
        .rows
        .iter()
        .map(|row| row.iter().map(cell_text).collect())
        .collect();
    let header = match &parsed.header {
        Some(h) => to_py(py, h)?,
        None => py.None().into_bound(py),
    };
    Ok((header, table.columns, rows))
}

/// The oracle: how much of each lid's contour a probe of that shape can touch at all.
#[pyfunction]
#[pyo3(signature = (world, probe_length = None, probe_radius = None, config = None))]
fn oracle<'py>(
    py: Python<'py>,
    world: WorldArg<'py>,
    probe_length: Option<f64>,
    probe_radius: Option<f64>,
    config: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let world = world.world()?;
    let mut cfg = config_of(config)?;
    if let Some(l) = probe_length {
        cfg.rig.probe.length_m = Some(l);
    }
    if let Some(r) = probe_radius {
        cfg.rig.probe.radius_m = r;
    }
    cfg.rig.probe.validate().map_err(|e| {
        bad(format!(
            "oracle: {}",
            e.replace("rig.probe.length_m", "probe_length")
                .replace("rig.probe.radius_m", "probe_radius")
        ))
    })?;
    let touch = py.detach(|| touchability(&world, cfg.rig.probe.shape_for(&world), &cfg.oracle));
    let d = PyDict::new(py);
    d.set_item("world", world.name())?;
    d.set_item("probe_length_m", touch.probe.length_m)?;
    d.set_item("probe_radius_m", touch.probe.radius_m)?;
    d.set_item("contour_length_m", touch.contour_length_m())?;
    d.set_item("touchable_length_m", touch.touchable_length_m())?;
    d.set_item("lids", to_py(py, &touch.lids)?)?;
    Ok(d)
}

/// Whether a run record (a dict from `run`, `batch` or a results file) meets the success
/// criteria: `config`'s `[success]`, the default's when None.
#[pyfunction]
#[pyo3(signature = (record, config = None))]
fn succeeded(record: &Bound<'_, PyAny>, config: Option<&Bound<'_, PyAny>>) -> PyResult<bool> {
    let cfg = config_of(config)?;
    let mut value: serde_json::Value = pythonize::depythonize(record)
        .map_err(|e| bad(format!("succeeded: not a run record: {e}")))?;
    if let Some(m) = value.as_object_mut() {
        m.remove("index");
        m.remove("batch");
    }
    let r: pullsense::eval::RunRecord = serde_json::from_value(value)
        .map_err(|e| bad(format!("succeeded: not a run record: {e} [rule: record]")))?;
    Ok(r.succeeded(&cfg.success))
}

/// The embedded default configuration, as a dict (units in the field names).
#[pyfunction]
fn default_config(py: Python<'_>) -> PyResult<Bound<'_, PyAny>> {
    to_py(py, &Config::default())
}

/// `config` (the default when None) with every sensor field set to a sensor profile: `ideal`,
/// `skin-arm`, one of its effects alone, or `PROFILE*K` (as `--sensing` on the command line).
#[pyfunction]
#[pyo3(signature = (profile, config = None))]
fn sensing_config<'py>(
    py: Python<'py>,
    profile: &str,
    config: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    let sensing: pullsense::config::Sensing = profile
        .parse()
        .map_err(|e: String| bad(format!("sensing: {e}")))?;
    let mut cfg = config_of(config)?;
    sensing.apply(&mut cfg.rig);
    to_py(py, &cfg)
}

/// The pullsense version and the git commit it was built from.
#[pyfunction]
fn version() -> (String, String) {
    (
        pullsense::build_info::VERSION.to_string(),
        pullsense::build_info::GIT_COMMIT.to_string(),
    )
}

#[pymodule]
fn _pullsense(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("PullsenseError", m.py().get_type::<PullsenseError>())?;
    m.add_class::<PyWorld>()?;
    m.add_class::<probe::PyProbe>()?;
    m.add_class::<env::EnvCore>()?;
    m.add_class::<env::Driver>()?;
    m.add_class::<env::PyReply>()?;
    for f in [
        wrap_pyfunction!(worlds, m)?,
        wrap_pyfunction!(register, m)?,
        wrap_pyfunction!(strategies, m)?,
        wrap_pyfunction!(run, m)?,
        wrap_pyfunction!(batch, m)?,
        wrap_pyfunction!(read_results_table, m)?,
        wrap_pyfunction!(oracle, m)?,
        wrap_pyfunction!(default_config, m)?,
        wrap_pyfunction!(sensing_config, m)?,
        wrap_pyfunction!(succeeded, m)?,
        wrap_pyfunction!(version, m)?,
        wrap_pyfunction!(env::time_actions, m)?,
    ] {
        m.add_function(f)?;
    }
    Ok(())
}
