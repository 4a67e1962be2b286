//! The app's Formation section (issue 19, item 1): a checkbox flies three
//! vehicles per law; the declared formation and radio sliders then appear
//! and each edit re-flies the world; unchecking flies one vehicle again.

use crate::app_support;

use circumnav::ui::Command;
use eframe::egui::accesskit;
use egui_kittest::kittest::Queryable;

#[test]
fn the_formation_section_flies_and_its_sliders_refly() {
    let mut h = app_support::app("formation_section", "seed-pulse");
    app_support::pause(&mut h);
    let slider = |h: &egui_kittest::Harness<'static, circumnav::ui::App>, label: &str| {
        h.query_by_role_and_label(accesskit::Role::Slider, label)
            .is_some()
    };
    assert!(h.state().scenario().formation.is_none());
    assert!(
        !slider(&h, "formation vehicles N"),
        "a slider without a formation"
    );
    // The checkbox is in the panel (perhaps scrolled out of view, so the
    // command it sends is applied directly).
    assert!(
        h.query_by_label("fly a formation (N vehicles per law)")
            .is_some()
    );
    h.state_mut().apply(Command::SetFormation(true));
    h.run_steps(3);
    let f = h
        .state()
        .scenario()
        .formation
        .clone()
        .expect("the checkbox adds one");
    assert_eq!(f.vehicles, 3);
    assert_eq!(h.state().world().vehicles_per_law(), 3);
    for label in [
        "formation vehicles N",
        "formation gain k",
        "radio loss",
        "radio delay (s)",
    ] {
        assert!(slider(&h, label), "no slider `{label}`");
    }

    // N = 5 (a whole number, whatever the slider's fraction): the world re-flies.
    h.get_by_role_and_label(accesskit::Role::Slider, "formation vehicles N")
        .set_value_accesskit(5.4);
    h.run_steps(3);
    assert_eq!(
        h.state().scenario().formation.as_ref().map(|f| f.vehicles),
        Some(5)
    );
    assert_eq!(h.state().world().vehicles_per_law(), 5);
    h.get_by_role_and_label(accesskit::Role::Slider, "radio loss")
        .set_value_accesskit(0.25);
    h.run_steps(3);
    assert_eq!(
        h.state()
            .scenario()
            .formation
            .as_ref()
            .map(|f| f.radio.loss),
        Some(0.25)
    );

    h.state_mut().apply(Command::SetFormation(false));
    h.run_steps(3);
    assert!(h.state().scenario().formation.is_none());
    assert_eq!(h.state().world().vehicles_per_law(), 1);
}
