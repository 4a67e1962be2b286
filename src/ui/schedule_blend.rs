//! The guidance section's gain schedules and the blend's weight (maths
//! §13): each of G, H, L's knots `[[distance, value], …]` as text to edit
//! (empty: the constant gain; applied on Enter or when the box loses
//! focus, an error said beside it), and, for each gvf-blend flight, the
//! weight `w` of gvf-sum at the vehicle now with the distance it is
//! computed from. The blend's `e_in` and `e_out` are declared sliders, shown
//! with the other guidance sliders.

use eframe::egui;
use egui::RichText;

use crate::field::schedule::Schedule;
use crate::field::{GuidanceParams, LawKind};
use crate::picture::palette;
use crate::render::painter::to_color32;
use crate::sim::{Scenario, World};

use super::commands::Command;

/// A scheduled gain.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Gain {
    /// The convergence gain G.
    G,
    /// The circulation gain H.
    H,
    /// The time-varying gain L.
    L,
}

impl Gain {
    /// The three, in the order the panel shows them.
    pub const ALL: [Self; 3] = [Self::G, Self::H, Self::L];

    /// The text box's label (tests find the box by it).
    pub fn label(self) -> &'static str {
        match self {
            Self::G => "G schedule",
            Self::H => "H schedule",
            Self::L => "L schedule",
        }
    }

    /// Its schedule in `g`.
    pub fn schedule(self, g: &GuidanceParams) -> &Schedule {
        match self {
            Self::G => &g.g_schedule,
            Self::H => &g.h_schedule,
            Self::L => &g.l_schedule,
        }
    }

    /// Its schedule in `g`, to change.
    pub fn schedule_mut(self, g: &mut GuidanceParams) -> &mut Schedule {
        match self {
            Self::G => &mut g.g_schedule,
            Self::H => &mut g.h_schedule,
            Self::L => &mut g.l_schedule,
        }
    }
}

/// Knots as the box shows them: `[[0.5, 4], [2.5, 0]]` (empty: none).
pub fn knots_text(s: &Schedule) -> String {
    if s.is_empty() {
        return String::new();
    }
    let k: Vec<String> = s
        .knots()
        .iter()
        .map(|[d, v]| format!("[{d}, {v}]"))
        .collect();
    format!("[{}]", k.join(", "))
}

/// The knots typed in the box (empty text: none), or what is wrong.
pub fn parse_knots(text: &str) -> Result<Vec<[f64; 2]>, String> {
    #[derive(serde::Deserialize)]
    struct Knots {
        k: Vec<[f64; 2]>,
    }
    if text.trim().is_empty() {
        return Ok(Vec::new());
    }
    toml::from_str::<Knots>(&format!("k = {text}"))
        .map(|k| k.k)
        .map_err(|_| "expected [[distance, value], …], e.g. [[0.5, 4], [2.5, 1]]".to_owned())
}

/// The schedules' boxes and the blend's weights, pushing a
/// [`Command::SetSchedule`] when a box is applied.
pub fn controls(ui: &mut egui::Ui, s: &Scenario, world: &World, cmds: &mut Vec<Command>) {
    let scheduled = s.laws.iter().any(|l| l.is_gvf() || *l == LawKind::GvfBlend);
    if scheduled {
        ui.label(RichText::new("gains by distance |e|: [[distance, value], …]").small());
        for gain in Gain::ALL {
            knots_box(ui, s, gain, cmds);
        }
    }
    for f in world.flights() {
        let config = world.field_config();
        let Some(w) = f
            .law()
            .blend_weight(config, &world.target(), f.vehicle.position)
        else {
            continue;
        };
        ui.add(
            egui::ProgressBar::new(w as f32)
                .desired_width(200.0)
                .text(format!("{}: w = {w:.3} (gvf-sum's share)", f.name())),
        );
    }
}

/// One gain's box: the scenario's knots unless it is being edited.
fn knots_box(ui: &mut egui::Ui, s: &Scenario, gain: Gain, cmds: &mut Vec<Command>) {
    let id = ui.scope_id().with(("schedule", gain.label()));
    let now = knots_text(gain.schedule(&s.guidance));
    let (mut text, mut error) = ui
        .data_mut(|d| d.get_temp::<(String, Option<String>)>(id))
        .unwrap_or_else(|| (now.clone(), None));
    let r = ui
        .horizontal(|ui| {
            let label = ui.label(gain.label());
            ui.add(
                egui::TextEdit::singleline(&mut text)
                    .hint_text("constant")
                    .desired_width(170.0),
            )
            .labelled_by(label.id)
        })
        .inner;
    if r.lost_focus() {
        match parse_knots(&text) {
            Ok(knots) => {
                error = None;
                if knots.as_slice() != gain.schedule(&s.guidance).knots() {
                    cmds.push(Command::SetSchedule(gain, knots));
                }
            }
            Err(e) => error = Some(e),
        }
    } else if !r.has_focus() && error.is_none() {
        // Not being edited: follow the scenario (a load, an undo).
        text = now;
    }
    if let Some(e) = &error {
        ui.label(
            RichText::new(e)
                .small()
                .color(to_color32(palette::UI_ERROR)),
        );
    }
    ui.data_mut(|d| d.insert_temp(id, (text, error)));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn knots_read_back_as_shown() {
        let s = Schedule::new(&[[0.5, 4.0], [2.5, 0.0]]).expect("two knots");
        assert_eq!(knots_text(&s), "[[0.5, 4], [2.5, 0]]");
        assert_eq!(parse_knots(&knots_text(&s)), Ok(s.knots().to_vec()));
        assert_eq!(parse_knots("  "), Ok(Vec::new()));
        assert!(parse_knots("[1, 2]").is_err());
    }
}
