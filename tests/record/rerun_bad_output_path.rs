//! An output the recording cannot be written to fails before the
//! simulation starts, with a clear message and exit code 2, and leaves
//! nothing behind; so do field options that cannot be drawn.

use crate::rerun_common;

use rerun_common::*;

/// Runs a long scenario that must fail before flying; returns stderr.
#[track_caller]
fn fails_before_flying(args: &[&str], dir: &Scratch) -> String {
    let mut all = vec!["run", "seed-pulse", "--duration", "100000"];
    all.extend_from_slice(args);
    let out = circumnav(&all, &[]);
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "exit code 2: {err}");
    assert!(
        out.stdout.is_empty(),
        "nothing was flown (no report): {}",
        String::from_utf8_lossy(&out.stdout)
    );
    assert!(!err.contains("recording:"), "no recording was made: {err}");
    assert!(dir.files().is_empty(), "nothing written: {:?}", dir.files());
    err
}

#[test]
fn missing_folder_fails_with_exit_2() {
    let dir = Scratch::new("rerun-bad-path");
    let target = dir.path("no-such-folder/run.rrd");
    let err = fails_before_flying(&["--rrd", target.to_str().expect("path")], &dir);
    assert!(
        err.contains("cannot write the recording") && err.contains("no-such-folder"),
        "{err}"
    );
}

#[test]
fn folder_as_output_fails_with_exit_2() {
    let dir = Scratch::new("rerun-dir-path");
    let sub = dir.path("sub");
    std::fs::create_dir(&sub).expect("mkdir");
    let out = circumnav(
        &[
            "run",
            "seed-pulse",
            "--duration",
            "100000",
            "--rrd",
            sub.to_str().expect("path"),
        ],
        &[],
    );
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("is a directory"), "{err}");
    assert_eq!(dir.files(), ["sub"]);
    assert!(std::fs::read_dir(&sub).expect("read").next().is_none());
}

#[test]
fn field_part_that_does_not_exist_for_the_law_fails_with_exit_2() {
    let dir = Scratch::new("rerun-bad-field");
    let rrd = dir.path("run.rrd");
    let rrd = rrd.to_str().expect("path");
    let err = fails_before_flying(
        &[
            "--rrd",
            rrd,
            "--field-law",
            "lyapunov",
            "--field-part",
            "convergence",
        ],
        &dir,
    );
    assert!(err.contains("--field-part convergence"), "{err}");
    let err = fails_before_flying(&["--rrd", rrd, "--field-grid", "0"], &dir);
    assert!(err.contains("--field-grid"), "{err}");
    let err = fails_before_flying(&["--rrd", rrd, "--field-law", "nope"], &dir);
    assert!(err.contains("unknown law"), "{err}");
}
