//! Formations (maths §12): N vehicles fly the same law on the same path,
//! spaced in phase, over a lossy, delayed radio.
//!
//! The scenario's `[formation]` and `[formation.radio]` tables are declared
//! here ([`FormationSpec`], [`RadioSpec`]); [`Plan`] is what a world needs
//! of them (the graph's links, the limits, the nominal phase rate), built
//! once; [`Coordinator`] is one law's formation in flight: its radio and the
//! correction each vehicle flies; [`FormationAccumulator`] measures it
//! ([`FormationMetrics`]). `N = 1` (or no table) is the plain flight, bit for
//! bit.

use crate::choice::Choice as _;
use std::f64::consts::TAU;

use glam::DVec2;

use crate::decl::{At, Decl, Fields, Invalid, Node, Rule, fmt_num};
use crate::field::wrap_angle;

use super::scenario::Scenario;

mod graph;
mod measure;
mod radio;

pub use graph::{PhaseLink, Plan, along_sign, edges, links};
pub use measure::{FormationAccumulator, FormationMetrics, edge_error, order_ok};
pub use radio::{Coordinator, Correction, News, NewsAge, lost};

/// The most vehicles one law's formation may have.
pub const MAX_VEHICLES: u64 = 64;

/// Which vehicles hear which (maths §12).
#[derive(
    Clone,
    Copy,
    Debug,
    PartialEq,
    Eq,
    Hash,
    serde::Serialize,
    serde::Deserialize,
    strum::VariantArray,
    strum::IntoStaticStr,
    strum::EnumString,
    strum::Display,
)]
#[serde(rename_all = "kebab-case")]
#[strum(serialize_all = "kebab-case")]
pub enum Graph {
    /// Each vehicle with its two neighbours in index order.
    Ring,
    /// Every vehicle with every other.
    All,
    /// The edges listed in `[[formation.edges]]`.
    Edges,
}

impl crate::choice::Choice for Graph {}

/// How a vehicle corrects its place (maths §12).
#[derive(
    Clone,
    Copy,
    Debug,
    PartialEq,
    Eq,
    Hash,
    serde::Serialize,
    serde::Deserialize,
    strum::VariantArray,
    strum::IntoStaticStr,
    strum::EnumString,
    strum::Display,
)]
#[serde(rename_all = "kebab-case")]
#[strum(serialize_all = "kebab-case")]
pub enum Method {
    /// De Marina's distributed circular formation: the orbit's radius
    /// (circles only).
    Radius,
    /// The airspeed (any closed path).
    Speed,
}

impl crate::choice::Choice for Method {}

/// One vehicle's start: position and heading (radians; `[x, y, heading_deg]`
/// in the file).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(from = "[f64; 3]", into = "[f64; 3]")]
pub struct Pose {
    /// Start position.
    pub position: DVec2,
    /// Start heading, counter-clockwise from +x.
    pub heading_rad: f64,
}

impl From<[f64; 3]> for Pose {
    fn from([x, y, h]: [f64; 3]) -> Self {
        Self {
            position: DVec2::new(x, y),
            heading_rad: h.to_radians(),
        }
    }
}

impl From<Pose> for [f64; 3] {
    fn from(p: Pose) -> Self {
        [
            p.position.x,
            p.position.y,
            crate::decl::degrees_for_file(p.heading_rad),
        ]
    }
}

/// The explicit starts, `[[x, y, heading_deg], …]`.
impl Node for Vec<Pose> {
    fn check(&self, _: &Decl, at: &str) -> Result<(), Invalid> {
        for (i, p) in self.iter().enumerate() {
            for (j, v) in [p.position.x, p.position.y, p.heading_rad]
                .into_iter()
                .enumerate()
            {
                Rule::Finite
                    .check(v)
                    .map_err(|why| Invalid::new(format!("{at}[{i}][{j}]"), fmt_num(v), why))?;
            }
        }
        Ok(())
    }
    fn kind(&self) -> String {
        "list of `[x, y, heading_deg]`".to_owned()
    }
}

/// One explicit edge of the communication graph (`[[formation.edges]]`):
/// vehicles `from` and `to` hear each other, and `from` should lead `to`
/// by `lead_deg` along the motion (so `to` leads `from` by −`lead_deg`).
#[derive(Clone, Copy, Debug, PartialEq, Default, serde::Serialize, serde::Deserialize, Fields)]
#[serde(deny_unknown_fields)]
pub struct Edge {
    /// The leading vehicle's index.
    #[field(rule(Whole(0.0, 63.0)))]
    pub from: u64,
    /// The other vehicle's index.
    #[field(rule(Whole(0.0, 63.0)))]
    pub to: u64,
    /// The desired lead σ of `from` over `to`, along the motion.
    #[serde(rename = "lead_deg", with = "crate::decl::degrees")]
    #[field(degrees, rule(Between(-360.0, 360.0)))]
    pub lead_rad: f64,
}

/// The formation's radio (`[formation.radio]`): each vehicle broadcasts
/// its phase with its send time; each message to each neighbour may be
/// lost, arrives late, and goes stale.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize, Fields)]
#[serde(deny_unknown_fields, default)]
pub struct RadioSpec {
    /// Time between two broadcasts of a vehicle (Paparazzi: 0.2 s).
    #[field(unit("s"), rule(Positive), slider("radio period (s)", 0.02, 5.0, true))]
    pub period_s: f64,
    /// Probability that one message to one neighbour is lost.
    #[field(rule(Within(0.0, 1.0)), slider("radio loss", 0.0, 1.0, false))]
    pub loss: f64,
    /// How long after its send time a message arrives.
    #[field(
        unit("s"),
        rule(NonNegative),
        slider("radio delay (s)", 0.0, 1.0, false)
    )]
    pub delay_s: f64,
    /// News older than this (from its send time) is dropped (Paparazzi: 1.5 s).
    #[field(
        unit("s"),
        rule(Positive),
        slider("radio timeout (s)", 0.05, 20.0, true)
    )]
    pub timeout_s: f64,
    /// Seed of the losses (the same losses for every law).
    pub seed: u64,
}

impl std::default::Default for RadioSpec {
    fn default() -> Self {
        Self {
            period_s: 0.2,
            loss: 0.0,
            delay_s: 0.0,
            timeout_s: 1.5,
            seed: 0,
        }
    }
}

/// Several vehicles per law on one orbit, spaced in phase (`[formation]`,
/// maths §12).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize, Fields)]
#[serde(deny_unknown_fields, default)]
#[fields(rules = FormationSpec::check_rules)]
pub struct FormationSpec {
    /// How many vehicles fly each law (1: the plain flight).
    #[field(
        rule(Whole(1.0, MAX_VEHICLES as f64)),
        slider("formation vehicles N", 1.0, MAX_VEHICLES as f64, false)
    )]
    pub vehicles: u64,
    /// Which vehicles hear which.
    pub graph: Graph,
    /// The graph's edges, for `graph = "edges"`.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    #[field(absent("none (required for graph = \"edges\")"))]
    pub edges: Vec<Edge>,
    /// How a vehicle corrects its place.
    pub method: Method,
    /// k of the radius method: the orbit widens by k per radian of lead.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[field(
        unit("length"),
        rule(NonNegative),
        absent("r/8 (the DCF flight's k = 10 m/rad at R = 80 m, scaled)"),
        slider("formation gain k", 0.0, 20.0, false)
    )]
    pub gain: Option<f64>,
    /// k_v of the speed method: the airspeed drops by this share of v per radian of lead.
    #[field(rule(NonNegative), slider("formation speed gain k_v", 0.0, 2.0, false))]
    pub speed_gain: f64,
    /// `[lo, hi]` of the radius method's r_i.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[field(
        unit("length"),
        rule(Positive),
        absent("[max(1.05 R_min, 0.5 r), 1.5 r]")
    )]
    pub radius_limits: Option<DVec2>,
    /// `[lo, hi]` of the speed method's v_i.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[field(unit("length/s"), rule(Positive), absent("[0.8 v, 1.2 v]"))]
    pub speed_limits: Option<DVec2>,
    /// Whether news is moved on by its age at the nominal phase rate (false: Paparazzi's).
    pub extrapolate: bool,
    /// `formation_time_s` waits for every phase error within this.
    #[serde(rename = "phase_tolerance_deg", with = "crate::decl::degrees")]
    #[field(degrees, rule(Between(0.0, 180.0)))]
    pub phase_tolerance_rad: f64,
    /// Each vehicle's start, `[x, y, heading_deg]`.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    #[field(absent("the vehicle's start rotated about the target's start by ς 2π i/N"))]
    pub starts: Vec<Pose>,
    /// The radio.
    pub radio: RadioSpec,
}

impl std::default::Default for FormationSpec {
    fn default() -> Self {
        Self {
            vehicles: 1,
            graph: Graph::Ring,
            edges: Vec::new(),
            method: Method::Radius,
            gain: None,
            speed_gain: 0.5,
            radius_limits: None,
            speed_limits: None,
            extrapolate: true,
            phase_tolerance_rad: 5f64.to_radians(),
            starts: Vec::new(),
            radio: RadioSpec::default(),
        }
    }
}

impl FormationSpec {
    fn check_rules(&self, at: &At) -> Result<(), Invalid> {
        let n = self.vehicles;
        for (i, e) in self.edges.iter().enumerate() {
            let item = at.item("edges", i);
            for (key, v) in [("from", e.from), ("to", e.to)] {
                if v >= n {
                    return Err(Invalid::new(
                        item.key(key),
                        v.to_string(),
                        format!(
                            "there is no vehicle {v}: the formation has {n} (0 to {})",
                            n - 1
                        ),
                    ));
                }
            }
            if e.from == e.to {
                return Err(Invalid::new(
                    item.key("to"),
                    e.to.to_string(),
                    "an edge joins two different vehicles",
                ));
            }
        }
        if self.graph == Graph::Edges && self.edges.is_empty() && n > 1 {
            return Err(Invalid::new(
                at.key("edges"),
                "(missing)",
                "graph = \"edges\" needs at least one [[formation.edges]]",
            ));
        }
        if self.graph != Graph::Edges && !self.edges.is_empty() {
            return Err(Invalid::new(
                at.key("edges"),
                format!("{} edges", self.edges.len()),
                format!(
                    "edges are listed, but graph = \"{}\" (set graph = \"edges\" to use them)",
                    self.graph
                ),
            ));
        }
        if !self.starts.is_empty() && self.starts.len() as u64 != n {
            return Err(Invalid::new(
                at.key("starts"),
                format!("{} starts", self.starts.len()),
                format!("must give one [x, y, heading_deg] per vehicle: {n}"),
            ));
        }
        for (key, lim) in [
            ("radius_limits", self.radius_limits),
            ("speed_limits", self.speed_limits),
        ] {
            if let Some(l) = lim.filter(|l| l.x > l.y) {
                return Err(Invalid::new(
                    at.key(key),
                    format!("[{}, {}]", fmt_num(l.x), fmt_num(l.y)),
                    "must be [lo, hi] with lo ≤ hi",
                ));
            }
        }
        super::sanity::check_formation(self, at)
    }
}

impl FormationSpec {
    /// The rules that need the rest of the scenario: a formation needs a
    /// closed path, the radius method a circle. `at` is the table's path.
    pub fn check_in(&self, s: &Scenario, at: &At) -> Result<(), Invalid> {
        if self.vehicles < 2 {
            return Ok(());
        }
        let shape = s.path.kind();
        if shape == crate::field::path::ShapeKind::Line {
            return Err(Invalid::new(
                at.key("vehicles"),
                self.vehicles.to_string(),
                "a formation needs a closed path: a line has no phase",
            ));
        }
        if self.method == Method::Radius && shape != crate::field::path::ShapeKind::Circle {
            return Err(Invalid::new(
                at.key("method"),
                "\"radius\"",
                format!(
                    "the radius method flies circles only, and the path is a {} (use method = \"speed\")",
                    shape.name()
                ),
            ));
        }
        Ok(())
    }

    /// Each vehicle's start: the explicit ones, or the scenario's start
    /// rotated about the target's start by `ς 2π i/N` (heading likewise).
    pub fn starts_in(&self, s: &Scenario, target_start: DVec2) -> Vec<Pose> {
        if !self.starts.is_empty() {
            return self.starts.clone();
        }
        let n = self.vehicles.max(1);
        let sign = along_sign(s.guidance.orbit);
        (0..n)
            .map(|i| {
                let a = sign * TAU * i as f64 / n as f64;
                let rot = DVec2::from_angle(a);
                Pose {
                    position: target_start + rot.rotate(s.vehicle.start - target_start),
                    heading_rad: wrap_angle(s.vehicle.start_heading_rad + a),
                }
            })
            .collect()
    }
}

/// The warning for vehicles of a formation that start at the same point.
pub fn same_start_warning(s: &Scenario) -> Option<String> {
    let spec = s.formation.as_ref().filter(|f| f.vehicles > 1)?;
    let target0 = super::target::TargetTrack::new(&s.target)
        .state_at(0.0)
        .position;
    let starts = spec.starts_in(s, target0);
    let scale = s.vehicle.min_turn_radius().max(1.0);
    for (i, a) in starts.iter().enumerate() {
        for (j, b) in starts.iter().enumerate().skip(i + 1) {
            if a.position.distance(b.position) <= 1e-9 * scale {
                return Some(format!(
                    "formation vehicles {i} and {j} start at the same point ({}, {}): \
                     they collide at once, and their phases cannot be told apart",
                    fmt_num(a.position.x),
                    fmt_num(a.position.y)
                ));
            }
        }
    }
    None
}
