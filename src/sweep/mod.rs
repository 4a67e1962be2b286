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

use crate::choice::Choice as _;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use rayon::prelude::*;
use sha2::{Digest, Sha256};

use crate::decl::{Metric, Metrics as _};
use crate::decl::{describe, fmt_num};
use crate::field::LawKind;
use crate::presets;
use crate::report::LawReport;
use crate::sim::formation::FormationMetrics;
use crate::sim::{
    AfterLastLeg, LawMetrics, Leg, ObstacleClearance, Scenario, SplitMix64, TargetPath, World,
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
pub struct Link {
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
    pub links: Vec<Link>,
    /// For a `seed` axis.
    pub random_target: Option<RandomTarget>,
    /// The metric the summary ranks by (lower is better, or higher where its declaration says `best: highest`, as for `coverage`).
    pub metric: String,
    /// SHA-256 of the sweep file's text (provenance).
    pub source_sha256: String,
    /// Where it came from.
    pub source: String,
}

/// `(name, TOML text)` of the sweep presets (`assets/sweeps/`).
pub const SWEEP_PRESETS: [(&str, &str); 4] = [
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

/// The names of [`metrics`] and [`formation_metrics`], comma-separated.
pub fn metric_names() -> String {
    metrics()
        .map(|m| m.key)
        .chain(formation_metrics().map(|m| m.key))
        .collect::<Vec<_>>()
        .join(", ")
}

/// A metric's value (`None`: null, or not a metric; a formation metric of
/// a law without a formation is null).
pub fn metric_value(m: &LawReport, name: &str) -> Option<f64> {
    match LawMetrics::metric(name) {
        Some(d) => (d.get)(&m.metrics),
        None => FormationMetrics::metric(name)
            .and_then(|d| m.formation.as_ref().and_then(|f| (d.get)(f))),
    }
}

/// Whether `name` is a metric a sweep can rank by.
pub fn is_metric(name: &str) -> bool {
    metrics().any(|m| m.key == name) || formation_metrics().any(|m| m.key == name)
}

/// Reads a sweep file or a sweep preset's name.
pub fn load_sweep(arg: &str) -> Result<Sweep, SweepError> {
    let path = Path::new(arg);
    if path.exists() {
        let text = std::fs::read_to_string(path).map_err(|e| SweepError::Io {
            file: arg.to_owned(),
            message: e.to_string(),
        })?;
        let stem = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        return Sweep::from_toml_str(&text, arg, &stem, path.parent());
    }
    if let Some((name, text)) = SWEEP_PRESETS.iter().find(|(n, _)| *n == arg) {
        return Sweep::from_toml_str(text, &format!("preset:{name}"), name, None);
    }
    Err(SweepError::Io {
        file: arg.to_owned(),
        message: format!(
            "no such sweep file, and not a sweep preset (presets: {})",
            SWEEP_PRESETS.map(|(n, _)| n).join(", ")
        ),
    })
}

fn num(v: &toml::Value) -> Option<f64> {
    match v {
        toml::Value::Float(f) => Some(*f),
        toml::Value::Integer(i) => Some(*i as f64),
        _ => None,
    }
}

/// Values of an axis: a list, or `{start, stop, count, scale}` with both ends
/// included (a `seed` axis may give `{start, count}`: consecutive integers).
fn axis_values(
    file: &str,
    text: &str,
    at: &str,
    v: &toml::Value,
    param: &Swept,
) -> Result<Vec<f64>, SweepError> {
    let field = format!("{at}.values");
    let values = match v {
        toml::Value::Array(a) => a
            .iter()
            .enumerate()
            .map(|(i, x)| {
                num(x).ok_or_else(|| {
                    invalid(
                        file,
                        format!("{field}[{i}]"),
                        format!("expected a number, found {}", describe(x)),
                    )
                })
            })
            .collect::<Result<Vec<f64>, _>>()?,
        toml::Value::Table(t) => {
            let r: RangeFile = typed(file, text, &field, t.clone())?;
            let (count, start) = (r.count, r.start);
            if !(count >= 1.0 && count.fract() == 0.0 && count <= 1e6) {
                return Err(invalid(
                    file,
                    format!("{field}.count"),
                    format!("{}: must be a whole number from 1 to 1e6", fmt_num(count)),
                ));
            }
            let count = count as usize;
            let log = r.scale == Scale::Log;
            match r.stop {
                None if *param == Swept::Seed => (0..count).map(|i| start + i as f64).collect(),
                None => return Err(invalid(file, format!("{field}.stop"), "required")),
                Some(stop) => {
                    if log && !(start > 0.0 && stop > 0.0) {
                        return Err(invalid(
                            file,
                            field.clone(),
                            format!(
                                "a log scale needs start and stop > 0 (start {}, stop {})",
                                fmt_num(start),
                                fmt_num(stop)
                            ),
                        ));
                    }
                    (0..count)
                        .map(|i| {
                            if count == 1 {
                                return start;
                            }
                            let f = i as f64 / (count - 1) as f64;
                            if i == 0 {
                                start
                            } else if i == count - 1 {
                                stop
                            } else if log {
                                (start.ln() + f * (stop.ln() - start.ln())).exp()
                            } else {
                                start + f * (stop - start)
                            }
                        })
                        .collect()
                }
            }
        }
        other => {
            return Err(invalid(
                file,
                field,
                format!(
                    "expected a list of numbers or {{start, stop, count, scale}}, found {}",
                    describe(other)
                ),
            ));
        }
    };
    if values.is_empty() {
        return Err(invalid(
            file,
            field,
            "is empty: an axis needs at least one value",
        ));
    }
    if let Some((i, v)) = values.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        return Err(invalid(
            file,
            format!("{field}[{i}]"),
            format!("{}: must be finite", fmt_num(*v)),
        ));
    }
    if *param == Swept::Seed
        && let Some(v) = values
            .iter()
            .find(|v| !(v.fract() == 0.0 && **v >= 0.0 && **v < 9.0e15))
    {
        return Err(invalid(
            file,
            field,
            format!("{}: a seed is a whole number ≥ 0", fmt_num(*v)),
        ));
    }
    Ok(values)
}

/// A sweep file as serde reads it (unknown keys refused; the values and
/// ranges are checked by [`Sweep::from_toml_str`]).
#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct SweepFile {
    name: Option<String>,
    #[serde(default)]
    description: String,
    base: BaseFile,
    laws: Option<Vec<LawKind>>,
    metric: Option<String>,
    axes: Vec<AxisFile>,
    #[serde(default)]
    links: Vec<LinkFile>,
    random_target: Option<RandomTargetFile>,
}

/// `base`: a preset's name, a scenario file, or the scenario inline.
#[derive(serde::Deserialize)]
#[serde(
    untagged,
    expecting = "a preset name, a scenario path, or an inline [base] table"
)]
enum BaseFile {
    Named(String),
    Inline(toml::Table),
}

#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct AxisFile {
    param: String,
    values: toml::Value,
}

#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct LinkFile {
    param: String,
    from: String,
    #[serde(default = "crate::decl::one")]
    scale: f64,
    #[serde(default)]
    offset: f64,
}

/// A number, or a range `[lo, hi]`.
#[derive(Clone, Copy, serde::Deserialize)]
#[serde(untagged, expecting = "a number or [lo, hi]")]
enum Span {
    One(f64),
    Two(f64, f64),
}

impl Span {
    fn range(self) -> [f64; 2] {
        match self {
            Self::One(x) => [x, x],
            Self::Two(lo, hi) => [lo, hi],
        }
    }
}

#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct RandomTargetFile {
    #[serde(default = "RandomTargetFile::default_legs")]
    legs: u64,
    #[serde(default = "RandomTargetFile::default_speed")]
    speed: Span,
    #[serde(default = "RandomTargetFile::default_heading")]
    heading_deg: Span,
    #[serde(default = "RandomTargetFile::default_duration")]
    duration_s: Span,
    #[serde(default)]
    after_last_leg: AfterLastLeg,
}

impl RandomTargetFile {
    fn default_legs() -> u64 {
        4
    }
    fn default_speed() -> Span {
        Span::One(0.2)
    }
    fn default_heading() -> Span {
        Span::Two(-180.0, 180.0)
    }
    fn default_duration() -> Span {
        Span::Two(20.0, 80.0)
    }
}

/// `{start, stop, count, scale}`: `count` values from `start` to `stop`.
#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct RangeFile {
    start: f64,
    stop: Option<f64>,
    count: f64,
    #[serde(default)]
    scale: Scale,
}

/// How a range's values are spaced.
#[derive(Clone, Copy, Default, PartialEq, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
enum Scale {
    #[default]
    Linear,
    Log,
}

/// Reads a part of the sweep file by serde, its errors placed in `text`
/// (`at` is its key path there).
fn typed<T: serde::de::DeserializeOwned>(
    file: &str,
    text: &str,
    at: &str,
    table: toml::Table,
) -> Result<T, SweepError> {
    serde_path_to_error::deserialize(toml::Value::Table(table.clone())).map_err(|e| {
        let source = crate::decl::Source::new(text);
        let e = crate::decl::serde_error(
            e,
            &table,
            &source,
            at,
            |p, _| (p.to_owned(), None),
            |_| String::new(),
        );
        let message = if e.reason.starts_with("unknown field") || e.value == "(missing)" {
            e.reason
        } else {
            format!("{}: {}", e.value, e.reason)
        };
        invalid(file, crate::decl::At(at.to_owned()).key(&e.field), message)
    })
}

impl Sweep {
    /// Parses sweep TOML; `dir` resolves a relative `base` path.
    pub fn from_toml_str(
        text: &str,
        file: &str,
        default_name: &str,
        dir: Option<&Path>,
    ) -> Result<Self, SweepError> {
        let root: toml::Table = text.parse().map_err(|e: toml::de::Error| {
            invalid(
                file,
                "(file)",
                format!("not valid TOML: {}", e.to_string().trim_end()),
            )
        })?;
        let f: SweepFile = typed(file, text, "", root)?;
        let source = crate::decl::Source::new(text);
        let name = f.name.unwrap_or_else(|| default_name.to_owned());
        let description = f.description;
        let base_err = |source| SweepError::Base {
            file: file.to_owned(),
            source: Box::new(source),
        };
        let mut base = match f.base {
            BaseFile::Named(s) => {
                let candidate = dir.map(|d| d.join(&s)).filter(|p| p.exists());
                let arg = candidate
                    .as_deref()
                    .map(|p| p.display().to_string())
                    .unwrap_or(s);
                presets::load_scenario(&arg).map_err(base_err)?.scenario
            }
            BaseFile::Inline(t) => {
                Scenario::from_table(t, &source, "base", &format!("{file} [base]"), &name)
                    .map_err(base_err)?
            }
        };
        if let Some(laws) = f.laws {
            base.laws = laws;
            base.validate(file).map_err(base_err)?;
        }
        let metric = f.metric.unwrap_or_else(|| "steady_rms_error".to_owned());
        if !is_metric(&metric) {
            return Err(invalid(
                file,
                "metric",
                format!(
                    "`{metric}` is not a metric (expected one of: {})",
                    metric_names()
                ),
            ));
        }
        if f.axes.is_empty() || f.axes.len() > 2 {
            return Err(invalid(
                file,
                "axes",
                format!("has {} axes: a sweep has one or two", f.axes.len()),
            ));
        }
        let mut axes = Vec::new();
        for (i, a) in f.axes.iter().enumerate() {
            let at = format!("axes[{i}]");
            let param =
                Swept::parse(&a.param).map_err(|m| invalid(file, format!("{at}.param"), m))?;
            if let Swept::Param(p) = &param {
                p.check(&base)
                    .map_err(|m| invalid(file, format!("{at}.param"), m))?;
            }
            let values = axis_values(file, text, &at, &a.values, &param)?;
            axes.push(Axis { param, values });
        }
        let points: f64 = axes.iter().map(|a| a.values.len() as f64).product();
        if points > MAX_POINTS {
            return Err(invalid(
                file,
                "axes",
                format!("{points} grid points: a sweep has at most {MAX_POINTS:e}"),
            ));
        }
        if axes.len() == 2 && axes[0].param == axes[1].param {
            return Err(invalid(
                file,
                "axes[1].param",
                "sweeps the same parameter as axes[0]",
            ));
        }

        let mut links = Vec::new();
        for (i, l) in f.links.iter().enumerate() {
            let at = format!("links[{i}]");
            let p = |k: &str, s: &str| -> Result<Param, SweepError> {
                let p = Param::parse(s).map_err(|m| invalid(file, format!("{at}.{k}"), m))?;
                p.check(&base)
                    .map_err(|m| invalid(file, format!("{at}.{k}"), m))?;
                Ok(p)
            };
            for (k, v) in [("scale", l.scale), ("offset", l.offset)] {
                if !v.is_finite() {
                    return Err(invalid(
                        file,
                        format!("{at}.{k}"),
                        format!("{}: expected a finite number", fmt_num(v)),
                    ));
                }
            }
            links.push(Link {
                param: p("param", &l.param)?,
                from: p("from", &l.from)?,
                scale: l.scale,
                offset: l.offset,
            });
        }

        let random_target = match f.random_target {
            None => None,
            Some(t) => {
                let at = "random_target";
                if !(1..=1000).contains(&t.legs) {
                    return Err(invalid(
                        file,
                        format!("{at}.legs"),
                        format!("{}: expected a whole number from 1 to 1000", t.legs),
                    ));
                }
                for (k, span) in [
                    ("speed", t.speed),
                    ("heading_deg", t.heading_deg),
                    ("duration_s", t.duration_s),
                ] {
                    let [lo, hi] = span.range();
                    if !(lo <= hi && lo.is_finite() && hi.is_finite()) {
                        return Err(invalid(
                            file,
                            format!("{at}.{k}"),
                            format!(
                                "[{}, {}]: expected a number or [lo, hi] with lo ≤ hi",
                                fmt_num(lo),
                                fmt_num(hi)
                            ),
                        ));
                    }
                }
                let heading = t.heading_deg.range();
                let rt = RandomTarget {
                    legs: t.legs as usize,
                    speed: t.speed.range(),
                    heading_rad: [heading[0].to_radians(), heading[1].to_radians()],
                    duration_s: t.duration_s.range(),
                    after_last_leg: t.after_last_leg,
                };
                if rt.speed[0] < 0.0 || rt.duration_s[0] <= 0.0 {
                    return Err(invalid(file, at, "speeds must be ≥ 0 and durations > 0"));
                }
                Some(rt)
            }
        };
        if axes.iter().any(|a| a.param == Swept::Seed)
            && random_target.is_none()
            && base.estimate.is_none()
        {
            return Err(invalid(
                file,
                "axes",
                "a `seed` axis needs a [random_target] table or a base scenario with an [estimate]",
            ));
        }

        let sweep = Self {
            name,
            description,
            base,
            axes,
            links,
            random_target,
            metric,
            source_sha256: hex(&Sha256::digest(text.as_bytes())),
            source: file.to_owned(),
        };
        // Every point must give a valid scenario: fail before any run.
        for i in 0..sweep.len() {
            sweep.scenario(i)?;
        }
        Ok(sweep)
    }

    /// Number of grid points.
    pub fn len(&self) -> usize {
        self.axes.iter().map(|a| a.values.len()).product()
    }

    /// Whether the grid is empty (never, once parsed).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The axis values of point `i` (row-major, first axis outer).
    pub fn point(&self, i: usize) -> Vec<f64> {
        let mut rest = i;
        let mut out = vec![0.0; self.axes.len()];
        for (k, a) in self.axes.iter().enumerate().rev() {
            out[k] = a.values[rest % a.values.len()];
            rest /= a.values.len();
        }
        out
    }

    /// The scenario flown at point `i`, validated.
    pub fn scenario(&self, i: usize) -> Result<Scenario, SweepError> {
        let values = self.point(i);
        let mut s = self.base.clone();
        // Seeds first (they replace the target), the standoff ratio last of
        // the axes (it reads the vehicle's speed and turn rate), then links.
        let mut order: Vec<usize> = (0..self.axes.len()).collect();
        order.sort_by_key(|&k| match &self.axes[k].param {
            Swept::Seed => 0,
            Swept::Param(p) if p.is_derived() => 2,
            Swept::Param(_) => 1,
        });
        for k in order {
            let (param, v) = (&self.axes[k].param, values[k]);
            let point_error = |message: String| SweepError::Invalid {
                file: self.source.clone(),
                field: format!("axes[{k}].param"),
                message,
            };
            if let Swept::Param(p) = param {
                p.set(&mut s, v).map_err(point_error)?;
            } else {
                let seed = v as u64;
                if let Some(rt) = &self.random_target {
                    s.target = rt.path(seed, s.target.start);
                }
                if let Some(e) = &mut s.estimate {
                    // 63 bits: a scenario file's seed is a TOML integer ≥ 0,
                    // so the point's scenario can be written and read back.
                    e.seed = e
                        .seed
                        .wrapping_add(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15))
                        & MAX_SEED;
                }
            }
            s.validate(&self.source)
                .map_err(|source| SweepError::Point {
                    file: self.source.clone(),
                    axis: k.to_string(),
                    param: param.to_string(),
                    value: fmt_num(v),
                    source: Box::new(source),
                })?;
        }
        for (k, l) in self.links.iter().enumerate() {
            let link_error = |message: String| SweepError::Invalid {
                file: self.source.clone(),
                field: format!("links[{k}]"),
                message,
            };
            let v = l.offset + l.scale * l.from.get(&s).map_err(link_error)?;
            l.param.set(&mut s, v).map_err(link_error)?;
            s.validate(&self.source)
                .map_err(|source| SweepError::Point {
                    file: self.source.clone(),
                    axis: format!("links[{k}]"),
                    param: l.param.to_string(),
                    value: fmt_num(v),
                    source: Box::new(source),
                })?;
        }
        Ok(s)
    }

    /// The CSV's provenance comment line (identical for every shard).
    pub fn comment_line(&self) -> String {
        format!(
            "# circumnav {} commit {} sweep {} sweep_sha256 {} points {} laws {}",
            env!("CARGO_PKG_VERSION"),
            env!("CIRCUMNAV_COMMIT"),
            self.name,
            self.source_sha256,
            self.len(),
            self.base
                .laws
                .iter()
                .map(|l| l.name())
                .collect::<Vec<_>>()
                .join(";")
        )
    }

    /// The CSV header.
    pub fn header(&self) -> String {
        let mut h = String::from("point");
        for a in &self.axes {
            let _ = write!(h, ",{}", a.param);
        }
        h.push_str(",law");
        for m in metrics() {
            let _ = write!(h, ",{}", m.key);
        }
        for i in 0..self.base.obstacles.len() {
            for m in ObstacleClearance::METRICS {
                let _ = write!(h, ",obstacle{i}_{}", m.key);
            }
        }
        if self.base.formation.is_some() {
            for m in formation_metrics() {
                let _ = write!(h, ",{}", m.key);
            }
            h.push_str(",order_ok");
        }
        h.push_str(",warnings");
        h
    }
}

fn hex(bytes: &[u8]) -> String {
    bytes.iter().fold(String::new(), |mut s, b| {
        let _ = write!(s, "{b:02x}");
        s
    })
}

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
    let indices: Vec<usize> = (0..sweep.len())
        .filter(|i| i % shard.count == shard.index)
        .collect();
    indices
        .par_iter()
        .map(|&i| {
            let s = sweep.scenario(i)?;
            let mut w = World::new(&s);
            w.run_to_end();
            Ok(PointResult {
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
            })
        })
        .collect()
}

fn cell(v: Option<f64>) -> String {
    v.map_or(String::new(), |x| format!("{x:?}"))
}

/// The CSV text: comment, header, one row per point and law.
pub fn to_csv(sweep: &Sweep, results: &[PointResult]) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "{}", sweep.comment_line());
    let _ = writeln!(out, "{}", sweep.header());
    for r in results {
        for m in &r.laws {
            let _ = write!(out, "{}", r.index);
            for v in &r.values {
                let _ = write!(out, ",{v:?}");
            }
            let _ = write!(out, ",{}", m.law);
            for d in metrics() {
                let _ = write!(out, ",{}", cell((d.get)(m)));
            }
            for o in &m.obstacles {
                for d in ObstacleClearance::METRICS {
                    let _ = write!(out, ",{}", cell((d.get)(o)));
                }
            }
            if sweep.base.formation.is_some() {
                let f = m.formation.as_ref();
                for d in formation_metrics() {
                    let _ = write!(out, ",{}", cell(f.and_then(|f| (d.get)(f))));
                }
                let _ = write!(
                    out,
                    ",{}",
                    f.map_or(String::new(), |f| f.order_ok.to_string())
                );
            }
            let _ = writeln!(out, ",{}", r.warnings.join(";"));
        }
    }
    out
}

/// Joins shard CSVs into the file one unsharded run writes: same comment and
/// header, every point exactly once, rows in point order.
pub fn merge_csv(inputs: &[(PathBuf, String)]) -> Result<String, SweepError> {
    let Some((first_path, first)) = inputs.first() else {
        return Err(SweepError::Merge("no input files".to_owned()));
    };
    let mut lines = first.lines();
    let comment = lines.next().unwrap_or_default().to_owned();
    let header = lines.next().unwrap_or_default().to_owned();
    let total: usize = comment
        .split_whitespace()
        .skip_while(|w| *w != "points")
        .nth(1)
        .and_then(|n| n.parse().ok())
        .ok_or_else(|| {
            SweepError::Merge(format!(
                "{}: no `points N` in its first line: not a sweep CSV",
                first_path.display()
            ))
        })?;
    let mut rows: Vec<(usize, usize, &str)> = Vec::new();
    for (file_no, (path, text)) in inputs.iter().enumerate() {
        let mut l = text.lines();
        if l.next() != Some(comment.as_str()) || l.next() != Some(header.as_str()) {
            return Err(SweepError::Merge(format!(
                "{}: its first two lines differ from {}'s: not a shard of the same sweep and build",
                path.display(),
                first_path.display()
            )));
        }
        for (n, line) in l.enumerate() {
            let idx: usize = line
                .split(',')
                .next()
                .and_then(|x| x.parse().ok())
                .ok_or_else(|| {
                    SweepError::Merge(format!("{} line {}: no point index", path.display(), n + 3))
                })?;
            rows.push((idx, file_no, line));
        }
    }
    // Stable: the laws of one point stay in their order.
    rows.sort_by_key(|&(i, _, _)| i);
    let mut seen = vec![None::<usize>; total];
    for &(i, f, _) in &rows {
        match seen.get_mut(i) {
            None => {
                return Err(SweepError::Merge(format!(
                    "point {i} is beyond the sweep's {total} points"
                )));
            }
            Some(Some(g)) if *g != f => {
                return Err(SweepError::Merge(format!(
                    "point {i} appears in {} and {}",
                    inputs[*g].0.display(),
                    inputs[f].0.display()
                )));
            }
            Some(slot) => *slot = Some(f),
        }
    }
    if let Some(missing) = seen.iter().position(Option::is_none) {
        return Err(SweepError::Merge(format!(
            "point {missing} is in none of the inputs (a shard is missing)"
        )));
    }
    let mut out = format!("{comment}\n{header}\n");
    for (_, _, line) in rows {
        out.push_str(line);
        out.push('\n');
    }
    Ok(out)
}

/// Percentile `q` (0–100) of sorted values, by linear interpolation.
pub fn percentile(sorted: &[f64], q: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let pos = q / 100.0 * (sorted.len() - 1) as f64;
    let (lo, hi) = (pos.floor() as usize, pos.ceil() as usize);
    sorted[lo] + (sorted[hi] - sorted[lo]) * (pos - lo as f64)
}

/// The terminal summary: the best point per law for `metric` (the smallest,
/// or the largest where the metric's declaration says so; null worst); with a `seed` axis, p5/p50/p95 of every metric over
/// the seeds per law (and per value of the other axis).
pub fn summary(sweep: &Sweep, results: &[PointResult], metric: &str) -> String {
    let mut out = String::new();
    let higher = metrics().any(|m| m.key == metric && m.higher_is_better);
    let _ = writeln!(
        out,
        "sweep {}: {} points × {} laws, metric {metric} ({} is better)",
        sweep.name,
        results.len(),
        sweep.base.laws.len(),
        if higher { "higher" } else { "lower" }
    );
    let seed_axis = sweep.axes.iter().position(|a| a.param == Swept::Seed);
    let fmt_point = |r: &PointResult| {
        sweep
            .axes
            .iter()
            .zip(&r.values)
            .map(|(a, v)| format!("{} = {}", a.param, trim(*v)))
            .collect::<Vec<_>>()
            .join(", ")
    };
    for (li, law) in sweep.base.laws.iter().enumerate() {
        let best = results
            .iter()
            .filter_map(|r| r.laws.get(li).map(|m| (r, metric_value(m, metric))))
            .min_by(|a, b| match (a.1, b.1) {
                (Some(x), Some(y)) if higher => y.total_cmp(&x),
                (Some(x), Some(y)) => x.total_cmp(&y),
                (Some(_), None) => std::cmp::Ordering::Less,
                (None, Some(_)) => std::cmp::Ordering::Greater,
                (None, None) => std::cmp::Ordering::Equal,
            });
        match best {
            Some((r, Some(v))) => {
                let warn = if r.warnings.is_empty() {
                    String::new()
                } else {
                    format!("  [warnings: {}]", r.warnings.join(", "))
                };
                let _ = writeln!(
                    out,
                    "  {:15} best {metric} = {:.5} at {}{warn}",
                    law.name(),
                    v,
                    fmt_point(r)
                );
            }
            _ => {
                let _ = writeln!(out, "  {:15} {metric} is null at every point", law.name());
            }
        }
    }
    if let Some(sa) = seed_axis {
        let _ = writeln!(
            out,
            "over {} seeds: p5 / p50 / p95 (null runs counted apart)",
            sweep.axes[sa].values.len()
        );
        let other = (sweep.axes.len() == 2).then_some(1 - sa);
        let groups: Vec<Option<f64>> = match other {
            Some(o) => sweep.axes[o].values.iter().map(|&v| Some(v)).collect(),
            None => vec![None],
        };
        for g in groups {
            if let (Some(v), Some(o)) = (g, other) {
                let _ = writeln!(out, " {} = {}", sweep.axes[o].param, trim(v));
            }
            for (li, law) in sweep.base.laws.iter().enumerate() {
                let _ = writeln!(out, "  {}", law.name());
                for name in metrics().map(|d| d.key) {
                    let mut vals = Vec::new();
                    let mut nulls = 0;
                    for r in results.iter().filter(|r| match (g, other) {
                        (Some(v), Some(o)) => r.values[o] == v,
                        _ => true,
                    }) {
                        match r.laws.get(li).and_then(|m| metric_value(m, name)) {
                            Some(x) => vals.push(x),
                            None => nulls += 1,
                        }
                    }
                    if vals.is_empty() {
                        continue;
                    }
                    vals.sort_by(f64::total_cmp);
                    let nulls = if nulls > 0 {
                        format!("  ({nulls} null)")
                    } else {
                        String::new()
                    };
                    let _ = writeln!(
                        out,
                        "    {name:40} {:>11.5} {:>11.5} {:>11.5}{nulls}",
                        percentile(&vals, 5.0),
                        percentile(&vals, 50.0),
                        percentile(&vals, 95.0)
                    );
                }
            }
        }
    }
    let infeasible = results.iter().filter(|r| !r.warnings.is_empty()).count();
    if infeasible > 0 {
        let _ = writeln!(
            out,
            "{infeasible} of {} points carry feasibility warnings (see the CSV's warnings column)",
            results.len()
        );
    }
    out
}

fn trim(v: f64) -> String {
    let s = format!("{v:.6}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    s.to_owned()
}
