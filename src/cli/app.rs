//! `circumnav [SCENARIO]`: the app's flags, handed to [`crate::ui::run_app`]
//! as plain options (the feature `app`).

use std::path::PathBuf;

use super::Failure;

/// The app's command-line options (no subcommand).
#[derive(Clone, Debug, Default, clap::Args)]
pub(super) struct AppFlags {
    /// A scenario file (TOML) or a preset name; default: the last one used,
    /// else `seed-pulse`.
    scenario: Option<String>,
    /// Fly to t = S simulated seconds (or the end of the scenario, if that
    /// comes first), stop there, take the screenshot, close the app.
    #[arg(long, value_name = "S")]
    exit_after: Option<f64>,
    /// With --exit-after: save a PNG of the window just before closing.
    #[arg(long, value_name = "FILE")]
    screenshot: Option<PathBuf>,
    /// Simulation speed at start, × real time (0.1 to 100).
    #[arg(long, value_name = "X")]
    speed: Option<f64>,
    /// Neither read nor write the saved settings.
    #[arg(long)]
    no_persist: bool,
    /// Measure this many frames (after a warm-up, vsync off), print the
    /// median and p95 frame time, then exit.
    #[arg(long, value_name = "N")]
    bench_frames: Option<u32>,
    /// With --bench-frames: afterwards fly at ×100 for this many seconds and
    /// print the resident-memory drift.
    #[arg(long, value_name = "S")]
    bench_rss: Option<f64>,
    /// Switch the basin overlay on at start, mapping LAW (default: the
    /// first law flown). With --screenshot the picture waits for its
    /// finest level.
    #[arg(long, value_name = "LAW", num_args = 0..=1, default_missing_value = "")]
    basin: Option<String>,
    /// With --basin: headings per cell (1 to 32).
    #[arg(long, value_name = "K")]
    basin_headings: Option<u32>,
    /// With --basin: the finest level's cells a side (16, 32, 64 or 128).
    #[arg(long, value_name = "N")]
    basin_grid: Option<u32>,
    /// Mark the singular points of the quiver's field at start.
    #[arg(long)]
    singular: bool,
    /// Fly N ghost flights (1 to 10000) over the view at start.
    #[arg(long, value_name = "N")]
    ghosts: Option<u32>,
}

impl AppFlags {
    /// Opens the app window until it is closed (or says the build has no
    /// app). A bad scenario or option is exit code 2; a window that cannot
    /// open, 1.
    pub(super) fn run(self) -> Result<(), Failure> {
        #[cfg(feature = "app")]
        {
            use crate::ui::{AppArgs, AppError, run_app};
            let args = AppArgs {
                scenario: self.scenario,
                exit_after: self.exit_after,
                screenshot: self.screenshot,
                speed: self.speed,
                no_persist: self.no_persist,
                bench_frames: self.bench_frames,
                bench_rss: self.bench_rss,
                overlays: crate::ui::Overlays {
                    basin: self.basin,
                    basin_headings: self.basin_headings,
                    basin_grid: self.basin_grid,
                    singular: self.singular,
                    ghosts: self.ghosts,
                },
            };
            run_app(args).map_err(|e| {
                let flag = match &e {
                    AppError::Window(_) => return Failure::from(e),
                    AppError::Scenario(_) => return Failure::input(e),
                    AppError::ExitAfter(s) => format!("--exit-after {s}"),
                    AppError::ScreenshotWithoutExit => {
                        "--screenshot needs --exit-after S".to_owned()
                    }
                    AppError::Speed(x) => format!("--speed {x}"),
                    AppError::Overlay(_) => return Failure::input(e),
                };
                Failure::input(anyhow::Error::new(e).context(flag))
            })
        }
        #[cfg(not(feature = "app"))]
        {
            Err(super::without(
                "app",
                "with no subcommand circumnav opens the interactive app (the headless commands \
                 are `run`, `sweep`, `merge` and `presets`)",
            ))
        }
    }
}
