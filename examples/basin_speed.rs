//! Measures the batch flights' speed (maths §11.1) against `World`'s, in one
//! run, and prints the ratios:
//!
//! `cargo run --release --example basin_speed [STARTS]`
//!
//! - batch f32, gvf-normalized, bang-bang, seed-pulse's moving target, no
//!   obstacles, every vehicle flown all of its 3000 steps: vehicle-steps/s
//!   on all cores and on one;
//! - the same in f64 (the world's own arithmetic) on one core;
//! - `World` flying gvf-normalized alone on one core;
//! - the basin `seed-pulse --law gvf-normalized --grid 64 --headings 8`
//!   (f32) in this process;
//! - off the circle (issue 18: within 10× of seed-pulse's f32 cost per
//!   vehicle-step): figure8 (both laws), ellipse-convoy (its laws) and the
//!   typed expression of `docs/scenarios/expression.toml`, each law's
//!   batch over the starts of `--grid 16 --headings 8` flown all of its
//!   steps on all cores (vehicle-steps/s and the cost per vehicle-step
//!   against seed-pulse's), then that basin (stopping at final verdicts)
//!   timed, with its verdicts compared start by start with the same fast
//!   path projecting at every sample (the fast path before the distance
//!   bounds) and with the world's f64 arithmetic;
//! - the singular-point search of a 64² view (issue 18: ≤ 2 ms for
//!   gvf-sum, gvf-normalized and lyapunov on seed-pulse, ≤ 20 ms for
//!   gvf-parametric), the best of five, for each law's `law` part (and
//!   gvf-parametric on figure8 too).

use std::time::Instant;

use circumnav::field::LawKind;
use circumnav::sim::World;
use circumnav::sim::basin::{self, BasinGrid};
use circumnav::sim::batch::{BatchSetup, FlyOptions, Precision, Start};
use glam::DVec2;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let n: usize = std::env::args()
        .nth(1)
        .map(|a| a.parse())
        .transpose()?
        .unwrap_or(32_768);
    let scenario = circumnav::presets::load_scenario("seed-pulse")?.scenario;
    let steps = scenario.steps();
    let setup = BatchSetup::new(&scenario, LawKind::GvfNormalized)?;
    let starts: Vec<Start> = (0..n)
        .map(|i| {
            let a = i as f64 * 0.618_033_988_75 * std::f64::consts::TAU;
            let r = 2.0 + 10.0 * ((i as f64 * 0.754_877_666) % 1.0);
            Start {
                position: DVec2::new(r * a.cos(), r * a.sin()),
                heading_rad: (i as f64 * 2.399_963) % std::f64::consts::TAU,
            }
        })
        .collect();
    let opts = |precision| FlyOptions {
        steps: None,
        stop_when_final: false,
        precision,
    };
    let rate = |threads: usize,
                precision: Precision,
                count: usize|
     -> Result<f64, Box<dyn std::error::Error>> {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()?;
        let s = &starts[..count];
        // One warm-up, then the best of three.
        let mut best = f64::INFINITY;
        for round in 0..4 {
            let t = Instant::now();
            let out = pool.install(|| setup.fly(s, &opts(precision), None, None))?;
            let dt = t.elapsed().as_secs_f64();
            assert_eq!(out.len(), count);
            if round > 0 {
                best = best.min(dt);
            }
        }
        Ok((count as f64 * steps as f64) / best)
    };
    let cores = std::thread::available_parallelism().map_or(1, |c| c.get());
    let all = rate(cores, Precision::F32, n)?;
    let one = rate(1, Precision::F32, n)?;
    let f64_one = rate(1, Precision::F64, n.min(1024))?;
    // The world: gvf-normalized alone, one core.
    let mut one_law = scenario.clone();
    one_law.laws = vec![LawKind::GvfNormalized];
    let mut best = f64::INFINITY;
    for round in 0..6 {
        let t = Instant::now();
        let mut w = World::new(&one_law);
        w.run_to_end();
        let dt = t.elapsed().as_secs_f64();
        if round > 0 {
            best = best.min(dt);
        }
    }
    let world = steps as f64 / best;
    let grid = BasinGrid::new(BasinGrid::default_extent(&scenario), 64, 8)?;
    let t = Instant::now();
    let b = basin::compute(
        &scenario,
        &[LawKind::GvfNormalized],
        &grid,
        Precision::F32,
        None,
        None,
    )?;
    let basin_s = t.elapsed().as_secs_f64();
    println!("cores: {cores}; {n} vehicles × {steps} steps, seed-pulse, gvf-normalized, bang-bang");
    println!(
        "batch f32, {cores} threads: {:.1} M vehicle-steps/s",
        all / 1e6
    );
    println!("batch f32, 1 thread:  {:.1} M vehicle-steps/s", one / 1e6);
    println!(
        "batch f64, 1 thread:  {:.1} M vehicle-steps/s",
        f64_one / 1e6
    );
    println!("World, 1 thread:      {:.2} M vehicle-steps/s", world / 1e6);
    println!("batch f32 / World per core: {:.1}×", one / world);
    println!("batch f64 / World per core: {:.1}×", f64_one / world);
    println!(
        "basin seed-pulse gvf-normalized grid 64 × 8 headings (f32, stops at final verdicts): {:.3} s, converged {:.1} %",
        basin_s,
        100.0 * b[0].converged_fraction()
    );
    off_circle(all, cores)?;
    singular_search()?;
    Ok(())
}

/// The singular-point search of a 64² view over the default extent, at the
/// target's state at t = 0: the best of five runs.
fn singular_search() -> Result<(), Box<dyn std::error::Error>> {
    use circumnav::field::Part;
    use circumnav::field::singular::{self, SearchGrid};
    let cases = [
        ("seed-pulse", LawKind::GvfSum),
        ("seed-pulse", LawKind::GvfNormalized),
        ("seed-pulse", LawKind::Lyapunov),
        ("seed-pulse", LawKind::GvfParametric),
        ("figure8", LawKind::GvfParametric),
        ("figure8", LawKind::GvfNormalized),
    ];
    for (name, law) in cases {
        let s = circumnav::presets::load_scenario(name)?.scenario;
        let config = s.field_config();
        let target = circumnav::sim::TargetTrack::new(&s.target).state_at(0.0);
        let grid = SearchGrid {
            extent: BasinGrid::default_extent(&s),
            cells: 64,
        };
        let mut best = f64::INFINITY;
        let mut found = 0;
        for _ in 0..5 {
            let t = Instant::now();
            found = singular::find_in(&config, law.law(), Part::Law, &target, &grid).len();
            best = best.min(t.elapsed().as_secs_f64());
        }
        println!(
            "singular search {name} {law} law, 64² view: {:.2} ms, {found} points",
            best * 1e3
        );
    }
    Ok(())
}

/// Off the circle: each law's rate and basin against seed-pulse's f32 rate
/// `circle_rate` on `cores` threads.
fn off_circle(circle_rate: f64, cores: usize) -> Result<(), Box<dyn std::error::Error>> {
    let here = env!("CARGO_MANIFEST_DIR");
    let expression = format!("{here}/docs/scenarios/expression.toml");
    for name in ["figure8", "ellipse-convoy", expression.as_str()] {
        let scenario = circumnav::presets::load_scenario(name)?.scenario;
        let grid = BasinGrid::new(BasinGrid::default_extent(&scenario), 16, 8)?;
        let starts = grid.starts();
        for &law in &scenario.laws {
            let mut setup = BatchSetup::new(&scenario, law)?;
            let steps = setup.steps();
            let all_steps = FlyOptions {
                steps: None,
                stop_when_final: false,
                precision: Precision::F32,
            };
            let t = Instant::now();
            setup.fly(&starts, &all_steps, None, None)?;
            let rate = (starts.len() as f64 * steps as f64) / t.elapsed().as_secs_f64();
            let basin_opts = FlyOptions {
                stop_when_final: true,
                ..all_steps
            };
            let t = Instant::now();
            let fast = setup.fly(&starts, &basin_opts, None, None)?;
            let basin_s = t.elapsed().as_secs_f64();
            setup.set_exact_every_sample(true);
            let t = Instant::now();
            let exact = setup.fly(&starts, &basin_opts, None, None)?;
            let exact_s = t.elapsed().as_secs_f64();
            let t = Instant::now();
            let world = setup.fly(
                &starts,
                &FlyOptions {
                    precision: Precision::F64,
                    ..basin_opts
                },
                None,
                None,
            )?;
            let world_s = t.elapsed().as_secs_f64();
            let as_basin = |outcomes| basin::Basin {
                law,
                grid,
                outcomes,
            };
            let (fast, exact, world) = (as_basin(fast), as_basin(exact), as_basin(world));
            let (same, times) = basin::agreement(&fast, &exact, 1e-9);
            let (same64, times64) = basin::agreement(&fast, &world, scenario.dt_s);
            println!(
                "{} {law}: batch f32 path, {cores} threads: {:.1} M vehicle-steps/s, {:.1}× \
                 seed-pulse's cost per vehicle-step; basin grid 16 × 8: {basin_s:.3} s \
                 (projecting every sample: {exact_s:.3} s; f64: {world_s:.3} s); verdicts as projecting every \
                 sample {:.2} %, times {}; as the world's f64 {:.2} %, times within dt {}; \
                 converged {:.1} %",
                scenario.name,
                rate / 1e6,
                circle_rate / rate,
                100.0 * same,
                percent(times),
                100.0 * same64,
                percent(times64),
                100.0 * fast.converged_fraction()
            );
        }
    }
    Ok(())
}

/// A share as a percentage, or what its absence means.
fn percent(share: Option<f64>) -> String {
    share.map_or_else(
        || "— (no start converged in either)".to_owned(),
        |s| format!("{:.2} %", 100.0 * s),
    )
}
