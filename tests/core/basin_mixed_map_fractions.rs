//! A basin whose map is mixed — some starts converge, some collide, some
//! never settle in the time given — and whose fractions are counted a
//! second way: each start flown alone through `World` to the end and
//! judged from its metrics (maths §7.2, §11.2). The f64 basin gives the
//! world's counts exactly; the f32 fast path within 3 % of the starts.
//! And `agreement` does not score "no start converged" as perfect.

use crate::common;

use circumnav::sim::basin::{self, Basin, BasinGrid};
use circumnav::sim::batch::{FlightOutcome, Precision, Verdict};
use circumnav::sim::{Scenario, TargetPath, World};
use glam::DVec2;

/// A still orbit (r = 4.29 m, 1 m/s: one orbit ≈ 27 s) beside one obstacle
/// at (9, 0), R = 2.5, flown 120 s: near starts settle, starts that meet
/// the obstacle collide, far starts (more than ~90 m from the orbit) cannot
/// reach the orbit and fly a whole orbit on it in 120 s.
fn mixed() -> Scenario {
    let mut s = common::preset("seed-obstacles");
    s.target = TargetPath::still(DVec2::ZERO);
    s.obstacles.truncate(1);
    s.obstacles[0].center = DVec2::new(9.0, 0.0);
    s.obstacles[0].radius = 2.5;
    s.duration_s = 120.0;
    s
}

/// `[converged, collided, not-converged]` of each start flown in `World`.
fn world_counts(s: &Scenario, law: circumnav::field::LawKind, g: &BasinGrid) -> [usize; 3] {
    let mut n = [0; 3];
    for st in g.starts() {
        let mut one = s.clone();
        one.laws = vec![law];
        one.vehicle.start = st.position;
        one.vehicle.start_heading_rad = st.heading_rad;
        let mut w = World::new(&one);
        w.run_to_end();
        let m = w.metrics().remove(0);
        let collided = m
            .obstacles
            .iter()
            .any(|c| c.time_inside_s.is_some_and(|t| t > 0.0));
        let i = if collided {
            1
        } else if m.convergence_time_s.is_some() {
            0
        } else {
            2
        };
        n[i] += 1;
    }
    n
}

fn counts(b: &Basin) -> [usize; 3] {
    let mut n = [0; 3];
    for o in &b.outcomes {
        n[match o.verdict {
            Verdict::Converged => 0,
            Verdict::Collided => 1,
            Verdict::NotConverged => 2,
        }] += 1;
    }
    n
}

#[test]
fn fractions_equal_the_worlds_count() {
    let s = mixed();
    // ±80 m: the corners are 113 m out, 109 m from the orbit: 109 s to
    // reach it plus one 27 s orbit to settle is more than 120 s.
    let g = BasinGrid::new([-80.0, 80.0, -80.0, 80.0], 7, 4).expect("grid");
    let total = g.starts_len() as usize;
    let f64s = basin::compute(&s, &s.laws, &g, Precision::F64, None, None).expect("f64");
    let f32s = basin::compute(&s, &s.laws, &g, Precision::F32, None, None).expect("f32");
    // Each law's map has two verdicts at least; all three appear.
    let mut seen = [false; 3];
    for (b64, b32) in f64s.iter().zip(&f32s) {
        let want = world_counts(&s, b64.law, &g);
        eprintln!(
            "{}: world [converged, collided, not-converged] = {want:?} of {total}; f64 {:?}, f32 {:?}",
            b64.law,
            counts(b64),
            counts(b32)
        );
        assert!(
            want.iter().filter(|&&c| c > 0).count() >= 2,
            "{}: the map is not mixed: {want:?}",
            b64.law
        );
        for (k, &c) in want.iter().enumerate() {
            seen[k] |= c > 0;
        }
        assert_eq!(counts(b64), want, "{}: f64 basin vs World", b64.law);
        let frac = want[0] as f64 / total as f64;
        assert_eq!(b64.converged_fraction(), frac, "{}", b64.law);
        assert!(
            (b32.converged_fraction() - frac).abs() <= 0.03,
            "{}: f32 converged fraction {} vs World {frac}",
            b64.law,
            b32.converged_fraction()
        );
        // The per-cell shares add up to the same whole.
        let mut collided = 0.0;
        for ix in 0..g.grid {
            for iy in 0..g.grid {
                collided += b64.summary(ix, iy).collided_share * f64::from(g.headings);
            }
        }
        assert!(
            (collided - want[1] as f64).abs() < 1e-9,
            "{}: cells' collided shares add to {collided}, World counts {}",
            b64.law,
            want[1]
        );
    }
    assert_eq!(
        seen, [true; 3],
        "converged, collided, not-converged all seen"
    );
}

fn outcome(verdict: Verdict, t: Option<f64>) -> FlightOutcome {
    FlightOutcome {
        verdict,
        convergence_time_s: t,
        min_obstacle_distance: None,
        position: DVec2::ZERO,
        heading: 0.0,
        steps: 1,
    }
}

#[test]
fn agreement_without_converged_starts_is_not_perfect() {
    let g = BasinGrid::new([-1.0, 1.0, -1.0, 1.0], 1, 2).expect("grid");
    let law = circumnav::field::LawKind::GvfSum;
    let basin = |o: Vec<FlightOutcome>| Basin {
        law,
        grid: g,
        outcomes: o,
    };
    // Nothing converges in either: the verdicts agree, there are no times.
    let none = basin(vec![outcome(Verdict::Collided, None); 2]);
    assert_eq!(basin::agreement(&none, &none, 1.0), (1.0, None));
    // One basin converges where the other does not: the times disagree
    // for those starts, not "1 since none converged in both".
    let one = basin(vec![
        outcome(Verdict::Converged, Some(10.0)),
        outcome(Verdict::Converged, Some(20.0)),
    ]);
    let other = basin(vec![
        outcome(Verdict::NotConverged, None),
        outcome(Verdict::Converged, Some(20.5)),
    ]);
    // Verdicts: 1 of 2 equal; times: of the 2 starts converged in either,
    // 1 converged in both within 1 s.
    assert_eq!(basin::agreement(&one, &other, 1.0), (0.5, Some(0.5)));
    assert_eq!(basin::agreement(&one, &other, 0.1), (0.5, Some(0.0)));
}
