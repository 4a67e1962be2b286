//! A whole formation run (issue 13's speed target: under 20 ms):
//! `formation-6-lossy`, six vehicles × three laws × 6000 steps with the
//! radio (30 % loss, 0.2 s delay) and the formation metrics; seed-pulse's
//! plain run (three laws × one vehicle × 3000 steps) beside them, as the
//! machine's yardstick in the same sitting.

use circumnav::presets::load_scenario;
use circumnav::sim::World;
use criterion::{Criterion, criterion_group, criterion_main};

fn bench(c: &mut Criterion) {
    for name in ["formation-6-lossy", "formation-3", "seed-pulse"] {
        let Ok(loaded) = load_scenario(name) else {
            panic!("preset {name} does not load");
        };
        let s = loaded.scenario;
        c.bench_function(&format!("run/{name}"), |b| {
            b.iter(|| {
                let mut w = World::new(&s);
                w.run_to_end();
                (0..s.laws.len())
                    .map(|l| w.formation_metrics(l))
                    .collect::<Vec<_>>()
            })
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
