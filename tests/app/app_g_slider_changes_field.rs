//! Moving the G slider changes the scenario's G, the field the quiver draws,
//! and the pixels of the world view.

use crate::app_support;

use eframe::egui::accesskit;
use egui_kittest::kittest::Queryable;

#[test]
fn g_slider_changes_scenario_and_field() {
    let mut h = app_support::app("g_slider", "seed-pulse");
    app_support::pause(&mut h);
    // gvf-sum shows G's effect everywhere (its convergence part is not
    // normalized).
    h.state_mut().apply(circumnav::ui::Command::SetQuiver(
        "gvf-sum".to_owned(),
        circumnav::field::Part::Law,
    ));
    h.run_steps(2);
    assert_eq!(h.state().scenario().guidance.g, 1.0);
    let before: Vec<f32> = h.state().quiver().vx.clone();
    let before_img = h.render().expect("render");

    h.get_by_role_and_label(accesskit::Role::Slider, "G")
        .set_value_accesskit(4.0);
    h.run_steps(3);

    let g = h.state().scenario().guidance.g;
    assert!((g - 4.0).abs() < 1e-9, "G is {g}, expected 4");
    assert_eq!(
        h.state().world().scenario().guidance.g,
        g,
        "the world flies the new G"
    );
    let after = &h.state().quiver().vx;
    assert_eq!(before.len(), after.len());
    let changed = before.iter().zip(after).filter(|(a, b)| a != b).count();
    assert!(
        changed > before.len() / 2,
        "only {changed} of {} arrows changed",
        before.len()
    );
    let after_img = h.render().expect("render");
    let (rect, _) = h.state().world_view().expect("view");
    let diff = (rect.left() as u32..rect.right() as u32)
        .flat_map(|x| (rect.top() as u32..rect.bottom() as u32).map(move |y| (x, y)))
        .filter(|&(x, y)| before_img.get_pixel(x, y) != after_img.get_pixel(x, y))
        .count();
    assert!(
        diff > 1000,
        "the world view's pixels barely changed ({diff})"
    );
}
