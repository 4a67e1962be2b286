//! Maths §12's radio: losses come from a counter-based draw keyed by
//! (seed, sender, receiver, broadcast index): identical seeds give
//! identical runs (reports and CSV to the byte), another seed another run,
//! every law hears exactly the same news, and the lost share is `loss`.

use crate::common;

use circumnav::report::{RunReport, write_csv};
use circumnav::sim::World;
use circumnav::sim::formation::lost;
use common::formation::{parse, still_target};

fn scenario(seed: u64) -> circumnav::sim::Scenario {
    parse(&still_target(
        "\"gvf-sum\", \"gvf-normalized\", \"lyapunov\"",
        120.0,
        &format!(
            "[formation]\nvehicles = 5\n[formation.radio]\nloss = 0.4\ndelay_s = 0.3\nseed = {seed}\n"
        ),
    ))
}

fn outputs(seed: u64) -> (String, Vec<u8>) {
    let mut w = World::new(&scenario(seed));
    w.record_series();
    w.run_to_end();
    let report = RunReport::new(&w);
    let mut csv = Vec::new();
    write_csv(&w, &report.provenance, &mut csv).unwrap_or_else(|e| panic!("{e}"));
    (report.to_json(), csv)
}

#[test]
fn same_seed_same_run_other_seed_other_run() {
    let a = outputs(7);
    let b = outputs(7);
    assert!(a.0 == b.0, "JSON differs for the same seed");
    assert!(a.1 == b.1, "CSV differs for the same seed");
    // Another seed: other losses, another flight (the rows, not only the
    // provenance line with the scenario's hash).
    let rows = |csv: &[u8]| {
        let text = String::from_utf8_lossy(csv).into_owned();
        text.split_once('\n')
            .map(|(_, rest)| rest.to_owned())
            .unwrap_or_default()
    };
    let c = outputs(8);
    assert!(
        rows(&a.1) != rows(&c.1),
        "another seed, yet the same flight"
    );
}

#[test]
fn every_law_hears_the_same_news() {
    let mut w = World::new(&scenario(3));
    for _ in 0..600 {
        w.step();
        let t = w.time() - 0.1;
        let ages: Vec<Vec<Option<f64>>> = (0..3)
            .map(|l| {
                w.formation_radio(l)
                    .unwrap_or_else(|| panic!("no radio"))
                    .news_ages(t)
                    .collect()
            })
            .collect();
        assert_eq!(ages[0], ages[1], "step {}", w.step_index());
        assert_eq!(ages[0], ages[2], "step {}", w.step_index());
    }
}

#[test]
fn the_lost_share_is_loss() {
    for loss in [0.0, 0.3, 0.6, 1.0] {
        let n = 100_000u64;
        let count = (0..n).filter(|&b| lost(5, 1, 2, b, loss)).count();
        let share = count as f64 / n as f64;
        assert!((share - loss).abs() < 0.01, "loss {loss}: {share}");
    }
    // Keyed by the link too: two links do not lose the same messages.
    let same = (0..1000u64)
        .filter(|&b| lost(5, 1, 2, b, 0.5) == lost(5, 2, 1, b, 0.5))
        .count();
    assert!((400..600).contains(&same), "{same}");
}
