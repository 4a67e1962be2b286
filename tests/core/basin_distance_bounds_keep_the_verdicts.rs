//! Off the circle the fast path projects on the path only where bounds
//! from its last projection cannot tell the band's side (the distance is
//! 1-Lipschitz; a vehicle and the target move a bounded step), and not at
//! all once a verdict is final. Its verdicts and convergence times are
//! those of the same fast path projecting at every sample, start by start:
//! figure8 (both laws), ellipse-convoy's laws on its moving target, and a
//! typed expression; its final positions too (the bounds change no
//! flight).

use circumnav::sim::Scenario;
use circumnav::sim::basin::BasinGrid;
use circumnav::sim::batch::{BatchSetup, FlyOptions, Precision};

use crate::common;

fn expression() -> Scenario {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/docs/scenarios/expression.toml"
    );
    circumnav::presets::load_scenario(path)
        .unwrap_or_else(|e| panic!("{path}: {e}"))
        .scenario
}

#[test]
fn bounded_distances_give_the_verdicts_of_a_projection_every_sample() {
    let mut convoy = common::preset("ellipse-convoy");
    // Long enough to converge and to stop early; short enough for a test.
    convoy.duration_s = 400.0;
    for s in [common::preset("figure8"), convoy, expression()] {
        let grid =
            BasinGrid::new(BasinGrid::default_extent(&s), 6, 4).unwrap_or_else(|e| panic!("{e}"));
        let starts = grid.starts();
        for &law in &s.laws {
            let mut setup = BatchSetup::new(&s, law).unwrap_or_else(|e| panic!("{e}"));
            for stop_when_final in [true, false] {
                let opts = FlyOptions {
                    steps: None,
                    stop_when_final,
                    precision: Precision::F32,
                };
                setup.set_exact_every_sample(false);
                let fast = setup
                    .fly(&starts, &opts, None, None)
                    .unwrap_or_else(|e| panic!("{e}"));
                setup.set_exact_every_sample(true);
                let exact = setup
                    .fly(&starts, &opts, None, None)
                    .unwrap_or_else(|e| panic!("{e}"));
                let converged = fast
                    .iter()
                    .filter(|o| o.convergence_time_s.is_some())
                    .count();
                for (i, (a, b)) in fast.iter().zip(&exact).enumerate() {
                    let what = format!("{} {law} start {i} (stop {stop_when_final})", s.name);
                    assert_eq!(a.verdict, b.verdict, "{what}");
                    assert_eq!(a.convergence_time_s, b.convergence_time_s, "{what}");
                    if !stop_when_final {
                        assert_eq!(a.position, b.position, "{what}");
                    }
                }
                // The comparison means something: some starts converge.
                assert!(converged > 0, "{} {law}: nothing converges", s.name);
            }
        }
    }
}
