//! Basins of convergence (maths §11.2): a grid of starts × headings, each
//! flown as a batch flight ([`super::batch`]), a verdict per start and a
//! summary per grid cell.
//!
//! Starts are the centres of the `N × N` cells of the extent, row by row
//! from the bottom-left (`y` outer, `x` inner), each with the `K` headings
//! `2πj/K`, `j = 0..K` (innermost).

use std::io::Write;
use std::sync::atomic::{AtomicBool, AtomicU64};

use glam::DVec2;

use crate::field::LawKind;
use crate::field::path::ShapeKind;

use super::batch::{BatchError, BatchSetup, FlightOutcome, FlyOptions, Precision, Start, Verdict};
use super::scenario::Scenario;

/// The largest `--grid`.
pub const MAX_GRID: u32 = 1024;
/// The largest `--headings`.
pub const MAX_HEADINGS: u32 = 360;
/// The most vehicle-steps one basin run may ask for.
pub const MAX_VEHICLE_STEPS: f64 = 1e11;
/// The largest CSV a basin run may write, in bytes.
pub const MAX_CSV_BYTES: f64 = 2e9;
/// The bytes a CSV row is estimated at (a row of this crate's CSV is 60 to
/// 90 bytes).
pub const CSV_ROW_BYTES: f64 = 90.0;

/// Why a basin was not computed.
#[derive(Debug, thiserror::Error)]
pub enum BasinError {
    /// Cells a side outside 1 to [`MAX_GRID`].
    #[error("{0} cells a side: must be 1 to {MAX_GRID}")]
    Grid(u32),
    /// Headings per cell outside 1 to [`MAX_HEADINGS`].
    #[error("{0} headings per cell: must be 1 to {MAX_HEADINGS}")]
    Headings(u32),
    /// An extent with `x0 ≥ x1` or `y0 ≥ y1`, or not finite.
    #[error("extent {0:?}: must be finite with x0 < x1 and y0 < y1")]
    Extent([f64; 4]),
    /// The run is too big.
    #[error(
        "{starts} starts × {laws} law(s) × {steps} steps = {estimate:.3e} vehicle-steps: \
         more than the {MAX_VEHICLE_STEPS:e} allowed (fewer cells, headings or steps)"
    )]
    TooManySteps {
        /// Starts per law.
        starts: u64,
        /// Laws.
        laws: usize,
        /// Steps per flight.
        steps: u64,
        /// The product.
        estimate: f64,
    },
    /// The CSV would be too big.
    #[error(
        "the CSV would have {rows} rows, about {estimate:.2e} bytes: more than the {MAX_CSV_BYTES:e} \
         allowed (fewer cells or headings, or no CSV)"
    )]
    CsvTooBig {
        /// Rows (starts × laws).
        rows: u64,
        /// Estimated bytes.
        estimate: f64,
    },
    /// The batch refused or was interrupted.
    #[error(transparent)]
    Batch(#[from] BatchError),
}

/// Which starts a basin flies.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BasinGrid {
    /// `[x0, x1, y0, y1]`.
    pub extent: [f64; 4],
    /// Cells a side, `N`.
    pub grid: u32,
    /// Headings per cell, `K`.
    pub headings: u32,
}

impl BasinGrid {
    /// A grid over `extent` (checked: see [`BasinGrid::check`]).
    pub fn new(extent: [f64; 4], grid: u32, headings: u32) -> Result<Self, BasinError> {
        let g = Self {
            extent,
            grid,
            headings,
        };
        g.check()?;
        Ok(g)
    }

    /// The ranges of maths §11.2 and the command's limits.
    pub fn check(&self) -> Result<(), BasinError> {
        if !(1..=MAX_GRID).contains(&self.grid) {
            return Err(BasinError::Grid(self.grid));
        }
        if !(1..=MAX_HEADINGS).contains(&self.headings) {
            return Err(BasinError::Headings(self.headings));
        }
        let [x0, x1, y0, y1] = self.extent;
        if !self.extent.iter().all(|v| v.is_finite()) || x0 >= x1 || y0 >= y1 {
            return Err(BasinError::Extent(self.extent));
        }
        Ok(())
    }

    /// The default extent (maths §11.2): a square of side 3 × the path's
    /// size (6r for a circle; 20 R_min for a line) centred on the target's
    /// start.
    pub fn default_extent(scenario: &Scenario) -> [f64; 4] {
        let side = match (scenario.path.kind(), scenario.guidance.standoff_radius) {
            (ShapeKind::Circle, Some(r)) => 6.0 * r,
            _ => scenario
                .geometry()
                .size()
                .map_or(20.0 * scenario.vehicle.min_turn_radius(), |s| 3.0 * s),
        };
        let c = scenario.target.start;
        let h = side / 2.0;
        [c.x - h, c.x + h, c.y - h, c.y + h]
    }

    /// Starts per law, `N² K`.
    pub fn starts_len(&self) -> u64 {
        u64::from(self.grid) * u64::from(self.grid) * u64::from(self.headings)
    }

    /// Refuses a run of `laws` laws × `steps` steps that would exceed
    /// [`MAX_VEHICLE_STEPS`], or whose CSV (when one is written) would
    /// exceed [`MAX_CSV_BYTES`], with the estimate.
    pub fn check_size(&self, laws: usize, steps: u64, csv: bool) -> Result<(), BasinError> {
        let starts = self.starts_len();
        let estimate = starts as f64 * laws as f64 * steps as f64;
        if estimate > MAX_VEHICLE_STEPS {
            return Err(BasinError::TooManySteps {
                starts,
                laws,
                steps,
                estimate,
            });
        }
        let rows = starts * laws as u64;
        let bytes = rows as f64 * CSV_ROW_BYTES;
        if csv && bytes > MAX_CSV_BYTES {
            return Err(BasinError::CsvTooBig {
                rows,
                estimate: bytes,
            });
        }
        Ok(())
    }

    /// The centre of cell `(ix, iy)`.
    pub fn cell_center(&self, ix: u32, iy: u32) -> DVec2 {
        let [x0, x1, y0, y1] = self.extent;
        let n = f64::from(self.grid);
        DVec2::new(
            x0 + (f64::from(ix) + 0.5) * (x1 - x0) / n,
            y0 + (f64::from(iy) + 0.5) * (y1 - y0) / n,
        )
    }

    /// Heading `j`, `2πj/K`.
    pub fn heading(&self, j: u32) -> f64 {
        std::f64::consts::TAU * f64::from(j) / f64::from(self.headings)
    }

    /// Every start, in the module's order.
    pub fn starts(&self) -> Vec<Start> {
        let mut v = Vec::with_capacity(self.starts_len() as usize);
        for iy in 0..self.grid {
            for ix in 0..self.grid {
                let p = self.cell_center(ix, iy);
                for j in 0..self.headings {
                    v.push(Start {
                        position: p,
                        heading_rad: self.heading(j),
                    });
                }
            }
        }
        v
    }
}

/// One cell's summary: its headings' verdicts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CellSummary {
    /// The share of the cell's headings that converge.
    pub converged_share: f64,
    /// Their median convergence time (`None`: none converges); the mean of
    /// the two middle ones for an even count.
    pub median_convergence_time_s: Option<f64>,
    /// The share that collide.
    pub collided_share: f64,
    /// How many headings reached each verdict: converged, collided, not
    /// converged.
    pub counts: [u32; 3],
}

impl CellSummary {
    /// The summary of one cell's outcomes (one per heading).
    pub fn of(cell: &[FlightOutcome]) -> Self {
        let count = |v: Verdict| cell.iter().filter(|o| o.verdict == v).count();
        let converged = count(Verdict::Converged);
        let collided = count(Verdict::Collided);
        // Times of the converged ones only (a collided flight may have
        // settled before it hit).
        let mut times: Vec<f64> = cell
            .iter()
            .filter(|o| o.verdict == Verdict::Converged)
            .filter_map(|o| o.convergence_time_s)
            .collect();
        times.sort_by(f64::total_cmp);
        let median = match times.len() {
            0 => None,
            n if n % 2 == 1 => Some(times[n / 2]),
            n => Some(0.5 * (times[n / 2 - 1] + times[n / 2])),
        };
        let k = cell.len().max(1) as f64;
        Self {
            converged_share: converged as f64 / k,
            median_convergence_time_s: median,
            collided_share: collided as f64 / k,
            counts: [
                converged as u32,
                collided as u32,
                (cell.len() - converged - collided) as u32,
            ],
        }
    }
}

/// One law's basin.
#[derive(Clone, Debug)]
pub struct Basin {
    /// The law.
    pub law: LawKind,
    /// The starts flown.
    pub grid: BasinGrid,
    /// One outcome per start, in [`BasinGrid::starts`]'s order.
    pub outcomes: Vec<FlightOutcome>,
}

impl Basin {
    /// The outcomes of cell `(ix, iy)`, one per heading.
    pub fn cell(&self, ix: u32, iy: u32) -> &[FlightOutcome] {
        let k = self.grid.headings as usize;
        let i = (iy as usize * self.grid.grid as usize + ix as usize) * k;
        &self.outcomes[i..i + k]
    }

    /// Cell `(ix, iy)`'s summary.
    pub fn summary(&self, ix: u32, iy: u32) -> CellSummary {
        CellSummary::of(self.cell(ix, iy))
    }

    /// The share of all starts that converge.
    pub fn converged_fraction(&self) -> f64 {
        let c = self
            .outcomes
            .iter()
            .filter(|o| o.verdict == Verdict::Converged)
            .count();
        c as f64 / self.outcomes.len().max(1) as f64
    }
}

/// Flies the basin of each law (maths §11.2). `progress` counts finished
/// starts over all laws; `interrupt` stops it with nothing returned.
pub fn compute(
    scenario: &Scenario,
    laws: &[LawKind],
    grid: &BasinGrid,
    precision: Precision,
    progress: Option<&AtomicU64>,
    interrupt: Option<&AtomicBool>,
) -> Result<Vec<Basin>, BasinError> {
    grid.check()?;
    let starts = grid.starts();
    let options = FlyOptions {
        steps: None,
        stop_when_final: true,
        precision,
    };
    laws.iter()
        .map(|&law| {
            let setup = BatchSetup::new(scenario, law)?;
            let outcomes = setup.fly(&starts, &options, progress, interrupt)?;
            Ok(Basin {
                law,
                grid: *grid,
                outcomes,
            })
        })
        .collect()
}

/// A basin's figure as a sweep ranks it (maths §11.2; the sweep file's
/// `[basin]` table flies one at every point).
#[derive(Clone, Debug, PartialEq, serde::Serialize, crate::decl::Metrics)]
pub struct BasinMetrics {
    /// The share of the basin's starts (every cell's centre at every heading) that converge.
    #[metric(
        label("basin converged share"),
        unit("1"),
        precision(3),
        sweeps,
        higher_is_better
    )]
    pub basin_converged_fraction: Option<f64>,
}

impl Basin {
    /// Its figures for a sweep.
    pub fn metrics(&self) -> BasinMetrics {
        BasinMetrics {
            basin_converged_fraction: Some(self.converged_fraction()),
        }
    }
}

/// The CSV's header line.
pub const CSV_HEADER: &str = "law,x,y,heading_deg,verdict,convergence_time_s,min_obstacle_distance";

/// Writes one row per start and law (maths §11.2): `law, x, y,
/// heading_deg, verdict, convergence_time_s, min_obstacle_distance`, the
/// last two empty where there is none.
pub fn write_csv(basins: &[Basin], out: &mut dyn Write) -> std::io::Result<()> {
    writeln!(out, "{CSV_HEADER}")?;
    for b in basins {
        let starts = b.grid.starts();
        for (s, o) in starts.iter().zip(&b.outcomes) {
            let t = o
                .convergence_time_s
                .map_or(String::new(), |t| format!("{t}"));
            let d = o
                .min_obstacle_distance
                .map_or(String::new(), |d| format!("{d}"));
            writeln!(
                out,
                "{},{},{},{},{},{},{}",
                b.law,
                s.position.x,
                s.position.y,
                s.heading_rad.to_degrees(),
                o.verdict,
                t,
                d
            )?;
        }
    }
    Ok(())
}

/// Compares two basins of the same starts (maths §11.2's f32 test): the
/// share of starts with the same verdict, and among the starts that
/// converge in either basin, the share that converge in both with times
/// within `tolerance_s` of each other — `None` when no start converges in
/// either (there are no times to compare: that is no evidence of
/// agreement, so it is not scored as 1).
pub fn agreement(a: &Basin, b: &Basin, tolerance_s: f64) -> (f64, Option<f64>) {
    let n = a.outcomes.len().min(b.outcomes.len());
    let same = (0..n)
        .filter(|&i| a.outcomes[i].verdict == b.outcomes[i].verdict)
        .count();
    let (mut either, mut close) = (0usize, 0usize);
    for i in 0..n {
        match (
            a.outcomes[i].convergence_time_s,
            b.outcomes[i].convergence_time_s,
        ) {
            (None, None) => {}
            (Some(x), Some(y)) => {
                either += 1;
                close += usize::from((x - y).abs() <= tolerance_s);
            }
            _ => either += 1,
        }
    }
    let times = (either > 0).then(|| close as f64 / either as f64);
    (same as f64 / n.max(1) as f64, times)
}
