//! What the guidance believes about the target (maths §6.3): the truth, or a
//! delayed and noisy estimate of it (a sensor model for Monte Carlo studies). The metrics
//! always use the truth.
//!
//! Noise is Gaussian, drawn from a seeded generator (SplitMix64 with
//! Box–Muller): the same seed gives the same numbers on every machine.

use glam::DVec2;

use crate::field::TargetState;

use super::target::TargetTrack;

/// A delayed, noisy view of the target (`[estimate]`).
#[derive(
    Clone,
    Copy,
    Debug,
    PartialEq,
    Default,
    serde::Serialize,
    serde::Deserialize,
    crate::decl::Fields,
)]
#[serde(deny_unknown_fields, default)]
pub struct EstimateConfig {
    /// Standard deviation of the position error, per axis.
    #[field(unit("length"), rule(NonNegative))]
    pub position_noise: f64,
    /// Standard deviation of the velocity error, per axis.
    #[field(unit("length/s"), rule(NonNegative))]
    pub velocity_noise: f64,
    /// The estimate is of the target as it was this long ago.
    #[field(unit("s"), rule(NonNegative))]
    pub delay_s: f64,
    /// Seed of the noise.
    pub seed: u64,
}

/// A small, fast, seedable generator (SplitMix64).
#[derive(Clone, Debug)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// A generator from `seed`.
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `[0, 1)`.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform in `[lo, hi)`.
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    /// Two independent standard normal numbers (Box–Muller).
    pub fn normal_pair(&mut self) -> DVec2 {
        let u1 = 1.0 - self.unit(); // (0, 1]: ln is finite
        let u2 = self.unit();
        let r = (-2.0 * u1.ln()).sqrt();
        r * DVec2::from_angle(std::f64::consts::TAU * u2)
    }
}

/// The estimator a world runs.
#[derive(Clone, Debug)]
pub(crate) struct Estimator {
    config: EstimateConfig,
    rng: SplitMix64,
}

impl Estimator {
    pub fn new(config: EstimateConfig) -> Self {
        Self {
            config,
            rng: SplitMix64::new(config.seed),
        }
    }

    /// The estimate at time `t` (one draw per call, shared by every vehicle).
    pub fn estimate(&mut self, track: &TargetTrack, t: f64) -> TargetState {
        let truth = track.state_at((t - self.config.delay_s).max(0.0));
        let dp = self.rng.normal_pair() * self.config.position_noise;
        let dv = self.rng.normal_pair() * self.config.velocity_noise;
        TargetState {
            position: truth.position + dp,
            velocity: truth.velocity + dv,
        }
    }
}
