//! `RERUN=off` in the environment turns the rerun SDK off; `--rrd` asked
//! for a recording, so it records anyway and says so (never an empty file).

use crate::rerun_common;

use rerun_common::*;

#[test]
fn rerun_off_still_records_and_says_so() {
    let dir = Scratch::new("rerun-env-off");
    let rrd = dir.path("off.rrd");
    let out = circumnav(
        &["run", "seed-pulse", "--rrd", rrd.to_str().expect("path")],
        &[("RERUN", "off")],
    );
    let err = stderr(&out);
    assert!(out.status.success(), "{err}");
    assert!(
        err.contains("RERUN=off") && err.contains("recording anyway"),
        "{err}"
    );
    assert_verified(&rrd);
    let rec = read(&rrd);
    for path in per_step_entities(&LAWS) {
        rec.assert_one_row_per_step(&path, SEED_PULSE_STEPS);
    }
    assert!(
        rec.blueprint.iter().any(|(p, _)| p == "/viewport"),
        "the blueprint is there too"
    );
}
