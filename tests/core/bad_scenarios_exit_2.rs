//! Malformed scenarios: one clear message naming the file, the field and the
//! value; exit code 2; no output file written (not even a partial one).

use std::path::{Path, PathBuf};
use std::process::Command;

const GOOD: &str = r#"dt_s = 0.1
duration_s = 20.0
[guidance]
standoff_radius = 4.0
[vehicle]
speed = 1.0
turn_rate_max_deg_s = 20.0
start = [-10.0, 0.0]
[target]
[[target.legs]]
heading_deg = 0.0
speed = 0.2
duration_s = 50.0
[[obstacles]]
center = [5.0, 10.0]
radius = 5.0
"#;

struct Case {
    name: &'static str,
    text: Option<String>,
    field: &'static str,
    value: &'static str,
}

fn mutate(from: &str, to: &str) -> Option<String> {
    assert!(GOOD.contains(from), "{from}");
    Some(GOOD.replacen(from, to, 1))
}

fn cases() -> Vec<Case> {
    vec![
        Case {
            name: "missing_dt",
            text: mutate("dt_s = 0.1\n", ""),
            field: "`dt_s`",
            value: "(missing)",
        },
        Case {
            name: "unknown_field",
            text: mutate("speed = 1.0", "speed = 1.0\nspeeed = 2.0"),
            field: "`vehicle.speeed`",
            value: "2",
        },
        Case {
            name: "wrong_type",
            text: mutate("dt_s = 0.1", "dt_s = \"fast\""),
            field: "`dt_s`",
            value: "\"fast\"",
        },
        Case {
            name: "negative_radius",
            text: mutate("standoff_radius = 4.0", "standoff_radius = -4.0"),
            field: "`guidance.standoff_radius`",
            value: "-4",
        },
        Case {
            name: "zero_radius",
            text: mutate("standoff_radius = 4.0", "standoff_radius = 0.0"),
            field: "`guidance.standoff_radius`",
            value: "= 0",
        },
        Case {
            name: "zero_speed",
            text: mutate("speed = 1.0", "speed = 0.0"),
            field: "`vehicle.speed`",
            value: "= 0",
        },
        Case {
            name: "negative_dt",
            text: mutate("dt_s = 0.1", "dt_s = -0.1"),
            field: "`dt_s`",
            value: "-0.1",
        },
        Case {
            name: "nan_duration",
            text: mutate("duration_s = 20.0", "duration_s = nan"),
            field: "`duration_s`",
            value: "nan",
        },
        Case {
            name: "zero_turn_rate",
            text: mutate("turn_rate_max_deg_s = 20.0", "turn_rate_max_deg_s = 0"),
            field: "`vehicle.turn_rate_max_deg_s`",
            value: "= 0",
        },
        Case {
            name: "obstacle_without_radius",
            text: mutate("radius = 5.0\n", ""),
            field: "`obstacles[0].radius`",
            value: "(missing)",
        },
        Case {
            name: "empty_legs",
            text: mutate(
                "[[target.legs]]\nheading_deg = 0.0\nspeed = 0.2\nduration_s = 50.0\n",
                "legs = []\n",
            ),
            field: "`target.legs`",
            value: "[]",
        },
        Case {
            name: "negative_leg_speed",
            text: mutate("speed = 0.2", "speed = -0.2"),
            field: "`target.legs[0].speed`",
            value: "-0.2",
        },
        Case {
            name: "unknown_law",
            text: mutate("dt_s = 0.1", "dt_s = 0.1\nlaws = [\"gvf-sum\", \"pid\"]"),
            field: "`laws[1]`",
            value: "\"pid\"",
        },
        Case {
            name: "not_toml",
            text: Some("dt_s = = 0.1\n[vehicle\n".to_owned()),
            field: "not valid TOML",
            value: "line",
        },
        Case {
            name: "missing_file",
            text: None,
            field: "cannot read",
            value: "",
        },
    ]
}

fn scratch() -> PathBuf {
    let d = std::env::temp_dir().join(format!("circumnav-bad-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap_or_else(|e| panic!("{e}"));
    d
}

fn entries(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{e}"))
        .map(|e| {
            e.map(|e| e.file_name().to_string_lossy().into_owned())
                .unwrap_or_default()
        })
        .collect();
    v.sort();
    v
}

#[test]
fn the_good_scenario_runs() {
    let dir = scratch().join("good");
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{e}"));
    let file = dir.join("good.toml");
    std::fs::write(&file, GOOD).unwrap_or_else(|e| panic!("{e}"));
    let out = Command::new(env!("CARGO_BIN_EXE_circumnav"))
        .arg("run")
        .arg(&file)
        .arg("--csv")
        .arg(dir.join("out.csv"))
        .output()
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(dir.join("out.csv").exists());
}

#[test]
fn each_malformed_scenario_is_named_and_exits_2_writing_nothing() {
    let root = scratch();
    let cases = cases();
    assert!(cases.len() >= 10);
    for case in cases {
        let dir = root.join(case.name);
        std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{e}"));
        let file = dir.join(format!("{}.toml", case.name));
        if let Some(text) = &case.text {
            std::fs::write(&file, text).unwrap_or_else(|e| panic!("{e}"));
        }
        let before = entries(&dir);
        let csv = dir.join("series.csv");
        let out = Command::new(env!("CARGO_BIN_EXE_circumnav"))
            .arg("run")
            .arg(&file)
            .arg("--csv")
            .arg(&csv)
            .output()
            .unwrap_or_else(|e| panic!("{e}"));
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{}: {stderr}", case.name);
        assert!(
            out.stdout.is_empty(),
            "{}: printed {}",
            case.name,
            String::from_utf8_lossy(&out.stdout)
        );
        let lines: Vec<&str> = stderr.lines().filter(|l| !l.trim().is_empty()).collect();
        assert!(lines[0].starts_with("error: "), "{}: {stderr}", case.name);
        assert!(
            stderr.contains(&file.display().to_string()),
            "{}: no file name in {stderr}",
            case.name
        );
        assert!(
            stderr.contains(case.field),
            "{}: no field {} in {stderr}",
            case.name,
            case.field
        );
        assert!(
            stderr.contains(case.value),
            "{}: no value {} in {stderr}",
            case.name,
            case.value
        );
        assert_eq!(entries(&dir), before, "{}: wrote something", case.name);
    }
}

#[test]
fn bad_overrides_and_outputs_exit_2() {
    let dir = scratch().join("overrides");
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{e}"));
    let run = |args: &[&str]| {
        Command::new(env!("CARGO_BIN_EXE_circumnav"))
            .args(args)
            .output()
            .unwrap_or_else(|e| panic!("{e}"))
    };
    let out = run(&["run", "seed-pulse", "--duration", "-5"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("duration_s"));
    let out = run(&["run", "no-such-preset"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("seed-pulse"),
        "lists the presets"
    );
    let out = run(&["run", "seed-pulse", "--law", "pid"]);
    assert_eq!(out.status.code(), Some(2));
    let unwritable = dir.join("no-such-dir").join("x.csv");
    let out = run(&[
        "run",
        "seed-pulse",
        "--csv",
        &unwritable.display().to_string(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("x.csv"));
    assert!(out.stdout.is_empty(), "failed before flying");
}
