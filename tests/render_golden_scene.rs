//! One full scene (the obstacle preset flown to t = 60 s: quiver of the
//! total field, obstacles with their half-activation rings, standoff circle,
//! target and three vehicles with trails, axes, legends) matches the golden
//! image within a tolerance that absorbs lavapipe/driver rounding.
//! `UPDATE_GOLDEN=1` rewrites the golden image.

use std::path::PathBuf;

use circumnav::render::cli::{FieldArgs, run};

#[test]
fn full_scene_matches_golden() {
    let golden =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/golden/seed_obstacles_t60.png");
    let out = std::env::temp_dir().join(format!("circumnav-golden-{}.png", std::process::id()));
    let args = FieldArgs {
        scenario: "seed-obstacles".to_owned(),
        law: Some("gvf-normalized".to_owned()),
        part: Some("total".to_owned()),
        unit_arrows: true,
        grid: 24,
        size: "480x480".to_owned(),
        extent: None,
        color_scale: "log".to_owned(),
        time: 60.0,
        trajectory: true,
        activation: false,
        title: None,
        png: out.clone(),
    };
    let summary = run(&args).expect("field command");
    assert_eq!(summary.arrows, 24 * 24);
    let got = image::open(&out).expect("rendered PNG").to_rgba8();
    let _ = std::fs::remove_file(&out);
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        got.save(&golden).expect("write golden");
        return;
    }
    let want = image::open(&golden)
        .unwrap_or_else(|e| {
            panic!(
                "golden {} missing ({e}); UPDATE_GOLDEN=1 writes it",
                golden.display()
            )
        })
        .to_rgba8();
    assert_eq!(got.dimensions(), want.dimensions());
    let mut sum = 0u64;
    let mut big = 0usize;
    for (a, b) in got.pixels().zip(want.pixels()) {
        let d = (0..4)
            .map(|k| (i32::from(a.0[k]) - i32::from(b.0[k])).unsigned_abs())
            .max()
            .unwrap_or(0);
        sum += u64::from(d);
        if d > 48 {
            big += 1;
        }
    }
    let n = (got.width() * got.height()) as f64;
    let mean = sum as f64 / n;
    let big_frac = big as f64 / n;
    if mean > 1.0 || big_frac > 0.002 {
        let keep = std::env::temp_dir().join("circumnav-golden-actual.png");
        let _ = got.save(&keep);
        panic!(
            "differs from {}: mean channel diff {mean:.3} (limit 1.0), {:.3}% pixels off by > 48 \
             (limit 0.2%); actual saved to {}",
            golden.display(),
            big_frac * 100.0,
            keep.display()
        );
    }
}
