//! The basin overlay: off until switched on; switched on, its coarsest
//! level (16²) lands off the UI thread and is drawn under the quiver (the
//! world view's pixels change), finer levels follow; an edit of the
//! scenario cancels the job in flight in that very frame (its interrupt
//! flag is raised and no level of the old scenario is drawn after it) and
//! a new job maps the edited scenario.

use std::time::{Duration, Instant};

use crate::app_support;

use circumnav::ui::basin_overlay::BasinStatus;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;

/// Steps the harness until `done` holds (real time: the worker is a thread).
fn until(
    h: &mut Harness<'static, circumnav::ui::App>,
    what: &str,
    done: impl Fn(&circumnav::ui::App) -> bool,
) {
    let start = Instant::now();
    while !done(h.state()) {
        assert!(
            start.elapsed() < Duration::from_secs(120),
            "waited 120 s for {what}"
        );
        h.step();
        std::thread::sleep(Duration::from_millis(10));
    }
}

#[test]
fn basin_overlay_appears_then_an_edit_cancels_and_restarts() {
    let mut h = app_support::app("basin_overlay", "seed-pulse");
    app_support::pause(&mut h);
    h.run_steps(2);
    assert_eq!(h.state().basin_drawn(), None, "off until switched on");
    assert_eq!(h.state().basin().status(), &BasinStatus::Off);
    let before = h.render().expect("render");

    h.get_by_label("basin map").click();
    h.run_steps(1);
    assert!(
        matches!(h.state().basin().status(), BasinStatus::Computing { .. }),
        "{:?}",
        h.state().basin().status()
    );
    let g1 = h.state().basin().generation();
    until(&mut h, "the first level", |a| a.basin_drawn().is_some());
    let (g, n) = h.state().basin_drawn().expect("drawn");
    assert_eq!(g, g1);
    assert!(n >= 16, "{n} cells a side");
    let level = h.state().basin().level().expect("a level");
    assert_eq!(level.cells.len() as u32, n * n);
    // seed-pulse from its default extent: many starts converge, not all
    // cells are alike.
    let shares: Vec<f64> = level.cells.iter().map(|c| c.converged_share).collect();
    assert!(shares.iter().any(|&s| s > 0.5), "{shares:?}");
    let after = h.render().expect("render");
    let changed = before
        .pixels()
        .zip(after.pixels())
        .filter(|(a, b)| a != b)
        .count();
    assert!(
        changed > 50_000,
        "the overlay changed only {changed} pixels"
    );

    // An edit: the job in flight (or done) is dropped in the same frame.
    let g_param = circumnav::ui::Param::parse("guidance.g").expect("G");
    h.state_mut()
        .apply(circumnav::ui::Command::SetParam(g_param, 3.0));
    h.step();
    let g2 = h.state().basin().generation();
    assert_eq!(g2, g1 + 1, "a new job for the edited scenario");
    assert_eq!(
        h.state().basin().cancelled_flags().last(),
        Some(&true),
        "the old job's interrupt flag is raised"
    );
    assert!(
        h.state().basin_drawn().is_none_or(|(g, _)| g == g2),
        "a level of the old scenario was drawn after the edit: {:?}",
        h.state().basin_drawn()
    );
    assert_eq!(
        h.state().basin().key().map(|k| k.scenario.guidance.g),
        Some(3.0)
    );
    until(&mut h, "the edited scenario's first level", |a| {
        a.basin_drawn().is_some_and(|(g, _)| g == g2)
    });
    until(&mut h, "every level", |a| {
        matches!(a.basin().status(), BasinStatus::Done { .. })
    });
    assert_eq!(h.state().basin_drawn(), Some((g2, 64)), "the finest level");

    // Off again: nothing drawn.
    h.get_by_label("basin map").click();
    h.run_steps(2);
    assert_eq!(h.state().basin_drawn(), None);
}
