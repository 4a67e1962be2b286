//! `circumnav run`: fly a scenario headless, on threads or into a
//! recording, and report each law's metrics (table or JSON, CSV series).

use std::path::PathBuf;

#[cfg(feature = "record")]
use crate::choice::Choice as _;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;

use anyhow::Context as _;

use crate::field::{LawKind, Part};
use crate::output::AtomicFile;
use crate::presets;
use crate::progress::Progress;
use crate::report::{RunReport, write_csv};
use crate::sim::{RunEnd, Scenario, World};

use super::{Failure, choice};

/// `circumnav run` arguments.
#[derive(clap::Args)]
pub(super) struct RunArgs {
    /// A scenario file (TOML) or a preset name (see `circumnav presets`).
    scenario: String,
    /// Print the report as one JSON object instead of a table.
    #[arg(long)]
    json: bool,
    /// Write the time series (one row per law per step) to this CSV file.
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
    /// Override the scenario's duration, in seconds.
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    duration: Option<f64>,
    /// Fly only this law (repeatable; overrides the scenario's `laws`).
    #[arg(long = "law", value_name = "NAME", value_parser = choice::<LawKind>("law"))]
    laws: Vec<LawKind>,
    /// Threads flying the laws side by side (default: one per core, at most
    /// one per law). The numbers do not depend on it. A recorded run flies
    /// on one.
    #[arg(long, value_name = "N")]
    threads: Option<usize>,
    /// Recording for the rerun viewer (`--rrd`, `--connect`, `--spawn`, `--field-*`).
    #[command(flatten)]
    record: RecordFlags,
}

/// `--rrd`, `--connect`, `--spawn` and the recorded quiver's `--field-*`
/// options (the feature `record`; without it they are parsed only to be
/// refused).
#[derive(clap::Args)]
struct RecordFlags {
    /// Record the run for the rerun viewer into this .rrd file.
    #[arg(long, value_name = "FILE", conflicts_with_all = ["connect", "spawn"])]
    rrd: Option<PathBuf>,
    /// Stream the run to a running rerun viewer (default: its local proxy).
    #[arg(long, value_name = "URL", num_args = 0..=1, conflicts_with = "spawn")]
    connect: Option<Option<String>>,
    /// Start a rerun viewer (the `rerun` executable on the PATH) and stream to it.
    #[arg(long)]
    spawn: bool,
    /// The law whose field the recording's quiver shows (default: the
    /// scenario's first law).
    #[arg(long, value_name = "LAW", value_parser = choice::<LawKind>("law"))]
    field_law: Option<LawKind>,
    /// The part of the field the quiver shows.
    #[arg(long, value_name = "PART", default_value = super::PICTURE_PART,
          value_parser = choice::<Part>("part"))]
    field_part: Part,
    /// Arrows per side of the quiver's grid, centred on the target
    /// (default: 32).
    #[arg(long, value_name = "N")]
    field_grid: Option<usize>,
    /// Simulated seconds between quivers (0: none; default: 1).
    #[arg(long, value_name = "S")]
    field_every: Option<f64>,
}

impl RecordFlags {
    /// Whether a recording was asked for.
    #[cfg(not(feature = "record"))]
    fn wanted(&self) -> bool {
        self.rrd.is_some() || self.connect.is_some() || self.spawn
    }

    /// The recorder's options, or `None` when no recording was asked for
    /// (the field options are checked by the recorder when it opens).
    #[cfg(feature = "record")]
    fn options(&self) -> Option<crate::record::RecordOptions> {
        use crate::record::{FieldOptions, RecordOptions, Sink};
        let sink = match (&self.rrd, &self.connect, self.spawn) {
            (Some(path), _, _) => Sink::File(path.clone()),
            (None, Some(url), _) => Sink::Connect(
                url.clone()
                    .unwrap_or_else(|| rerun::DEFAULT_CONNECT_URL.to_owned()),
            ),
            (None, None, true) => Sink::Spawn,
            (None, None, false) => return None,
        };
        let default = FieldOptions::default();
        let field = FieldOptions {
            law: self.field_law,
            part: self.field_part,
            grid: self.field_grid.unwrap_or(default.grid),
            every_s: self.field_every.unwrap_or(default.every_s),
        };
        Some(RecordOptions { sink, field })
    }
}

/// The JSON of an interrupted run: the report over the steps flown, and
/// where it stopped.
#[derive(serde::Serialize)]
struct InterruptedReport<'a> {
    #[serde(flatten)]
    report: &'a RunReport,
    interrupted: Interruption,
}

/// Where Ctrl-C stopped a run.
#[derive(serde::Serialize)]
struct Interruption {
    steps_flown: u64,
    total_steps: u64,
    t_s: f64,
}

/// The scenario as the arguments change it, checked.
fn scenario(args: &RunArgs) -> Result<Scenario, Failure> {
    let mut scenario = presets::load_scenario(&args.scenario)
        .map_err(Failure::input)?
        .scenario;
    if let Some(d) = args.duration {
        scenario.duration_s = d;
    }
    if !args.laws.is_empty() {
        scenario.laws.clone_from(&args.laws);
    }
    scenario
        .validate("command line (--duration/--law)")
        .map_err(Failure::input)?;
    Ok(scenario)
}

/// Flies the world on `threads` threads with a progress bar; whether
/// Ctrl-C stopped it.
fn fly(world: &mut World, threads: Option<usize>, interrupt: &AtomicBool) -> bool {
    let total = world.total_steps();
    let per_law = world.vehicles_per_law().max(1);
    let laws = world.flights().len() / per_law;
    let cores = std::thread::available_parallelism().map_or(1, usize::from);
    // A thread per law at most (a formation's vehicles talk to each other
    // every step, so one law's fly together).
    let threads = threads.unwrap_or(cores).clamp(1, laws.max(1));
    let plural = |n: usize| if n == 1 { "" } else { "s" };
    let formation = if per_law > 1 {
        format!(", {per_law} vehicles each,")
    } else {
        String::new()
    };
    eprintln!(
        "flying {total} steps: {laws} law{}{formation} on {threads} thread{}",
        plural(laws),
        plural(threads)
    );
    let mut progress = Progress::new(total);
    let end = world.run_parallel(threads, interrupt, &mut |k, t| progress.update(k, t));
    progress.finish();
    end == RunEnd::Interrupted
}

/// Flies into the recording asked for; `Ok(false)`: no recording was asked
/// for. Ctrl-C finishes the recording and fails with exit code 130.
#[cfg(feature = "record")]
fn fly_recorded(
    args: &RunArgs,
    scenario: &Scenario,
    interrupt: Arc<AtomicBool>,
    world: impl FnOnce() -> World,
) -> Result<Option<World>, Failure> {
    let Some(options) = args.record.options() else {
        return Ok(None);
    };
    let recorder =
        crate::record::Recorder::open(options, scenario, interrupt).map_err(record_failure)?;
    for note in recorder.notes() {
        eprintln!("note: {note}");
    }
    let mut world = world();
    let summary = recorder.fly(&mut world).map_err(record_failure)?;
    eprintln!("{}", summary.message());
    if summary.interrupted() {
        return Err(Failure::interrupted(anyhow::anyhow!(
            "interrupted by Ctrl-C; the recording is complete (exit code 130)"
        )));
    }
    Ok(Some(world))
}

/// A recording's error, with the flag it is about in front (the library
/// names none); bad input exits 2.
#[cfg(feature = "record")]
fn record_failure(e: crate::record::RecordError) -> Failure {
    use crate::record::RecordError as E;
    let flag = match &e {
        E::FieldLaw { law, .. } => Some(format!("--field-law {law}")),
        E::FieldPart { part, .. } => Some(format!("--field-part {}", part.name())),
        E::FieldGrid(n) => Some(format!("--field-grid {n}")),
        E::FieldEvery(s) => Some(format!("--field-every {s}")),
        E::NoViewer => Some("--spawn".to_owned()),
        E::NoViewerAt { url, .. } => Some(format!("--connect {url}")),
        _ => None,
    };
    let input = e.is_input();
    let error = match flag {
        Some(flag) => anyhow::Error::new(e).context(flag),
        None => anyhow::Error::new(e),
    };
    if input {
        Failure::input(error)
    } else {
        Failure::from(error)
    }
}

/// Runs `circumnav run`: checks every input and opens every output before
/// flying, so bad input fails at once with nothing written.
pub(super) fn run(args: RunArgs, interrupt: Arc<AtomicBool>) -> Result<(), Failure> {
    let scenario = scenario(&args)?;
    if args.threads == Some(0) {
        return Err(Failure::input(anyhow::anyhow!(
            "--threads 0: need at least one"
        )));
    }
    #[cfg(not(feature = "record"))]
    if args.record.wanted() {
        return Err(super::without(
            "record",
            "--rrd, --connect and --spawn record for the rerun viewer",
        ));
    }
    let csv = match &args.csv {
        Some(path) => Some(
            AtomicFile::create(path)
                .with_context(|| format!("cannot write the CSV file {}", path.display()))
                .map_err(Failure::input)?,
        ),
        None => None,
    };
    let new_world = || {
        let mut world = World::new(&scenario);
        if csv.is_some() {
            world.record_series();
        }
        world
    };

    #[cfg(feature = "record")]
    let recorded = fly_recorded(&args, &scenario, Arc::clone(&interrupt), new_world)?;
    #[cfg(not(feature = "record"))]
    let recorded: Option<World> = None;
    let (world, interrupted) = match recorded {
        Some(world) => (world, false),
        None => {
            let mut world = new_world();
            let interrupted = fly(&mut world, args.threads, &interrupt);
            (world, interrupted)
        }
    };

    let report = RunReport::new(&world);
    let (k, total) = (world.step_index(), world.total_steps());
    let note = interrupted.then(|| {
        format!(
            "interrupted by Ctrl-C after {k} of {total} steps (t = {:.1} s): the metrics are \
             over the steps flown",
            world.time()
        )
    });
    if let Some(mut file) = csv {
        let dest = file.dest().display().to_string();
        write_csv(&world, &report.provenance, &mut file)
            .and_then(|()| file.commit())
            .with_context(|| format!("writing the CSV file {dest}"))?;
    }
    if args.json {
        if interrupted {
            let json = InterruptedReport {
                report: &report,
                interrupted: Interruption {
                    steps_flown: k,
                    total_steps: total,
                    t_s: world.time(),
                },
            };
            println!("{}", serde_json::to_string_pretty(&json)?);
        } else {
            println!("{}", report.to_json());
        }
    } else {
        if let Some(note) = &note {
            println!("{note}");
        }
        print!("{}", report.to_table());
        for w in &report.warnings {
            eprintln!("warning: {}", w.message);
        }
    }
    match note {
        Some(note) => Err(Failure::interrupted(anyhow::anyhow!(
            "{note} (exit code 130)"
        ))),
        None => Ok(()),
    }
}

#[cfg(all(test, feature = "record"))]
mod tests {
    use clap::Parser;

    use crate::record::{FieldOptions, RecordOptions, Sink};

    use super::*;

    #[derive(Parser)]
    struct Flags {
        #[command(flatten)]
        record: RecordFlags,
    }

    fn options(args: &[&str]) -> Result<Option<RecordOptions>, clap::Error> {
        Flags::try_parse_from(std::iter::once("test").chain(args.iter().copied()))
            .map(|f| f.record.options())
    }

    #[test]
    fn no_sink_no_recording() {
        assert!(matches!(options(&[]), Ok(None)));
    }

    #[test]
    fn sinks_and_defaults() {
        let o = options(&["--rrd", "x.rrd"]).ok().flatten();
        let o = o.expect("a file recording");
        assert_eq!(o.sink, Sink::File(PathBuf::from("x.rrd")));
        assert_eq!(o.field, FieldOptions::default(), "the library's defaults");
        let c = options(&["--connect"]).ok().flatten().expect("connect");
        assert_eq!(c.sink, Sink::Connect(rerun::DEFAULT_CONNECT_URL.to_owned()));
        let u = options(&["--connect", "rerun+http://h:1/proxy"])
            .ok()
            .flatten();
        assert_eq!(
            u.expect("connect to a URL").sink,
            Sink::Connect("rerun+http://h:1/proxy".to_owned())
        );
        let s = options(&["--spawn"]).ok().flatten().expect("spawn");
        assert_eq!(s.sink, Sink::Spawn);
        assert!(options(&["--rrd", "x.rrd", "--spawn"]).is_err(), "one sink");
    }

    #[test]
    fn field_names_are_parsed() {
        let o = options(&[
            "--rrd",
            "x.rrd",
            "--field-law",
            "gvf-sum",
            "--field-part",
            "time-varying",
            "--field-grid",
            "8",
            "--field-every",
            "2.5",
        ])
        .ok()
        .flatten()
        .expect("options");
        assert_eq!(
            o.field,
            FieldOptions {
                law: Some(LawKind::GvfSum),
                part: Part::TimeVarying,
                grid: 8,
                every_s: 2.5,
            }
        );
        let err = options(&["--rrd", "x.rrd", "--field-part", "nope"]).err();
        assert!(err.is_some_and(|e| e.to_string().contains("unknown part \"nope\"")));
    }
}
