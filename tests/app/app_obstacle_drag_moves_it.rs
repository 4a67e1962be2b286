//! Dragging an obstacle moves its centre by exactly the dragged world
//! distance, and the world flies the moved obstacle.

use crate::app_support;

use glam::DVec2;

#[test]
fn dragging_an_obstacle_moves_it_by_the_world_distance() {
    let mut h = app_support::app("drag_obstacle", "seed-obstacles");
    app_support::pause(&mut h);
    let before = h.state().scenario().obstacles[0].center;
    let (rect, t) = h.state().world_view().expect("view");
    // Grab inside the disc, away from the centre and the rim.
    let grab = t.to_screen(rect, before + DVec2::new(1.0, 0.5));
    let delta = eframe::egui::vec2(90.0, -45.0);
    app_support::drag(&mut h, grab, grab + delta);

    let after = h.state().scenario().obstacles[0].center;
    let (rect, t) = h.state().world_view().expect("view");
    let expected =
        before + DVec2::new(f64::from(delta.x), -f64::from(delta.y)) * t.world_per_point(rect);
    assert!(
        (after - expected).length() < 1e-6,
        "moved to {after}, expected {expected} (from {before})"
    );
    assert_eq!(
        h.state().world().field_config().obstacles[0].center,
        after,
        "the field uses the moved obstacle"
    );
    assert_eq!(h.state().selected_obstacle(), Some(0));
    // The other obstacle did not move.
    assert_eq!(
        h.state().scenario().obstacles[1].center,
        DVec2::new(15.0, 5.0)
    );
}
