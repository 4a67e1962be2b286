//! A formation's measurements (maths §12).

use std::f64::consts::TAU;

use glam::DVec2;

use crate::field::wrap_angle;
use crate::sim::metrics::LawMetrics;

use super::*;

/// A formation's metrics (maths §12; JSON `laws[i].formation`).
#[derive(Clone, Debug, PartialEq, serde::Serialize, crate::decl::Metrics)]
pub struct FormationMetrics {
    /// The number of vehicles.
    pub vehicles_count: u64,
    /// The first t from which every true |e_ij| stays within the tolerance for one orbit.
    #[metric(
        label("formation time (s)"),
        unit("s"),
        precision(1),
        null_when("the spacing never held within the tolerance for one orbit"),
        sweeps
    )]
    pub formation_time_s: Option<f64>,
    /// RMS of every edge's true e_ij over the steady window, degrees.
    #[metric(
        label("steady phase rms (°)"),
        unit("deg"),
        precision(2),
        null_when("the steady window has not started"),
        sweeps
    )]
    pub steady_phase_rms_deg: Option<f64>,
    /// The largest true |e_ij| over the steady window, degrees.
    #[metric(
        label("steady phase max (°)"),
        unit("deg"),
        precision(2),
        null_when("the steady window has not started"),
        sweeps
    )]
    pub steady_phase_max_deg: Option<f64>,
    /// The least distance between two vehicles of the formation over the run.
    #[metric(
        label("min separation"),
        unit("length"),
        precision(3),
        null_when("no step flown"),
        sweeps
    )]
    pub min_separation: Option<f64>,
    /// Whether the vehicles' cyclic order at the end matches the graph's.
    pub order_ok: bool,
    /// Each vehicle's metrics of maths §7 (e from the path).
    pub vehicles: Vec<LawMetrics>,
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
pub fn edge_error(phases: &[f64], e: &PhaseLink) -> f64 {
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
