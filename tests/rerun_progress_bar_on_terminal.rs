//! A recorded run longer than a second draws a progress bar on stderr when
//! stderr is a terminal (here a pseudo-terminal from util-linux `script`),
//! and draws nothing when stderr is not one.

mod rerun_common;

use std::process::Command;

use rerun_common::*;

const BAR: &str = "%  t = ";

#[test]
fn progress_bar_only_on_a_terminal() {
    let dir = Scratch::new("rerun-progress");
    let rrd = dir.path("long.rrd");
    // 3 · 10⁴ steps: seconds of work on any machine.
    let cmd = format!(
        "{} run seed-pulse --duration 3000 --rrd {} > /dev/null",
        bin(),
        rrd.display()
    );
    let out = Command::new("script")
        .args(["-qec", &cmd, "/dev/null"])
        .output()
        .expect("this test needs util-linux `script` (Debian: bsdutils) for a pseudo-terminal");
    let transcript = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{transcript}");
    assert!(
        transcript.contains(BAR),
        "a bar on the terminal: {transcript}"
    );
    assert!(transcript.contains("recording: wrote"), "{transcript}");

    let piped = circumnav(
        &[
            "run",
            "seed-pulse",
            "--duration",
            "3000",
            "--rrd",
            rrd.to_str().expect("path"),
        ],
        &[],
    );
    let err = stderr(&piped);
    assert!(piped.status.success(), "{err}");
    assert!(!err.contains(BAR), "no bar when stderr is a pipe: {err}");
}
