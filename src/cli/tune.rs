//! `circumnav tune`: search scenario parameters for one law with a
//! particle swarm, against an objective over metric names or for the front
//! of two metrics.

use std::io::Write as _;
use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU64};

use anyhow::Context as _;

use crate::choice::Choice as _;
use crate::decl::fmt_num;
use crate::field::LawKind;
use crate::presets;
use crate::progress::Progress;
use crate::tune::{Evaluation, Goal, Objective, Outcome, Tune, TuneParam};

use super::{Failure, choice};

/// `circumnav tune` arguments.
#[derive(clap::Args)]
pub(super) struct TuneArgs {
    /// A scenario file (TOML) or a preset name (see `circumnav presets`).
    scenario: String,
    /// A parameter to search, as sweeps name it (`guidance.g`), over the
    /// range its declaration gives (the app's slider) or over `lo:hi`
    /// (`guidance.g=0.1:5`); repeatable.
    #[arg(long = "param", value_name = "PATH[=LO:HI]", required = true)]
    params: Vec<String>,
    /// Minimize this expression over metric names, e.g.
    /// `steady_rms_error + 0.01 * steady_turn_rate_sign_flips_per_s`.
    #[arg(
        long,
        value_name = "EXPR",
        required_unless_present = "pareto",
        conflicts_with = "pareto"
    )]
    objective: Option<String>,
    /// Look for the non-dominated set of two metrics instead (`A,B`, each
    /// lower-is-better unless declared otherwise).
    #[arg(long, value_name = "A,B")]
    pareto: Option<String>,
    /// The law tuned, flown alone (default: the scenario's first).
    #[arg(long, value_name = "NAME", value_parser = choice::<LawKind>("law"))]
    law: Option<LawKind>,
    /// Flights in all.
    #[arg(long, value_name = "N", default_value_t = 200)]
    evaluations: usize,
    /// Particles in the swarm: flights per round (at most the evaluations).
    #[arg(long, value_name = "N", default_value_t = 20)]
    particles: usize,
    /// The swarm's seed: the same seed, the same flights.
    #[arg(long, value_name = "N", default_value_t = 1)]
    seed: u64,
    /// Write the best flight's scenario (the tuned law alone) as TOML.
    #[arg(long, value_name = "FILE")]
    best: Option<PathBuf>,
    /// Write one row per flight (its parameters, objective and metrics).
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
    /// Plot the objective against the flights (or the front), on the GPU
    /// (the feature `app`).
    #[arg(long, value_name = "FILE")]
    png: Option<PathBuf>,
    /// Worker threads (default: all cores). The output does not depend on it.
    #[arg(long, value_name = "N")]
    threads: Option<usize>,
}

fn input(e: impl Into<anyhow::Error>) -> Failure {
    Failure::input(e)
}

/// The tuning the arguments ask for, checked.
fn tuning(args: &TuneArgs) -> Result<Tune, Failure> {
    let loaded = presets::load_scenario(&args.scenario).map_err(input)?;
    let base = loaded.scenario;
    let params = args
        .params
        .iter()
        .map(|p| TuneParam::parse(p))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| input(anyhow::anyhow!("--param: {e}")))?;
    let goal = match (&args.objective, &args.pareto) {
        (Some(text), _) => Goal::Minimize(
            Objective::parse(text).map_err(|e| input(anyhow::anyhow!("--objective: {e}")))?,
        ),
        (None, Some(pair)) => {
            let (a, b) = pair.split_once(',').ok_or_else(|| {
                input(anyhow::anyhow!(
                    "--pareto {pair:?}: expected two metrics, A,B"
                ))
            })?;
            Goal::pareto(a.trim(), b.trim()).map_err(|e| input(anyhow::anyhow!("--pareto: {e}")))?
        }
        (None, None) => {
            return Err(input(anyhow::anyhow!(
                "give --objective EXPR or --pareto A,B"
            )));
        }
    };
    if matches!(goal, Goal::Pareto(_)) && args.best.is_some() {
        return Err(input(anyhow::anyhow!(
            "--best with --pareto: a front has no single best (the --csv marks its flights)"
        )));
    }
    let law = args
        .law
        .or_else(|| base.laws.first().copied())
        .unwrap_or(LawKind::GvfSum);
    Tune::new(
        &base,
        law,
        params,
        goal,
        args.evaluations,
        args.particles,
        args.seed,
    )
    .map_err(|e| {
        let flag = match e {
            crate::tune::TuneError::Budget { what, .. } => format!("--{what}"),
            crate::tune::TuneError::Law { .. } => "--law".to_owned(),
            _ => "--param".to_owned(),
        };
        input(anyhow::anyhow!("{flag}: {e}"))
    })
}

/// One flight's parameters, `path = value`, comma-separated.
fn values(tune: &Tune, e: &Evaluation) -> String {
    tune.params
        .iter()
        .zip(&e.values)
        .map(|(p, v)| format!("{} = {}", p.param, fmt_num(*v)))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The metric's value as tables show it.
fn metric(e: &Evaluation, name: &str) -> String {
    e.report
        .as_ref()
        .ok()
        .and_then(|r| crate::sweep::metric_value(r, name))
        .map_or_else(|| "null".to_owned(), |v| format!("{v:.4}"))
}

/// The summary printed on stdout.
fn summary(tune: &Tune, outcome: &Outcome) -> String {
    let mut out = String::new();
    let n = outcome.evaluations.len();
    match &tune.goal {
        Goal::Minimize(o) => match outcome.best() {
            Some(b) => {
                out.push_str(&format!(
                    "best: objective {} at evaluation {} of {n}: {}\n",
                    fmt_num(b.objective.unwrap_or(f64::NAN)),
                    b.index,
                    values(tune, b)
                ));
                for m in o.metrics() {
                    out.push_str(&format!("  {m} {}\n", metric(b, m)));
                }
            }
            None => out.push_str(&format!(
                "no flight of {n} scored: the objective was null (or the scenario refused) at every one\n"
            )),
        },
        Goal::Pareto([a, b]) => {
            let front = outcome.front();
            out.push_str(&format!(
                "front of {a} against {b}: {} of {n} flights\n",
                front.len()
            ));
            for e in front {
                out.push_str(&format!(
                    "  {a} {}  {b} {}  (evaluation {}: {})\n",
                    metric(e, a),
                    metric(e, b),
                    e.index,
                    values(tune, e)
                ));
            }
        }
    }
    out
}

/// Runs `circumnav tune`: every input checked and every output opened
/// before the first flight; Ctrl-C stops between flights and writes what
/// was flown (exit 130).
pub(super) fn tune(args: TuneArgs, interrupt: Arc<AtomicBool>) -> Result<(), Failure> {
    #[cfg(not(feature = "app"))]
    if args.png.is_some() {
        return Err(super::without("app", "--png draws the plot on the GPU"));
    }
    if args.threads == Some(0) {
        return Err(input(anyhow::anyhow!("--threads 0: need at least one")));
    }
    let tune = tuning(&args)?;
    let best = super::open_output(args.best.as_ref(), "best scenario")?;
    let csv = super::open_output(args.csv.as_ref(), "CSV")?;
    #[cfg(feature = "app")]
    let png = super::open_output(args.png.as_ref(), "PNG")?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.threads.unwrap_or(0))
        .build()?;
    eprintln!(
        "tuning {} for {}: {} flights, {} particles × {} rounds, on {} threads",
        tune.params
            .iter()
            .map(|p| p.param.to_string())
            .collect::<Vec<_>>()
            .join(", "),
        tune.law.name(),
        tune.evaluations,
        tune.particles,
        tune.rounds(),
        pool.current_num_threads()
    );
    let started = std::time::Instant::now();
    let done = AtomicU64::new(0);
    let mut bar = Progress::new(tune.evaluations as u64).counting("flights");
    let outcome = crate::progress::while_counting(
        &mut bar,
        &done,
        std::time::Duration::from_millis(50),
        || pool.install(|| tune.run(Some(&interrupt), Some(&done))),
    );
    let elapsed = started.elapsed();
    if let Some(mut f) = csv {
        f.write_all(crate::tune::csv::to_csv(&tune, &outcome).as_bytes())?;
        f.commit().context("writing the CSV")?;
    }
    if let Some(mut f) = best {
        match outcome.best() {
            Some(b) => {
                let s = tune.scenario(&b.values).map_err(anyhow::Error::msg)?;
                f.write_all(s.to_toml_string().as_bytes())?;
                f.commit().context("writing the best scenario")?;
            }
            None => eprintln!("no best scenario to write: no flight scored"),
        }
    }
    #[cfg(feature = "app")]
    if let Some(f) = png {
        let image = crate::tune::plot::render(&tune, &outcome)?;
        crate::picture::png::write_png(&image, f).context("writing the PNG")?;
    }
    print!("{}", summary(&tune, &outcome));
    println!(
        "{} flights of {} ({} particles, seed {}) in {:.3} s on {} threads",
        outcome.evaluations.len(),
        tune.law.name(),
        tune.particles,
        tune.seed,
        elapsed.as_secs_f64(),
        pool.current_num_threads()
    );
    if outcome.interrupted {
        return Err(Failure::interrupted(anyhow::anyhow!(
            "interrupted by Ctrl-C after {} of {} flights: the best so far is reported and written",
            outcome.evaluations.len(),
            tune.evaluations
        )));
    }
    Ok(())
}
