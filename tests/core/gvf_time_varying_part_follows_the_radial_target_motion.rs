//! The time-varying part `V_tv = ((d·ċ)/ρ²) d` (maths §2) against hand values:
//! it is the radial part of the target's velocity, with the target's sign
//! (the paper's Eq. 19 has the opposite one), and zero for a target moving
//! tangentially. gvf-sum adds `L V_tv`, gvf-normalized `L û(V_tv)`.
//!
//! Every case is at `d = (3, 4)` (`ρ = 5`, `ρ² = 25`, `d̂ = (0.6, 0.8)`).

use crate::common;

use circumnav::field::gvf::{alpha1_time_derivative, time_varying};
use circumnav::field::{FieldConfig, GuidanceParams, LawKind, Part, TargetState};
use glam::DVec2;

struct Case {
    what: &'static str,
    cdot: DVec2,
    /// `V_tv` by hand.
    tv: DVec2,
    /// `û(V_tv)` by hand.
    unit: DVec2,
}

fn cases() -> [Case; 5] {
    [
        // ċ = (0.6, 0.8), outward: d·ċ = 1.8 + 3.2 = 5, 5/25 = 0.2,
        // V_tv = 0.2 (3, 4) = (0.6, 0.8) = ċ itself, size 1.
        Case {
            what: "radial, outward",
            cdot: DVec2::new(0.6, 0.8),
            tv: DVec2::new(0.6, 0.8),
            unit: DVec2::new(0.6, 0.8),
        },
        // ċ = (−0.3, −0.4), inward: d·ċ = −0.9 − 1.6 = −2.5, −2.5/25 = −0.1,
        // V_tv = (−0.3, −0.4), size 0.5, towards the target.
        Case {
            what: "radial, inward",
            cdot: DVec2::new(-0.3, -0.4),
            tv: DVec2::new(-0.3, -0.4),
            unit: DVec2::new(-0.6, -0.8),
        },
        // ċ = (−1, 0.75), tangential: d·ċ = −3 + 3 = 0: nothing.
        Case {
            what: "tangential",
            cdot: DVec2::new(-1.0, 0.75),
            tv: DVec2::ZERO,
            unit: DVec2::ZERO,
        },
        // ċ = (1, 0): d·ċ = 3, 3/25 = 0.12, V_tv = (0.36, 0.48), size 0.6
        // = |ċ| cos(angle between ċ and d) = 3/5.
        Case {
            what: "oblique, east",
            cdot: DVec2::new(1.0, 0.0),
            tv: DVec2::new(0.36, 0.48),
            unit: DVec2::new(0.6, 0.8),
        },
        // ċ = (0, −2): d·ċ = −8, −8/25 = −0.32, V_tv = (−0.96, −1.28), size 1.6.
        Case {
            what: "oblique, south",
            cdot: DVec2::new(0.0, -2.0),
            tv: DVec2::new(-0.96, -1.28),
            unit: DVec2::new(-0.6, -0.8),
        },
    ]
}

const D: DVec2 = DVec2::new(3.0, 4.0);

#[track_caller]
fn assert_vec(got: DVec2, want: DVec2, what: &str) {
    assert!(
        (got - want).length() <= 1e-12,
        "{what}: got {got}, by hand {want}"
    );
}

#[test]
fn the_part_function_gives_the_hand_values() {
    for c in cases() {
        let v = time_varying(D, c.cdot);
        assert_eq!(v.z, 0.0, "{}: V_tv is horizontal", c.what);
        assert_vec(v.truncate(), c.tv, c.what);
    }
    // The surface moves at ∂α1/∂t = −2 d·ċ; for ċ = (0.6, 0.8) that is −10,
    // and ∇α1·V_tv = 2d·V_tv = 2 (1.8 + 3.2) = 10 cancels it.
    common::assert_close(
        alpha1_time_derivative(D, DVec2::new(0.6, 0.8)),
        -10.0,
        1e-12,
        "∂α1/∂t",
    );
}

#[test]
fn both_gvf_laws_add_it_with_its_gain() {
    // Target at (1, −1), vehicle at (4, 3): d = (3, 4) exactly. L = 2.
    let cfg = FieldConfig {
        guidance: GuidanceParams {
            standoff_radius: Some(2.0),
            l: 2.0,
            ..Default::default()
        },
        vehicle_speed: 1.0,
        ..Default::default()
    };
    let p = DVec2::new(4.0, 3.0);
    for c in cases() {
        let target = TargetState {
            position: DVec2::new(1.0, -1.0),
            velocity: c.cdot,
        };
        let part = |law: &dyn circumnav::field::GuidanceLaw| {
            cfg.part(law, Part::TimeVarying, &target, p)
                .unwrap_or_else(|| panic!("{} has a time-varying part", law.name()))
        };
        assert_vec(
            part(LawKind::GvfSum.law()),
            2.0 * c.tv,
            &format!("gvf-sum, {}", c.what),
        );
        assert_vec(
            part(LawKind::GvfNormalized.law()),
            2.0 * c.unit,
            &format!("gvf-normalized, {}", c.what),
        );
    }
}

#[test]
fn the_wind_does_not_enter_it() {
    // V_tv is the target's own motion (ċ), not ċ − w: the wind is for
    // Lyapunov's correction only.
    let mut cfg = FieldConfig {
        guidance: GuidanceParams::default(),
        vehicle_speed: 1.0,
        ..Default::default()
    };
    let target = TargetState {
        position: DVec2::ZERO,
        velocity: DVec2::new(0.6, 0.8),
    };
    let calm = cfg.part(LawKind::GvfSum.law(), Part::TimeVarying, &target, D);
    cfg.wind = DVec2::new(-0.5, 0.25);
    let windy = cfg.part(LawKind::GvfSum.law(), Part::TimeVarying, &target, D);
    assert_eq!(calm, windy);
    assert_vec(windy.unwrap_or_default(), DVec2::new(0.6, 0.8), "with wind");
}
