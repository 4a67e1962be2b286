//! 12,000 mutated scenario and sweep files (the presets in `assets/` and
//! two texts using every optional section), fed in-process to
//! `Scenario::from_toml_str` and `Sweep::from_toml_str` with a fixed seed:
//! no case panics, every rejection names the file and either the TOML line
//! or the field, and every accepted file holds only finite numbers and
//! reads back the same once written.

use crate::fuzz_support;

use std::panic::{AssertUnwindSafe, catch_unwind};

use circumnav::presets::SCENARIO_PRESETS;
use circumnav::sim::Scenario;
use circumnav::sweep::{SWEEP_PRESETS, Sweep};
use fuzz_support::{Mutator, check_scenario_accepted, check_scenario_error};
use fuzz_support::{check_sweep_accepted, check_sweep_error};

/// A scenario with every optional section and field (wind, estimate, both
/// activations, every mode), so that each has values to mutate.
const FULL_SCENARIO: &str = r#"name = "full"
description = "every section"
dt_s = 0.1
duration_s = 20.0
laws = ["gvf-sum", "gvf-normalized", "lyapunov"]
epsilon = 0.5
peak_after_s = 5.0

[guidance]
standoff_radius = 4.0
g = 1.0
h = 2.0
l = 0.5
plane_offset = 1.0
orbit = "ccw"
lyapunov_mode = "exact"

[vehicle]
speed = 1.0
turn_rate_max_deg_s = 20.0
start = [-10.0, 0.0]
heading_deg = 45.0
heading_mode = "rate-limited"

[wind]
speed = 0.3
direction_deg = 90.0

[target]
start = [1.0, -1.0]
after_last_leg = "hold"

[[target.legs]]
heading_deg = 30.0
speed = 0.2
duration_s = 10.0

[[target.legs]]
speed = 0.0
duration_s = 5.0

[estimate]
position_noise = 0.1
velocity_noise = 0.05
delay_s = 0.3
seed = 7

[[obstacles]]
center = [5.0, 10.0]
radius = 5.0
weight = 50.0
inner_radius = 0.01
activation = "seed-code"

[[obstacles]]
center = [-5.0, 3.0]
radius = 2.0
activation = "paper"
"#;

/// A Monte Carlo sweep: a seed axis, a random target, a link, an inline
/// base with an estimate and an obstacle.
const FULL_SWEEP: &str = r#"name = "full-sweep"
description = "seed axis, random target, a link"
metric = "steady_rms_error"
laws = ["lyapunov", "gvf-sum"]

[base]
dt_s = 0.2
duration_s = 10.0

[base.guidance]
standoff_radius = 4.0

[base.vehicle]
speed = 1.0
turn_rate_max_deg_s = 20.0
start = [-10.0, 0.0]

[base.target]
[[base.target.legs]]
speed = 0.2
duration_s = 5.0

[base.estimate]
position_noise = 0.1
delay_s = 0.2

[[base.obstacles]]
center = [5.0, 5.0]
radius = 2.0

[[axes]]
param = "seed"
values = { start = 0, count = 4 }

[[axes]]
param = "vehicle.speed"
values = [0.8, 1.0, 1.2]

[[links]]
param = "vehicle.start[0]"
from = "guidance.standoff_radius"
scale = -2.0
offset = -1.0

[random_target]
legs = 3
speed = [0.0, 0.3]
heading_deg = [-90.0, 90.0]
duration_s = [2.0, 4.0]
after_last_leg = "hold"
"#;

const SCENARIO_CASES_PER_BASE: usize = 1500;
const SWEEP_CASES_PER_BASE: usize = 2000;
const MAX_MUTATIONS: usize = 3;
const SEED: u64 = 0xF0_2209;

/// What happened to the cases of one base text.
#[derive(Default)]
struct Tally {
    accepted: usize,
    rejected: usize,
    failures: Vec<String>,
}

fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| (*s).to_owned())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "(no message)".to_owned())
}

fn report(what: &str, tallies: &[(String, Tally)]) {
    let mut failures = Vec::new();
    for (base, t) in tallies {
        println!(
            "{what} {base}: {} accepted, {} rejected, {} failed",
            t.accepted,
            t.rejected,
            t.failures.len()
        );
        // Both outcomes must occur often, or the cases test little.
        assert!(
            t.accepted * 50 >= t.accepted + t.rejected,
            "{what} {base}: under 2% of the mutants accepted ({}): the mutations miss the validators",
            t.accepted
        );
        assert!(
            t.rejected * 2 >= t.accepted + t.rejected,
            "{what} {base}: under half of the mutants rejected ({})",
            t.rejected
        );
        failures.extend(t.failures.iter().cloned());
    }
    if !failures.is_empty() {
        let shown: Vec<&String> = failures.iter().take(8).collect();
        panic!(
            "{} {what} cases failed; the first {}:\n\n{}",
            failures.len(),
            shown.len(),
            shown
                .iter()
                .map(|s| s.as_str())
                .collect::<Vec<_>>()
                .join("\n\n----------\n\n")
        );
    }
}

#[test]
fn mutated_scenarios_are_read_or_rejected_by_name() {
    let mut bases: Vec<(String, &str)> = SCENARIO_PRESETS
        .iter()
        .map(|(n, t)| ((*n).to_owned(), *t))
        .collect();
    bases.push(("full".to_owned(), FULL_SCENARIO));
    let mut tallies = Vec::new();
    for (b, (base, text)) in bases.iter().enumerate() {
        // The base itself is good: the mutations make it bad.
        Scenario::from_toml_str(text, "base.toml", base)
            .unwrap_or_else(|e| panic!("base {base} rejected: {e}"));
        let mut m = Mutator::new(SEED ^ ((b as u64) << 32));
        let mut t = Tally::default();
        for i in 0..SCENARIO_CASES_PER_BASE {
            let (mutant, kinds) = m.mutate(text, MAX_MUTATIONS);
            let file = format!("fuzz/{base}-{i:05}.toml");
            let outcome = catch_unwind(AssertUnwindSafe(|| {
                Scenario::from_toml_str(&mutant, &file, "mutant")
            }));
            let problem = match outcome {
                Err(p) => Some(format!("panicked: {}", panic_text(p.as_ref()))),
                Ok(Ok(s)) => {
                    t.accepted += 1;
                    check_scenario_accepted(&s, &file).err()
                }
                Ok(Err(e)) => {
                    t.rejected += 1;
                    check_scenario_error(&e, &file, &mutant).err()
                }
            };
            if let Some(p) = problem {
                t.failures.push(format!(
                    "{file} (mutations {kinds:?}): {p}\n--- input ---\n{mutant}"
                ));
            }
        }
        tallies.push((base.clone(), t));
    }
    report("scenario", &tallies);
}

#[test]
fn mutated_sweeps_are_read_or_rejected_by_name() {
    let mut bases: Vec<(String, &str)> = SWEEP_PRESETS
        .iter()
        .map(|(n, t)| ((*n).to_owned(), *t))
        .collect();
    bases.push(("full-sweep".to_owned(), FULL_SWEEP));
    let mut tallies = Vec::new();
    for (b, (base, text)) in bases.iter().enumerate() {
        Sweep::from_toml_str(text, "base.toml", base, None)
            .unwrap_or_else(|e| panic!("base {base} rejected: {e}"));
        let mut m = Mutator::new(SEED ^ 0x5EE9 ^ ((b as u64) << 32));
        let mut t = Tally::default();
        for i in 0..SWEEP_CASES_PER_BASE {
            let (mutant, kinds) = m.mutate(text, MAX_MUTATIONS);
            let file = format!("fuzz/{base}-{i:05}.toml");
            let outcome = catch_unwind(AssertUnwindSafe(|| {
                Sweep::from_toml_str(&mutant, &file, "mutant", None)
            }));
            let problem = match outcome {
                Err(p) => Some(format!("panicked: {}", panic_text(p.as_ref()))),
                Ok(Ok(s)) => {
                    t.accepted += 1;
                    check_sweep_accepted(&s, &file).err()
                }
                Ok(Err(e)) => {
                    t.rejected += 1;
                    check_sweep_error(&e, &file, &mutant).err()
                }
            };
            if let Some(p) = problem {
                t.failures.push(format!(
                    "{file} (mutations {kinds:?}): {p}\n--- input ---\n{mutant}"
                ));
            }
        }
        tallies.push((base.clone(), t));
    }
    report("sweep", &tallies);
}
