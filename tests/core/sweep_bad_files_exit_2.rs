//! Sweep files that cannot be run: a clear error naming the axis and the
//! value, exit code 2, before any run starts, and nothing written.

use std::process::Command;

const BASE: &str = r#"
base = "seed-pulse"
metric = "steady_rms_error"
[[axes]]
param = "guidance.g"
values = [0.5, 1.0]
"#;

fn check(name: &str, text: &str, want: &[&str]) {
    let dir =
        std::env::temp_dir().join(format!("circumnav-badsweep-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{e}"));
    let file = dir.join("s.toml");
    std::fs::write(&file, text).unwrap_or_else(|e| panic!("{e}"));
    let csv = dir.join("out.csv");
    let out = Command::new(env!("CARGO_BIN_EXE_circumnav"))
        .arg("sweep")
        .arg(&file)
        .arg("--csv")
        .arg(&csv)
        .output()
        .unwrap_or_else(|e| panic!("{e}"));
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{name}: {err}");
    assert!(
        out.stdout.is_empty(),
        "{name}: ran something: {}",
        String::from_utf8_lossy(&out.stdout)
    );
    for w in want {
        assert!(err.contains(w), "{name}: `{w}` not in: {err}");
    }
    let left: Vec<_> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{e}"))
        .collect();
    assert_eq!(left.len(), 1, "{name}: wrote something");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_base_file_runs() {
    let dir = std::env::temp_dir().join(format!("circumnav-goodsweep-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{e}"));
    let file = dir.join("s.toml");
    std::fs::write(&file, BASE).unwrap_or_else(|e| panic!("{e}"));
    let out = Command::new(env!("CARGO_BIN_EXE_circumnav"))
        .arg("sweep")
        .arg(&file)
        .output()
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn unknown_parameter() {
    check(
        "unknown",
        &BASE.replace("guidance.g", "guidance.gain"),
        &["axes[0].param", "guidance.gain", "unknown parameter"],
    );
}

#[test]
fn empty_axis() {
    check(
        "empty",
        &BASE.replace("[0.5, 1.0]", "[]"),
        &["axes[0].values", "empty"],
    );
}

#[test]
fn count_of_zero() {
    check(
        "count0",
        &BASE.replace("[0.5, 1.0]", "{ start = 0.1, stop = 10, count = 0 }"),
        &["axes[0].values.count", "0"],
    );
}

#[test]
fn values_that_make_the_scenario_invalid() {
    let text = BASE
        .replace("guidance.g", "guidance.standoff_radius")
        .replace("[0.5, 1.0]", "[4.0, -1.0]");
    check(
        "negative",
        &text,
        &["axis 0", "guidance.standoff_radius", "-1", "must be"],
    );
}

#[test]
fn obstacle_index_out_of_range() {
    check(
        "obstacle",
        &BASE.replace("guidance.g", "obstacles[3].weight"),
        &["axes[0].param", "obstacles[3].weight", "0 obstacles"],
    );
}

#[test]
fn unknown_metric_and_bad_log_range() {
    check(
        "metric",
        &BASE.replace("steady_rms_error", "speediness"),
        &["metric", "speediness"],
    );
    check(
        "log",
        &BASE.replace(
            "[0.5, 1.0]",
            "{ start = 0, stop = 10, count = 5, scale = \"log\" }",
        ),
        &["axes[0].values", "log"],
    );
}
