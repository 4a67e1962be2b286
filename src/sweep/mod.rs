//! Parameter sweeps: one or two axes over any numeric scenario parameter,
//! every grid point flown for every law, in parallel and deterministically.
//!
//! A sweep file (TOML, documented in the README) names a base scenario (a
//! preset, a path, or an inline `[base]` table), its axes, optional links
//! (a parameter set from another, e.g. the vehicle's start from the swept
//! radius), an optional random target for a `seed` axis and the metric the
//! summary ranks by. Points are numbered row-major (the first axis outer);
//! the CSV has one row per point and law, in that order, whatever the
//! thread count or shard.

#[cfg(feature = "app")]
pub mod plot;

mod csv;
mod file;
mod grid;
mod run;
mod summary;

pub use csv::{merge_csv, to_csv};
pub use file::load_sweep;
pub use run::{PointResult, Shard, run_sweep, run_sweep_until};
pub use summary::{percentile, summary};

use crate::decl::{Metric, Metrics as _};
use crate::report::LawReport;
use crate::sim::basin::BasinMetrics;
use crate::sim::formation::FormationMetrics;
use crate::sim::{
    AfterLastLeg, LawMetrics, Leg, ObstacleClearance, Scenario, SplitMix64, TargetPath,
};

pub use crate::sim::params::{Param, describe_params};

/// What an axis sweeps: a scenario parameter, or the Monte Carlo seed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Swept {
    /// The Monte Carlo seed: a random target path (`[random_target]`) and
    /// the estimate's noise.
    Seed,
    /// A scenario parameter.
    Param(Param),
}

impl Swept {
    /// The axis's `param` as the file names it.
    pub fn parse(path: &str) -> Result<Self, String> {
        if path == "seed" {
            Ok(Self::Seed)
        } else {
            Param::parse(path).map(Self::Param)
        }
    }
}

impl std::fmt::Display for Swept {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Seed => f.write_str("seed"),
            Self::Param(p) => p.fmt(f),
        }
    }
}

/// A sweep that cannot be run, named by file, axis and value.
#[derive(Debug, thiserror::Error)]
pub enum SweepError {
    /// The file could not be read.
    #[error("{file}: cannot read the file: {message}")]
    Io {
        /// The file.
        file: String,
        /// What the file system or the parser said.
        message: String,
    },
    /// The sweep file is malformed.
    #[error("{file}: {field}: {message}")]
    Invalid {
        /// The file.
        file: String,
        /// Where in it (`axes[0].values`, `metric`, …).
        field: String,
        /// What is wrong.
        message: String,
    },
    /// The base scenario is bad.
    #[error("{file}: base scenario: {source}")]
    Base {
        /// The sweep file.
        file: String,
        /// The scenario's error.
        source: Box<crate::sim::ScenarioError>,
    },
    /// A grid point gives an invalid scenario.
    #[error("{file}: axis {axis} (`{param}`) value {value}: {source}")]
    Point {
        /// The sweep file.
        file: String,
        /// The axis index (or `links[i]`).
        axis: String,
        /// The parameter.
        param: String,
        /// The value.
        value: String,
        /// The scenario's complaint.
        source: Box<crate::sim::ScenarioError>,
    },
    /// Shard CSVs that do not belong together or do not cover the sweep.
    #[error("merge: {0}")]
    Merge(String),
}

fn invalid(file: &str, field: impl Into<String>, message: impl Into<String>) -> SweepError {
    SweepError::Invalid {
        file: file.to_owned(),
        field: field.into(),
        message: message.into(),
    }
}

/// One swept parameter and its values.
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    /// What is swept.
    pub param: Swept,
    /// The values, in order.
    pub values: Vec<f64>,
}

/// `param = offset + scale · from`, applied after the axes.
#[derive(Clone, Debug, PartialEq)]
pub struct LinkedParam {
    /// The parameter set.
    pub param: Param,
    /// The parameter read.
    pub from: Param,
    /// `scale` in `param = offset + scale · from`.
    pub scale: f64,
    /// `offset` in `param = offset + scale · from`.
    pub offset: f64,
}

/// Random target paths for a `seed` axis: each seed draws its legs.
#[derive(Clone, Debug, PartialEq)]
pub struct RandomTarget {
    /// Number of legs.
    pub legs: usize,
    /// Speed range `[lo, hi]`.
    pub speed: [f64; 2],
    /// Heading range in radians.
    pub heading_rad: [f64; 2],
    /// Leg duration range in seconds.
    pub duration_s: [f64; 2],
    /// After the last leg.
    pub after_last_leg: AfterLastLeg,
}

impl RandomTarget {
    /// The path drawn from `seed` (starting where the base target starts).
    pub fn path(&self, seed: u64, start: glam::DVec2) -> TargetPath {
        let mut rng = SplitMix64::new(seed ^ 0x5EED_0F7A_26E7);
        let legs = (0..self.legs)
            .map(|_| Leg {
                heading_rad: rng.uniform(self.heading_rad[0], self.heading_rad[1]),
                speed: rng.uniform(self.speed[0], self.speed[1]),
                duration_s: rng.uniform(self.duration_s[0], self.duration_s[1]),
            })
            .collect();
        TargetPath {
            start,
            legs,
            after_last_leg: self.after_last_leg,
        }
    }
}

/// A parsed sweep.
#[derive(Clone, Debug)]
pub struct Sweep {
    /// Name (the file stem when the file has none).
    pub name: String,
    /// One line on what it studies.
    pub description: String,
    /// The scenario every point starts from.
    pub base: Scenario,
    /// One or two axes.
    pub axes: Vec<Axis>,
    /// Derived parameters.
    pub links: Vec<LinkedParam>,
    /// For a `seed` axis.
    pub random_target: Option<RandomTarget>,
    /// A basin flown at every point (`[basin]`), for the metric
    /// `basin_converged_fraction`.
    pub basin: Option<SweepBasin>,
    /// The metric the summary ranks by (lower is better, or higher where its declaration says `best: highest`, as for `coverage`).
    pub metric: String,
    /// SHA-256 of the sweep file's text (provenance).
    pub source_sha256: String,
    /// Where it came from.
    pub source: String,
}

/// `[basin]`: the basin of convergence flown at every point (maths §11.2,
/// the scenario's default extent), whose converged share is the metric
/// `basin_converged_fraction` of each law it maps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SweepBasin {
    /// Cells a side.
    pub grid: u32,
    /// Headings per cell.
    pub headings: u32,
    /// The one law mapped (`None`: every law of the sweep).
    pub law: Option<crate::field::LawKind>,
}

/// `(name, TOML text)` of the sweep presets (`assets/sweeps/`).
pub const SWEEP_PRESETS: [(&str, &str); 5] = [
    (
        "loiter-ratio",
        include_str!("../../assets/sweeps/loiter-ratio.toml"),
    ),
    (
        "gains-grid",
        include_str!("../../assets/sweeps/gains-grid.toml"),
    ),
    (
        "formation-loss",
        include_str!("../../assets/sweeps/formation-loss.toml"),
    ),
    (
        "formation-loss-speed",
        include_str!("../../assets/sweeps/formation-loss-speed.toml"),
    ),
    (
        "basin-gain",
        include_str!("../../assets/sweeps/basin-gain.toml"),
    ),
];

/// The most grid points a sweep may have (every point is validated before
/// any flies, so this bounds that work too).
pub const MAX_POINTS: f64 = 1e6;

/// The largest estimate seed a point's scenario gets (the largest TOML
/// integer).
const MAX_SEED: u64 = i64::MAX as u64;

/// The metrics a sweep can rank by, in CSV order: every declared metric
/// that sweeps list.
pub fn metrics() -> impl Iterator<Item = &'static Metric<LawMetrics>> {
    LawMetrics::METRICS.iter().filter(|m| m.in_sweeps)
}

/// The formation metrics (maths §12) a sweep can rank by, in CSV order
/// (after [`metrics`], in sweeps whose base scenario has `[formation]`).
pub fn formation_metrics() -> impl Iterator<Item = &'static Metric<FormationMetrics>> {
    FormationMetrics::METRICS.iter().filter(|m| m.in_sweeps)
}

/// The basin's metrics (maths §11.2) a sweep can rank by, in CSV order
/// (last, in sweeps with a `[basin]` table).
pub fn basin_metrics() -> impl Iterator<Item = &'static Metric<BasinMetrics>> {
    BasinMetrics::METRICS.iter().filter(|m| m.in_sweeps)
}

/// The names of [`metrics`], [`formation_metrics`] and [`basin_metrics`],
/// comma-separated.
pub fn metric_names() -> String {
    metrics()
        .map(|m| m.key)
        .chain(formation_metrics().map(|m| m.key))
        .chain(basin_metrics().map(|m| m.key))
        .collect::<Vec<_>>()
        .join(", ")
}

/// A metric's value (`None`: null, or not a metric; a formation metric of
/// a law without a formation is null, and a basin metric of a law no
/// basin mapped).
pub fn metric_value(m: &LawReport, name: &str) -> Option<f64> {
    if let Some(d) = LawMetrics::metric(name) {
        return (d.get)(&m.metrics);
    }
    if let Some(d) = FormationMetrics::metric(name) {
        return m.formation.as_ref().and_then(|f| (d.get)(f));
    }
    BasinMetrics::metric(name).and_then(|d| m.basin.as_ref().and_then(|b| (d.get)(b)))
}

/// Whether `name` is a metric a sweep can rank by.
pub fn is_metric(name: &str) -> bool {
    metrics().any(|m| m.key == name)
        || formation_metrics().any(|m| m.key == name)
        || basin_metrics().any(|m| m.key == name)
}

/// Whether a larger value of the metric `name` is better (its declaration).
pub fn higher_is_better(name: &str) -> bool {
    metrics().any(|m| m.key == name && m.higher_is_better)
        || formation_metrics().any(|m| m.key == name && m.higher_is_better)
        || basin_metrics().any(|m| m.key == name && m.higher_is_better)
}
