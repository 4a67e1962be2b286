//! Recordings for the rerun viewer: `circumnav run … --rrd FILE` (or
//! `--connect`, `--spawn`) flies a scenario headless and logs everything the
//! app shows on the timelines `sim_time` and `step` (see
//! `docs/recording.md` for the entity paths and the layout).
//!
//! This is the only module that knows rerun; [`crate::field`] and
//! [`crate::sim`] stay free of it. The simulation is the same
//! [`World::step`] the CLI and the app run, so the logged numbers are the
//! CLI's numbers (the radial error equals the `--csv` column bit for bit).
//!
//! A file recording is written under a temporary name beside `FILE`
//! ([`AtomicFile`]) and moved into place only after the recording stream
//! has been dropped (which writes the file's footer), so a file at `FILE` is
//! never a broken recording: not on an error, not on Ctrl-C.
//!
//! - Here: the options ([`RecordOptions`], [`FieldOptions`]), the errors and
//!   the [`Recorder`] (opening the stream, flying, finishing the file).
//! - `logging`: what is logged, statically and at each step.
//! - [`archetypes`]: the one scene ([`crate::picture`]) and the quiver as
//!   rerun archetypes; [`entities`]: the entity paths and timelines;
//!   [`blueprint`]: the layout; [`sweep_series`]: a sweep as a recording;
//!   [`basin_series`]: a basin and its singular points as a recording.
//! - `viewer`: finding a viewer (the `RERUN` variable, `rerun` on the
//!   `PATH`, one listening at a URL).

pub mod archetypes;
pub mod basin_series;
pub mod blueprint;
pub mod entities;
mod logging;
pub mod sweep_series;
mod viewer;

use crate::choice::Choice as _;
pub use viewer::{on_path, rerun_env_off, viewer_listening};

use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;
use std::time::{Duration, Instant};

use rerun::{RecordingStream, RecordingStreamBuilder};

use crate::field::{GuidanceLaw, LawKind, Part};
use crate::output::AtomicFile;
use crate::sim::{Scenario, World};

use logging::{QuiverShown, fly_logged, log_formation_static, log_static};

/// The application id recordings are filed under in the viewer.
pub const APPLICATION_ID: &str = "circumnav";

/// Where a recording goes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Sink {
    /// An `.rrd` file (written under a temporary name, then moved into place).
    File(PathBuf),
    /// A running viewer at this gRPC proxy URL.
    Connect(String),
    /// A viewer started from the `rerun` executable on the `PATH`.
    Spawn,
}

impl Sink {
    /// Where the recording goes, for messages (`FILE`, the viewer's URL).
    pub fn describe(&self) -> String {
        match self {
            Self::File(p) => p.display().to_string(),
            Self::Connect(url) => format!("the viewer at {url}"),
            Self::Spawn => "the spawned viewer".to_owned(),
        }
    }
}

/// The quiver: which field, on which grid, how often.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FieldOptions {
    /// The built-in law whose field is drawn (need not be flown; any other
    /// law through [`Recorder::with_field_law`]); `None`: the scenario's
    /// first law.
    pub law: Option<LawKind>,
    /// The part of it.
    pub part: Part,
    /// Arrows per side of the square grid centred on the target.
    pub grid: usize,
    /// Simulated seconds between quivers; 0 logs none.
    pub every_s: f64,
}

impl Default for FieldOptions {
    fn default() -> Self {
        Self {
            law: None,
            part: Part::Total,
            grid: 32,
            every_s: 1.0,
        }
    }
}

/// The most arrows a side of the quiver's grid (a million arrows per
/// quiver).
pub const MAX_FIELD_GRID: usize = 1024;

impl FieldOptions {
    /// Checks the ranges, and the law and part against `scenario` (the
    /// law must fly its path and have the part).
    pub fn validate(&self, scenario: &Scenario) -> Result<(), RecordError> {
        let law = self.law_for(scenario);
        if !law.flies(scenario.path.kind()) {
            return Err(RecordError::FieldLaw {
                law,
                shape: scenario.path.kind().name(),
            });
        }
        if !self.part.applies_to(law) {
            return Err(RecordError::FieldPart {
                law: law.name().to_owned(),
                part: self.part,
            });
        }
        if self.grid == 0 || self.grid > MAX_FIELD_GRID {
            return Err(RecordError::FieldGrid(self.grid));
        }
        if !self.every_s.is_finite() || self.every_s < 0.0 {
            return Err(RecordError::FieldEvery(self.every_s));
        }
        Ok(())
    }

    /// The built-in law drawn for `scenario`: [`FieldOptions::law`], else
    /// the scenario's first law.
    pub fn law_for(&self, scenario: &Scenario) -> LawKind {
        self.law
            .or_else(|| scenario.laws.first().copied())
            .unwrap_or(LawKind::GvfNormalized)
    }

    /// Steps between quivers for step `dt_s` (`None`: no quiver).
    pub fn every_steps(&self, dt_s: f64) -> Option<u64> {
        (self.every_s > 0.0).then(|| ((self.every_s / dt_s).round() as u64).max(1))
    }
}

/// What to record and where.
#[derive(Clone, Debug, PartialEq)]
pub struct RecordOptions {
    /// Where the recording goes.
    pub sink: Sink,
    /// The quiver.
    pub field: FieldOptions,
}

/// Why a recording could not be made.
#[derive(Debug, thiserror::Error)]
pub enum RecordError {
    /// The output file cannot be written (found before flying).
    #[error("cannot write the recording {}", path.display())]
    Output {
        /// The destination asked for.
        path: PathBuf,
        /// The file system's error.
        source: std::io::Error,
    },
    /// The quiver's law does not fly the scenario's path.
    #[error("the quiver's law `{law}` does not fly the scenario's path (a {shape})")]
    FieldLaw {
        /// The law.
        law: LawKind,
        /// The path's shape name.
        shape: &'static str,
    },
    /// The quiver's law has no such part.
    #[error(
        "part `{}` does not exist for the quiver's law `{law}` (only the GVF laws have the \
         parts convergence, circulation and time-varying)",
        part.name()
    )]
    FieldPart {
        /// The law's name.
        law: String,
        /// The part asked for.
        part: Part,
    },
    /// The quiver's grid is empty or above [`MAX_FIELD_GRID`] a side.
    #[error("the quiver's grid of {0} arrows a side must be 1 to {MAX_FIELD_GRID}")]
    FieldGrid(usize),
    /// The seconds between quivers are negative or not finite.
    #[error("the seconds between quivers, {0}, must be a number ≥ 0 (0: no quiver)")]
    FieldEvery(f64),
    /// The quiver could not be computed.
    #[error("the quiver could not be computed: {0}")]
    Quiver(#[from] crate::picture::QuiverError),
    /// A viewer to spawn, without a `rerun` executable on the `PATH`.
    #[error(
        "spawning a viewer needs the rerun viewer, but no `rerun` executable is on the PATH \
         (install it with `pip install rerun-sdk==0.36.3` or `cargo binstall rerun-cli@0.36.3`, \
         or record to a file and open that later)"
    )]
    NoViewer,
    /// A viewer's address where no viewer is listening.
    #[error(
        "no rerun viewer is listening at {url} ({reason}); start one with `rerun` first, \
         or spawn one, or record to a file"
    )]
    NoViewerAt {
        /// The URL asked for.
        url: String,
        /// What the connection attempt said.
        reason: String,
    },
    /// The rerun SDK failed.
    #[error("the rerun SDK failed")]
    Rerun(#[from] rerun::RecordingStreamError),
    /// Moving the finished file into place failed.
    #[error("finishing the recording {}", path.display())]
    Finish {
        /// The destination.
        path: PathBuf,
        /// The file system's error.
        source: std::io::Error,
    },
}

impl RecordError {
    /// Whether the error is the user's input (exit code 2) rather than a
    /// failure while recording.
    pub fn is_input(&self) -> bool {
        matches!(
            self,
            Self::Output { .. }
                | Self::FieldLaw { .. }
                | Self::FieldPart { .. }
                | Self::FieldGrid(_)
                | Self::FieldEvery(_)
                | Self::NoViewer
                | Self::NoViewerAt { .. }
        )
    }
}

/// How a recorded run ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RecordingEnd {
    /// The scenario's duration was flown.
    Finished,
    /// Ctrl-C stopped it after `step` of `total` steps (time `t_s`).
    Interrupted {
        /// Steps flown and logged.
        step: u64,
        /// Steps the scenario has.
        total: u64,
        /// `t_k` of the last step flown.
        t_s: f64,
    },
}

/// What a recorded run produced.
#[derive(Clone, Debug, PartialEq)]
pub struct RecordSummary {
    /// How the run ended.
    pub outcome: RecordingEnd,
    /// Where it went.
    pub sink: Sink,
    /// The file's size in bytes (file recordings only).
    pub bytes: Option<u64>,
    /// Wall time from opening the recording to the file being in place.
    pub elapsed: Duration,
    /// Steps logged.
    pub steps: u64,
}

impl RecordSummary {
    /// Whether Ctrl-C stopped the run.
    pub fn interrupted(&self) -> bool {
        matches!(self.outcome, RecordingEnd::Interrupted { .. })
    }

    /// One line for stderr: where, how big, how long.
    pub fn message(&self) -> String {
        let place = match &self.sink {
            Sink::File(p) => format!("wrote {}", p.display()),
            Sink::Connect(url) => format!("streamed to {url}"),
            Sink::Spawn => "streamed to the spawned viewer".to_owned(),
        };
        let size = self
            .bytes
            .map(|b| format!(" ({}, {b} bytes)", human_bytes(b)))
            .unwrap_or_default();
        let what = match self.outcome {
            RecordingEnd::Finished => format!("{} steps", self.steps),
            RecordingEnd::Interrupted { step, total, .. } => {
                format!("{step} of {total} steps, interrupted")
            }
        };
        format!(
            "recording: {place}{size}: {what} in {:.2} s",
            self.elapsed.as_secs_f64()
        )
    }
}

/// `1.23 MiB`-style sizes.
pub fn human_bytes(b: u64) -> String {
    const UNITS: [&str; 4] = ["B", "KiB", "MiB", "GiB"];
    let mut v = b as f64;
    let mut i = 0;
    while v >= 1024.0 && i + 1 < UNITS.len() {
        v /= 1024.0;
        i += 1;
    }
    if i == 0 {
        format!("{b} B")
    } else {
        format!("{v:.2} {}", UNITS[i])
    }
}

/// An open recording, ready to fly a world.
pub struct Recorder {
    rec: RecordingStream,
    file: Option<AtomicFile>,
    options: RecordOptions,
    field_law: Option<Box<dyn GuidanceLaw>>,
    interrupt: Arc<AtomicBool>,
    started: Instant,
    notes: Vec<String>,
}

impl Recorder {
    /// Opens the recording for `scenario` (as it will be flown; what does
    /// not change, the scenario, the scene's still parts and the layout, is
    /// logged when [`Recorder::fly`] knows the world's flights). Everything
    /// the user can get wrong fails here, before flying: a bad path, bad
    /// field options, `--spawn` without a viewer.
    ///
    /// `interrupt` stops the flight when set (the binary sets it on Ctrl-C;
    /// the library installs no signal handler).
    pub fn open(
        options: RecordOptions,
        scenario: &Scenario,
        interrupt: Arc<AtomicBool>,
    ) -> Result<Self, RecordError> {
        options.field.validate(scenario)?;
        let started = Instant::now();
        let mut notes = Vec::new();
        if rerun_env_off() {
            notes.push(
                "RERUN=off is set in the environment; recording anyway, as asked on the \
                 command line"
                    .to_owned(),
            );
        }
        // `enabled(true)`: the command line asked for a recording, so the
        // RERUN variable must not silently turn it into an empty one.
        let builder = RecordingStreamBuilder::new(APPLICATION_ID)
            .enabled(true)
            .recording_name(scenario.name.as_str());
        let (rec, file) = match &options.sink {
            Sink::File(path) => {
                let file = AtomicFile::create(path).map_err(|source| RecordError::Output {
                    path: path.clone(),
                    source,
                })?;
                (builder.save(file.temp_path())?, Some(file))
            }
            Sink::Connect(url) => {
                // The SDK would wait for a viewer forever when the run
                // ends; say so now instead.
                viewer_listening(url).map_err(|reason| RecordError::NoViewerAt {
                    url: url.clone(),
                    reason,
                })?;
                (builder.connect_grpc_opts(url.as_str())?, None)
            }
            Sink::Spawn => {
                if !on_path("rerun") {
                    return Err(RecordError::NoViewer);
                }
                (builder.spawn()?, None)
            }
        };
        // Only the simulation's clocks: no wall-clock column in the data.
        rec.set_log_time_enabled(false);
        rec.set_log_tick_enabled(false);
        Ok(Self {
            rec,
            file,
            options,
            field_law: None,
            interrupt,
            started,
            notes,
        })
    }

    /// The quiver shows `law`'s field instead of the built-in
    /// [`FieldOptions::law`]: a researcher's own law is recorded as a
    /// built-in one is. Fails where `law` has no such part
    /// ([`GuidanceLaw::has_part`]).
    pub fn with_field_law(mut self, law: Box<dyn GuidanceLaw>) -> Result<Self, RecordError> {
        let part = self.options.field.part;
        if !law.has_part(part) {
            return Err(RecordError::FieldPart {
                law: law.name().to_owned(),
                part,
            });
        }
        self.field_law = Some(law);
        Ok(self)
    }

    /// What the user should be told before the run (e.g. `RERUN=off`).
    pub fn notes(&self) -> &[String] {
        &self.notes
    }

    /// The flag that stops the run (the one given to [`Recorder::open`]).
    pub fn interrupt(&self) -> Arc<AtomicBool> {
        Arc::clone(&self.interrupt)
    }

    /// Flies `world` (fresh from [`World::new`]) to the end of its scenario,
    /// or until interrupted, logging every step; then finishes the
    /// recording (and moves the file into place). Says on stderr
    /// `recording: flying N steps to …` when the flight starts.
    pub fn fly(self, world: &mut World) -> Result<RecordSummary, RecordError> {
        // Bindings drop in reverse order: on an error `rec` goes first
        // (closing the temporary file), then `file`, whose drop removes it.
        let Self {
            file,
            rec,
            options,
            field_law,
            interrupt,
            started,
            notes: _,
        } = self;
        eprintln!(
            "recording: flying {} steps to {}",
            world.total_steps() - world.step_index().min(world.total_steps()),
            options.sink.describe()
        );
        let field = QuiverShown {
            options: options.field,
            law: field_law
                .as_deref()
                .unwrap_or_else(|| options.field.law_for(world.scenario()).law()),
        };
        let flights = log_static(&rec, world)?;
        let formation = log_formation_static(&rec, world)?;
        let outcome = fly_logged(&rec, world, flights, &formation, &field, &interrupt)?;
        // Dropping the stream flushes it and writes the footer; only then is
        // the file complete and may be moved into place.
        drop(rec);
        let mut bytes = None;
        if let Some(file) = file {
            let dest = file.dest().to_owned();
            file.commit().map_err(|source| RecordError::Finish {
                path: dest.clone(),
                source,
            })?;
            bytes = std::fs::metadata(&dest).ok().map(|m| m.len());
        }
        Ok(RecordSummary {
            outcome,
            sink: options.sink,
            bytes,
            elapsed: started.elapsed(),
            steps: world.step_index(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn field_options_are_checked() {
        let seed = crate::presets::load_scenario("seed-pulse")
            .expect("preset")
            .scenario;
        let trefoil = crate::presets::load_scenario("trefoil")
            .expect("preset")
            .scenario;
        assert!(FieldOptions::default().validate(&seed).is_ok());
        assert!(
            FieldOptions::default().validate(&trefoil).is_ok(),
            "the first law flies"
        );
        assert_eq!(
            FieldOptions::default().law_for(&trefoil),
            LawKind::GvfParametric
        );
        let normalized = FieldOptions {
            law: Some(LawKind::GvfNormalized),
            ..FieldOptions::default()
        };
        assert!(matches!(
            normalized.validate(&trefoil),
            Err(RecordError::FieldLaw { .. })
        ));
        let bad_part = FieldOptions {
            law: Some(LawKind::Lyapunov),
            part: Part::Circulation,
            ..FieldOptions::default()
        };
        assert!(matches!(
            bad_part.validate(&seed),
            Err(RecordError::FieldPart { .. })
        ));
        for grid in [0, MAX_FIELD_GRID + 1] {
            let o = FieldOptions {
                grid,
                ..FieldOptions::default()
            };
            assert!(o.validate(&seed).is_err(), "grid {grid}");
        }
        for every_s in [-1.0, f64::NAN, f64::INFINITY] {
            let o = FieldOptions {
                every_s,
                ..FieldOptions::default()
            };
            assert!(o.validate(&seed).is_err(), "every {every_s}");
        }
    }

    #[test]
    fn quiver_cadence_in_steps() {
        let every = |s: f64, dt: f64| {
            FieldOptions {
                every_s: s,
                ..FieldOptions::default()
            }
            .every_steps(dt)
        };
        assert_eq!(every(1.0, 0.1), Some(10));
        assert_eq!(every(0.01, 0.1), Some(1), "at least every step");
        assert_eq!(every(0.0, 0.1), None, "0: no quiver");
    }

    #[test]
    fn input_errors_map_to_exit_2() {
        assert!(RecordError::NoViewer.is_input());
        assert!(RecordError::FieldGrid(0).is_input());
        let finish = RecordError::Finish {
            path: PathBuf::from("x"),
            source: std::io::Error::other("disk full"),
        };
        assert!(!finish.is_input());
    }

    #[test]
    fn sizes_read_well() {
        assert_eq!(human_bytes(512), "512 B");
        assert_eq!(human_bytes(2 * 1024 * 1024 + 512 * 1024), "2.50 MiB");
    }

    #[test]
    fn closed_port_is_no_viewer() {
        // Port 1 on loopback: nothing listens there.
        let err = viewer_listening("rerun+http://127.0.0.1:1/proxy");
        assert!(err.is_err(), "{err:?}");
        assert!(viewer_listening("rerun+http://no such host:9876/proxy").is_err());
    }

    #[test]
    fn summary_says_where_how_big_how_long() {
        let s = RecordSummary {
            outcome: RecordingEnd::Interrupted {
                step: 12,
                total: 3000,
                t_s: 1.2,
            },
            sink: Sink::File(PathBuf::from("a.rrd")),
            bytes: Some(2048),
            elapsed: Duration::from_millis(250),
            steps: 12,
        };
        assert!(s.interrupted());
        let m = s.message();
        assert!(m.contains("a.rrd") && m.contains("2048 bytes"), "{m}");
        assert!(
            m.contains("12 of 3000 steps, interrupted") && m.contains("0.25 s"),
            "{m}"
        );
    }
}
