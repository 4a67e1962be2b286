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
    h.state().view_transform().expect("a view").to_screen(p)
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
    h.drop_at(b);
    h.run_steps(3);
}
