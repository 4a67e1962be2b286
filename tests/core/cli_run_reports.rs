//! `circumnav run`: the JSON keys, the CSV's provenance, rows and number
//! format, and the overrides.

use std::process::Command;

fn run(args: &[&str]) -> std::process::Output {
    let out = Command::new(env!("CARGO_BIN_EXE_circumnav"))
        .args(args)
        .output()
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

#[test]
fn json_has_the_stable_shape() {
    let out = run(&["run", "seed-obstacles", "--json"]);
    let v: serde_json::Value =
        serde_json::from_slice(&out.stdout).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(v["scenario"], "seed-obstacles");
    assert!(v["warnings"].as_array().is_some_and(|w| w.is_empty()));
    let laws = v["laws"].as_array().unwrap_or_else(|| panic!("no laws"));
    let names: Vec<&str> = laws.iter().filter_map(|l| l["law"].as_str()).collect();
    assert_eq!(names, ["gvf-sum", "gvf-normalized", "lyapunov"]);
    for l in laws {
        for key in [
            "first_entry_time_s",
            "convergence_time_s",
            "rms_error_after_convergence",
            "max_error_after_convergence",
            "steady_rms_error",
            "steady_max_error",
            "turn_rate_total_variation_per_s",
            "turn_rate_sign_flips_per_s",
            "saturated_fraction",
            "steady_turn_rate_sign_flips_per_s",
            "steady_turn_rate_total_variation_per_s",
            "steady_saturated_fraction",
            "peak_abs_error",
            "distance_flown",
            "exact_fallback_fraction",
        ] {
            // Present (a null counts as present: `get` is Some for it).
            assert!(
                l.as_object().is_some_and(|o| o.contains_key(key)),
                "missing {key}"
            );
        }
        // And of the right kind: numbers always, except the figures after
        // convergence, which are numbers exactly when it converged (only
        // lyapunov does here: tests/golden/outputs/seed-obstacles.json).
        for key in [
            "first_entry_time_s",
            "steady_rms_error",
            "steady_max_error",
            "turn_rate_total_variation_per_s",
            "turn_rate_sign_flips_per_s",
            "saturated_fraction",
            "steady_turn_rate_sign_flips_per_s",
            "steady_turn_rate_total_variation_per_s",
            "steady_saturated_fraction",
            "peak_abs_error",
            "distance_flown",
        ] {
            assert!(l[key].is_f64(), "{}: {key} = {}", l["law"], l[key]);
        }
        let converged = l["law"] == "lyapunov";
        for key in [
            "convergence_time_s",
            "rms_error_after_convergence",
            "max_error_after_convergence",
        ] {
            assert_eq!(
                l[key].is_f64(),
                converged,
                "{}: {key} = {}",
                l["law"],
                l[key]
            );
            assert_eq!(
                l[key].is_null(),
                !converged,
                "{}: {key} = {}",
                l["law"],
                l[key]
            );
        }
        assert!(l["steady_rms_error"].is_f64());
        assert!(l["exact_fallback_fraction"].is_null());
        let obs = l["obstacles"]
            .as_array()
            .unwrap_or_else(|| panic!("no obstacles"));
        assert_eq!(obs.len(), 2);
        for key in [
            "index",
            "min_distance",
            "min_distance_over_radius",
            "time_inside_s",
        ] {
            // Every law enters both keep-out circles here: all numbers.
            assert!(
                obs[1][key].is_number(),
                "obstacles[1].{key} = {}",
                obs[1][key]
            );
        }
        assert_eq!(obs[1]["index"], 1);
    }
    let p = &v["provenance"];
    assert_eq!(p["version"], env!("CARGO_PKG_VERSION"));
    assert!(p["commit"].as_str().is_some_and(|c| !c.is_empty()));
    assert_eq!(p["scenario_sha256"].as_str().map(str::len), Some(64));
}

#[test]
fn seed_text_json_carries_the_warnings() {
    let out = run(&["run", "seed-text", "--json"]);
    let v: serde_json::Value =
        serde_json::from_slice(&out.stdout).unwrap_or_else(|e| panic!("{e}"));
    let codes: Vec<&str> = v["warnings"]
        .as_array()
        .map(|w| w.iter().filter_map(|w| w["code"].as_str()).collect())
        .unwrap_or_default();
    assert!(codes.contains(&"orbit-below-min-turn-radius"), "{codes:?}");
    let table = run(&["run", "seed-text"]);
    assert!(String::from_utf8_lossy(&table.stdout).contains("WARNING"));
}

#[test]
fn csv_rows_provenance_and_overrides() {
    let dir = std::env::temp_dir().join(format!("circumnav-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{e}"));
    let path = dir.join("s.csv");
    let p = path.display().to_string();
    let out = run(&[
        "run",
        "seed-pulse",
        "--csv",
        &p,
        "--duration",
        "12.5",
        "--law",
        "lyapunov",
        "--law",
        "gvf-sum",
        "--json",
    ]);
    let v: serde_json::Value =
        serde_json::from_slice(&out.stdout).unwrap_or_else(|e| panic!("{e}"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{e}"));
    let mut lines = text.lines();
    let comment = lines.next().unwrap_or_default();
    assert!(comment.starts_with("# circumnav "), "{comment}");
    let sha = v["provenance"]["scenario_sha256"]
        .as_str()
        .unwrap_or_default();
    assert!(comment.contains(sha), "{comment} lacks {sha}");
    assert_eq!(
        lines.next(),
        Some("t,law,x,y,heading,turn_rate,target_x,target_y,radial_error")
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 2 * 125, "one row per law per step");
    assert_eq!(rows[0][1], "lyapunov");
    assert_eq!(rows[1][1], "gvf-sum");
    assert_eq!(rows[0][0], "0.1");
    assert_eq!(rows.last().map(|r| r[0]), Some("12.5"));
    for r in &rows {
        assert_eq!(r.len(), 9);
        for (i, f) in r.iter().enumerate().filter(|&(i, _)| i != 1) {
            let x: f64 = f.parse().unwrap_or_else(|e| panic!("column {i}: {f}: {e}"));
            // Shortest round-trip form: printing the parsed value gives it back.
            assert_eq!(&format!("{x:?}"), f);
        }
    }
    assert_eq!(v["laws"][0]["samples"], 125);
    let _ = std::fs::remove_dir_all(&dir);
}
