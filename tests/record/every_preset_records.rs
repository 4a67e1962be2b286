//! Every preset records: `circumnav run PRESET --rrd FILE` draws the
//! quiver of the scenario's first law by default, so a preset whose laws
//! exclude gvf-normalized (trefoil flies only gvf-parametric) records too
//! (it exited 1, "law `gvf-normalized` does not fly a `trefoil` path").
//! Each file passes the official `rerun rrd verify`. A quiver law that
//! does not fly the path is refused before flying (exit 2), naming the
//! flag.

use crate::rerun_common;

#[test]
fn every_preset_records_with_its_first_laws_quiver() {
    let dir = rerun_common::Scratch::new("every-preset");
    for (name, _) in circumnav::presets::SCENARIO_PRESETS {
        let rrd = dir.path(&format!("{name}.rrd"));
        let out = rerun_common::circumnav(
            &[
                "run",
                name,
                "--duration",
                "2",
                "--field-grid",
                "4",
                "--rrd",
                rrd.to_str().expect("utf-8 path"),
            ],
            &[],
        );
        assert!(
            out.status.success(),
            "{name}: {}\n{}",
            out.status,
            rerun_common::stderr(&out)
        );
        rerun_common::assert_verified(&rrd);
    }
}

#[test]
fn a_quiver_law_that_does_not_fly_the_path_is_refused() {
    let dir = rerun_common::Scratch::new("quiver-law-refused");
    let rrd = dir.path("t.rrd");
    let out = rerun_common::circumnav(
        &[
            "run",
            "trefoil",
            "--duration",
            "2",
            "--field-law",
            "gvf-normalized",
            "--rrd",
            rrd.to_str().expect("utf-8 path"),
        ],
        &[],
    );
    let err = rerun_common::stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("--field-law gvf-normalized"), "{err}");
    assert!(err.contains("does not fly"), "{err}");
    assert!(dir.files().is_empty(), "left {:?}", dir.files());
}
