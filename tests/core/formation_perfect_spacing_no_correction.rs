//! Maths §12: perfectly spaced vehicles whose news is fresh, or late but
//! extrapolated by its age at the nominal rate, get no correction; without
//! extrapolation (Paparazzi's behaviour) late news does correct them.

use crate::common;

use std::f64::consts::TAU;

use circumnav::sim::World;
use circumnav::sim::formation::{Coordinator, Plan};
use common::formation::{R, parse, still_target};

fn plan(extra: &str) -> (Plan, circumnav::sim::Scenario) {
    let s = parse(&still_target(
        "\"gvf-sum\"",
        20.0,
        &format!("[formation]\nvehicles = 4\n{extra}"),
    ));
    let geometry = s.geometry();
    let plan = Plan::of(&s, &geometry).unwrap_or_else(|| panic!("no plan"));
    (plan, s)
}

/// Vehicles exactly 2π/N apart, moving at the nominal rate; the largest
/// |Σ e_ij| over 20 s of radio updates every 0.1 s.
fn largest_correction(plan: &Plan) -> f64 {
    let mut c = Coordinator::new(plan);
    let n = plan.vehicles;
    let mut worst = 0.0f64;
    for k in 0..200 {
        let t = k as f64 * 0.1;
        let phases: Vec<f64> = (0..n)
            .map(|i| 0.3 + plan.nominal_rate * t + TAU * i as f64 / n as f64)
            .collect();
        c.update(plan, t, &phases);
        if t > 1.0 {
            for cmd in c.commands() {
                worst = worst.max(cmd.correction.abs());
            }
        }
    }
    worst
}

#[test]
fn fresh_news_gives_no_correction() {
    let (p, _) = plan("[formation.radio]\ndelay_s = 0.0\n");
    assert!(largest_correction(&p) < 1e-12, "{}", largest_correction(&p));
}

#[test]
fn late_extrapolated_news_gives_no_correction() {
    let (p, _) = plan("[formation.radio]\ndelay_s = 0.7\ntimeout_s = 1.5\n");
    assert_eq!(p.nominal_rate, 1.0 / R, "v / r on a circle");
    assert!(largest_correction(&p) < 1e-12, "{}", largest_correction(&p));
}

#[test]
fn late_news_not_extrapolated_does_correct() {
    let (p, _) = plan("extrapolate = false\n[formation.radio]\ndelay_s = 0.7\n");
    // Each of the two ring links reads the neighbour as it was 0.7 s or
    // more ago: Σ e = 2 × (v/r) × age, at least 0.7 s old.
    let worst = largest_correction(&p);
    assert!(worst >= 2.0 * 0.7 / R - 1e-12, "{worst}");
}

#[test]
fn the_default_placement_starts_with_no_correction() {
    let (_, s) = plan("[formation.radio]\ndelay_s = 0.0\n");
    let mut w = World::new(&s);
    w.step();
    for f in w.flights() {
        let c = f
            .formation_command()
            .unwrap_or_else(|| panic!("no command"));
        assert!(c.correction.abs() < 1e-12, "{:?}: {}", f.id, c.correction);
        assert_eq!(c.radius, R + 0.0 * c.correction, "{:?}", f.id);
    }
}
