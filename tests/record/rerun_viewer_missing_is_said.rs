//! `--spawn` without a `rerun` executable on the PATH, and `--connect` to an
//! address where no viewer listens, say so clearly and exit 2 before flying.

use crate::rerun_common;

use rerun_common::*;

#[test]
fn spawn_without_rerun_on_path_says_so() {
    let dir = Scratch::new("rerun-no-viewer");
    let path = dir.0.to_str().expect("path").to_owned();
    let out = circumnav(&["run", "seed-pulse", "--spawn"], &[("PATH", &path)]);
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("no `rerun` executable is on the PATH"),
        "{err}"
    );
    assert!(out.stdout.is_empty(), "nothing flown");
}

#[test]
fn connect_without_a_viewer_says_so() {
    // Port 1 on loopback: nothing listens there.
    let out = circumnav(
        &[
            "run",
            "seed-pulse",
            "--connect",
            "rerun+http://127.0.0.1:1/proxy",
        ],
        &[],
    );
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("no rerun viewer is listening"), "{err}");
    assert!(out.stdout.is_empty(), "nothing flown");
}
