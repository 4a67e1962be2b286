//! At the end of the scenario's duration the flight pauses with a mark; it
//! can be continued past the end, or reset.

use crate::app_support;

use circumnav::ui::state::RunMode;
use egui_kittest::kittest::Queryable;

#[test]
fn pauses_at_the_end_then_continues_or_resets() {
    let (mut h, _path) = app_support::app_with_toml("end_mark", &app_support::short_scenario(2.0));
    // 2 s at ×1 with kittest's fixed frame time: well within 400 frames.
    for _ in 0..400 {
        h.step();
        if h.state().end_mark().is_some() {
            break;
        }
    }
    let app = h.state();
    assert_eq!(app.end_mark(), Some(2.0));
    assert_eq!(app.run_mode(), RunMode::Paused);
    assert_eq!(app.world().step_index(), app.world().total_steps());
    h.run_steps(5);
    assert_eq!(
        h.state().world().step_index(),
        20,
        "stays paused at the end"
    );
    assert!(
        h.query_all_by_label_contains("end of scenario")
            .next()
            .is_some()
    );

    h.get_by_label("Continue").click();
    h.run_steps(30);
    assert!(
        h.state().world().step_index() > 20,
        "continues past the end"
    );
    assert_eq!(h.state().end_mark(), None);

    h.get_by_label("Reset").click();
    h.run_steps(1);
    assert!(h.state().world().step_index() < 5, "reset to the start");
}
