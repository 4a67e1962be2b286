//! The terminal summary: the best point per law, percentiles over seeds.

use crate::choice::Choice as _;
use std::fmt::Write as _;

use super::*;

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
    let higher = higher_is_better(metric);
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
