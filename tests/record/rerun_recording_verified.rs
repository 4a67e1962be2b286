//! `circumnav run seed-pulse --rrd FILE` writes a recording that the
//! official rerun tools accept, holding every entity path the docs list,
//! with one row per simulation step for each per-step entity, the quiver
//! every second, the events and the blueprint.

use crate::rerun_common;

use rerun_common::*;
use serde_json::Value;

#[test]
fn seed_pulse_recording_passes_the_official_checks() {
    let dir = Scratch::new("rerun-verified");
    let rrd = dir.path("seed-pulse.rrd");
    let out = circumnav(
        &["run", "seed-pulse", "--rrd", rrd.to_str().expect("path")],
        &[],
    );
    let err = stderr(&out);
    assert!(out.status.success(), "circumnav failed: {err}");
    assert!(
        err.contains("recording: wrote") && err.contains(" bytes)") && err.contains("3000 steps"),
        "the size and time are printed: {err}"
    );
    assert_eq!(dir.files(), ["seed-pulse.rrd"], "no temporary file is left");
    assert_verified(&rrd);

    let rec = read(&rrd);
    for path in per_step_entities(&LAWS) {
        rec.assert_one_row_per_step(&path, SEED_PULSE_STEPS);
    }
    // The quiver: every 1 s (10 steps) from t = 0.
    let (rows, steps, _) = rec.rows("/world/field");
    assert_eq!(*rows, 301, "quiver rows");
    assert!(steps.iter().all(|s| s % 10 == 0), "quiver every 10 steps");

    let mut statics = vec![
        "/scenario".to_owned(),
        "/world".to_owned(),
        "/world/path".to_owned(),
        "/world/target".to_owned(),
    ];
    for law in LAWS {
        statics.push(format!("/world/vehicles/{law}"));
        statics.push(format!("/plots/radial_error/{law}"));
    }
    for p in &statics {
        assert!(
            rec.static_entities.contains(p),
            "static {p} missing; found {:?}",
            rec.static_entities
        );
    }

    // Convergence events, stamped at the CLI's convergence time.
    let json = circumnav(&["run", "seed-pulse", "--json"], &[]);
    assert!(json.status.success());
    let report: Value = serde_json::from_slice(&json.stdout).expect("report JSON");
    for law in report["laws"].as_array().expect("laws") {
        let name = law["law"].as_str().expect("law name");
        let t = law["convergence_time_s"]
            .as_f64()
            .expect("seed-pulse converges");
        let events = rec.events_with(&format!("{name}: converged"));
        assert_eq!(events.len(), 1, "{name}: one convergence event");
        assert_eq!(
            events[0].0,
            (t / 0.1).round() as i64,
            "{name}: stamped at t_j"
        );
        assert_eq!(rec.events_with(&format!("{name}: first entered")).len(), 1);
    }
    let finals = rec.events_with("final metrics");
    assert_eq!(finals.len(), 1, "one final metrics table");
    assert_eq!(finals[0].0, SEED_PULSE_STEPS as i64, "at the last step");
    assert!(finals[0].2.contains("steady_rms_error") || finals[0].2.contains("gvf-sum"));

    // The blueprint: a 2-D world with trails, one plot of every law's error.
    let classes: Vec<String> = rec
        .blueprint
        .iter()
        .filter_map(|(_, c)| c.get("ViewBlueprint:class_identifier"))
        .map(|v| v[0][0].as_str().unwrap_or_default().to_owned())
        .collect();
    for class in ["2D", "TimeSeries", "TextLog"] {
        assert!(
            classes.iter().any(|c| c == class),
            "{class} view in {classes:?}"
        );
    }
    let queries: Vec<String> = rec
        .blueprint
        .iter()
        .filter_map(|(_, c)| c.get("ViewContents:query"))
        .map(|v| v[0][0].as_str().unwrap_or_default().to_owned())
        .collect();
    assert!(
        queries.iter().any(|q| q == "+ /plots/radial_error/**"),
        "one view plots every law's radial error: {queries:?}"
    );
    for entity in LAWS
        .iter()
        .map(|l| format!("world/vehicles/{l}"))
        .chain(["world/target".to_owned()])
    {
        let suffix = format!("/ViewContents/overrides/{entity}/visualizers");
        assert!(
            rec.blueprint
                .iter()
                .any(|(p, c)| p.ends_with(&suffix) && c.get("VisibleTimeRanges:ranges").is_some()),
            "trail (visible time range) for {entity}"
        );
    }
}

#[test]
fn obstacles_and_field_options_are_recorded() {
    let dir = Scratch::new("rerun-obstacles");
    let rrd = dir.path("obstacles.rrd");
    let out = circumnav(
        &[
            "run",
            "seed-obstacles",
            "--rrd",
            rrd.to_str().expect("path"),
            "--field-law",
            "gvf-sum",
            "--field-part",
            "repulsion",
            "--field-grid",
            "8",
            "--field-every",
            "5",
        ],
        &[],
    );
    assert!(out.status.success(), "circumnav failed: {}", stderr(&out));
    assert_verified(&rrd);
    let rec = read(&rrd);
    for p in ["/world/obstacles", "/world/obstacles/centers"] {
        assert!(rec.static_entities.iter().any(|s| s == p), "static {p}");
    }
    // Entering and leaving an obstacle's radius, as the CLI's clearance
    // metric counts it (time inside R).
    let json = circumnav(&["run", "seed-obstacles", "--json"], &[]);
    assert!(json.status.success());
    let report: Value = serde_json::from_slice(&json.stdout).expect("report JSON");
    for law in report["laws"].as_array().expect("laws") {
        let name = law["law"].as_str().expect("law name");
        for o in law["obstacles"].as_array().expect("obstacles") {
            let i = o["index"].as_u64().expect("index");
            let inside = o["time_inside_s"].as_f64().expect("time inside") > 0.0;
            let entered = rec
                .events_with(&format!("{name}: entered obstacle {i}'s"))
                .len();
            let left = rec
                .events_with(&format!("{name}: left obstacle {i}'s"))
                .len();
            assert_eq!(
                inside,
                entered > 0,
                "{name}, obstacle {i}: events vs metric"
            );
            assert!(
                entered == left || entered == left + 1,
                "{name}, obstacle {i}: {entered} entries, {left} exits"
            );
        }
    }
    let (rows, steps, _) = rec.rows("/world/field");
    assert_eq!(*rows, 61, "a quiver every 5 s over 300 s, from t = 0");
    assert!(steps.iter().all(|s| s % 50 == 0));
    for path in per_step_entities(&LAWS) {
        rec.assert_one_row_per_step(&path, SEED_PULSE_STEPS);
    }
}
