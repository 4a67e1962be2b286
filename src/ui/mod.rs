//! The interactive app (eframe 0.37, wgpu backend): the live field, the
//! live flight, sliders, drag-and-drop obstacles and the paper's Fig. 10.
//!
//! - [`app`]: the [`App`] (state, the frame loop, persistence).
//! - [`commands`]: what widgets ask for ([`Command`]), the table of
//!   scenario values by their declared paths ([`Param`]), and
//!   [`App::apply`], which carries a command out.
//! - [`screenshot`]: `--exit-after S [--screenshot FILE]`; [`bench`]: the
//!   frame benchmark (`--bench-frames`).
//! - [`state`]: saved settings apart from runtime state (world, bounded
//!   trails and plot history).
//! - [`controls`], [`world_view`], [`plots`]: the three panels.
//! - [`basin_overlay`]: the basin map under the quiver, computed off the
//!   UI thread coarse to fine; [`singular_overlay`]: the singular points of
//!   the quiver's field; [`ghost_overlay`]: ghost flights as fading trails.
//! - [`schedule_blend`]: the gain schedules' knots and the blend's weight
//!   `w`, in the guidance section.
//!
//! Data flows one way: panels read the state and push commands; the app
//! applies them after the layout, rebuilding the [`crate::sim::World`] from
//! the edited, validated scenario.

pub mod app;
pub mod basin_overlay;
pub mod bench;
pub mod commands;
pub mod controls;
pub mod ghost_overlay;
pub mod plots;
pub mod schedule_blend;
pub mod screenshot;
pub mod singular_overlay;
pub mod state;
pub mod world_view;

use std::path::PathBuf;

use state::SIM_SPEED_RANGE;

pub use app::{App, AppOptions, Persistence};
pub use commands::{Command, Param};

/// How to launch the app window (`circumnav` with no subcommand; the
/// command line's `src/cli/app.rs` fills it). [`run_app`] checks it.
#[derive(Clone, Debug, Default)]
pub struct AppArgs {
    /// A scenario file (TOML) or a preset name; `None`: the last one used,
    /// else `seed-pulse`.
    pub scenario: Option<String>,
    /// Fly to t = S simulated seconds (or the end of the scenario, if that
    /// comes first), stop there, take the screenshot, close the app.
    pub exit_after: Option<f64>,
    /// With `exit_after`: save a PNG of the window just before closing.
    pub screenshot: Option<PathBuf>,
    /// Simulation speed at start, × real time (within
    /// [`state::SIM_SPEED_RANGE`]).
    pub speed: Option<f64>,
    /// Neither read nor write the saved settings.
    pub no_persist: bool,
    /// Measure this many frames (after a warm-up, vsync off), print the
    /// median and p95 frame time, then exit.
    pub bench_frames: Option<u32>,
    /// With `bench_frames`: afterwards fly at ×100 for this many seconds
    /// and print the resident-memory drift.
    pub bench_rss: Option<f64>,
    /// Overlays switched on at start.
    pub overlays: Overlays,
}

/// The world view's overlays switched on from the command line (for
/// scripted screenshots: with `--screenshot` the picture waits for them).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Overlays {
    /// The basin overlay, mapping this law (empty: the first flown).
    pub basin: Option<String>,
    /// Its headings per cell.
    pub basin_headings: Option<u32>,
    /// Its finest level.
    pub basin_grid: Option<u32>,
    /// The singular points of the quiver's field.
    pub singular: bool,
    /// Ghost flights, this many.
    pub ghosts: Option<u32>,
}

/// Why the app could not run.
#[derive(Debug, thiserror::Error)]
pub enum AppError {
    /// The scenario given on the command line could not be loaded.
    #[error(transparent)]
    Scenario(#[from] crate::sim::ScenarioError),
    /// The window or the GPU could not be set up.
    #[error("the window could not be opened: {0}")]
    Window(String),
    /// The time to stop at is negative or not finite.
    #[error("the time to stop at, {0}, must be a number of simulated seconds ≥ 0")]
    ExitAfter(f64),
    /// A screenshot asked for without a time to stop at.
    #[error(
        "a screenshot needs a time to stop at: the picture is taken when the flight stops there"
    )]
    ScreenshotWithoutExit,
    /// An overlay's option is out of range (the message names it).
    #[error("{0}")]
    Overlay(String),
    /// The simulation speed is outside [`state::SIM_SPEED_RANGE`].
    #[error(
        "the simulation speed, {0}, must be between {lo} and {hi}",
        lo = SIM_SPEED_RANGE.start(),
        hi = SIM_SPEED_RANGE.end()
    )]
    Speed(f64),
}

/// Checks `args`, opens the app window and runs until it is closed. A
/// scenario that does not load, or an option out of range, fails before
/// any window opens.
pub fn run_app(args: AppArgs) -> Result<(), AppError> {
    if let Some(s) = &args.scenario {
        crate::presets::load_scenario(s)?;
    }
    if let Some(s) = args.exit_after
        && !(s.is_finite() && s >= 0.0)
    {
        return Err(AppError::ExitAfter(s));
    }
    if args.screenshot.is_some() && args.exit_after.is_none() {
        return Err(AppError::ScreenshotWithoutExit);
    }
    if let Some(x) = args.speed
        && !(x.is_finite() && SIM_SPEED_RANGE.contains(&x))
    {
        return Err(AppError::Speed(x));
    }
    if let Some(k) = args.overlays.basin_headings
        && !basin_overlay::HEADINGS_RANGE.contains(&k)
    {
        return Err(AppError::Overlay(format!(
            "basin map headings {k}: must be 1 to {}",
            basin_overlay::HEADINGS_RANGE.end()
        )));
    }
    if let Some(n) = args.overlays.ghosts
        && !(1..=crate::sim::ghosts::MAX_GHOSTS as u32).contains(&n)
    {
        return Err(AppError::Overlay(format!(
            "ghost flights {n}: must be 1 to {}",
            crate::sim::ghosts::MAX_GHOSTS
        )));
    }
    if let Some(n) = args.overlays.basin_grid
        && !basin_overlay::FINEST_CHOICES.contains(&n)
    {
        return Err(AppError::Overlay(format!(
            "basin map finest grid {n}: must be one of {:?}",
            basin_overlay::FINEST_CHOICES
        )));
    }
    let bench = args.bench_frames.map(|frames| bench::BenchConfig {
        warmup_frames: 120,
        frames,
        rss_seconds: args.bench_rss.unwrap_or(0.0),
    });
    let mut native = eframe::NativeOptions {
        viewport: eframe::egui::ViewportBuilder::default()
            .with_title("circumnav")
            .with_app_id("circumnav")
            .with_inner_size([1280.0, 800.0]),
        renderer: eframe::Renderer::Wgpu,
        persist_window: !args.no_persist && bench.is_none() && args.exit_after.is_none(),
        ..Default::default()
    };
    if bench.is_some() {
        native.wgpu_options.surface.present_mode = eframe::wgpu::PresentMode::AutoNoVsync;
    }
    let persistence = if args.no_persist {
        // eframe always opens a store; point it somewhere harmless.
        native.persistence_path = Some(
            std::env::temp_dir().join(format!("circumnav-no-persist-{}.ron", std::process::id())),
        );
        Persistence::Off
    } else {
        Persistence::Eframe
    };
    let options = AppOptions {
        scenario: args.scenario.clone(),
        persistence,
        exit_after_s: args.exit_after,
        screenshot: args.screenshot.clone(),
        bench,
        sim_speed: args.speed,
        overlays: args.overlays.clone(),
    };
    eframe::run_native(
        "circumnav",
        native,
        Box::new(move |cc| Ok(Box::new(App::new(cc, options)))),
    )
    .map_err(|e| AppError::Window(e.to_string()))
}
