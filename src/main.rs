//! The command line: parse, pick the job, map errors to exit codes
//! (2: bad input, 1: anything else). Everything else lives in the library.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Context as _;
use clap::{Parser, Subcommand, ValueEnum};

use circumnav::field::LawKind;
use circumnav::output::AtomicFile;
use circumnav::presets;
use circumnav::report::{RunReport, write_csv};
use circumnav::sim::World;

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

fn run(args: RunArgs) -> Result<(), Failure> {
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
    // Open outputs before flying, so a bad path fails at once.
    let csv = match &args.csv {
        Some(path) => Some(
            AtomicFile::create(path)
                .with_context(|| format!("cannot write the CSV file {}", path.display()))
                .map_err(Failure::input)?,
        ),
        None => None,
    };

    let recorder = args.record.open(&scenario).map_err(|e| {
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
    match recorder {
        Some(recorder) => {
            let summary = recorder.fly(&mut world)?;
            eprintln!("{}", summary.message());
            if summary.interrupted() {
                return Err(Failure {
                    code: 130,
                    error: anyhow::anyhow!(
                        "interrupted by Ctrl-C: the recording was finished and saved; exiting with 130"
                    ),
                });
            }
        }
        None => world.run_to_end(),
    }
    let report = RunReport::new(&world);

    if let Some(mut file) = csv {
        let dest = file.dest().display().to_string();
        write_csv(&world, &mut file)
            .and_then(|()| file.commit())
            .with_context(|| format!("writing the CSV file {dest}"))?;
    }
    if args.json {
        println!("{}", report.to_json());
    } else {
        print!("{}", report.to_table());
        for w in &report.warnings {
            eprintln!("warning: {}", w.message);
        }
    }
    Ok(())
}
