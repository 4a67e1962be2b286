//! A new obstacle can be dragged from the palette onto the world, or added
//! by double-clicking the world; it lands where it was dropped or clicked.

use crate::app_support;

use eframe::egui;
use egui_kittest::kittest::Queryable;
use glam::DVec2;

#[test]
fn drop_from_palette_adds_an_obstacle_there() {
    let mut h = app_support::app("add_palette", "seed-pulse");
    app_support::pause(&mut h);
    assert!(h.state().scenario().obstacles.is_empty());
    let source = h.get_by_label("+ new obstacle").rect().center();
    let (rect, _) = h.state().world_view().expect("view");
    let drop = rect.center() + egui::vec2(-150.0, 80.0);
    app_support::drag(&mut h, source, drop);

    eprintln!(
        "DEBUG msg {:?} sel {:?} rect {:?}",
        h.state().message(),
        h.state().selected_obstacle(),
        h.state().world_view().map(|(rect, _)| rect)
    );
    let s = h.state().scenario();
    assert_eq!(s.obstacles.len(), 1, "one obstacle added");
    let (rect, t) = h.state().world_view().expect("view");
    let expected = t.to_world(rect, drop);
    assert!(
        (s.obstacles[0].center - expected).length() < 1e-6,
        "dropped at {}, expected {expected}",
        s.obstacles[0].center
    );
    assert_eq!(h.state().world().field_config().obstacles.len(), 1);
    assert_eq!(h.state().selected_obstacle(), Some(0));
}

#[test]
fn double_click_adds_an_obstacle_there() {
    let mut h = app_support::app("add_double_click", "seed-pulse");
    app_support::pause(&mut h);
    let (rect, t) = h.state().world_view().expect("view");
    let at = rect.center() + egui::vec2(200.0, -120.0);
    h.hover_at(at);
    // Let the Pause click age, so these two clicks are a double, not a
    // triple, click.
    h.run_steps(40);
    // Two clicks in one frame: a double click whatever the frame time.
    for pressed in [true, false, true, false] {
        h.event(egui::Event::PointerButton {
            pos: at,
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: egui::Modifiers::NONE,
        });
    }
    h.step();
    h.run_steps(2);
    eprintln!(
        "DEBUG msg {:?} sel {:?} rect {:?}",
        h.state().message(),
        h.state().selected_obstacle(),
        h.state().world_view().map(|(rect, _)| rect)
    );
    let s = h.state().scenario();
    assert_eq!(s.obstacles.len(), 1, "one obstacle added");
    let expected = t.to_world(rect, at);
    assert!(
        (s.obstacles[0].center - expected).length() < 1e-6,
        "added at {}, expected {expected}",
        s.obstacles[0].center
    );
    assert!(s.obstacles[0].center.is_finite() && s.obstacles[0].center != DVec2::ZERO);
}
