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
