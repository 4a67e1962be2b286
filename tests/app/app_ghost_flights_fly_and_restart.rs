//! Ghost flights in the app: switched on, the count asked for is scattered
//! over the view from the seed shown, they fly on the simulation's clock
//! (paused, they stand still; one Step moves each by one step) and are
//! drawn as trails (the view's pixels change); Re-seed and any edit of the
//! scenario scatter them again.

use crate::app_support;

use egui_kittest::kittest::Queryable;

#[test]
fn ghosts_fly_on_the_sim_clock_and_restart_on_reseed_and_edit() {
    let mut h = app_support::app("ghosts", "seed-pulse");
    app_support::pause(&mut h);
    assert!(h.state().ghosts().ghosts().is_none(), "off by default");
    let before = h.render().expect("render");

    h.get_by_label("ghost flights").click();
    h.run_steps(2);
    let g = h.state().ghosts().ghosts().expect("ghosts");
    let count = h.state().settings().view.ghosts.count as usize;
    assert_eq!(g.len(), count);
    let seed = g.seed();
    assert!(
        h.query_by_label(&format!("seed {seed}")).is_some(),
        "seed shown"
    );
    let (_, view) = h.state().world_view().expect("a view");
    for i in 0..g.len() {
        let p = g.position(i);
        assert!(
            (view.x[0]..=view.x[1]).contains(&p.x) && (view.y[0]..=view.y[1]).contains(&p.y),
            "ghost {i} at {p} outside the view {view:?}"
        );
    }
    let p0 = g.position(0);
    let restarts = h.state().ghosts().restarts();

    // Paused: they stand still; a Step moves each by one step.
    h.run_steps(5);
    assert_eq!(h.state().ghosts().ghosts().expect("ghosts").position(0), p0);
    h.get_by_label("Step").click();
    h.run_steps(2);
    let g = h.state().ghosts().ghosts().expect("ghosts");
    assert_eq!(g.steps(), 1);
    let s = h.state().scenario();
    let moved = (g.position(0) - p0).length();
    let want = s.vehicle.speed * s.dt_s;
    assert!(
        (moved - want).abs() < 1e-3 * want,
        "moved {moved}, not {want}"
    );
    // Fly a little so the trails grow, then look.
    for _ in 0..6 {
        h.get_by_label("Step").click();
        h.run_steps(1);
    }
    let after = h.render().expect("render");
    let changed = before
        .pixels()
        .zip(after.pixels())
        .filter(|(a, b)| a != b)
        .count();
    assert!(changed > 5_000, "the trails changed only {changed} pixels");

    h.get_by_label("Re-seed").click();
    h.run_steps(2);
    let g = h.state().ghosts().ghosts().expect("ghosts");
    assert_ne!(g.seed(), seed, "a new seed");
    assert_eq!(g.steps(), 0, "scattered again");
    assert_eq!(h.state().ghosts().restarts(), restarts + 1);

    let g_param = circumnav::ui::Param::parse("guidance.g").expect("G");
    h.state_mut()
        .apply(circumnav::ui::Command::SetParam(g_param, 2.0));
    h.run_steps(1);
    assert_eq!(
        h.state().ghosts().restarts(),
        restarts + 2,
        "an edit restarts them"
    );
    assert_eq!(
        h.state().ghosts().key().map(|k| k.scenario.guidance.g),
        Some(2.0)
    );
}
