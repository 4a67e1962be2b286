//! A sweep's `[basin]` table: at every point each mapped law's basin is
//! flown, and its converged share is the metric `basin_converged_fraction`,
//! a CSV column ranked (higher is better) like every metric, equal to the
//! share `basin::compute` gives for that point's scenario; bad tables are
//! refused naming the key.

use circumnav::field::LawKind;
use circumnav::sim::basin::{self, BasinGrid};
use circumnav::sim::batch::Precision;
use circumnav::sweep::{Shard, Sweep, metric_value, run_sweep, summary, to_csv};

const SWEEP: &str = r#"
name = "basin-g"
base = "seed-pulse"
laws = ["gvf-sum", "gvf-normalized"]
metric = "basin_converged_fraction"

[[axes]]
param = "guidance.g"
values = [0.01, 1.0, 3.0]

[basin]
grid = 8
headings = 4
"#;

fn sweep(text: &str) -> Result<Sweep, String> {
    Sweep::from_toml_str(text, "basin-g.toml", "basin-g", None).map_err(|e| e.to_string())
}

#[test]
fn each_points_share_is_its_basins_and_ranks_highest_best() {
    let s = sweep(SWEEP).unwrap_or_else(|e| panic!("{e}"));
    let results = run_sweep(&s, Shard::ALL).unwrap_or_else(|e| panic!("{e}"));
    let mut shares = Vec::new();
    for r in &results {
        let scenario = s.scenario(r.index).unwrap_or_else(|e| panic!("{e}"));
        let grid = BasinGrid::new(BasinGrid::default_extent(&scenario), 8, 4).expect("grid");
        for (li, law) in [LawKind::GvfSum, LawKind::GvfNormalized]
            .into_iter()
            .enumerate()
        {
            let b = basin::compute(&scenario, &[law], &grid, Precision::F32, None, None)
                .unwrap_or_else(|e| panic!("{e}"));
            let want = b[0].converged_fraction();
            let got = metric_value(&r.laws[li], "basin_converged_fraction");
            assert_eq!(got, Some(want), "point {} law {law}", r.index);
            shares.push((r.index, law, want));
        }
    }
    // The map is not uniform over G for gvf-normalized: the metric tells
    // the points apart.
    let norm: Vec<f64> = shares
        .iter()
        .filter(|(_, l, _)| *l == LawKind::GvfNormalized)
        .map(|&(_, _, v)| v)
        .collect();
    assert!(
        norm.iter().any(|&v| v < 0.9) && norm.iter().any(|&v| v > 0.99),
        "{norm:?}"
    );
    // The CSV has the column, and the summary names the highest share best.
    let csv = to_csv(&s, &results);
    let header = csv.lines().nth(1).expect("header");
    assert!(
        header.contains(",basin_converged_fraction,warnings"),
        "{header}"
    );
    let text = summary(&s, &results, "basin_converged_fraction");
    assert!(text.contains("(higher is better)"), "{text}");
    let best = norm.iter().cloned().fold(f64::MIN, f64::max);
    assert!(
        text.contains(&format!(
            "gvf-normalized  best basin_converged_fraction = {best:.5}"
        )),
        "{text}"
    );
}

#[test]
fn one_law_mapped_leaves_the_others_null() {
    let text = SWEEP.replace("headings = 4", "headings = 4\nlaw = \"gvf-sum\"");
    let s = sweep(&text).unwrap_or_else(|e| panic!("{e}"));
    let results = run_sweep(&s, Shard::ALL).unwrap_or_else(|e| panic!("{e}"));
    for r in &results {
        assert!(metric_value(&r.laws[0], "basin_converged_fraction").is_some());
        assert_eq!(metric_value(&r.laws[1], "basin_converged_fraction"), None);
    }
}

#[test]
fn bad_basin_tables_are_refused_naming_the_key() {
    let cases = [
        (SWEEP.replace("grid = 8", "grid = 0"), "basin"),
        (SWEEP.replace("grid = 8", "grid = 8\ncells = 3"), "cells"),
        (
            SWEEP.replace("headings = 4", "headings = 4\nlaw = \"lyapunov\""),
            "basin.law",
        ),
        (
            SWEEP.replace("[basin]\ngrid = 8\nheadings = 4\n", ""),
            "needs a [basin] table",
        ),
    ];
    for (text, want) in cases {
        let e = sweep(&text)
            .err()
            .unwrap_or_else(|| panic!("accepted:\n{text}"));
        assert!(e.contains(want), "{e} (wanted {want})");
    }
}
