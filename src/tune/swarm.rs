//! A particle swarm over a box (Kennedy & Eberhart, with the constriction
//! constants of Clerc's standard PSO, the ones argmin's `ParticleSwarm`
//! uses): particle `k` at `x_k` with velocity `v_k` moves by
//!
//! ```text
//! v_k ← ω v_k + c₁ r₁ ∘ (p_k − x_k) + c₂ r₂ ∘ (g_k − x_k),   x_k ← clamp(x_k + v_k)
//! ```
//!
//! with `ω = 1/(2 ln 2)`, `c₁ = c₂ = ½ + ln 2`, `r₁, r₂` uniform in
//! `[0, 1)` per coordinate, `p_k` the particle's own best point and `g_k`
//! its guide (the swarm's best for one objective; for a front, the best
//! point for the particle's own weighting). The caller evaluates each
//! round's positions and picks the bests, so the swarm is only the motion.
//!
//! Why a swarm: the metrics are piecewise constant in the gains (sign flips
//! are counts, a bang-bang command changes by whole steps), so there is no
//! gradient to follow and a simplex (Nelder–Mead) stalls on a plateau; a
//! swarm only compares values.
//!
//! Deterministic: every random number is drawn here, in particle and
//! coordinate order, from a seeded [`SplitMix64`]; nothing depends on how
//! or in what order the caller evaluates.

use crate::sim::SplitMix64;

/// The inertia weight ω.
pub const INERTIA: f64 = 0.721_347_520_444_481_7; // 1 / (2 ln 2)
/// The pull towards a particle's own best, c₁.
pub const COGNITIVE: f64 = 1.193_147_180_559_945_3; // 0.5 + ln 2
/// The pull towards the guide, c₂.
pub const SOCIAL: f64 = COGNITIVE;

/// The particles' positions and velocities in a box.
#[derive(Clone, Debug)]
pub struct Swarm {
    bounds: Vec<[f64; 2]>,
    x: Vec<Vec<f64>>,
    v: Vec<Vec<f64>>,
    rng: SplitMix64,
}

impl Swarm {
    /// `particles` particles uniform in the box `bounds` (`[lo, hi]` per
    /// coordinate), velocities uniform in `±(hi − lo)`, drawn from `seed`.
    pub fn new(bounds: &[[f64; 2]], particles: usize, seed: u64) -> Self {
        let mut rng = SplitMix64::new(seed ^ 0x7A5E_5A12_0B5E_55ED);
        let mut x = Vec::with_capacity(particles);
        let mut v = Vec::with_capacity(particles);
        for _ in 0..particles {
            x.push(bounds.iter().map(|&[lo, hi]| rng.uniform(lo, hi)).collect());
            v.push(
                bounds
                    .iter()
                    .map(|&[lo, hi]| rng.uniform(-(hi - lo), hi - lo))
                    .collect(),
            );
        }
        Self {
            bounds: bounds.to_vec(),
            x,
            v,
            rng,
        }
    }

    /// Where the particles are now, to be evaluated.
    pub fn positions(&self) -> &[Vec<f64>] {
        &self.x
    }

    /// One move: particle `k` pulled towards `own_best[k]` and `guide[k]`.
    pub fn step(&mut self, own_best: &[&[f64]], guide: &[&[f64]]) {
        for k in 0..self.x.len() {
            for (j, &[lo, hi]) in self.bounds.iter().enumerate() {
                let x = self.x[k][j];
                let r1 = self.rng.unit();
                let r2 = self.rng.unit();
                let v = INERTIA * self.v[k][j]
                    + COGNITIVE * r1 * (own_best[k][j] - x)
                    + SOCIAL * r2 * (guide[k][j] - x);
                self.v[k][j] = v;
                self.x[k][j] = (x + v).clamp(lo, hi);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constants_are_clercs() {
        assert_eq!(INERTIA, 1.0 / (2.0 * 2f64.ln()));
        assert_eq!(COGNITIVE, 0.5 + 2f64.ln());
    }

    /// The swarm alone finds the minimum of a bowl, and stays in its box.
    #[test]
    fn finds_a_bowls_minimum_in_the_box() {
        let bounds = [[-5.0, 5.0], [0.0, 10.0]];
        let f = |x: &[f64]| (x[0] - 1.5).powi(2) + (x[1] - 7.0).powi(2);
        let mut s = Swarm::new(&bounds, 12, 3);
        let mut own: Vec<(f64, Vec<f64>)> = vec![(f64::INFINITY, Vec::new()); 12];
        let mut best = (f64::INFINITY, Vec::new());
        for _ in 0..40 {
            for (k, x) in s.positions().iter().enumerate() {
                assert!(
                    x.iter()
                        .zip(&bounds)
                        .all(|(v, b)| (b[0]..=b[1]).contains(v))
                );
                let c = f(x);
                if c < own[k].0 {
                    own[k] = (c, x.clone());
                }
                if c < best.0 {
                    best = (c, x.clone());
                }
            }
            let own_best: Vec<&[f64]> = own.iter().map(|o| o.1.as_slice()).collect();
            let guide = vec![best.1.as_slice(); 12];
            s.step(&own_best, &guide);
        }
        assert!(best.0 < 1e-6, "best {best:?}");
    }
}
