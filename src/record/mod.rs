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

pub mod blueprint;
pub mod paths;
pub mod scene;
pub mod sweep;

use crate::choice::Choice as _;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use glam::DVec2;
use rerun::{RecordingStream, RecordingStreamBuilder};

use crate::decl::Metrics as _;
use crate::field::batch::BatchSpec;
use crate::field::{GuidanceLaw, LawKind, Part, wrap_angle};
use crate::output::AtomicFile;
use crate::progress;
use crate::render::palette;
use crate::render::quiver::{ArrowMode, Quiver, QuiverGrid, QuiverStyle};
use crate::render::scene::{Role, Scene, Trails};
use crate::report::{Provenance, RunReport};
use crate::sim::{LawMetrics, Scenario, World, feasibility_warnings};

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
    /// law through [`Recorder::with_field_law`]).
    pub law: LawKind,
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
            law: LawKind::GvfNormalized,
            part: Part::Total,
            grid: 32,
            every_s: 1.0,
        }
    }
}

/// Largest `--field-grid` accepted (a million arrows per quiver).
pub const MAX_FIELD_GRID: usize = 1024;

impl FieldOptions {
    /// Checks the options against each other and their ranges.
    pub fn validate(&self) -> Result<(), RecordError> {
        if !self.part.applies_to(self.law) {
            return Err(RecordError::Field(format!(
                "--field-part {} does not exist for --field-law {} (only the GVF laws have \
                 the parts convergence, circulation and time-varying)",
                self.part.name(),
                self.law.name()
            )));
        }
        if self.grid == 0 || self.grid > MAX_FIELD_GRID {
            return Err(RecordError::Field(format!(
                "--field-grid {} must be between 1 and {MAX_FIELD_GRID}",
                self.grid
            )));
        }
        if !self.every_s.is_finite() || self.every_s < 0.0 {
            return Err(RecordError::Field(format!(
                "--field-every {} must be a number of seconds ≥ 0 (0: no quiver)",
                self.every_s
            )));
        }
        Ok(())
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
    /// A `--field-*` option is out of range or does not fit the law.
    #[error("{0}")]
    Field(String),
    /// `--spawn` without a `rerun` executable on the `PATH`.
    #[error(
        "--spawn needs the rerun viewer, but no `rerun` executable is on the PATH \
         (install it with `pip install rerun-sdk==0.36.3` or `cargo binstall rerun-cli@0.36.3`, \
         or record to a file with --rrd FILE and open that later)"
    )]
    NoViewer,
    /// `--connect` to an address where no viewer is listening.
    #[error(
        "--connect {url}: no rerun viewer is listening there ({reason}); start one with \
         `rerun` first, or use --spawn, or record to a file with --rrd FILE"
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
            Self::Output { .. } | Self::Field(_) | Self::NoViewer | Self::NoViewerAt { .. }
        )
    }
}

/// How a recorded run ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Outcome {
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
    pub outcome: Outcome,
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
        matches!(self.outcome, Outcome::Interrupted { .. })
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
            Outcome::Finished => format!("{} steps", self.steps),
            Outcome::Interrupted { step, total, .. } => {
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

/// Whether the environment's `RERUN` variable turns logging off (the SDK's
/// own reading of it: `0`, `false`, `off`, any case).
pub fn rerun_env_off() -> bool {
    std::env::var("RERUN").is_ok_and(|v| matches!(v.to_lowercase().as_str(), "0" | "false" | "off"))
}

/// Whether an executable called `name` is on the `PATH`.
pub fn on_path(name: &str) -> bool {
    let Some(path) = std::env::var_os("PATH") else {
        return false;
    };
    std::env::split_paths(&path).any(|dir| is_executable(&dir.join(name)))
}

fn is_executable(p: &Path) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt as _;
        p.metadata()
            .is_ok_and(|m| m.is_file() && m.permissions().mode() & 0o111 != 0)
    }
    #[cfg(not(unix))]
    {
        p.is_file()
    }
}

/// Whether something accepts TCP connections at the URL's host and port
/// (`rerun+http://127.0.0.1:9876/proxy`); the error says why not.
pub fn viewer_listening(url: &str) -> Result<(), String> {
    use std::net::{TcpStream, ToSocketAddrs as _};
    let rest = url.split_once("://").map_or(url, |(_, r)| r);
    let authority = rest.split('/').next().unwrap_or(rest);
    let addrs: Vec<_> = authority
        .to_socket_addrs()
        .map_err(|e| format!("cannot resolve {authority}: {e}"))?
        .collect();
    let mut last = format!("{authority} resolves to no address");
    for addr in addrs {
        match TcpStream::connect_timeout(&addr, Duration::from_secs(2)) {
            Ok(_) => return Ok(()),
            Err(e) => last = format!("{addr}: {e}"),
        }
    }
    Err(last)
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
        options.field.validate()?;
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
            return Err(RecordError::Field(format!(
                "the law {} has no part {} to show in the quiver",
                law.name(),
                part.name()
            )));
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
        let field = Field {
            options: options.field,
            law: field_law
                .as_deref()
                .unwrap_or_else(|| options.field.law.law()),
        };
        let flights = log_static(&rec, world)?;
        let outcome = fly_logged(&rec, world, flights, &field, &interrupt)?;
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

fn f2(p: DVec2) -> [f32; 2] {
    [p.x as f32, p.y as f32]
}

/// One flight's entities and the state its events need between steps.
struct FlightLog {
    name: String,
    vehicle: String,
    heading: String,
    radial_error: String,
    turn_rate: String,
    heading_error: String,
    first_entry: bool,
    converged: bool,
    inside: Vec<bool>,
}

/// The static part: the scenario's text, the frame, the layout, the world's
/// scene (its still parts, the styles of what moves) and each flight's
/// series styles, in the flight's colour.
fn log_static(rec: &RecordingStream, world: &World) -> Result<Vec<FlightLog>, RecordError> {
    let scenario = world.scenario();
    let text = format!(
        "{}\n{}",
        Provenance::of(scenario).comment_line(&scenario.name),
        scenario.to_toml_string()
    );
    rec.log_static(paths::SCENARIO, &rerun::TextDocument::new(text))?;
    // The world frame is x east, y north, z up. A 2-D view draws y down
    // (image convention) whatever the view coordinates say, so `world` also
    // carries a y flip: north is up on screen and every logged number stays
    // in world coordinates.
    rec.log_static(paths::WORLD, &rerun::ViewCoordinates::RFU())?;
    rec.log_static(
        paths::WORLD,
        &rerun::Transform3D::from_scale([1.0, -1.0, 1.0]),
    )?;
    let picture = Scene::world(world, Trails::None, true);
    scene::log_static(rec, &picture, world.target().position)?;
    scene::log_marker_style(rec, paths::TARGET, &picture, Role::Target, "target")?;
    let mut flights = Vec::new();
    for f in world.flights() {
        let key = paths::flight(f.name(), f.id);
        let label = crate::render::scene::flight_label(f.name(), f.id);
        let color = scene::color(palette::flight_color(f.id));
        let vehicle = paths::vehicle(&key);
        scene::log_marker_style(rec, &vehicle, &picture, Role::Vehicle(f.id), &label)?;
        let heading = paths::heading(&key);
        rec.log_static(
            heading.as_str(),
            &rerun::Arrows2D::update_fields().with_colors([color]),
        )?;
        for d in LawMetrics::METRICS {
            rec.log_static(
                paths::metric(&key, d.key),
                &rerun::SeriesLines::new()
                    .with_colors([color])
                    .with_names([format!("{} ({label})", d.label)]),
            )?;
        }
        let log = FlightLog {
            name: label,
            vehicle,
            heading,
            radial_error: paths::radial_error(&key),
            turn_rate: paths::turn_rate(&key),
            heading_error: paths::heading_error(&key),
            first_entry: false,
            converged: false,
            inside: vec![false; scenario.obstacles.len()],
        };
        for path in [&log.radial_error, &log.turn_rate, &log.heading_error] {
            rec.log_static(
                path.as_str(),
                &rerun::SeriesLines::new()
                    .with_colors([color])
                    .with_names([log.name.as_str()]),
            )?;
        }
        flights.push((key, log));
    }
    let keys: Vec<String> = flights.iter().map(|(k, _)| k.clone()).collect();
    blueprint::send(rec, &keys, scenario.dt_s)?;
    Ok(flights.into_iter().map(|(_, l)| l).collect())
}

/// The quiver's law and options.
struct Field<'a> {
    options: FieldOptions,
    law: &'a dyn GuidanceLaw,
}

fn set_time(rec: &RecordingStream, k: u64, dt_s: f64) {
    rec.set_time_sequence(paths::STEP, k as i64);
    rec.set_duration_secs(paths::SIM_TIME, k as f64 * dt_s);
}

fn event(rec: &RecordingStream, level: &str, text: String) -> Result<(), RecordError> {
    rec.log(
        paths::EVENTS,
        &rerun::TextLog::new(text).with_level(level.to_owned()),
    )?;
    Ok(())
}

/// The quiver at the world's current instant: a square of side 6 r
/// centred on the target, unit arrows coloured by magnitude (log), as the
/// app draws them.
fn log_field(rec: &RecordingStream, world: &World, field: &Field<'_>) -> Result<(), RecordError> {
    let target = world.target();
    let n = field.options.grid as u32;
    let half = 3.0 * world.scenario().path_scale();
    let c = target.position;
    let grid = QuiverGrid {
        x: [c.x - half, c.x + half],
        y: [c.y - half, c.y + half],
        nx: n,
        ny: n,
    };
    let spec = BatchSpec {
        config: world.field_config(),
        target,
        law: field.law,
        part: field.options.part,
    };
    // Directions only: the laws' magnitudes differ by orders (gvf-sum grows
    // with the cube of the distance); the colour carries the magnitude.
    let style = QuiverStyle {
        arrows: ArrowMode::Unit,
        ..QuiverStyle::default()
    };
    let quiver =
        Quiver::compute(&spec, &grid, &style).map_err(|e| RecordError::Field(e.to_string()))?;
    rec.log(paths::FIELD, &scene::arrows(&quiver))?;
    Ok(())
}

/// Every declared metric of every law over the samples so far, as series.
fn log_metrics(rec: &RecordingStream, world: &World) -> Result<(), RecordError> {
    for f in world.flights() {
        let m = f.metrics();
        let key = paths::flight(f.name(), f.id);
        for d in LawMetrics::METRICS {
            if let Some(v) = (d.get)(&m) {
                rec.log(paths::metric(&key, d.key), &rerun::Scalars::single(v))?;
            }
        }
    }
    Ok(())
}

/// The run itself: one logged row per entity per step.
fn fly_logged(
    rec: &RecordingStream,
    world: &mut World,
    flights: Vec<FlightLog>,
    field: &Field<'_>,
    interrupt: &AtomicBool,
) -> Result<Outcome, RecordError> {
    let scenario = world.scenario().clone();
    let dt = scenario.dt_s;
    let total = world.total_steps();
    let obstacles = scenario.obstacles.clone();
    let arrow_len = 0.5 * scenario.path_scale();
    let mut laws = flights;
    let every = field.options.every_steps(dt);
    let metrics_every = ((paths::METRICS_EVERY_S / dt).round() as u64).max(1);

    set_time(rec, world.step_index(), dt);
    for w in feasibility_warnings(&scenario) {
        event(
            rec,
            rerun::TextLogLevel::WARN,
            format!("warning: {}", w.message),
        )?;
    }
    if every.is_some() {
        log_field(rec, world, field)?;
    }

    let mut progress = progress::Progress::new(total);
    let mut outcome = Outcome::Finished;
    while !world.is_finished() {
        if interrupt.load(Ordering::SeqCst) {
            let k = world.step_index();
            outcome = Outcome::Interrupted {
                step: k,
                total,
                t_s: world.time(),
            };
            event(
                rec,
                rerun::TextLogLevel::WARN,
                format!(
                    "interrupted (Ctrl-C) at t = {:.1} s, after step {k} of {total}; \
                     the recording holds every step flown",
                    world.time()
                ),
            )?;
            break;
        }
        world.step();
        let k = world.step_index();
        set_time(rec, k, dt);
        let target = world.target().position;
        rec.log(paths::TARGET, &rerun::Points2D::new([f2(target)]))?;
        rec.log(
            paths::PATH,
            &rerun::Transform3D::from_translation([target.x as f32, target.y as f32, 0.0]),
        )?;
        for (flight, law) in world.flights().iter().zip(&mut laws) {
            let Some(s) = flight.last else { continue };
            rec.log(
                law.vehicle.as_str(),
                &rerun::Points2D::new([f2(s.position)]),
            )?;
            let dir = DVec2::new(s.heading.cos(), s.heading.sin()) * arrow_len;
            rec.log(
                law.heading.as_str(),
                &rerun::Arrows2D::from_vectors([f2(dir)]).with_origins([f2(s.position)]),
            )?;
            rec.log(
                law.radial_error.as_str(),
                &rerun::Scalars::single(s.radial_error),
            )?;
            rec.log(law.turn_rate.as_str(), &rerun::Scalars::single(s.turn_rate))?;
            let heading_error = s
                .commanded_heading
                .map_or(0.0, |c| wrap_angle(c - s.heading));
            rec.log(
                law.heading_error.as_str(),
                &rerun::Scalars::single(heading_error),
            )?;

            let m = flight.metrics();
            if !law.first_entry
                && let Some(t) = m.first_entry_time_s
            {
                law.first_entry = true;
                event(
                    rec,
                    rerun::TextLogLevel::INFO,
                    format!(
                        "{}: first entered the band |e| ≤ ε at t = {t:.1} s",
                        law.name
                    ),
                )?;
            }
            if !law.converged
                && let Some(t) = m.convergence_time_s
            {
                law.converged = true;
                // Stamped where it happened (the start of the settled
                // window), not where it was detected one orbit later.
                let j = (t / dt).round() as u64;
                set_time(rec, j, dt);
                event(
                    rec,
                    rerun::TextLogLevel::INFO,
                    format!(
                        "{}: converged (settled in the band for one orbit) at t = {t:.1} s; \
                         detected at t = {:.1} s",
                        law.name, s.t
                    ),
                )?;
                set_time(rec, k, dt);
            }
            for (i, o) in obstacles.iter().enumerate() {
                let inside = (s.position - o.center).length() < o.radius;
                if inside != law.inside[i] {
                    law.inside[i] = inside;
                    let verb = if inside { "entered" } else { "left" };
                    event(
                        rec,
                        rerun::TextLogLevel::WARN,
                        format!(
                            "{}: {verb} obstacle {i}'s radius R = {} at t = {:.1} s",
                            law.name, o.radius, s.t
                        ),
                    )?;
                }
            }
        }
        if every.is_some_and(|e| k.is_multiple_of(e)) {
            log_field(rec, world, field)?;
        }
        if k.is_multiple_of(metrics_every) || world.is_finished() {
            log_metrics(rec, world)?;
        }
        progress.update(k, world.time());
    }
    progress.finish();

    let table = RunReport::new(world).to_table();
    let heading = match outcome {
        Outcome::Finished => "final metrics".to_owned(),
        Outcome::Interrupted { step, total, .. } => {
            format!("metrics over the {step} of {total} steps flown before the interruption")
        }
    };
    event(
        rec,
        rerun::TextLogLevel::INFO,
        format!("{heading}:\n{table}"),
    )?;
    Ok(outcome)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn field_options_are_checked() {
        assert!(FieldOptions::default().validate().is_ok());
        let bad_part = FieldOptions {
            law: LawKind::Lyapunov,
            part: Part::Circulation,
            ..FieldOptions::default()
        };
        assert!(matches!(bad_part.validate(), Err(RecordError::Field(_))));
        for grid in [0, MAX_FIELD_GRID + 1] {
            let o = FieldOptions {
                grid,
                ..FieldOptions::default()
            };
            assert!(o.validate().is_err(), "grid {grid}");
        }
        for every_s in [-1.0, f64::NAN, f64::INFINITY] {
            let o = FieldOptions {
                every_s,
                ..FieldOptions::default()
            };
            assert!(o.validate().is_err(), "every {every_s}");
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
        assert!(RecordError::Field(String::new()).is_input());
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
            outcome: Outcome::Interrupted {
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
