//! One full scene (the obstacle preset flown to t = 60 s: quiver of the
//! total field, obstacles with their half-activation rings, standoff circle,
//! target and three vehicles with trails, axes, legends), drawn by
//! `circumnav field`, matches the golden image within the picture tests'
//! limits (whole image and every 16×16 window; see `tests/picture_support`).
//! `UPDATE_GOLDEN=1` rewrites the golden image, except under `CI`.

use crate::picture_support;
use crate::render_support;

use circumnav::cli::field::command::run;

#[test]
fn full_scene_matches_golden() {
    let out = std::env::temp_dir().join(format!("circumnav-golden-{}.png", std::process::id()));
    let summary = run(&render_support::golden_args(out.clone())).expect("field command");
    assert_eq!(summary.arrows, 24 * 24);
    let got = image::open(&out).expect("rendered PNG").to_rgba8();
    let _ = std::fs::remove_file(&out);
    picture_support::check_against(&render_support::golden_path(), &got, "UPDATE_GOLDEN");
}
