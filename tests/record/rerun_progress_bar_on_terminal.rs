//! A recorded run draws a progress bar on stderr once it has taken more
//! than a second, when stderr is a terminal (a pseudo-terminal from
//! util-linux `script`); never on a pipe, never with `CI` set.
//!
//! Nothing here depends on how fast the machine is: the runs are far too
//! long to end by themselves (10⁸ steps); the terminal case waits for the
//! bar to appear, then types Ctrl-C; the other cases let more than the
//! bar's one second pass before interrupting, and no bar may come.
//! (What the bar draws, and when, is pinned on a fake clock in
//! `progress_bar_on_a_fake_clock.rs`.)

use crate::common;
use crate::rerun_common;

use std::process::Command;

use common::child::{BAR, piped_run, quote, terminal_run};
use rerun_common::*;

const STEPS: &str = "100000000";

fn flying(rrd: &std::path::Path) -> String {
    format!("recording: flying {STEPS} steps to {}", rrd.display())
}

#[test]
fn a_bar_on_a_terminal() {
    let dir = Scratch::new("rerun-progress-tty");
    let rrd = dir.path("long.rrd");
    let line = format!(
        "exec {} run seed-pulse --duration 10000000 --rrd {} > /dev/null",
        quote(bin()),
        quote(&rrd.display().to_string())
    );
    let out = terminal_run(&line, &[], &flying(&rrd), true);
    let transcript = out.stdout;
    assert_eq!(out.status.code(), Some(130), "{transcript:?}");
    assert!(transcript.contains(BAR), "{transcript:?}");
    assert!(
        transcript.contains("recording: wrote"),
        "the recording is finished: {transcript:?}"
    );
    // The summary comes after the bar, on a cleared line.
    let bar_at = transcript.rfind(BAR).unwrap_or(0);
    let summary_at = transcript.rfind("recording: wrote").unwrap_or(0);
    assert!(bar_at < summary_at, "{transcript:?}");
    assert_verified(&rrd);
}

#[test]
fn no_bar_with_ci_set() {
    let dir = Scratch::new("rerun-progress-ci");
    let rrd = dir.path("long.rrd");
    let line = format!(
        "exec {} run seed-pulse --duration 10000000 --rrd {} > /dev/null",
        quote(bin()),
        quote(&rrd.display().to_string())
    );
    let out = terminal_run(&line, &[("CI", "true")], &flying(&rrd), false);
    assert_eq!(out.status.code(), Some(130), "{:?}", out.stdout);
    assert!(out.stdout.contains("recording: wrote"), "{:?}", out.stdout);
    assert!(!out.stdout.contains(BAR), "CI is set: {:?}", out.stdout);
}

#[test]
fn no_bar_on_a_pipe() {
    let dir = Scratch::new("rerun-progress-pipe");
    let rrd = dir.path("long.rrd");
    let out = piped_run(
        Command::new(bin())
            .args(["run", "seed-pulse", "--duration", "10000000", "--rrd"])
            .arg(&rrd)
            .env_remove("RERUN")
            .env_remove("CI"),
        &flying(&rrd),
    );
    assert_eq!(out.status.code(), Some(130), "{}", out.stderr);
    assert!(out.stderr.contains("recording: wrote"), "{}", out.stderr);
    assert!(
        !out.stderr.contains(BAR),
        "stderr is a pipe: {}",
        out.stderr
    );
}
