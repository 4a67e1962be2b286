//! Small things a user of the app notices: off a circle the error plot's
//! axis says "distance to the path" (on a circle, `ρ − r`), and the `β`
//! slider is there exactly when gvf-parametric flies.

use crate::app_support;

use circumnav::field::path::ShapeKind;
use circumnav::ui::plots::error_axis_label;
use eframe::egui::accesskit;
use egui_kittest::kittest::Queryable;

#[test]
fn error_axis_names_the_distance_off_circles() {
    assert!(error_axis_label(ShapeKind::Circle).contains("ρ - r"));
    for kind in [ShapeKind::Ellipse, ShapeKind::Gerono, ShapeKind::Line] {
        let label = error_axis_label(kind);
        assert!(label.contains("distance to the path"), "{kind:?}: {label}");
        assert!(!label.contains("ρ"), "{kind:?}: {label}");
    }
}

#[test]
fn beta_slider_shown_when_gvf_parametric_flies() {
    let beta = |h: &egui_kittest::Harness<'static, circumnav::ui::App>| {
        h.query_by_role_and_label(accesskit::Role::Slider, "beta β")
            .is_some()
    };
    let mut h = app_support::app("beta_slider", "seed-pulse");
    app_support::pause(&mut h);
    assert!(
        !h.state()
            .scenario()
            .laws
            .contains(&circumnav::field::LawKind::GvfParametric)
    );
    assert!(!beta(&h), "β shown though gvf-parametric does not fly");

    h.state_mut()
        .apply(circumnav::ui::Command::SetShape(ShapeKind::Ellipse));
    h.state_mut().apply(circumnav::ui::Command::SetLawFlown(
        circumnav::field::LawKind::GvfParametric,
        true,
    ));
    h.run_steps(3);
    assert!(
        h.state()
            .scenario()
            .laws
            .contains(&circumnav::field::LawKind::GvfParametric)
    );
    assert!(beta(&h), "no β slider though gvf-parametric flies");
    h.get_by_role_and_label(accesskit::Role::Slider, "beta β")
        .set_value_accesskit(0.5);
    h.run_steps(3);
    let b = h.state().scenario().guidance.beta;
    assert!((b - 0.5).abs() < 1e-9, "β is {b}");
}
