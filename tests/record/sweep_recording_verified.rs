//! `circumnav sweep --rrd`: a recording the official checker accepts, with
//! one row per grid point for every law's metrics and for the swept value.

use crate::rerun_common;

use std::process::Command;

use rerun_common::{Scratch, assert_verified, circumnav, stderr, venv};

const COUNT_ROWS: &str = r#"
import json, sys
from rerun.experimental import RrdReader
rows, timelines, static = {}, {}, set()
for chunk in RrdReader(sys.argv[1]).stream():
    if chunk.is_static:
        static.add(chunk.entity_path)
        continue
    rows[chunk.entity_path] = rows.get(chunk.entity_path, 0) + chunk.num_rows
    timelines.setdefault(chunk.entity_path, set()).update(chunk.timeline_names)
json.dump({"rows": rows, "timelines": {k: sorted(v) for k, v in timelines.items()}, "static": sorted(static)}, sys.stdout)
"#;

/// The recording's rows per entity and their timelines, read with the
/// official reader.
fn rows(rrd: &std::path::Path, dir: &Scratch) -> serde_json::Value {
    let script = dir.path("count.py");
    std::fs::write(&script, COUNT_ROWS).unwrap_or_else(|e| panic!("{e}"));
    let out = Command::new(venv().join("bin/python"))
        .arg(&script)
        .arg(rrd)
        .output()
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn basin_gain_recording_has_the_basin_share_per_point() {
    let dir = Scratch::new("sweep-basin-rrd");
    let rrd = dir.path("bg.rrd");
    let out = circumnav(
        &["sweep", "basin-gain", "--rrd", &rrd.display().to_string()],
        &[],
    );
    assert!(out.status.success(), "{}", stderr(&out));
    assert_verified(&rrd);
    let v = rows(&rrd, &dir);
    for law in ["gvf-sum", "gvf-normalized"] {
        let path = format!("/sweep/metrics/basin_converged_fraction/{law}");
        assert_eq!(v["rows"][&path], 13, "{path}: {}", v["rows"]);
    }
}

#[test]
fn loiter_ratio_recording_has_a_row_per_point() {
    let dir = Scratch::new("sweep-rrd");
    let rrd = dir.path("lr.rrd");
    let out = circumnav(
        &["sweep", "loiter-ratio", "--rrd", &rrd.display().to_string()],
        &[],
    );
    assert!(out.status.success(), "{}", stderr(&out));
    assert_verified(&rrd);
    let script = dir.path("count.py");
    std::fs::write(&script, COUNT_ROWS).unwrap_or_else(|e| panic!("{e}"));
    let out = Command::new(venv().join("bin/python"))
        .arg(&script)
        .arg(&rrd)
        .output()
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value =
        serde_json::from_slice(&out.stdout).unwrap_or_else(|e| panic!("{e}"));
    for law in ["gvf-sum", "gvf-normalized", "lyapunov"] {
        for metric in [
            "peak_abs_error",
            "steady_rms_error",
            "turn_rate_sign_flips_per_s",
        ] {
            let path = format!("/sweep/metrics/{metric}/{law}");
            assert_eq!(v["rows"][&path], 40, "{path}: {}", v["rows"]);
            assert_eq!(
                v["timelines"][&path],
                serde_json::json!(["point"]),
                "{path}"
            );
        }
    }
    assert_eq!(v["rows"]["/sweep/axes/standoff_ratio"], 40);
    assert!(
        v["static"]
            .as_array()
            .is_some_and(|s| s.iter().any(|e| e == "/sweep/description"))
    );
}
