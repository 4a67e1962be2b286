//! Ctrl-C during a long recorded run: the interruption is logged, the
//! recording is finished properly and moved to FILE with every step flown,
//! `rerun rrd verify` accepts it, and the process exits 130 and says so.
//! Until then the file has a temporary name, so FILE is never broken.
//!
//! No guessed sleep: the signal is sent as soon as the recorder says on
//! stderr that it is flying (it says so after the Ctrl-C handler is
//! installed), and the run is far too long to end first on any machine.

use crate::common;
use crate::rerun_common;

use std::process::Command;
use std::time::Duration;

use common::child::Watched;
use rerun_common::*;

/// 10⁸ steps (the most a scenario may ask for): hours of recording, so the signal always lands mid-run.
const STEPS: u64 = 100_000_000;

#[test]
fn ctrl_c_finishes_the_recording_and_exits_130() {
    let dir = Scratch::new("rerun-ctrl-c");
    let rrd = dir.path("long.rrd");
    let mut child = Watched::spawn(
        Command::new(bin())
            .args(["run", "seed-pulse", "--duration", "10000000", "--rrd"])
            .arg(&rrd)
            .env_remove("RERUN"),
    );
    let flying = format!("recording: flying {STEPS} steps to {}", rrd.display());
    assert!(
        child.wait_for_stderr(&flying, Duration::from_secs(120)),
        "no `{flying}` line: {}",
        child.stderr_so_far()
    );
    assert!(!rrd.exists(), "FILE appears only when finished");
    assert!(
        dir.files().iter().any(|f| f.ends_with(".partial")),
        "the recording is written under a temporary name: {:?}",
        dir.files()
    );
    child.interrupt();
    let out = child.finish(Duration::from_secs(120));
    let err = &out.stderr;
    assert_eq!(out.status.code(), Some(130), "exit 130: {err}");
    assert!(err.contains("interrupted") && err.contains("130"), "{err}");
    assert_eq!(
        dir.files(),
        ["long.rrd"],
        "moved into place, no temporary left"
    );
    assert_verified(&rrd);

    let rec = read(&rrd);
    let events = rec.events_with("interrupted (Ctrl-C)");
    assert_eq!(events.len(), 1, "the interruption is an event");
    // Logged at the last step flown, k; the flight stopped mid-run.
    let k = u64::try_from(events[0].0).expect("a step");
    assert!(k < STEPS, "stopped mid-run, after {k} steps");
    eprintln!("SIGINT stopped the run after {k} of {STEPS} steps");
    assert!(
        err.contains(&format!("{k} of {STEPS} steps, interrupted")),
        "the summary says how far it got: {err}"
    );
    for path in per_step_entities(&LAWS) {
        if k == 0 {
            assert!(!rec.temporal.contains_key(&path), "{path}: no step flown");
        } else {
            rec.assert_one_row_per_step(&path, k);
        }
    }
    assert_eq!(rec.events_with("before the interruption").len(), 1);
}
