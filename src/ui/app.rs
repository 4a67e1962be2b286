//! The [`App`]: owns the edited scenario and the flight, runs the fixed
//! steps each frame, lays out the panels, then applies their commands.
//!
//! A parameter change rebuilds the world from the edited scenario (checked
//! with [`Scenario::validate`]) and re-flies it from `t = 0` up to the
//! current step, so the clock, the trails, the plot and the metrics all
//! describe the scenario as it now stands (beyond
//! [`REPLAY_MAX_STEPS`](super::state::REPLAY_MAX_STEPS) the flight restarts
//! instead).

use eframe::egui;
use std::path::PathBuf;
use std::sync::{Arc, Mutex};
use std::time::Instant;

use egui::RichText;

use crate::presets;
use crate::sim::{Leg, Scenario, World};

use super::basin_overlay::{self, BasinKey, BasinOverlay};
use super::bench::{Bench, BenchConfig};
use super::commands::Command;
use super::controls::{self, ControlsInput};
use super::ghost_overlay::{GhostKey, GhostOverlay};
use super::plots;
use super::singular_overlay::{self, SingularKey, SingularOverlay};
use super::state::{CustomLaws, Flying, RunMode, SIM_SPEED_RANGE, Settings};
use super::world_view::{self, SceneInput, WorldViewState};
use crate::picture::WorldView;
use crate::picture::palette;
use crate::render::painter::to_color32;

/// The key of the settings in eframe's store.
pub const SETTINGS_KEY: &str = "circumnav-settings";

/// The most fixed steps one frame may run (a slow frame at ×100 catches up
/// over several frames instead of freezing).
pub const MAX_STEPS_PER_FRAME: u64 = 5000;

/// Where settings are read from and written to.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Persistence {
    /// Neither read nor written (`--no-persist`).
    Off,
    /// eframe's own store (the real app).
    Eframe,
    /// A JSON file (tests use a temporary one).
    File(PathBuf),
}

/// How to start the app.
#[derive(Clone, Debug)]
pub struct AppOptions {
    /// A scenario file or preset name that wins over the saved one.
    pub scenario: Option<String>,
    /// Where settings live.
    pub persistence: Persistence,
    /// Close once the flight reaches this simulated time (it stops there,
    /// or at the end of the duration if that comes first), after the
    /// screenshot: the picture does not depend on how fast the machine is.
    pub exit_after_s: Option<f64>,
    /// Save a PNG of the window just before closing.
    pub screenshot: Option<PathBuf>,
    /// Run the frame benchmark.
    pub bench: Option<BenchConfig>,
    /// Simulation speed at start (overrides the saved one).
    pub sim_speed: Option<f64>,
    /// Overlays switched on at start.
    pub overlays: super::Overlays,
}

impl Default for AppOptions {
    fn default() -> Self {
        Self {
            scenario: None,
            persistence: Persistence::Off,
            exit_after_s: None,
            screenshot: None,
            bench: None,
            sim_speed: None,
            overlays: super::Overlays::default(),
        }
    }
}

pub(super) type ScreenshotSlot = Arc<Mutex<Option<Arc<egui::ColorImage>>>>;

/// The app.
pub struct App {
    pub(super) settings: Settings,
    pub(super) persistence: Persistence,
    pub(super) scenario: Scenario,
    pub(super) base_legs: Vec<Leg>,
    pub(super) source: String,
    pub(super) custom_laws: CustomLaws,
    pub(super) flying: Flying,
    pub(super) mode: RunMode,
    pub(super) accumulator_s: f64,
    pub(super) end_mark: Option<f64>,
    pub(super) past_end: bool,
    pub(super) selected: Option<usize>,
    pub(super) path_text: String,
    /// The expression box's text (what was typed, parsed or not).
    pub(super) phi_text: String,
    /// Why the typed φ does not parse (the last good path flies on).
    pub(super) phi_error: Option<String>,
    pub(super) message: Option<(bool, String)>,
    pub(super) view_state: WorldViewState,
    pub(super) gpu: bool,
    pub(super) exit_after_s: Option<f64>,
    pub(super) screenshot_path: Option<PathBuf>,
    pub(super) screenshot: ScreenshotSlot,
    /// When the screenshot was asked for (only to give up on it).
    pub(super) screenshot_requested: Option<Instant>,
    pub(super) closing: bool,
    pub(super) bench: Option<Bench>,
    /// What the user should know about the adapter (a software
    /// rasterizer), until dismissed.
    pub(super) notice: Option<String>,
    /// The basin overlay's job and the levels that landed.
    pub(super) basin: BasinOverlay,
    /// The singular points' search and the points shown.
    pub(super) singular: SingularOverlay,
    /// The ghost flights.
    pub(super) ghosts: GhostOverlay,
}

impl App {
    /// Builds the app: settings from the store, the scenario (command line,
    /// else the last one used, else `seed-pulse`), and the GPU renderer when
    /// the wgpu backend is there.
    pub fn new(cc: &eframe::CreationContext<'_>, options: AppOptions) -> Self {
        let settings: Settings = match &options.persistence {
            Persistence::Off => Settings::default(),
            Persistence::Eframe => cc
                .storage
                .and_then(|s| eframe::get_value(s, SETTINGS_KEY))
                .unwrap_or_default(),
            Persistence::File(p) => std::fs::read_to_string(p)
                .ok()
                .and_then(|t| serde_json::from_str(&t).ok())
                .unwrap_or_default(),
        };
        let mut message = None;
        let (scenario, source) = match Self::initial_scenario(&options, &settings) {
            Ok(x) => x,
            Err(e) => {
                message = Some((true, e));
                Self::fallback_scenario()
            }
        };
        // CIRCUMNAV_NO_GPU_RENDERER=1 draws the quiver and scene with egui's
        // painter instead (for comparing frame times).
        let painter_only = std::env::var_os("CIRCUMNAV_NO_GPU_RENDERER").is_some();
        let gpu = match &cc.wgpu_render_state {
            Some(_) if painter_only => false,
            // `install` declines devices the renderer cannot use; then egui's
            // painter draws the quiver and the scene.
            Some(rs) => crate::render::callback::install(rs),
            None => false,
        };
        let notice = cc.wgpu_render_state.as_ref().and_then(|rs| {
            let info = rs.adapter.get_info();
            software_rasterizer_notice(&info.name, info.device_type)
        });
        if let Some(n) = &notice {
            eprintln!("note: {n}");
        }
        cc.egui_ctx.set_theme(egui::Theme::Light);
        let flying = Flying::new(&scenario, &CustomLaws::default(), 0);
        let mut view_state = WorldViewState::default();
        // A scenario from the command line or a fresh start: fit it.
        view_state.fit_requested = options.scenario.is_some() || settings.last_source.is_none();
        let path_text = if source.starts_with("preset:") {
            String::new()
        } else {
            source.clone()
        };
        let scenario_phi = scenario.path.phi().to_owned();
        let mut settings = settings;
        if let Some(x) = options.sim_speed {
            settings.view.sim_speed = x;
        }
        settings.view.sim_speed = settings
            .view
            .sim_speed
            .clamp(*SIM_SPEED_RANGE.start(), *SIM_SPEED_RANGE.end());
        if !settings.view.sim_speed.is_finite() {
            settings.view.sim_speed = 1.0;
        }
        let o = &options.overlays;
        if let Some(law) = &o.basin {
            settings.view.basin.on = true;
            settings.view.basin.law = law.clone();
        }
        if let Some(k) = o.basin_headings {
            settings.view.basin.headings = k;
        }
        if let Some(n) = o.basin_grid {
            settings.view.basin.finest = n;
        }
        if o.singular {
            settings.view.singular = true;
        }
        if let Some(n) = o.ghosts {
            settings.view.ghosts.on = true;
            settings.view.ghosts.count = n;
        }
        Self {
            persistence: options.persistence,
            base_legs: scenario.target.legs.clone(),
            scenario,
            source,
            custom_laws: CustomLaws::default(),
            flying,
            mode: RunMode::Running,
            accumulator_s: 0.0,
            end_mark: None,
            past_end: false,
            selected: None,
            path_text,
            phi_text: scenario_phi,
            phi_error: None,
            message,
            view_state,
            gpu,
            exit_after_s: options.exit_after_s,
            screenshot_path: options.screenshot,
            screenshot: Arc::new(Mutex::new(None)),
            screenshot_requested: None,
            closing: false,
            bench: options.bench.map(Bench::new),
            notice,
            settings,
            basin: BasinOverlay::default(),
            singular: SingularOverlay::default(),
            ghosts: GhostOverlay::default(),
        }
    }

    /// Flies `laws` (a researcher's own) beside the scenario's from now
    /// on, in every rebuilt world too; the quiver's law picker offers them.
    /// The flight restarts.
    pub fn with_laws(mut self, laws: CustomLaws) -> Self {
        self.custom_laws = laws;
        self.apply(Command::Reset);
        self
    }

    fn fallback_scenario() -> (Scenario, String) {
        // The built-in presets are parsed by the core's tests; one that did
        // not parse would be a build defect, not a user error.
        let s = presets::preset("seed-pulse")
            .and_then(Result::ok)
            .expect("the built-in preset seed-pulse parses");
        (s, "preset:seed-pulse".to_owned())
    }

    fn initial_scenario(
        options: &AppOptions,
        settings: &Settings,
    ) -> Result<(Scenario, String), String> {
        if let Some(arg) = &options.scenario {
            return presets::load_scenario(arg)
                .map(|l| (l.scenario, l.source))
                .map_err(|e| e.to_string());
        }
        if let Some(toml) = &settings.last_scenario_toml {
            let source = settings
                .last_source
                .clone()
                .unwrap_or_else(|| "saved".to_owned());
            if let Ok(s) = Scenario::from_toml_str(toml, "saved settings", "saved") {
                return Ok((s, source));
            }
        }
        if let Some(src) = &settings.last_source
            && let Ok(l) = presets::load_scenario(src.strip_prefix("preset:").unwrap_or(src))
        {
            return Ok((l.scenario, l.source));
        }
        Ok(Self::fallback_scenario())
    }

    // ---- read access (tests and panels) ----

    /// The scenario as edited.
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// The world in flight.
    pub fn world(&self) -> &World {
        &self.flying.world
    }

    /// The flight with its trails and history.
    pub fn flying(&self) -> &Flying {
        &self.flying
    }

    /// Running or paused.
    pub fn run_mode(&self) -> RunMode {
        self.mode
    }

    /// Paused at the end of the duration: the time of the mark.
    pub fn end_mark(&self) -> Option<f64> {
        self.end_mark
    }

    /// The selected obstacle.
    pub fn selected_obstacle(&self) -> Option<usize> {
        self.selected
    }

    /// The last message shown: `(is_error, text)`.
    pub fn message(&self) -> Option<&(bool, String)> {
        self.message.as_ref()
    }

    /// Where the scenario came from (a path or `preset:NAME`).
    pub fn source(&self) -> &str {
        &self.source
    }

    /// The saved settings as they stand.
    pub fn settings(&self) -> &Settings {
        &self.settings
    }

    /// The view settings, editable (tests set zoom and centre).
    pub fn view_settings_mut(&mut self) -> &mut super::state::ViewSettings {
        &mut self.settings.view
    }

    /// Parts of the world the view leaves undrawn: tests use it to prove
    /// that the window snapshot notices a missing part.
    pub fn leave_out_mut(&mut self) -> &mut world_view::LeaveOut {
        &mut self.view_state.leave_out
    }

    /// The world view's rectangle on screen and the world it showed in the
    /// last frame.
    pub fn world_view(&self) -> Option<(egui::Rect, WorldView)> {
        self.view_state.transform
    }

    /// How many radio half-links the world view drew in the last frame.
    pub fn links_drawn(&self) -> usize {
        self.view_state.links_drawn
    }

    /// The quiver of the last frame.
    pub fn quiver(&self) -> &world_view::QuiverData {
        &self.view_state.quiver
    }

    /// The notice shown above the world view (a software rasterizer), if
    /// not dismissed.
    pub fn notice(&self) -> Option<&str> {
        self.notice.as_deref()
    }

    /// Whether the last frame's quiver went through the GPU renderer.
    pub fn gpu_quiver(&self) -> bool {
        self.view_state.gpu_quiver
    }

    /// The basin overlay (its level, generation and status).
    pub fn basin(&self) -> &BasinOverlay {
        &self.basin
    }

    /// The view's drawn basin level this frame: `(generation, cells a
    /// side)`, `None` where none was drawn.
    pub fn basin_drawn(&self) -> Option<(u64, u32)> {
        self.view_state.basin_drawn
    }

    /// The singular points' overlay (the points shown, the searches).
    pub fn singular(&self) -> &SingularOverlay {
        &self.singular
    }

    /// What the singular points' search should be of now (`None`: off, or
    /// no view yet).
    fn singular_key(&self) -> Option<SingularKey> {
        if !self.settings.view.singular {
            return None;
        }
        let (_, v) = self.view_state.transform?;
        let world = &self.flying.world;
        let law = super::state::quiver_law(world, &self.settings.view.quiver_law);
        let part = super::state::quiver_part(law, self.settings.view.quiver_part);
        let law = match law.builtin() {
            Some(k) => basin_overlay::BasinLaw::Builtin(k),
            None => singular_overlay::law_named(&self.custom_laws.0, law.name())?,
        };
        Some(SingularKey {
            scenario: self.scenario.clone(),
            law,
            part,
            target: world.target(),
            extent: singular_overlay::extent_of(&v),
        })
    }

    /// The ghost flights.
    pub fn ghosts(&self) -> &GhostOverlay {
        &self.ghosts
    }

    /// What the ghosts should fly now (`None`: off).
    fn ghost_key(&self) -> Option<GhostKey> {
        let g = &self.settings.view.ghosts;
        if !g.on {
            return None;
        }
        let law = basin_overlay::pick_law(&self.scenario, &self.custom_laws.0, &g.law)?;
        Some(GhostKey {
            scenario: self.scenario.clone(),
            law,
            count: g.count.clamp(1, crate::sim::ghosts::MAX_GHOSTS as u32),
            seed: g.seed,
        })
    }

    /// Scatters the ghosts anew where what they should fly changed, over
    /// the view of the last frame.
    fn sync_ghosts(&mut self) {
        let want = self.ghost_key();
        let extent = self
            .view_state
            .transform
            .map(|(_, v)| singular_overlay::extent_of(&v));
        self.ghosts.sync(want, extent);
    }

    /// One fixed step of the flight and of the ghosts beside it.
    pub(super) fn step_once(&mut self) {
        let target = self.flying.world.target();
        self.ghosts.step(&target);
        self.flying.step();
    }

    /// What the basin overlay should map now (`None`: it is off).
    fn basin_key(&self) -> Option<BasinKey> {
        let b = &self.settings.view.basin;
        if !b.on {
            return None;
        }
        let law = basin_overlay::pick_law(&self.scenario, &self.custom_laws.0, &b.law)?;
        Some(BasinKey {
            scenario: self.scenario.clone(),
            law,
            headings: b.headings.clamp(
                *basin_overlay::HEADINGS_RANGE.start(),
                *basin_overlay::HEADINGS_RANGE.end(),
            ),
            finest: b.finest.clamp(basin_overlay::COARSEST, 1024),
            extent: crate::sim::basin::BasinGrid::default_extent(&self.scenario),
        })
    }

    /// The settings as they would be saved now.
    fn current_settings(&self) -> Settings {
        let mut s = self.settings.clone();
        s.last_source = Some(self.source.clone());
        s.last_scenario_toml = Some(self.scenario.to_toml_string());
        s
    }

    /// Writes the settings to the [`Persistence::File`] store (eframe's
    /// store is written by eframe through [`eframe::App::save`]).
    pub fn save_settings(&self) -> std::io::Result<()> {
        if let Persistence::File(p) = &self.persistence {
            let text = serde_json::to_string_pretty(&self.current_settings())
                .map_err(std::io::Error::other)?;
            std::fs::write(p, text)?;
        }
        Ok(())
    }

    /// Runs the fixed steps this frame owes: real time × speed, in whole
    /// steps of `dt`; pauses with a mark at the end of the duration.
    fn advance(&mut self, real_dt_s: f64) {
        if self.mode != RunMode::Running {
            return;
        }
        let dt = self.scenario.dt_s;
        let speed = self.settings.view.sim_speed;
        self.accumulator_s += real_dt_s.clamp(0.0, 0.25) * speed;
        let owed = (self.accumulator_s / dt).floor();
        let n = if owed.is_finite() && owed > 0.0 {
            (owed as u64).min(MAX_STEPS_PER_FRAME)
        } else {
            0
        };
        self.accumulator_s -= owed.max(0.0) * dt;
        // With --exit-after, never past the step it stops at.
        let n = match self.exit_step() {
            Some(stop) => n.min(stop.saturating_sub(self.flying.world.step_index())),
            None => n,
        };
        if !(self.accumulator_s.is_finite()) || self.accumulator_s > dt * MAX_STEPS_PER_FRAME as f64
        {
            self.accumulator_s = 0.0;
        }
        for _ in 0..n {
            if !self.past_end && self.flying.world.is_finished() {
                break;
            }
            self.step_once();
        }
        if !self.past_end && self.flying.world.is_finished() {
            self.mode = RunMode::Paused;
            self.end_mark = Some(self.flying.world.time());
            self.accumulator_s = 0.0;
        }
    }
}

/// The obstacle radius slider's range (the rim drag keeps to it too).
pub fn obstacle_radius_range() -> (f64, f64) {
    crate::sim::params::Param::parse("obstacles[0].radius")
        .ok()
        .and_then(|p| p.info().meta.slider)
        .map_or((0.1, 100.0), |s| (s.lo, s.hi))
}

/// What to tell the user when the adapter draws on the CPU (Mesa's
/// llvmpipe or lavapipe, SwiftShader): there the window's pixel fill,
/// not the app, takes the frame (115–145 ms a frame measured at 1280×800
/// on two cores, the app's own work about 2 ms of it), and the remedy is
/// the GPU's own driver. `None` for a real GPU.
pub fn software_rasterizer_notice(
    adapter: &str,
    device_type: eframe::wgpu::DeviceType,
) -> Option<String> {
    let name = adapter.to_lowercase();
    let software = device_type == eframe::wgpu::DeviceType::Cpu
        || ["llvmpipe", "lavapipe", "softpipe", "swiftshader"]
            .iter()
            .any(|s| name.contains(s));
    software.then(|| {
        format!(
            "running on a software rasterizer ({adapter}): expect ~130 ms frames at \
             1280×800; install your GPU's Vulkan driver (`vulkaninfo --summary` lists the \
             devices Vulkan sees)"
        )
    })
}

impl eframe::App for App {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        self.bench_frame(&ctx, frame);
        self.exit_and_screenshot(&ctx);
        let real_dt = f64::from(ui.input(|i| i.stable_dt));
        self.sync_ghosts();
        self.advance(real_dt);
        // An edit made between frames (a test's `apply`) cancels here,
        // before anything is drawn.
        let want = self.basin_key();
        self.basin.sync(want, &ctx);
        self.basin.poll(&ctx);
        let want = self.singular_key();
        self.singular.sync(want, &ctx);
        if self.mode == RunMode::Running || self.exit_after_s.is_some() || self.bench.is_some() {
            ctx.request_repaint();
        }

        let mut cmds: Vec<Command> = Vec::new();
        let follow_before = self.settings.view.follow_target;
        let controls_input = ControlsInput {
            scenario: &self.scenario,
            world: &self.flying.world,
            source: &self.source,
            mode: self.mode,
            time_s: self.flying.world.time(),
            steps: (
                self.flying.world.step_index(),
                self.flying.world.total_steps(),
            ),
            selected: self.selected,
            end_mark: self.end_mark,
            message: self.message.as_ref(),
            gpu_quiver: self.view_state.gpu_quiver || !self.gpu,
            phi_error: self.phi_error.as_deref(),
            basin_laws: basin_overlay::law_choices(&self.scenario, &self.custom_laws.0),
            basin_key: self.basin.key(),
            basin_status: self.basin.status(),
            basin_level: self.basin.level(),
            ghosts: self.ghosts.ghosts(),
            gpu: self.gpu,
        };
        egui::Panel::left("controls")
            .resizable(true)
            .default_size(300.0)
            .min_size(240.0)
            .show(ui, |ui| {
                controls::show(
                    ui,
                    &controls_input,
                    &mut self.settings.view,
                    &mut self.path_text,
                    &mut self.phi_text,
                    &mut cmds,
                );
            });
        egui::Panel::bottom("plots")
            .resizable(true)
            .default_size(250.0)
            .min_size(140.0)
            .show(ui, |ui| {
                ui.add_space(4.0);
                plots::show(ui, &self.scenario, &self.flying, self.end_mark);
            });
        egui::CentralPanel::default()
            .frame(egui::Frame::NONE)
            .show(ui, |ui| {
                if let Some(text) = &self.notice {
                    let mut dismissed = false;
                    ui.horizontal_wrapped(|ui| {
                        ui.label(RichText::new(text).color(to_color32(palette::UI_NOTICE)));
                        dismissed = ui.small_button("Dismiss").clicked();
                    });
                    if dismissed {
                        self.notice = None;
                    }
                }
                if plots::warnings(ui, &self.flying) {
                    ui.add_space(2.0);
                }
                if let Some((true, text)) = &self.message {
                    ui.label(
                        RichText::new(format!("Error: {text}"))
                            .color(to_color32(palette::UI_ERROR))
                            .strong(),
                    );
                }
                let input = SceneInput {
                    scenario: &self.scenario,
                    flying: &self.flying,
                    selected: self.selected,
                    end_mark: self.end_mark,
                    gpu: self.gpu,
                    basin: self.basin.level().zip(self.basin.texture()),
                    singular: self.singular.shown(),
                    ghosts: self.ghosts.ghosts(),
                };
                world_view::show(
                    ui,
                    &mut self.settings.view,
                    &mut self.view_state,
                    &input,
                    &mut cmds,
                );
            });

        // "follow target" stores the centre relative to the target: convert
        // it when the box is toggled, so the view does not jump.
        if self.settings.view.follow_target != follow_before {
            let t = self.flying.world.target().position;
            let sign = if self.settings.view.follow_target {
                -1.0
            } else {
                1.0
            };
            let c = &mut self.settings.view.center;
            *c = [c[0] + sign * t.x, c[1] + sign * t.y];
        }

        // After the layout: apply what the widgets asked for.
        let had = !cmds.is_empty();
        for c in cmds {
            self.apply(c);
        }
        if had {
            ctx.request_repaint();
        }
        // After the edits: a map of the scenario as it now stands (an edit
        // cancels the job in flight in this very frame).
        let want = self.basin_key();
        self.basin.sync(want, &ctx);
        let want = self.singular_key();
        self.singular.sync(want, &ctx);
        self.sync_ghosts();
        if matches!(
            self.basin.status(),
            basin_overlay::BasinStatus::Computing { .. }
        ) {
            ctx.request_repaint_after(std::time::Duration::from_millis(100));
        }
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        match &self.persistence {
            Persistence::Eframe => {
                eframe::set_value(storage, SETTINGS_KEY, &self.current_settings())
            }
            Persistence::File(_) => {
                if let Err(e) = self.save_settings() {
                    eprintln!("warning: cannot save the settings: {e}");
                }
            }
            Persistence::Off => {}
        }
    }

    fn persist_egui_memory(&self) -> bool {
        self.persistence != Persistence::Off
    }
}
