//! A snapshot of the whole window (1280×800) on lavapipe, paused at a fixed
//! simulation time, compared with `tests/snapshots/app_window.png` within
//! the picture tests' limits (whole image and every 16×16 window; see
//! `tests/picture_support`). `UPDATE_SNAPSHOTS=1` rewrites it, except
//! under `CI`; nothing is written beside it otherwise.

use crate::app_support;
use crate::picture_support;

#[test]
fn whole_window_snapshot() {
    let got = app_support::snapshot_image("snapshot", Default::default());
    picture_support::check_against(&app_support::snapshot_path(), &got, "UPDATE_SNAPSHOTS");
}
