//! The blend's distances and a schedule's knots are sweep paths like any
//! number (`guidance.blend_in`, `guidance.g_schedule[1][1]`): each point's
//! scenario carries the swept value, each row is that scenario flown on
//! its own, and a knot the base scenario lacks is refused naming it.

use circumnav::field::LawKind;
use circumnav::field::schedule::Schedule;
use circumnav::sim::World;
use circumnav::sweep::{Shard, Sweep, run_sweep, to_csv};

use crate::common;

/// A sweep of `axes` (TOML `[[axes]]` tables) over seed-pulse flying the
/// two blended laws' parents and the blend, G scheduled over two knots.
fn sweep(axes: &str) -> Result<Sweep, String> {
    let dir = std::env::temp_dir().join(format!("circumnav-sweep-blend-{}", std::process::id()));
    std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    let mut base = common::preset("seed-pulse");
    base.laws = vec![LawKind::GvfSum, LawKind::GvfBlend];
    base.guidance.g_schedule = Schedule::new(&[[0.0, 3.0], [2.0, 1.0]]).ok_or("knots")?;
    base.duration_s = 120.0;
    let file = dir.join("base.toml");
    std::fs::write(&file, base.to_toml_string()).map_err(|e| e.to_string())?;
    let text = format!(
        "name = \"blend\"\nbase = {:?}\nmetric = \"steady_rms_error\"\n{axes}",
        file.display().to_string()
    );
    Sweep::from_toml_str(&text, "blend.toml", "blend", None).map_err(|e| e.to_string())
}

#[test]
fn blend_in_and_a_knot_sweep_and_each_row_is_its_own_run() {
    let s = sweep(
        "[[axes]]\nparam = \"guidance.blend_in\"\nvalues = [0.05, 0.4]\n\
         [[axes]]\nparam = \"guidance.g_schedule[1][1]\"\nvalues = [0.5, 2.0]\n",
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let results = run_sweep(&s, Shard::ALL).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(results.len(), 4);
    let mut distinct = Vec::new();
    for r in &results {
        let sc = s.scenario(r.index).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(sc.guidance.blend_in, r.values[0]);
        assert_eq!(
            sc.guidance.g_schedule.knots(),
            [[0.0, 3.0], [2.0, r.values[1]]]
        );
        let mut w = World::new(&sc);
        w.run_to_end();
        let flown: Vec<_> = r.laws.iter().map(|l| l.metrics.clone()).collect();
        assert_eq!(w.metrics(), flown, "point {}", r.index);
        distinct.push(flown[1].steady_rms_error.map(f64::to_bits));
    }
    // The blend's numbers move with both (gvf-sum's with the knot only).
    distinct.sort();
    distinct.dedup();
    assert_eq!(distinct.len(), 4, "{distinct:?}");
    let csv = to_csv(&s, &results);
    assert!(
        csv.lines()
            .nth(1)
            .is_some_and(|h| h.starts_with("point,guidance.blend_in,guidance.g_schedule[1][1],law")),
        "{csv}"
    );
}

#[test]
fn a_knot_beyond_the_schedule_is_refused_naming_it() {
    let e = sweep("[[axes]]\nparam = \"guidance.g_schedule[2][0]\"\nvalues = [3.0]\n")
        .err()
        .unwrap_or_else(|| panic!("a third knot of two"));
    assert!(
        e.contains("guidance.g_schedule[2][0]") && e.contains("asks for item 2, but there are 2"),
        "{e}"
    );
    let e = sweep("[[axes]]\nparam = \"guidance.g_schedule[0]\"\nvalues = [3.0]\n")
        .err()
        .unwrap_or_else(|| panic!("a knot is two numbers"));
    assert!(e.contains("address knot i's distance as [i][0]"), "{e}");
}
