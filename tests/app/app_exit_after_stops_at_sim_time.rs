//! `--exit-after S` stops the flight at t = S simulated seconds exactly
//! (step round(S/dt)), however many steps a frame would otherwise run, so
//! the screenshot taken there shows the same flight on a fast machine and
//! a slow one; past the end of the scenario it stops at the end.

use crate::app_support;

use circumnav::ui::{App, AppOptions, Persistence};
use eframe::egui;
use egui_kittest::Harness;

fn app(scenario: &str, exit_after_s: f64, speed: f64) -> Harness<'static, App> {
    let scenario = scenario.to_owned();
    Harness::builder()
        .with_size(app_support::SIZE)
        .with_step_dt(app_support::STEP_DT)
        .with_theme(egui::Theme::Light)
        .wgpu()
        .build_eframe(move |cc| {
            App::new(
                cc,
                AppOptions {
                    scenario: Some(scenario),
                    persistence: Persistence::Off,
                    exit_after_s: Some(exit_after_s),
                    sim_speed: Some(speed),
                    ..AppOptions::default()
                },
            )
        })
}

#[test]
fn stops_at_the_simulated_time_whatever_the_frame_rate() {
    // ×100 at 60 frames/s: 1.67 s of flight per frame, so a frame would
    // step past t = 2 s at once without the stop.
    let mut h = app("seed-pulse", 2.0, 100.0);
    assert_eq!(h.state().exit_step(), Some(20));
    for _ in 0..30 {
        h.step();
        assert!(h.state().world().step_index() <= 20, "never past the stop");
    }
    assert_eq!(h.state().world().step_index(), 20, "reached the stop");
    assert_eq!(h.state().world().time(), 2.0);
}

#[test]
fn past_the_end_it_stops_at_the_end() {
    let path = app_support::temp_store("exit_after_end").with_extension("toml");
    std::fs::write(&path, app_support::short_scenario(2.0)).unwrap_or_else(|e| panic!("{e}"));
    let mut h = app(
        path.to_str().unwrap_or_else(|| panic!("path")),
        1000.0,
        100.0,
    );
    assert_eq!(h.state().exit_step(), Some(20), "the scenario's 20 steps");
    h.run_steps(30);
    assert_eq!(h.state().world().step_index(), 20);
}
