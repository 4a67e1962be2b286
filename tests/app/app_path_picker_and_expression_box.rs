//! The app's path controls (maths §10): the shape picker turns the circle
//! into another shape of about the same size and flies the laws that fly
//! it; the shape's own sliders appear and move the path; the expression box
//! applies a φ that parses, and for one that does not shows the error with
//! its column while the last good path flies on.

use crate::app_support;

use circumnav::field::LawKind;
use circumnav::field::path::ShapeKind;
use circumnav::ui::Command;
use eframe::egui::accesskit;
use egui_kittest::kittest::Queryable;
use glam::DVec2;

#[test]
fn picker_sliders_and_expression_box() {
    let mut h = app_support::app("path_picker", "seed-pulse");
    app_support::pause(&mut h);
    // The picker is in the panel, a circle now.
    assert!(h.query_by_label("shape").is_some(), "no shape picker");
    assert_eq!(h.state().scenario().path.kind(), ShapeKind::Circle);
    assert!(
        h.query_by_role_and_label(accesskit::Role::Slider, "path a")
            .is_none()
    );

    // Circle → ellipse: about as large (1.5 r × r), Lyapunov (circles
    // only) no longer flown, the world flies the ellipse.
    let r = h
        .state()
        .scenario()
        .guidance
        .standoff_radius
        .expect("the test's own set-up");
    h.state_mut().apply(Command::SetShape(ShapeKind::Ellipse));
    h.run_steps(3);
    let s = h.state().scenario().clone();
    assert_eq!(s.path.kind(), ShapeKind::Ellipse);
    let key = |s: &circumnav::sim::Scenario, k: &str| {
        circumnav::sim::params::Param::parse(k)
            .and_then(|p| p.get(s))
            .ok()
    };
    assert_eq!(
        (key(&s, "path.a"), key(&s, "path.b")),
        (Some(1.5 * r), Some(r))
    );
    assert_eq!(
        s.guidance.standoff_radius, None,
        "no ignored-radius warning"
    );
    assert_eq!(s.laws, vec![LawKind::GvfSum, LawKind::GvfNormalized]);
    let on_ellipse = |h: &egui_kittest::Harness<'static, circumnav::ui::App>, x: f64| {
        let g = h.state().world().geometry();
        g.distance(DVec2::new(x, 0.0))
            .expect("the test's own set-up")
            .abs()
            < 1e-9
    };
    assert!(
        on_ellipse(&h, 1.5 * r),
        "the world does not fly the ellipse"
    );

    // Its sliders appear; moving `path a` moves the path.
    h.get_by_role_and_label(accesskit::Role::Slider, "path a")
        .set_value_accesskit(20.0);
    h.run_steps(3);
    assert_eq!(key(h.state().scenario(), "path.a"), Some(20.0));
    assert!(on_ellipse(&h, 20.0));
    assert!(
        h.query_by_role_and_label(accesskit::Role::Slider, "path n")
            .is_none()
    );

    // Ellipse → expression: a typed circle of the path's half-size.
    h.state_mut()
        .apply(Command::SetShape(ShapeKind::Expression));
    h.run_steps(3);
    let phi = h.state().scenario().path.phi().to_owned();
    assert!(phi.starts_with("x^2 + y^2 - "), "{phi}");
    let boxes_with = |h: &egui_kittest::Harness<'static, circumnav::ui::App>, v: &str| {
        h.get_all_by_role(accesskit::Role::TextInput)
            .filter(|n| n.value().as_deref() == Some(v))
            .count()
    };
    assert_eq!(boxes_with(&h, &phi), 1, "no expression box showing φ");

    // A φ that parses flies at once.
    h.state_mut()
        .apply(Command::SetPhi("x^2/900 + y^2/100 - 1".to_owned()));
    h.run_steps(3);
    assert_eq!(h.state().scenario().path.phi(), "x^2/900 + y^2/100 - 1");
    assert!(
        h.state()
            .world()
            .geometry()
            .distance(DVec2::new(30.0, 0.0))
            .expect("the test's own set-up")
            .abs()
            < 1e-9
    );

    // Typing a bad one into the box: the error names the column, the
    // scenario and the world keep the last good path, and the flight goes on.
    let step = h.state().world().step_index();
    let good = "x^2/900 + y^2/100 - 1";
    h.get_all_by_role(accesskit::Role::TextInput)
        .find(|n| n.value().as_deref() == Some(good))
        .expect("the expression box")
        .focus();
    h.run_steps(1);
    h.get_all_by_role(accesskit::Role::TextInput)
        .find(|n| n.value().as_deref() == Some(good))
        .expect("the expression box")
        .type_text(" + q");
    h.run_steps(3);
    assert_eq!(
        boxes_with(&h, &format!("{good} + q")),
        1,
        "the box keeps what was typed"
    );
    assert_eq!(h.state().scenario().path.phi(), "x^2/900 + y^2/100 - 1");
    let shown = h.query_by_label_contains("column");
    assert!(shown.is_some(), "no error with its column in the panel");
    assert!(
        h.query_by_label_contains("the last good path flies on")
            .is_some()
    );
    h.state_mut().apply(Command::Play);
    h.run_steps(10);
    assert!(h.state().world().step_index() > step, "the flight stopped");
    assert!(app_support::all_finite(h.state()));
}
