//! maths §10.5: for gvf-sum with L = 1, a point moving with exactly the
//! field's horizontal vector sees φ decay at `∇φ·V_h + ∂φ/∂t = −Gφ|∇φ|²`
//! (`∂φ/∂t = −∇φ·ċ`), on every implicit shape, rotated or not, typed or
//! built in, for any G, H, Δz, ċ and orbit.

use crate::common;
use crate::common::paths;

use circumnav::field::gvf::GvfMode;
use circumnav::field::path::ImplicitField;
use circumnav::field::{Orbit, TargetState};
use common::Rng;
use glam::DVec2;

#[test]
fn gvf_sum_decays_phi_at_the_designed_rate() {
    let mut rng = Rng::new(11);
    let mut checked = 0;
    for (name, path) in paths::implicit_paths() {
        for i in 0..2000 {
            let orbit = if i % 2 == 0 { Orbit::Cw } else { Orbit::Ccw };
            let g = rng.uniform(0.0, 3.0);
            let config = paths::config(g, rng.uniform(0.0, 3.0), 1.0, rng.uniform(0.0, 2.0), orbit);
            let target = TargetState {
                position: DVec2::new(rng.uniform(-20.0, 20.0), rng.uniform(-20.0, 20.0)),
                velocity: DVec2::new(rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0)),
            };
            let p =
                target.position + DVec2::new(rng.uniform(-60.0, 60.0), rng.uniform(-60.0, 60.0));
            let field = ImplicitField::<f64>::new(&path, &config, &target).expect("implicit");
            let (phi, grad) = field.phi_grad(p);
            let s = field.law(GvfMode::Sum, p);
            if !s.phi_finite || grad == DVec2::ZERO {
                continue;
            }
            let lhs = grad.dot(s.vector) + field.phi_time_derivative(p);
            let rhs = -g * phi * grad.length_squared();
            // Rounding: relative to the terms that were added up.
            let scale =
                grad.length() * s.vector.length() + grad.dot(target.velocity).abs() + rhs.abs();
            assert!(
                (lhs - rhs).abs() <= 1e-11 * scale + 1e-300,
                "{name}: {lhs} vs {rhs} at {p} (scale {scale})"
            );
            checked += 1;
        }
    }
    assert!(checked > 20_000, "only {checked} points checked");
}

#[test]
fn time_derivative_is_minus_gradient_dot_velocity() {
    // ∂φ/∂t at a fixed point: the path is drawn around c(t), so
    // φ(p − c(t + h)) − φ(p − c(t)) ≈ −h ∇φ·ċ. Checked against the shape's
    // own φ at two instants (a check of the sign; the field never differences).
    let mut rng = Rng::new(12);
    for (name, path) in paths::implicit_paths() {
        for _ in 0..200 {
            let c = DVec2::new(rng.uniform(-5.0, 5.0), rng.uniform(-5.0, 5.0));
            let v = DVec2::new(rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0));
            let p = c + DVec2::new(rng.uniform(-30.0, 30.0), rng.uniform(-30.0, 30.0));
            let config = paths::config(1.0, 1.0, 1.0, 1.0, Orbit::Cw);
            let target = TargetState {
                position: c,
                velocity: v,
            };
            let field = ImplicitField::<f64>::new(&path, &config, &target).expect("implicit");
            let h = 1e-6;
            let (Some((a, _)), Some((b, _))) =
                (path.phi_grad(p - c - v * h), path.phi_grad(p - c + v * h))
            else {
                panic!("implicit");
            };
            // a at t + h (centre c + vh), b at t − h.
            let want = (a - b) / (2.0 * h);
            let got = field.phi_time_derivative(p);
            if !(want.is_finite() && got.is_finite()) {
                continue;
            }
            assert!(
                (got - want).abs() <= 1e-4 * (1.0 + want.abs()),
                "{name}: ∂φ/∂t = {got}, differences say {want}"
            );
        }
    }
}
