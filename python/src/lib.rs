//! `circumnav._core`: circumnav's core for Python (pyo3 and rust-numpy).
//!
//! Each function here is a thin layer over the library the command line
//! uses, so a number from Python is the command line's number: a scenario
//! is [`circumnav::sim::Scenario`], a field is [`circumnav::field::bulk`]'s
//! evaluator, a flight is [`circumnav::sim::World`] and its report
//! [`circumnav::report::RunReport`]'s JSON. The Python side
//! (`circumnav/__init__.py`) adds broadcasting and the docstrings' examples.
//!
//! Long calls run with the GIL released on a worker thread while the
//! calling thread waits in short slices, checking for Ctrl-C between them
//! ([`interruptible`]): a `KeyboardInterrupt` stops the work within a
//! chunk of steps and nothing is returned.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Condvar, Mutex};
use std::time::Duration;

use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;

mod field;
mod flight;
mod scenario;
mod sweep;

pyo3::create_exception!(
    circumnav,
    ScenarioError,
    PyValueError,
    "A scenario, sweep or parameter that cannot be used: the command line's message (file, key, value, rule)."
);

/// A `ValueError` with `message`.
fn value_error(message: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(message.to_string())
}

/// A [`ScenarioError`] with `message`.
fn scenario_error(message: impl std::fmt::Display) -> PyErr {
    ScenarioError::new_err(message.to_string())
}

/// How often the waiting thread looks for Ctrl-C.
const SIGNAL_SLICE: Duration = Duration::from_millis(20);

/// Runs `work` on a worker thread with the GIL released; between slices of
/// [`SIGNAL_SLICE`] the calling thread takes the GIL to run Python's signal
/// handlers. On Ctrl-C (or any error they raise) `work`'s flag is set, the
/// worker is waited for (the core stops within a chunk) and the error is
/// returned instead of the result.
fn interruptible<R: Send>(
    py: Python<'_>,
    work: impl FnOnce(&AtomicBool) -> R + Send,
) -> PyResult<R> {
    let stop = AtomicBool::new(false);
    // `done` is set by the worker when `work` returns.
    let done = (Mutex::new(false), Condvar::new());
    std::thread::scope(|scope| {
        let (stop, done) = (&stop, &done);
        let worker = scope.spawn(move || {
            let r = work(stop);
            *done.0.lock().unwrap_or_else(|p| p.into_inner()) = true;
            done.1.notify_all();
            r
        });
        let mut interrupted = None;
        loop {
            let finished = py.detach(|| {
                let guard = done.0.lock().unwrap_or_else(|p| p.into_inner());
                let (guard, _) = done
                    .1
                    .wait_timeout_while(guard, SIGNAL_SLICE, |d| !*d)
                    .unwrap_or_else(|p| p.into_inner());
                *guard
            });
            if finished || worker.is_finished() {
                break;
            }
            if let Err(e) = py.check_signals() {
                stop.store(true, Ordering::Relaxed);
                interrupted = Some(e);
                break;
            }
        }
        let result = py.detach(|| worker.join());
        match (interrupted, result) {
            (Some(e), _) => Err(e),
            (None, Ok(r)) => Ok(r),
            (None, Err(_)) => Err(PyRuntimeError::new_err(
                "circumnav's core panicked (a bug: please report it with the scenario)",
            )),
        }
    })
}

/// Every named choice the functions take, by what it names: ``law``,
/// ``part``, ``precision``, ``verdict`` (the codes of ``batch`` and
/// ``basin`` index it) and ``singular_kind``.
#[pyfunction]
fn names() -> std::collections::BTreeMap<&'static str, Vec<&'static str>> {
    use circumnav::choice::Choice;
    fn all<C: Choice>() -> Vec<&'static str> {
        C::ALL.iter().map(|c| c.name()).collect()
    }
    [
        ("law", all::<circumnav::field::LawKind>()),
        ("part", all::<circumnav::field::Part>()),
        ("precision", all::<circumnav::sim::batch::Precision>()),
        ("verdict", all::<circumnav::sim::batch::Verdict>()),
        (
            "singular_kind",
            all::<circumnav::field::singular::SingularKind>(),
        ),
    ]
    .into_iter()
    .collect()
}

/// The module `circumnav._core`.
#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("ScenarioError", m.py().get_type::<ScenarioError>())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_function(wrap_pyfunction!(names, m)?)?;
    scenario::register(m)?;
    field::register(m)?;
    flight::register(m)?;
    sweep::register(m)?;
    Ok(())
}
