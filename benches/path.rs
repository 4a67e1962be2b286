//! Path fields on one million random points: the built-in ellipse beside
//! the same φ typed as an expression (the target: typed ≤ 10× the
//! built-in), f32 and f64, and the gvf-parametric picture on a 64×64 grid.
//! The ratio itself, measured in one sitting, comes from
//! `cargo run --release --example path_speed`.

use circumnav::choice::Choice as _;
use circumnav::field::path::{
    Expression, ParametricGains, Path, PathBulkSpec, PathGeometry, PathLaw, Shape,
};
use circumnav::field::{FieldConfig, GuidanceParams, Part, TargetState};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use glam::DVec2;

const N: usize = 1_000_000;
const TYPED_ELLIPSE: &str = "45*15*((x/45)^2 + (y/15)^2 - 1)";

fn points() -> (Vec<f32>, Vec<f32>) {
    let mut s = 1u64;
    let mut u = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((s >> 40) as f32 / (1u64 << 24) as f32) * 100.0 - 50.0
    };
    ((0..N).map(|_| u()).collect(), (0..N).map(|_| u()).collect())
}

fn bench(c: &mut Criterion) {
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
    let typed = Path::new(
        Shape::Expression(Expression::parse(TYPED_ELLIPSE).expect("parses")),
        psi,
    )
    .expect("valid");
    let (xs, ys) = points();
    let (mut ox, mut oy) = (vec![0.0f32; N], vec![0.0f32; N]);
    let mut g = c.benchmark_group("path_1M_f32");
    g.throughput(Throughput::Elements(N as u64));
    for (law, part) in [
        (PathLaw::GvfSum, Part::Law),
        (PathLaw::GvfSum, Part::Total),
        (PathLaw::GvfNormalized, Part::Law),
    ] {
        for (name, path) in [("ellipse", &builtin), ("typed-ellipse", &typed)] {
            let spec = PathBulkSpec {
                config: &config,
                target,
                path,
                geometry: None,
                law,
                part,
            };
            g.bench_function(format!("{}/{}/{name}", law.name(), part.name()), |b| {
                b.iter(|| spec.eval_par(&xs, &ys, &mut ox, &mut oy))
            });
        }
    }
    g.finish();

    let xd: Vec<f64> = xs.iter().map(|&x| x as f64).collect();
    let yd: Vec<f64> = ys.iter().map(|&y| y as f64).collect();
    let (mut dx, mut dy) = (vec![0.0f64; N], vec![0.0f64; N]);
    let mut g = c.benchmark_group("path_1M_f64");
    g.throughput(Throughput::Elements(N as u64));
    for (name, path) in [("ellipse", &builtin), ("typed-ellipse", &typed)] {
        let spec = PathBulkSpec {
            config: &config,
            target,
            path,
            geometry: None,
            law: PathLaw::GvfSum,
            part: Part::Law,
        };
        g.bench_function(format!("gvf-sum/law/{name}"), |b| {
            b.iter(|| spec.eval_par(&xd, &yd, &mut dx, &mut dy))
        });
    }
    g.finish();

    // A 64×64 picture of gvf-parametric on the figure-8: each point with
    // the η of its closest path point.
    let gerono = Path::new(Shape::Gerono { a: 20.0 }, 0.0).expect("valid");
    let geo = PathGeometry::new(&gerono).expect("geometry");
    let (gx, gy): (Vec<f32>, Vec<f32>) = (0..64 * 64)
        .map(|i| ((i % 64) as f32 - 31.5, (i / 64) as f32 - 31.5))
        .unzip();
    let (mut qx, mut qy) = (vec![0.0f32; 4096], vec![0.0f32; 4096]);
    let spec = PathBulkSpec {
        config: &config,
        target: TargetState::default(),
        path: &gerono,
        geometry: Some(&geo),
        law: PathLaw::GvfParametric(ParametricGains::default()),
        part: Part::Total,
    };
    let mut g = c.benchmark_group("path_quiver_64x64");
    g.bench_function("gvf-parametric/total/gerono", |b| {
        b.iter(|| spec.eval(&gx, &gy, &mut qx, &mut qy))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
