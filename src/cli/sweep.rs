//! `circumnav sweep` and `circumnav merge`.

use std::io::Write as _;
use std::path::PathBuf;

use anyhow::Context as _;

use crate::output::AtomicFile;
use crate::sweep;

use super::Failure;

/// `circumnav sweep` arguments.
#[derive(clap::Args)]
pub(super) struct SweepArgs {
    /// A sweep file (TOML) or a sweep preset (`loiter-ratio`, `gains-grid`).
    sweep: String,
    /// Write one row per point and law, every metric, to this CSV file.
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
    /// Plot the metric (line per law for one axis, heatmap per law for
    /// two), on the GPU (the feature `app`).
    #[arg(long, value_name = "FILE")]
    png: Option<PathBuf>,
    /// Log each point's metrics to a rerun recording, as series over the
    /// sweep (the feature `record`).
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

/// `circumnav merge` arguments.
#[derive(clap::Args)]
pub(super) struct MergeArgs {
    /// Shard CSVs written by `circumnav sweep --shard i/n --csv`.
    #[arg(required = true)]
    inputs: Vec<PathBuf>,
    /// The merged CSV.
    #[arg(long, short, value_name = "FILE")]
    output: PathBuf,
}

/// Runs `circumnav sweep`: every input checked and every output opened
/// before the first point flies.
pub(super) fn sweep(args: SweepArgs) -> Result<(), Failure> {
    #[cfg(not(feature = "app"))]
    if args.png.is_some() {
        return Err(super::without("app", "--png draws the plot on the GPU"));
    }
    #[cfg(not(feature = "record"))]
    if args.rrd.is_some() {
        return Err(super::without(
            "record",
            "--rrd records for the rerun viewer",
        ));
    }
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
    let csv = super::open_output(args.csv.as_ref(), "CSV")?;
    #[cfg(feature = "app")]
    let png = super::open_output(args.png.as_ref(), "PNG")?;
    #[cfg(feature = "record")]
    let rrd = super::open_output(args.rrd.as_ref(), "recording")?;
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
    #[cfg(feature = "app")]
    if let Some(f) = png {
        let image = sweep::plot::render(&s, &results, &metric)?;
        crate::picture::png::write_png(&image, f).context("writing the PNG")?;
    }
    #[cfg(feature = "record")]
    if let Some(f) = rrd {
        crate::record::sweep_series::log_sweep(&s, &results, f)?;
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

/// Runs `circumnav merge`.
pub(super) fn merge(args: MergeArgs) -> Result<(), Failure> {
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
    let mut out = AtomicFile::create(&args.output)
        .with_context(|| format!("cannot write the merged CSV file {}", args.output.display()))
        .map_err(Failure::input)?;
    let merged = sweep::merge_csv(&inputs).map_err(Failure::input)?;
    out.write_all(merged.as_bytes())?;
    out.commit().context("writing the merged CSV")?;
    Ok(())
}
