//! The issue 11 speed figures for paths, as ratios measured in one sitting:
//! - batch field evaluation on one million random points, the built-in
//!   ellipse beside the same φ typed as an expression (target: typed ≤ 10×
//!   built-in; a tree-walking interpreter is about 130×), f32 and f64;
//! - the app's 64×64 quiver of the typed ellipse, one thread (target:
//!   under 2 ms of CPU per frame);
//! - for scale, exmex's own evaluator (`FlatEx::eval`, φ alone, no
//!   gradient) on the same points, one thread.
//!
//! ```text
//! cargo run --release --example path_speed -- [--rounds R]
//! ```
//! Rounds alternate the built-in and the typed path, so drift hits both
//! alike; figures are medians over rounds with the min–max spread.

use circumnav::choice::Choice as _;
use std::time::Instant;

use exmex::Express;

use circumnav::field::path::{Expression, Path, PathBulkSpec, PathFloat, PathLaw, Shape};
use circumnav::field::{FieldConfig, GuidanceParams, Part, TargetState};
use glam::DVec2;

const N: usize = 1_000_000;
const CALLS: usize = 10;

fn median_spread(v: &mut [f64]) -> (f64, f64, f64) {
    v.sort_by(f64::total_cmp);
    let m = if v.len() % 2 == 1 {
        v[v.len() / 2]
    } else {
        0.5 * (v[v.len() / 2 - 1] + v[v.len() / 2])
    };
    (m, v[0], v[v.len() - 1])
}

/// Seconds per call over a short burst after a warm-up.
fn time_calls(calls: usize, mut f: impl FnMut()) -> f64 {
    f();
    let t = Instant::now();
    for _ in 0..calls {
        f();
    }
    t.elapsed().as_secs_f64() / calls as f64
}

struct Case<T> {
    xs: Vec<T>,
    ys: Vec<T>,
    ox: Vec<T>,
    oy: Vec<T>,
}

fn case<T: PathFloat>(xs: &[f64], ys: &[f64]) -> Case<T> {
    Case {
        xs: xs.iter().map(|&v| T::from_f64(v)).collect(),
        ys: ys.iter().map(|&v| T::from_f64(v)).collect(),
        ox: vec![T::ZERO; xs.len()],
        oy: vec![T::ZERO; xs.len()],
    }
}

fn run<T: PathFloat>(spec: &PathBulkSpec, c: &mut Case<T>, par: bool) {
    let r = if par {
        spec.eval_par(&c.xs, &c.ys, &mut c.ox, &mut c.oy)
    } else {
        spec.eval(&c.xs, &c.ys, &mut c.ox, &mut c.oy)
    };
    if let Err(e) = r {
        eprintln!("{e}");
        std::process::exit(2);
    }
}

fn main() {
    let mut rounds = 7;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match (a.as_str(), args.next().and_then(|v| v.parse().ok())) {
            ("--rounds", Some(r)) if r > 0 => rounds = r,
            _ => {
                eprintln!("usage: path_speed [--rounds R]");
                std::process::exit(2);
            }
        }
    }
    let mut s = 1u64;
    let mut u = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((s >> 40) as f64 / (1u64 << 24) as f64) * 100.0 - 50.0
    };
    let xs: Vec<f64> = (0..N).map(|_| u()).collect();
    let ys: Vec<f64> = (0..N).map(|_| u()).collect();
    let config = FieldConfig {
        guidance: GuidanceParams::default(),
        vehicle_speed: 1.0,
        ..Default::default()
    };
    let target = TargetState {
        position: DVec2::new(1.0, 2.0),
        velocity: DVec2::new(1.0, 0.5),
    };
    let psi = 0.3;
    let builtin = Path::new(Shape::Ellipse { a: 45.0, b: 15.0 }, psi).expect("valid");
    let text = "45*15*((x/45)^2 + (y/15)^2 - 1)";
    let expr = Expression::parse(text).expect("parses");
    println!("typed: {text} ({} tape instructions)", expr.tape_len());
    let typed = Path::new(Shape::Expression(expr), psi).expect("valid");
    let mut f32s = case::<f32>(&xs, &ys);
    let mut f64s = case::<f64>(&xs, &ys);
    let (qx, qy): (Vec<f64>, Vec<f64>) = (0..64 * 64)
        .map(|i| ((i % 64) as f64 * 2.0 - 63.0, (i / 64) as f64 * 0.8 - 25.2))
        .unzip();
    let mut quiver = case::<f32>(&qx, &qy);
    println!(
        "{} rounds, 1M points, {} threads",
        rounds,
        rayon::current_num_threads()
    );
    for (law, part) in [
        (PathLaw::GvfSum, Part::Law),
        (PathLaw::GvfSum, Part::Total),
        (PathLaw::GvfNormalized, Part::Law),
        (PathLaw::GvfNormalized, Part::Total),
    ] {
        let spec = |path| PathBulkSpec {
            config: &config,
            target,
            path,
            geometry: None,
            law,
            part,
        };
        let (a, b) = (spec(&builtin), spec(&typed));
        let mut rows: Vec<(&str, Vec<f64>, Vec<f64>)> = vec![
            ("f32 parallel", vec![], vec![]),
            ("f64 parallel", vec![], vec![]),
            ("f32 one thread", vec![], vec![]),
            ("quiver 64x64 f32 one thread", vec![], vec![]),
        ];
        for _ in 0..rounds {
            rows[0]
                .1
                .push(time_calls(CALLS, || run(&a, &mut f32s, true)));
            rows[0]
                .2
                .push(time_calls(CALLS, || run(&b, &mut f32s, true)));
            rows[1]
                .1
                .push(time_calls(CALLS, || run(&a, &mut f64s, true)));
            rows[1]
                .2
                .push(time_calls(CALLS, || run(&b, &mut f64s, true)));
            rows[2]
                .1
                .push(time_calls(CALLS / 2, || run(&a, &mut f32s, false)));
            rows[2]
                .2
                .push(time_calls(CALLS / 2, || run(&b, &mut f32s, false)));
            rows[3]
                .1
                .push(time_calls(200, || run(&a, &mut quiver, false)));
            rows[3]
                .2
                .push(time_calls(200, || run(&b, &mut quiver, false)));
        }
        println!("{}/{}:", law.name(), part.name());
        if law == PathLaw::GvfSum && part == Part::Law {
            let flat = exmex::parse::<f64>(text).expect("parses");
            let mut sink = 0.0;
            let mut ex: Vec<f64> = (0..rounds)
                .map(|_| {
                    time_calls(1, || {
                        for i in 0..N {
                            let (c, s) = (psi.cos(), psi.sin());
                            let (dx, dy) = (xs[i] - 1.0, ys[i] - 2.0);
                            sink += flat
                                .eval(&[c * dx + s * dy, c * dy - s * dx])
                                .unwrap_or(0.0);
                        }
                    })
                })
                .collect();
            let (m, lo, hi) = median_spread(&mut ex);
            let (mb, _, _) = median_spread(&mut rows[2].1.clone());
            println!(
                "  exmex FlatEx::eval, φ only, f64, one thread: {:.1} ms [{:.1}–{:.1}] ({:.0}× the built-in's whole field in f32, one thread; checksum {sink:.3e})",
                m * 1e3,
                lo * 1e3,
                hi * 1e3,
                m / mb
            );
        }
        for (name, built, typ) in &mut rows {
            let ratios: Vec<f64> = built.iter().zip(typ.iter()).map(|(x, y)| y / x).collect();
            let (mb, _, _) = median_spread(built);
            let (mt, _, _) = median_spread(typ);
            let (mr, lo, hi) = median_spread(&mut ratios.clone());
            let unit = if name.starts_with("quiver") {
                (1e6, "µs")
            } else {
                (1e3, "ms")
            };
            println!(
                "  {name:28} built-in {:8.2} {u}  typed {:8.2} {u}  typed/built-in {mr:5.2}× [{lo:.2}–{hi:.2}]",
                mb * unit.0,
                mt * unit.0,
                u = unit.1
            );
        }
    }
}
