//! `circumnav field --csv FILE` writes `x,y,vx,vy` for every grid point of
//! the chosen law and part, beside or instead of `--png` (maths §10: paths
//! of any shape reach every command); where a typed φ is NaN the field is
//! zero and a warning counts the points.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use circumnav::field::LawKind;
use circumnav::sim::World;
use glam::DVec2;

fn dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("circumnav-field-csv-{}-{tag}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

fn field(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_circumnav"))
        .arg("field")
        .args(args)
        .output()
        .expect("run circumnav")
}

fn rows(path: &Path) -> Vec<[f64; 4]> {
    let text = std::fs::read_to_string(path).expect("the CSV");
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

fn files(d: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(d)
        .expect("dir")
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

#[test]
fn csv_alone_is_every_grid_point_of_the_law_in_f64() {
    let d = dir("alone");
    let csv = d.join("f.csv");
    let out = field(&[
        "seed-pulse",
        "--law",
        "gvf-sum",
        "--part",
        "law",
        "--grid",
        "8",
        "--csv",
        csv.to_str().expect("the test's own set-up"),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(files(&d), ["f.csv"], "no PNG without --png");
    let rows = rows(&csv);
    assert_eq!(rows.len(), 64);
    // A regular grid, row by row from the bottom.
    let xs: Vec<f64> = rows[..8].iter().map(|r| r[0]).collect();
    for (j, row) in rows.chunks(8).enumerate() {
        for (i, r) in row.iter().enumerate() {
            assert_eq!(r[0], xs[i], "column {i} of row {j}");
            assert_eq!(r[1], row[0][1], "row {j}");
        }
    }
    // Each vector is gvf-sum's law vector at that point, as the
    // simulation's scalar law computes it.
    let s = circumnav::presets::load_scenario("seed-pulse")
        .expect("the test's own set-up")
        .scenario;
    let w = World::new(&s);
    let law = LawKind::GvfSum.law();
    for r in &rows {
        let v = law
            .law_vector(w.field_config(), &w.target(), DVec2::new(r[0], r[1]))
            .vector;
        let scale = v.length().max(1.0);
        assert!(
            (v.x - r[2]).abs() <= 1e-12 * scale && (v.y - r[3]).abs() <= 1e-12 * scale,
            "{r:?} vs {v:?}"
        );
    }
}

#[test]
fn csv_beside_png_and_a_parametric_path() {
    let d = dir("both");
    let (csv, png) = (d.join("f.csv"), d.join("f.png"));
    let out = field(&[
        "figure8",
        "--law",
        "gvf-parametric",
        "--grid",
        "12",
        "--size",
        "320x320",
        "--csv",
        csv.to_str().expect("the test's own set-up"),
        "--png",
        png.to_str().expect("the test's own set-up"),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(files(&d), ["f.csv", "f.png"]);
    let rows = rows(&csv);
    assert_eq!(rows.len(), 144);
    // The total field (default part) is a unit vector everywhere (no
    // obstacles: Eq. 22 is û(law)).
    for r in &rows {
        let len = r[2].hypot(r[3]);
        assert!((len - 1.0).abs() < 1e-9, "{r:?}");
    }
}

#[test]
fn a_nan_region_of_a_typed_phi_is_zero_and_counted() {
    let d = dir("nan");
    let scenario = d.join("s.toml");
    let text = circumnav::presets::SCENARIO_PRESETS
        .iter()
        .find(|(n, _)| *n == "racetrack")
        .expect("the test's own set-up")
        .1
        .replace(
            "shape = \"superellipse\"\na = 40.0\nb = 15.0\nn = 4.0",
            // sqrt(x + 100) is NaN left of x = −100: a quarter of the grid
            // over [−200, 200]².
            "shape = \"expression\"\nphi = \"x^2 + y^2 - 400 + sqrt(x + 100) - sqrt(x + 100)\"",
        );
    assert!(text.contains("expression"));
    std::fs::write(&scenario, text).expect("the test's own set-up");
    let csv = d.join("f.csv");
    let out = field(&[
        scenario.to_str().expect("the test's own set-up"),
        "--law",
        "gvf-sum",
        "--grid",
        "8",
        "--extent=-200,200,-200,200",
        "--size",
        "400x400",
        "--csv",
        csv.to_str().expect("the test's own set-up"),
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    let rows = rows(&csv);
    let left = rows.iter().filter(|r| r[0] < -100.0).count();
    assert!(left > 0 && left < rows.len(), "{left}");
    for r in &rows {
        let zero = r[2] == 0.0 && r[3] == 0.0;
        assert_eq!(zero, r[0] < -100.0, "{r:?}");
        assert!(r[2].is_finite() && r[3].is_finite());
    }
    assert!(
        stderr.contains(&format!("at {left} of 64 grid points")),
        "{stderr}"
    );
}

#[test]
fn a_law_that_does_not_fly_the_shape_and_nothing_to_write_exit_2() {
    let d = dir("bad");
    let csv = d.join("f.csv");
    let out = field(&[
        "trefoil",
        "--law",
        "gvf-sum",
        "--csv",
        csv.to_str().expect("the test's own set-up"),
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("gvf-sum")
            && stderr.contains("trefoil")
            && stderr.contains("gvf-parametric"),
        "{stderr}"
    );
    let out = field(&["seed-pulse"]);
    assert_eq!(out.status.code(), Some(2));
    let out = field(&[
        "seed-pulse",
        "--activation",
        "--csv",
        csv.to_str().expect("the test's own set-up"),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(files(&d).is_empty(), "{:?}", files(&d));
}
