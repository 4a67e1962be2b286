//! The command line: parse, pick the job, map errors to exit codes
//! (2: bad input, 1: anything else). Everything else lives in the library.

use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use anyhow::Context as _;
use clap::{Parser, Subcommand, ValueEnum};

use circumnav::field::LawKind;
use circumnav::output::AtomicFile;
use circumnav::presets;
use circumnav::record::progress::Progress;
use circumnav::report::{RunReport, write_csv};
use circumnav::sim::{RunEnd, World};

#[derive(Parser)]
#[command(
    name = "circumnav",
    version,
    about = "Vector-field guidance lab for fixed-wing UAVs circling a moving target",
    args_conflicts_with_subcommands = true
)]
struct Cli {
    /// No subcommand: open the interactive app.
    #[command(subcommand)]
    command: Option<Command>,
    #[command(flatten)]
    app: circumnav::ui::AppArgs,
}

#[derive(Subcommand)]
enum Command {
    /// Fly a scenario (a file or a preset) and print each law's metrics.
    Run(RunArgs),
    /// List the scenario presets.
    Presets,
    /// Draw a guidance field (or the activation curves) as a PNG, on the GPU.
    Field(circumnav::render::cli::FieldArgs),
    /// Sweep one or two scenario parameters (a sweep file or preset); every
    /// point flown for every law, in parallel.
    Sweep(SweepArgs),
    /// Join shard CSVs of one sweep into the file an unsharded run writes.
    Merge(MergeArgs),
    /// Basins of convergence: a grid of starts × headings, each flown; the
    /// verdicts as CSV, the share converging and its time as a PNG.
    Basin(BasinCli),
    /// The singular points of a law's field: position, Poincaré index, kind.
    Singular(SingularCli),
}

#[derive(clap::Args)]
struct BasinCli {
    /// A scenario file (TOML) or a preset name.
    scenario: String,
    /// Fly only this law (repeatable; default: the scenario's laws).
    #[arg(long = "law", value_name = "NAME")]
    laws: Vec<String>,
    /// Cells a side (1 to 1024).
    #[arg(long, value_name = "N")]
    grid: u32,
    /// Headings per cell, 2πj/K (1 to 360).
    #[arg(long, value_name = "K")]
    headings: u32,
    /// World extent x0,x1,y0,y1 (default: a square of 3 × the path's size
    /// centred on the target's start).
    #[arg(long, value_name = "x0,x1,y0,y1", allow_hyphen_values = true)]
    extent: Option<String>,
    /// Override the scenario's duration, in seconds.
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    duration: Option<f64>,
    /// f32 (the fast path, default) or f64 (the world's own arithmetic).
    #[arg(long, value_name = "P", default_value = "f32")]
    precision: String,
    /// The picture: share converging and median time per cell, per law.
    #[arg(long, value_name = "FILE")]
    png: Option<PathBuf>,
    /// One row per start and law.
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
}

#[derive(clap::Args)]
struct SingularCli {
    /// A scenario file (TOML) or a preset name.
    scenario: String,
    /// The law.
    #[arg(long, value_name = "NAME")]
    law: String,
    /// law (the law's own vector) or total (Eq. 22, with obstacles).
    #[arg(long, value_name = "PART", default_value = "total")]
    part: String,
    /// World extent x0,x1,y0,y1 (default: the basin's square).
    #[arg(long, value_name = "x0,x1,y0,y1", allow_hyphen_values = true)]
    extent: Option<String>,
    /// Search cells a side (1 to 1024).
    #[arg(long, value_name = "N", default_value_t = 64)]
    cells: u32,
    /// Print {"points": [{"x", "y", "index", "kind"}, ...]}.
    #[arg(long)]
    json: bool,
}

#[derive(clap::Args)]
struct SweepArgs {
    /// A sweep file (TOML) or a sweep preset (`loiter-ratio`, `gains-grid`).
    sweep: String,
    /// Write one row per point and law, every metric, to this CSV file.
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
    /// Plot the metric (line per law for one axis, heatmap per law for two).
    #[arg(long, value_name = "FILE")]
    png: Option<PathBuf>,
    /// Log each point's metrics to a rerun recording, as series over the sweep.
    #[arg(long, value_name = "FILE")]
    rrd: Option<PathBuf>,
    /// Rank and plot by this metric instead of the sweep's own.
    #[arg(long, value_name = "NAME")]
    metric: Option<String>,
    /// Run only the i-th of n interleaved parts of the grid (points with
    /// index % n == i), e.g. for a job array.
    #[arg(long, value_name = "i/n")]
    shard: Option<String>,
    /// Worker threads (default: all cores). The output does not depend on it.
    #[arg(long, value_name = "N")]
    threads: Option<usize>,
}

#[derive(clap::Args)]
struct MergeArgs {
    /// Shard CSVs written by `circumnav sweep --shard i/n --csv`.
    #[arg(required = true)]
    inputs: Vec<PathBuf>,
    /// The merged CSV.
    #[arg(long, short, value_name = "FILE")]
    output: PathBuf,
}

#[derive(clap::Args)]
struct RunArgs {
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
    #[arg(long = "law", value_name = "NAME")]
    laws: Vec<LawArg>,
    /// Threads flying the laws side by side (default: one per core, at most
    /// one per law). The numbers do not depend on it. A recorded run flies
    /// on one.
    #[arg(long, value_name = "N")]
    threads: Option<usize>,
    /// Recording for the rerun viewer (`--rrd`, `--connect`, `--spawn`, `--field-*`).
    #[command(flatten)]
    record: circumnav::record::RecordArgs,
}

#[derive(Clone, Copy, ValueEnum)]
enum LawArg {
    GvfSum,
    GvfNormalized,
    Lyapunov,
}

impl From<LawArg> for LawKind {
    fn from(l: LawArg) -> Self {
        match l {
            LawArg::GvfSum => Self::GvfSum,
            LawArg::GvfNormalized => Self::GvfNormalized,
            LawArg::Lyapunov => Self::Lyapunov,
        }
    }
}

/// An error with the exit code it maps to.
struct Failure {
    code: u8,
    error: anyhow::Error,
}

impl Failure {
    fn input(error: impl Into<anyhow::Error>) -> Self {
        Self {
            code: 2,
            error: error.into(),
        }
    }
}

impl<E: Into<anyhow::Error>> From<E> for Failure {
    fn from(e: E) -> Self {
        Self {
            code: 1,
            error: e.into(),
        }
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        None => circumnav::ui::run_app(cli.app).map_err(|e| match e {
            circumnav::ui::AppError::Window(_) => Failure::from(e),
            _ => Failure::input(e),
        }),
        Some(Command::Run(args)) => run(args),
        Some(Command::Field(args)) => {
            circumnav::render::cli::run(&args)
                .map(|_| ())
                .map_err(|e| Failure {
                    code: e.exit_code(),
                    error: e.into(),
                })
        }
        Some(Command::Sweep(args)) => sweep(args),
        Some(Command::Merge(args)) => merge(args),
        Some(Command::Basin(args)) => basin(args),
        Some(Command::Singular(args)) => singular(args),
        Some(Command::Presets) => {
            for (name, description) in presets::describe_presets() {
                println!("{name:16} {description}");
            }
            Ok(())
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(f) => {
            eprintln!("error: {:#}", f.error);
            ExitCode::from(f.code)
        }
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

/// Installs the Ctrl-C handler (the only one in the process) and returns the
/// flag it sets; the library's runs stop when they see it.
fn ctrl_c_flag() -> Arc<AtomicBool> {
    let flag = Arc::new(AtomicBool::new(false));
    let f = Arc::clone(&flag);
    if let Err(e) = ctrlc::set_handler(move || f.store(true, Ordering::SeqCst)) {
        eprintln!("warning: cannot catch Ctrl-C ({e}); it will end the run without a report");
    }
    flag
}

fn run(args: RunArgs) -> Result<(), Failure> {
    // First of all, so that whatever is announced below can be interrupted.
    let interrupt = ctrl_c_flag();
    let loaded = presets::load_scenario(&args.scenario).map_err(Failure::input)?;
    let mut scenario = loaded.scenario;
    if let Some(d) = args.duration {
        scenario.duration_s = d;
    }
    if !args.laws.is_empty() {
        scenario.laws = args.laws.iter().map(|&l| l.into()).collect();
    }
    scenario
        .validate("command line (--duration/--law)")
        .map_err(Failure::input)?;
    if args.threads == Some(0) {
        return Err(Failure::input(anyhow::anyhow!(
            "--threads 0: need at least one"
        )));
    }
    // Open outputs before flying, so a bad path fails at once.
    let csv = match &args.csv {
        Some(path) => Some(
            AtomicFile::create(path)
                .with_context(|| format!("cannot write the CSV file {}", path.display()))
                .map_err(Failure::input)?,
        ),
        None => None,
    };

    let recorder = args
        .record
        .open(&scenario, Arc::clone(&interrupt))
        .map_err(|e| {
            if e.is_input() {
                Failure::input(e)
            } else {
                Failure::from(e)
            }
        })?;
    for note in recorder.iter().flat_map(|r| r.notes()) {
        eprintln!("note: {note}");
    }

    let mut world = World::new(&scenario);
    if csv.is_some() {
        world.record_series();
    }
    let mut interrupted = false;
    match recorder {
        Some(recorder) => {
            let summary = recorder.fly(&mut world)?;
            eprintln!("{}", summary.message());
            if summary.interrupted() {
                return Err(Failure {
                    code: 130,
                    error: anyhow::anyhow!(
                        "interrupted by Ctrl-C; the recording is complete (exit code 130)"
                    ),
                });
            }
        }
        None => {
            let total = world.total_steps();
            let laws = world.flights().len();
            let cores = std::thread::available_parallelism().map_or(1, usize::from);
            let threads = args.threads.unwrap_or(cores).min(laws.max(1));
            let plural = |n: usize| if n == 1 { "" } else { "s" };
            eprintln!(
                "flying {total} steps: {laws} law{} on {threads} thread{}",
                plural(laws),
                plural(threads)
            );
            let mut progress = Progress::new(total);
            let end = world.run_parallel(threads, &interrupt, &mut |k, t| progress.update(k, t));
            progress.finish();
            interrupted = end == RunEnd::Interrupted;
        }
    }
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
    if let Some(note) = note {
        return Err(Failure {
            code: 130,
            error: anyhow::anyhow!("{note} (exit code 130)"),
        });
    }
    Ok(())
}

fn parse_law_name(s: &str) -> Result<LawKind, Failure> {
    LawKind::from_name(s).ok_or_else(|| {
        let names: Vec<&str> = LawKind::ALL.iter().map(|l| l.name()).collect();
        Failure::input(anyhow::anyhow!(
            "--law {s:?}: not a law (laws: {})",
            names.join(", ")
        ))
    })
}

fn command_failure(e: circumnav::render::basin::CommandError) -> Failure {
    Failure {
        code: e.exit_code(),
        error: e.into(),
    }
}

fn basin(args: BasinCli) -> Result<(), Failure> {
    let interrupt = ctrl_c_flag();
    let precision =
        circumnav::sim::batch::Precision::from_name(&args.precision).ok_or_else(|| {
            Failure::input(anyhow::anyhow!(
                "--precision {:?}: must be f32 or f64",
                args.precision
            ))
        })?;
    let laws = args
        .laws
        .iter()
        .map(|l| parse_law_name(l))
        .collect::<Result<Vec<_>, _>>()?;
    let a = circumnav::render::basin::BasinArgs {
        scenario: args.scenario,
        laws,
        grid: args.grid,
        headings: args.headings,
        extent: args.extent,
        duration_s: args.duration,
        precision,
        png: args.png,
        csv: args.csv,
        progress: true,
    };
    let summary = circumnav::render::basin::run_basin(&a, &interrupt).map_err(command_failure)?;
    for b in &summary.basins {
        println!(
            "{:16} converged {:6.2} %  ({} starts)",
            b.law.name(),
            100.0 * b.converged_fraction(),
            b.outcomes.len()
        );
    }
    Ok(())
}

fn singular(args: SingularCli) -> Result<(), Failure> {
    let law = parse_law_name(&args.law)?;
    let part = circumnav::field::Part::from_name(&args.part)
        .filter(|p| {
            matches!(
                p,
                circumnav::field::Part::Law | circumnav::field::Part::Total
            )
        })
        .ok_or_else(|| {
            Failure::input(anyhow::anyhow!(
                "--part {:?}: must be law or total",
                args.part
            ))
        })?;
    let a = circumnav::render::basin::SingularArgs {
        scenario: args.scenario,
        law,
        part,
        extent: args.extent,
        cells: args.cells,
    };
    let points = circumnav::render::basin::run_singular(&a).map_err(command_failure)?;
    if args.json {
        println!("{}", circumnav::field::singular::to_json(&points));
    } else {
        print!("{}", circumnav::render::basin::singular_table(&points));
    }
    Ok(())
}

fn open_output(path: &Option<PathBuf>, what: &str) -> Result<Option<AtomicFile>, Failure> {
    path.as_ref()
        .map(|p| {
            AtomicFile::create(p)
                .with_context(|| format!("cannot write the {what} file {}", p.display()))
                .map_err(Failure::input)
        })
        .transpose()
}

fn sweep(args: SweepArgs) -> Result<(), Failure> {
    use circumnav::sweep;
    use std::io::Write as _;
    let s = sweep::load_sweep(&args.sweep).map_err(Failure::input)?;
    let metric = args.metric.clone().unwrap_or_else(|| s.metric.clone());
    if !sweep::is_metric(&metric) {
        return Err(Failure::input(anyhow::anyhow!(
            "--metric {metric}: not a metric (expected one of: {})",
            sweep::metric_names()
        )));
    }
    let shard = match &args.shard {
        Some(x) => {
            sweep::Shard::parse(x).map_err(|e| Failure::input(anyhow::anyhow!("--shard {e}")))?
        }
        None => sweep::Shard::ALL,
    };
    if args.threads == Some(0) {
        return Err(Failure::input(anyhow::anyhow!(
            "--threads 0: need at least one"
        )));
    }
    if shard != sweep::Shard::ALL && (args.png.is_some() || args.rrd.is_some()) {
        return Err(Failure::input(anyhow::anyhow!(
            "--png and --rrd need the whole sweep: merge the shards' CSVs instead"
        )));
    }
    let csv = open_output(&args.csv, "CSV")?;
    let png = open_output(&args.png, "PNG")?;
    let rrd = open_output(&args.rrd, "recording")?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.threads.unwrap_or(0))
        .build()?;
    let started = std::time::Instant::now();
    let results = pool
        .install(|| sweep::run_sweep(&s, shard))
        .map_err(Failure::input)?;
    let elapsed = started.elapsed();
    if let Some(mut f) = csv {
        f.write_all(sweep::to_csv(&s, &results).as_bytes())?;
        f.commit().context("writing the CSV")?;
    }
    if let Some(f) = png {
        let image = sweep::plot::render(&s, &results, &metric)?;
        circumnav::render::offscreen::write_png(&image, f).context("writing the PNG")?;
    }
    if let Some(f) = rrd {
        circumnav::record::sweep::log_sweep(&s, &results, f)?;
    }
    print!("{}", sweep::summary(&s, &results, &metric));
    println!(
        "{} runs ({} points × {} laws) in {:.3} s on {} threads",
        results.len() * s.base.laws.len(),
        results.len(),
        s.base.laws.len(),
        elapsed.as_secs_f64(),
        pool.current_num_threads()
    );
    Ok(())
}

fn merge(args: MergeArgs) -> Result<(), Failure> {
    use std::io::Write as _;
    let inputs = args
        .inputs
        .iter()
        .map(|p| {
            std::fs::read_to_string(p)
                .map(|t| (p.clone(), t))
                .with_context(|| format!("cannot read {}", p.display()))
                .map_err(Failure::input)
        })
        .collect::<Result<Vec<_>, _>>()?;
    let merged = circumnav::sweep::merge_csv(&inputs).map_err(Failure::input)?;
    let mut out = open_output(&Some(args.output.clone()), "merged CSV")?
        .ok_or_else(|| Failure::input(anyhow::anyhow!("no output")))?;
    out.write_all(merged.as_bytes())?;
    out.commit().context("writing the merged CSV")?;
    Ok(())
}
