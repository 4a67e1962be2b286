//! `circumnav basin` and `circumnav singular` (maths §11): the flags,
//! handed as plain options to [`command`], which runs them.

pub mod command;

use crate::choice::Choice as _;
use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;

use crate::field::{LawKind, Part};

use super::{Failure, choice};

/// `circumnav basin` arguments.
#[derive(Clone, Debug, clap::Args)]
pub(super) struct BasinFlags {
    /// A scenario file (TOML) or a preset name.
    scenario: String,
    /// Fly only this law (repeatable; default: the scenario's laws).
    #[arg(long = "law", value_name = "NAME", value_parser = choice::<LawKind>("law"))]
    laws: Vec<LawKind>,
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
    /// The arithmetic: f32 is the fast path, f64 the world's own.
    #[arg(long, value_name = "P", default_value = "f32",
          value_parser = choice::<crate::sim::batch::Precision>("precision"))]
    precision: crate::sim::batch::Precision,
    /// The picture: share converging and median time per cell, per law.
    #[arg(long, value_name = "FILE")]
    png: Option<PathBuf>,
    /// One row per start and law.
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
    /// A recording for the rerun viewer: each law's map as an image, its
    /// verdicts' shares, and the singular points of its total field at
    /// t = 0 over the extent as labelled points.
    #[arg(long, value_name = "FILE")]
    rrd: Option<PathBuf>,
}

/// `circumnav singular` arguments.
#[derive(Clone, Debug, clap::Args)]
pub(super) struct SingularFlags {
    /// A scenario file (TOML) or a preset name.
    scenario: String,
    /// The law.
    #[arg(long, value_name = "NAME", value_parser = choice::<LawKind>("law"))]
    law: LawKind,
    /// The field searched: the law's own vector, or the total of Eq. 22
    /// (with obstacles); the other parts are not searched.
    #[arg(long, value_name = "PART", default_value = "total",
          value_parser = choice::<Part>("part"))]
    part: Part,
    /// World extent x0,x1,y0,y1 (default: the basin's square).
    #[arg(long, value_name = "x0,x1,y0,y1", allow_hyphen_values = true)]
    extent: Option<String>,
    /// Search cells a side (1 to 1024).
    #[arg(long, value_name = "N", default_value_t = 64)]
    cells: u32,
    /// Print {"points": [{"x", "y", "index", "kind"}, ...], "provenance": {...}}.
    #[arg(long)]
    json: bool,
}

fn command_failure(e: command::BasinCommandError) -> Failure {
    Failure::with_code(e.exit_code(), e)
}

/// Flies the basin; Ctrl-C (`interrupt`) stops it with nothing written.
pub(super) fn basin(args: BasinFlags, interrupt: Arc<AtomicBool>) -> Result<(), Failure> {
    let precision = args.precision;
    #[cfg(not(feature = "record"))]
    if args.rrd.is_some() {
        return Err(super::without(
            "record",
            "--rrd records for the rerun viewer",
        ));
    }
    // Opened (as a temporary file beside it) before any flight, so a path
    // that cannot be written is refused up front.
    #[cfg(feature = "record")]
    let rrd = args
        .rrd
        .as_ref()
        .map(|p| {
            crate::output::AtomicFile::create(p).map_err(|e| {
                Failure::input(anyhow::anyhow!(
                    "cannot write the recording file {}: {e}",
                    p.display()
                ))
            })
        })
        .transpose()?;
    let a = command::BasinArgs {
        scenario: args.scenario,
        laws: args.laws,
        grid: args.grid,
        headings: args.headings,
        extent: args.extent,
        duration_s: args.duration,
        precision,
        png: args.png,
        csv: args.csv,
        progress: true,
    };
    let summary = command::run_basin(&a, &interrupt).map_err(command_failure)?;
    #[cfg(feature = "record")]
    if let Some(f) = rrd {
        let points: Vec<_> = summary
            .basins
            .iter()
            .map(|b| command::basin_singular_points(&summary.scenario, b))
            .collect();
        crate::record::basin_series::log_basin(&summary.scenario, &summary.basins, &points, f)
            .map_err(|e| Failure::from(e.context("writing the recording")))?;
    }
    // Every verdict's share: "converged 0.00 %" alone does not say that
    // every start collided.
    for b in &summary.basins {
        let n = b.outcomes.len().max(1) as f64;
        let share = |v: crate::sim::batch::Verdict| {
            100.0 * b.outcomes.iter().filter(|o| o.verdict == v).count() as f64 / n
        };
        println!(
            "{:16} converged {:6.2} %  collided {:6.2} %  not-converged {:6.2} %  ({} starts)",
            b.law.name(),
            share(crate::sim::batch::Verdict::Converged),
            share(crate::sim::batch::Verdict::Collided),
            share(crate::sim::batch::Verdict::NotConverged),
            b.outcomes.len()
        );
    }
    Ok(())
}

/// Lists the singular points.
pub(super) fn singular(args: SingularFlags) -> Result<(), Failure> {
    let part = args.part;
    let a = command::SingularArgs {
        scenario: args.scenario,
        law: args.law,
        part,
        extent: args.extent,
        cells: args.cells,
    };
    let (scenario, points) = command::run_singular(&a).map_err(command_failure)?;
    if args.json {
        // The points' JSON with the provenance of `run --json` beside them.
        let mut json: serde_json::Value =
            serde_json::from_str(&crate::field::singular::to_json(&points))?;
        json["provenance"] = serde_json::to_value(crate::report::Provenance::of(&scenario))?;
        println!("{}", serde_json::to_string_pretty(&json)?);
    } else {
        print!("{}", command::singular_table(&points));
    }
    Ok(())
}
