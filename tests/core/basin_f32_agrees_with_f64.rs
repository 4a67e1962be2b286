//! The f32 fast path's basin verdicts agree with f64 for at least 99 % of
//! the starts, and its convergence times within one orbit for at least
//! 95 % (maths §11.2): seed-pulse, seed-obstacles and the path presets.

use crate::common;

use circumnav::sim::basin::{self, BasinGrid};
use circumnav::sim::batch::{BatchSetup, Precision};

fn check(name: &str, grid: u32, headings: u32, max_duration_s: f64) {
    let mut s = common::preset(name);
    s.duration_s = s.duration_s.min(max_duration_s);
    check_scenario(&s, name, grid, headings);
}

fn check_scenario(s: &circumnav::sim::Scenario, name: &str, grid: u32, headings: u32) {
    let s = s.clone();
    let g = BasinGrid::new(BasinGrid::default_extent(&s), grid, headings).expect("grid");
    let laws = s.laws.clone();
    let f32s = basin::compute(&s, &laws, &g, Precision::F32, None, None).expect("f32");
    let f64s = basin::compute(&s, &laws, &g, Precision::F64, None, None).expect("f64");
    for (a, b) in f32s.iter().zip(&f64s) {
        let setup = BatchSetup::new(&s, a.law).expect("setup");
        let orbit_s = setup.orbit_steps() as f64 * setup.dt_s();
        let (verdicts, times) = basin::agreement(a, b, orbit_s);
        eprintln!(
            "{name} {}: verdicts {:.4}, times {:?}, converged f32 {:.3} f64 {:.3}",
            a.law,
            verdicts,
            times,
            a.converged_fraction(),
            b.converged_fraction()
        );
        assert!(
            verdicts >= 0.99,
            "{name} {}: f32 and f64 verdicts agree for {:.2} % of starts (< 99 %)",
            a.law,
            100.0 * verdicts
        );
        // No start converging in either basin is no agreement of times:
        // only the all-collided scenario may have none.
        let times = match times {
            Some(t) => t,
            None if all_collided(a) && all_collided(b) => continue,
            None => panic!("{name} {}: no start converged in either basin", a.law),
        };
        assert!(
            times >= 0.95,
            "{name} {}: convergence times within one orbit for {:.2} % (< 95 %)",
            a.law,
            100.0 * times
        );
    }
}

fn all_collided(b: &basin::Basin) -> bool {
    b.outcomes
        .iter()
        .all(|o| o.verdict == circumnav::sim::batch::Verdict::Collided)
}

#[test]
fn seed_pulse() {
    check("seed-pulse", 24, 8, f64::INFINITY);
}

#[test]
fn seed_obstacles() {
    // Every start collides here (the pulse drags the orbit through both
    // keep-out circles); the still orbit below has every verdict.
    check("seed-obstacles", 24, 8, f64::INFINITY);
}

#[test]
fn an_obstacle_beside_a_still_orbit() {
    let mut s = common::preset("seed-obstacles");
    s.target = circumnav::sim::TargetPath::still(glam::DVec2::ZERO);
    s.obstacles.truncate(1);
    s.obstacles[0].center = glam::DVec2::new(9.0, 0.0);
    s.obstacles[0].radius = 2.5;
    check_scenario(&s, "still orbit + obstacle", 24, 8);
}

#[test]
fn figure8() {
    check("figure8", 12, 4, f64::INFINITY);
}

#[test]
fn ellipse_convoy() {
    check("ellipse-convoy", 12, 4, f64::INFINITY);
}

#[test]
fn racetrack() {
    check("racetrack", 10, 4, 600.0);
}
