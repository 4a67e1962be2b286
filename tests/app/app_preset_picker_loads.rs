//! Picking a preset in the side panel loads it (and seed-text's feasibility
//! warnings are shown).

use crate::app_support;

use egui_kittest::kittest::Queryable;

#[test]
fn picking_a_preset_loads_it() {
    let mut h = app_support::app("preset_picker", "seed-pulse");
    assert_eq!(h.state().scenario().name, "seed-pulse");
    h.get_by_role_and_label(eframe::egui::accesskit::Role::ComboBox, "preset")
        .click();
    h.run_steps(3);
    h.get_by_label("seed-text").click();
    h.run_steps(3);
    let app = h.state();
    assert_eq!(app.scenario().name, "seed-text");
    assert_eq!(app.source(), "preset:seed-text");
    assert_eq!(app.scenario().vehicle.speed, 5.0);
    assert_eq!(app.world().scenario(), app.scenario());
    assert!(app.world().step_index() < 10, "the flight restarted");
    assert!(!app.flying().warnings.is_empty());
    // The warning is on screen, not only in the state.
    assert!(
        h.query_all_by_label_contains("NOT FLYABLE AS SET")
            .next()
            .is_some(),
        "seed-text's warning is shown"
    );
}
