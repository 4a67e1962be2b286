//! Batch field evaluation on one million random points (f32 and f64), every
//! law, beside a plain copy of the same bytes (the bandwidth bound). The
//! ratios, with the numpy baseline, come from `cargo run --release --example speed`;
//! the scheduled and blended laws' against gvf-normalized's from
//! `cargo run --release --example tune_speed`.

use circumnav::choice::Choice as _;
use circumnav::field::bulk::{BulkSpec, copy_par};
use circumnav::field::schedule::Schedule;
use circumnav::field::{FieldConfig, GuidanceParams, LawKind, Part, TargetState};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use glam::DVec2;

const N: usize = 1_000_000;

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
    let (xs, ys) = points();
    let (mut ox, mut oy) = (vec![0.0f32; N], vec![0.0f32; N]);
    let mut g = c.benchmark_group("field_1M_f32");
    g.throughput(Throughput::Elements(N as u64));
    g.bench_function("copy_bound", |b| {
        b.iter(|| copy_par(&xs, &ys, &mut ox, &mut oy))
    });
    for &law in LawKind::ALL {
        for part in [Part::Law, Part::Total] {
            let spec = BulkSpec {
                config: &config,
                target,
                law: law.law(),
                part,
            };
            g.bench_function(format!("{}/{}", law.name(), part.name()), |b| {
                b.iter(|| spec.eval_par(&xs, &ys, &mut ox, &mut oy))
            });
        }
    }
    g.finish();

    let xd: Vec<f64> = xs.iter().map(|&x| x as f64).collect();
    let yd: Vec<f64> = ys.iter().map(|&y| y as f64).collect();
    let (mut dx, mut dy) = (vec![0.0f64; N], vec![0.0f64; N]);
    let mut g = c.benchmark_group("field_1M_f64");
    g.throughput(Throughput::Elements(N as u64));
    g.bench_function("copy_bound", |b| {
        b.iter(|| copy_par(&xd, &yd, &mut dx, &mut dy))
    });
    let spec = BulkSpec {
        config: &config,
        target,
        law: LawKind::GvfSum.law(),
        part: Part::Law,
    };
    g.bench_function("gvf-sum/law", |b| {
        b.iter(|| spec.eval_par(&xd, &yd, &mut dx, &mut dy))
    });
    // Issue 21: the scheduled and blended laws within 2× of gvf-normalized
    // per point (the ratios printed by `--example tune_speed`).
    let schedule = Schedule::new(&[[0.0, 2.0], [3.0, 0.5]]).expect("two knots");
    let scheduled = FieldConfig {
        guidance: GuidanceParams {
            g_schedule: schedule,
            h_schedule: schedule,
            ..config.guidance
        },
        ..config.clone()
    };
    for (name, law, c) in [
        ("gvf-normalized/law", LawKind::GvfNormalized, &config),
        (
            "gvf-normalized-scheduled/law",
            LawKind::GvfNormalized,
            &scheduled,
        ),
        ("gvf-sum-scheduled/law", LawKind::GvfSum, &scheduled),
        ("gvf-blend/law", LawKind::GvfBlend, &config),
        ("gvf-blend-scheduled/law", LawKind::GvfBlend, &scheduled),
    ] {
        let spec = BulkSpec {
            config: c,
            target,
            law: law.law(),
            part: Part::Law,
        };
        g.bench_function(name, |b| {
            b.iter(|| spec.eval_par(&xd, &yd, &mut dx, &mut dy))
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
