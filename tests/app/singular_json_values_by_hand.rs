//! `circumnav singular --json` gives the values, not only the types: the
//! figure8 preset (Gerono, a = 20) under gvf-sum has exactly three
//! singular points, worked by hand in
//! `tests/core/singular_kinds_and_indices_by_hand.rs`: the saddle at the
//! crossing (index −1) and an unstable node at (±a/√2, 0) (index +1).

use std::process::Command;

#[test]
fn figure8_gvf_sum_three_points() {
    let out = Command::new(env!("CARGO_BIN_EXE_circumnav"))
        .args([
            "singular",
            "figure8",
            "--law",
            "gvf-sum",
            "--part",
            "law",
            "--extent",
            "-30,30,-30,30",
            "--json",
        ])
        .output()
        .expect("run circumnav");
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON on stdout");
    let points = v["points"].as_array().expect("points");
    let got: Vec<(f64, f64, i64, String)> = points
        .iter()
        .map(|p| {
            (
                p["x"].as_f64().expect("x is a number"),
                p["y"].as_f64().expect("y is a number"),
                p["index"].as_i64().expect("index is a whole number"),
                p["kind"].as_str().expect("kind is a string").to_owned(),
            )
        })
        .collect();
    let x = 20.0 / 2f64.sqrt();
    // Sorted by position (x, then y).
    let want = [
        (-x, 0.0, 1, "unstable-node"),
        (0.0, 0.0, -1, "saddle"),
        (x, 0.0, 1, "unstable-node"),
    ];
    assert_eq!(got.len(), 3, "{got:?}");
    for (g, w) in got.iter().zip(want) {
        assert!(
            (g.0 - w.0).abs() < 1e-6 && (g.1 - w.1).abs() < 1e-6 && g.2 == w.2 && g.3 == w.3,
            "got {g:?}, want {w:?}"
        );
    }
}
