//! The bottom panel: the paper's Fig. 10 live (radial error against time
//! for every flown law, the ±ε band, each law's convergence marked), the
//! metrics table of maths §7, and the feasibility warnings.

use eframe::egui;
use egui::{Color32, RichText};
use egui_plot::{Axis, Legend, Line, LineStyle, Plot, Span, VLine};

use crate::sim::{LawMetrics, Scenario};

use super::state::Flying;
use super::world_view::law_color;

/// The warnings, in a red frame that cannot be missed. Returns whether any
/// were shown.
pub fn warnings(ui: &mut egui::Ui, flying: &Flying) -> bool {
    if flying.warnings.is_empty() {
        return false;
    }
    egui::Frame::new()
        .fill(Color32::from_rgb(90, 20, 20))
        .stroke(egui::Stroke::new(1.5, Color32::from_rgb(255, 90, 90)))
        .inner_margin(6.0)
        .corner_radius(4.0)
        .show(ui, |ui| {
            for w in &flying.warnings {
                ui.label(
                    RichText::new(format!("NOT FLYABLE AS SET: {}", w.message))
                        .color(Color32::from_rgb(255, 210, 200))
                        .strong(),
                );
            }
        });
    true
}

/// The error plot and the metrics table, side by side.
pub fn show(ui: &mut egui::Ui, scenario: &Scenario, flying: &Flying, end_mark: Option<f64>) {
    let metrics: Vec<LawMetrics> = flying.world.metrics();
    let table_width = 150.0 + 110.0 * metrics.len() as f32;
    let plot_width = (ui.available_width() - table_width - 12.0).max(200.0);
    ui.horizontal_top(|ui| {
        ui.vertical(|ui| {
            ui.set_width(plot_width);
            error_plot(ui, scenario, flying, &metrics, end_mark);
        });
        ui.separator();
        egui::ScrollArea::vertical()
            .id_salt("metrics-scroll")
            .show(ui, |ui| metrics_table(ui, scenario, &metrics));
    });
}

fn error_plot(
    ui: &mut egui::Ui,
    scenario: &Scenario,
    flying: &Flying,
    metrics: &[LawMetrics],
    end_mark: Option<f64>,
) {
    let eps = scenario.epsilon();
    let duration = scenario.duration_s;
    let height = ui.available_height().max(80.0);
    let lines: Vec<(String, Color32, Vec<[f64; 2]>)> = scenario
        .laws
        .iter()
        .zip(&flying.history)
        .map(|(law, h)| (law.name().to_owned(), law_color(*law), h.points().to_vec()))
        .collect();
    let conv: Vec<(String, Color32, f64)> = scenario
        .laws
        .iter()
        .zip(metrics)
        .filter_map(|(law, m)| {
            m.convergence_time_s
                .map(|t| (format!("{} converged", law.name()), law_color(*law), t))
        })
        .collect();
    Plot::new("radial-error")
        .height(height)
        .legend(Legend::default())
        .x_axis_label("t (s)")
        .y_axis_label("radial error e = ρ - r (ε band)")
        .include_x(0.0)
        .include_x(duration)
        .include_y(-2.0 * eps)
        .include_y(2.0 * eps)
        .allow_scroll(false)
        .show(ui, |plot| {
            plot.span(
                Span::new("±ε band", -eps..=eps)
                    .axis(Axis::Y)
                    .fill(Color32::from_rgba_unmultiplied(120, 200, 120, 40)),
            );
            for (name, col, pts) in lines {
                plot.line(Line::new(name, pts).color(col).width(1.5));
            }
            for (name, col, t) in conv {
                plot.vline(
                    VLine::new(name, t)
                        .color(col)
                        .style(LineStyle::dashed_loose()),
                );
            }
            plot.vline(
                VLine::new("end of scenario", duration)
                    .color(Color32::from_gray(160))
                    .style(LineStyle::dotted_dense()),
            );
            if let Some(t) = end_mark {
                plot.vline(VLine::new("paused at end", t).color(Color32::YELLOW));
            }
        });
}

fn metrics_table(ui: &mut egui::Ui, scenario: &Scenario, metrics: &[LawMetrics]) {
    let opt = |v: Option<f64>, p: usize| v.map_or("—".to_owned(), |x| format!("{x:.p$}"));
    let num = |v: f64, p: usize| format!("{v:.p$}");
    type Row<'a> = (&'a str, Box<dyn Fn(&LawMetrics) -> String + 'a>);
    let rows: Vec<Row<'_>> = vec![
        (
            "first entry (s)",
            Box::new(move |m| opt(m.first_entry_time_s, 1)),
        ),
        (
            "convergence (s)",
            Box::new(move |m| opt(m.convergence_time_s, 1)),
        ),
        (
            "rms err after conv.",
            Box::new(move |m| opt(m.rms_error_after_convergence, 4)),
        ),
        (
            "max err after conv.",
            Box::new(move |m| opt(m.max_error_after_convergence, 4)),
        ),
        (
            "steady rms error",
            Box::new(move |m| num(m.steady_rms_error, 4)),
        ),
        (
            "steady max error",
            Box::new(move |m| num(m.steady_max_error, 4)),
        ),
        (
            "turn-rate TV (rad/s²)",
            Box::new(move |m| num(m.turn_rate_total_variation_per_s, 3)),
        ),
        (
            "sign flips (1/s)",
            Box::new(move |m| num(m.turn_rate_sign_flips_per_s, 3)),
        ),
        (
            "saturated fraction",
            Box::new(move |m| num(m.saturated_fraction, 3)),
        ),
        ("peak |error|", Box::new(move |m| num(m.peak_abs_error, 3))),
        ("path length", Box::new(move |m| num(m.path_length, 1))),
        (
            "exact fallback frac.",
            Box::new(move |m| opt(m.exact_fallback_fraction, 3)),
        ),
    ];
    egui::Grid::new("metrics")
        .striped(true)
        .num_columns(metrics.len() + 1)
        .show(ui, |ui| {
            ui.label(RichText::new("metric").strong());
            for (law, m) in scenario.laws.iter().zip(metrics) {
                ui.label(RichText::new(&m.law).strong().color(law_color(*law)));
            }
            ui.end_row();
            for (label, f) in &rows {
                ui.label(*label);
                for m in metrics {
                    ui.monospace(f(m));
                }
                ui.end_row();
            }
            let n_obs = metrics.first().map_or(0, |m| m.obstacles.len());
            for i in 0..n_obs {
                ui.label(format!("obst. {i} min dist / R"));
                for m in metrics {
                    match m.obstacles.get(i) {
                        Some(o) => ui.monospace(format!(
                            "{:.2} / {:.2}",
                            o.min_distance, o.min_distance_over_radius
                        )),
                        None => ui.monospace("—"),
                    };
                }
                ui.end_row();
            }
        });
}
