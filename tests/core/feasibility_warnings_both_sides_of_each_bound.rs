//! The three feasibility warnings of maths §5, each just below and just above
//! its bound, with the target's velocity taken relative to the air
//! (`c = ċ − w`): `r < R_min`; `|c| ≥ v`; `r < (v + |c|)²/(v ω_max)`.
//!
//! Every scenario here has `v = 1` and `ω_max = 0.5 rad/s` (written in the
//! file in degrees), so `R_min = 2`; "just" is a relative 1e-9, far above
//! the rounding of the degree conversion (1e-16) and far below any other
//! change.

use crate::common;

use circumnav::sim::{WarningKind, feasibility_warnings};

const BELOW: f64 = 1.0 - 1e-9;
const ABOVE: f64 = 1.0 + 1e-9;

/// A scenario with standoff radius `r`, the target's legs as
/// `(heading_deg, speed)` of 10 s each, what it does after them, and the
/// wind as `(speed, direction_deg)`.
fn warnings(r: f64, legs: &[(f64, f64)], after: &str, wind: (f64, f64)) -> Vec<WarningKind> {
    let mut text = format!(
        r#"
dt_s = 0.1
duration_s = 1.0
[guidance]
standoff_radius = {r:?}
[vehicle]
speed = 1.0
turn_rate_max_deg_s = {omega_deg:?}
start = [-10.0, 0.0]
[wind]
speed = {ws:?}
direction_deg = {wd:?}
[target]
after_last_leg = "{after}"
"#,
        omega_deg = 0.5f64.to_degrees(),
        ws = wind.0,
        wd = wind.1,
    );
    for &(heading, speed) in legs {
        text.push_str(&format!(
            "[[target.legs]]\nheading_deg = {heading:?}\nspeed = {speed:?}\nduration_s = 10.0\n"
        ));
    }
    let s = common::scenario(&text, "feasibility");
    feasibility_warnings(&s).iter().map(|w| w.code).collect()
}

const STILL: &[(f64, f64)] = &[(0.0, 0.0)];
const CALM: (f64, f64) = (0.0, 0.0);

use WarningKind::TargetTooFast as TooFast;
use WarningKind::{MovingOrbitNeedsMoreTurnRate as Moving, OrbitBelowMinTurnRadius as BelowRmin};

#[test]
fn orbit_below_the_minimum_turn_radius() {
    // Still target, calm: R_min = v/ω = 1/0.5 = 2 is the only bound.
    assert_eq!(warnings(2.0 * BELOW, STILL, "stop", CALM), [BelowRmin]);
    assert_eq!(warnings(2.0 * ABOVE, STILL, "stop", CALM), []);
}

#[test]
fn target_as_fast_as_the_vehicle() {
    // r = 100 is far above (v + |c|)²/(vω) ≈ 4/0.5 = 8 for |c| ≈ 1.
    assert_eq!(warnings(100.0, &[(30.0, BELOW)], "hold", CALM), []);
    // |c| = v exactly (heading 0: ċ = (1, 0), |ċ| = 1 to the bit) warns: ≥.
    assert_eq!(warnings(100.0, &[(0.0, 1.0)], "hold", CALM), [TooFast]);
    assert_eq!(warnings(100.0, &[(30.0, ABOVE)], "hold", CALM), [TooFast]);
    // The fastest leg counts, wherever it is.
    assert_eq!(
        warnings(
            100.0,
            &[(0.0, 0.5), (90.0, ABOVE), (0.0, 0.2)],
            "stop",
            CALM
        ),
        [TooFast]
    );
}

#[test]
fn orbit_too_tight_for_the_moving_target() {
    // |c| = 0.2: (v + |c|)²/(vω) = 1.44/0.5 = 2.88 (1.44 R_min).
    let legs = &[(45.0, 0.2)];
    assert_eq!(warnings(2.88 * BELOW, legs, "hold", CALM), [Moving]);
    assert_eq!(warnings(2.88 * ABOVE, legs, "hold", CALM), []);
    // |c| = 0.5 on the second leg: 2.25/0.5 = 4.5.
    let legs = &[(0.0, 0.2), (-90.0, 0.5)];
    assert_eq!(warnings(4.5 * BELOW, legs, "stop", CALM), [Moving]);
    assert_eq!(warnings(4.5 * ABOVE, legs, "stop", CALM), []);
    // Below R_min too: both warnings.
    assert_eq!(
        warnings(2.0 * BELOW, &[(0.0, 0.2)], "hold", CALM),
        [BelowRmin, Moving]
    );
}

#[test]
fn the_wind_alone_makes_a_warning_appear() {
    // A still target in a wind of 0.2: c = −w, |c| = 0.2, the bound is 2.88;
    // r = 2.5 is above R_min = 2 and below 2.88.
    assert_eq!(warnings(2.5, STILL, "stop", CALM), []);
    assert_eq!(warnings(2.5, STILL, "stop", (0.2, 90.0)), [Moving]);
    // The bound moves with |c| = 0.2 exactly as with a moving target.
    assert_eq!(warnings(2.88 * BELOW, STILL, "stop", (0.2, 90.0)), [Moving]);
    assert_eq!(warnings(2.88 * ABOVE, STILL, "stop", (0.2, 90.0)), []);
    // A target at 0.9 east against a wind of 0.2 towards the west:
    // c = (0.9 + 0.2, 0), |c| = 1.1 ≥ v. (r = 100 > 2.1²/0.5 = 8.82.)
    assert_eq!(warnings(100.0, &[(0.0, 0.9)], "hold", CALM), []);
    assert_eq!(
        warnings(100.0, &[(0.0, 0.9)], "hold", (0.2, 180.0)),
        [TooFast]
    );
    // Just either side of |c| = v, with the wind making up the rest:
    // ċ = (0.8, 0), w = (−(0.2 ∓ 1e-9), 0), |c| = 1 ∓ 1e-9.
    assert_eq!(
        warnings(100.0, &[(0.0, 0.8)], "hold", (0.2 - 1e-9, 180.0)),
        []
    );
    assert_eq!(
        warnings(100.0, &[(0.0, 0.8)], "hold", (0.2 + 1e-9, 180.0)),
        [TooFast]
    );
}

#[test]
fn the_wind_alone_makes_a_warning_disappear() {
    // A target at 0.2 east carried by a wind of 0.2 east: c = ċ − w = 0, the
    // vehicle sees a still target; r = 2.5 is fine then.
    assert_eq!(warnings(2.5, &[(0.0, 0.2)], "hold", CALM), [Moving]);
    assert_eq!(warnings(2.5, &[(0.0, 0.2)], "hold", (0.2, 0.0)), []);
    // ... but if the target stops after its leg, the wind then makes it move
    // relative to the air (c = −w), and the warning stays.
    assert_eq!(warnings(2.5, &[(0.0, 0.2)], "stop", (0.2, 0.0)), [Moving]);
    // A target at 1.1 east with a wind of 0.2 east: |c| = 0.9 < v.
    assert_eq!(warnings(100.0, &[(0.0, 1.1)], "hold", CALM), [TooFast]);
    assert_eq!(warnings(100.0, &[(0.0, 1.1)], "hold", (0.2, 0.0)), []);
}
