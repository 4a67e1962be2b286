//! `circumnav basin` and `circumnav singular`: bad input exits 2 with a
//! message naming it and nothing written; a run writes its CSV and PNG; an
//! interrupted basin writes nothing and maps to exit code 130.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::atomic::AtomicBool;

use circumnav::cli::basin::command::{BasinArgs, BasinCommandError, run_basin};

fn fresh_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("circumnav-basin-cli-{}-{tag}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

fn entries(dir: &Path) -> Vec<String> {
    std::fs::read_dir(dir)
        .map(|r| {
            r.filter_map(|e| e.ok())
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .collect()
        })
        .unwrap_or_default()
}

fn run(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_circumnav"))
        .args(args)
        .output()
        .expect("run circumnav")
}

fn expect_exit_2(tag: &str, args: &[&str], needle: &str) {
    let dir = fresh_dir(tag);
    let csv = dir.join("b.csv");
    let png = dir.join("b.png");
    let mut all: Vec<&str> = args.to_vec();
    let (c, p) = (csv.to_string_lossy(), png.to_string_lossy());
    all.extend(["--csv", &c, "--png", &p]);
    let out = run(&all);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{tag}: stderr {stderr}");
    assert!(
        stderr.contains(needle),
        "{tag}: stderr lacks {needle:?}: {stderr}"
    );
    assert!(entries(&dir).is_empty(), "{tag}: left {:?}", entries(&dir));
}

#[test]
fn bad_input_exits_2_and_writes_nothing() {
    let b = ["basin", "seed-pulse"];
    let with =
        |extra: &[&'static str]| -> Vec<&'static str> { b.iter().chain(extra).copied().collect() };
    expect_exit_2(
        "grid0",
        &with(&["--grid", "0", "--headings", "4"]),
        "--grid 0",
    );
    expect_exit_2(
        "grid1025",
        &with(&["--grid", "1025", "--headings", "4"]),
        "--grid 1025",
    );
    expect_exit_2(
        "head0",
        &with(&["--grid", "4", "--headings", "0"]),
        "--headings 0",
    );
    expect_exit_2(
        "head361",
        &with(&["--grid", "4", "--headings", "361"]),
        "--headings 361",
    );
    expect_exit_2(
        "extent",
        &with(&["--grid", "4", "--headings", "4", "--extent", "1,1,0,2"]),
        "x0 < x1",
    );
    expect_exit_2(
        "extent-y",
        &with(&["--grid", "4", "--headings", "4", "--extent", "0,1,3,-2"]),
        "y0 < y1",
    );
    expect_exit_2(
        "huge",
        &with(&["--grid", "1024", "--headings", "360"]),
        "3.397e12 vehicle-steps",
    );
    expect_exit_2(
        "law",
        &[
            "basin",
            "figure8",
            "--grid",
            "4",
            "--headings",
            "4",
            "--law",
            "lyapunov",
        ],
        "does not fly",
    );
    expect_exit_2(
        "law-name",
        &with(&["--grid", "4", "--headings", "4", "--law", "pid"]),
        "unknown law",
    );
    expect_exit_2(
        "precision",
        &with(&["--grid", "4", "--headings", "4", "--precision", "f16"]),
        "--precision",
    );
    expect_exit_2(
        "preset",
        &["basin", "no-such", "--grid", "4", "--headings", "4"],
        "no-such",
    );
    let out = run(&[
        "singular",
        "seed-pulse",
        "--law",
        "gvf-sum",
        "--part",
        "circulation",
    ]);
    assert_eq!(out.status.code(), Some(2));
    let out = run(&[
        "singular",
        "seed-pulse",
        "--law",
        "gvf-sum",
        "--extent",
        "0,-1,0,1",
    ]);
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn a_run_writes_csv_and_png() {
    let dir = fresh_dir("ok");
    let (csv, png) = (dir.join("b.csv"), dir.join("b.png"));
    let out = run(&[
        "basin",
        "seed-obstacles",
        "--grid",
        "8",
        "--headings",
        "2",
        "--law",
        "gvf-sum",
        "--law",
        "lyapunov",
        "--csv",
        &csv.to_string_lossy(),
        "--png",
        &png.to_string_lossy(),
    ]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&csv).expect("csv");
    // The provenance line, the header, a row per start and law.
    assert!(text.starts_with("# circumnav "), "{text}");
    assert_eq!(text.lines().count(), 2 + 8 * 8 * 2 * 2);
    let img = image::open(&png).expect("png").to_rgba8();
    assert_eq!(img.width(), 2 * circumnav::picture::basin_map::MAP_PX + 36);
    assert_eq!(img.height(), 2 * circumnav::picture::basin_map::MAP_PX + 36);
    let mut names = entries(&dir);
    names.sort();
    assert_eq!(names, ["b.csv", "b.png"]);
}

#[test]
fn singular_json() {
    let out = run(&[
        "singular",
        "seed-pulse",
        "--law",
        "gvf-sum",
        "--part",
        "law",
        "--json",
    ]);
    assert_eq!(out.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON on stdout");
    let points = v["points"].as_array().expect("points");
    assert!(!points.is_empty());
    for p in points {
        assert!(
            p["x"].is_f64() && p["y"].is_f64() && p["index"].is_i64(),
            "{p}"
        );
        assert!(p["kind"].is_string());
    }
}

#[test]
fn interrupted_basin_writes_nothing() {
    let dir = fresh_dir("int");
    let args = BasinArgs {
        scenario: "seed-pulse".into(),
        grid: 16,
        headings: 4,
        csv: Some(dir.join("b.csv")),
        png: Some(dir.join("b.png")),
        ..Default::default()
    };
    let stop = AtomicBool::new(true);
    let e = run_basin(&args, &stop).expect_err("interrupted");
    assert!(matches!(e, BasinCommandError::Interrupted), "{e}");
    assert_eq!(e.exit_code(), 130);
    assert!(entries(&dir).is_empty(), "{:?}", entries(&dir));
}
