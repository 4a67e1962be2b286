//! The Rust side of the Python package's benchmark (`python/bench/bench.py`
//! runs it and prints both side by side): the same evaluator and the same
//! run that `circumnav.field` and `circumnav.run` call, timed in-process.
//!
//! ```text
//! cargo run --release --example python_compare -- SCENARIO [--points N] [--run SCENARIO]
//! ```
//! For every law that flies SCENARIO's path and both dtypes it prints
//! `field LAW f32|f64 SECONDS` (the best of 10 calls of
//! `BulkSpec::eval_par` on N points drawn uniformly from [−50, 50]², the
//! target where the scenario has it at t = 0), then `run NAME SECONDS`:
//! the best of 20 whole runs of `--run` (default `seed-pulse`) as
//! `circumnav run` flies them.

use std::sync::atomic::AtomicBool;
use std::time::Instant;

use anyhow::Context as _;
use circumnav::choice::Choice as _;
use circumnav::field::bulk::BulkSpec;
use circumnav::field::path::PathFloat;
use circumnav::field::{LawKind, Part};
use circumnav::presets::load_scenario;
use circumnav::sim::{SplitMix64, TargetTrack, World};

/// The best of `calls` timed calls after one untimed one.
fn best(calls: usize, mut f: impl FnMut()) -> f64 {
    f();
    (0..calls)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min)
}

fn field<T: PathFloat + Default + Send + Sync>(
    spec: &BulkSpec<'_>,
    xs: &[f64],
    ys: &[f64],
) -> anyhow::Result<f64> {
    let xs: Vec<T> = xs.iter().map(|&v| T::from_f64(v)).collect();
    let ys: Vec<T> = ys.iter().map(|&v| T::from_f64(v)).collect();
    let (mut ox, mut oy) = (vec![T::default(); xs.len()], vec![T::default(); xs.len()]);
    spec.eval_par(&xs, &ys, &mut ox, &mut oy)?;
    Ok(best(10, || {
        // Checked above: the same call cannot fail now.
        let _ = spec.eval_par(&xs, &ys, &mut ox, &mut oy);
    }))
}

fn main() -> anyhow::Result<()> {
    let mut n: usize = 1_000_000;
    let mut scenario = None;
    let mut run = "seed-pulse".to_owned();
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut value = || args.next().with_context(|| format!("{a} needs a value"));
        match a.as_str() {
            "--points" => n = value()?.parse()?,
            "--run" => run = value()?,
            other if scenario.is_none() && !other.starts_with("--") => {
                scenario = Some(other.to_owned());
            }
            other => anyhow::bail!("unknown argument {other}"),
        }
    }
    let scenario = scenario.context("usage: python_compare SCENARIO [--points N] [--run S]")?;
    let s = load_scenario(&scenario)?.scenario;
    let config = s.field_config();
    let target = TargetTrack::new(&s.target).state_at(0.0);
    let mut rng = SplitMix64::new(1);
    let mut uniform = || rng.uniform(-50.0, 50.0);
    let xs: Vec<f64> = (0..n).map(|_| uniform()).collect();
    let ys: Vec<f64> = (0..n).map(|_| uniform()).collect();
    for &law in LawKind::ALL {
        if !law.flies(s.path.kind()) {
            continue;
        }
        let spec = BulkSpec {
            config: &config,
            target,
            law: law.law(),
            part: Part::Total,
        };
        println!(
            "field {} f32 {:.6e}",
            law.name(),
            field::<f32>(&spec, &xs, &ys)?
        );
        println!(
            "field {} f64 {:.6e}",
            law.name(),
            field::<f64>(&spec, &xs, &ys)?
        );
    }
    let r = load_scenario(&run)?.scenario;
    let never = AtomicBool::new(false);
    let threads = std::thread::available_parallelism()
        .map_or(1, usize::from)
        .clamp(1, r.laws.len().max(1));
    let t = best(20, || {
        let mut w = World::new(&r);
        w.run_parallel(threads, &never, &mut |_, _| {});
        std::hint::black_box(circumnav::report::RunReport::new(&w).to_json());
    });
    println!("run {run} {t:.6e}");
    Ok(())
}
