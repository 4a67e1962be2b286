//! A whole run: `seed-pulse` (300 s, three laws, 9000 vehicle steps with
//! metrics) and `seed-obstacles`.

use circumnav::presets::load_scenario;
use circumnav::sim::World;
use criterion::{Criterion, criterion_group, criterion_main};

fn bench(c: &mut Criterion) {
    for name in ["seed-pulse", "seed-obstacles"] {
        let Ok(loaded) = load_scenario(name) else {
            panic!("preset {name} does not load");
        };
        let s = loaded.scenario;
        c.bench_function(&format!("run/{name}"), |b| {
            b.iter(|| {
                let mut w = World::new(&s);
                w.run_to_end();
                w.metrics()
            })
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
