//! Every shape parameter is a sweep path (maths §10): a sweep over
//! `path.a` and `path.orientation_deg` builds each point's path from them,
//! each row is that scenario flown on its own, a key of another shape is
//! refused naming it, and `coverage` ranks highest-first.

use circumnav::choice::Choice as _;
use circumnav::sim::World;
use circumnav::sweep::{Shard, Sweep, run_sweep, summary};

const SWEEP: &str = r#"
name = "ellipse-a"
description = "the convoy's ellipse, wider and turned"
base = "ellipse-convoy"
metric = "coverage"

[[axes]]
param = "path.a"
values = [30.0, 50.0]

[[axes]]
param = "path.orientation_deg"
values = [0.0, 90.0]
"#;

#[test]
fn shape_parameters_sweep_and_each_row_is_its_own_run() {
    let mut sweep = Sweep::from_toml_str(SWEEP, "ellipse-a.toml", "ellipse-a", None)
        .unwrap_or_else(|e| panic!("{e}"));
    // Shorter flights: the test is about wiring, not the numbers.
    sweep.base.duration_s = 120.0;
    let results = run_sweep(&sweep, Shard::ALL).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(results.len(), 4);
    for r in &results {
        let s = sweep.scenario(r.index).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(
            circumnav::sim::params::Param::parse("path.a").and_then(|p| p.get(&s)),
            Ok(r.values[0])
        );
        // Degrees at the file's edge, radians inside.
        assert_eq!(s.path.orientation_rad, r.values[1].to_radians());
        let mut w = World::new(&s);
        w.run_to_end();
        let flown: Vec<_> = r.laws.iter().map(|l| l.metrics.clone()).collect();
        assert_eq!(w.metrics(), flown, "point {}", r.index);
    }
    // The turned ellipse is another path: its geometry says so.
    let g0 = sweep.scenario(0).expect("the test's own set-up").geometry();
    let g1 = sweep.scenario(1).expect("the test's own set-up").geometry();
    let p = glam::DVec2::new(31.0, 0.0);
    assert!(
        g0.distance(p).expect("the test's own set-up").abs() < 2.0
            && g1.distance(p).expect("the test's own set-up") > 5.0
    );
}

#[test]
fn coverage_ranks_highest_first() {
    let mut sweep = Sweep::from_toml_str(SWEEP, "ellipse-a.toml", "ellipse-a", None)
        .unwrap_or_else(|e| panic!("{e}"));
    sweep.base.duration_s = 120.0;
    let results = run_sweep(&sweep, Shard::ALL).unwrap_or_else(|e| panic!("{e}"));
    let text = summary(&sweep, &results, "coverage");
    assert!(text.contains("higher is better"), "{text}");
    for (li, law) in sweep.base.laws.iter().enumerate() {
        let best = results
            .iter()
            .filter_map(|r| r.laws[li].coverage)
            .fold(f64::NEG_INFINITY, f64::max);
        assert!(
            text.contains(&format!("{:15} best coverage = {best:.5}", law.name())),
            "{law}: {best}\n{text}"
        );
    }
}

#[test]
fn a_key_of_another_shape_is_refused_naming_it() {
    let text = SWEEP.replace("path.orientation_deg", "path.n");
    let err = Sweep::from_toml_str(&text, "ellipse-a.toml", "ellipse-a", None)
        .and_then(|s| s.scenario(0).map(|_| ()))
        .expect_err("path.n on an ellipse");
    let msg = err.to_string();
    assert!(
        msg.contains("path.n") && msg.contains("ellipse-a.toml"),
        "{msg}"
    );
}
