//! The selected obstacle is removed by the Delete key and by the world
//! view's context menu.

use crate::app_support;

use eframe::egui;
use egui_kittest::kittest::Queryable;

#[test]
fn delete_key_removes_the_selected_obstacle() {
    let mut h = app_support::app("delete_key", "seed-obstacles");
    app_support::pause(&mut h);
    let c = h.state().scenario().obstacles[0].center;
    let p = app_support::screen(&h, c);
    h.hover_at(p);
    h.step();
    for pressed in [true, false] {
        h.event(egui::Event::PointerButton {
            pos: p,
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: egui::Modifiers::NONE,
        });
    }
    h.run_steps(2);
    assert_eq!(h.state().selected_obstacle(), Some(0), "click selects");
    h.key_press(egui::Key::Delete);
    h.run_steps(2);
    let s = h.state().scenario();
    assert_eq!(s.obstacles.len(), 1);
    assert_eq!(
        s.obstacles[0].center,
        glam::DVec2::new(15.0, 5.0),
        "the other one is left"
    );
    assert_eq!(h.state().world().field_config().obstacles.len(), 1);
    assert_eq!(h.state().selected_obstacle(), None);
}

#[test]
fn context_menu_removes_the_obstacle_under_the_pointer() {
    let mut h = app_support::app("delete_menu", "seed-obstacles");
    app_support::pause(&mut h);
    let c = h.state().scenario().obstacles[1].center;
    let p = app_support::screen(&h, c);
    h.hover_at(p);
    h.step();
    for pressed in [true, false] {
        h.event(egui::Event::PointerButton {
            pos: p,
            button: egui::PointerButton::Secondary,
            pressed,
            modifiers: egui::Modifiers::NONE,
        });
    }
    h.run_steps(3);
    assert_eq!(h.state().selected_obstacle(), Some(1));
    h.get_by_label("Delete obstacle 1").click();
    h.run_steps(3);
    let s = h.state().scenario();
    assert_eq!(s.obstacles.len(), 1);
    assert_eq!(s.obstacles[0].center, glam::DVec2::new(5.0, 10.0));
}
