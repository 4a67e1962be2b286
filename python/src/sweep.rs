//! Sweeps: a sweep file's points (or one shard of them) to the CSV that
//! `circumnav sweep --shard i/n --csv` writes, and shards merged as
//! `circumnav merge` merges them, so a sweep can be split across the
//! workers of any engine (Dask, a cluster's job array).

use std::path::PathBuf;

use circumnav::sweep::{self, Shard};
use pyo3::prelude::*;

use crate::{interruptible, scenario_error, value_error};

/// The shard `(i, n)`, checked as `--shard i/n`.
fn shard(s: Option<(usize, usize)>) -> PyResult<Shard> {
    match s {
        None => Ok(Shard::ALL),
        Some((i, n)) => {
            Shard::parse(&format!("{i}/{n}")).map_err(|e| value_error(format!("shard {e}")))
        }
    }
}

/// Flies a sweep file (or a sweep preset's name) and returns its CSV text,
/// byte for byte what ``circumnav sweep SWEEP --csv FILE`` writes; with
/// ``shard=(i, n)`` only the points ``p`` with ``p % n == i``, as
/// ``--shard i/n``. ``threads``: rayon's threads (default: one per core;
/// the numbers do not depend on it).
#[pyfunction]
#[pyo3(signature = (sweep, shard = None, threads = None))]
fn sweep_csv(
    py: Python<'_>,
    sweep: PathBuf,
    shard: Option<(usize, usize)>,
    threads: Option<usize>,
) -> PyResult<String> {
    let arg = sweep.to_string_lossy().into_owned();
    let s = sweep::load_sweep(&arg).map_err(scenario_error)?;
    let shard = self::shard(shard)?;
    if threads == Some(0) {
        return Err(value_error("threads = 0: need at least one"));
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads.unwrap_or(0))
        .build()
        .map_err(value_error)?;
    let results = interruptible(py, |stop| {
        pool.install(|| sweep::run_sweep_until(&s, shard, stop))
    })?
    .map_err(scenario_error)?;
    let results = results.ok_or_else(|| value_error("the sweep was interrupted"))?;
    Ok(sweep::to_csv(&s, &results))
}

/// The number of points of a sweep (file or preset), for splitting it.
#[pyfunction]
fn sweep_points(sweep: PathBuf) -> PyResult<usize> {
    let s = sweep::load_sweep(&sweep.to_string_lossy()).map_err(scenario_error)?;
    Ok(s.len())
}

/// Joins shard CSVs (texts, in any order) into the CSV one unsharded run
/// writes, as ``circumnav merge``: :class:`ScenarioError` when they do not
/// belong together or do not cover the sweep.
#[pyfunction]
fn merge_csv(parts: Vec<String>) -> PyResult<String> {
    let inputs: Vec<(PathBuf, String)> = parts
        .into_iter()
        .enumerate()
        .map(|(i, t)| (PathBuf::from(format!("part {i}")), t))
        .collect();
    sweep::merge_csv(&inputs).map_err(scenario_error)
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(sweep_csv, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_points, m)?)?;
    m.add_function(wrap_pyfunction!(merge_csv, m)?)?;
    Ok(())
}
