//! Helpers shared by the integration tests.
#![allow(dead_code)]

pub mod child;

use circumnav::presets;
use circumnav::sim::Scenario;

/// A deterministic generator for property tests.
#[allow(unused_imports)]
pub use circumnav::sim::SplitMix64 as Rng;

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
