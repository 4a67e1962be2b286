//! 240 mutated files through the binary (`run FILE --json`,
//! `run FILE --csv out.csv`, `sweep FILE --csv out.csv`, 80 each, fixed
//! seed; one in ten also holds a byte that is not UTF-8): every run exits 0 or 2, exactly when the library accepts or
//! rejects the file; on 2 the message names the file and the run's folder
//! holds no new file (partial or not); on 0 the output is whole: JSON with
//! every metric a number, a CSV with every row and only finite numbers.
//!
//! Run time is bounded by construction: the bases are short (40 steps, a
//! three-point sweep), and a mutant that the library accepts with more
//! than [`MAX_WORK`] vehicle-steps (a mutated `duration_s`, `dt_s` or axis)
//! is replaced by the next one before anything runs. A run that still
//! takes over [`TIMEOUT`] is killed and reported as hung.

use crate::fuzz_support;

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use circumnav::sim::Scenario;
use circumnav::sweep::Sweep;
use fuzz_support::Mutator;

/// A short scenario using every section: 40 steps of three laws.
const SCENARIO: &str = r#"name = "short"
dt_s = 0.1
duration_s = 4.0
laws = ["gvf-sum", "gvf-normalized", "lyapunov"]
epsilon = 0.4
peak_after_s = 1.0

[guidance]
standoff_radius = 4.0
g = 1.0
h = 1.0
l = 1.0
plane_offset = 1.0
orbit = "cw"
lyapunov_mode = "exact"

[vehicle]
speed = 1.0
turn_rate_max_deg_s = 20.0
start = [-10.0, 0.0]
heading_deg = 0.0
heading_mode = "bang-bang"

[wind]
speed = 0.2
direction_deg = 45.0

[target]
start = [0.0, 0.0]
after_last_leg = "stop"

[[target.legs]]
heading_deg = 0.0
speed = 0.2
duration_s = 2.0

[[target.legs]]
heading_deg = 90.0
speed = 0.2
duration_s = 1.0

[estimate]
position_noise = 0.05
velocity_noise = 0.01
delay_s = 0.2
seed = 3

[[obstacles]]
center = [5.0, 5.0]
radius = 2.0
weight = 10.0
inner_radius = 0.01
activation = "paper"
"#;

/// A three-point sweep over an inline base like [`SCENARIO`], with a link.
const SWEEP: &str = r#"name = "short-sweep"
metric = "peak_abs_error"
laws = ["gvf-normalized", "lyapunov"]

[base]
dt_s = 0.1
duration_s = 3.0
peak_after_s = 1.0

[base.guidance]
standoff_radius = 4.0
g = 1.0

[base.vehicle]
speed = 1.0
turn_rate_max_deg_s = 20.0
start = [-10.0, 0.0]

[base.target]
after_last_leg = "hold"

[[base.target.legs]]
heading_deg = 0.0
speed = 0.2
duration_s = 1.0

[[base.obstacles]]
center = [5.0, 5.0]
radius = 2.0

[[axes]]
param = "standoff_ratio"
values = { start = 1.2, stop = 2.0, count = 3 }

[[links]]
param = "vehicle.start[0]"
from = "guidance.standoff_radius"
scale = -1.0
offset = -6.0
"#;

/// Runs of each command.
const RUNS_EACH: usize = 80;
/// The most vehicle-steps (steps × laws × points) an accepted mutant may
/// ask for.
const MAX_WORK: u64 = 20_000;
/// A run taking longer than this is killed and reported.
const TIMEOUT: Duration = Duration::from_secs(30);
const SEED: u64 = 0xC11_F022;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Verb {
    RunJson,
    RunCsv,
    SweepCsv,
}

/// One prepared run.
struct Case {
    index: usize,
    verb: Verb,
    /// The file's bytes (one in ten holds a byte that is not UTF-8).
    bytes: Vec<u8>,
    /// What the library says: `Some(work)` accepted, `None` rejected.
    accepted: Option<Accepted>,
}

/// What an accepted mutant should produce.
#[derive(Clone, Copy)]
struct Accepted {
    steps: u64,
    laws: usize,
    points: usize,
}

fn work_dir() -> PathBuf {
    let d = std::env::temp_dir().join(format!("circumnav-fuzz-cli-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("work dir");
    d
}

/// What the library makes of the file's `bytes` read from `file` (not
/// UTF-8: a read error, so rejected).
fn judge(verb: Verb, bytes: &[u8], file: &str) -> Option<Accepted> {
    let text = std::str::from_utf8(bytes).ok()?;
    match verb {
        Verb::RunJson | Verb::RunCsv => {
            Scenario::from_toml_str(text, file, "in")
                .ok()
                .map(|s| Accepted {
                    steps: s.steps(),
                    laws: s.laws.len(),
                    points: 1,
                })
        }
        Verb::SweepCsv => Sweep::from_toml_str(text, file, "in", None)
            .ok()
            .map(|s| Accepted {
                steps: s.base.steps().max(
                    (0..s.len())
                        .filter_map(|i| s.scenario(i).ok())
                        .map(|p| p.steps())
                        .max()
                        .unwrap_or(0),
                ),
                laws: s.base.laws.len(),
                points: s.len(),
            }),
    }
}

/// The cases, drawn in order from one seed; over-long accepted mutants are
/// replaced by the next draw.
fn cases(dir: &Path) -> (Vec<Case>, usize) {
    let mut m = Mutator::new(SEED);
    let mut out = Vec::new();
    let mut replaced = 0;
    for verb in [Verb::RunJson, Verb::RunCsv, Verb::SweepCsv] {
        let base = if verb == Verb::SweepCsv {
            SWEEP
        } else {
            SCENARIO
        };
        let mut made = 0;
        while made < RUNS_EACH {
            let index = out.len();
            // Half the mutants only swap numbers: more of them are
            // accepted, so more runs fly hostile values.
            let (text, _) = if made % 2 == 0 {
                m.mutate(base, 3)
            } else {
                m.mutate_numbers(base, 2)
            };
            let file = dir.join(format!("case-{index:03}")).join("in.toml");
            let mut bytes = text.into_bytes();
            if m.below(10) == 0 {
                let at = m.below(bytes.len() + 1);
                bytes.insert(at, m.pick(&[0xFF_u8, 0xC3, 0x80, 0xFE]));
            }
            let accepted = judge(verb, &bytes, &file.display().to_string());
            if let Some(a) = accepted
                && a.steps * a.laws as u64 * a.points as u64 > MAX_WORK
            {
                replaced += 1;
                continue;
            }
            out.push(Case {
                index,
                verb,
                bytes,
                accepted,
            });
            made += 1;
        }
    }
    (out, replaced)
}

/// The files in `dir`, sorted.
fn listing(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .map(|r| {
            r.filter_map(Result::ok)
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .collect()
        })
        .unwrap_or_default();
    v.sort();
    v
}

/// Every non-optional metric of every law in a `run --json` report is a
/// number, and the report has the laws and samples asked for.
fn check_json(stdout: &str, a: Accepted) -> Result<(), String> {
    let v: serde_json::Value =
        serde_json::from_str(stdout).map_err(|e| format!("stdout is not JSON ({e})"))?;
    let laws = v["laws"].as_array().ok_or("no `laws` array")?;
    if laws.len() != a.laws {
        return Err(format!("{} laws reported, {} flown", laws.len(), a.laws));
    }
    for l in laws {
        if l["samples"].as_u64() != Some(a.steps) {
            return Err(format!("samples {} for {} steps", l["samples"], a.steps));
        }
        for k in [
            "steady_window_start_s",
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
            if !l[k].is_number() {
                return Err(format!("{}: `{k}` is {} (not a number)", l["law"], l[k]));
            }
        }
        for o in l["obstacles"].as_array().ok_or("no `obstacles` array")? {
            for k in ["min_distance", "min_distance_over_radius", "time_inside_s"] {
                if !o[k].is_number() {
                    return Err(format!("{}: obstacle `{k}` is {}", l["law"], o[k]));
                }
            }
        }
    }
    Ok(())
}

/// A CSV written whole: the provenance line, the header, `rows` rows, and
/// every cell but the law's name a finite number.
fn check_csv(path: &Path, rows: usize, text_cols: &[usize]) -> Result<(), String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("no CSV: {e}"))?;
    let lines: Vec<&str> = text.lines().collect();
    if !lines.first().is_some_and(|l| l.starts_with("# circumnav")) {
        return Err("the CSV has no provenance line".to_owned());
    }
    if lines.len() != rows + 2 {
        return Err(format!("{} data rows, {rows} expected", lines.len() - 2));
    }
    let width = lines[1].split(',').count();
    for l in &lines[2..] {
        let cells: Vec<&str> = l.split(',').collect();
        if cells.len() != width {
            return Err(format!(
                "a row of {} cells under {width} columns: {l}",
                cells.len()
            ));
        }
        for (i, c) in cells.iter().enumerate() {
            if text_cols.contains(&i) || c.is_empty() {
                continue;
            }
            if !c.parse::<f64>().is_ok_and(f64::is_finite) {
                return Err(format!("cell {i} is `{c}`: {l}"));
            }
        }
    }
    Ok(())
}

/// Runs one case; `Err` says what went wrong.
fn run_case(c: &Case, dir: &Path, logs: &Path) -> Result<(), String> {
    let case_dir = dir.join(format!("case-{:03}", c.index));
    std::fs::create_dir_all(&case_dir).map_err(|e| e.to_string())?;
    let input = case_dir.join("in.toml");
    std::fs::write(&input, &c.bytes).map_err(|e| e.to_string())?;
    let csv = case_dir.join("out.csv");
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_circumnav"));
    match c.verb {
        Verb::RunJson => cmd.arg("run").arg(&input).arg("--json"),
        Verb::RunCsv => cmd.arg("run").arg(&input).arg("--csv").arg(&csv),
        Verb::SweepCsv => cmd
            .arg("sweep")
            .arg(&input)
            .arg("--csv")
            .arg(&csv)
            .arg("--threads")
            .arg("1"),
    };
    let out_path = logs.join(format!("{:03}.out", c.index));
    let err_path = logs.join(format!("{:03}.err", c.index));
    let stdout = std::fs::File::create(&out_path).map_err(|e| e.to_string())?;
    let stderr = std::fs::File::create(&err_path).map_err(|e| e.to_string())?;
    // CI: no progress bar whatever the terminal.
    let mut child = cmd
        .env_remove("RERUN")
        .env("CI", "1")
        .stdin(Stdio::null())
        .stdout(stdout)
        .stderr(stderr)
        .spawn()
        .map_err(|e| format!("cannot start the binary: {e}"))?;
    let started = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().map_err(|e| e.to_string())? {
            break s;
        }
        if started.elapsed() > TIMEOUT {
            let _ = child.kill();
            let _ = child.wait();
            return Err(format!("still running after {TIMEOUT:?}: killed"));
        }
        std::thread::sleep(Duration::from_millis(2));
    };
    let stdout = std::fs::read_to_string(&out_path).unwrap_or_default();
    let stderr = std::fs::read_to_string(&err_path).unwrap_or_default();
    let left = listing(&case_dir);
    let said = format!("exit {status}\n--- stderr ---\n{stderr}");
    match (status.code(), c.accepted) {
        (Some(2), None) => {
            if !stderr.contains(&input.display().to_string()) {
                return Err(format!("exit 2 without naming the file; {said}"));
            }
            if left != ["in.toml"] {
                return Err(format!("exit 2 but the folder holds {left:?}; {said}"));
            }
            Ok(())
        }
        (Some(0), Some(a)) => {
            let want: &[&str] = match c.verb {
                Verb::RunJson => &["in.toml"],
                _ => &["in.toml", "out.csv"],
            };
            if left != want {
                return Err(format!("exit 0 but the folder holds {left:?}; {said}"));
            }
            match c.verb {
                Verb::RunJson => check_json(&stdout, a),
                Verb::RunCsv => check_csv(&csv, a.steps as usize * a.laws, &[1]),
                Verb::SweepCsv => {
                    // The law and warnings columns hold text.
                    let text = std::fs::read_to_string(&csv).unwrap_or_default();
                    let header: Vec<&str> = text
                        .lines()
                        .nth(1)
                        .map_or(Vec::new(), |h| h.split(',').collect());
                    let text_cols: Vec<usize> = header
                        .iter()
                        .enumerate()
                        .filter(|(_, h)| matches!(**h, "law" | "warnings"))
                        .map(|(i, _)| i)
                        .collect();
                    check_csv(&csv, a.points * a.laws, &text_cols)
                }
            }
            .map_err(|m| format!("{m}; {said}"))
        }
        (code, accepted) => Err(format!(
            "exit code {code:?}, but the library {} the file; {said}",
            if accepted.is_some() {
                "accepts"
            } else {
                "rejects"
            }
        )),
    }
}

#[test]
fn mutated_files_exit_0_or_2_and_leave_nothing_on_2() {
    let dir = work_dir();
    let logs = dir.join("logs");
    std::fs::create_dir_all(&logs).expect("logs dir");
    let (cases, replaced) = cases(&dir);
    let accepted = cases.iter().filter(|c| c.accepted.is_some()).count();
    println!(
        "{} runs: {accepted} accepted, {} rejected; {replaced} over-long mutants replaced",
        cases.len(),
        cases.len() - accepted
    );
    // Both outcomes occur often enough to mean something.
    assert!(accepted >= 20, "only {accepted} accepted mutants");
    assert!(
        cases.len() - accepted >= 100,
        "only {} rejected",
        cases.len() - accepted
    );

    let next = AtomicUsize::new(0);
    let failures = Mutex::new(Vec::new());
    std::thread::scope(|s| {
        for _ in 0..2 {
            s.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    let Some(c) = cases.get(i) else { break };
                    if let Err(m) = run_case(c, &dir, &logs) {
                        failures.lock().expect("failures").push((
                            c.index,
                            format!(
                                "case {} ({:?}): {m}\n--- input ---\n{}",
                                c.index,
                                c.verb,
                                String::from_utf8_lossy(&c.bytes)
                            ),
                        ));
                    }
                }
            });
        }
    });
    let mut failures = failures.into_inner().expect("failures");
    failures.sort_by_key(|f| f.0);
    if failures.is_empty() {
        let _ = std::fs::remove_dir_all(&dir);
        return;
    }
    let shown: Vec<&str> = failures.iter().take(6).map(|f| f.1.as_str()).collect();
    panic!(
        "{} of {} runs failed (files kept in {}); the first {}:\n\n{}",
        failures.len(),
        cases.len(),
        dir.display(),
        shown.len(),
        shown.join("\n\n----------\n\n")
    );
}
