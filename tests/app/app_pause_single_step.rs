//! Paused, the simulation does not advance; one Step advances it by exactly
//! one fixed step `dt`.

use crate::app_support;

use egui_kittest::kittest::Queryable;

#[test]
fn pause_then_step_advances_exactly_one_dt() {
    let mut h = app_support::app("single_step", "seed-pulse");
    app_support::pause(&mut h);
    let k0 = h.state().world().step_index();
    let t0 = h.state().world().time();
    h.run_steps(10);
    assert_eq!(h.state().world().step_index(), k0, "paused: no steps");

    h.get_by_label("Step").click();
    h.run_steps(3);
    let w = h.state().world();
    let dt = h.state().scenario().dt_s;
    assert_eq!(w.step_index(), k0 + 1);
    assert_eq!(w.time(), (k0 + 1) as f64 * dt);
    assert!(
        (w.time() - t0 - dt).abs() < 1e-12,
        "advanced {} s",
        w.time() - t0
    );
    assert_eq!(h.state().run_mode(), circumnav::ui::state::RunMode::Paused);
    for f in w.flights() {
        assert_eq!(f.last.map(|s| s.t), Some(w.time()));
    }
}
