//! A formation in the app (issue 19, items 2-4): with N > 1 the world view
//! draws the radio links and the bottom panel a phase-error plot (one
//! legend entry per edge), the formation's rows in the metrics table and
//! a picker of the vehicle whose §7 figures it shows; the hover names a
//! vehicle with its index. With N = 1 none of it.

use crate::app_support;

use circumnav::picture::scene::edge_label;
use circumnav::ui::plots::VEHICLE_PICKER_LABEL;
use circumnav::ui::world_view::{VEHICLE_HOVER_POINTS, vehicle_at};
use circumnav::ui::{App, Command};
use eframe::egui::accesskit;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;

/// formation-3 (three laws, a ring of three each), paused after 30 steps.
fn formation_3(name: &str) -> Harness<'static, App> {
    let mut h = app_support::app(name, "formation-3");
    app_support::pause(&mut h);
    fly(&mut h, 30);
    assert_eq!(h.state().world().vehicles_per_law(), 3);
    h
}

fn fly(h: &mut Harness<'static, App>, steps: u64) {
    for _ in 0..steps {
        h.state_mut().apply(Command::Step);
    }
    h.run_steps(3);
}

/// The formation's N slider set to one, and a few steps flown.
fn one_vehicle(h: &mut Harness<'static, App>) {
    h.get_by_role_and_label(accesskit::Role::Slider, "formation vehicles N")
        .set_value_accesskit(1.0);
    h.run_steps(3);
    fly(h, 30);
    assert_eq!(h.state().world().vehicles_per_law(), 1);
}

fn legend_entry(h: &Harness<'static, App>, name: &str) -> bool {
    h.query_by_role_and_label(accesskit::Role::CheckBox, name)
        .is_some()
}

#[test]
fn links_drawn_for_n_above_one_and_not_for_one() {
    let mut h = formation_3("formation_links");
    // A ring of three: each vehicle hears two, for each of three laws.
    assert_eq!(h.state().links_drawn(), 3 * 6, "the radio links");
    one_vehicle(&mut h);
    assert_eq!(h.state().links_drawn(), 0);
}

#[test]
fn phase_plot_and_formation_rows_for_n_above_one_and_not_for_one() {
    let mut h = formation_3("formation_phase_plot");
    for law in ["gvf-sum", "gvf-normalized", "lyapunov"] {
        for (i, j) in [(0, 1), (0, 2), (1, 2)] {
            let name = edge_label(law, i, j);
            assert!(legend_entry(&h, &name), "no phase line `{name}`");
        }
    }
    assert!(h.query_by_label("formation time (s)").is_some());
    assert!(h.query_by_label("steady phase rms (°)").is_some());
    assert!(h.query_by_label(VEHICLE_PICKER_LABEL).is_some());
    one_vehicle(&mut h);
    assert!(!legend_entry(&h, &edge_label("gvf-sum", 0, 1)));
    assert!(h.query_by_label("formation time (s)").is_none());
    assert!(h.query_by_label(VEHICLE_PICKER_LABEL).is_none());
}

#[test]
fn the_hover_names_a_vehicle_with_its_index() {
    let mut h = formation_3("formation_hover");
    fly(&mut h, 300);
    // Each vehicle that stands apart on screen (over 2 × the hover's reach
    // from every other) is named, with its index, when hovered.
    let named = |h: &Harness<'static, App>| {
        let w = h.state().world();
        let (rect, view) = h.state().world_view().expect("a view");
        let on_screen = |f: &circumnav::sim::Flight| view.to_screen(rect, f.vehicle.position);
        let mut checked = 0;
        for f in w.flights() {
            let at = on_screen(f);
            let apart = w
                .flights()
                .iter()
                .all(|g| g.id == f.id || on_screen(g).distance(at) > 2.0 * VEHICLE_HOVER_POINTS);
            if !apart {
                continue;
            }
            let text = vehicle_at(w, rect, &view, at).expect("a vehicle under the cursor");
            let want = if w.vehicles_per_law() > 1 {
                format!("{} #{}:", f.name(), f.id.vehicle)
            } else {
                format!("{}:", f.name())
            };
            assert!(text.starts_with(&want), "{text}, not {want}");
            checked += 1;
        }
        checked
    };
    assert!(named(&h) >= 3, "too few vehicles stand apart");
    one_vehicle(&mut h);
    assert!(named(&h) >= 1, "the vehicle does not stand apart");
}
