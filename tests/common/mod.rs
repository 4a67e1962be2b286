//! Helpers shared by the integration tests.
#![allow(dead_code)]

use circumnav::presets;
use circumnav::sim::Scenario;

/// A deterministic generator for property tests (SplitMix64).
pub struct Rng(pub u64);

impl Rng {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * ((self.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
    }
}

pub fn preset(name: &str) -> Scenario {
    presets::load_scenario(name)
        .unwrap_or_else(|e| panic!("preset {name}: {e}"))
        .scenario
}

/// Asserts `|a − b| ≤ tol`, printing both.
#[track_caller]
pub fn assert_close(a: f64, b: f64, tol: f64, what: &str) {
    assert!(
        (a - b).abs() <= tol,
        "{what}: {a} vs {b} (|Δ| = {:e} > {tol:e})",
        (a - b).abs()
    );
}
