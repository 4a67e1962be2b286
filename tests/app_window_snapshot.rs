//! A snapshot of the whole window (1280×800) on lavapipe, paused at a fixed
//! simulation time, compared with `tests/snapshots/app_window.png` within
//! the bounds of `kittest.toml`. `UPDATE_SNAPSHOTS=1` rewrites it.

mod app_support;

use circumnav::ui::Command;

#[test]
fn whole_window_snapshot() {
    let mut h = app_support::app("snapshot", "seed-obstacles");
    app_support::pause(&mut h);
    h.state_mut().apply(Command::Reset);
    for _ in 0..600 {
        h.state_mut().apply(Command::Step);
    }
    h.run_steps(3);
    assert_eq!(h.state().world().step_index(), 600);
    h.snapshot("app_window");
}
