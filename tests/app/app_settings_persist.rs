//! The last scenario (as edited) and the view settings come back in the
//! next run from the same store; `--no-persist` (Persistence::Off) reads
//! nothing.

use crate::app_support;

use circumnav::ui::{App, AppOptions, Command, Param, Persistence};
use egui_kittest::Harness;

fn open(options: AppOptions) -> Harness<'static, App> {
    let mut h = Harness::builder()
        .with_size(app_support::SIZE)
        .with_step_dt(app_support::STEP_DT)
        .with_theme(eframe::egui::Theme::Light)
        .wgpu()
        .build_eframe(move |cc| App::new(cc, options));
    h.run_steps(2);
    h
}

#[test]
fn settings_come_back() {
    let store = app_support::temp_store("persist");
    let mut h = open(AppOptions {
        scenario: Some("seed-obstacles".to_owned()),
        persistence: Persistence::File(store.clone()),
        ..AppOptions::default()
    });
    let g = Param::parse("guidance.g").unwrap_or_else(|e| panic!("{e}"));
    h.state_mut().apply(Command::SetParam(g, 3.5));
    h.state_mut().apply(Command::SetSimSpeed(7.0));
    h.state_mut().view_settings_mut().grid_density = 40;
    h.run_steps(2);
    h.state().save_settings().expect("save");
    drop(h);

    let h = open(AppOptions {
        scenario: None,
        persistence: Persistence::File(store.clone()),
        ..AppOptions::default()
    });
    let app = h.state();
    assert_eq!(app.scenario().name, "seed-obstacles");
    assert_eq!(app.scenario().guidance.g, 3.5);
    assert_eq!(app.settings().view.sim_speed, 7.0);
    assert_eq!(app.settings().view.grid_density, 40);
    drop(h);

    // Off: the defaults, whatever is stored.
    let h = open(AppOptions::default());
    assert_eq!(h.state().scenario().name, "seed-pulse");
    assert_eq!(h.state().scenario().guidance.g, 1.0);
}
