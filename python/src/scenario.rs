//! `Scenario`: a scenario file or preset, its parameters by the sweeps'
//! key paths, and TOML back.

use std::sync::{Arc, OnceLock};

use circumnav::choice::Choice as _;
use circumnav::field::FieldConfig;
use circumnav::field::LawKind;
use circumnav::presets;
use circumnav::sim::Scenario as Core;
use circumnav::sim::params::{self, Param};
use pyo3::exceptions::PyKeyError;
use pyo3::prelude::*;
use pyo3::types::PyString;

use crate::{scenario_error, value_error};

/// A scenario: the vehicle, the target's path, the path to fly, the laws
/// and their gains, obstacles, wind, estimation and formation, exactly as a
/// scenario file (TOML) holds them.
///
/// Parameters are read and set by the sweeps' key paths, in the file's
/// units (degrees where the file has degrees)::
///
///     s = Scenario.preset("seed-pulse")
///     s["guidance.g"] = 2.0            # a number
///     s["guidance.orbit"] = "cw"       # a named choice
///     s["obstacles[0].radius"]         # a list's element
///
/// A value the file would refuse raises :class:`ScenarioError` (a
/// ``ValueError``) with the command line's message, and leaves the
/// scenario as it was.
#[pyclass(module = "circumnav._core", name = "Scenario", from_py_object)]
#[derive(Clone)]
pub struct Scenario {
    pub(crate) inner: Core,
    /// Where it came from (`preset:seed-pulse`, a file's path): errors name it.
    pub(crate) source: String,
    /// The field's constants and the path's geometry, built on first use
    /// (milliseconds for a path other than a circle) and shared by copies
    /// until a parameter changes.
    config: Arc<OnceLock<FieldConfig>>,
}

impl Scenario {
    fn new(inner: Core, source: String) -> Self {
        Self {
            inner,
            source,
            config: Arc::default(),
        }
    }

    /// [`Core::field_config`], built once.
    pub(crate) fn field_config(&self) -> &FieldConfig {
        self.config.get_or_init(|| self.inner.field_config())
    }

    /// Sets `path` to `value` on a copy, validates it, then keeps it.
    fn set(&mut self, path: &str, value: &Bound<'_, PyAny>) -> PyResult<()> {
        let mut s = self.inner.clone();
        if path == "laws" {
            let names: Vec<String> = value.extract().map_err(|_| {
                value_error(format!(
                    "`laws`: expected a list of law names ({})",
                    LawKind::names()
                ))
            })?;
            set_laws(&mut s, &names)?;
        } else if let Ok(name) = value.cast::<PyString>() {
            params::set_choice(&mut s, path, &name.to_cow()?).map_err(scenario_error)?;
        } else {
            let v: f64 = value.extract().map_err(|_| {
                value_error(format!(
                    "`{path}`: expected a number (or a choice's name), got {}",
                    value.repr().map_or_else(|_| "?".into(), |r| r.to_string())
                ))
            })?;
            let param = Param::parse(path).map_err(scenario_error)?;
            param.set(&mut s, v).map_err(scenario_error)?;
        }
        s.validate(&self.source).map_err(scenario_error)?;
        self.inner = s;
        self.config = Arc::default();
        Ok(())
    }
}

/// Sets the laws by name (checked, no repeats).
fn set_laws(s: &mut Core, names: &[String]) -> PyResult<()> {
    if names.is_empty() {
        return Err(scenario_error("`laws`: must name at least one law"));
    }
    let mut laws = Vec::with_capacity(names.len());
    for n in names {
        let law = LawKind::parse_named("law", n).map_err(value_error)?;
        if laws.contains(&law) {
            return Err(scenario_error(format!("`laws`: {n} is named twice")));
        }
        laws.push(law);
    }
    s.laws = laws;
    Ok(())
}

#[pymethods]
impl Scenario {
    /// A built-in preset by name (see :func:`presets`).
    #[staticmethod]
    fn preset(name: &str) -> PyResult<Self> {
        match presets::preset(name) {
            Some(Ok(inner)) => Ok(Self::new(inner, format!("preset:{name}"))),
            Some(Err(e)) => Err(scenario_error(e)),
            None => Err(scenario_error(format!(
                "`{name}`: not a preset (presets: {})",
                presets::preset_names()
            ))),
        }
    }

    /// A scenario file (TOML), or a preset's name, as ``circumnav run``
    /// takes it (a file that exists wins over a preset of the same name).
    #[staticmethod]
    fn load(path: std::path::PathBuf) -> PyResult<Self> {
        let arg = path.to_string_lossy().into_owned();
        let loaded = presets::load_scenario(&arg).map_err(scenario_error)?;
        Ok(Self::new(loaded.scenario, loaded.source))
    }

    /// A scenario from TOML text; ``source`` names it in error messages.
    #[staticmethod]
    #[pyo3(signature = (text, source = "<string>"))]
    fn from_toml(text: &str, source: &str) -> PyResult<Self> {
        let inner = Core::from_toml_str(text, source, "python").map_err(scenario_error)?;
        Ok(Self::new(inner, source.to_owned()))
    }

    /// The scenario as TOML (what ``Scenario.from_toml`` reads back).
    fn to_toml(&self) -> String {
        self.inner.to_toml_string()
    }

    /// Writes the scenario as TOML to ``path`` (whole or not at all).
    fn save(&self, path: std::path::PathBuf) -> PyResult<()> {
        use std::io::Write as _;
        let io = |e: std::io::Error| {
            pyo3::exceptions::PyOSError::new_err(format!("{}: {e}", path.display()))
        };
        let mut f = circumnav::output::AtomicFile::create(&path).map_err(io)?;
        f.write_all(self.inner.to_toml_string().as_bytes())
            .map_err(io)?;
        f.commit().map_err(io)
    }

    /// The value at a key path: a float, or a choice's name (a string);
    /// ``"laws"`` gives the list of law names.
    fn __getitem__<'py>(&self, py: Python<'py>, path: &str) -> PyResult<Bound<'py, PyAny>> {
        if path == "laws" {
            return self.laws().into_pyobject(py).map(|l| l.into_any());
        }
        let number = Param::parse(path).and_then(|p| p.get(&self.inner));
        match number {
            Ok(v) => Ok(v.into_pyobject(py)?.into_any()),
            Err(number_error) => match params::choice(&self.inner, path) {
                Ok((name, _)) => Ok(PyString::new(py, name).into_any()),
                Err(_) => Err(PyKeyError::new_err(number_error)),
            },
        }
    }

    /// Sets the value at a key path (a number, or a choice's name), checked
    /// as the file is: :class:`ScenarioError` on a value the file would
    /// refuse, and the scenario unchanged.
    fn __setitem__(&mut self, path: &str, value: &Bound<'_, PyAny>) -> PyResult<()> {
        self.set(path, value)
    }

    /// The named choice at ``path`` and every name it can take.
    fn choices(&self, path: &str) -> PyResult<(String, Vec<String>)> {
        let (now, all) = params::choice(&self.inner, path).map_err(scenario_error)?;
        Ok((now.to_owned(), all.into_iter().map(str::to_owned).collect()))
    }

    /// Every numeric parameter's key path (a list's elements as ``[i]``),
    /// as sweeps take them.
    #[staticmethod]
    fn parameters() -> Vec<String> {
        params::all_params()
    }

    /// Every named choice's key path (a list's elements as ``[i]``).
    #[staticmethod]
    fn choice_parameters() -> Vec<String> {
        params::choice_paths()
    }

    /// The scenario's name.
    #[getter]
    fn name(&self) -> String {
        self.inner.name.clone()
    }

    /// Where it came from: a file's path, ``preset:NAME`` or the
    /// ``source`` given to :meth:`from_toml`.
    #[getter]
    fn source(&self) -> String {
        self.source.clone()
    }

    /// The laws it flies, by name.
    #[getter]
    fn laws(&self) -> Vec<String> {
        self.inner
            .laws
            .iter()
            .map(|l| l.name().to_owned())
            .collect()
    }

    #[setter]
    fn set_laws(&mut self, names: Vec<String>) -> PyResult<()> {
        let mut s = self.inner.clone();
        set_laws(&mut s, &names)?;
        s.validate(&self.source).map_err(scenario_error)?;
        self.inner = s;
        self.config = Arc::default();
        Ok(())
    }

    /// Steps of ``dt_s`` in its duration.
    #[getter]
    fn steps(&self) -> u64 {
        self.inner.steps()
    }

    /// A copy (setting a parameter of it leaves this one as it is).
    fn copy(&self) -> Self {
        self.clone()
    }

    fn __copy__(&self) -> Self {
        self.clone()
    }

    fn __deepcopy__(&self, _memo: &Bound<'_, PyAny>) -> Self {
        self.clone()
    }

    fn __eq__(&self, other: &Self) -> bool {
        self.inner.to_toml_string() == other.inner.to_toml_string()
    }

    fn __repr__(&self) -> String {
        format!(
            "Scenario({:?} from {:?}: {} on a {} path, {} s)",
            self.inner.name,
            self.source,
            self.laws().join(", "),
            self.inner.path.kind().name(),
            self.inner.duration_s
        )
    }

    /// Pickling (for Dask and multiprocessing): the TOML and the source.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (String, String))> {
        let this = slf.borrow();
        let from_toml = slf.get_type().getattr("from_toml")?;
        Ok((
            from_toml,
            (this.inner.to_toml_string(), this.source.clone()),
        ))
    }
}

/// Every preset: ``(name, description)``.
#[pyfunction]
#[pyo3(name = "presets")]
fn preset_list() -> Vec<(String, String)> {
    presets::describe_presets()
}

/// The scenario that `arg` names: a `Scenario`, a file's path or a preset's
/// name.
pub(crate) fn resolve(arg: &Bound<'_, PyAny>) -> PyResult<Scenario> {
    if let Ok(s) = arg.cast::<Scenario>() {
        return Ok(s.borrow().clone());
    }
    let path: std::path::PathBuf = arg.extract().map_err(|_| {
        pyo3::exceptions::PyTypeError::new_err(
            "expected a Scenario, a scenario file's path or a preset's name",
        )
    })?;
    Scenario::load(path)
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Scenario>()?;
    m.add_function(wrap_pyfunction!(preset_list, m)?)?;
    Ok(())
}
