//! The command line, in one layer above the libraries: every subcommand's
//! arguments (clap), the parsing of their values, the work each command
//! does with the libraries, and the mapping of errors to exit codes
//! (0 success, 2 bad input, 130 interrupted by Ctrl-C, 1 anything else).
//!
//! The libraries below ([`crate::render`], [`crate::record`],
//! [`crate::sweep`], [`crate::ui`]) take plain option structs and know
//! nothing of clap; none installs a process-wide handler. The binary
//! (`src/main.rs`) parses a [`Cli`], does the process-wide set-up
//! ([`Cli::is_interruptible`], [`Cli::is_headless`]) and calls [`Cli::run`].
//!
//! A command or flag whose cargo feature is off is still parsed, so that it
//! is refused with a reason ("built without the `app` feature", exit 2)
//! rather than as an unknown argument.

mod app;
pub mod basin;
pub mod field;
mod run;
mod sweep;
mod tune;

use std::process::ExitCode;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;

use clap::{Parser, Subcommand};

use crate::decl::Choice;

/// `circumnav [SCENARIO] [APP OPTIONS]` or `circumnav COMMAND …`.
#[derive(Parser)]
#[command(
    name = "circumnav",
    version,
    about = "Vector-field guidance lab for fixed-wing UAVs circling a moving target",
    args_conflicts_with_subcommands = true
)]
pub struct Cli {
    /// No subcommand: open the interactive app.
    #[command(subcommand)]
    command: Option<Verb>,
    #[command(flatten)]
    app: app::AppFlags,
}

#[derive(Subcommand)]
enum Verb {
    /// Fly a scenario (a file or a preset) and print each law's metrics.
    Run(run::RunArgs),
    /// List the scenario presets.
    Presets,
    /// Draw a guidance field (or the activation curves) as a PNG, on the GPU.
    Field(field::FieldFlags),
    /// Sweep one or two scenario parameters (a sweep file or preset); every
    /// point flown for every law, in parallel.
    Sweep(sweep::SweepArgs),
    /// Join shard CSVs of one sweep into the file an unsharded run writes.
    Merge(sweep::MergeArgs),
    /// Basins of convergence (maths §11): a grid of starts × headings, each
    /// flown; the verdicts as CSV, the share converging and its time as a
    /// PNG.
    Basin(basin::BasinFlags),
    /// The singular points of a law's field (maths §11): position, Poincaré
    /// index, kind.
    Singular(basin::SingularFlags),
    /// Search scenario parameters for one law (particle swarm): the lowest
    /// objective over metric names, or the front of two metrics.
    Tune(tune::TuneArgs),
}

impl Cli {
    /// Whether the command answers Ctrl-C by itself (a run stops, reports
    /// the steps flown and exits 130; a basin stops with nothing written
    /// and exits 130; a tuning stops between flights, writes what was
    /// flown and exits 130), so the binary should catch it and
    /// set the flag given to [`Cli::run`]; every other command is left to
    /// the default, which ends the process.
    pub fn is_interruptible(&self) -> bool {
        matches!(
            self.command,
            Some(Verb::Run(_) | Verb::Basin(_) | Verb::Tune(_))
        )
    }

    /// Whether the command runs without a window (every subcommand; only
    /// the app opens one).
    pub fn is_headless(&self) -> bool {
        self.command.is_some()
    }

    /// Runs the command; `interrupt` is the flag the binary's Ctrl-C
    /// handler sets.
    pub fn run(self, interrupt: Arc<AtomicBool>) -> Result<(), Failure> {
        match self.command {
            None => self.app.run(),
            Some(Verb::Run(args)) => run::run(args, interrupt),
            Some(Verb::Field(flags)) => flags.run(),
            Some(Verb::Sweep(args)) => sweep::sweep(args),
            Some(Verb::Merge(args)) => sweep::merge(args),
            Some(Verb::Basin(args)) => basin::basin(args, interrupt),
            Some(Verb::Singular(args)) => basin::singular(args),
            Some(Verb::Tune(args)) => tune::tune(args, interrupt),
            Some(Verb::Presets) => {
                for (name, description) in crate::presets::describe_presets() {
                    println!("{name:16} {description}");
                }
                Ok(())
            }
        }
    }
}

/// An error with the exit code it maps to.
#[derive(Debug)]
pub struct Failure {
    code: u8,
    error: anyhow::Error,
}

impl Failure {
    /// Bad input: exit code 2.
    pub fn input(error: impl Into<anyhow::Error>) -> Self {
        Self {
            code: 2,
            error: error.into(),
        }
    }

    /// Stopped by Ctrl-C: exit code 130 (128 + SIGINT, as a shell reports
    /// it).
    pub fn interrupted(error: impl Into<anyhow::Error>) -> Self {
        Self {
            code: 130,
            error: error.into(),
        }
    }

    /// An error with the exit code the library gave it.
    pub fn with_code(code: u8, error: impl Into<anyhow::Error>) -> Self {
        Self {
            code,
            error: error.into(),
        }
    }

    /// The process's exit code.
    pub fn code(&self) -> u8 {
        self.code
    }

    /// Says why on stderr and gives the exit code: the error and each
    /// cause its own message does not already say (a sweep's base scenario
    /// error is said once, not twice).
    pub fn report(&self) -> ExitCode {
        let mut message = self.error.to_string();
        for cause in self.error.chain().skip(1) {
            let cause = cause.to_string();
            if !message.contains(&cause) {
                message.push_str(": ");
                message.push_str(&cause);
            }
        }
        eprintln!("error: {message}");
        ExitCode::from(self.code)
    }
}

/// Anything not classified as input (exit code 1).
impl<E: Into<anyhow::Error>> From<E> for Failure {
    fn from(e: E) -> Self {
        Self {
            code: 1,
            error: e.into(),
        }
    }
}

/// The exit code of a command's result, its error said on stderr.
pub fn exit_code(result: Result<(), Failure>) -> ExitCode {
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(f) => f.report(),
    }
}

/// The refusal of `what` in a build without `feature` (exit code 2).
#[cfg_attr(all(feature = "app", feature = "record"), expect(dead_code))]
fn without(feature: &str, what: &str) -> Failure {
    Failure::input(anyhow::anyhow!(
        "{what}: this circumnav was built without the `{feature}` feature (build it with \
         the default features, or with `--features {feature}`)"
    ))
}

/// The part a field picture shows unless told otherwise (`circumnav
/// field`'s `--part`, a recording's `--field-part`): the total field of
/// Eq. 22. The law is the scenario's first unless told otherwise.
const PICTURE_PART: &str = "total";

/// A clap value parser for a named choice ([`Choice`]): the help lists
/// its names (`[possible values: …]`, from the derive), and the error names
/// `what` and every name (`unknown law "pid": expected one of gvf-sum, …`).
#[derive(Clone)]
struct ChoiceParser<C> {
    what: &'static str,
    choice: std::marker::PhantomData<fn() -> C>,
}

fn choice<C: Choice + Send + Sync>(what: &'static str) -> ChoiceParser<C> {
    ChoiceParser {
        what,
        choice: std::marker::PhantomData,
    }
}

impl<C: Choice + Send + Sync> ChoiceParser<C> {
    fn parse(&self, s: &str) -> Result<C, String> {
        C::parse_named(self.what, s).map_err(|e| e.to_string())
    }
}

impl<C: Choice + Send + Sync + Clone> clap::builder::TypedValueParser for ChoiceParser<C> {
    type Value = C;

    fn parse_ref(
        &self,
        cmd: &clap::Command,
        arg: Option<&clap::Arg>,
        value: &std::ffi::OsStr,
    ) -> Result<C, clap::Error> {
        self.parse(&value.to_string_lossy()).map_err(|message| {
            let flag = arg
                .and_then(clap::Arg::get_long)
                .map_or_else(String::new, |l| format!("--{l}: "));
            clap::Error::raw(
                clap::error::ErrorKind::InvalidValue,
                format!("{flag}{message}\n"),
            )
            .with_cmd(cmd)
        })
    }

    fn possible_values(
        &self,
    ) -> Option<Box<dyn Iterator<Item = clap::builder::PossibleValue> + '_>> {
        Some(Box::new(
            C::ALL
                .iter()
                .map(|c| clap::builder::PossibleValue::new(c.name())),
        ))
    }
}

/// Opens `path` for writing now, so a path that cannot be written fails
/// (exit 2) before any work; the file appears only when committed.
fn open_output(
    path: Option<&std::path::PathBuf>,
    what: &str,
) -> Result<Option<crate::output::AtomicFile>, Failure> {
    use anyhow::Context as _;
    path.map(|p| {
        crate::output::AtomicFile::create(p)
            .with_context(|| format!("cannot write the {what} file {}", p.display()))
            .map_err(Failure::input)
    })
    .transpose()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(args: &[&str]) -> Result<Cli, clap::Error> {
        Cli::try_parse_from(std::iter::once("circumnav").chain(args.iter().copied()))
    }

    #[test]
    fn only_a_run_catches_ctrl_c_and_only_the_app_has_a_window() {
        let run = parse(&["run", "seed-pulse"]).expect("run");
        assert!(run.is_interruptible() && run.is_headless());
        let sweep = parse(&["sweep", "loiter-ratio"]).expect("sweep");
        assert!(!sweep.is_interruptible() && sweep.is_headless());
        let app = parse(&["seed-pulse", "--no-persist"]).expect("app");
        assert!(!app.is_interruptible() && !app.is_headless());
    }

    #[test]
    fn choice_names_every_value() {
        use crate::field::LawKind;
        let law = choice::<LawKind>("law");
        let law = |s| law.parse(s);
        assert_eq!(law("lyapunov"), Ok(LawKind::Lyapunov));
        let e = law("pid").expect_err("not a law");
        assert!(
            e.starts_with("unknown law \"pid\": expected one of "),
            "{e}"
        );
        for l in LawKind::ALL {
            assert!(e.contains(l.name()), "{e} lacks {l}");
        }
    }
}
