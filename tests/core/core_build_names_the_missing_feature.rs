//! In a build without the `app` or `record` feature (`cargo build
//! --no-default-features`, which scripts/test.sh checks), a command or flag
//! that needs the missing feature is refused by name: exit code 2, the
//! message says which feature the build lacks, and nothing is written. A
//! headless run in the same build still flies and reports. In the default
//! build this file has nothing to test.
#![cfg(not(all(feature = "app", feature = "record")))]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn scratch(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("circumnav-core-{}-{tag}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap_or_else(|e| panic!("temp dir: {e}"));
    d
}

fn circumnav(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_circumnav"))
        .args(args)
        .output()
        .unwrap_or_else(|e| panic!("run circumnav: {e}"))
}

/// Exit 2, the feature named in the error, no stdout, `dir` left empty.
#[track_caller]
fn refused(out: &Output, feature: &str, dir: &Path) {
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "stderr: {stderr}");
    let want = format!("built without the `{feature}` feature");
    assert!(stderr.contains(&want), "`{want}` not in: {stderr}");
    assert!(
        out.stdout.is_empty(),
        "stdout: {}",
        String::from_utf8_lossy(&out.stdout)
    );
    let left = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{e}"))
        .count();
    assert_eq!(left, 0, "something was written in {}", dir.display());
}

#[cfg(not(feature = "app"))]
#[test]
fn field_sweep_png_and_the_app_need_app() {
    let dir = scratch("app");
    let png = dir.join("f.png");
    let png = png.to_str().unwrap_or_else(|| panic!("path"));
    refused(
        &circumnav(&["field", "seed-pulse", "--png", png]),
        "app",
        &dir,
    );
    let csv = dir.join("s.csv");
    let csv = csv.to_str().unwrap_or_else(|| panic!("path"));
    refused(
        &circumnav(&["sweep", "loiter-ratio", "--csv", csv, "--png", png]),
        "app",
        &dir,
    );
    refused(&circumnav(&["seed-pulse", "--no-persist"]), "app", &dir);
    let _ = std::fs::remove_dir_all(&dir);
}

#[cfg(not(feature = "record"))]
#[test]
fn recordings_need_record() {
    let dir = scratch("record");
    let rrd = dir.join("r.rrd");
    let rrd = rrd.to_str().unwrap_or_else(|| panic!("path"));
    let csv = dir.join("r.csv");
    let csv = csv.to_str().unwrap_or_else(|| panic!("path"));
    refused(
        &circumnav(&["run", "seed-pulse", "--csv", csv, "--rrd", rrd]),
        "record",
        &dir,
    );
    refused(
        &circumnav(&["run", "seed-pulse", "--spawn"]),
        "record",
        &dir,
    );
    refused(
        &circumnav(&["sweep", "loiter-ratio", "--rrd", rrd]),
        "record",
        &dir,
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_headless_run_still_flies() {
    let out = circumnav(&["run", "seed-pulse", "--duration", "5", "--json"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{:?}: {stderr}", out.status);
    let json: serde_json::Value =
        serde_json::from_slice(&out.stdout).unwrap_or_else(|e| panic!("not JSON ({e}): {stderr}"));
    let laws = json["laws"]
        .as_array()
        .unwrap_or_else(|| panic!("no laws: {json}"));
    assert_eq!(laws.len(), 3, "{json}");
}
