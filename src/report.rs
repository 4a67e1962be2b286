//! What `circumnav run` prints and writes: the metrics table, the JSON
//! report, and the CSV time series, each with its provenance.

use std::fmt::Write as _;
use std::io::{self, Write};

use serde::Serialize;
use sha2::{Digest, Sha256};

use crate::decl::Metrics as _;
use crate::sim::{LawMetrics, ObstacleClearance, Scenario, Warning, World, feasibility_warnings};

/// Which build computed a result, from which scenario.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Provenance {
    /// The crate's version.
    pub version: String,
    /// The git commit it was built from (`-dirty` with uncommitted changes).
    pub commit: String,
    /// SHA-256 of the scenario as flown, in its canonical TOML form.
    pub scenario_sha256: String,
}

impl Provenance {
    /// The provenance of a run of `scenario` by this binary.
    pub fn of(scenario: &Scenario) -> Self {
        let digest = Sha256::digest(scenario.to_toml_string().as_bytes());
        Self {
            version: env!("CARGO_PKG_VERSION").to_owned(),
            commit: env!("CIRCUMNAV_COMMIT").to_owned(),
            scenario_sha256: digest.iter().fold(String::new(), |mut s, b| {
                let _ = write!(s, "{b:02x}");
                s
            }),
        }
    }

    /// The CSV comment line.
    pub fn comment_line(&self, scenario: &str) -> String {
        format!(
            "# circumnav {} commit {} scenario {scenario} scenario_sha256 {}",
            self.version, self.commit, self.scenario_sha256
        )
    }
}

/// The JSON report of one run (`circumnav run --json`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RunReport {
    /// The scenario's name.
    pub scenario: String,
    /// Feasibility warnings (maths §5.4).
    pub warnings: Vec<Warning>,
    /// Metrics per law, in the scenario's order.
    pub laws: Vec<LawMetrics>,
    /// Build and scenario.
    pub provenance: Provenance,
}

impl RunReport {
    /// The report of a world that has flown.
    pub fn new(world: &World) -> Self {
        let s = world.scenario();
        Self {
            scenario: s.name.clone(),
            warnings: feasibility_warnings(s),
            laws: world.metrics(),
            provenance: Provenance::of(s),
        }
    }

    /// Pretty JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_default()
    }

    /// The metrics as a text table, one column per law, warnings below:
    /// every declared metric with its label and precision, then each
    /// obstacle's clearance.
    pub fn to_table(&self) -> String {
        let mut rows: Vec<(String, Vec<String>)> = LawMetrics::METRICS
            .iter()
            .map(|d| {
                (
                    d.label.to_owned(),
                    self.laws.iter().map(|m| d.show(m)).collect(),
                )
            })
            .collect();
        let n_obstacles = self.laws.first().map_or(0, |m| m.obstacles.len());
        for i in 0..n_obstacles {
            for d in ObstacleClearance::METRICS {
                rows.push((
                    format!("obstacle {i} {}", d.label),
                    self.laws
                        .iter()
                        .map(|m| {
                            m.obstacles
                                .get(i)
                                .map_or_else(|| "—".to_owned(), |o| d.show(o))
                        })
                        .collect(),
                ));
            }
        }

        let label_w = rows
            .iter()
            .map(|(l, _)| l.chars().count())
            .max()
            .unwrap_or(0);
        let col_w: Vec<usize> = (0..self.laws.len())
            .map(|i| {
                rows.iter()
                    .map(|(_, c)| c[i].chars().count())
                    .chain([self.laws[i].law.chars().count()])
                    .max()
                    .unwrap_or(0)
            })
            .collect();
        let mut out = String::new();
        let _ = writeln!(out, "scenario {}", self.scenario);
        let _ = write!(out, "{:label_w$}", "");
        for (m, w) in self.laws.iter().zip(&col_w) {
            let _ = write!(out, "  {:>w$}", m.law);
        }
        out.push('\n');
        for (label, cells) in &rows {
            let pad = label_w - label.chars().count();
            let _ = write!(out, "{label}{:pad$}", "");
            for (c, w) in cells.iter().zip(&col_w) {
                let _ = write!(out, "  {c:>w$}");
            }
            out.push('\n');
        }
        if self.warnings.is_empty() {
            out.push_str("no feasibility warnings\n");
        }
        for w in &self.warnings {
            let _ = writeln!(out, "WARNING: {}", w.message);
        }
        out
    }
}

/// The CSV header of the time series.
pub const CSV_HEADER: &str = "t,law,x,y,heading,turn_rate,target_x,target_y,radial_error";

/// Writes the recorded time series as CSV: the provenance comment (the
/// run's, e.g. [`RunReport::provenance`]), the header, then one row per law
/// per step (step-major), floats in shortest round-trip form.
pub fn write_csv(world: &World, provenance: &Provenance, out: &mut impl Write) -> io::Result<()> {
    let s = world.scenario();
    writeln!(out, "{}", provenance.comment_line(&s.name))?;
    writeln!(out, "{CSV_HEADER}")?;
    let flights = world.flights();
    let n = flights.iter().map(|f| f.series().len()).max().unwrap_or(0);
    for k in 0..n {
        for f in flights {
            if let Some(x) = f.series().get(k) {
                writeln!(
                    out,
                    "{:?},{},{:?},{:?},{:?},{:?},{:?},{:?},{:?}",
                    x.t,
                    f.name(),
                    x.position.x,
                    x.position.y,
                    x.heading,
                    x.turn_rate,
                    x.target.x,
                    x.target.y,
                    x.radial_error
                )?;
            }
        }
    }
    Ok(())
}
