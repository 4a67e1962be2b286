//! `circumnav basin … --rrd FILE`: the recording passes `rerun rrd verify`
//! and rerun's official reader finds, per law, the converged-share map
//! (an image), its verdicts' shares and the singular points of its total
//! field (labelled points) beside the path, with a blueprint view of each.

use crate::rerun_common as rc;

#[test]
fn basin_recording_has_each_laws_map_and_singular_points() {
    let dir = rc::Scratch::new("basin-rrd");
    let rrd = dir.path("basin.rrd");
    let out = rc::circumnav(
        &[
            "basin",
            "seed-obstacles",
            "--law",
            "gvf-sum",
            "--law",
            "gvf-normalized",
            "--grid",
            "8",
            "--headings",
            "2",
            "--rrd",
            rrd.to_str().expect("utf-8"),
        ],
        &[],
    );
    assert!(out.status.success(), "{}", rc::stderr(&out));
    assert_eq!(dir.files(), ["basin.rrd"], "only the recording is left");
    rc::assert_verified(&rrd);
    let r = rc::read(&rrd);
    for law in ["gvf-sum", "gvf-normalized"] {
        for e in [
            format!("/basin/{law}/converged_share"),
            format!("/basin/{law}/summary"),
            format!("/singular/{law}/points"),
            format!("/singular/{law}/path"),
        ] {
            assert!(
                r.static_entities.contains(&e),
                "no static {e}; found {:?}",
                r.static_entities
            );
        }
    }
    let bp = serde_json::to_string(&r.blueprint).expect("json");
    for name in [
        "gvf-sum: converged share",
        "gvf-normalized: singular points (total field, t = 0)",
    ] {
        assert!(bp.contains(name), "no blueprint view {name:?}");
    }
}
