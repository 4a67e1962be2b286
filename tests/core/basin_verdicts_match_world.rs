//! A basin's verdicts (maths §11.2), flown in f64 and stopped at final
//! verdicts, are what `World`'s own metrics say of the same start flown to
//! the end: collided when the vehicle entered an obstacle's R, else
//! converged (with §7's convergence time) when it settled, else
//! not-converged.

use crate::common;
use circumnav::choice::Choice as _;

use circumnav::sim::basin::{self, BasinGrid};
use circumnav::sim::batch::{Precision, Verdict};
use circumnav::sim::{Scenario, World};

fn check(s: &Scenario) {
    let g = BasinGrid::new(BasinGrid::default_extent(s), 5, 3).expect("grid");
    let basins = basin::compute(s, &s.laws, &g, Precision::F64, None, None).expect("basin");
    let starts = g.starts();
    let mut seen = std::collections::BTreeSet::new();
    for b in &basins {
        for (st, o) in starts.iter().zip(&b.outcomes) {
            let mut one = s.clone();
            one.laws = vec![b.law];
            one.vehicle.start = st.position;
            one.vehicle.start_heading_rad = st.heading_rad;
            let mut w = World::new(&one);
            w.run_to_end();
            let m = w.metrics().remove(0);
            let collided = m
                .obstacles
                .iter()
                .any(|c| c.time_inside_s.is_some_and(|t| t > 0.0));
            let expected = if collided {
                Verdict::Collided
            } else if m.convergence_time_s.is_some() {
                Verdict::Converged
            } else {
                Verdict::NotConverged
            };
            assert_eq!(o.verdict, expected, "{} {} {st:?}: {o:?}", s.name, b.law);
            if expected == Verdict::Converged {
                assert_eq!(o.convergence_time_s, m.convergence_time_s, "{st:?}");
            }
            seen.insert(o.verdict.name());
        }
    }
    eprintln!("{}: verdicts seen {seen:?}", s.name);
}

#[test]
fn seed_pulse() {
    let s = common::preset("seed-pulse");
    check(&s);
}

#[test]
fn seed_obstacles_collides_everywhere() {
    // The pulse drags the orbit through both keep-out circles: every start
    // enters one at some step.
    let s = common::preset("seed-obstacles");
    check(&s);
    let g = BasinGrid::new(BasinGrid::default_extent(&s), 5, 3).expect("grid");
    let b = basin::compute(&s, &s.laws, &g, Precision::F64, None, None).expect("basin");
    assert!(
        b.iter()
            .flat_map(|b| &b.outcomes)
            .all(|o| o.verdict == Verdict::Collided)
    );
}

#[test]
fn an_obstacle_beside_a_still_orbit_sees_every_verdict() {
    let mut s = common::preset("seed-obstacles");
    s.target = circumnav::sim::TargetPath::still(glam::DVec2::ZERO);
    s.obstacles.truncate(1);
    s.obstacles[0].center = glam::DVec2::new(9.0, 0.0);
    s.obstacles[0].radius = 2.5;
    check(&s);
    let g = BasinGrid::new(BasinGrid::default_extent(&s), 5, 3).expect("grid");
    let b = basin::compute(&s, &s.laws, &g, Precision::F64, None, None).expect("basin");
    let all: Vec<_> = b.iter().flat_map(|b| b.outcomes.iter()).collect();
    assert!(all.iter().any(|o| o.verdict == Verdict::Collided));
    assert!(all.iter().any(|o| o.verdict == Verdict::Converged));
}

#[test]
fn too_short_to_settle_is_not_converged() {
    let mut s = common::preset("seed-pulse");
    // Less than one orbit (2πr/v ≈ 27 s): nothing can settle.
    s.duration_s = 20.0;
    let g = BasinGrid::new(BasinGrid::default_extent(&s), 4, 2).expect("grid");
    for p in [Precision::F32, Precision::F64] {
        let b = basin::compute(&s, &s.laws, &g, p, None, None).expect("basin");
        assert!(
            b.iter()
                .flat_map(|b| &b.outcomes)
                .all(|o| o.verdict == Verdict::NotConverged && o.convergence_time_s.is_none())
        );
    }
}
