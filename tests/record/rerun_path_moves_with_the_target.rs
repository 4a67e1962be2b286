//! A recording holds the path (maths §10) as line strips around the origin
//! — the outline and the two edges of its ε band — moved to the target by a
//! per-step translation, so in the viewer the ellipse around the convoy
//! travels with it. Read back with the official reader.

use crate::rerun_common;

use std::process::Command;

use rerun_common::{Scratch, circumnav, stderr, venv};

const READER: &str = r#"
import json, sys
from rerun.experimental import RrdReader

strips, moves = None, []
for chunk in RrdReader(sys.argv[1]).stream():
    if chunk.entity_path != "/world/path":
        continue
    batch = chunk.to_record_batch()
    if chunk.is_static:
        strips = batch.column("LineStrips2D:strips").to_pylist()[-1]
    else:
        steps = batch.column("step").to_pylist()
        moves.extend(zip(steps, batch.column("Transform3D:translation").to_pylist()))
moves.sort(key=lambda m: m[0])
json.dump({"strips": strips, "moves": moves}, sys.stdout)
"#;

#[test]
fn the_ellipse_is_recorded_around_the_target_and_moves_with_it() {
    let dir = Scratch::new("path_moves");
    let rrd = dir.path("ec.rrd");
    let out = circumnav(
        &[
            "run",
            "ellipse-convoy",
            "--duration",
            "20",
            "--rrd",
            rrd.to_str().expect("the test's own set-up"),
        ],
        &[],
    );
    assert!(out.status.success(), "{}", stderr(&out));
    let script = dir.path("read.py");
    std::fs::write(&script, READER).expect("the test's own set-up");
    let read = Command::new(venv().join("bin/python"))
        .arg(&script)
        .arg(&rrd)
        .output()
        .expect("run the rerun reader");
    assert!(
        read.status.success(),
        "{}",
        String::from_utf8_lossy(&read.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&read.stdout).expect("the test's own set-up");

    // Three strips: the ellipse a = 45, b = 15 around the origin, and its
    // band's edges ε = 0.05 × 90 = 4.5 either side (by the normal offset:
    // at the ends of the axes exactly a ± ε and b ± ε).
    let strips = v["strips"].as_array().expect("static strips");
    assert_eq!(strips.len(), 3, "outline and two band edges");
    let pts = |k: usize| -> Vec<[f64; 2]> {
        strips[k]
            .as_array()
            .expect("the test's own set-up")
            .iter()
            .map(|p| {
                [
                    p[0].as_f64().expect("the test's own set-up"),
                    p[1].as_f64().expect("the test's own set-up"),
                ]
            })
            .collect()
    };
    let outline = pts(0);
    assert!(outline.len() > 100);
    for [x, y] in &outline {
        let q = (x / 45.0).powi(2) + (y / 15.0).powi(2);
        assert!((q - 1.0).abs() < 1e-4, "({x}, {y}) is off the ellipse: {q}");
    }
    let reach = |k: usize| pts(k).iter().map(|p| p[0].abs()).fold(0.0, f64::max);
    let mut edges = [reach(1), reach(2)];
    edges.sort_by(f64::total_cmp);
    assert!(
        (edges[0] - 40.5).abs() < 0.01 && (edges[1] - 49.5).abs() < 0.01,
        "{edges:?}"
    );

    // One translation a step, the target's position: east at 0.2.
    let moves = v["moves"].as_array().expect("the test's own set-up");
    assert_eq!(moves.len(), 200, "one per step of 20 s at dt 0.1");
    for m in moves {
        let k = m[0].as_f64().expect("the test's own set-up");
        let t = &m[1][0];
        let x = t[0].as_f64().expect("the test's own set-up");
        assert!((x - 0.2 * 0.1 * k).abs() < 1e-4, "step {k}: {t}");
        assert_eq!(t[1].as_f64(), Some(0.0));
    }
}
