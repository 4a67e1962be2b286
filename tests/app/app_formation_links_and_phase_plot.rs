//! A formation in the app (issue 19, items 2-4): with N > 1 the world view
//! draws the radio links and the bottom panel a phase-error plot (one
//! legend entry per edge), the formation's rows in the metrics table and
//! a picker of the vehicle whose §7 figures it shows; the hover names a
//! vehicle with its index. With N = 1 none of it.

use crate::app_support;

use circumnav::picture::scene::edge_label;
use circumnav::ui::plots::VEHICLE_PICKER_LABEL;
use circumnav::ui::world_view::vehicle_at;
use circumnav::ui::{App, Command};
use eframe::egui::accesskit;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;

fn fly(h: &mut Harness<'static, App>, steps: u64) {
    for _ in 0..steps {
        h.state_mut().apply(Command::Step);
    }
    h.run_steps(3);
}

fn legend_entry(h: &Harness<'static, App>, name: &str) -> bool {
    h.query_by_role_and_label(accesskit::Role::CheckBox, name)
        .is_some()
}

#[test]
fn links_and_phase_plot_for_n_above_one_and_not_for_one() {
    let mut h = app_support::app("formation_links", "formation-3");
    app_support::pause(&mut h);
    fly(&mut h, 30);
    assert_eq!(h.state().world().vehicles_per_law(), 3);
    // A ring of three: each vehicle hears two, for each of three laws.
    assert_eq!(h.state().links_drawn(), 3 * 6, "the radio links");
    for law in ["gvf-sum", "gvf-normalized", "lyapunov"] {
        for (i, j) in [(0, 1), (0, 2), (1, 2)] {
            let name = edge_label(law, i, j);
            assert!(legend_entry(&h, &name), "no phase line `{name}`");
        }
    }
    assert!(h.query_by_label("formation time (s)").is_some());
    assert!(h.query_by_label("steady phase rms (°)").is_some());
    assert!(h.query_by_label(VEHICLE_PICKER_LABEL).is_some());

    // The hover names a vehicle with its index.
    let w = h.state().world();
    let f = &w.law_flights(0)[2];
    let (rect, view) = h.state().world_view().expect("a view");
    let at = view.to_screen(rect, f.vehicle.position);
    let text = vehicle_at(w, rect, &view, at).expect("a vehicle under the cursor");
    assert!(text.starts_with("gvf-sum #2:"), "{text}");

    // N = 1: the plain flight, none of the formation's faces.
    h.get_by_role_and_label(accesskit::Role::Slider, "formation vehicles N")
        .set_value_accesskit(1.0);
    h.run_steps(3);
    fly(&mut h, 30);
    assert_eq!(h.state().world().vehicles_per_law(), 1);
    assert_eq!(h.state().links_drawn(), 0);
    assert!(!legend_entry(&h, &edge_label("gvf-sum", 0, 1)));
    assert!(h.query_by_label("formation time (s)").is_none());
    assert!(h.query_by_label(VEHICLE_PICKER_LABEL).is_none());
    let w = h.state().world();
    let f = &w.flights()[0];
    let (rect, view) = h.state().world_view().expect("a view");
    let at = view.to_screen(rect, f.vehicle.position);
    let text = vehicle_at(w, rect, &view, at).expect("a vehicle under the cursor");
    assert!(text.starts_with("gvf-sum:"), "{text}");
}
