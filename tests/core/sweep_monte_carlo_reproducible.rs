//! Monte Carlo: a `seed` axis flies random target paths with a noisy,
//! delayed estimate; the same seed gives the same numbers, different seeds
//! differ, and the summary reports p5 / p50 / p95 over the seeds.

use std::process::Command;

const SWEEP: &str = r#"
name = "mc"
base = "seed-pulse"
metric = "steady_rms_error"
laws = ["gvf-normalized", "lyapunov"]

[[axes]]
param = "seed"
values = { start = 1, count = 12 }

[random_target]
legs = 4
speed = [0.1, 0.2]
heading_deg = [-180, 180]
duration_s = [20, 60]
"#;

fn run(text: &str, tag: &str) -> (String, String) {
    let dir = std::env::temp_dir().join(format!("circumnav-mc-{}-{tag}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{e}"));
    let file = dir.join("mc.toml");
    std::fs::write(&file, text).unwrap_or_else(|e| panic!("{e}"));
    let csv = dir.join("mc.csv");
    let out = Command::new(env!("CARGO_BIN_EXE_circumnav"))
        .arg("sweep")
        .arg(&file)
        .arg("--csv")
        .arg(&csv)
        .output()
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let body = std::fs::read_to_string(&csv).unwrap_or_else(|e| panic!("{e}"));
    let _ = std::fs::remove_dir_all(&dir);
    (String::from_utf8_lossy(&out.stdout).into_owned(), body)
}

#[test]
fn same_seeds_same_numbers_and_percentiles() {
    let (summary, a) = run(SWEEP, "a");
    let (_, b) = run(SWEEP, "b");
    assert_eq!(a, b, "same seeds, different numbers");
    assert!(summary.contains("p5 / p50 / p95"), "{summary}");
    assert!(summary.contains("steady_rms_error"), "{summary}");
    // The seeds really draw different paths.
    let rows: Vec<&str> = a.lines().skip(2).collect();
    assert_eq!(rows.len(), 24);
    let metric = |r: &str| r.split(',').nth(7).unwrap_or_default().to_owned();
    assert_ne!(
        metric(rows[0]),
        metric(rows[2]),
        "seed 1 and seed 2 fly alike"
    );
}

#[test]
fn a_noisy_delayed_estimate_is_reproducible_and_changes_the_flight() {
    let scenario = |noise: f64| {
        let mut s = circumnav::presets::load_scenario("seed-pulse")
            .unwrap_or_else(|e| panic!("{e}"))
            .scenario;
        s.estimate = Some(circumnav::sim::EstimateConfig {
            position_noise: noise,
            velocity_noise: noise / 10.0,
            delay_s: 1.0,
            seed: 42,
        });
        s
    };
    let fly = |s: &circumnav::sim::Scenario| {
        let mut w = circumnav::sim::World::new(s);
        w.run_to_end();
        format!("{:?}", w.metrics())
    };
    let noisy = scenario(0.5);
    assert_eq!(fly(&noisy), fly(&noisy), "same seed, different numbers");
    let truth = circumnav::presets::load_scenario("seed-pulse")
        .unwrap_or_else(|e| panic!("{e}"))
        .scenario;
    assert_ne!(fly(&noisy), fly(&truth), "the estimate changed nothing");
    let mut other = scenario(0.5);
    if let Some(e) = &mut other.estimate {
        e.seed = 43;
    }
    assert_ne!(fly(&noisy), fly(&other), "the noise seed changed nothing");
    // The estimate survives a round trip through the file format.
    let back = circumnav::sim::Scenario::from_toml_str(&noisy.to_toml_string(), "t", "t")
        .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(back, noisy);
}
