//! The numbers do not move: `circumnav run --json --csv` of the three
//! scenario presets and `circumnav sweep --csv` of the two sweep presets
//! print exactly the files committed in `tests/golden/outputs/` (written by
//! the build before the redesign of the scenario, metric and report code),
//! apart from the provenance (the build's commit and the scenario's hash)
//! and the metrics added since ([`ADDED_METRICS`]: their keys and columns
//! are taken out before comparing, every other number must match).

use std::path::{Path, PathBuf};
use std::process::Command;

/// Metrics that did not exist when the files were written.
const ADDED_METRICS: [&str; 1] = ["coverage"];

/// The JSON report without the lines of the added metrics.
fn without_added_json(text: &str) -> String {
    text.lines()
        .filter(|l| {
            !ADDED_METRICS
                .iter()
                .any(|m| l.trim_start().starts_with(&format!("\"{m}\": ")))
        })
        .map(|l| format!("{l}\n"))
        .collect()
}

/// A sweep CSV without the columns of the added metrics.
fn without_added_csv(text: &str) -> String {
    let mut lines = text.lines();
    let Some(header) = lines.next() else {
        return String::new();
    };
    let drop: Vec<usize> = header
        .split(',')
        .enumerate()
        .filter(|(_, h)| ADDED_METRICS.contains(h))
        .map(|(i, _)| i)
        .collect();
    std::iter::once(header)
        .chain(lines)
        .map(|l| {
            let cells: Vec<&str> = l
                .split(',')
                .enumerate()
                .filter(|(i, _)| !drop.contains(i))
                .map(|(_, c)| c)
                .collect();
            format!("{}\n", cells.join(","))
        })
        .collect()
}

fn golden(name: &str) -> String {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/golden/outputs")
        .join(name);
    std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

fn scratch(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("circumnav-outputs-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap_or_else(|e| panic!("{e}"));
    d
}

fn circumnav(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_circumnav"))
        .args(args)
        .output()
        .unwrap_or_else(|e| panic!("run circumnav: {e}"));
    assert!(
        out.status.success(),
        "circumnav {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// The JSON report without its trailing `provenance` object.
fn without_provenance_json(text: &str) -> &str {
    let cut = text
        .find(",\n  \"provenance\": {")
        .unwrap_or_else(|| panic!("no provenance in the report:\n{text}"));
    &text[..cut]
}

/// A CSV without its first line (the `#` provenance comment).
fn without_provenance_csv(text: &str) -> &str {
    assert!(text.starts_with("# circumnav "), "no provenance line");
    text.split_once('\n').map_or("", |(_, rest)| rest)
}

#[track_caller]
fn assert_same(what: &str, got: &str, want: &str) {
    if got == want {
        return;
    }
    let line = got
        .lines()
        .zip(want.lines())
        .position(|(a, b)| a != b)
        .unwrap_or(got.lines().count().min(want.lines().count()));
    panic!(
        "{what} differs from the committed output, first at line {}:\n  now:    {:?}\n  before: {:?}",
        line + 1,
        got.lines().nth(line),
        want.lines().nth(line)
    );
}

#[test]
fn run_reports_are_unchanged() {
    let dir = scratch("run");
    for name in ["seed-pulse", "seed-obstacles", "seed-text"] {
        let csv = dir.join(format!("{name}.csv"));
        let json = circumnav(&["run", name, "--json", "--csv", &csv.display().to_string()]);
        assert_same(
            &format!("{name} JSON"),
            &without_added_json(without_provenance_json(&json)),
            &without_added_json(without_provenance_json(&golden(&format!("{name}.json")))),
        );
        let got = std::fs::read_to_string(&csv).unwrap_or_else(|e| panic!("{e}"));
        assert_same(
            &format!("{name} CSV"),
            without_provenance_csv(&got),
            without_provenance_csv(&golden(&format!("{name}.csv"))),
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn sweep_csvs_are_unchanged() {
    let dir = scratch("sweep");
    for name in ["loiter-ratio", "gains-grid"] {
        let csv = dir.join(format!("{name}.csv"));
        circumnav(&["sweep", name, "--csv", &csv.display().to_string()]);
        let got = std::fs::read_to_string(&csv).unwrap_or_else(|e| panic!("{e}"));
        assert_same(
            &format!("{name} CSV"),
            &without_added_csv(without_provenance_csv(&got)),
            &without_added_csv(without_provenance_csv(&golden(&format!("{name}.csv")))),
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
