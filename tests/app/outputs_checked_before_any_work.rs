//! Every command that writes files checks where before any work: an
//! output in a folder that does not exist is refused at once with exit 2
//! naming the path (not after the whole basin has flown, with exit 1 and
//! the OS error twice), and nothing is written.

use std::path::PathBuf;
use std::process::Command;
use std::time::{Duration, Instant};

fn missing_dir() -> PathBuf {
    let d = std::env::temp_dir().join(format!("circumnav-outputs-missing-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d.join("nested")
}

#[track_caller]
fn refused(args: &[&str], path: &str) {
    let t0 = Instant::now();
    let out = Command::new(env!("CARGO_BIN_EXE_circumnav"))
        .args(args)
        .output()
        .expect("run circumnav");
    let took = t0.elapsed();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: stderr {stderr}");
    assert!(
        stderr.contains(path),
        "{args:?}: stderr does not name {path}: {stderr}"
    );
    assert_eq!(
        stderr.matches("No such file").count(),
        1,
        "{args:?}: the OS error once: {stderr}"
    );
    // A 96² × 8 basin of three laws flies for many seconds on this
    // machine: refusing up front takes well under that.
    assert!(took < Duration::from_secs(20), "{args:?}: took {took:?}");
}

#[test]
fn basin_csv_and_png_into_a_missing_folder() {
    let d = missing_dir();
    let csv = d.join("b.csv").to_string_lossy().into_owned();
    let png = d.join("b.png").to_string_lossy().into_owned();
    let big = ["basin", "seed-obstacles", "--grid", "96", "--headings", "8"];
    let mut a: Vec<&str> = big.to_vec();
    a.extend(["--csv", &csv]);
    refused(&a, &csv);
    let mut a: Vec<&str> = big.to_vec();
    a.extend(["--png", &png]);
    refused(&a, &png);
    assert!(!d.exists());
}

#[test]
fn run_field_and_merge_into_a_missing_folder() {
    let d = missing_dir();
    let f = |name: &str| d.join(name).to_string_lossy().into_owned();
    let (series, csv, png, merged) = (f("r.csv"), f("f.csv"), f("f.png"), f("m.csv"));
    refused(&["run", "seed-pulse", "--csv", &series], &series);
    refused(&["field", "seed-pulse", "--csv", &csv], &csv);
    refused(&["field", "seed-pulse", "--png", &png], &png);
    // merge reads its inputs, then must refuse its output before merging.
    let shard = std::env::temp_dir().join(format!(
        "circumnav-outputs-shard-{}.csv",
        std::process::id()
    ));
    std::fs::write(&shard, "a,b\n1,2\n").expect("shard");
    refused(
        &["merge", &shard.to_string_lossy(), "--output", &merged],
        &merged,
    );
    let _ = std::fs::remove_file(&shard);
    assert!(!d.exists());
}
