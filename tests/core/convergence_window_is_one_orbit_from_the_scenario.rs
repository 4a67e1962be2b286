//! The settled-convergence window (maths §7) is one orbit period in steps,
//! `m = ceil(2π r / (v dt))`, taken from the scenario: convergence at `t_j`
//! needs `|e_i| ≤ ε` for all `i ∈ [j, j+m]` with `j + m ≤ N`.
//!
//! A vehicle that starts on the circle, tangent to it, and stays in the band
//! from its first sample converges at `j = 1` exactly when `N ≥ m + 1`: with
//! `N = m` there is no such j, with `N = m + 1` it is `t_1 = dt`. Each case's
//! `2πr/(v dt)` has a fractional part below ½, so `ceil` differs from both
//! `round` and `floor`: the two runs pin `m` to the one value.

use crate::common;

use circumnav::sim::World;

struct Case {
    r: f64,
    v: f64,
    dt: f64,
    /// `ceil(2π r / (v dt))`, by hand.
    m: u64,
}

const CASES: [Case; 3] = [
    // 2π · 1.1 / (1 · 0.1) = 69.115…: m = 70 (round and floor: 69).
    Case {
        r: 1.1,
        v: 1.0,
        dt: 0.1,
        m: 70,
    },
    // 2π · 3 / (2 · 0.05) = 60π = 188.495…: m = 189 (round and floor: 188).
    Case {
        r: 3.0,
        v: 2.0,
        dt: 0.05,
        m: 189,
    },
    // 2π · 10 / (5 · 0.25) = 16π = 50.265…: m = 51 (round and floor: 50).
    Case {
        r: 10.0,
        v: 5.0,
        dt: 0.25,
        m: 51,
    },
];

/// Lyapunov around a still target at the origin, from `(r, 0)` heading
/// south (clockwise, along the orbit), turning at up to 3 v/r per second.
fn fly(c: &Case, steps: u64) -> World {
    let text = format!(
        r#"
dt_s = {dt:?}
duration_s = {duration:?}
laws = ["lyapunov"]
[guidance]
standoff_radius = {r:?}
orbit = "cw"
[vehicle]
speed = {v:?}
turn_rate_max_deg_s = {omega_deg:?}
start = [{r:?}, 0.0]
heading_deg = -90.0
heading_mode = "rate-limited"
[target]
start = [0.0, 0.0]
[[target.legs]]
speed = 0.0
duration_s = 1.0
"#,
        dt = c.dt,
        duration = steps as f64 * c.dt,
        r = c.r,
        v = c.v,
        omega_deg = (3.0 * c.v / c.r).to_degrees(),
    );
    let s = common::scenario(&text, "orbit-window");
    assert_eq!(s.steps(), steps, "N = round(T/dt)");
    let mut w = World::new(&s);
    w.record_series();
    w.run_to_end();
    w
}

#[test]
fn the_window_is_ceil_of_one_orbit_in_steps() {
    for c in &CASES {
        let m_by_formula = (2.0 * std::f64::consts::PI * c.r / (c.v * c.dt)).ceil() as u64;
        assert_eq!(m_by_formula, c.m, "the hand value of m");
        // N = m: every sample is in the band, but j + m ≤ N has no j ≥ 1.
        let short = fly(c, c.m);
        let eps = 0.1 * c.r;
        for x in short.flights()[0].series() {
            assert!(
                x.radial_error.abs() <= eps,
                "r = {}: left the band at t = {} (e = {})",
                c.r,
                x.t,
                x.radial_error
            );
        }
        let m = short.metrics();
        assert_eq!(m[0].first_entry_time_s, Some(c.dt), "r = {}", c.r);
        assert_eq!(
            m[0].convergence_time_s, None,
            "r = {}: settled with N = m = {}",
            c.r, c.m
        );
        assert_eq!(m[0].rms_error_after_convergence, None);
        // N = m + 1: the window [1, m + 1] fits.
        let long = fly(c, c.m + 1);
        let max_e = long.flights()[0]
            .series()
            .iter()
            .map(|x| x.radial_error.abs())
            .fold(0.0, f64::max);
        assert!(max_e <= eps, "r = {}: left the band (max |e| {max_e})", c.r);
        let m = long.metrics();
        assert_eq!(
            m[0].convergence_time_s,
            Some(c.dt),
            "r = {}: not settled with N = m + 1 = {}",
            c.r,
            c.m + 1
        );
        assert_eq!(m[0].max_error_after_convergence, Some(max_e));
    }
}
