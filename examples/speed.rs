//! The guidance core's speed figures, as ratios measured in one sitting
//! (issue targets in brackets):
//! - batch field evaluation, f32, one million random points, every law,
//!   against a plain parallel copy of the same bytes (the memory-bandwidth
//!   bound; gvf-sum ≥ 85 %) and against the project's numpy baseline
//!   (`bench/baselines/numpy_field_bench.py`, gvf-sum ≥ 12×);
//! - a 300 s `seed-pulse` run of all three laws (< 5 ms).
//!
//! ```text
//! cargo run --release --example speed -- [--rounds R] [--python PATH] [--baseline FILE]
//! ```
//! The Python defaults to `$CIRCUMNAV_VENV/bin/python` when that is set (as
//! `scripts/test.sh` sets it), else the clone's `.venv/bin/python`; the
//! baseline to the clone's `bench/baselines/numpy_field_bench.py`, wherever
//! the example is run from.
//!
//! Rounds alternate the copy, each law and numpy, so drift hits all alike;
//! figures are medians over rounds with the min–max spread. Both cores are
//! used by the Rust side (rayon, one task per 16 K points); numpy runs on one.

use circumnav::choice::Choice as _;
use std::path::PathBuf;
use std::process::Command;
use std::time::Instant;

use circumnav::field::bulk::{BulkSpec, copy_par};
use circumnav::field::{FieldConfig, GuidanceParams, LawKind, Part, TargetState};
use circumnav::sim::World;
use glam::DVec2;

const CALLS: usize = 20;

fn median_spread(v: &mut [f64]) -> (f64, f64, f64) {
    v.sort_by(f64::total_cmp);
    let m = if v.len() % 2 == 1 {
        v[v.len() / 2]
    } else {
        0.5 * (v[v.len() / 2 - 1] + v[v.len() / 2])
    };
    (m, v[0], v[v.len() - 1])
}

/// Seconds per call, best of a short burst after a warm-up.
fn time_calls(mut f: impl FnMut()) -> f64 {
    f();
    let t = Instant::now();
    for _ in 0..CALLS {
        f();
    }
    t.elapsed().as_secs_f64() / CALLS as f64
}

fn numpy_rate(python: &str, script: &PathBuf, n: usize) -> Option<f64> {
    let out = Command::new(python)
        .arg(script)
        .arg(n.to_string())
        .output()
        .ok()?;
    if !out.status.success() {
        eprintln!(
            "numpy baseline failed: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        return None;
    }
    // "numpy gvf-sum: 123.4 M evaluations/s (n=1000000)"
    let text = String::from_utf8_lossy(&out.stdout);
    let v = text
        .split(':')
        .nth(1)?
        .split_whitespace()
        .next()?
        .parse::<f64>()
        .ok()?;
    Some(v * 1e6)
}

fn main() -> anyhow::Result<()> {
    let mut rounds = 7;
    let mut n: usize = 1_000_000;
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let mut python = std::env::var_os("CIRCUMNAV_VENV")
        .map_or_else(|| root.join(".venv"), PathBuf::from)
        .join("bin/python");
    let mut baseline = root.join("bench/baselines/numpy_field_bench.py");
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut value = || {
            args.next()
                .ok_or_else(|| anyhow::anyhow!("{a} needs a value"))
        };
        match a.as_str() {
            "--rounds" => rounds = value()?.parse()?,
            "--points" => n = value()?.parse()?,
            "--python" => python = value()?.into(),
            "--baseline" => baseline = value()?.into(),
            other => anyhow::bail!("unknown argument {other}"),
        }
    }
    let have_numpy = python.exists() && baseline.exists();
    if !have_numpy {
        eprintln!(
            "note: no numpy baseline ({} or {} missing; scripts/test.sh makes the venv)",
            python.display(),
            baseline.display()
        );
    }

    // The baseline's own numbers: r = 20, target at (1, 2) moving (1, 0.5).
    let config = FieldConfig {
        guidance: GuidanceParams {
            standoff_radius: Some(20.0),
            ..Default::default()
        },
        vehicle_speed: 1.0,
        ..Default::default()
    };
    let target = TargetState {
        position: DVec2::new(1.0, 2.0),
        velocity: DVec2::new(1.0, 0.5),
    };
    // Uniform in [-50, 50]², from a fixed seed.
    let mut state = 1u64;
    let mut uniform = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((state >> 40) as f32 / (1u64 << 24) as f32) * 100.0 - 50.0
    };
    let xs: Vec<f32> = (0..n).map(|_| uniform()).collect();
    let ys: Vec<f32> = (0..n).map(|_| uniform()).collect();
    let (mut ox, mut oy) = (vec![0.0f32; n], vec![0.0f32; n]);

    let threads = rayon::current_num_threads();
    let mut copy = Vec::new();
    let mut laws: Vec<Vec<f64>> = vec![Vec::new(); 3];
    let mut numpy = Vec::new();
    let mut sim = Vec::new();
    let seed_pulse = circumnav::presets::load_scenario("seed-pulse")?.scenario;
    for _ in 0..rounds {
        copy.push(n as f64 / time_calls(|| copy_par(&xs, &ys, &mut ox, &mut oy)));
        for (i, law) in LawKind::ALL.iter().copied().enumerate() {
            let spec = BulkSpec {
                config: &config,
                target,
                law: law.law(),
                part: Part::Law,
            };
            laws[i].push(
                n as f64
                    / time_calls(|| {
                        let _ = spec.eval_par(&xs, &ys, &mut ox, &mut oy);
                    }),
            );
        }
        if have_numpy {
            numpy.extend(numpy_rate(&python.to_string_lossy(), &baseline, n));
        }
        sim.push(time_calls(|| {
            let mut w = World::new(&seed_pulse);
            w.run_to_end();
            std::hint::black_box(w.metrics());
        }));
    }

    println!(
        "circumnav speed: {rounds} alternated rounds, median [min–max]; rust on {threads} threads"
    );
    println!("field evaluation, f32, {n} random points, 16 bytes moved per point:");
    let (c, c0, c1) = median_spread(&mut copy);
    let gbs = |rate: f64| rate * 16.0 / 1e9;
    println!(
        "  {:15} {:8.1} M/s [{:.1}–{:.1}]  ({:.1} GB/s: the bandwidth bound)",
        "copy",
        c / 1e6,
        c0 / 1e6,
        c1 / 1e6,
        gbs(c)
    );
    let np = (!numpy.is_empty()).then(|| median_spread(&mut numpy));
    for (law, rates) in LawKind::ALL.iter().copied().zip(&mut laws) {
        let (m, lo, hi) = median_spread(rates);
        let vs_numpy = np.map_or(String::new(), |(n, _, _)| format!(", {:.1}× numpy", m / n));
        println!(
            "  {:15} {:8.1} M/s [{:.1}–{:.1}]  {:5.1} % of the bound{vs_numpy}",
            law.name(),
            m / 1e6,
            lo / 1e6,
            hi / 1e6,
            100.0 * m / c
        );
    }
    if let Some((n, lo, hi)) = np {
        println!(
            "  {:15} {:8.1} M/s [{:.1}–{:.1}]  (gvf-sum, one thread)",
            "numpy",
            n / 1e6,
            lo / 1e6,
            hi / 1e6
        );
    }
    let (s, s0, s1) = median_spread(&mut sim);
    println!(
        "seed-pulse, 300 s, 3 laws (9000 vehicle steps with metrics): {:.3} ms [{:.3}–{:.3}]",
        s * 1e3,
        s0 * 1e3,
        s1 * 1e3
    );
    Ok(())
}
