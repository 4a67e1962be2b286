//! Measures the ghost flights' cost (issue 18: advancing 10,000 ghosts on
//! seed-pulse, gvf-normalized, by one simulated second and preparing their
//! trails ≤ 4 ms of the app's CPU time, the driver's work excluded):
//!
//! `cargo run --release --example ghost_speed [GHOSTS]`
//!
//! Prints, per simulated second (the best of 20 after a warm-up): the
//! steps' wall time and process CPU time (all cores), the trails' scene
//! items (what the app's world view builds each frame) and, with the `app`
//! feature, their conversion to the GPU line records; then the steps on
//! one thread. `RAYON_NUM_THREADS=1` runs everything on one.

use std::time::Instant;

use circumnav::field::{LawKind, TargetState};
use circumnav::picture::scene::Scene;
use circumnav::sim::ghosts::{GhostLaw, Ghosts};

/// The process's CPU time (user + system), seconds.
fn cpu_s() -> f64 {
    // /proc/self/stat fields 14 and 15: utime and stime, in clock ticks.
    let Ok(stat) = std::fs::read_to_string("/proc/self/stat") else {
        return f64::NAN;
    };
    let after = stat.rsplit(')').next().unwrap_or("");
    let f: Vec<&str> = after.split_whitespace().collect();
    let ticks = |i: usize| {
        f.get(i)
            .and_then(|v| v.parse::<f64>().ok())
            .unwrap_or(f64::NAN)
    };
    // After the ')' the state is field 3, so utime (14) is index 11.
    (ticks(11) + ticks(12)) / 100.0
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let n: usize = std::env::args()
        .nth(1)
        .map(|a| a.parse())
        .transpose()?
        .unwrap_or(10_000);
    let s = circumnav::presets::preset("seed-pulse").ok_or("no seed-pulse")??;
    let steps_per_s = (1.0 / s.dt_s).round() as usize;
    let track = circumnav::sim::TargetTrack::new(&s.target);
    let extent = circumnav::sim::basin::BasinGrid::default_extent(&s);
    let mut g = Ghosts::new(&s, GhostLaw::Builtin(LawKind::GvfNormalized), n, extent, 1);
    let mut t = 0.0;
    let mut second = |g: &mut Ghosts| {
        for _ in 0..steps_per_s {
            let target: TargetState = track.state_at(t);
            g.step(&target);
            t += s.dt_s;
        }
    };
    for _ in 0..5 {
        second(&mut g);
    }
    let (mut wall, mut cpu) = (f64::INFINITY, f64::INFINITY);
    let mut trails = f64::INFINITY;
    #[cfg_attr(not(feature = "app"), allow(unused_mut))]
    let mut records = f64::INFINITY;
    // Many runs for the CPU clock's 10 ms ticks: the CPU figure is the
    // total over the runs, per run.
    let runs = 200;
    let c0 = cpu_s();
    let w0 = Instant::now();
    for _ in 0..runs {
        let w = Instant::now();
        second(&mut g);
        wall = wall.min(w.elapsed().as_secs_f64());
    }
    let step_cpu = (cpu_s() - c0) / runs as f64;
    let step_wall_mean = w0.elapsed().as_secs_f64() / runs as f64;
    cpu = cpu.min(step_cpu);
    let mut segs = 0;
    let c1 = cpu_s();
    for _ in 0..runs {
        let w = Instant::now();
        let mut scene = Scene::default();
        scene.ghost_trails(&g, usize::MAX);
        trails = trails.min(w.elapsed().as_secs_f64());
        segs = scene
            .items
            .iter()
            .map(|i| {
                let mut k = 0;
                i.for_each_segment(|_, _| k += 1);
                k
            })
            .sum::<usize>();
        #[cfg(feature = "app")]
        {
            let w = Instant::now();
            let (mut lines, mut markers) = (Vec::new(), Vec::new());
            circumnav::render::renderer::scene_records(&scene, &mut lines, &mut markers);
            records = records.min(w.elapsed().as_secs_f64());
            std::hint::black_box(&lines);
        }
    }
    let prep_cpu = (cpu_s() - c1) / runs as f64;
    println!(
        "{n} ghosts, seed-pulse, gvf-normalized, {steps_per_s} steps per simulated second, \
         {} threads:",
        rayon::current_num_threads()
    );
    println!(
        "  steps:   {:.3} ms wall (best), {:.3} ms wall (mean), {:.3} ms CPU (mean over {runs})",
        wall * 1e3,
        step_wall_mean * 1e3,
        cpu * 1e3
    );
    println!(
        "  trails:  {:.3} ms scene items ({segs} segments), {:.3} ms GPU line records (best); \
         {:.3} ms CPU (mean, both)",
        trails * 1e3,
        records * 1e3,
        prep_cpu * 1e3
    );
    println!(
        "  per simulated second: {:.3} ms CPU (target ≤ 4 ms)",
        (cpu + prep_cpu) * 1e3
    );
    let pool = rayon::ThreadPoolBuilder::new().num_threads(1).build()?;
    let mut one = f64::INFINITY;
    pool.install(|| {
        for _ in 0..20 {
            let w = Instant::now();
            second(&mut g);
            one = one.min(w.elapsed().as_secs_f64());
        }
    });
    println!("  steps on one thread: {:.3} ms (best of 20)", one * 1e3);
    Ok(())
}
