//! The bottom panel: the paper's Fig. 10 live (radial error against time
//! for every flown law, the ±ε band, each law's convergence marked), in a
//! formation the phase errors beside it (each edge's `e_ij`, the tolerance
//! band, each law's formation time marked), the metrics table of maths §7
//! (and §12: one row set per law, one vehicle's §7 figures at a time), and
//! the feasibility warnings.

use eframe::egui;
use egui::{Color32, RichText};
use egui_plot::{Axis, ColorConflictHandling, Legend, Line, LineStyle, Plot, Span, VLine};

use crate::decl::Metrics as _;
use crate::picture::palette::{self, LawHue};
use crate::picture::scene::{edge_label, flight_label};
use crate::render::painter::to_color32;
use crate::sim::formation::FormationMetrics;
use crate::sim::{LawMetrics, ObstacleClearance, Scenario};

use super::state::{Flying, PhaseSeries};

/// Each flight's name and colour (the scene's), in the world's order.
fn flights(flying: &Flying) -> Vec<(String, Color32)> {
    flying
        .world
        .flights()
        .iter()
        .map(|f| {
            let c = to_color32(palette::flight_color(&flying.world, f.id));
            (
                flight_label(f.name(), f.id, flying.world.vehicles_per_law()),
                c,
            )
        })
        .collect()
}

/// Each law's name and colour (its first vehicle's), in the world's order.
fn laws(flying: &Flying) -> Vec<(String, Color32)> {
    let world = &flying.world;
    (0..world.law_count())
        .filter_map(|law| world.law_flights(law).first())
        .map(|f| {
            let c = to_color32(palette::flight_color(world, f.id));
            (f.name().to_owned(), c)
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

/// The error plot (in a formation with the phase-error plot beside it) and
/// the metrics table, side by side.
pub fn show(ui: &mut egui::Ui, scenario: &Scenario, flying: &Flying, end_mark: Option<f64>) {
    let metrics: Vec<LawMetrics> = flying.world.metrics();
    let mut table_width = 150.0 + 110.0 * metrics.len() as f32;
    if !flying.phase_history.is_empty() {
        // Two plots side by side: the table gives up width (it scrolls).
        table_width = table_width.min(0.36 * ui.available_width()).max(260.0);
    }
    let plot_width = (ui.available_width() - table_width - 12.0).max(200.0);
    ui.horizontal_top(|ui| {
        ui.vertical(|ui| {
            ui.set_width(plot_width);
            if flying.phase_history.is_empty() {
                error_plot(ui, scenario, flying, &metrics, end_mark);
            } else {
                let half = (plot_width - 8.0) / 2.0;
                ui.horizontal_top(|ui| {
                    ui.vertical(|ui| {
                        ui.set_width(half);
                        error_plot(ui, scenario, flying, &metrics, end_mark);
                    });
                    ui.vertical(|ui| {
                        ui.set_width(half);
                        phase_plot(ui, scenario, flying, end_mark);
                    });
                });
            }
        });
        ui.separator();
        egui::ScrollArea::new([!flying.phase_history.is_empty(), true])
            .id_salt("metrics-scroll")
            .show(ui, |ui| metrics_table(ui, flying, &metrics));
    });
}

/// A plot's legend: in a formation, of many lines, in small type, and the
/// lines of one name (a law's vehicles, or its edges beyond
/// [`PHASE_LEGEND_EDGES`]) one entry in the first one's colour.
fn legend(flying: &Flying) -> Legend {
    if flying.phase_history.is_empty() {
        Legend::default()
    } else {
        Legend::default()
            .text_style(egui::TextStyle::Small)
            .color_conflict_handling(ColorConflictHandling::PickFirst)
    }
}

/// The most phase-error lines (all laws together) the legend names one by
/// one (`gvf-sum e(0,1)`); beyond, one entry per law (`gvf-sum e_ij`).
pub const PHASE_LEGEND_EDGES: usize = 12;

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
    // In a formation, a law's vehicles share one legend entry (the law's
    // name, its first vehicle's colour): the world view's legend and the
    // hover tell them apart.
    let formation = !flying.phase_history.is_empty();
    let lines: Vec<(String, Color32, Vec<[f64; 2]>)> = flying
        .world
        .flights()
        .iter()
        .zip(flights(flying))
        .zip(&flying.history)
        .map(|((f, (label, c)), h)| {
            let name = if formation {
                f.name().to_owned()
            } else {
                label
            };
            (name, c, h.points().to_vec())
        })
        .collect();
    let conv: Vec<(String, Color32, f64)> = laws(flying)
        .into_iter()
        .zip(metrics)
        .filter_map(|((name, c), m)| {
            m.convergence_time_s
                .map(|t| (format!("{name} converged"), c, t))
        })
        .collect();
    Plot::new("radial-error")
        .height(height)
        .legend(legend(flying))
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

/// The phase-error plot's axis.
pub const PHASE_AXIS_LABEL: &str = "phase error e_ij (°) (tolerance band)";

/// Each law's phase errors (degrees) against time, each edge in a shade of
/// the law's colour ([`palette::vehicle_color`] by the edge's place), the
/// ±tolerance band, each law's formation time marked.
fn phase_plot(ui: &mut egui::Ui, scenario: &Scenario, flying: &Flying, end_mark: Option<f64>) {
    let world = &flying.world;
    let tol = world
        .formation_plan()
        .map_or(5.0, |p| p.tolerance.to_degrees());
    let duration = scenario.duration_s;
    let height = ui.available_height().max(80.0);
    let edges = world.formation_edges();
    let mut lines: Vec<(String, Color32, Vec<[f64; 2]>)> = Vec::new();
    let mut formed: Vec<(String, Color32, f64)> = Vec::new();
    let one_by_one = flying.phase_history.len() * edges.len() <= PHASE_LEGEND_EDGES;
    for (law, series) in flying.phase_history.iter().enumerate() {
        let Some(first) = world.law_flights(law).first() else {
            continue;
        };
        let name = first.name();
        let hue = LawHue::in_world(world, law);
        match series {
            PhaseSeries::Edges(hs) => {
                for (j, (e, h)) in edges.iter().zip(hs).enumerate() {
                    lines.push((
                        if one_by_one {
                            edge_label(name, e.receiver, e.sender)
                        } else {
                            format!("{name} e_ij")
                        },
                        to_color32(palette::vehicle_color(hue, j, edges.len())),
                        h.points().to_vec(),
                    ));
                }
            }
            PhaseSeries::Largest(h) => lines.push((
                format!("{name} max |e_ij| of {} edges", edges.len()),
                to_color32(hue.color()),
                h.points().to_vec(),
            )),
        }
        if let Some(t) = world
            .formation_metrics(law)
            .and_then(|m| m.formation_time_s)
        {
            formed.push((format!("{name} formed"), to_color32(hue.color()), t));
        }
    }
    Plot::new("phase-error")
        .height(height)
        .legend(legend(flying))
        .x_axis_label("t (s)")
        .y_axis_label(PHASE_AXIS_LABEL)
        .include_x(0.0)
        .include_x(duration)
        .include_y(-2.0 * tol)
        .include_y(2.0 * tol)
        .allow_scroll(false)
        .show(ui, |plot| {
            plot.span(
                Span::new("±tolerance band", -tol..=tol)
                    .axis(Axis::Y)
                    .fill(to_color32(palette::BAND)),
            );
            for (name, col, pts) in lines {
                plot.line(Line::new(name, pts).color(col).width(1.5));
            }
            for (name, col, t) in formed {
                plot.vline(
                    VLine::new(name, t)
                        .color(col)
                        .style(LineStyle::dashed_loose()),
                );
            }
            if let Some(t) = end_mark {
                plot.vline(VLine::new("paused at end", t).color(to_color32(palette::UI_END)));
            }
        });
}

/// The label of the metrics table's vehicle picker (formations only).
pub const VEHICLE_PICKER_LABEL: &str = "§7 figures of vehicle";

/// Every declared metric, its label and precision, "—" where it does not
/// exist yet; then each obstacle's clearance. One column per law; in a
/// formation the §12 rows first, then the §7 rows of one vehicle of each
/// law, picked above the table (vehicle 0 at first).
fn metrics_table(ui: &mut egui::Ui, flying: &Flying, metrics: &[LawMetrics]) {
    ui.vertical(|ui| metrics_rows(ui, flying, metrics));
}

fn metrics_rows(ui: &mut egui::Ui, flying: &Flying, metrics: &[LawMetrics]) {
    let world = &flying.world;
    let n = world.vehicles_per_law();
    let picker = egui::Id::unique("metrics-vehicle");
    let vehicle = ui
        .data(|d| d.get_temp::<usize>(picker))
        .unwrap_or(0)
        .min(n - 1);
    let picked: Vec<LawMetrics>;
    let metrics = if vehicle == 0 {
        metrics
    } else {
        picked = (0..metrics.len())
            .filter_map(|law| world.law_flights(law).get(vehicle))
            .map(|f| f.metrics())
            .collect();
        &picked[..]
    };
    let formation: Vec<FormationMetrics> = (0..metrics.len())
        .filter_map(|law| world.formation_metrics(law))
        .collect();
    if n > 1 {
        let mut pick = vehicle;
        egui::ComboBox::new("metrics-vehicle-picker", VEHICLE_PICKER_LABEL)
            .selected_text(format!("#{pick}"))
            .show_ui(ui, |ui| {
                for k in 0..n {
                    ui.selectable_value(&mut pick, k, format!("#{k}"));
                }
            });
        if pick != vehicle {
            ui.data_mut(|d| d.insert_temp(picker, pick));
        }
    }
    egui::Grid::new("metrics")
        .striped(true)
        .num_columns(metrics.len() + 1)
        .show(ui, |ui| {
            ui.label(RichText::new("metric").strong());
            for (name, c) in laws(flying) {
                ui.label(RichText::new(name).strong().color(c));
            }
            ui.end_row();
            if !formation.is_empty() {
                for d in FormationMetrics::METRICS {
                    ui.label(d.label).on_hover_text(d.doc);
                    for m in &formation {
                        ui.monospace(d.show(m));
                    }
                    ui.end_row();
                }
                ui.label("order").on_hover_text(
                    "Whether the vehicles' cyclic order along the motion is the one the graph's \
                     leads ask for",
                );
                for m in &formation {
                    ui.monospace(if m.order_ok { "kept" } else { "broken" });
                }
                ui.end_row();
                ui.label(RichText::new(format!("vehicle #{vehicle}")).strong());
                ui.end_row();
            }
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
