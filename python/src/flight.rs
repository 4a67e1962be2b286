//! Flights: a run's report (the JSON of `circumnav run --json`) and its
//! series, laws written in Python, batch flights, basins and singular
//! points.

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};

use circumnav::choice::Choice as _;
use circumnav::field::singular::{self, SearchGrid};
use circumnav::field::{
    BuiltinLaw, FieldConfig, GuidanceLaw, LawKind, LawSample, Part, TargetState,
};
use circumnav::report::RunReport;
use circumnav::sim::basin::{self, BasinGrid};
use circumnav::sim::batch::{BatchSetup, FlyOptions, Precision, Start, Verdict};
use circumnav::sim::{Flight, Scenario as Core, TargetTrack, World};
use glam::DVec2;
use numpy::ndarray::{Array1, Array2, Array3};
use numpy::{IntoPyArray as _, PyReadonlyArray1};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyString};

use crate::scenario::resolve;
use crate::{interruptible, scenario_error, value_error};

/// What a law written in Python shares with the loop that flies it.
struct PyLawState {
    /// The callable: `(position, target_position, target_velocity, t) → velocity`.
    callable: Py<PyAny>,
    /// Its name in the report.
    name: String,
    /// `t_k` of the step being flown (f64 bits), set before each step.
    time: AtomicU64,
    /// The first error it raised (or a bad value it returned); the run
    /// stops at the end of that step and raises it.
    error: Mutex<Option<PyErr>>,
}

/// A law written in Python, as a [`GuidanceLaw`] of the world.
struct PyLaw(Arc<PyLawState>);

impl PyLawState {
    /// Calls the law at `p`; `None` (and the error kept) when it fails.
    fn call(&self, target: &TargetState, p: DVec2) -> Option<DVec2> {
        Python::attach(|py| {
            let t = f64::from_bits(self.time.load(Ordering::Relaxed));
            let args = (
                (p.x, p.y),
                (target.position.x, target.position.y),
                (target.velocity.x, target.velocity.y),
                t,
            );
            let result = self.callable.call1(py, args).and_then(|r| {
                let r = r.bind(py);
                match r.extract::<(f64, f64)>() {
                    Ok(v) => Ok(v),
                    Err(_) => match r.extract::<Vec<f64>>() {
                        Ok(v) if v.len() == 2 => Ok((v[0], v[1])),
                        _ => Err(PyTypeError::new_err(format!(
                            "law `{}` returned {} at t = {t}: expected a pair of numbers (vx, vy)",
                            self.name,
                            r.repr().map_or_else(|_| "?".into(), |s| s.to_string())
                        ))),
                    },
                }
            });
            match result {
                Ok((vx, vy)) if vx.is_finite() && vy.is_finite() => Some(DVec2::new(vx, vy)),
                Ok((vx, vy)) => {
                    self.keep(PyValueError::new_err(format!(
                        "law `{}` returned ({vx}, {vy}) at t = {t}, position ({}, {}): \
                         the vector must be finite (zero holds the heading)",
                        self.name, p.x, p.y
                    )));
                    None
                }
                Err(e) => {
                    self.keep(e);
                    None
                }
            }
        })
    }

    fn keep(&self, e: PyErr) {
        let mut slot = self.error.lock().unwrap_or_else(|p| p.into_inner());
        slot.get_or_insert(e);
    }

    fn take_error(&self) -> Option<PyErr> {
        self.error.lock().unwrap_or_else(|p| p.into_inner()).take()
    }
}

impl GuidanceLaw for PyLaw {
    fn name(&self) -> &str {
        &self.0.name
    }

    fn law_vector(&self, _config: &FieldConfig, target: &TargetState, p: DVec2) -> LawSample {
        let failed = self.0.error.lock().map_or(true, |e| e.is_some());
        let vector = if failed { None } else { self.0.call(target, p) };
        LawSample {
            vector: vector.unwrap_or(DVec2::ZERO),
            exact_fallback: false,
        }
    }
}

/// A law given to `run`: a built-in one's name, or a Python callable.
enum LawArg {
    Builtin(LawKind),
    Python(Arc<PyLawState>),
}

fn law_arg(item: &Bound<'_, PyAny>) -> PyResult<LawArg> {
    if let Ok(name) = item.cast::<PyString>() {
        let law = LawKind::parse_named("law", &name.to_cow()?).map_err(value_error)?;
        return Ok(LawArg::Builtin(law));
    }
    if !item.is_callable() {
        return Err(PyTypeError::new_err(format!(
            "a law is a built-in law's name ({}) or a callable \
             (position, target_position, target_velocity, t) -> (vx, vy); got {}",
            LawKind::names(),
            item.repr()?
        )));
    }
    let name = match item.getattr_opt("name")? {
        Some(n) if n.is_instance_of::<PyString>() => n.extract::<String>()?,
        _ => item
            .getattr_opt("__name__")?
            .and_then(|n| n.extract::<String>().ok())
            .unwrap_or_else(|| "python-law".to_owned()),
    };
    Ok(LawArg::Python(Arc::new(PyLawState {
        callable: item.clone().unbind(),
        name,
        time: AtomicU64::new(0),
        error: Mutex::new(None),
    })))
}

/// The series' columns of `flights` (a law's vehicles), each column every
/// vehicle's samples one vehicle after another.
fn series_columns(flights: &[Flight]) -> Vec<(&'static str, Vec<f64>)> {
    type Col = (&'static str, fn(&circumnav::sim::Sample) -> f64);
    let columns: [Col; 10] = [
        ("t", |s| s.t),
        ("x", |s| s.position.x),
        ("y", |s| s.position.y),
        ("heading", |s| s.heading),
        ("turn_rate", |s| s.turn_rate),
        ("commanded_heading", |s| {
            s.commanded_heading.unwrap_or(f64::NAN)
        }),
        ("error", |s| s.radial_error),
        ("target_x", |s| s.target.x),
        ("target_y", |s| s.target.y),
        ("saturated", |s| f64::from(u8::from(s.saturated))),
    ];
    let mut out: Vec<(&'static str, Vec<f64>)> = columns
        .iter()
        .map(|(name, get)| {
            let v = flights
                .iter()
                .flat_map(|f| f.series().iter().map(get))
                .collect();
            (*name, v)
        })
        .collect();
    if flights
        .iter()
        .any(|f| f.series().iter().any(|s| s.blend_weight.is_some()))
    {
        let v = flights
            .iter()
            .flat_map(|f| {
                f.series()
                    .iter()
                    .map(|s| s.blend_weight.unwrap_or(f64::NAN))
            })
            .collect();
        out.push(("blend_weight", v));
    }
    out
}

/// Each law's series as a dict of arrays: `(steps,)` for one vehicle,
/// `(vehicles, steps)` in a formation.
fn series_dict<'py>(py: Python<'py>, world: &World, law: usize) -> PyResult<Bound<'py, PyDict>> {
    let flights = world.law_flights(law);
    let vehicles = flights.len();
    let steps = flights.first().map_or(0, |f| f.series().len());
    let d = PyDict::new(py);
    for (name, v) in series_columns(flights) {
        if name == "saturated" {
            let b: Vec<bool> = v.iter().map(|&x| x != 0.0).collect();
            if vehicles == 1 {
                d.set_item(name, Array1::from(b).into_pyarray(py))?;
            } else {
                let a = Array2::from_shape_vec((vehicles, steps), b).map_err(value_error)?;
                d.set_item(name, a.into_pyarray(py))?;
            }
        } else if vehicles == 1 {
            d.set_item(name, Array1::from(v).into_pyarray(py))?;
        } else {
            let a = Array2::from_shape_vec((vehicles, steps), v).map_err(value_error)?;
            d.set_item(name, a.into_pyarray(py))?;
        }
    }
    Ok(d)
}

/// Flies `scenario` and returns its report: the dict of ``circumnav run
/// --json`` (``scenario``, ``warnings``, ``laws``, ``provenance``), each
/// law's metrics by the JSON's keys (``None`` for null), a formation's
/// under ``formation``. With ``series=True`` each law also carries
/// ``series``: arrays ``t, x, y, heading, turn_rate, commanded_heading,
/// error, target_x, target_y, saturated`` (and ``blend_weight`` for
/// gvf-blend), of shape ``(steps,)``, or ``(vehicles, steps)`` in a
/// formation.
///
/// ``laws`` overrides the scenario's: built-in names and Python callables
/// ``f(position, target_position, target_velocity, t) -> (vx, vy)`` (each
/// a pair of floats; the callable's ``name`` or ``__name__`` names it). A
/// Python law flies beside the others through the same world and metrics;
/// an exception inside it stops the run and is raised. ``threads``: as
/// ``circumnav run --threads`` (the numbers do not depend on it).
#[pyfunction]
#[pyo3(signature = (scenario, laws = None, series = false, threads = None))]
fn run<'py>(
    py: Python<'py>,
    scenario: &Bound<'py, PyAny>,
    laws: Option<Vec<Bound<'py, PyAny>>>,
    series: bool,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyAny>> {
    let mut s = resolve(scenario)?;
    let args = match &laws {
        Some(items) => items.iter().map(law_arg).collect::<PyResult<Vec<_>>>()?,
        None => s.inner.laws.iter().map(|&k| LawArg::Builtin(k)).collect(),
    };
    if args.is_empty() {
        return Err(scenario_error("laws: must name at least one law"));
    }
    let builtins: Vec<LawKind> = args
        .iter()
        .filter_map(|a| match a {
            LawArg::Builtin(k) => Some(*k),
            LawArg::Python(_) => None,
        })
        .collect();
    for (i, k) in builtins.iter().enumerate() {
        if builtins[..i].contains(k) {
            return Err(scenario_error(format!("laws: {} is named twice", k.name())));
        }
    }
    if !builtins.is_empty() {
        s.inner.laws.clone_from(&builtins);
        s.inner
            .validate(&format!("{} (laws)", s.source))
            .map_err(scenario_error)?;
    }
    if threads == Some(0) {
        return Err(value_error("threads = 0: need at least one"));
    }
    let python: Vec<Arc<PyLawState>> = args
        .iter()
        .filter_map(|a| match a {
            LawArg::Python(p) => Some(Arc::clone(p)),
            LawArg::Builtin(_) => None,
        })
        .collect();
    let boxes: Vec<Box<dyn GuidanceLaw>> = args
        .into_iter()
        .map(|a| match a {
            LawArg::Builtin(k) => Box::new(BuiltinLaw(k)) as Box<dyn GuidanceLaw>,
            LawArg::Python(p) => Box::new(PyLaw(p)),
        })
        .collect();
    let core: &Core = &s.inner;
    let mut world = World::with_laws(core, boxes);
    if series {
        world.record_series();
    }
    if python.is_empty() {
        let lanes = world.flights().len() / world.vehicles_per_law().max(1);
        let cores = std::thread::available_parallelism().map_or(1, usize::from);
        let threads = threads.unwrap_or(cores).clamp(1, lanes.max(1));
        world = interruptible(py, move |stop| {
            world.run_parallel(threads, stop, &mut |_, _| {});
            world
        })?;
    } else {
        // A Python law is called on this thread, with the GIL held, one
        // step after another (as `World::step` flies; the numbers are the
        // threads' numbers).
        let dt = core.dt_s;
        while !world.is_finished() {
            let t = world.step_index() as f64 * dt;
            for p in &python {
                p.time.store(t.to_bits(), Ordering::Relaxed);
            }
            world.step();
            if let Some(e) = python.iter().find_map(|p| p.take_error()) {
                return Err(e);
            }
            if world.step_index().is_multiple_of(256) {
                py.check_signals()?;
            }
        }
    }
    let json = RunReport::new(&world).to_json();
    let report = py.import("json")?.call_method1("loads", (json,))?;
    if series {
        let laws = report.get_item("laws")?;
        let laws = laws.cast::<PyList>()?;
        for (i, entry) in laws.iter().enumerate() {
            entry.set_item("series", series_dict(py, &world, i)?)?;
        }
    }
    Ok(report)
}

fn precision(name: &str) -> PyResult<Precision> {
    Precision::parse_named("precision", name).map_err(value_error)
}

fn verdict_code(v: Verdict) -> u8 {
    Verdict::ALL.iter().position(|&x| x == v).unwrap_or(0) as u8
}

fn verdict_names() -> Vec<&'static str> {
    Verdict::ALL.iter().map(|v| v.name()).collect()
}

/// Flies one law from many starts at once (the batch evaluator of
/// ``circumnav basin``): ``x``, ``y`` and ``heading_deg`` are 1-D float64
/// arrays of one length. Returns a dict of arrays of that length:
/// ``verdict`` (uint8 codes into ``verdicts``), ``convergence_time_s`` (NaN
/// where there is none), ``min_obstacle_distance`` (NaN without
/// obstacles), the final ``x``, ``y``, ``heading`` and ``steps`` flown.
/// ``stop_when_final``: a flight may stop once its verdict is final.
#[pyfunction]
#[pyo3(signature = (scenario, law, x, y, heading_deg, precision = "f32", steps = None, stop_when_final = true))]
#[allow(clippy::too_many_arguments)]
fn batch<'py>(
    py: Python<'py>,
    scenario: &Bound<'py, PyAny>,
    law: &str,
    x: PyReadonlyArray1<'py, f64>,
    y: PyReadonlyArray1<'py, f64>,
    heading_deg: PyReadonlyArray1<'py, f64>,
    precision: &str,
    steps: Option<u64>,
    stop_when_final: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let s = resolve(scenario)?;
    let law = LawKind::parse_named("law", law).map_err(value_error)?;
    let options = FlyOptions {
        steps,
        stop_when_final,
        precision: self::precision(precision)?,
    };
    let (x, y, h) = (x.as_array(), y.as_array(), heading_deg.as_array());
    if x.len() != y.len() || x.len() != h.len() {
        return Err(value_error(format!(
            "x, y and heading_deg have lengths {}, {} and {}: they must match",
            x.len(),
            y.len(),
            h.len()
        )));
    }
    let mut starts = Vec::with_capacity(x.len());
    for i in 0..x.len() {
        let (px, py_, hd) = (x[i], y[i], h[i]);
        if !(px.is_finite() && py_.is_finite() && hd.is_finite()) {
            return Err(value_error(format!(
                "start {i}: ({px}, {py_}) heading {hd}°: must be finite"
            )));
        }
        starts.push(Start {
            position: DVec2::new(px, py_),
            heading_rad: hd.to_radians(),
        });
    }
    let setup = BatchSetup::new(&s.inner, law).map_err(value_error)?;
    let outcomes = interruptible(py, |stop| setup.fly(&starts, &options, None, Some(stop)))?
        .map_err(value_error)?;
    let d = PyDict::new(py);
    let col = |f: &dyn Fn(&circumnav::sim::batch::FlightOutcome) -> f64| -> Vec<f64> {
        outcomes.iter().map(f).collect()
    };
    let verdict: Vec<u8> = outcomes.iter().map(|o| verdict_code(o.verdict)).collect();
    d.set_item("verdict", Array1::from(verdict).into_pyarray(py))?;
    d.set_item("verdicts", verdict_names())?;
    let nan = f64::NAN;
    d.set_item(
        "convergence_time_s",
        Array1::from(col(&|o| o.convergence_time_s.unwrap_or(nan))).into_pyarray(py),
    )?;
    d.set_item(
        "min_obstacle_distance",
        Array1::from(col(&|o| o.min_obstacle_distance.unwrap_or(nan))).into_pyarray(py),
    )?;
    d.set_item("x", Array1::from(col(&|o| o.position.x)).into_pyarray(py))?;
    d.set_item("y", Array1::from(col(&|o| o.position.y)).into_pyarray(py))?;
    d.set_item(
        "heading",
        Array1::from(col(&|o| o.heading)).into_pyarray(py),
    )?;
    let steps: Vec<u64> = outcomes.iter().map(|o| o.steps).collect();
    d.set_item("steps", Array1::from(steps).into_pyarray(py))?;
    Ok(d)
}

/// ``[x0, x1, y0, y1]`` from Python, checked.
fn extent(e: Option<[f64; 4]>, s: &Core) -> PyResult<[f64; 4]> {
    let e = e.unwrap_or_else(|| BasinGrid::default_extent(s));
    let [x0, x1, y0, y1] = e;
    if !(e.iter().all(|v| v.is_finite()) && x0 < x1 && y0 < y1) {
        return Err(value_error(format!(
            "extent = [{x0}, {x1}, {y0}, {y1}]: need finite x0 < x1 and y0 < y1"
        )));
    }
    Ok(e)
}

/// The basin of convergence of one law (maths §11.2), as ``circumnav
/// basin`` flies it: ``grid`` × ``grid`` cells of ``extent`` (default: the
/// basin's square around the path), ``headings`` starts per cell. Returns
/// a dict: ``x`` (grid,) and ``y`` (grid,) cell centres, ``heading_deg``
/// (headings,), ``verdict`` (uint8 codes into ``verdicts``) and
/// ``convergence_time_s`` (NaN where none) of shape ``(grid, grid,
/// headings)`` indexed ``[iy, ix, j]``, and ``converged_fraction``.
#[pyfunction]
#[pyo3(name = "basin", signature = (scenario, law, grid = 32, headings = 8, extent = None, precision = "f32"))]
fn basin_map<'py>(
    py: Python<'py>,
    scenario: &Bound<'py, PyAny>,
    law: &str,
    grid: u32,
    headings: u32,
    extent: Option<[f64; 4]>,
    precision: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let s = resolve(scenario)?;
    let law = LawKind::parse_named("law", law).map_err(value_error)?;
    let precision = self::precision(precision)?;
    let e = self::extent(extent, &s.inner)?;
    let g = BasinGrid::new(e, grid, headings).map_err(value_error)?;
    g.check_size(1, s.inner.steps(), false)
        .map_err(value_error)?;
    let core = &s.inner;
    let basins = interruptible(py, |stop| {
        basin::compute(core, &[law], &g, precision, None, Some(stop))
    })?
    .map_err(value_error)?;
    let b = basins
        .first()
        .ok_or_else(|| value_error("no basin was flown"))?;
    let (n, h) = (grid as usize, headings as usize);
    let mut verdict = Array3::<u8>::zeros((n, n, h));
    let mut time = Array3::<f64>::from_elem((n, n, h), f64::NAN);
    for iy in 0..grid {
        for ix in 0..grid {
            for (j, o) in b.cell(ix, iy).iter().enumerate() {
                let at = (iy as usize, ix as usize, j);
                verdict[at] = verdict_code(o.verdict);
                time[at] = o.convergence_time_s.unwrap_or(f64::NAN);
            }
        }
    }
    let d = PyDict::new(py);
    let xs: Vec<f64> = (0..grid).map(|ix| g.cell_center(ix, 0).x).collect();
    let ys: Vec<f64> = (0..grid).map(|iy| g.cell_center(0, iy).y).collect();
    let hs: Vec<f64> = (0..headings).map(|j| g.heading(j).to_degrees()).collect();
    d.set_item("law", law.name())?;
    d.set_item("x", Array1::from(xs).into_pyarray(py))?;
    d.set_item("y", Array1::from(ys).into_pyarray(py))?;
    d.set_item("heading_deg", Array1::from(hs).into_pyarray(py))?;
    d.set_item("verdict", verdict.into_pyarray(py))?;
    d.set_item("verdicts", verdict_names())?;
    d.set_item("convergence_time_s", time.into_pyarray(py))?;
    d.set_item("converged_fraction", b.converged_fraction())?;
    Ok(d)
}

/// The singular points of one law's ``part`` (``law`` or ``total``) at
/// time ``t`` in ``extent`` (default: the basin's square), searched on
/// ``cells`` × ``cells`` cells (maths §11.3), as ``circumnav singular``:
/// a list of dicts ``x, y, kind, index, eigenvalues`` (each eigenvalue
/// ``(re, im)``; ``None`` for a discontinuity).
#[pyfunction]
#[pyo3(signature = (scenario, law, part = "total", t = 0.0, cells = 64, extent = None))]
fn singular_points<'py>(
    py: Python<'py>,
    scenario: &Bound<'py, PyAny>,
    law: &str,
    part: &str,
    t: f64,
    cells: u32,
    extent: Option<[f64; 4]>,
) -> PyResult<Vec<Bound<'py, PyDict>>> {
    let s = resolve(scenario)?;
    let law = LawKind::parse_named("law", law).map_err(value_error)?;
    let part = Part::parse_named("part", part).map_err(value_error)?;
    if !matches!(part, Part::Law | Part::Total) {
        return Err(value_error(format!(
            "part `{}`: singular points are searched in `law` or `total`",
            part.name()
        )));
    }
    if !(1..=4096).contains(&cells) {
        return Err(value_error(format!("cells = {cells}: expected 1 to 4096")));
    }
    if !t.is_finite() {
        return Err(value_error(format!("t = {t}: must be finite")));
    }
    let e = self::extent(extent, &s.inner)?;
    let config = s.field_config();
    let target = TargetTrack::new(&s.inner.target).state_at(t);
    let grid = SearchGrid { extent: e, cells };
    let points = py.detach(|| singular::find_in(config, law.law(), part, &target, &grid));
    points
        .iter()
        .map(|p| {
            let d = PyDict::new(py);
            d.set_item("x", p.position.x)?;
            d.set_item("y", p.position.y)?;
            d.set_item("kind", p.kind.name())?;
            d.set_item("index", p.index)?;
            d.set_item(
                "eigenvalues",
                p.eigenvalues.map(|[a, b]| ((a[0], a[1]), (b[0], b[1]))),
            )?;
            Ok(d)
        })
        .collect()
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(run, m)?)?;
    m.add_function(wrap_pyfunction!(batch, m)?)?;
    m.add_function(wrap_pyfunction!(basin_map, m)?)?;
    m.add_function(wrap_pyfunction!(singular_points, m)?)?;
    Ok(())
}
