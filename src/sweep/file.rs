//! The sweep file: read by serde, then checked value by value.

use std::path::Path;

use sha2::{Digest, Sha256};

use crate::decl::{describe, fmt_num};
use crate::field::LawKind;
use crate::presets;
use crate::sim::Scenario;

use super::csv::hex;
use super::*;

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
    basin: Option<BasinFile>,
}

/// `[basin]` as serde reads it.
#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct BasinFile {
    #[serde(default = "BasinFile::default_grid")]
    grid: u32,
    #[serde(default = "BasinFile::default_headings")]
    headings: u32,
    law: Option<LawKind>,
}

impl BasinFile {
    fn default_grid() -> u32 {
        16
    }

    fn default_headings() -> u32 {
        8
    }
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
        let basin = match f.basin {
            None => None,
            Some(b) => {
                // The grid is checked as `circumnav basin` checks it (its
                // size with the base's steps, at every point alike).
                crate::sim::basin::BasinGrid::new(
                    crate::sim::basin::BasinGrid::default_extent(&base),
                    b.grid,
                    b.headings,
                )
                .and_then(|g| {
                    let laws = if b.law.is_some() { 1 } else { base.laws.len() };
                    g.check_size(laws, base.steps(), false)
                })
                .map_err(|e| invalid(file, "basin", e.to_string()))?;
                if let Some(law) = b.law.filter(|l| !base.laws.contains(l)) {
                    return Err(invalid(
                        file,
                        "basin.law",
                        format!("`{law}` is not one of the sweep's laws"),
                    ));
                }
                Some(SweepBasin {
                    grid: b.grid,
                    headings: b.headings,
                    law: b.law,
                })
            }
        };
        let metric = f.metric.unwrap_or_else(|| "steady_rms_error".to_owned());
        if basin.is_none() && basin_metrics().any(|m| m.key == metric) {
            return Err(invalid(
                file,
                "metric",
                format!("`{metric}` needs a [basin] table (grid, headings, law)"),
            ));
        }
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
            links.push(LinkedParam {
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
            basin,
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
}
