//! What widgets ask for. Panels never touch the simulation while they are
//! drawn: they push [`Command`]s, and the app applies them after the frame's
//! layout (the egui demo app's `Command`/`run_cmd` pattern).
//!
//! [`App::apply`] (here, beside the commands it applies) carries them
//! out: it edits a copy of the scenario, validates it and re-flies the
//! world.
//!
//! Scenario values are addressed by their declared paths
//! ([`crate::sim::params`]): a slider is a parameter whose declaration has a
//! slider, and its range is the declared one.

use glam::DVec2;

use crate::choice::Choice as _;

use crate::field::path::ShapeKind;
use crate::field::{LawKind, Obstacle, Part};
use crate::presets;
use crate::sim::Scenario;
pub use crate::sim::params::Param;

use super::app::{App, obstacle_radius_range};
use super::state::{Flying, RunMode, SIM_SPEED_RANGE, quiver_law, quiver_part};

/// A change the user asked for, applied after the panels are laid out.
#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    /// Set a scenario parameter (clamped to its slider's range).
    SetParam(Param, f64),
    /// Set a named choice by its path (`guidance.orbit`,
    /// `obstacles[1].activation`) to one of its names.
    SetChoice(String, String),
    /// Fly (or stop flying) a law.
    SetLawFlown(LawKind, bool),
    /// Fly a formation of three vehicles per law (the speed method off a
    /// circle, the radius method with k = r/8 on one), or none.
    SetFormation(bool),
    /// Turn the path into another shape ([`PathSpec::reshaped`]: about as
    /// large as now), flying the laws of the old that fly the new (or all
    /// that do).
    ///
    /// [`PathSpec::reshaped`]: crate::sim::path::PathSpec::reshaped
    SetShape(ShapeKind),
    /// Type the expression path's `φ(x, y)`: applied when it parses, else
    /// its error (with the column) is shown and the last good path flies on.
    SetPhi(String),
    /// Move obstacle `index`'s centre to `to` (world).
    MoveObstacle {
        /// Which obstacle.
        index: usize,
        /// New centre, world coordinates.
        to: DVec2,
    },
    /// Add an obstacle centred at `at` (world); it becomes the selection.
    AddObstacle {
        /// Centre, world coordinates.
        at: DVec2,
    },
    /// Set obstacle `index`'s keep-out radius (the rim drag; clamped to the
    /// radius slider's range, the inner radius kept at most half of it).
    ResizeObstacle {
        /// Which obstacle.
        index: usize,
        /// New radius.
        radius: f64,
    },
    /// Remove obstacle `index`.
    DeleteObstacle {
        /// Which obstacle.
        index: usize,
    },
    /// Select an obstacle (or none).
    Select(Option<usize>),
    /// Load a built-in preset by name.
    LoadPreset(String),
    /// Load a scenario file (or preset name).
    LoadFile(String),
    /// Save the edited scenario to a file.
    SaveFile(String),
    /// Restart the flight from `t = 0`.
    Reset,
    /// Fly on at the chosen simulation speed.
    Play,
    /// Stop the clock (the scenario stays editable).
    Pause,
    /// Pause and take exactly one step.
    Step,
    /// After the end mark: keep flying past the scenario's duration.
    Continue,
    /// Simulation speed (× real time).
    SetSimSpeed(f64),
    /// Which law (by name: a flown one, a researcher's own too, or a
    /// built-in one) and part the quiver shows.
    SetQuiver(String, Part),
    /// Fit the view to the scenario.
    ResetView,
    /// Set a gain's schedule to these knots (none: the constant gain).
    SetSchedule(super::schedule_blend::Gain, Vec<[f64; 2]>),
}

impl App {
    /// Applies a command now (what the panels' commands go through).
    pub fn apply(&mut self, cmd: Command) {
        match cmd {
            Command::SetParam(p, v) => {
                let Some(slider) = p.info().meta.slider else {
                    return;
                };
                if !v.is_finite() {
                    return;
                }
                let v = v.clamp(slider.lo, slider.hi);
                // A whole number's slider moves by whole steps.
                let v = match p.info().meta.rule {
                    crate::decl::Rule::Whole(..) => v.round(),
                    _ => v,
                };
                // The target speed scales the legs as loaded, so passing
                // through 0 loses nothing of their shape.
                let base = (p.to_string() == "target.speed").then(|| self.base_legs.clone());
                self.edit(|s| {
                    if let Some(legs) = base.filter(|b| b.len() == s.target.legs.len()) {
                        s.target.legs = legs;
                    }
                    if let Err(e) = p.set(s, v) {
                        debug_assert!(false, "slider {p}: {e}");
                    }
                });
            }
            Command::SetFormation(on) => self.edit(|s| {
                use crate::sim::formation::{FormationSpec, Method};
                let circle = s
                    .guidance
                    .standoff_radius
                    .filter(|_| s.path.kind() == crate::field::path::ShapeKind::Circle);
                s.formation = on.then(|| FormationSpec {
                    vehicles: 3,
                    method: if circle.is_some() {
                        Method::Radius
                    } else {
                        Method::Speed
                    },
                    gain: circle.map(|r| r / 8.0),
                    ..FormationSpec::default()
                });
            }),
            Command::SetSchedule(gain, knots) => {
                match crate::field::schedule::Schedule::new(&knots) {
                    Some(k) => self.edit(|s| *gain.schedule_mut(&mut s.guidance) = k),
                    None => {
                        self.message = Some((
                            true,
                            format!(
                                "{}: at most {} knots",
                                gain.label(),
                                crate::field::schedule::MAX_KNOTS
                            ),
                        ));
                    }
                }
            }
            Command::SetChoice(path, name) => self.edit(|s| {
                if let Err(e) = crate::sim::params::set_choice(s, &path, &name) {
                    debug_assert!(false, "choice {path}: {e}");
                }
            }),
            Command::SetShape(kind) => {
                let scale = self.scenario.path_scale();
                self.edit(|s| {
                    s.path = s.path.reshaped(kind, scale);
                    s.guidance.standoff_radius = (kind == crate::field::path::ShapeKind::Circle)
                        .then(|| s.guidance.standoff_radius.unwrap_or(scale));
                    let kept: Vec<_> = s.laws.iter().copied().filter(|l| l.flies(kind)).collect();
                    s.laws = if kept.is_empty() {
                        crate::field::LawKind::ALL
                            .iter()
                            .copied()
                            .filter(|l| l.flies(kind))
                            .collect()
                    } else {
                        kept
                    };
                });
                self.phi_text = self.scenario.path.phi().to_owned();
                self.phi_error = None;
            }
            Command::SetPhi(text) => {
                self.phi_text = text.clone();
                let mut candidate = self.scenario.clone();
                candidate.path.set_phi(&text);
                match candidate.validate("the expression box") {
                    Ok(()) => {
                        self.phi_error = None;
                        self.edit(|s| s.path.set_phi(&text));
                    }
                    Err(e) => self.phi_error = Some(e.to_string()),
                }
            }
            Command::SetLawFlown(law, on) => self.edit(|s| {
                let mut laws: Vec<_> = crate::field::LawKind::ALL
                    .iter()
                    .copied()
                    .filter(|l| if *l == law { on } else { s.laws.contains(l) })
                    .collect();
                if laws.is_empty() {
                    laws = s.laws.clone();
                }
                s.laws = laws;
            }),
            Command::MoveObstacle { index, to } => {
                if to.is_finite() {
                    self.edit(|s| {
                        if let Some(o) = s.obstacles.get_mut(index) {
                            o.center = to;
                        }
                    });
                }
            }
            Command::AddObstacle { at } => {
                if at.is_finite() {
                    let (lo, hi) = obstacle_radius_range();
                    let r = (self.scenario.path_scale() * 0.6).clamp(lo * 10.0, hi / 2.0);
                    let like = self.scenario.obstacles.last().copied();
                    self.edit(|s| {
                        s.obstacles.push(Obstacle {
                            center: at,
                            radius: like.map_or(r, |o| o.radius),
                            weight: like.map_or(50.0, |o| o.weight),
                            inner_radius: Obstacle::DEFAULT_INNER_RADIUS,
                            activation: like.map_or_else(Default::default, |o| o.activation),
                        });
                    });
                    self.selected = Some(self.scenario.obstacles.len().saturating_sub(1));
                }
            }
            Command::ResizeObstacle { index, radius } => {
                if radius.is_finite() {
                    let (lo, hi) = obstacle_radius_range();
                    let r = radius.clamp(lo, hi);
                    self.edit(|s| {
                        if let Some(o) = s.obstacles.get_mut(index) {
                            o.radius = r;
                            o.inner_radius = o.inner_radius.min(r * 0.5);
                        }
                    });
                }
            }
            Command::DeleteObstacle { index } => {
                if index < self.scenario.obstacles.len() {
                    self.edit(|s| {
                        s.obstacles.remove(index);
                    });
                    self.selected = None;
                }
            }
            Command::Select(i) => {
                self.selected = i.filter(|i| *i < self.scenario.obstacles.len());
            }
            Command::LoadPreset(name) => match presets::preset(&name) {
                Some(Ok(s)) => self.load(s, format!("preset:{name}")),
                Some(Err(e)) => self.message = Some((true, e.to_string())),
                None => self.message = Some((true, format!("no preset named `{name}`"))),
            },
            Command::LoadFile(path) => {
                if path.is_empty() {
                    self.message = Some((true, "type a scenario file's path first".to_owned()));
                } else {
                    match presets::load_scenario(&path) {
                        Ok(l) => self.load(l.scenario, l.source),
                        Err(e) => {
                            self.message =
                                Some((true, format!("{e}\n(the current scenario is unchanged)")));
                        }
                    }
                }
            }
            Command::SaveFile(path) => self.save_scenario(&path),
            Command::Reset => {
                self.flying = Flying::new(&self.scenario, &self.custom_laws, 0);
                self.end_mark = None;
                self.past_end = false;
                self.accumulator_s = 0.0;
            }
            Command::Play => {
                if self.end_mark.is_some() {
                    self.past_end = true;
                    self.end_mark = None;
                }
                self.mode = RunMode::Running;
            }
            Command::Pause => {
                self.mode = RunMode::Paused;
                self.accumulator_s = 0.0;
            }
            Command::Step => {
                self.mode = RunMode::Paused;
                self.accumulator_s = 0.0;
                if self.end_mark.is_some() {
                    self.past_end = true;
                    self.end_mark = None;
                }
                self.step_once();
            }
            Command::Continue => {
                self.past_end = true;
                self.end_mark = None;
                self.mode = RunMode::Running;
            }
            Command::SetSimSpeed(x) => {
                if x.is_finite() {
                    self.settings.view.sim_speed =
                        x.clamp(*SIM_SPEED_RANGE.start(), *SIM_SPEED_RANGE.end());
                }
            }
            Command::SetQuiver(name, part) => {
                let law = quiver_law(&self.flying.world, &name);
                self.settings.view.quiver_part = quiver_part(law, part);
                self.settings.view.quiver_law = law.name().to_owned();
            }
            Command::ResetView => self.view_state.fit_requested = true,
        }
    }

    /// Edits a copy of the scenario; if it validates it replaces the
    /// scenario and the world is re-flown to the current step, else the
    /// error is shown and nothing changes.
    fn edit(&mut self, f: impl FnOnce(&mut Scenario)) {
        let mut s = self.scenario.clone();
        f(&mut s);
        if s == self.scenario {
            return;
        }
        match s.validate("edited scenario") {
            Ok(()) => {
                let k = self.flying.world.step_index();
                if matches!(self.message, Some((true, _))) {
                    self.message = None;
                }
                self.scenario = s;
                self.flying = Flying::new(&self.scenario, &self.custom_laws, k);
                if self.flying.world.step_index() < k {
                    // Too long to re-fly: the flight restarted.
                    self.end_mark = None;
                    self.past_end = false;
                }
            }
            Err(e) => self.message = Some((true, e.to_string())),
        }
    }

    fn load(&mut self, s: Scenario, source: String) {
        self.message = Some((false, format!("loaded {}", s.name)));
        self.base_legs = s.target.legs.clone();
        self.phi_text = s.path.phi().to_owned();
        self.phi_error = None;
        self.scenario = s;
        self.source = source;
        if !self.source.starts_with("preset:") {
            self.path_text = self.source.clone();
        }
        self.selected = None;
        self.flying = Flying::new(&self.scenario, &self.custom_laws, 0);
        self.end_mark = None;
        self.past_end = false;
        self.accumulator_s = 0.0;
        self.mode = RunMode::Running;
        self.view_state.fit_requested = true;
    }

    fn save_scenario(&mut self, path: &str) {
        if path.is_empty() {
            self.message = Some((true, "type a path to save to first".to_owned()));
            return;
        }
        let text = self.scenario.to_toml_string();
        let result =
            crate::output::AtomicFile::create(std::path::Path::new(path)).and_then(|mut f| {
                use std::io::Write as _;
                f.write_all(text.as_bytes())?;
                f.commit()
            });
        self.message = Some(match result {
            Ok(()) => {
                self.source = path.to_owned();
                (false, format!("saved {path}"))
            }
            Err(e) => (true, format!("cannot save {path}: {e}")),
        });
    }
}
