//! Issue 21's speed figures, printed:
//! - the whole `circumnav tune` process for 2 parameters and 200 flights of
//!   `seed-pulse` (no PNG), target ≤ 0.5 s on two cores: the binary next to
//!   this example (`target/release/circumnav`), run in rounds, wall time
//!   from spawn to exit;
//! - the scheduled and blended laws' field per point against
//!   gvf-normalized's, target ≤ 2×: one million random points in f64 on
//!   rayon's pool (`field::bulk`), the scheduled gains a two-knot G and H
//!   schedule, alternating the laws in each round; and the same laws point
//!   by point through `GuidanceLaw::law_vector` (the path a flight takes)
//!   on one thread.
//!
//! ```text
//! cargo build --release && cargo run --release --example tune_speed -- [--rounds R]
//! ```
//! Figures are medians over rounds with the min–max spread. Other work on
//! the machine slows both; say what else ran when you report a figure.

use std::process::Command;
use std::time::Instant;

use anyhow::{Context as _, bail};
use circumnav::choice::Choice as _;
use circumnav::field::bulk::BulkSpec;
use circumnav::field::schedule::Schedule;
use circumnav::field::{FieldConfig, GuidanceParams, LawKind, Part, TargetState};
use glam::DVec2;

const N: usize = 1_000_000;

fn median_spread(v: &[f64]) -> (f64, f64, f64) {
    let mut v = v.to_vec();
    v.sort_by(f64::total_cmp);
    let n = v.len();
    let m = if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    };
    (m, v[0], v[n - 1])
}

fn points() -> (Vec<f64>, Vec<f64>) {
    let mut rng = circumnav::sim::SplitMix64::new(21);
    let mut u = || rng.uniform(-50.0, 50.0);
    let xs = (0..N).map(|_| u()).collect();
    let ys = (0..N).map(|_| u()).collect();
    (xs, ys)
}

fn main() -> anyhow::Result<()> {
    let mut rounds = 7usize;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--rounds" => {
                rounds = args
                    .next()
                    .context("--rounds N")?
                    .parse()
                    .context("--rounds N")?
            }
            other => bail!("unknown argument {other:?} (expected --rounds R)"),
        }
    }
    let exe = std::env::current_exe()?;
    let bin = exe
        .parent()
        .and_then(|d| d.parent())
        .map(|d| d.join("circumnav"))
        .context("where the binary is")?;
    if !bin.exists() {
        bail!(
            "{} is missing: run `cargo build --release` first",
            bin.display()
        );
    }
    let tune = [
        "tune",
        "seed-pulse",
        "--law",
        "gvf-sum",
        "--param",
        "guidance.g",
        "--param",
        "guidance.h",
        "--objective",
        "steady_rms_error + 0.01 * steady_turn_rate_sign_flips_per_s",
        "--evaluations",
        "200",
    ];
    let mut walls = Vec::new();
    for r in 0..rounds {
        let t = Instant::now();
        let out = Command::new(&bin).args(tune).output()?;
        let s = t.elapsed().as_secs_f64();
        if !out.status.success() {
            bail!("tune failed: {}", String::from_utf8_lossy(&out.stderr));
        }
        println!("round {r}: tune 2 params × 200 flights of seed-pulse, whole process {s:.3} s");
        walls.push(s);
    }
    let (m, lo, hi) = median_spread(&walls);
    println!(
        "tune (2 parameters, 200 flights, seed-pulse, no PNG): median {m:.3} s (min {lo:.3}, max {hi:.3}) on {} threads [target ≤ 0.5 s]: {}",
        std::thread::available_parallelism().map_or(1, |n| n.get()),
        if m <= 0.5 { "met" } else { "NOT met" }
    );

    let schedule = Schedule::new(&[[0.0, 2.0], [3.0, 0.5]]).context("knots")?;
    let plain = GuidanceParams {
        standoff_radius: Some(20.0),
        ..Default::default()
    };
    let scheduled = GuidanceParams {
        g_schedule: schedule,
        h_schedule: schedule,
        ..plain
    };
    let config = |g: GuidanceParams| FieldConfig {
        guidance: g,
        vehicle_speed: 1.0,
        ..Default::default()
    };
    let (c_plain, c_sched) = (config(plain), config(scheduled));
    let target = TargetState {
        position: DVec2::new(1.0, 2.0),
        velocity: DVec2::new(1.0, 0.5),
    };
    let cases: [(&str, LawKind, &FieldConfig); 5] = [
        ("gvf-normalized", LawKind::GvfNormalized, &c_plain),
        ("gvf-normalized scheduled", LawKind::GvfNormalized, &c_sched),
        ("gvf-sum scheduled", LawKind::GvfSum, &c_sched),
        ("gvf-blend", LawKind::GvfBlend, &c_plain),
        ("gvf-blend scheduled", LawKind::GvfBlend, &c_sched),
    ];
    let (xs, ys) = points();
    let (mut ox, mut oy) = (vec![0.0f64; N], vec![0.0f64; N]);
    let mut times = vec![Vec::new(); cases.len()];
    for _ in 0..rounds {
        for (i, (_, law, c)) in cases.iter().enumerate() {
            let spec = BulkSpec {
                config: c,
                target,
                law: law.law(),
                part: Part::Law,
            };
            spec.eval_par(&xs, &ys, &mut ox, &mut oy)?;
            let t = Instant::now();
            for _ in 0..3 {
                spec.eval_par(&xs, &ys, &mut ox, &mut oy)?;
            }
            times[i].push(t.elapsed().as_secs_f64() / 3.0 / N as f64 * 1e9);
        }
    }
    // The same laws point by point through `GuidanceLaw::law_vector` on
    // one thread (the scalar path every flight takes), on the first 200 000
    // points.
    let m = 200_000;
    let mut scalar = vec![Vec::new(); cases.len()];
    for _ in 0..rounds {
        for (i, (_, law, c)) in cases.iter().enumerate() {
            let l = law.law();
            let t = Instant::now();
            let mut sum = DVec2::ZERO;
            for k in 0..m {
                sum += l.law_vector(c, &target, DVec2::new(xs[k], ys[k])).vector;
            }
            std::hint::black_box(sum);
            scalar[i].push(t.elapsed().as_secs_f64() / m as f64 * 1e9);
        }
    }
    let (base, _, _) = median_spread(&scalar[0]);
    for ((name, law, _), t) in cases.iter().zip(&scalar) {
        let (m, lo, hi) = median_spread(t);
        println!(
            "law_vector {name:21} ({}): {m:6.2} ns/point (min {lo:.2}, max {hi:.2}), {:.2}× gvf-normalized, one thread, point by point [target ≤ 2×]",
            law.name(),
            m / base
        );
    }
    let (base, _, _) = median_spread(&times[0]);
    for ((name, law, _), t) in cases.iter().zip(&times) {
        let (m, lo, hi) = median_spread(t);
        println!(
            "bulk field {name:21} ({}): {m:6.2} ns/point (min {lo:.2}, max {hi:.2}), {:.2}× gvf-normalized, f64 batch on rayon's pool [target ≤ 2×]",
            law.name(),
            m / base
        );
    }
    Ok(())
}
