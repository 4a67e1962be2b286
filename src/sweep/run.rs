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

/// Flies the `[basin]` of a point's scenario `s` for each law it maps and
/// puts its metrics in that law's report; `false`: interrupted.
fn fly_basins(
    sweep: &Sweep,
    b: &SweepBasin,
    s: &crate::sim::Scenario,
    laws: &mut [LawReport],
    interrupt: &AtomicBool,
) -> Result<bool, SweepError> {
    use crate::sim::basin::{self, BasinGrid};
    let failed = |e: basin::BasinError| SweepError::Invalid {
        file: sweep.source.clone(),
        field: "basin".to_owned(),
        message: e.to_string(),
    };
    let grid = BasinGrid::new(BasinGrid::default_extent(s), b.grid, b.headings).map_err(failed)?;
    for (li, law) in s.laws.iter().enumerate() {
        if b.law.is_some_and(|l| l != *law) {
            continue;
        }
        let precision = crate::sim::batch::Precision::F32;
        match basin::compute(s, &[*law], &grid, precision, None, Some(interrupt)) {
            Ok(mapped) => laws[li].basin = mapped.first().map(basin::Basin::metrics),
            Err(_) if interrupt.load(Ordering::Relaxed) => return Ok(false),
            Err(e) => return Err(failed(e)),
        }
    }
    Ok(true)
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
            let mut laws = crate::report::law_reports(&w);
            if let Some(b) = &sweep.basin
                && !fly_basins(sweep, b, &s, &mut laws, interrupt)?
            {
                return Ok(None);
            }
            Ok(Some(PointResult {
                index: i,
                values: sweep.point(i),
                laws,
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
