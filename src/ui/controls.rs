//! The side panel: scenario (presets, open, save), simulation (play, pause,
//! step, reset, speed), the quiver's settings, the scenario's sliders, the
//! laws flown, and the obstacles (the palette to drag from, the selected
//! one's radius, weight and activation).

use crate::choice::Choice as _;
use eframe::egui;
use egui::RichText;

use crate::field::path::ShapeKind;
use crate::field::{LawKind, Part};
use crate::picture::palette;
use crate::presets::SCENARIO_PRESETS;
use crate::render::painter::to_color32;
use crate::sim::{Scenario, World, params};

use super::commands::{Command, Param};
use super::state::{
    ColorScale, GRID_DENSITY_RANGE, RunMode, SIM_SPEED_RANGE, ViewSettings, quiver_law,
    quiver_law_names, quiver_part,
};
use super::world_view::PaletteObstacle;

/// What the panel reads (besides the view settings it edits in place).
pub struct ControlsInput<'a> {
    /// The edited scenario.
    pub scenario: &'a Scenario,
    /// The world flying it (its laws, a researcher's own too).
    pub world: &'a World,
    /// Where it came from.
    pub source: &'a str,
    /// Running or paused.
    pub mode: RunMode,
    /// Simulation time.
    pub time_s: f64,
    /// Steps so far and in the scenario.
    pub steps: (u64, u64),
    /// The selected obstacle.
    pub selected: Option<usize>,
    /// Paused at the end of the scenario.
    pub end_mark: Option<f64>,
    /// The last message: `(is_error, text)`.
    pub message: Option<&'a (bool, String)>,
    /// Whether the quiver goes through the GPU renderer.
    pub gpu_quiver: bool,
    /// Why the typed φ in the expression box does not parse.
    pub phi_error: Option<&'a str>,
    /// The laws the basin overlay can map.
    pub basin_laws: Vec<super::basin_overlay::BasinLaw>,
    /// What the basin overlay's job maps.
    pub basin_key: Option<&'a super::basin_overlay::BasinKey>,
    /// How its work stands.
    pub basin_status: &'a super::basin_overlay::BasinStatus,
    /// Its finest level landed.
    pub basin_level: Option<&'a super::basin_overlay::BasinLevel>,
    /// The ghost flights in flight.
    pub ghosts: Option<&'a crate::sim::ghosts::Ghosts>,
    /// Whether the GPU renderer is installed.
    pub gpu: bool,
}

/// Shows the panel. `path` is the path field's text and `phi` the
/// expression box's; view settings that touch no scenario are edited in
/// place.
pub fn show(
    ui: &mut egui::Ui,
    input: &ControlsInput<'_>,
    view: &mut ViewSettings,
    path: &mut String,
    phi: &mut String,
    cmds: &mut Vec<Command>,
) {
    let s = input.scenario;
    egui::ScrollArea::vertical().show(ui, |ui| {
        ui.heading("circumnav");
        ui.label(RichText::new(&s.name).strong());
        ui.label(RichText::new(input.source).small().weak());

        section(ui, "Scenario", |ui| {
            let mut picked: Option<&str> = None;
            egui::ComboBox::from_label("preset")
                .selected_text(
                    SCENARIO_PRESETS
                        .iter()
                        .find(|(n, _)| input.source == format!("preset:{n}"))
                        .map_or("(choose)", |(n, _)| *n),
                )
                .show_ui(ui, |ui| {
                    for (name, _) in SCENARIO_PRESETS {
                        if ui.selectable_label(false, name).clicked() {
                            picked = Some(name);
                        }
                    }
                });
            if let Some(name) = picked {
                cmds.push(Command::LoadPreset(name.to_owned()));
            }
            ui.horizontal(|ui| {
                let label = ui.label("file");
                ui.add(
                    egui::TextEdit::singleline(path)
                        .hint_text("path/to/scenario.toml")
                        .desired_width(170.0),
                )
                .labelled_by(label.id);
            });
            ui.horizontal(|ui| {
                if ui.button("Open").clicked() {
                    cmds.push(Command::LoadFile(path.trim().to_owned()));
                }
                if ui.button("Save").clicked() {
                    cmds.push(Command::SaveFile(path.trim().to_owned()));
                }
            });
            if let Some((is_error, text)) = input.message {
                let col = if *is_error {
                    to_color32(palette::UI_FILE_ERROR)
                } else {
                    to_color32(palette::UI_FILE_OK)
                };
                ui.label(RichText::new(text).color(col));
            }
        });

        section(ui, "Simulation", |ui| {
            ui.horizontal(|ui| {
                match input.mode {
                    RunMode::Running => {
                        if ui.button("Pause").clicked() {
                            cmds.push(Command::Pause);
                        }
                    }
                    RunMode::Paused => {
                        if ui.button("Play").clicked() {
                            cmds.push(Command::Play);
                        }
                    }
                }
                if ui.button("Step").clicked() {
                    cmds.push(Command::Step);
                }
                if ui.button("Reset").clicked() {
                    cmds.push(Command::Reset);
                }
            });
            if input.end_mark.is_some() {
                ui.horizontal(|ui| {
                    ui.label(RichText::new("end of scenario").color(to_color32(palette::UI_END)));
                    if ui.button("Continue").clicked() {
                        cmds.push(Command::Continue);
                    }
                });
            }
            ui.label(format!(
                "t = {:.1} s   step {} / {}",
                input.time_s, input.steps.0, input.steps.1
            ));
            let mut speed = view.sim_speed;
            let r = ui.add(
                egui::Slider::new(&mut speed, SIM_SPEED_RANGE)
                    .logarithmic(true)
                    .text("sim speed ×"),
            );
            if r.changed() {
                cmds.push(Command::SetSimSpeed(speed));
            }
        });

        section(ui, "Obstacles", |ui| {
            ui.horizontal(|ui| {
                let id = egui::Id::unique("obstacle-palette");
                let fill = ui.visuals().widgets.inactive.bg_fill;
                let stroke = ui.visuals().widgets.active.fg_stroke;
                ui.dnd_drag_source(id, PaletteObstacle, |ui| {
                    egui::Frame::new()
                        .fill(fill)
                        .stroke(egui::Stroke::new(1.5, stroke.color))
                        .corner_radius(12.0)
                        .inner_margin(egui::Margin::symmetric(10, 4))
                        .show(ui, |ui| ui.label("+ new obstacle"));
                });
                ui.label(
                    RichText::new("drag onto the map, or double-click it")
                        .small()
                        .weak(),
                );
            });
            if s.obstacles.is_empty() {
                ui.label(RichText::new("no obstacles").weak());
            }
            for (i, o) in s.obstacles.iter().enumerate() {
                let sel = input.selected == Some(i);
                let text = format!(
                    "obstacle {i}: ({:.1}, {:.1})  R {:.2}  W {:.0}",
                    o.center.x, o.center.y, o.radius, o.weight
                );
                if ui.selectable_label(sel, text).clicked() {
                    cmds.push(Command::Select(if sel { None } else { Some(i) }));
                }
            }
            if let Some(i) = input.selected.filter(|&i| i < s.obstacles.len()) {
                ui.separator();
                ui.label(RichText::new(format!("obstacle {i}")).strong());
                for key in ["radius", "weight"] {
                    if let Ok(p) = Param::parse(&format!("obstacles[{i}].{key}")) {
                        param_slider(ui, s, p, cmds);
                    }
                }
                choice_radios(ui, s, &format!("obstacles[{i}].activation"), cmds);
                if ui.button("Delete obstacle").clicked() {
                    cmds.push(Command::DeleteObstacle { index: i });
                }
            }
        });
        section(ui, "Quiver", |ui| {
            let mut name = quiver_law(input.world, &view.quiver_law).name().to_owned();
            egui::ComboBox::from_label("law shown")
                .selected_text(name.as_str())
                .show_ui(ui, |ui| {
                    for n in quiver_law_names(input.world) {
                        ui.selectable_value(&mut name, n.clone(), n);
                    }
                });
            let law = quiver_law(input.world, &name);
            let mut part = quiver_part(law, view.quiver_part);
            egui::ComboBox::from_label("part shown")
                .selected_text(part.name())
                .show_ui(ui, |ui| {
                    for p in Part::ALL.iter().copied().filter(|p| law.has_part(*p)) {
                        ui.selectable_value(&mut part, p, p.name());
                    }
                });
            if (name.as_str(), part) != (view.quiver_law.as_str(), view.quiver_part) {
                cmds.push(Command::SetQuiver(name, part));
            }
            ui.horizontal(|ui| {
                ui.radio_value(&mut view.unit_arrows, true, "unit arrows");
                ui.radio_value(&mut view.unit_arrows, false, "scaled");
            });
            ui.add(
                egui::Slider::new(&mut view.grid_density, GRID_DENSITY_RANGE).text("grid density"),
            );
            ui.horizontal(|ui| {
                ui.label("colour");
                ui.radio_value(&mut view.color_scale, ColorScale::Linear, "linear |v|");
                ui.radio_value(&mut view.color_scale, ColorScale::Log, "log |v|");
            });
            ui.checkbox(&mut view.singular, "singular points")
                .on_hover_text("mark the zeros and jumps of the field shown (maths §11.3)");
            ui.horizontal(|ui| {
                ui.checkbox(&mut view.follow_target, "follow target");
                if ui.button("Reset view").clicked() {
                    cmds.push(Command::ResetView);
                }
            });
            if !input.gpu_quiver {
                ui.label(
                    RichText::new("quiver: egui painter (no GPU renderer)")
                        .small()
                        .weak(),
                );
            }
        });

        section(ui, "Basin map", |ui| {
            super::basin_overlay::controls(
                ui,
                &mut view.basin,
                &input.basin_laws,
                input.basin_key,
                input.basin_status,
                input.basin_level,
            );
        });

        section(ui, "Ghost flights", |ui| {
            super::ghost_overlay::controls(
                ui,
                &mut view.ghosts,
                &input.basin_laws,
                input.gpu,
                input.ghosts,
            );
        });

        // The declared sliders and choices: the guidance's, then the rest.
        let sliders = params::sliders();
        let choices = params::choice_paths();
        let guidance = |p: &str| p.starts_with("guidance.");
        let on_path = |p: &str| p.starts_with("path.");
        let in_formation = |p: &str| p.starts_with("formation.");
        section(ui, "Path", |ui| {
            let now = s.path.kind();
            let mut picked = now;
            egui::ComboBox::from_label("shape")
                .selected_text(now.name())
                .show_ui(ui, |ui| {
                    for &kind in ShapeKind::ALL {
                        ui.selectable_value(&mut picked, kind, kind.name());
                    }
                });
            if picked != now {
                cmds.push(Command::SetShape(picked));
            }
            for p in sliders.iter().filter(|p| on_path(&p.to_string())) {
                param_slider(ui, s, p.clone(), cmds);
            }
            if now == ShapeKind::Expression {
                ui.label("φ(x, y) =");
                let r = ui.add(
                    egui::TextEdit::singleline(phi)
                        .code_editor()
                        .desired_width(f32::INFINITY),
                );
                if r.changed() {
                    cmds.push(Command::SetPhi(phi.clone()));
                }
                if let Some(e) = input.phi_error {
                    ui.label(
                        RichText::new(e)
                            .color(to_color32(palette::UI_ERROR))
                            .small(),
                    );
                    ui.label(RichText::new("the last good path flies on").small().weak());
                }
            }
        });
        // β scales gvf-parametric's parameter only: shown when it flies.
        let parametric = s.laws.contains(&LawKind::GvfParametric);
        let shown = |p: &Param| parametric || p.to_string() != "guidance.beta";
        section(ui, "Guidance", |ui| {
            for p in sliders
                .iter()
                .filter(|p| guidance(&p.to_string()) && shown(p))
            {
                param_slider(ui, s, p.clone(), cmds);
            }
            for path in choices.iter().filter(|p| guidance(p)) {
                choice_radios(ui, s, path, cmds);
            }
            super::schedule_blend::controls(ui, s, input.world, cmds);
        });

        section(ui, "Formation", |ui| {
            let flying = s.formation.is_some();
            let mut on = flying;
            ui.checkbox(&mut on, "fly a formation (N vehicles per law)");
            if on != flying {
                cmds.push(Command::SetFormation(on));
            }
            for p in sliders.iter().filter(|p| in_formation(&p.to_string())) {
                param_slider(ui, s, p.clone(), cmds);
            }
            for path in choices
                .iter()
                .filter(|p| in_formation(p) && !p.contains("[i]"))
            {
                choice_radios(ui, s, path, cmds);
            }
            if let Some(f) = s.formation.as_ref().filter(|f| !f.edges.is_empty()) {
                // Explicit edges are the file's to change.
                let edges: Vec<String> = f
                    .edges
                    .iter()
                    .map(|e| format!("{} to {} {:.0}°", e.from, e.to, e.lead_rad.to_degrees()))
                    .collect();
                ui.label(format!("edges (from the file): {}", edges.join(", ")));
            }
        });

        section(ui, "Vehicle, target, wind", |ui| {
            let elsewhere = |p: &str| guidance(p) || on_path(p) || in_formation(p);
            for p in sliders.iter().filter(|p| !elsewhere(&p.to_string())) {
                param_slider(ui, s, p.clone(), cmds);
            }
            for path in choices
                .iter()
                .filter(|p| !elsewhere(p) && !p.contains("[i]"))
            {
                choice_radios(ui, s, path, cmds);
            }
            ui.label("laws flown");
            ui.horizontal_wrapped(|ui| {
                for law in LawKind::ALL
                    .iter()
                    .copied()
                    .filter(|l| l.flies(s.path.kind()))
                {
                    let flown = s.laws.contains(&law);
                    let mut on = flown;
                    let only = flown && s.laws.len() == 1;
                    // A flown law in its colour (the law's own, as drawn).
                    let mut text = RichText::new(law.name());
                    if flown {
                        text = text.color(to_color32(palette::law_color(law)));
                    }
                    let r = ui.add_enabled(!only, egui::Checkbox::new(&mut on, text));
                    if r.changed() && on != flown {
                        cmds.push(Command::SetLawFlown(law, on));
                    }
                }
            });
        });
    });
}

fn section(ui: &mut egui::Ui, title: &str, body: impl FnOnce(&mut egui::Ui)) {
    egui::CollapsingHeader::new(title)
        .default_open(true)
        .show(ui, body);
}

/// A parameter's declared slider (label, range, scale).
fn param_slider(ui: &mut egui::Ui, s: &Scenario, p: Param, cmds: &mut Vec<Command>) {
    let (Some(slider), Ok(mut v)) = (p.info().meta.slider, p.get(s)) else {
        return;
    };
    let whole = matches!(p.info().meta.rule, crate::decl::Rule::Whole(..));
    let mut widget = egui::Slider::new(&mut v, slider.lo..=slider.hi)
        .logarithmic(slider.log)
        .clamping(egui::SliderClamping::Always)
        .text(slider.label);
    if whole {
        widget = widget.integer();
    }
    let r = ui.add(widget).on_hover_text(p.info().meta.doc);
    if r.changed() {
        cmds.push(Command::SetParam(p, v));
    }
}

/// A declared choice as radio buttons, labelled by its key.
fn choice_radios(ui: &mut egui::Ui, s: &Scenario, path: &str, cmds: &mut Vec<Command>) {
    let Ok((now, names)) = params::choice(s, path) else {
        return;
    };
    let key = path.rsplit('.').next().unwrap_or(path).replace('_', " ");
    let mut picked = now;
    ui.horizontal(|ui| {
        ui.label(key);
        for n in names {
            ui.radio_value(&mut picked, n, n);
        }
    });
    if picked != now {
        cmds.push(Command::SetChoice(path.to_owned(), picked.to_owned()));
    }
}
