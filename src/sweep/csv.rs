//! The CSV: provenance, header, one row per point and law; shards merged.

use crate::choice::Choice as _;
use std::fmt::Write as _;
use std::path::PathBuf;

use super::*;

impl Sweep {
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
        if self.basin.is_some() {
            for m in basin_metrics() {
                let _ = write!(h, ",{}", m.key);
            }
        }
        h.push_str(",warnings");
        h
    }
}

pub(super) fn hex(bytes: &[u8]) -> String {
    bytes.iter().fold(String::new(), |mut s, b| {
        let _ = write!(s, "{b:02x}");
        s
    })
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
            if sweep.basin.is_some() {
                for d in basin_metrics() {
                    let _ = write!(out, ",{}", cell(m.basin.as_ref().and_then(|b| (d.get)(b))));
                }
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
