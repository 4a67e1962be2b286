//! What `circumnav run` prints and writes: the metrics table, the JSON
//! report, and the CSV time series, each with its provenance.

use std::fmt::Write as _;
use std::io::{self, Write};

use serde::Serialize;
use sha2::{Digest, Sha256};

use crate::decl::Metrics as _;
use crate::sim::formation::FormationMetrics;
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
    pub laws: Vec<LawReport>,
    /// Build and scenario.
    pub provenance: Provenance,
}

/// One law's report: its §7 metrics (in a formation, vehicle 0's), and
/// its formation's (maths §12) when it flies one.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LawReport {
    /// The metrics of maths §7.
    #[serde(flatten)]
    pub metrics: LawMetrics,
    /// The formation's metrics, with every vehicle's (absent: one vehicle).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub formation: Option<FormationMetrics>,
    /// A sweep point's basin (its `[basin]` table; absent elsewhere).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub basin: Option<crate::sim::basin::BasinMetrics>,
}

impl std::ops::Deref for LawReport {
    type Target = LawMetrics;
    fn deref(&self) -> &LawMetrics {
        &self.metrics
    }
}

/// Each law's report of a world: its metrics and its formation's.
pub fn law_reports(world: &World) -> Vec<LawReport> {
    world
        .metrics()
        .into_iter()
        .enumerate()
        .map(|(i, metrics)| LawReport {
            metrics,
            formation: world.formation_metrics(i),
            basin: None,
        })
        .collect()
}

impl RunReport {
    /// The report of a world that has flown.
    pub fn new(world: &World) -> Self {
        let s = world.scenario();
        Self {
            scenario: s.name.clone(),
            warnings: feasibility_warnings(s),
            laws: law_reports(world),
            provenance: Provenance::of(s),
        }
    }

    /// Pretty JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_default()
    }

    /// The metrics as a text table, one column per law, warnings below:
    /// every declared metric with its label and precision, then each
    /// obstacle's clearance; in a formation, vehicle 0's figures, then the
    /// formation's, then each vehicle's tracking figures.
    pub fn to_table(&self) -> String {
        let mut rows: Vec<(String, Vec<String>)> = LawMetrics::METRICS
            .iter()
            .map(|d| {
                (
                    d.label.to_owned(),
                    self.laws.iter().map(|m| d.show(&m.metrics)).collect(),
                )
            })
            .collect();
        if self.laws.iter().any(|l| l.formation.is_some()) {
            rows.extend(self.formation_rows());
        }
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
        if let Some(f) = self.laws.iter().find_map(|l| l.formation.as_ref()) {
            let _ = writeln!(
                out,
                "formation of {} vehicles per law (figures above: vehicle 0's)",
                f.vehicles_count
            );
        }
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

impl RunReport {
    /// The text table's formation rows: the formation's metrics, whether
    /// the order held, then each vehicle's convergence and steady error.
    fn formation_rows(&self) -> Vec<(String, Vec<String>)> {
        let cell = |l: &LawReport, f: &dyn Fn(&FormationMetrics) -> String| {
            l.formation.as_ref().map_or_else(|| "—".to_owned(), f)
        };
        let mut rows: Vec<(String, Vec<String>)> = FormationMetrics::METRICS
            .iter()
            .map(|d| {
                (
                    d.label.to_owned(),
                    self.laws.iter().map(|l| cell(l, &|f| d.show(f))).collect(),
                )
            })
            .collect();
        rows.push((
            "order ok".to_owned(),
            self.laws
                .iter()
                .map(|l| cell(l, &|f| if f.order_ok { "yes" } else { "NO" }.to_owned()))
                .collect(),
        ));
        let n = self
            .laws
            .iter()
            .filter_map(|l| l.formation.as_ref())
            .map(|f| f.vehicles.len())
            .max()
            .unwrap_or(0);
        let picked: Vec<_> = LawMetrics::METRICS
            .iter()
            .filter(|d| matches!(d.key, "convergence_time_s" | "steady_rms_error"))
            .collect();
        for i in 0..n {
            for d in &picked {
                rows.push((
                    format!("vehicle {i} {}", d.label),
                    self.laws
                        .iter()
                        .map(|l| {
                            cell(l, &|f| {
                                f.vehicles
                                    .get(i)
                                    .map_or_else(|| "—".to_owned(), |m| d.show(m))
                            })
                        })
                        .collect(),
                ));
            }
        }
        rows
    }
}

/// The CSV header of the time series.
pub const CSV_HEADER: &str = "t,law,x,y,heading,turn_rate,target_x,target_y,radial_error";

/// Writes the recorded time series as CSV: the provenance comment (the
/// run's, e.g. [`RunReport::provenance`]), the header, then one row per law
/// per step (step-major), floats in shortest round-trip form. A formation
/// writes [`write_formation_csv`]'s rows instead.
pub fn write_csv(world: &World, provenance: &Provenance, out: &mut impl Write) -> io::Result<()> {
    let s = world.scenario();
    if world.formation_plan().is_some() {
        return write_formation_csv(world, provenance, out);
    }
    writeln!(out, "{}", provenance.comment_line(&s.name))?;
    let flights = world.flights();
    // gvf-blend's weight gets a column of its own only where it flies, so
    // the other scenarios' files stay as they were.
    let blends = flights
        .iter()
        .any(|f| f.law().builtin() == Some(crate::field::LawKind::GvfBlend));
    if blends {
        writeln!(out, "{CSV_HEADER},blend_weight")?;
    } else {
        writeln!(out, "{CSV_HEADER}")?;
    }
    let n = flights.iter().map(|f| f.series().len()).max().unwrap_or(0);
    for k in 0..n {
        for f in flights {
            if let Some(x) = f.series().get(k) {
                write!(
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
                if blends {
                    match x.blend_weight {
                        Some(w) => writeln!(out, ",{w:?}")?,
                        None => writeln!(out, ",")?,
                    }
                } else {
                    writeln!(out)?;
                }
            }
        }
    }
    Ok(())
}

/// The CSV header of a formation's time series, for `edges` (each edge's
/// `(i, j)`): [`CSV_HEADER`] with the vehicle's index after the law, then
/// its phase, correction (degrees), radius and speed flown, then each
/// edge's true phase error `e_ij` (degrees).
pub fn formation_csv_header(edges: &[(usize, usize)]) -> String {
    let mut h = String::from(
        "t,law,vehicle,x,y,heading,turn_rate,target_x,target_y,radial_error,\
         phase_deg,correction_deg,radius,speed",
    );
    for (i, j) in edges {
        let _ = write!(h, ",e_{i}_{j}_deg");
    }
    h
}

/// Writes a formation's recorded time series: the provenance comment, the
/// header ([`formation_csv_header`]), then one row per step per law per
/// vehicle (step-major, then law, then vehicle), each with the law's edge
/// errors at that step.
pub fn write_formation_csv(
    world: &World,
    provenance: &Provenance,
    out: &mut impl Write,
) -> io::Result<()> {
    let s = world.scenario();
    writeln!(out, "{}", provenance.comment_line(&s.name))?;
    let edges: Vec<(usize, usize)> = world
        .formation_edges()
        .iter()
        .map(|e| (e.receiver, e.sender))
        .collect();
    writeln!(out, "{}", formation_csv_header(&edges))?;
    let laws = s
        .laws
        .len()
        .max(world.flights().len() / world.vehicles_per_law().max(1));
    let series: Vec<_> = (0..laws).map(|l| world.formation_series(l)).collect();
    let n = world
        .flights()
        .iter()
        .map(|f| f.series().len())
        .max()
        .unwrap_or(0);
    for k in 0..n {
        for (law, rows) in series.iter().enumerate() {
            let row = rows.get(k);
            for (v, f) in world.law_flights(law).iter().enumerate() {
                let Some(x) = f.series().get(k) else { continue };
                write!(
                    out,
                    "{:?},{},{v},{:?},{:?},{:?},{:?},{:?},{:?},{:?}",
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
                match row.and_then(|r| r.vehicles.get(4 * v..4 * v + 4)) {
                    Some([phase, correction, radius, speed]) => write!(
                        out,
                        ",{:?},{:?},{:?},{:?}",
                        phase.to_degrees(),
                        correction.to_degrees(),
                        radius,
                        speed
                    )?,
                    _ => write!(out, ",,,,")?,
                }
                for i in 0..edges.len() {
                    match row.and_then(|r| r.edges.get(i)) {
                        Some(e) => write!(out, ",{:?}", e.to_degrees())?,
                        None => write!(out, ",")?,
                    }
                }
                writeln!(out)?;
            }
        }
    }
    Ok(())
}
