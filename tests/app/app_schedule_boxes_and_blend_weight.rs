//! The guidance section's gain schedules and the blend's weight (issue 21,
//! item 6): each gain's box shows the scenario's knots and applies typed
//! ones on Enter (the world re-flies), a bad text is said beside the box
//! and changes nothing, and a gvf-blend flight shows its weight `w` at the
//! vehicle now, the value the law computes there.

use crate::app_support;

use circumnav::field::LawKind;
use circumnav::ui::Command;
use circumnav::ui::schedule_blend::Gain;
use eframe::egui::{self, accesskit};
use egui_kittest::kittest::Queryable;

#[test]
fn knots_typed_fly_and_the_weight_is_shown() {
    let mut h = app_support::app("schedule_blend", "seed-pulse");
    app_support::pause(&mut h);
    for gain in Gain::ALL {
        let b = h.get_by_role_and_label(accesskit::Role::TextInput, gain.label());
        assert_eq!(
            b.value().as_deref(),
            Some(""),
            "{}: no schedule yet",
            gain.label()
        );
    }

    // Typed into G's box and applied with Enter.
    h.get_by_role_and_label(accesskit::Role::TextInput, "G schedule")
        .focus();
    h.run_steps(1);
    h.get_by_role_and_label(accesskit::Role::TextInput, "G schedule")
        .type_text("[[0, 3], [2, 1]]");
    h.run_steps(1);
    h.key_press(egui::Key::Enter);
    h.run_steps(3);
    assert_eq!(
        h.state().scenario().guidance.g_schedule.knots(),
        [[0.0, 3.0], [2.0, 1.0]]
    );
    assert_eq!(
        h.state().world().field_config().guidance.g_schedule.knots(),
        [[0.0, 3.0], [2.0, 1.0]],
        "the world flies it"
    );

    // A bad text is said, and the schedule stays.
    h.get_by_role_and_label(accesskit::Role::TextInput, "H schedule")
        .focus();
    h.run_steps(1);
    h.get_by_role_and_label(accesskit::Role::TextInput, "H schedule")
        .type_text("[1, 2]");
    h.run_steps(1);
    h.key_press(egui::Key::Enter);
    h.run_steps(3);
    assert!(h.state().scenario().guidance.h_schedule.is_empty());
    assert!(
        h.query_by_label_contains("expected [[distance, value]")
            .is_some()
    );

    // The command the box sends, by hand: knots out of order are refused
    // by the scenario's check, its message shown.
    h.state_mut()
        .apply(Command::SetSchedule(Gain::L, vec![[2.0, 1.0], [1.0, 1.0]]));
    h.run_steps(2);
    assert!(h.state().scenario().guidance.l_schedule.is_empty());

    // No weight until gvf-blend flies; then its w at the vehicle now.
    assert!(h.query_by_label_contains("w = ").is_none());
    h.state_mut()
        .apply(Command::SetLawFlown(LawKind::GvfBlend, true));
    h.state_mut().apply(Command::Step);
    h.run_steps(3);
    let w = h.state().world();
    let f = w
        .flights()
        .iter()
        .find(|f| f.name() == "gvf-blend")
        .expect("gvf-blend flies");
    let weight = f
        .law()
        .blend_weight(w.field_config(), &w.target(), f.vehicle.position)
        .expect("a weight");
    let text = format!("gvf-blend: w = {weight:.3} (gvf-sum's share)");
    assert!(h.query_by_label_contains(&text).is_some(), "no `{text}`");
}
