//! `first_entry_time_s` (maths §7) is null when no sample is within ε of the
//! orbit, and so are the settled convergence and the after-convergence
//! figures; a control flight that grazes the band gets the first entry
//! worked out by hand.
//!
//! A constant law flies a straight line east, `p_k = (x0 + 0.125 k, y0)`
//! (v = 1, dt = 0.125), near a still target at the origin; ε = 0.1 r.

use crate::common;

use circumnav::sim::{LawMetrics, World};
use common::ConstantLaw;
use glam::DVec2;

fn pass(y0: f64) -> LawMetrics {
    fly(-10.0, y0, 2.0, 20.0)
}

/// The straight flight from `(x0, y0)` east for `duration_s`, standoff `r`.
fn fly(x0: f64, y0: f64, r: f64, duration_s: f64) -> LawMetrics {
    let s = common::scenario(
        &format!(
            r#"
dt_s = 0.125
duration_s = {duration_s:?}
[guidance]
standoff_radius = {r:?}
[vehicle]
speed = 1.0
turn_rate_max_deg_s = 20.0
start = [{x0:?}, {y0:?}]
heading_deg = 0.0
[target]
start = [0.0, 0.0]
[[target.legs]]
speed = 0.0
duration_s = 1.0
"#
        ),
        "band",
    );
    let mut world = World::with_laws(&s, vec![Box::new(ConstantLaw(DVec2::new(1.0, 0.0)))]);
    world.run_to_end();
    world.metrics().remove(0)
}

#[test]
fn a_pass_outside_the_band_never_enters() {
    // From (−10, 2.3), 160 steps, r = 2, ε = 0.2: the closest sample is at x = 0, e = 2.3 − 2 = 0.3 > ε.
    let m = pass(2.3);
    assert_eq!(m.samples, 160);
    assert_eq!(m.first_entry_time_s, None);
    assert_eq!(m.convergence_time_s, None);
    assert_eq!(m.rms_error_after_convergence, None);
    assert_eq!(m.max_error_after_convergence, None);
}

#[test]
fn a_vehicle_that_stays_deep_inside_never_enters() {
    // r = 10, ε = 1, from the target's centre east for 5 s: ρ_k = 0.125 k
    // ≤ 5, so e_k = ρ_k − 10 ≤ −5: |e_k| > ε throughout (e_k ≤ ε, without
    // the absolute value, would hold from the first sample).
    let m = fly(0.0, 0.0, 10.0, 5.0);
    assert_eq!(m.samples, 40);
    assert_eq!(m.first_entry_time_s, None);
    assert_eq!(m.convergence_time_s, None);
}

#[test]
fn a_pass_that_grazes_the_band_enters_when_it_should() {
    // y0 = 2.1: |e_k| ≤ 0.2 ⇔ √(x² + 4.41) ≤ 2.2 ⇔ x² ≤ 0.43 ⇔ |x| ≤ 0.6557;
    // the first such x_k = −10 + 0.125 k is −0.625 (k = 75; k = 74 is at
    // −0.75): t = 75 · 0.125 = 9.375 s. It leaves again at x = 0.625
    // (k = 85), 11 samples in the band: too few for one orbit.
    let m = pass(2.1);
    assert_eq!(m.first_entry_time_s, Some(9.375));
    assert_eq!(m.convergence_time_s, None);
}
