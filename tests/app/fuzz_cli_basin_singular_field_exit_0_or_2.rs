//! The CLI fuzz sample for the commands beside `run` and `sweep`: 36
//! mutated files each through `basin FILE --csv`, `singular FILE --json`
//! and `field FILE --csv` (fixed seed; bases with a `[path]` table and a
//! `[formation]`, so their keys are mutated too). Every run exits 0 or 2
//! (never a panic's 101, an abort's 134, a hang), 2 whenever the library
//! rejects the file, and on 2 the run's folder holds no new file.

use crate::fuzz_support;

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use circumnav::sim::Scenario;
use fuzz_support::Mutator;

const PATH_BASE: &str = r#"dt_s = 0.1
duration_s = 3.0
laws = ["gvf-sum", "gvf-normalized"]

[guidance]
g = 1.0
h = 1.0
orbit = "ccw"

[path]
shape = "superellipse"
a = 12.0
b = 8.0
n = 4.0
orientation_deg = 30.0

[vehicle]
speed = 1.0
turn_rate_max_deg_s = 20.0
start = [-20.0, 0.0]

[target]
start = [0.0, 0.0]

[[target.legs]]
heading_deg = 0.0
speed = 0.2
duration_s = 2.0

[[obstacles]]
center = [15.0, 5.0]
radius = 2.0
"#;

const FORMATION_BASE: &str = r#"dt_s = 0.1
duration_s = 3.0
laws = ["gvf-sum"]

[guidance]
standoff_radius = 4.3

[vehicle]
speed = 1.0
turn_rate_max_deg_s = 20.0
start = [-10.0, 0.0]

[formation]
vehicles = 3
graph = "edges"
method = "speed"

[[formation.edges]]
from = 0
to = 1
lead_deg = 120.0

[[formation.edges]]
from = 1
to = 2
lead_deg = 120.0

[formation.radio]
period_s = 0.2
loss = 0.1
delay_s = 0.3
timeout_s = 1.5
"#;

const RUNS_EACH: usize = 36;
const TIMEOUT: Duration = Duration::from_secs(60);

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

/// Runs `args` with a time limit; the exit code (`None`: killed).
fn run_limited(args: &[String]) -> (Option<i32>, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_circumnav"))
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn circumnav");
    let t0 = Instant::now();
    loop {
        if let Some(status) = child.try_wait().expect("wait") {
            let mut err = String::new();
            if let Some(mut e) = child.stderr.take() {
                let _ = std::io::Read::read_to_string(&mut e, &mut err);
            }
            return (status.code(), err);
        }
        if t0.elapsed() > TIMEOUT {
            let _ = child.kill();
            let _ = child.wait();
            return (None, "killed after the time limit".into());
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

#[test]
fn basin_singular_and_field_exit_0_or_2() {
    let root = std::env::temp_dir().join(format!("circumnav-fuzz-cli3-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&root);
    let mut m = Mutator::new(0xBA51_5EED);
    let mut failures = Vec::new();
    let (mut zero, mut two) = (0, 0);
    for verb in ["basin", "singular", "field"] {
        for i in 0..RUNS_EACH {
            let base = if i % 3 == 2 {
                FORMATION_BASE
            } else {
                PATH_BASE
            };
            let (text, kinds) = if i % 2 == 0 {
                m.mutate(base, 3)
            } else {
                m.mutate_numbers(base, 2)
            };
            let dir: PathBuf = root.join(format!("{verb}-{i:02}"));
            std::fs::create_dir_all(&dir).expect("dir");
            let file = dir.join("in.toml");
            std::fs::write(&file, &text).expect("write");
            let accepted = Scenario::from_toml_str(&text, "in.toml", "in").is_ok();
            let out = dir.join("out.csv").to_string_lossy().into_owned();
            let f = file.to_string_lossy().into_owned();
            let (f, out) = (f.as_str(), out.as_str());
            let args: Vec<String> = match verb {
                "basin" => vec![
                    "basin",
                    f,
                    "--grid",
                    "3",
                    "--headings",
                    "2",
                    "--duration",
                    "3",
                    "--csv",
                    out,
                ],
                "singular" => vec!["singular", f, "--law", "gvf-sum", "--cells", "8", "--json"],
                _ => vec!["field", f, "--law", "gvf-sum", "--grid", "6", "--csv", out],
            }
            .into_iter()
            .map(str::to_owned)
            .collect();
            let (code, err) = run_limited(&args);
            let what =
                format!("{verb} case {i} ({kinds:?}): exit {code:?}: {err}\n--- file ---\n{text}");
            match code {
                Some(0) => {
                    zero += 1;
                    if !accepted {
                        failures.push(format!("the library rejects it, the command flew: {what}"));
                    }
                }
                Some(2) => {
                    two += 1;
                    if listing(&dir) != ["in.toml"] {
                        failures.push(format!("wrote {:?} on exit 2: {what}", listing(&dir)));
                    }
                }
                _ => failures.push(what),
            }
        }
    }
    eprintln!("basin/singular/field fuzz: {zero} exits 0, {two} exits 2");
    let _ = std::fs::remove_dir_all(&root);
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n\n")
    );
    assert!(zero > 0 && two > 0);
}
