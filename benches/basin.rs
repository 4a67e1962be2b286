//! Batch flights (maths §11.1): f32 and f64 batches of gvf-normalized on
//! seed-pulse (bang-bang, moving target, every vehicle flown all 3000
//! steps), and `World` flying the same law alone. The ratios, measured in
//! one sitting, come from `cargo run --release --example basin_speed`.

use circumnav::field::LawKind;
use circumnav::sim::World;
use circumnav::sim::batch::{BatchSetup, FlyOptions, Precision, Start};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use glam::DVec2;

fn starts(n: usize) -> Vec<Start> {
    (0..n)
        .map(|i| {
            let a = i as f64 * 0.618_033_988_75 * std::f64::consts::TAU;
            let r = 2.0 + 10.0 * ((i as f64 * 0.754_877_666) % 1.0);
            Start {
                position: DVec2::new(r * a.cos(), r * a.sin()),
                heading_rad: (i as f64 * 2.399_963) % std::f64::consts::TAU,
            }
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let scenario = circumnav::presets::load_scenario("seed-pulse")
        .expect("preset")
        .scenario;
    let steps = scenario.steps();
    let setup = BatchSetup::new(&scenario, LawKind::GvfNormalized).expect("setup");
    let mut g = c.benchmark_group("batch");
    g.sample_size(10);
    for (precision, n) in [(Precision::F32, 8192usize), (Precision::F64, 256)] {
        let s = starts(n);
        let opts = FlyOptions {
            steps: None,
            stop_when_final: false,
            precision,
        };
        g.throughput(Throughput::Elements(n as u64 * steps));
        g.bench_function(
            format!("seed-pulse gvf-normalized {precision} ×{n}"),
            |b| b.iter(|| setup.fly(&s, &opts, None, None).expect("flies")),
        );
    }
    let mut one = scenario.clone();
    one.laws = vec![LawKind::GvfNormalized];
    g.throughput(Throughput::Elements(steps));
    g.bench_function("World seed-pulse gvf-normalized ×1", |b| {
        b.iter(|| {
            let mut w = World::new(&one);
            w.run_to_end();
            w.step_index()
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
