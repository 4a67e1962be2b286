//! Dragging an obstacle's rim sets its radius to the pointer's distance from
//! the centre (its centre stays put).

use crate::app_support;

use eframe::egui;
use glam::DVec2;

#[test]
fn dragging_the_rim_resizes() {
    let mut h = app_support::app("resize_rim", "seed-obstacles");
    app_support::pause(&mut h);
    let o = h.state().scenario().obstacles[1];
    let (rect, t) = h.state().world_view().expect("view");
    // On the rim, on the side away from the other obstacle.
    let rim = t.to_screen(rect, o.center + DVec2::new(o.radius, 0.0));
    let out = rim + egui::vec2(40.0, 0.0);
    app_support::drag(&mut h, rim, out);

    let after = h.state().scenario().obstacles[1];
    let expected = o.radius + 40.0 * t.world_per_point(rect);
    // The pointer is an f32 position: a few of its ulps at the rim's screen
    // coordinate, in world units, is as close as a drag can land.
    let ulps = 4.0 * f64::from(f32::EPSILON) * f64::from(out.x.abs().max(out.y.abs()));
    let tolerance = ulps * t.world_per_point(rect);
    assert!(
        (after.radius - expected).abs() <= tolerance,
        "radius {}, expected {expected} (within {tolerance})",
        after.radius
    );
    assert_eq!(after.center, o.center, "resizing does not move it");
    assert!(after.inner_radius < after.radius);
    assert_eq!(
        h.state().world().field_config().obstacles[1].radius,
        after.radius
    );
}
