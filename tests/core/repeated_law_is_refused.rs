//! A law named twice is refused everywhere a command takes `--law`: `run`
//! (through the scenario's "no repeats" rule) and `basin` (which flew it
//! twice) exit 2 with nothing written; `field` and `singular` take one
//! law (clap refuses a second `--law`). `basin` and `singular` need no
//! feature (their pictures are drawn on the CPU).

use std::process::{Command, Output};

fn circumnav(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_circumnav"))
        .args(args)
        .output()
        .expect("run circumnav")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn run_refuses_a_repeated_law() {
    let out = circumnav(&[
        "run",
        "seed-pulse",
        "--duration",
        "1",
        "--law",
        "gvf-sum",
        "--law",
        "gvf-sum",
    ]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
}

#[test]
fn basin_refuses_a_repeated_law_and_writes_nothing() {
    let dir = std::env::temp_dir().join(format!("circumnav-basin-twice-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("scratch dir");
    let csv = dir.join("b.csv");
    let out = circumnav(&[
        "basin",
        "seed-pulse",
        "--grid",
        "2",
        "--headings",
        "2",
        "--duration",
        "1",
        "--law",
        "gvf-sum",
        "--law",
        "gvf-sum",
        "--csv",
        csv.to_str().expect("utf-8 path"),
    ]);
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("--law gvf-sum") && err.contains("twice"),
        "{err}"
    );
    let left: Vec<_> = std::fs::read_dir(&dir).expect("read").collect();
    assert!(left.is_empty(), "left {left:?}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn basin_flies_two_different_laws() {
    let out = circumnav(&[
        "basin",
        "seed-pulse",
        "--grid",
        "2",
        "--headings",
        "2",
        "--duration",
        "1",
        "--law",
        "gvf-sum",
        "--law",
        "lyapunov",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(text.lines().count(), 2, "{text}");
}

#[test]
fn single_law_commands_refuse_a_second() {
    for cmd in [
        &["field", "seed-pulse", "--csv", "x.csv"][..],
        &["singular", "seed-pulse"][..],
    ] {
        let mut args = cmd.to_vec();
        args.extend(["--law", "gvf-sum", "--law", "gvf-sum"]);
        let out = circumnav(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
    }
    assert!(!std::path::Path::new("x.csv").exists());
}

#[test]
fn singular_needs_no_feature() {
    let out = circumnav(&["singular", "seed-pulse", "--law", "gvf-sum", "--cells", "8"]);
    assert!(out.status.success(), "{}", stderr(&out));
}
