//! The bottom panel: the paper's Fig. 10 live (radial error against time
//! for every flown law, the ±ε band, each law's convergence marked), the
//! metrics table of maths §7, and the feasibility warnings.

use eframe::egui;
use egui::{Color32, RichText};
use egui_plot::{Axis, Legend, Line, LineStyle, Plot, Span, VLine};

use crate::decl::Metrics as _;
use crate::picture::palette;
use crate::picture::scene::flight_label;
use crate::render::painter::to_color32;
use crate::sim::{LawMetrics, ObstacleClearance, Scenario};

use super::state::Flying;

/// Each flight's name and colour (the scene's), in the world's order.
fn flights(flying: &Flying) -> Vec<(String, Color32)> {
    flying
        .world
        .flights()
        .iter()
        .map(|f| {
            let c = to_color32(palette::flight_color(&flying.world, f.id));
            (flight_label(f.name(), f.id), c)
        })
        .collect()
}

/// The warnings, in a red frame that cannot be missed. Returns whether any
/// were shown.
pub fn warnings(ui: &mut egui::Ui, flying: &Flying) -> bool {
    if flying.warnings.is_empty() {
        return false;
    }
    egui::Frame::new()
        .fill(to_color32(palette::UI_WARNING_FILL))
        .stroke(egui::Stroke::new(1.5, to_color32(palette::UI_WARNING_RIM)))
        .inner_margin(6.0)
        .corner_radius(4.0)
        .show(ui, |ui| {
            for w in &flying.warnings {
                ui.label(
                    RichText::new(format!("NOT FLYABLE AS SET: {}", w.message))
                        .color(to_color32(palette::UI_WARNING_TEXT))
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
            .show(ui, |ui| metrics_table(ui, flying, &metrics));
    });
}

/// The error plot's axis: on a circle the radial error `ρ − r`, on any
/// other path the (signed) distance to the path.
pub fn error_axis_label(shape: crate::field::path::ShapeKind) -> &'static str {
    if shape == crate::field::path::ShapeKind::Circle {
        "radial error e = ρ - r (ε band)"
    } else {
        "distance to the path e (ε band)"
    }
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
    let flights = flights(flying);
    let lines: Vec<(String, Color32, Vec<[f64; 2]>)> = flights
        .iter()
        .zip(&flying.history)
        .map(|((name, c), h)| (name.clone(), *c, h.points().to_vec()))
        .collect();
    let conv: Vec<(String, Color32, f64)> = flights
        .iter()
        .zip(metrics)
        .filter_map(|((name, c), m)| {
            m.convergence_time_s
                .map(|t| (format!("{name} converged"), *c, t))
        })
        .collect();
    Plot::new("radial-error")
        .height(height)
        .legend(Legend::default())
        .x_axis_label("t (s)")
        .y_axis_label(error_axis_label(scenario.path.kind()))
        .include_x(0.0)
        .include_x(duration)
        .include_y(-2.0 * eps)
        .include_y(2.0 * eps)
        .allow_scroll(false)
        .show(ui, |plot| {
            plot.span(
                Span::new("±ε band", -eps..=eps)
                    .axis(Axis::Y)
                    .fill(to_color32(palette::BAND)),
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
                    .color(to_color32(palette::UI_DURATION))
                    .style(LineStyle::dotted_dense()),
            );
            if let Some(t) = end_mark {
                plot.vline(VLine::new("paused at end", t).color(to_color32(palette::UI_END)));
            }
        });
}

/// Every declared metric, its label and precision, "—" where it does not
/// exist yet; then each obstacle's clearance.
fn metrics_table(ui: &mut egui::Ui, flying: &Flying, metrics: &[LawMetrics]) {
    egui::Grid::new("metrics")
        .striped(true)
        .num_columns(metrics.len() + 1)
        .show(ui, |ui| {
            ui.label(RichText::new("metric").strong());
            for (name, c) in flights(flying) {
                ui.label(RichText::new(name).strong().color(c));
            }
            ui.end_row();
            for d in LawMetrics::METRICS {
                ui.label(d.label).on_hover_text(d.doc);
                for m in metrics {
                    ui.monospace(d.show(m));
                }
                ui.end_row();
            }
            let n_obs = metrics.first().map_or(0, |m| m.obstacles.len());
            for i in 0..n_obs {
                for d in ObstacleClearance::METRICS {
                    ui.label(format!("obst. {i} {}", d.label))
                        .on_hover_text(d.doc);
                    for m in metrics {
                        ui.monospace(
                            m.obstacles
                                .get(i)
                                .map_or_else(|| "—".to_owned(), |o| d.show(o)),
                        );
                    }
                    ui.end_row();
                }
            }
        });
}
