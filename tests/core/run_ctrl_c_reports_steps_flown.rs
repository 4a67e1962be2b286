//! Ctrl-C stops a plain `circumnav run` (no recording): exit 130, and the
//! report it prints (JSON, or the table) and the CSV it writes are those of
//! the steps flown: equal to a sequential flight of that many steps of the
//! same scenario, with a note saying it was interrupted and after how many
//! steps.
//!
//! No guessed sleep: SIGINT goes as soon as the run says on stderr that it
//! is flying (said after the handler is installed), and 10⁸ steps cannot
//! be flown first on any machine (seconds at the very least).

use crate::common;
use circumnav::choice::Choice as _;

use std::process::Command;
use std::time::Duration;

use circumnav::report::{RunReport, write_csv};
use circumnav::sim::{Scenario, World};
use common::child::{Ended, Watched};

const DURATION: &str = "10000000";
const STEPS: u64 = 100_000_000;

fn scenario(laws: &[&str]) -> Scenario {
    let mut s = common::preset("seed-pulse");
    s.duration_s = 1e7;
    if !laws.is_empty() {
        s.laws = laws
            .iter()
            .map(|l| circumnav::field::LawKind::from_name(l).unwrap_or_else(|| panic!("{l}")))
            .collect();
    }
    s
}

/// Starts `run seed-pulse` for 10⁹ steps with `extra` arguments, waits for
/// it to say it is flying, sends SIGINT and waits for the end.
fn interrupted_run(extra: &[&str], flying: &str) -> Ended {
    let mut child = Watched::spawn(
        Command::new(env!("CARGO_BIN_EXE_circumnav"))
            .args(["run", "seed-pulse", "--duration", DURATION])
            .args(extra),
    );
    assert!(
        child.wait_for_stderr(flying, Duration::from_secs(120)),
        "no `{flying}` line: {}",
        child.stderr_so_far()
    );
    child.interrupt();
    let out = child.finish(Duration::from_secs(120));
    assert_eq!(out.status.code(), Some(130), "exit 130: {}", out.stderr);
    out
}

/// The sequential flight of the first `k` steps.
fn flown(s: &Scenario, k: u64, series: bool) -> World {
    let mut w = World::new(s);
    if series {
        w.record_series();
    }
    for _ in 0..k {
        w.step();
    }
    w
}

#[test]
fn json_reports_the_steps_flown() {
    let out = interrupted_run(
        &["--json", "--threads", "2"],
        &format!("flying {STEPS} steps: 3 laws on 2 threads"),
    );
    let v: serde_json::Value = serde_json::from_str(&out.stdout)
        .unwrap_or_else(|e| panic!("JSON on stdout ({e}): {}", out.stdout));
    let i = &v["interrupted"];
    let k = i["steps_flown"].as_u64().unwrap_or_else(|| panic!("{i}"));
    assert!(k < STEPS, "stopped mid-run after {k} steps");
    eprintln!("SIGINT stopped the run after {k} of {STEPS} steps");
    assert_eq!(i["total_steps"], STEPS);
    assert_eq!(i["t_s"].as_f64(), Some(k as f64 * 0.1));
    assert!(
        out.stderr
            .contains(&format!("interrupted by Ctrl-C after {k} of {STEPS} steps")),
        "{}",
        out.stderr
    );
    assert!(out.stderr.contains("exit code 130"), "{}", out.stderr);

    // The rest is exactly the report of a flight of k steps.
    let w = flown(&scenario(&[]), k, false);
    let want: serde_json::Value =
        serde_json::from_str(&RunReport::new(&w).to_json()).unwrap_or_else(|e| panic!("{e}"));
    let mut got = v.clone();
    if let Some(o) = got.as_object_mut() {
        o.remove("interrupted");
    }
    assert_eq!(got, want, "metrics over the {k} steps flown");
}

#[test]
fn the_table_and_csv_hold_the_steps_flown() {
    let dir = std::env::temp_dir().join(format!("circumnav-run-ctrl-c-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{e}"));
    let csv = dir.join("flown.csv");
    // One law, so the CSV of the steps flown stays small.
    let out = interrupted_run(
        &[
            "--law",
            "lyapunov",
            "--csv",
            csv.to_str().unwrap_or_else(|| panic!("path")),
        ],
        &format!("flying {STEPS} steps: 1 law on 1 thread"),
    );
    let first = out.stdout.lines().next().unwrap_or_default();
    let k: u64 = first
        .strip_prefix("interrupted by Ctrl-C after ")
        .and_then(|r| r.split_whitespace().next())
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("the table starts with the interruption: {}", out.stdout));
    assert!(k < STEPS, "stopped mid-run after {k} steps");
    eprintln!("SIGINT stopped the run after {k} of {STEPS} steps");

    let w = flown(&scenario(&["lyapunov"]), k, true);
    let report = RunReport::new(&w);
    let note = format!(
        "interrupted by Ctrl-C after {k} of {STEPS} steps (t = {:.1} s): the metrics are over \
         the steps flown",
        w.time()
    );
    assert_eq!(out.stdout, format!("{note}\n{}", report.to_table()));
    let mut want = Vec::new();
    write_csv(&w, &report.provenance, &mut want).unwrap_or_else(|e| panic!("{e}"));
    let got = std::fs::read(&csv).unwrap_or_else(|e| panic!("the CSV is written: {e}"));
    assert_eq!(
        got.iter().filter(|&&b| b == b'\n').count() as u64,
        k + 2,
        "a row per step flown, after the comment and the header"
    );
    assert!(got == want, "the CSV is the sequential flight's");
    assert_eq!(
        std::fs::read_dir(&dir).map(|d| d.count()).ok(),
        Some(1),
        "no temporary file left"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
