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
use std::collections::VecDeque;
use std::f64::consts::TAU;

use glam::DVec2;

use crate::decl::{At, Decl, Fields, Invalid, Node, Rule, fmt_num};
use crate::field::path::PathGeometry;
use crate::field::{Orbit, wrap_angle};

use super::metrics::LawMetrics;
use super::scenario::Scenario;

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
    #[field(unit("s"), rule(Positive))]
    pub period_s: f64,
    /// Probability that one message to one neighbour is lost.
    #[field(rule(Within(0.0, 1.0)))]
    pub loss: f64,
    /// How long after its send time a message arrives.
    #[field(unit("s"), rule(NonNegative))]
    pub delay_s: f64,
    /// News older than this (from its send time) is dropped (Paparazzi: 1.5 s).
    #[field(unit("s"), rule(Positive))]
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
    #[field(rule(Whole(1.0, MAX_VEHICLES as f64)))]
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
        absent("r/8 (the DCF flight's k = 10 m/rad at R = 80 m, scaled)")
    )]
    pub gain: Option<f64>,
    /// k_v of the speed method: the airspeed drops by this share of v per radian of lead.
    #[field(rule(NonNegative))]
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

/// `ς`: +1 for `ccw`, −1 for `cw`.
pub fn along_sign(orbit: Orbit) -> f64 {
    match orbit {
        Orbit::Ccw => 1.0,
        Orbit::Cw => -1.0,
    }
}

/// One directed link: `receiver` hears `sender` and wants to lead it by
/// `lead` (σ_ij, radians).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Link {
    /// Vehicle i, who uses the news.
    pub receiver: usize,
    /// Vehicle j, who sends it.
    pub sender: usize,
    /// σ_ij.
    pub lead: f64,
}

/// The graph's links: ring, all, or the explicit edges (each edge both
/// ways), receiver-major.
pub fn links(spec: &FormationSpec) -> Vec<Link> {
    let n = spec.vehicles as usize;
    let step = TAU / n as f64;
    let mut out = Vec::new();
    match spec.graph {
        Graph::Ring => {
            for i in 0..n {
                let prev = (i + n - 1) % n;
                let next = (i + 1) % n;
                if n >= 2 {
                    out.push(Link {
                        receiver: i,
                        sender: prev,
                        lead: step,
                    });
                }
                if n >= 3 {
                    out.push(Link {
                        receiver: i,
                        sender: next,
                        lead: -step,
                    });
                }
            }
        }
        Graph::All => {
            for i in 0..n {
                for j in (0..n).filter(|&j| j != i) {
                    out.push(Link {
                        receiver: i,
                        sender: j,
                        lead: wrap_angle(step * (i as f64 - j as f64)),
                    });
                }
            }
        }
        Graph::Edges => {
            for e in &spec.edges {
                let (a, b) = (e.from as usize, e.to as usize);
                out.push(Link {
                    receiver: a,
                    sender: b,
                    lead: e.lead_rad,
                });
                out.push(Link {
                    receiver: b,
                    sender: a,
                    lead: -e.lead_rad,
                });
            }
            out.sort_by_key(|l| (l.receiver, l.sender));
        }
    }
    out
}

/// The graph's edges, each once (`i < j` in order for ring and all; as
/// listed for explicit ones): `(i, j, σ_ij)`, the pairs the metrics and the CSV
/// report `e_ij` for.
pub fn edges(spec: &FormationSpec) -> Vec<Link> {
    match spec.graph {
        Graph::Edges => spec
            .edges
            .iter()
            .map(|e| Link {
                receiver: e.from as usize,
                sender: e.to as usize,
                lead: e.lead_rad,
            })
            .collect(),
        _ => {
            let mut seen = Vec::new();
            for l in links(spec) {
                let key = (l.receiver.min(l.sender), l.receiver.max(l.sender));
                if !seen.iter().any(|s: &Link| (s.receiver, s.sender) == key) {
                    seen.push(if l.receiver < l.sender {
                        l
                    } else {
                        Link {
                            receiver: l.sender,
                            sender: l.receiver,
                            lead: wrap_angle(-l.lead),
                        }
                    });
                }
            }
            seen.sort_by_key(|l| (l.receiver, l.sender));
            seen
        }
    }
}

/// What a formation in flight needs to know, from the scenario, once.
#[derive(Clone, Debug)]
pub struct Plan {
    /// N.
    pub vehicles: usize,
    /// The directed links (receiver-major).
    pub links: Vec<Link>,
    /// The edges, each once, for the metrics.
    pub edges: Vec<Link>,
    /// The method.
    pub method: Method,
    /// The radius method's k (length per radian).
    pub gain: f64,
    /// The speed method's k_v (per radian).
    pub speed_gain: f64,
    /// The path's radius r (circles), for the radius method.
    pub radius: f64,
    /// `[r_lo, r_hi]`.
    pub radius_limits: DVec2,
    /// The airspeed v.
    pub speed: f64,
    /// `[v_lo, v_hi]`.
    pub speed_limits: DVec2,
    /// Whether news is extrapolated.
    pub extrapolate: bool,
    /// The phase rate along the motion at v on the path: `2π v / length`.
    pub nominal_rate: f64,
    /// ς.
    pub sign: f64,
    /// The radio.
    pub radio: RadioSpec,
    /// The tolerance of `formation_time_s`, radians.
    pub tolerance: f64,
}

impl Plan {
    /// The plan of `s`'s formation, when it has more than one vehicle; the
    /// path's geometry gives the length (phases off circles).
    pub fn of(s: &Scenario, geometry: &PathGeometry) -> Option<Self> {
        let spec = s.formation.as_ref().filter(|f| f.vehicles > 1)?;
        let v = s.vehicle.speed;
        let circle = geometry.path().circle_radius();
        let r = circle.unwrap_or_else(|| 0.5 * geometry.size().unwrap_or(1.0));
        let length = circle.map_or_else(|| geometry.length().unwrap_or(TAU * r), |r| TAU * r);
        let r_min = s.vehicle.min_turn_radius();
        Some(Self {
            vehicles: spec.vehicles as usize,
            links: links(spec),
            edges: edges(spec),
            method: spec.method,
            gain: spec.gain.unwrap_or(r / 8.0),
            speed_gain: spec.speed_gain,
            radius: r,
            radius_limits: spec
                .radius_limits
                .unwrap_or(DVec2::new((1.05 * r_min).max(0.5 * r), 1.5 * r)),
            speed: v,
            speed_limits: spec.speed_limits.unwrap_or(DVec2::new(0.8 * v, 1.2 * v)),
            extrapolate: spec.extrapolate,
            nominal_rate: TAU * v / length,
            sign: along_sign(s.guidance.orbit),
            radio: spec.radio,
            tolerance: spec.phase_tolerance_rad,
        })
    }

    /// `λ = ς ϑ` of a vehicle at `d = p − c`: `ϑ = atan2(d)` on a circle,
    /// `2π ×` the arclength fraction elsewhere (0 where the projection
    /// fails, which a closed path's does not).
    pub fn phase(&self, geometry: &PathGeometry, d: DVec2) -> f64 {
        let theta = if geometry.path().circle_radius().is_some() {
            d.y.atan2(d.x)
        } else {
            geometry.phase(d).unwrap_or(0.0)
        };
        self.sign * theta
    }
}

/// Whether message `index` from `sender` to `receiver` is lost: a
/// counter-based draw keyed by (seed, sender, receiver, index), so every
/// law (and every run) sees the same losses.
pub fn lost(seed: u64, sender: usize, receiver: usize, index: u64, loss: f64) -> bool {
    fn mix(mut z: u64) -> u64 {
        z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    let mut h = mix(seed);
    h = mix(h ^ sender as u64);
    h = mix(h ^ receiver as u64);
    h = mix(h ^ index);
    let u = (h >> 11) as f64 * (1.0 / (1u64 << 53) as f64);
    u < loss
}

/// One message: a phase and when it was measured and sent.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct News {
    /// The sender's phase λ_j at the send time.
    pub phase: f64,
    /// The send time.
    pub sent_s: f64,
}

/// One link's radio state: messages on their way, the latest arrived.
#[derive(Clone, Debug)]
struct Channel {
    in_flight: VecDeque<News>,
    latest: Option<News>,
}

/// What one vehicle flies this step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Command {
    /// `Σ_j e_ij` over the neighbours with fresh news (radians).
    pub correction: f64,
    /// The radius flown (radius method; the path's r otherwise).
    pub radius: f64,
    /// The airspeed flown (speed method; v otherwise).
    pub speed: f64,
}

/// One law's formation in flight: the radio and each vehicle's command.
#[derive(Clone, Debug)]
pub struct Coordinator {
    channels: Vec<Channel>,
    next_broadcast: u64,
    commands: Vec<Command>,
}

impl Coordinator {
    /// A formation of `plan.vehicles`, nothing sent yet.
    pub fn new(plan: &Plan) -> Self {
        Self {
            channels: plan
                .links
                .iter()
                .map(|_| Channel {
                    // Room for the messages of one delay, but never more
                    // than a few pages up front: a delay of 1e9 s asked for
                    // 80 GB here (the queue grows if it must).
                    in_flight: VecDeque::with_capacity(
                        ((plan.radio.delay_s / plan.radio.period_s).ceil() as usize)
                            .saturating_add(2)
                            .min(256),
                    ),
                    latest: None,
                })
                .collect(),
            next_broadcast: 0,
            commands: vec![
                Command {
                    correction: 0.0,
                    radius: plan.radius,
                    speed: plan.speed,
                };
                plan.vehicles
            ],
        }
    }

    /// At time `t` with the vehicles' phases `phases` (as each vehicle
    /// sees itself): broadcast if one is due, deliver what has arrived,
    /// and compute each vehicle's command.
    pub fn update(&mut self, plan: &Plan, t: f64, phases: &[f64]) {
        let radio = &plan.radio;
        // A broadcast is due once t reaches its time (a hair of slack so
        // that 0.1 + 0.1 counts as 0.2).
        let slack = 1e-9 * radio.period_s;
        if self.next_broadcast as f64 * radio.period_s <= t + slack {
            let index = ((t + slack) / radio.period_s).floor() as u64;
            for (link, ch) in plan.links.iter().zip(&mut self.channels) {
                if !lost(radio.seed, link.sender, link.receiver, index, radio.loss) {
                    ch.in_flight.push_back(News {
                        phase: phases[link.sender],
                        sent_s: t,
                    });
                }
            }
            self.next_broadcast = index + 1;
        }
        let due = t + 1e-9 * radio.period_s.max(radio.delay_s);
        for ch in &mut self.channels {
            while let Some(n) = ch.in_flight.front().copied() {
                if n.sent_s + radio.delay_s > due {
                    break;
                }
                ch.latest = Some(n);
                ch.in_flight.pop_front();
            }
        }
        for c in &mut self.commands {
            c.correction = 0.0;
        }
        for (link, ch) in plan.links.iter().zip(&self.channels) {
            let Some(news) = ch.latest else { continue };
            let age = t - news.sent_s;
            if age > radio.timeout_s {
                continue;
            }
            let guess = if plan.extrapolate {
                news.phase + age * plan.nominal_rate
            } else {
                news.phase
            };
            self.commands[link.receiver].correction +=
                wrap_angle(phases[link.receiver] - guess - link.lead);
        }
        for c in &mut self.commands {
            match plan.method {
                Method::Radius => {
                    c.radius = (plan.radius + plan.gain * c.correction)
                        .clamp(plan.radius_limits.x, plan.radius_limits.y);
                }
                Method::Speed => {
                    c.speed = (plan.speed * (1.0 - plan.speed_gain * c.correction))
                        .clamp(plan.speed_limits.x, plan.speed_limits.y);
                }
            }
        }
    }

    /// Each vehicle's command after the last [`Coordinator::update`].
    pub fn commands(&self) -> &[Command] {
        &self.commands
    }

    /// The age of the latest news on each link at `t` (`None`: none yet),
    /// in [`Plan::links`] order.
    pub fn news_ages(&self, t: f64) -> impl Iterator<Item = Option<f64>> + '_ {
        self.channels
            .iter()
            .map(move |c| c.latest.map(|n| t - n.sent_s))
    }
}

crate::decl::metrics! {
    /// A formation's metrics (maths §12; JSON `laws[i].formation`).
    #[derive(Clone, Debug, PartialEq)]
    pub struct FormationMetrics {
        /// The number of vehicles.
        vehicles_count: u64,
        ---
        /// The first t from which every true |e_ij| stays within the tolerance for one orbit.
        formation_time_s: "formation time (s)", "s", 1, "the spacing never held within the tolerance for one orbit", sweeps: true,
        /// RMS of every edge's true e_ij over the steady window, degrees.
        steady_phase_rms_deg: "steady phase rms (°)", "deg", 2, "the steady window has not started", sweeps: true,
        /// The largest true |e_ij| over the steady window, degrees.
        steady_phase_max_deg: "steady phase max (°)", "deg", 2, "the steady window has not started", sweeps: true,
        /// The least distance between two vehicles of the formation over the run.
        min_separation: "min separation", "length", 3, "no step flown", sweeps: true,
        ---
        /// Whether the vehicles' cyclic order at the end matches the graph's.
        order_ok: bool,
        /// Each vehicle's metrics of maths §7 (e from the path).
        vehicles: Vec<LawMetrics>,
    }
}

/// The formation's measurements, accumulated one step at a time with the
/// true phases.
#[derive(Clone, Debug)]
pub struct FormationAccumulator {
    orbit_steps: u64,
    steady_start_k: u64,
    dt_s: f64,
    k: u64,
    candidate: Option<(u64, u64)>,
    formed_k: Option<u64>,
    steady_sum_sq: f64,
    steady_count: u64,
    steady_max: f64,
    min_separation: f64,
    last_phases: Vec<f64>,
}

impl FormationAccumulator {
    /// Empty; `orbit_steps` is §7's `m`, `steady_start_k` the window's
    /// first sample.
    pub fn new(vehicles: usize, orbit_steps: u64, steady_start_k: u64, dt_s: f64) -> Self {
        Self {
            orbit_steps,
            steady_start_k,
            dt_s,
            k: 0,
            candidate: None,
            formed_k: None,
            steady_sum_sq: 0.0,
            steady_count: 0,
            steady_max: 0.0,
            min_separation: f64::INFINITY,
            last_phases: vec![0.0; vehicles],
        }
    }

    /// Sample `k` (the next): the true phases and the positions.
    pub fn push(&mut self, plan: &Plan, phases: &[f64], positions: &[DVec2]) {
        self.k += 1;
        let k = self.k;
        let mut all_in = true;
        for e in &plan.edges {
            let err = edge_error(phases, e).abs();
            all_in &= err <= plan.tolerance;
            if k >= self.steady_start_k {
                let deg = err.to_degrees();
                self.steady_sum_sq += deg * deg;
                self.steady_count += 1;
                self.steady_max = self.steady_max.max(deg);
            }
        }
        if self.formed_k.is_none() {
            if all_in {
                let (start, count) = self.candidate.get_or_insert((k, 0));
                *count += 1;
                if *count > self.orbit_steps {
                    self.formed_k = Some(*start);
                }
            } else {
                self.candidate = None;
            }
        }
        for (i, a) in positions.iter().enumerate() {
            for b in &positions[i + 1..] {
                self.min_separation = self.min_separation.min(a.distance(*b));
            }
        }
        self.last_phases.copy_from_slice(phases);
    }

    /// The metrics so far, with each vehicle's §7 metrics.
    pub fn report(&self, plan: &Plan, vehicles: Vec<LawMetrics>) -> FormationMetrics {
        let steady = self.steady_count > 0;
        FormationMetrics {
            vehicles_count: plan.vehicles as u64,
            formation_time_s: self.formed_k.map(|k| k as f64 * self.dt_s),
            steady_phase_rms_deg: steady
                .then(|| (self.steady_sum_sq / self.steady_count as f64).sqrt()),
            steady_phase_max_deg: steady.then_some(self.steady_max),
            min_separation: (self.k > 0).then_some(self.min_separation),
            order_ok: order_ok(plan, &self.last_phases),
            vehicles,
        }
    }
}

/// `e_ij = wrap(λ_i − λ_j − σ_ij)` of one edge with true phases.
pub fn edge_error(phases: &[f64], e: &Link) -> f64 {
    wrap_angle(phases[e.receiver] - phases[e.sender] - e.lead)
}

/// Whether the vehicles' cyclic order along the motion matches the one
/// the graph's leads ask for, in each connected group of the graph (a
/// group of one or two has a single cyclic order).
pub fn order_ok(plan: &Plan, phases: &[f64]) -> bool {
    let n = plan.vehicles;
    // Desired phases by walking the graph: λ_j = λ_i − σ_ij.
    let mut desired: Vec<Option<f64>> = vec![None; n];
    let mut groups: Vec<Vec<usize>> = Vec::new();
    for root in 0..n {
        if desired[root].is_some() {
            continue;
        }
        desired[root] = Some(0.0);
        let mut group = vec![root];
        let mut at = 0;
        while at < group.len() {
            let i = group[at];
            at += 1;
            let di = desired[i].unwrap_or(0.0);
            for l in plan.links.iter().filter(|l| l.receiver == i) {
                if desired[l.sender].is_none() {
                    desired[l.sender] = Some(di - l.lead);
                    group.push(l.sender);
                }
            }
        }
        groups.push(group);
    }
    groups.iter().filter(|g| g.len() >= 3).all(|g| {
        let reference = g[0];
        let by = |key: &dyn Fn(usize) -> f64| {
            let mut v = g.clone();
            v.sort_by(|&a, &b| key(a).total_cmp(&key(b)));
            v
        };
        let actual = by(&|i| (phases[i] - phases[reference]).rem_euclid(TAU));
        let want = by(&|i| {
            (desired[i].unwrap_or(0.0) - desired[reference].unwrap_or(0.0)).rem_euclid(TAU)
        });
        actual == want
    })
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
