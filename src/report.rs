//! What `circumnav run` prints and writes: the metrics table, the JSON
//! report, and the CSV time series, each with its provenance.

use std::fmt::Write as _;
use std::io::{self, Write};

use serde::Serialize;
use sha2::{Digest, Sha256};

use crate::sim::{LawMetrics, Scenario, Warning, World, feasibility_warnings};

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

    /// The metrics as a text table, one column per law, warnings below.
    pub fn to_table(&self) -> String {
        let mut rows: Vec<(String, Vec<String>)> = Vec::new();
        let opt = |v: Option<f64>, p: usize| v.map_or("—".to_owned(), |x| format!("{x:.p$}"));
        let num = |v: f64, p: usize| format!("{v:.p$}");
        macro_rules! row {
            ($label:expr, $f:expr) => {
                rows.push(($label.to_owned(), self.laws.iter().map($f).collect()));
            };
        }
        row!("first entry (s)", |m: &LawMetrics| opt(
            m.first_entry_time_s,
            1
        ));
        row!("convergence (s)", |m: &LawMetrics| opt(
            m.convergence_time_s,
            1
        ));
        row!("rms error after conv.", |m: &LawMetrics| opt(
            m.rms_error_after_convergence,
            4
        ));
        row!("max error after conv.", |m: &LawMetrics| opt(
            m.max_error_after_convergence,
            4
        ));
        row!("steady window from (s)", |m: &LawMetrics| num(
            m.steady_window_start_s,
            1
        ));
        row!("steady rms error", |m: &LawMetrics| num(
            m.steady_rms_error,
            4
        ));
        row!("steady max error", |m: &LawMetrics| num(
            m.steady_max_error,
            4
        ));
        row!("turn-rate TV (rad/s²)", |m: &LawMetrics| num(
            m.turn_rate_total_variation_per_s,
            4
        ));
        row!("sign flips (1/s)", |m: &LawMetrics| num(
            m.turn_rate_sign_flips_per_s,
            3
        ));
        row!("saturated fraction", |m: &LawMetrics| num(
            m.saturated_fraction,
            3
        ));
        row!("steady TV (rad/s²)", |m: &LawMetrics| num(
            m.steady_turn_rate_total_variation_per_s,
            4
        ));
        row!("steady sign flips (1/s)", |m: &LawMetrics| num(
            m.steady_turn_rate_sign_flips_per_s,
            3
        ));
        row!("steady saturated frac.", |m: &LawMetrics| num(
            m.steady_saturated_fraction,
            3
        ));
        row!("peak |error|", |m: &LawMetrics| num(m.peak_abs_error, 4));
        row!("path length", |m: &LawMetrics| num(m.path_length, 2));
        if self
            .laws
            .iter()
            .any(|m| m.exact_fallback_fraction.is_some())
        {
            row!("exact fallback frac.", |m: &LawMetrics| opt(
                m.exact_fallback_fraction,
                3
            ));
        }
        let n_obstacles = self.laws.first().map_or(0, |m| m.obstacles.len());
        for i in 0..n_obstacles {
            row!(format!("obstacle {i} min distance"), |m: &LawMetrics| num(
                m.obstacles[i].min_distance,
                3
            ));
            row!(format!("obstacle {i} min / R"), |m: &LawMetrics| num(
                m.obstacles[i].min_distance_over_radius,
                3
            ));
            row!(format!("obstacle {i} time inside (s)"), |m: &LawMetrics| {
                num(m.obstacles[i].time_inside_s, 1)
            });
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
