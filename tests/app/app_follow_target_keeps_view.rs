//! "follow target": the target stays at the same place on screen while it
//! moves, and toggling the box does not make the view jump.

use crate::app_support;

use egui_kittest::kittest::Queryable;

#[test]
fn following_keeps_the_target_still_on_screen() {
    let mut h = app_support::app("follow", "seed-pulse");
    app_support::pause(&mut h);
    let c0 = h.state().world().target().position;
    let before = app_support::screen(&h, c0);
    h.get_by_label("follow target").click();
    h.run_steps(2);
    assert!(h.state().settings().view.follow_target);
    let after = app_support::screen(&h, c0);
    assert!(
        (after - before).length() < 1e-3,
        "view jumped: {before:?} -> {after:?}"
    );
    for _ in 0..200 {
        h.state_mut().apply(circumnav::ui::Command::Step);
    }
    h.run_steps(2);
    let c1 = h.state().world().target().position;
    assert!((c1 - c0).length() > 1.0, "the target moved");
    let now = app_support::screen(&h, c1);
    assert!(
        (now - before).length() < 1e-3,
        "target moved on screen: {before:?} -> {now:?}"
    );
}
