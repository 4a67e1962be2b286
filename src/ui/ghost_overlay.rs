//! Ghost flights in the world view: up to [`MAX_GHOSTS`] turn-limited
//! vehicles of one law scattered over the view from a seed
//! ([`crate::sim::ghosts`]), flown on the simulation's clock beside the
//! world and drawn as short fading trails. Through the GPU renderer every
//! trail is drawn (its segments go to the line pipeline's storage buffer,
//! one draw for all); egui's painter draws the first
//! [`PAINTER_GHOSTS`] and says so. Any edit of the scenario, another law,
//! count or seed scatters them again.

use serde::{Deserialize, Serialize};

use eframe::egui;

use crate::sim::Scenario;
use crate::sim::ghosts::{GhostLaw, Ghosts, MAX_GHOSTS};

use super::basin_overlay::BasinLaw;

/// The most ghosts egui's painter draws (it tessellates on the CPU).
pub const PAINTER_GHOSTS: usize = 1000;

/// The ghosts' saved settings (whether they fly is not saved).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct GhostSettings {
    /// Shown and flown.
    #[serde(skip)]
    pub on: bool,
    /// How many.
    pub count: u32,
    /// The seed they are scattered from.
    pub seed: u64,
    /// The law flown, by name (as the basin overlay's picker); empty: the
    /// first flown.
    pub law: String,
}

impl Default for GhostSettings {
    fn default() -> Self {
        Self {
            on: false,
            count: 2000,
            seed: 1,
            law: String::new(),
        }
    }
}

/// What the ghosts in flight are of.
#[derive(Clone, Debug, PartialEq)]
pub struct GhostKey {
    /// The scenario as edited.
    pub scenario: Scenario,
    /// The law.
    pub law: BasinLaw,
    /// How many.
    pub count: u32,
    /// The seed.
    pub seed: u64,
}

/// The ghosts in flight and what they are of.
#[derive(Default)]
pub struct GhostOverlay {
    run: Option<(GhostKey, Ghosts)>,
    restarts: u64,
}

impl GhostOverlay {
    /// The ghosts in flight.
    pub fn ghosts(&self) -> Option<&Ghosts> {
        self.run.as_ref().map(|(_, g)| g)
    }

    /// What they are of.
    pub fn key(&self) -> Option<&GhostKey> {
        self.run.as_ref().map(|(k, _)| k)
    }

    /// How many times they were scattered.
    pub fn restarts(&self) -> u64 {
        self.restarts
    }

    /// Makes the ghosts fly `want` (`None`: none), scattering them anew
    /// over `extent` when it differs from what flies.
    pub fn sync(&mut self, want: Option<GhostKey>, extent: Option<[f64; 4]>) {
        let Some(want) = want else {
            self.run = None;
            return;
        };
        if self.run.as_ref().is_some_and(|(k, _)| *k == want) {
            return;
        }
        let Some(extent) = extent else {
            return;
        };
        let law = match &want.law {
            BasinLaw::Builtin(k) => GhostLaw::Builtin(*k),
            BasinLaw::Custom(l) => GhostLaw::Custom(std::sync::Arc::clone(l)),
        };
        let ghosts = Ghosts::new(&want.scenario, law, want.count as usize, extent, want.seed);
        self.restarts += 1;
        self.run = Some((want, ghosts));
    }

    /// One fixed step of every ghost, at the world's target state before
    /// its own step.
    pub fn step(&mut self, target: &crate::field::TargetState) {
        if let Some((_, g)) = &mut self.run {
            g.step(target);
        }
    }
}

/// The next seed after `seed` (the re-seed button).
pub fn next_seed(seed: u64) -> u64 {
    let mut r = crate::sim::SplitMix64::new(seed);
    r.next_u64() % 1_000_000
}

/// The side panel's section: on/off, count, law, the seed and re-seed.
pub fn controls(
    ui: &mut egui::Ui,
    settings: &mut GhostSettings,
    choices: &[BasinLaw],
    gpu: bool,
    flying: Option<&Ghosts>,
) {
    ui.checkbox(&mut settings.on, "ghost flights");
    ui.add(
        egui::Slider::new(&mut settings.count, 1..=MAX_GHOSTS as u32)
            .logarithmic(true)
            .text("ghosts"),
    );
    let shown = choices
        .iter()
        .find(|l| l.name() == settings.law)
        .or(choices.first())
        .map_or("—", |l| l.name())
        .to_owned();
    egui::ComboBox::from_label("law flown by ghosts")
        .selected_text(shown)
        .show_ui(ui, |ui| {
            for l in choices {
                let n = l.name().to_owned();
                ui.selectable_value(&mut settings.law, n.clone(), n);
            }
        });
    ui.horizontal(|ui| {
        ui.label(format!("seed {}", settings.seed));
        if ui.button("Re-seed").clicked() {
            settings.seed = next_seed(settings.seed);
        }
    });
    if let Some(g) = flying
        && !gpu
        && g.len() > PAINTER_GHOSTS
    {
        ui.label(
            egui::RichText::new(format!(
                "egui painter (no GPU renderer): {PAINTER_GHOSTS} of {} ghosts drawn",
                g.len()
            ))
            .small()
            .weak(),
        );
    }
}
