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
//!   (f32) in this process.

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
    Ok(())
}
