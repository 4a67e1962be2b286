//! Bad `[formation]` input (issue 13): exit 2 with one message naming the
//! file and `formation.<key>`, nothing written; two vehicles starting at
//! the same point fly, with a warning.

use std::path::PathBuf;
use std::process::Command;

use crate::common;

use common::formation::still_target;

fn scratch() -> PathBuf {
    let d = std::env::temp_dir().join(format!("circumnav-formation-bad-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap_or_else(|e| panic!("{e}"));
    d
}

fn run(name: &str, text: &str) -> (Option<i32>, String, String, PathBuf) {
    let dir = scratch().join(name);
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{e}"));
    let file = dir.join(format!("{name}.toml"));
    std::fs::write(&file, text).unwrap_or_else(|e| panic!("{e}"));
    let csv = dir.join("series.csv");
    let out = Command::new(env!("CARGO_BIN_EXE_circumnav"))
        .arg("run")
        .arg(&file)
        .arg("--csv")
        .arg(&csv)
        .output()
        .unwrap_or_else(|e| panic!("{e}"));
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
        csv,
    )
}

fn formation(body: &str) -> String {
    still_target("\"gvf-sum\"", 5.0, &format!("[formation]\n{body}"))
}

#[test]
fn each_bad_key_exits_2_naming_it() {
    let ellipse = still_target(
        "\"gvf-sum\"",
        5.0,
        "[path]\nshape = \"ellipse\"\na = 6.0\nb = 4.0\n[formation]\nvehicles = 3\nmethod = \"radius\"\n",
    )
    .replace("standoff_radius = 4.285714285714286\n", "");
    let line = still_target(
        "\"gvf-sum\"",
        5.0,
        "[path]\nshape = \"line\"\n[formation]\nvehicles = 2\nmethod = \"speed\"\n",
    )
    .replace("standoff_radius = 4.285714285714286\n", "");
    let cases: Vec<(&str, String, &str, &str)> = vec![
        (
            "zero_vehicles",
            formation("vehicles = 0\n"),
            "`formation.vehicles`",
            "= 0",
        ),
        (
            "too_many",
            formation("vehicles = 65\n"),
            "`formation.vehicles`",
            "65",
        ),
        (
            "edge_to_missing",
            formation(
                "vehicles = 3\ngraph = \"edges\"\n[[formation.edges]]\nfrom = 0\nto = 3\nlead_deg = 120.0\n",
            ),
            "`formation.edges[0].to`",
            "3",
        ),
        (
            "lead_360",
            formation(
                "vehicles = 3\ngraph = \"edges\"\n[[formation.edges]]\nfrom = 0\nto = 1\nlead_deg = 360.0\n",
            ),
            "`formation.edges[0].lead_deg`",
            "360",
        ),
        (
            "lead_minus_400",
            formation(
                "vehicles = 3\ngraph = \"edges\"\n[[formation.edges]]\nfrom = 0\nto = 1\nlead_deg = -400.0\n",
            ),
            "`formation.edges[0].lead_deg`",
            "-400",
        ),
        (
            "loss_above_1",
            formation("vehicles = 3\n[formation.radio]\nloss = 1.5\n"),
            "`formation.radio.loss`",
            "1.5",
        ),
        (
            "loss_negative",
            formation("vehicles = 3\n[formation.radio]\nloss = -0.1\n"),
            "`formation.radio.loss`",
            "-0.1",
        ),
        (
            "negative_delay",
            formation("vehicles = 3\n[formation.radio]\ndelay_s = -0.2\n"),
            "`formation.radio.delay_s`",
            "-0.2",
        ),
        (
            "negative_period",
            formation("vehicles = 3\n[formation.radio]\nperiod_s = -0.2\n"),
            "`formation.radio.period_s`",
            "-0.2",
        ),
        (
            "starts_short",
            formation("vehicles = 3\nstarts = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]\n"),
            "`formation.starts`",
            "2 starts",
        ),
        (
            "start_of_two_numbers",
            formation("vehicles = 2\nstarts = [[1.0, 0.0, 0.0], [0.0, 1.0]]\n"),
            "`formation.starts[1]`",
            "[0, 1]",
        ),
        (
            "radius_off_circle",
            ellipse,
            "`formation.method`",
            "\"radius\"",
        ),
        ("formation_on_a_line", line, "`formation.vehicles`", "2"),
        (
            "unknown_key",
            formation("vehicles = 3\nvehicle = 2\n"),
            "`formation.vehicle`",
            "2",
        ),
    ];
    for (name, text, field, value) in cases {
        let (code, stdout, stderr, csv) = run(name, &text);
        assert_eq!(code, Some(2), "{name}: {stderr}");
        assert!(stdout.is_empty(), "{name}: printed {stdout}");
        assert!(stderr.starts_with("error: "), "{name}: {stderr}");
        assert!(
            stderr.contains(&format!("{name}.toml")),
            "{name}: no file in {stderr}"
        );
        assert!(stderr.contains(field), "{name}: no {field} in {stderr}");
        assert!(
            stderr.contains(value),
            "{name}: no value {value} in {stderr}"
        );
        assert!(!csv.exists(), "{name}: wrote the CSV");
    }
}

#[test]
fn vehicles_at_the_same_start_fly_with_a_warning() {
    let text = formation("vehicles = 2\nstarts = [[-10.0, 0.0, 0.0], [-10.0, 0.0, 90.0]]\n");
    let (code, stdout, stderr, csv) = run("same_start", &text);
    assert_eq!(code, Some(0), "{stderr}");
    assert!(csv.exists());
    let said = format!("{stdout}{stderr}");
    assert!(
        said.contains("formation vehicles 0 and 1 start at the same point"),
        "no warning in {said}"
    );
    // Apart: no such warning.
    let text = formation("vehicles = 2\nstarts = [[-10.0, 0.0, 0.0], [10.0, 0.0, 180.0]]\n");
    let (code, stdout, stderr, _) = run("apart", &text);
    assert_eq!(code, Some(0), "{stderr}");
    assert!(!format!("{stdout}{stderr}").contains("same point"));
}
