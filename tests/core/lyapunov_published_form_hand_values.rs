//! The Lyapunov field in its published form (maths §3) at points off the
//! circle, both orbit directions, against values worked out by hand.
//!
//! Counter-clockwise, with `k = −v / (ρ (ρ² + r²))`:
//! `V_L = k · [d_x (ρ² − r²) + 2ρr d_y,  d_y (ρ² − r²) − 2ρr d_x]`;
//! clockwise flips the sign of the two `2ρr` terms. Each case below writes
//! out ρ, ρ² − r², ρ² + r², 2ρr and k, then the bracket, then the product.
//! The paper's mistyped Eq. 1 (no 1/ρ, `2ρr²`, a flipped x sign) would give
//! other numbers at every one of these points.

use circumnav::field::lyapunov::lyapunov;
use circumnav::field::{
    BuiltinLaw, FieldConfig, GuidanceLaw, GuidanceParams, LawKind, Orbit, Part, TargetState,
};
use glam::DVec2;

struct Case {
    what: &'static str,
    r: f64,
    v: f64,
    d: DVec2,
    ccw: DVec2,
    cw: DVec2,
}

fn cases() -> Vec<Case> {
    vec![
        // r = 1, v = 2, d = (2, 0): ρ = 2, ρ² − r² = 3, ρ² + r² = 5, 2ρr = 4,
        // k = −2/(2·5) = −0.2.
        // ccw: [2·3 + 4·0, 0·3 − 4·2] = [6, −8]  → (−1.2, 1.6)
        // cw:  [2·3 − 4·0, 0·3 + 4·2] = [6, 8]   → (−1.2, −1.6)
        Case {
            what: "outside, on +x",
            r: 1.0,
            v: 2.0,
            d: DVec2::new(2.0, 0.0),
            ccw: DVec2::new(-1.2, 1.6),
            cw: DVec2::new(-1.2, -1.6),
        },
        // r = 1, v = 1, d = (0, 3): ρ = 3, ρ² − r² = 8, ρ² + r² = 10, 2ρr = 6,
        // k = −1/(3·10) = −1/30.
        // ccw: [0·8 + 6·3, 3·8 − 6·0] = [18, 24]  → (−0.6, −0.8)
        // cw:  [0·8 − 6·3, 3·8 + 6·0] = [−18, 24] → (0.6, −0.8)
        Case {
            what: "outside, on +y",
            r: 1.0,
            v: 1.0,
            d: DVec2::new(0.0, 3.0),
            ccw: DVec2::new(-0.6, -0.8),
            cw: DVec2::new(0.6, -0.8),
        },
        // r = 1, v = 1, d = (0.5, 0): ρ = 0.5, ρ² − r² = −0.75,
        // ρ² + r² = 1.25, 2ρr = 1, k = −1/(0.5·1.25) = −1.6.
        // ccw: [0.5·(−0.75) + 0, 0 − 1·0.5] = [−0.375, −0.5] → (0.6, 0.8)
        // cw:  [−0.375, 0 + 0.5]             = [−0.375, 0.5]  → (0.6, −0.8)
        // (inside: outward and along the orbit)
        Case {
            what: "inside, on +x",
            r: 1.0,
            v: 1.0,
            d: DVec2::new(0.5, 0.0),
            ccw: DVec2::new(0.6, 0.8),
            cw: DVec2::new(0.6, -0.8),
        },
        // r = 1, v = 5, d = (3, 4): ρ = 5, ρ² − r² = 24, ρ² + r² = 26,
        // 2ρr = 10, k = −5/(5·26) = −1/26.
        // ccw: [3·24 + 10·4, 4·24 − 10·3] = [112, 66]  → (−56/13, −33/13)
        // cw:  [3·24 − 10·4, 4·24 + 10·3] = [32, 126]  → (−16/13, −63/13)
        // (|V| = 65/13 = 5 both ways: 56² + 33² = 16² + 63² = 65²)
        Case {
            what: "outside, off the axes",
            r: 1.0,
            v: 5.0,
            d: DVec2::new(3.0, 4.0),
            ccw: DVec2::new(-56.0 / 13.0, -33.0 / 13.0),
            cw: DVec2::new(-16.0 / 13.0, -63.0 / 13.0),
        },
        // r = 5, v = 1, d = (0.6, 0.8): ρ = 1, ρ² − r² = −24, ρ² + r² = 26,
        // 2ρr = 10, k = −1/26.
        // ccw: [0.6·(−24) + 10·0.8, 0.8·(−24) − 10·0.6] = [−6.4, −25.2]
        //      → (6.4/26, 25.2/26) = (16/65, 63/65)
        // cw:  [−14.4 − 8, −19.2 + 6] = [−22.4, −13.2]
        //      → (22.4/26, 13.2/26) = (56/65, 33/65)
        Case {
            what: "inside, off the axes",
            r: 5.0,
            v: 1.0,
            d: DVec2::new(0.6, 0.8),
            ccw: DVec2::new(16.0 / 65.0, 63.0 / 65.0),
            cw: DVec2::new(56.0 / 65.0, 33.0 / 65.0),
        },
        // r = 5, v = 1, d = (3, 4), on the circle: ρ² − r² = 0, ρ² + r² = 50,
        // 2ρr = 50, k = −1/250.
        // ccw: [0 + 50·4, 0 − 50·3] = [200, −150] → (−0.8, 0.6) = (−d_y, d_x)/r
        // cw:  [−200, 150]                         → (0.8, −0.6)
        Case {
            what: "on the circle",
            r: 5.0,
            v: 1.0,
            d: DVec2::new(3.0, 4.0),
            ccw: DVec2::new(-0.8, 0.6),
            cw: DVec2::new(0.8, -0.6),
        },
    ]
}

#[track_caller]
fn assert_vec(got: DVec2, want: DVec2, what: &str) {
    assert!(
        (got - want).length() <= 1e-12 * want.length().max(1.0),
        "{what}: got {got}, by hand {want}"
    );
}

#[test]
fn the_field_function_gives_the_hand_values() {
    for c in cases() {
        assert_vec(
            lyapunov(c.d, c.r, c.v, Orbit::Ccw),
            c.ccw,
            &format!("{} ccw", c.what),
        );
        assert_vec(
            lyapunov(c.d, c.r, c.v, Orbit::Cw),
            c.cw,
            &format!("{} cw", c.what),
        );
    }
}

#[test]
fn the_builtin_law_gives_the_hand_values_around_a_still_target() {
    // A still target away from the origin, no wind: the `add` mode commands
    // V_L + (ċ − w) = V_L, so the law's vector is the field itself.
    let target = TargetState {
        position: DVec2::new(-2.0, 7.0),
        velocity: DVec2::ZERO,
    };
    for c in cases() {
        for (orbit, want) in [(Orbit::Ccw, c.ccw), (Orbit::Cw, c.cw)] {
            let cfg = FieldConfig {
                guidance: GuidanceParams {
                    standoff_radius: Some(c.r),
                    orbit,
                    ..Default::default()
                },
                vehicle_speed: c.v,
                ..Default::default()
            };
            let p = target.position + c.d;
            let what = format!("{} {orbit:?}", c.what);
            let s = BuiltinLaw(LawKind::Lyapunov).law_vector(&cfg, &target, p);
            assert_vec(s.vector, want, &what);
            assert!(!s.exact_fallback, "{what}: add mode never falls back");
            let part = cfg
                .part(LawKind::Lyapunov.law(), Part::Law, &target, p)
                .unwrap_or_else(|| panic!("{what}: no law part"));
            assert_vec(part, want, &what);
        }
    }
}

#[test]
fn the_centre_is_zero() {
    // ρ = 0: V_L := 0 (maths §3), never NaN.
    for orbit in [Orbit::Cw, Orbit::Ccw] {
        assert_eq!(lyapunov(DVec2::ZERO, 2.0, 3.0, orbit), DVec2::ZERO);
    }
}
