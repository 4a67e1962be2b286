//! `circumnav tune` finds the optimum of a scenario built to have a known
//! one: the distance flown is the airspeed times the duration whatever the
//! gains, so `abs(distance_flown - 360)` over 300 s is least at a speed of
//! 1.2 (G searched beside it changes nothing). The best scenario it writes
//! flies to the best flight's objective, bit for bit.

use std::process::Command;

use circumnav::field::LawKind;
use circumnav::sim::{Scenario, World};
use circumnav::tune::{Goal, Objective, Tune, TuneParam};

use crate::common;

const OBJECTIVE: &str = "abs(distance_flown - 360)";

fn tuning() -> Tune {
    let base = common::preset("seed-pulse");
    assert_eq!(base.duration_s, 300.0, "the test's arithmetic");
    let params = ["vehicle.speed=0.5:2", "guidance.g"]
        .iter()
        .map(|p| TuneParam::parse(p).unwrap_or_else(|e| panic!("{e}")))
        .collect();
    let goal = Goal::Minimize(Objective::parse(OBJECTIVE).unwrap_or_else(|e| panic!("{e}")));
    Tune::new(&base, LawKind::GvfSum, params, goal, 200, 20, 7).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn the_swarm_finds_the_speed_that_flies_360() {
    let t = tuning();
    let out = t.run(None, None);
    assert_eq!(out.evaluations.len(), 200);
    assert!(!out.interrupted);
    let best = out.best().unwrap_or_else(|| panic!("no best"));
    eprintln!(
        "best at evaluation {}: speed {} (G {}), objective {:?}",
        best.index, best.values[0], best.values[1], best.objective
    );
    common::assert_close(best.values[0], 1.2, 2e-3, "the speed");
    // The range's declared end for G: the app's slider, 0 to 10.
    assert_eq!(t.params[1].range, [0.0, 10.0]);
    assert!(best.values[1] >= 0.0 && best.values[1] <= 10.0);
    // The best is the least of every flight, and each flight's objective is
    // its own metrics' value.
    for e in &out.evaluations {
        let o = e
            .objective
            .unwrap_or_else(|| panic!("flight {} scored", e.index));
        assert!(o >= best.objective.unwrap_or_default());
        let r = e.report.as_ref().unwrap_or_else(|why| panic!("{why}"));
        let d = r.distance_flown.unwrap_or_else(|| panic!("distance"));
        assert_eq!(o, (d - 360.0).abs(), "flight {}", e.index);
    }
    // The swarm closes in: the last round is better on the whole than the
    // first.
    let mean = |round: usize| {
        let v: Vec<f64> = out
            .evaluations
            .iter()
            .filter(|e| e.round == round)
            .filter_map(|e| e.objective)
            .collect();
        v.iter().sum::<f64>() / v.len() as f64
    };
    assert!(
        mean(9) < 0.5 * mean(0),
        "round 0 {}, round 9 {}",
        mean(0),
        mean(9)
    );
}

#[test]
fn the_best_scenario_written_flies_the_best_flight() {
    let dir = std::env::temp_dir().join(format!("circumnav-tune-best-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{e}"));
    let best = dir.join("best.toml");
    let out = Command::new(env!("CARGO_BIN_EXE_circumnav"))
        .args(["tune", "seed-pulse", "--law", "gvf-sum", "--seed", "7"])
        .args(["--param", "vehicle.speed=0.5:2", "--param", "guidance.g"])
        .args(["--objective", OBJECTIVE, "--best"])
        .arg(&best)
        .output()
        .unwrap_or_else(|e| panic!("{e}"));
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // The command flies what the library flies.
    let lib = tuning().run(None, None);
    let b = lib.best().unwrap_or_else(|| panic!("no best"));
    let objective = b.objective.unwrap_or_default();
    assert!(
        stdout.contains(&format!(
            "best: objective {} at evaluation {} of 200",
            circumnav::decl::fmt_num(objective),
            b.index
        )),
        "{stdout}"
    );
    let s = Scenario::from_file(&best).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(s.laws, vec![LawKind::GvfSum]);
    assert_eq!(s.vehicle.speed, b.values[0]);
    assert_eq!(s.guidance.g, b.values[1]);
    let mut w = World::new(&s);
    w.run_to_end();
    let d = w.metrics()[0].distance_flown.unwrap_or_default();
    assert_eq!((d - 360.0).abs().to_bits(), objective.to_bits());
    let _ = std::fs::remove_dir_all(&dir);
}
