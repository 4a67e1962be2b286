//! Ctrl-C during a long recorded run: the interruption is logged, the
//! recording is finished properly and moved to FILE with every step flown,
//! `rerun rrd verify` accepts it, and the process exits 130 and says so.
//! Until then the file has a temporary name, so FILE is never broken.

mod rerun_common;

use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use rerun_common::*;

#[test]
fn ctrl_c_finishes_the_recording_and_exits_130() {
    let dir = Scratch::new("rerun-ctrl-c");
    let rrd = dir.path("long.rrd");
    // 10⁶ steps: minutes of work, so the signal lands mid-run.
    let mut child = Command::new(bin())
        .args(["run", "seed-pulse", "--duration", "100000", "--rrd"])
        .arg(&rrd)
        .env_remove("RERUN")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start circumnav");

    // The Ctrl-C handler is installed before the temporary file is created,
    // so once it exists the signal is caught.
    let deadline = Instant::now() + Duration::from_secs(60);
    while !dir.files().iter().any(|f| f.ends_with(".partial")) {
        if Instant::now() > deadline || child.try_wait().expect("poll").is_some() {
            let _ = child.kill();
            panic!("the temporary recording never appeared: {:?}", dir.files());
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    assert!(!rrd.exists(), "FILE appears only when finished");
    std::thread::sleep(Duration::from_millis(700));

    let status = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .expect("run kill");
    assert!(status.success(), "kill -INT");
    let deadline = Instant::now() + Duration::from_secs(120);
    while child.try_wait().expect("poll").is_none() {
        if Instant::now() > deadline {
            let _ = child.kill();
            panic!("circumnav did not stop after SIGINT");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    let out = child.wait_with_output().expect("collect output");
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(130), "exit 130: {err}");
    assert!(err.contains("interrupted") && err.contains("130"), "{err}");
    assert_eq!(
        dir.files(),
        ["long.rrd"],
        "moved into place, no temporary left"
    );
    assert_verified(&rrd);

    let rec = read(&rrd);
    let k = rec.rows("/world/target").0;
    assert!(k > 0 && k < 1_000_000, "stopped mid-run after {k} steps");
    for path in per_step_entities(&LAWS) {
        rec.assert_one_row_per_step(&path, k);
    }
    let events = rec.events_with("interrupted (Ctrl-C)");
    assert_eq!(events.len(), 1, "the interruption is an event");
    assert_eq!(events[0].0, k as i64, "logged at the last step flown");
    assert_eq!(rec.events_with("before the interruption").len(), 1);
}
