//! Flying the points, in parallel, in point order.

use std::sync::atomic::{AtomicBool, Ordering};

use rayon::prelude::*;

use crate::sim::World;

use super::*;

/// The results of one grid point.
#[derive(Clone, Debug)]
pub struct PointResult {
    /// Point index.
    pub index: usize,
    /// Axis values.
    pub values: Vec<f64>,
    /// Metrics per law, in the scenario's order (with the formation's).
    pub laws: Vec<LawReport>,
    /// Feasibility warning codes.
    pub warnings: Vec<String>,
}

/// Which points this process runs: `index % count == shard`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    /// This shard, `0..count`.
    pub index: usize,
    /// How many shards.
    pub count: usize,
}

impl Shard {
    /// All points.
    pub const ALL: Self = Self { index: 0, count: 1 };

    /// Parses `i/n`.
    pub fn parse(s: &str) -> Result<Self, String> {
        let (i, n) = s
            .split_once('/')
            .ok_or_else(|| format!("`{s}`: expected i/n, e.g. 0/4"))?;
        let (i, n): (usize, usize) = (
            i.trim()
                .parse()
                .map_err(|_| format!("`{s}`: i is not a number"))?,
            n.trim()
                .parse()
                .map_err(|_| format!("`{s}`: n is not a number"))?,
        );
        if n == 0 || i >= n {
            return Err(format!("`{s}`: need 0 ≤ i < n"));
        }
        Ok(Self { index: i, count: n })
    }
}

/// Flies the points of `shard` on rayon's pool; results in point order.
pub fn run_sweep(sweep: &Sweep, shard: Shard) -> Result<Vec<PointResult>, SweepError> {
    let never = AtomicBool::new(false);
    run_sweep_until(sweep, shard, &never).map(Option::unwrap_or_default)
}

/// [`run_sweep`] that stops when `interrupt` is set (no point starts after
/// it; those in flight finish): `None` then.
pub fn run_sweep_until(
    sweep: &Sweep,
    shard: Shard,
    interrupt: &AtomicBool,
) -> Result<Option<Vec<PointResult>>, SweepError> {
    let indices: Vec<usize> = (0..sweep.len())
        .filter(|i| i % shard.count == shard.index)
        .collect();
    let results: Vec<Option<PointResult>> = indices
        .par_iter()
        .map(|&i| {
            if interrupt.load(Ordering::Relaxed) {
                return Ok(None);
            }
            let s = sweep.scenario(i)?;
            let mut w = World::new(&s);
            w.run_to_end();
            Ok(Some(PointResult {
                index: i,
                values: sweep.point(i),
                laws: crate::report::law_reports(&w),
                warnings: crate::sim::feasibility_warnings(&s)
                    .iter()
                    .map(|w| {
                        serde_json::to_value(w.code)
                            .ok()
                            .and_then(|v| v.as_str().map(str::to_owned))
                            .unwrap_or_default()
                    })
                    .collect(),
            }))
        })
        .collect::<Result<_, SweepError>>()?;
    Ok(results.into_iter().collect())
}
