//! `circumnav field --csv`: the grid's order, spacing and extent against
//! the cell centres worked by hand, and gvf-parametric's vectors at points
//! where χ is worked by hand (k1 ≠ k2, so swapping them fails).

use std::path::PathBuf;
use std::process::Command;

fn dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("circumnav-field-grid-{}-{tag}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

fn field_rows(args: &[&str]) -> Vec<[f64; 4]> {
    let out = Command::new(env!("CARGO_BIN_EXE_circumnav"))
        .arg("field")
        .args(args)
        .output()
        .expect("run circumnav");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let csv = args
        .iter()
        .position(|a| *a == "--csv")
        .map(|i| args[i + 1])
        .expect("--csv");
    let text = std::fs::read_to_string(csv).expect("the CSV");
    let mut lines = text.lines();
    // The provenance line of `run`'s CSV, then the header.
    let provenance = lines.next().expect("a provenance line");
    assert!(
        provenance.starts_with("# circumnav ") && provenance.contains(" scenario_sha256 "),
        "{provenance}"
    );
    assert_eq!(lines.next(), Some("x,y,vx,vy"));
    lines
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|c| c.parse().expect(c)).collect();
            <[f64; 4]>::try_from(v).expect("four columns")
        })
        .collect()
}

#[test]
fn the_extent_given_is_sampled_whatever_the_pictures_shape() {
    // A square extent in a wide picture: 9 cells of exactly 1 a side in x
    // and in y (the picture's own grid would follow its 3:2 layout), the
    // centres −4 … 4 exact in f64.
    let d = dir("extent");
    let csv = d.join("f.csv");
    let rows = field_rows(&[
        "seed-pulse",
        "--law",
        "gvf-normalized",
        "--grid",
        "9",
        "--extent=-4.5,4.5,-4.5,4.5",
        "--size",
        "300x200",
        "--csv",
        csv.to_str().expect("path"),
    ]);
    assert_eq!(rows.len(), 81);
    for (k, r) in rows.iter().enumerate() {
        let (i, j) = ((k % 9) as f64, (k / 9) as f64);
        assert_eq!([r[0], r[1]], [i - 4.0, j - 4.0], "row {k}");
    }
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn rows_are_the_cell_centres_bottom_row_first_x_fastest() {
    // Extent [−10, 10]², 4 cells a side: along x spacing 5, centres −7.5,
    // −2.5, 2.5, 7.5; row j (from the bottom) then column i.
    let d = dir("order");
    let csv = d.join("f.csv");
    let rows = field_rows(&[
        "seed-pulse",
        "--law",
        "gvf-sum",
        "--grid",
        "4",
        "--extent=-10,10,-10,10",
        "--size",
        "200x200",
        "--csv",
        csv.to_str().expect("path"),
    ]);
    let c = [-7.5, -2.5, 2.5, 7.5];
    assert_eq!(rows.len(), 16);
    // The picture's map is wider than tall here, so the view keeps the
    // extent's x range exactly and widens its y range about the extent's
    // centre (0): the rows are evenly spaced by some dy, symmetric about
    // 0 (−1.5dy, −0.5dy, 0.5dy, 1.5dy) and cover [−10, 10].
    let dy = rows[4][1] - rows[0][1];
    assert!(
        4.0 * dy >= 20.0 - 1e-9,
        "the rows span {} < the extent's 20",
        4.0 * dy
    );
    for (k, r) in rows.iter().enumerate() {
        let (i, j) = (k % 4, k / 4);
        let y = (j as f64 - 1.5) * dy;
        assert!(
            (r[0] - c[i]).abs() < 1e-12 && (r[1] - y).abs() < 1e-9 * dy.max(1.0),
            "row {k}: ({}, {}), want ({}, {y})",
            r[0],
            r[1],
            c[i]
        );
    }
}

#[test]
fn gvf_parametric_on_the_figure8_with_unequal_gains() {
    // figure8 (Gerono a = 20, ccw, β = 0.05) with k1 = 2, k2 = ½. Extent
    // [−31.5, 31.5]², 3 cells: centres −21, 0, 21. At (21, 0) the closest
    // path point is f(0) = (20, 0), where f′ = (−a sin 0, a cos 0) =
    // (0, 20), F′ = sβf′ = (0, 1); φ = d' − F = (1, 0):
    // χ_h = (F1′ − k1φ1, F2′ − k2φ2) = (−2, 1), so the unit vector is
    // (−2, 1)/√5. At (−21, 0): f(π) = (−20, 0), f′(π) = (0, 20 cos 2π) =
    // (0, 20), φ = (−1, 0): χ_h = (2, 1), unit (2, 1)/√5.
    let d = dir("param");
    let text = circumnav::presets::SCENARIO_PRESETS
        .iter()
        .find(|(n, _)| *n == "figure8")
        .expect("preset")
        .1
        .replace("k1 = 1.0\nk2 = 1.0", "k1 = 2.0\nk2 = 0.5");
    assert!(text.contains("k1 = 2.0"));
    let scenario = d.join("s.toml");
    std::fs::write(&scenario, text).expect("write");
    let csv = d.join("f.csv");
    let rows = field_rows(&[
        scenario.to_str().expect("path"),
        "--law",
        "gvf-parametric",
        "--grid",
        "3",
        "--extent=-31.5,31.5,-31.5,31.5",
        "--size",
        "300x300",
        "--csv",
        csv.to_str().expect("path"),
    ]);
    let at = |x: f64, y: f64| {
        rows.iter()
            .find(|r| (r[0] - x).abs() < 1e-9 && (r[1] - y).abs() < 1e-9)
            .unwrap_or_else(|| panic!("no row at ({x}, {y}): {rows:?}"))
    };
    let s5 = 5f64.sqrt();
    for (p, want) in [
        ((21.0, 0.0), (-2.0 / s5, 1.0 / s5)),
        ((-21.0, 0.0), (2.0 / s5, 1.0 / s5)),
    ] {
        let r = at(p.0, p.1);
        assert!(
            (r[2] - want.0).abs() < 1e-9 && (r[3] - want.1).abs() < 1e-9,
            "at {p:?}: ({}, {}), want {want:?}",
            r[2],
            r[3]
        );
    }
}
