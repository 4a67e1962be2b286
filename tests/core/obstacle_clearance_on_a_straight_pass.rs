//! The obstacle metrics (maths §7: closest approach to each centre, as a
//! distance and as a fraction of R, and the time spent inside R) on a flight
//! worked out by hand: a law that returns a constant vector, with `W = 0`,
//! flies a straight line.
//!
//! The vehicle starts at (−10, 3) heading east (the law's (1, 0)), v = 1,
//! dt = 0.125, 200 steps: `p_k = (−10 + 0.125 k, 3)`, exact in binary.

use crate::common;

use circumnav::sim::World;
use common::ConstantLaw;
use glam::DVec2;

#[test]
fn closest_approach_fraction_and_time_inside_by_hand() {
    let s = common::scenario(
        r#"
dt_s = 0.125
duration_s = 25.0
[guidance]
standoff_radius = 1.0
[vehicle]
speed = 1.0
turn_rate_max_deg_s = 20.0
start = [-10.0, 3.0]
heading_deg = 0.0
[target]
start = [0.0, 100.0]
[[target.legs]]
speed = 0.0
duration_s = 1.0
# (0, 0), R = 5.05: the line passes 3 from the centre, at x = 0 (k = 80).
# Inside where x² + 9 < 25.5025, |x| < 4.0623: −4.0623 < −10 + 0.125 k <
# 4.0623, k = 48..112 (k = 47 is at x = −4.125, k = 113 at 4.125): 65
# samples, 8.125 s.
[[obstacles]]
center = [0.0, 0.0]
radius = 5.05
weight = 0.0
# (5, −7), R = 2: missed; closest 10 at x = 5 (k = 120), 5 R; never inside.
[[obstacles]]
center = [5.0, -7.0]
radius = 2.0
weight = 0.0
activation = "seed-code"
# (2.5, 3), R = 1.05: straight through the centre at k = 100, closest 0.
# Inside where |x − 2.5| < 1.05: k = 92..108 (x = 1.5 to 3.5): 17 samples,
# 2.125 s.
[[obstacles]]
center = [2.5, 3.0]
radius = 1.05
weight = 0.0
"#,
        "straight-pass",
    );
    let mut world = World::with_laws(&s, vec![Box::new(ConstantLaw(DVec2::new(1.0, 0.0)))]);
    world.record_series();
    world.run_to_end();
    // The flight is the straight line it should be.
    let series = world.flights()[0].series();
    assert_eq!(series.len(), 200);
    for (i, x) in series.iter().enumerate() {
        let k = i as f64 + 1.0;
        assert_eq!(x.position, DVec2::new(-10.0 + 0.125 * k, 3.0), "p_{k}");
    }
    let m = &world.metrics()[0];
    common::assert_close(
        m.distance_flown.unwrap_or(f64::NAN),
        25.0,
        1e-12,
        "distance flown",
    );
    let want = [
        // (closest, closest / R, time inside)
        (3.0, 3.0 / 5.05, 65.0 * 0.125),
        (10.0, 5.0, 0.0),
        (0.0, 0.0, 17.0 * 0.125),
    ];
    assert_eq!(m.obstacles.len(), 3);
    for (o, (d, frac, inside)) in m.obstacles.iter().zip(want) {
        let i = o.index;
        common::assert_close(
            o.min_distance.unwrap_or(f64::NAN),
            d,
            1e-12,
            &format!("obstacle {i} closest"),
        );
        common::assert_close(
            o.min_distance_over_radius.unwrap_or(f64::NAN),
            frac,
            1e-12,
            &format!("obstacle {i} closest / R"),
        );
        common::assert_close(
            o.time_inside_s.unwrap_or(f64::NAN),
            inside,
            1e-12,
            &format!("obstacle {i} time inside"),
        );
    }
    assert_eq!(
        m.obstacles.iter().map(|o| o.index).collect::<Vec<_>>(),
        [0, 1, 2]
    );
}
