//! Who hears whom: the graph's links and what a world needs of them.

use std::f64::consts::TAU;

use glam::DVec2;

use crate::field::path::PathGeometry;
use crate::field::{Orbit, wrap_angle};
use crate::sim::scenario::Scenario;

use super::*;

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
pub struct PhaseLink {
    /// Vehicle i, who uses the news.
    pub receiver: usize,
    /// Vehicle j, who sends it.
    pub sender: usize,
    /// σ_ij.
    pub lead: f64,
}

/// The graph's links: ring, all, or the explicit edges (each edge both
/// ways), receiver-major.
pub fn links(spec: &FormationSpec) -> Vec<PhaseLink> {
    let n = spec.vehicles as usize;
    let step = TAU / n as f64;
    let mut out = Vec::new();
    match spec.graph {
        Graph::Ring => {
            for i in 0..n {
                let prev = (i + n - 1) % n;
                let next = (i + 1) % n;
                if n >= 2 {
                    out.push(PhaseLink {
                        receiver: i,
                        sender: prev,
                        lead: step,
                    });
                }
                if n >= 3 {
                    out.push(PhaseLink {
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
                    out.push(PhaseLink {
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
                out.push(PhaseLink {
                    receiver: a,
                    sender: b,
                    lead: e.lead_rad,
                });
                out.push(PhaseLink {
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
pub fn edges(spec: &FormationSpec) -> Vec<PhaseLink> {
    match spec.graph {
        Graph::Edges => spec
            .edges
            .iter()
            .map(|e| PhaseLink {
                receiver: e.from as usize,
                sender: e.to as usize,
                lead: e.lead_rad,
            })
            .collect(),
        _ => {
            let mut seen = Vec::new();
            for l in links(spec) {
                let key = (l.receiver.min(l.sender), l.receiver.max(l.sender));
                if !seen
                    .iter()
                    .any(|s: &PhaseLink| (s.receiver, s.sender) == key)
                {
                    seen.push(if l.receiver < l.sender {
                        l
                    } else {
                        PhaseLink {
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
    pub links: Vec<PhaseLink>,
    /// The edges, each once, for the metrics.
    pub edges: Vec<PhaseLink>,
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
