//! Helpers shared by the integration tests.
#![allow(dead_code)]

pub mod child;
pub mod formation;
pub mod paths;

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

/// Parses scenario TOML written in a test (the file name in errors is the
/// test's tag), panicking with the parser's message.
#[track_caller]
pub fn scenario(text: &str, tag: &str) -> Scenario {
    Scenario::from_toml_str(text, tag, tag).unwrap_or_else(|e| panic!("{tag}: {e}\n{text}"))
}

/// A guidance law that returns the same vector everywhere: a vehicle flying
/// it (with `W = 0`) goes straight along that vector's angle.
pub struct ConstantLaw(pub glam::DVec2);

impl circumnav::field::GuidanceLaw for ConstantLaw {
    fn name(&self) -> &str {
        "constant"
    }

    fn law_vector(
        &self,
        _: &circumnav::field::FieldConfig,
        _: &circumnav::field::TargetState,
        _: glam::DVec2,
    ) -> circumnav::field::LawSample {
        circumnav::field::LawSample {
            vector: self.0,
            exact_fallback: false,
        }
    }
}
