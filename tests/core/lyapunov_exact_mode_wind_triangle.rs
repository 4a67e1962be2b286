//! Lyapunov's `exact` mode (maths §3): with `ĥ = V_L/|V_L|`, `c = ċ − w`,
//! `D = (ĥ·c)² + v² − |c|²` and `α = −ĥ·c + √D`, the command is `α ĥ + c`
//! (length v, and command − c along ĥ) when `D ≥ 0` and `α > 0`, else the
//! `add` command `V_L + c`, counted in `exact_fallback_fraction`.

use crate::common;

use circumnav::field::lyapunov::lyapunov_moving;
use circumnav::field::{
    BuiltinLaw, FieldConfig, GuidanceLaw, GuidanceParams, LawKind, LyapunovMode, Orbit, TargetState,
};
use circumnav::sim::World;
use common::Rng;
use glam::DVec2;

#[track_caller]
fn assert_vec(got: DVec2, want: DVec2, what: &str) {
    assert!(
        (got - want).length() <= 1e-12 * want.length().max(1.0),
        "{what}: got {got}, by hand {want}"
    );
}

#[test]
fn hand_values_where_the_triangle_has_a_solution() {
    // ĥ = (1, 0) (V_L = (0.5, 0): only its direction counts), c = (0, 0.6),
    // v = 1: ĥ·c = 0, D = 0 + 1 − 0.36 = 0.64, α = 0.8,
    // command = 0.8 (1, 0) + (0, 0.6) = (0.8, 0.6).
    let (cmd, fb) = lyapunov_moving(
        DVec2::new(0.5, 0.0),
        DVec2::new(0.0, 0.6),
        1.0,
        LyapunovMode::Exact,
    );
    assert!(!fb);
    assert_vec(cmd, DVec2::new(0.8, 0.6), "crosswind");
    // ĥ = (0, 1), c = (0.6, −0.5), v = 1: ĥ·c = −0.5,
    // D = 0.25 + 1 − (0.36 + 0.25) = 0.64, α = 0.5 + 0.8 = 1.3,
    // command = (0, 1.3) + (0.6, −0.5) = (0.6, 0.8).
    let (cmd, fb) = lyapunov_moving(
        DVec2::new(0.0, 3.0),
        DVec2::new(0.6, -0.5),
        1.0,
        LyapunovMode::Exact,
    );
    assert!(!fb);
    assert_vec(cmd, DVec2::new(0.6, 0.8), "head-on quartering");
    // D = 0 exactly: ĥ = (1, 0), c = (−0.75, 1), v = 1:
    // D = 0.5625 + 1 − 1.5625 = 0, α = 0.75 > 0, command = (0, 1).
    let (cmd, fb) = lyapunov_moving(
        DVec2::new(1.0, 0.0),
        DVec2::new(-0.75, 1.0),
        1.0,
        LyapunovMode::Exact,
    );
    assert!(!fb, "D = 0 has a solution");
    assert_vec(cmd, DVec2::new(0.0, 1.0), "D = 0");
    // A target faster than the vehicle but coming towards it along ĥ:
    // ĥ = (1, 0), c = (−2, 0), v = 1: D = 4 + 1 − 4 = 1, α = 2 + 1 = 3,
    // command = (3 − 2, 0) = (1, 0).
    let (cmd, fb) = lyapunov_moving(
        DVec2::new(1.0, 0.0),
        DVec2::new(-2.0, 0.0),
        1.0,
        LyapunovMode::Exact,
    );
    assert!(!fb);
    assert_vec(cmd, DVec2::new(1.0, 0.0), "|c| > v, solvable");
}

#[test]
fn hand_values_where_it_falls_back_to_add() {
    let v_l = DVec2::new(1.0, 0.0);
    // D < 0: c = (0, 2), v = 1: D = 0 + 1 − 4 = −3. add: (1, 0) + (0, 2).
    let (cmd, fb) = lyapunov_moving(v_l, DVec2::new(0.0, 2.0), 1.0, LyapunovMode::Exact);
    assert!(fb, "D < 0 must fall back");
    assert_vec(cmd, DVec2::new(1.0, 2.0), "D < 0");
    // α < 0: c = (2, 0), v = 1: D = 4 + 1 − 4 = 1, α = −2 + 1 = −1.
    let (cmd, fb) = lyapunov_moving(v_l, DVec2::new(2.0, 0.0), 1.0, LyapunovMode::Exact);
    assert!(fb, "α < 0 must fall back");
    assert_vec(cmd, DVec2::new(3.0, 0.0), "α < 0");
    // α = 0 exactly: c = (1, 0), v = 1: D = 1 + 1 − 1 = 1, α = −1 + 1 = 0,
    // not > 0.
    let (cmd, fb) = lyapunov_moving(v_l, DVec2::new(1.0, 0.0), 1.0, LyapunovMode::Exact);
    assert!(fb, "α = 0 must fall back");
    assert_vec(cmd, DVec2::new(2.0, 0.0), "α = 0");
    // `add` itself never reports a fallback.
    let (cmd, fb) = lyapunov_moving(v_l, DVec2::new(0.0, 2.0), 1.0, LyapunovMode::Add);
    assert!(!fb);
    assert_vec(cmd, DVec2::new(1.0, 2.0), "add");
}

#[test]
fn a_solved_command_has_length_v_and_its_relative_velocity_along_h() {
    let mut rng = Rng::new(3);
    let (mut solved, mut fell_back) = (0, 0);
    for _ in 0..20_000 {
        let v = rng.uniform(0.2, 10.0);
        let h = DVec2::from_angle(rng.uniform(-3.2, 3.2));
        let c = DVec2::new(rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5)) * v;
        let v_l = h * rng.uniform(0.1, 5.0);
        let (cmd, fb) = lyapunov_moving(v_l, c, v, LyapunovMode::Exact);
        let hc = h.dot(c);
        let disc = hc * hc + v * v - c.length_squared();
        let alpha = -hc + disc.max(0.0).sqrt();
        // Far from the boundary the decision is unambiguous.
        let clear = disc.abs() > 1e-9 * v * v && alpha.abs() > 1e-9 * v;
        if !fb {
            solved += 1;
            common::assert_close(cmd.length(), v, 1e-12 * v, "|command|");
            let rel = cmd - c;
            assert!(
                rel.perp_dot(h).abs() <= 1e-12 * v * (1.0 + c.length() / v),
                "command − c not along ĥ: {rel} vs {h}"
            );
            assert!(rel.dot(h) > 0.0, "command − c points against ĥ");
            assert!(!clear || (disc >= 0.0 && alpha > 0.0));
        } else {
            fell_back += 1;
            assert!(!clear || disc < 0.0 || alpha <= 0.0, "fell back needlessly");
            assert_vec(cmd, v_l + c, "fallback is add");
        }
    }
    assert!(
        solved > 0 && fell_back > 0,
        "{solved} solved, {fell_back} fell back"
    );
}

#[test]
fn the_builtin_law_uses_target_velocity_minus_wind() {
    // r = 1, v = 2, ccw, d = (2, 0): V_L = (−1.2, 1.6) (see
    // lyapunov_published_form_hand_values.rs), ĥ = (−0.6, 0.8).
    // c = (0.96, 0.72) is across ĥ (ĥ·c = −0.576 + 0.576 = 0), |c| = 1.2:
    // D = 4 − 1.44 = 2.56, α = 1.6,
    // command = 1.6 (−0.6, 0.8) + (0.96, 0.72) = (0, 2).
    let law = BuiltinLaw(LawKind::Lyapunov);
    let cfg = |wind: DVec2| FieldConfig {
        guidance: GuidanceParams {
            standoff_radius: Some(1.0),
            orbit: Orbit::Ccw,
            lyapunov_mode: LyapunovMode::Exact,
            ..Default::default()
        },
        vehicle_speed: 2.0,
        wind,
        ..Default::default()
    };
    let target = TargetState {
        position: DVec2::new(1.0, 1.0),
        velocity: DVec2::new(1.0, 0.72),
    };
    let p = DVec2::new(3.0, 1.0);
    // ċ = (1, 0.72), w = (0.04, 0): c = (0.96, 0.72).
    let s = law.law_vector(&cfg(DVec2::new(0.04, 0.0)), &target, p);
    assert!(!s.exact_fallback);
    assert_vec(s.vector, DVec2::new(0.0, 2.0), "with the wind");
    // Only the wind changes: w = (−1.96, 0) makes c = (2.96, 0.72),
    // |c|² = 8.7616 + 0.5184 = 9.28, ĥ·c = −1.776 + 0.576 = −1.2,
    // D = 1.44 + 4 − 9.28 = −3.84 < 0: fall back to
    // V_L + c = (−1.2 + 2.96, 1.6 + 0.72) = (1.76, 2.32).
    let s = law.law_vector(&cfg(DVec2::new(-1.96, 0.0)), &target, p);
    assert!(s.exact_fallback, "the wind alone should make it fall back");
    assert_vec(s.vector, DVec2::new(1.76, 2.32), "fallback");
    assert!(law.reports_exact_fallback(&cfg(DVec2::ZERO)));
}

/// The Lyapunov field as maths §3 prints it, written out again here (ccw).
fn v_l_by_spec(d: DVec2, r: f64, v: f64) -> DVec2 {
    let rho2 = d.length_squared();
    let rho = rho2.sqrt();
    if rho == 0.0 {
        return DVec2::ZERO;
    }
    let k = -v / (rho * (rho2 + r * r));
    let cross = 2.0 * rho * r;
    k * DVec2::new(
        d.x * (rho2 - r * r) + cross * d.y,
        d.y * (rho2 - r * r) - cross * d.x,
    )
}

/// A target that runs back and forth past the vehicle, faster than it
/// relative to the air (1.1 east and west in 4 s legs, with a wind of 0.05
/// towards the west, so c = ċ − w = (1.15, 0) or (−1.05, 0)) for 32 s, then
/// still (c = (0.05, 0), slower than v = 1: never falls back). While
/// |c| > v the triangle has a solution only where ĥ points against c
/// closely enough (|ĥ·c| ≥ √(|c|² − v²), ĥ·c < 0), so the vehicle falls back
/// part of that time. 60 s, dt 0.1.
const FAST_TARGET: &str = r#"
dt_s = 0.1
duration_s = 60.0
laws = ["lyapunov"]
[guidance]
standoff_radius = 4.0
orbit = "ccw"
lyapunov_mode = "exact"
[vehicle]
speed = 1.0
turn_rate_max_deg_s = 20.0
start = [-6.0, 2.0]
heading_deg = 0.0
heading_mode = "rate-limited"
[wind]
speed = 0.05
direction_deg = 180.0
[target]
start = [0.0, 0.0]
after_last_leg = "stop"
[[target.legs]]
heading_deg = 0.0
speed = 1.1
duration_s = 4.0
[[target.legs]]
heading_deg = 180.0
speed = 1.1
duration_s = 4.0
[[target.legs]]
heading_deg = 0.0
speed = 1.1
duration_s = 4.0
[[target.legs]]
heading_deg = 180.0
speed = 1.1
duration_s = 4.0
[[target.legs]]
heading_deg = 0.0
speed = 1.1
duration_s = 4.0
[[target.legs]]
heading_deg = 180.0
speed = 1.1
duration_s = 4.0
[[target.legs]]
heading_deg = 0.0
speed = 1.1
duration_s = 4.0
[[target.legs]]
heading_deg = 180.0
speed = 1.1
duration_s = 4.0
"#;

#[test]
fn the_fallback_fraction_is_the_share_of_steps_that_fell_back() {
    let s = common::scenario(FAST_TARGET, "exact-fallback");
    let mut world = World::new(&s);
    world.record_series();
    world.run_to_end();
    let flight = &world.flights()[0];
    let series = flight.series();
    assert_eq!(series.len(), 600);
    let wind = 0.05 * DVec2::from_angle(180f64.to_radians());
    // Count it from the recorded flight and the field as maths §3 writes it:
    // step k is commanded at p_{k−1} with the target at t_{k−1} (its
    // position as recorded after step k − 1, its velocity by hand from the
    // legs: east on [0, 4), west on [4, 8), ..., still from 32 s).
    let (mut count, mut solved_fast, mut near_boundary) = (0u64, 0u64, 0u64);
    let mut p_prev = s.vehicle.start;
    let mut c_prev = DVec2::ZERO;
    for (i, sample) in series.iter().enumerate() {
        // t_{k−1} = (k − 1)·0.1 with k = i + 1; the leg index is
        // floor(t/4) = floor(i/40), exact in integers.
        let cdot = match i / 40 {
            leg @ 0..=7 if leg % 2 == 0 => DVec2::new(1.1, 0.0),
            0..=7 => DVec2::new(-1.1, 0.0),
            _ => DVec2::ZERO,
        };
        let c = cdot - wind;
        let h = v_l_by_spec(p_prev - c_prev, 4.0, 1.0).normalize_or_zero();
        let hc = h.dot(c);
        let disc = hc * hc + 1.0 - c.length_squared();
        let alpha = -hc + disc.max(0.0).sqrt();
        if !(disc >= 0.0 && alpha > 0.0) {
            count += 1;
        } else if c.length() > 1.0 {
            solved_fast += 1;
        }
        if disc.abs() < 1e-9 || alpha.abs() < 1e-9 {
            near_boundary += 1;
        }
        p_prev = sample.position;
        c_prev = sample.target;
    }
    let fraction = flight
        .metrics()
        .exact_fallback_fraction
        .unwrap_or_else(|| panic!("exact mode must report exact_fallback_fraction"));
    println!(
        "fell back in {count} of 600 steps; solved in {solved_fast} steps with |c| > v; \
         {near_boundary} too close to call"
    );
    assert_eq!(
        near_boundary, 0,
        "a step too close to call: move the scenario"
    );
    // Part of the time, and not simply whenever |c| ≥ v.
    assert!(
        count > 0 && solved_fast > 0,
        "{count} fell back, {solved_fast} solved with |c| > v"
    );
    assert_eq!(
        fraction,
        count as f64 / 600.0,
        "reported {fraction}, counted {count}/600"
    );
    // The add mode reports none.
    let add = common::scenario(
        &FAST_TARGET.replace(r#"lyapunov_mode = "exact""#, r#"lyapunov_mode = "add""#),
        "add",
    );
    assert_eq!(add.guidance.lyapunov_mode, LyapunovMode::Add);
    let mut world = World::new(&add);
    world.run_to_end();
    assert_eq!(world.metrics()[0].exact_fallback_fraction, None);
}
