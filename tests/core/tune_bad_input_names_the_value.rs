//! A tuning that cannot start says why, naming the value at fault (the
//! parameter, the range and which end, the objective's column and name,
//! the front's metric), exits 2 before any flight and writes nothing.

use std::process::Command;

fn refused(args: &[&str], needles: &[&str]) {
    refused_on("seed-pulse", args, needles);
}

fn refused_on(scenario: &str, args: &[&str], needles: &[&str]) {
    let dir = std::env::temp_dir().join(format!("circumnav-tune-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{e}"));
    let csv = dir.join("never.csv");
    let out = Command::new(env!("CARGO_BIN_EXE_circumnav"))
        .args(["tune", scenario])
        .args(args)
        .arg("--csv")
        .arg(&csv)
        .output()
        .unwrap_or_else(|e| panic!("{e}"));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
    for n in needles {
        assert!(stderr.contains(n), "{args:?}: {n:?} not in: {stderr}");
    }
    assert!(
        !stderr.contains("tuning "),
        "{args:?}: it started: {stderr}"
    );
    assert!(!csv.exists(), "{args:?}: a CSV was written");
}

const OK: &str = "steady_rms_error";

#[test]
fn a_bad_objective_names_its_column_and_name() {
    refused(
        &[
            "--param",
            "guidance.g",
            "--objective",
            "steady_rms_error + 0.01 * flips",
        ],
        &[
            "--objective",
            "column 27",
            "unknown metric `flips`",
            "steady_turn_rate_sign_flips_per_s",
        ],
    );
    refused(
        &["--param", "guidance.g", "--objective", "steady_rms_error +"],
        &["column 19", "expected a number, a metric"],
    );
    refused(
        &[
            "--param",
            "guidance.g",
            "--objective",
            "2 * (steady_rms_error",
        ],
        &["column 5", "never closed"],
    );
    refused(
        &["--param", "guidance.g", "--objective", "1 + 2"],
        &["names no metric"],
    );
}

#[test]
fn a_bad_parameter_or_range_is_named() {
    refused(
        &["--param", "guidance.q", "--objective", OK],
        &["`guidance.q`", "has no key `q`"],
    );
    refused(
        &["--param", "guidance.g=5:1", "--objective", OK],
        &[
            "`guidance.g`",
            "\"5:1\"",
            "low end 5 must be below the high end 1",
        ],
    );
    refused(
        &["--param", "guidance.g=-1:2", "--objective", OK],
        &["`guidance.g`", "\"-1:2\"", "-1: must be a number ≥ 0"],
    );
    refused(
        &["--param", "guidance.g=0:x", "--objective", OK],
        &["\"x\" is not a number"],
    );
    refused(
        &["--param", "guidance.g=3", "--objective", OK],
        &["\"3\"", "expected lo:hi"],
    );
    refused(
        &["--param", "vehicle.start[0]", "--objective", OK],
        &[
            "vehicle.start[0]",
            "declares no range",
            "vehicle.start[0]=lo:hi",
        ],
    );
    refused(
        &[
            "--param",
            "guidance.g",
            "--param",
            "guidance.g=1:2",
            "--objective",
            OK,
        ],
        &["`guidance.g` is given twice"],
    );
    // A path of the declarations that this scenario lacks: the first knot
    // of a schedule seed-pulse does not have.
    refused(
        &[
            "--param",
            "guidance.g_schedule[0][1]=0:5",
            "--objective",
            OK,
        ],
        &[
            "guidance.g_schedule[0][1]",
            "asks for item 0, but there are 0",
        ],
    );
}

#[test]
fn a_bad_front_budget_or_law_is_named() {
    refused(
        &[
            "--param",
            "guidance.g",
            "--pareto",
            "steady_rms_error,flips",
        ],
        &["--pareto", "front metric \"flips\": not a metric"],
    );
    refused(
        &["--param", "guidance.g", "--pareto", OK],
        &["expected two metrics"],
    );
    refused(
        &[
            "--param",
            "guidance.g",
            "--pareto",
            "steady_rms_error,steady_rms_error",
        ],
        &["two different metrics"],
    );
    refused(
        &[
            "--param",
            "guidance.g",
            "--objective",
            OK,
            "--evaluations",
            "0",
        ],
        &["--evaluations", "evaluations 0: need at least one"],
    );
    refused_on(
        "ellipse-convoy",
        &[
            "--param",
            "guidance.g",
            "--objective",
            OK,
            "--law",
            "lyapunov",
        ],
        &[
            "--law",
            "lyapunov",
            "does not fly this scenario's ellipse path",
        ],
    );
}
