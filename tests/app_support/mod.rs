//! Shared set-up for the app tests: the real app in a kittest harness on the
//! wgpu (lavapipe) renderer, with a temporary settings file.

#![allow(dead_code)]

use std::path::PathBuf;

use circumnav::ui::{App, AppOptions, Persistence};
use eframe::egui;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;

/// Window size of every app test.
pub const SIZE: egui::Vec2 = egui::Vec2::new(1280.0, 800.0);

/// Seconds per harness frame (a 60 Hz display).
pub const STEP_DT: f32 = 1.0 / 60.0;

/// A fresh temporary settings path for `name`.
pub fn temp_store(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("circumnav-app-tests-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let p = dir.join(format!("{name}.json"));
    let _ = std::fs::remove_file(&p);
    p
}

/// The app on `scenario`, settings in a temporary file, run a few frames.
pub fn app(name: &str, scenario: &str) -> Harness<'static, App> {
    let store = temp_store(name);
    let scenario = scenario.to_owned();
    let mut h = Harness::builder()
        .with_size(SIZE)
        .with_step_dt(STEP_DT)
        .with_theme(egui::Theme::Light)
        .wgpu()
        .build_eframe(move |cc| {
            App::new(
                cc,
                AppOptions {
                    scenario: Some(scenario),
                    persistence: Persistence::File(store),
                    ..AppOptions::default()
                },
            )
        });
    h.run_steps(3);
    h
}

/// Clicks Pause and lets the click land.
pub fn pause(h: &mut Harness<'static, App>) {
    h.get_by_label("Pause").click();
    h.run_steps(2);
    assert_eq!(h.state().run_mode(), circumnav::ui::state::RunMode::Paused);
}

/// A world point on screen, in the last frame's view.
pub fn screen(h: &Harness<'static, App>, p: glam::DVec2) -> egui::Pos2 {
    let (rect, view) = h.state().world_view().expect("a view");
    view.to_screen(rect, p)
}

/// Drags with the primary button from `a` to `b` (screen points).
pub fn drag(h: &mut Harness<'static, App>, a: egui::Pos2, b: egui::Pos2) {
    h.drag_at(a);
    h.step();
    let mid = a + (b - a) * 0.5;
    h.hover_at(mid);
    h.step();
    h.hover_at(b);
    h.step();
    // Release where the pointer is (kittest's `drop_at` also removes the
    // pointer in the same frame, which hides the drop position).
    h.event(egui::Event::PointerButton {
        pos: b,
        button: egui::PointerButton::Primary,
        pressed: false,
        modifiers: egui::Modifiers::NONE,
    });
    h.step();
    h.remove_cursor();
    h.run_steps(2);
}

/// The app on a scenario written to a temporary TOML file (returns the
/// harness and the file's path).
pub fn app_with_toml(name: &str, toml: &str) -> (Harness<'static, App>, PathBuf) {
    let path = temp_store(name).with_extension("toml");
    std::fs::write(&path, toml).expect("write scenario");
    let h = app(name, path.to_str().expect("utf-8 path"));
    (h, path)
}

/// A short scenario: a still target, one law, `duration_s` seconds.
pub fn short_scenario(duration_s: f64) -> String {
    format!(
        r#"name = "short"
dt_s = 0.1
duration_s = {duration_s}
laws = ["lyapunov"]

[guidance]
standoff_radius = 4.0

[vehicle]
speed = 1.0
turn_rate_max_deg_s = 20.0
start = [-10.0, 0.0]
heading_deg = 0.0

[target]
start = [0.0, 0.0]

[[target.legs]]
heading_deg = 0
speed = 0.0
duration_s = 10.0
"#
    )
}

/// Every vehicle position and the target are finite.
pub fn all_finite(app: &App) -> bool {
    let w = app.world();
    w.target().position.is_finite()
        && w.flights().iter().all(|f| {
            f.vehicle.position.is_finite()
                && f.vehicle.heading.is_finite()
                && f.last.is_none_or(|s| s.radial_error.is_finite())
        })
}

/// The whole window of the snapshot test: `seed-obstacles` paused at step
/// 600 (t = 60 s), with `leave_out` not drawn, rendered on lavapipe (its
/// software-rasterizer notice dismissed).
pub fn snapshot_image(
    name: &str,
    leave_out: circumnav::ui::world_view::LeaveOut,
) -> image::RgbaImage {
    let mut h = app(name, "seed-obstacles");
    // The software-rasterizer notice depends on the machine, not the app.
    if h.state().notice().is_some() {
        h.get_by_label("Dismiss").click();
        h.run_steps(2);
    }
    pause(&mut h);
    h.state_mut().apply(circumnav::ui::Command::Reset);
    for _ in 0..600 {
        h.state_mut().apply(circumnav::ui::Command::Step);
    }
    *h.state_mut().leave_out_mut() = leave_out;
    h.run_steps(3);
    assert_eq!(h.state().world().step_index(), 600);
    h.render().expect("render the window")
}

/// The window snapshot's reference picture.
pub fn snapshot_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/snapshots/app_window.png")
}
