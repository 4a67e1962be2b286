//! The testable properties of maths §2–3, on random points and parameters.

use crate::common;
use circumnav::choice::Choice as _;

use circumnav::field::gvf::{self, alpha1_time_derivative};
use circumnav::field::lyapunov::lyapunov;
use circumnav::field::{
    BuiltinLaw, FieldConfig, GuidanceLaw, GuidanceParams, LawKind, Orbit, Part, TargetState,
};
use common::{Rng, assert_close};
use glam::DVec2;

fn config(rng: &mut Rng, orbit: Orbit) -> FieldConfig {
    FieldConfig {
        guidance: GuidanceParams {
            standoff_radius: Some(rng.uniform(0.5, 30.0)),
            g: rng.uniform(0.0, 5.0),
            h: rng.uniform(0.0, 5.0),
            l: 1.0,
            plane_offset: rng.uniform(0.0, 3.0),
            orbit,
            ..Default::default()
        },
        vehicle_speed: rng.uniform(0.5, 20.0),
        wind: DVec2::ZERO,
        obstacles: vec![],
        geometry: None,
        path: None,
    }
}

fn target(rng: &mut Rng) -> TargetState {
    TargetState {
        position: DVec2::new(rng.uniform(-20.0, 20.0), rng.uniform(-20.0, 20.0)),
        velocity: DVec2::new(rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0)),
    }
}

#[test]
fn time_varying_part_cancels_the_moving_surface() {
    // ∇α1·V_tv = −∂α1/∂t for any point and target velocity.
    let mut rng = Rng::new(1);
    for _ in 0..10_000 {
        let d = DVec2::new(rng.uniform(-50.0, 50.0), rng.uniform(-50.0, 50.0));
        let v = DVec2::new(rng.uniform(-5.0, 5.0), rng.uniform(-5.0, 5.0));
        let tv = gvf::time_varying(d, v).truncate();
        let lhs = (2.0 * d).dot(tv);
        let rhs = -alpha1_time_derivative(d, v);
        assert_close(lhs, rhs, 1e-10 * (1.0 + rhs.abs()), "∇α1·V_tv vs −∂α1/∂t");
    }
}

#[test]
fn gvf_sum_decays_alpha1_at_the_designed_rate() {
    // ∇α1·V_h + ∂α1/∂t = −4Gρ²α1 for gvf-sum with L = 1.
    let mut rng = Rng::new(2);
    for i in 0..10_000 {
        let orbit = if i % 2 == 0 { Orbit::Cw } else { Orbit::Ccw };
        let cfg = config(&mut rng, orbit);
        let tgt = target(&mut rng);
        let p = tgt.position + DVec2::new(rng.uniform(-40.0, 40.0), rng.uniform(-40.0, 40.0));
        let d = p - tgt.position;
        let v = BuiltinLaw(LawKind::GvfSum).law_vector(&cfg, &tgt, p).vector;
        let r = cfg.circle_radius().expect("a circle");
        let alpha1 = d.length_squared() - r * r;
        let lhs = (2.0 * d).dot(v) + alpha1_time_derivative(d, tgt.velocity);
        let rhs = -4.0 * cfg.guidance.g * d.length_squared() * alpha1;
        // Rounding: the terms are as large as 4G ρ² |α1| + 4Hρ² + ...
        let scale = 4.0
            * (cfg.guidance.g * d.length_squared() * alpha1.abs()
                + cfg.guidance.h * d.length_squared()
                + d.length() * tgt.velocity.length())
            + 1.0;
        assert_close(lhs, rhs, 1e-12 * scale, "α1 decay");
    }
}

#[test]
fn gvf_normalized_does_not_keep_the_designed_rate() {
    // The property is specific to the sum: check it fails for the normalized
    // mode somewhere (so the test above is not vacuous).
    let mut rng = Rng::new(3);
    let mut violations = 0;
    for _ in 0..1000 {
        let cfg = config(&mut rng, Orbit::Cw);
        let tgt = target(&mut rng);
        let p = tgt.position + DVec2::new(rng.uniform(-40.0, 40.0), rng.uniform(-40.0, 40.0));
        let d = p - tgt.position;
        let v = BuiltinLaw(LawKind::GvfNormalized)
            .law_vector(&cfg, &tgt, p)
            .vector;
        let r = cfg.circle_radius().expect("a circle");
        let alpha1 = d.length_squared() - r * r;
        let lhs = (2.0 * d).dot(v) + alpha1_time_derivative(d, tgt.velocity);
        let rhs = -4.0 * cfg.guidance.g * d.length_squared() * alpha1;
        if (lhs - rhs).abs() > 1e-6 * (1.0 + rhs.abs()) {
            violations += 1;
        }
    }
    // maths §2: "It does not hold for gvf-normalized": one point where it
    // fails is the whole claim; how many fail depends on the draws.
    println!("{violations} of 1000 points break the rate for gvf-normalized");
    assert!(
        violations > 0,
        "gvf-normalized kept gvf-sum's rate everywhere"
    );
}

#[test]
fn lyapunov_speed_is_the_airspeed_everywhere() {
    let mut rng = Rng::new(4);
    for i in 0..10_000 {
        let orbit = if i % 2 == 0 { Orbit::Cw } else { Orbit::Ccw };
        let r = rng.uniform(0.1, 50.0);
        let v = rng.uniform(0.1, 30.0);
        let scale = 10f64.powf(rng.uniform(-4.0, 3.0));
        let d = DVec2::new(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)) * scale;
        if d == DVec2::ZERO {
            continue;
        }
        let vl = lyapunov(d, r, v, orbit);
        assert_close(vl.length(), v, 1e-12 * v, "|V_L|");
    }
    assert_eq!(lyapunov(DVec2::ZERO, 1.0, 1.0, Orbit::Cw), DVec2::ZERO);
}

#[test]
fn lyapunov_is_tangent_on_the_circle_inward_far_outward_near() {
    let (r, v) = (4.0, 2.0);
    for k in 0..64 {
        let a = k as f64 / 64.0 * std::f64::consts::TAU;
        let u = DVec2::from_angle(a);
        let ccw = lyapunov(u * r, r, v, Orbit::Ccw);
        let want = (v / r) * DVec2::new(-u.y * r, u.x * r);
        assert!(
            (ccw - want).length() < 1e-12,
            "ccw tangent at {a}: {ccw} vs {want}"
        );
        let cw = lyapunov(u * r, r, v, Orbit::Cw);
        assert!((cw + want).length() < 1e-12, "cw tangent at {a}");
        // Far away: towards the centre; near the centre: outward.
        let far = lyapunov(u * 1e4, r, v, Orbit::Ccw);
        assert!(far.normalize_or_zero().dot(-u) > 0.999, "far at {a}");
        let near = lyapunov(u * 1e-3, r, v, Orbit::Ccw);
        assert!(near.normalize_or_zero().dot(u) > 0.999, "near at {a}");
    }
}

#[test]
fn every_law_circulates_the_chosen_way_around_a_still_target() {
    let mut rng = Rng::new(5);
    for orbit in [Orbit::Cw, Orbit::Ccw] {
        for _ in 0..200 {
            let cfg = config(&mut rng, orbit);
            let tgt = TargetState {
                position: DVec2::new(rng.uniform(-10.0, 10.0), rng.uniform(-10.0, 10.0)),
                velocity: DVec2::ZERO,
            };
            let r = cfg.circle_radius().expect("a circle");
            let u = DVec2::from_angle(rng.uniform(0.0, std::f64::consts::TAU));
            let p = tgt.position + u * r;
            for &law in LawKind::ALL {
                let v = BuiltinLaw(law).law_vector(&cfg, &tgt, p).vector;
                // z of u × v: positive counter-clockwise.
                let cross = u.perp_dot(v.normalize_or_zero());
                let want = if orbit == Orbit::Ccw { 1.0 } else { -1.0 };
                if cfg.guidance.h > 1e-3 || law == LawKind::Lyapunov {
                    assert!(cross * want > 0.99, "{law} {orbit:?}: cross {cross}");
                }
            }
        }
    }
}

#[test]
fn convergence_points_at_the_circle_from_both_sides() {
    let r = 3.0;
    for k in 0..32 {
        let u = DVec2::from_angle(k as f64 * 0.2);
        for rho in [0.1, 1.0, 2.9, 3.1, 5.0, 100.0] {
            let c = gvf::convergence(u * rho, r, 1.0);
            let radial = c.truncate().dot(u);
            if rho < r {
                assert!(radial > 0.0, "inside at ρ = {rho}: {radial}");
            } else {
                assert!(radial < 0.0, "outside at ρ = {rho}: {radial}");
            }
            assert!(
                c.truncate().perp_dot(u).abs() < 1e-9 * c.length(),
                "not radial"
            );
            assert_eq!(c.z, -1.0);
        }
    }
}

#[test]
fn normalized_mode_drops_zero_length_parts() {
    let cfg = FieldConfig {
        guidance: GuidanceParams {
            standoff_radius: Some(2.0),
            plane_offset: 0.0,
            ..Default::default()
        },
        vehicle_speed: 1.0,
        ..Default::default()
    };
    let still = TargetState::default();
    let p = DVec2::new(0.0, 2.0); // on the circle: V_conv = 0 with Δz = 0
    let law = LawKind::GvfNormalized;
    let conv = cfg.part(law.law(), Part::Convergence, &still, p);
    let tv = cfg.part(law.law(), Part::TimeVarying, &still, p);
    let circ = cfg.part(law.law(), Part::Circulation, &still, p);
    assert_eq!(conv, Some(DVec2::ZERO));
    assert_eq!(tv, Some(DVec2::ZERO));
    let circ = circ.unwrap_or_default();
    assert_close(circ.length(), 1.0, 1e-15, "û(V_circ)");
    let v = cfg
        .part(law.law(), Part::Law, &still, p)
        .unwrap_or_default();
    assert_eq!(v, circ, "the law is the circulation part alone");
    // Tangential target motion: V_tv = 0 too.
    let tangential = TargetState {
        position: DVec2::ZERO,
        velocity: DVec2::new(1.0, 0.0),
    };
    assert_eq!(
        cfg.part(law.law(), Part::TimeVarying, &tangential, p),
        Some(DVec2::ZERO)
    );
    // GVF parts do not exist for Lyapunov.
    assert_eq!(
        cfg.part(LawKind::Lyapunov.law(), Part::Convergence, &still, p),
        None
    );
}

#[test]
fn the_centre_is_a_zero_of_every_gvf_part() {
    let cfg = FieldConfig {
        guidance: GuidanceParams::default(),
        vehicle_speed: 1.0,
        ..Default::default()
    };
    let moving = TargetState {
        position: DVec2::new(1.0, 1.0),
        velocity: DVec2::new(0.3, -0.2),
    };
    for law in [LawKind::GvfSum, LawKind::GvfNormalized] {
        for &part in Part::ALL {
            assert_eq!(
                cfg.part(law.law(), part, &moving, moving.position),
                Some(DVec2::ZERO),
                "{law} {part:?}"
            );
        }
    }
}
