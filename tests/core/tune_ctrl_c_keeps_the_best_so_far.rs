//! Ctrl-C stops a tuning between flights: exit 130, and what it writes is
//! what was flown: the CSV's rows (fewer than the budget), the best
//! scenario of those rows (its parameters those of the row with the least
//! objective) and the summary saying so.
//!
//! No guessed sleep: SIGINT goes as soon as the tuning says on stderr that
//! it has started (said after the handler is installed), and 10⁹ flights
//! cannot be flown first on any machine.

use std::process::Command;
use std::time::Duration;

use circumnav::sim::Scenario;

use crate::common::child::Watched;

#[test]
fn the_best_so_far_is_written_and_reported() {
    let dir = std::env::temp_dir().join(format!("circumnav-tune-ctrl-c-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{e}"));
    let (csv, best) = (dir.join("all.csv"), dir.join("best.toml"));
    let mut child = Watched::spawn(
        Command::new(env!("CARGO_BIN_EXE_circumnav"))
            .args(["tune", "seed-pulse", "--law", "gvf-sum"])
            .args(["--param", "guidance.g", "--param", "guidance.h"])
            .args(["--objective", "steady_rms_error"])
            .args(["--evaluations", "1000000000", "--threads", "2"])
            .arg("--csv")
            .arg(&csv)
            .arg("--best")
            .arg(&best),
    );
    assert!(
        child.wait_for_stderr(
            "tuning guidance.g, guidance.h for gvf-sum",
            Duration::from_secs(120)
        ),
        "no start line: {}",
        child.stderr_so_far()
    );
    // Let some flights land, so there is a best to keep.
    std::thread::sleep(Duration::from_millis(300));
    child.interrupt();
    let out = child.finish(Duration::from_secs(120));
    assert_eq!(out.status.code(), Some(130), "exit 130: {}", out.stderr);
    assert!(
        out.stderr.contains("interrupted by Ctrl-C after"),
        "{}",
        out.stderr
    );
    let text = std::fs::read_to_string(&csv).unwrap_or_else(|e| panic!("{e}"));
    assert!(
        text.lines()
            .next()
            .unwrap_or_default()
            .ends_with(" interrupted")
    );
    let mut lines = text.lines().skip(1);
    let header: Vec<&str> = lines.next().unwrap_or_default().split(',').collect();
    let col = |n: &str| {
        header
            .iter()
            .position(|h| *h == n)
            .unwrap_or_else(|| panic!("{n}"))
    };
    let rows: Vec<Vec<f64>> = lines
        .map(|l| {
            let c: Vec<&str> = l.split(',').collect();
            [col("guidance.g"), col("guidance.h"), col("objective")]
                .iter()
                .map(|&i| c[i].parse().unwrap_or(f64::INFINITY))
                .collect()
        })
        .collect();
    let n = rows.len();
    eprintln!("SIGINT stopped the tuning after {n} flights");
    assert!(n > 0 && n < 1_000_000_000);
    assert!(
        out.stdout.contains(&format!("{n} flights of gvf-sum")),
        "{}",
        out.stdout
    );
    let least = rows
        .iter()
        .min_by(|a, b| a[2].total_cmp(&b[2]))
        .unwrap_or_else(|| panic!("rows"));
    let s = Scenario::from_file(&best).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!([s.guidance.g, s.guidance.h], [least[0], least[1]]);
    let _ = std::fs::remove_dir_all(&dir);
}
