//! Hand values of every built-in shape's φ and ∇φ, and of each path law's
//! vector, at ψ = 30° (not a symmetry of any shape here, so ψ and −ψ give
//! different numbers), with a moving target, unequal gains (G ≠ H,
//! k1 ≠ k2) and β ≠ 1 (maths §10.2, §10.5, §10.6). Every expected value is
//! worked below from the formulas, not from the code.
//!
//! Rotation: a world offset `d` is `d' = R(−ψ)d` in the path frame and a
//! path-frame gradient `g'` is `R(ψ)g'` in the world, with
//! `R(30°) = [[√3/2, −½], [½, √3/2]]`.

use crate::common::paths;

use circumnav::field::path::{GvfMode, ImplicitField, ParametricField, ParametricGains, Shape};
use circumnav::field::{FieldConfig, GuidanceParams, Orbit, TargetState};
use glam::DVec2;
use paths::{path, typed};

const PSI: f64 = std::f64::consts::FRAC_PI_6;

fn s3() -> f64 {
    3f64.sqrt()
}

/// `R(30°) v`, written out.
fn rot(v: (f64, f64)) -> DVec2 {
    let (c, s) = (s3() / 2.0, 0.5);
    DVec2::new(c * v.0 - s * v.1, s * v.0 + c * v.1)
}

#[track_caller]
fn close(what: &str, got: DVec2, want: DVec2, tol: f64) {
    assert!(
        (got - want).length() <= tol * (1.0 + want.length()),
        "{what}: got {got}, want {want}"
    );
}

#[track_caller]
fn check_shape(shape: Shape, local: (f64, f64), phi: f64, grad_local: (f64, f64)) {
    let p = path(shape, PSI);
    let d = rot(local);
    let (got, g) = p.phi_grad(d).expect("implicit");
    assert!(
        (got - phi).abs() <= 1e-12 * (1.0 + phi.abs()),
        "{:?} φ at d' {local:?} = {got}, want {phi}",
        p.kind()
    );
    close(
        &format!("{:?} ∇φ at d' {local:?}", p.kind()),
        g,
        rot(grad_local),
        1e-12,
    );
    // The mirror rotation −ψ would put d' elsewhere: the same world d
    // must not give the same φ there (the point tells ψ from −ψ).
    let mirror = path(p.shape().clone(), -PSI);
    let (phi_m, _) = mirror.phi_grad(d).expect("implicit");
    assert!(
        (phi_m - phi).abs() > 1e-6,
        "{:?}: d' {local:?} does not tell ψ from −ψ",
        p.kind()
    );
}

#[test]
fn every_implicit_shape_rotated_by_30_degrees() {
    // Circle r = 3, d' = (1, 2): 1 + 4 − 9 = −4, ∇' = (2, 4). A circle is
    // symmetric under any rotation, so only its gradient's frame is
    // checked (the mirror test is skipped for it).
    let c = path(Shape::Circle { r: 3.0 }, PSI);
    let (phi, g) = c.phi_grad(rot((1.0, 2.0))).expect("implicit");
    assert!((phi + 4.0).abs() < 1e-12, "circle φ = {phi}");
    close("circle ∇φ", g, rot((2.0, 4.0)), 1e-12);
    // Ellipse a = 4, b = 2, d' = (2, 1): ab((x/a)² + (y/b)² − 1)
    // = 8(¼ + ¼ − 1) = −4; ∇' = ab(2x/a², 2y/b²) = 8(¼, ½) = (2, 4).
    check_shape(
        Shape::Ellipse { a: 4.0, b: 2.0 },
        (2.0, 1.0),
        -4.0,
        (2.0, 4.0),
    );
    // Superellipse a = 2, b = 1, n = 4, d' = (1, 1):
    // 2(|½|⁴ + 1 − 1) = ⅛; ∂x = b n |x/a|³ = 4/8 = ½; ∂y = a n |y/b|³ = 8.
    check_shape(
        Shape::Superellipse {
            a: 2.0,
            b: 1.0,
            n: 4.0,
        },
        (1.0, 1.0),
        0.125,
        (0.5, 8.0),
    );
    // Superellipse n = 3 (odd, |·| matters), a = 1, b = 2, d' = (−1, 1):
    // ab = 2; 2(|−1|³ + |½|³ − 1) = 2·⅛ = ¼;
    // ∂x = b n |u|ⁿ⁻² u = 2·3·1·(−1) = −6; ∂y = a n |v| v = 3·½·½ = ¾.
    check_shape(
        Shape::Superellipse {
            a: 1.0,
            b: 2.0,
            n: 3.0,
        },
        (-1.0, 1.0),
        0.25,
        (-6.0, 0.75),
    );
    // Cassini a = 1, b = √2, d' = (1, 1): P = (x−a)² + y² = 1,
    // Q = (x+a)² + y² = 5, φ = (PQ − b⁴)/b² = (5 − 4)/2 = ½;
    // ∂x = 2((x−a)Q + (x+a)P)/b² = 2(0 + 2)/2 = 2; ∂y = 2y(P + Q)/b² = 6.
    check_shape(
        Shape::Cassini {
            a: 1.0,
            b: 2f64.sqrt(),
        },
        (1.0, 1.0),
        0.5,
        (2.0, 6.0),
    );
    // Gerono a = 2, d' = (2, 1): x⁴/a² − (x² − y²) = 4 − 3 = 1;
    // ∂x = 4x³/a² − 2x = 8 − 4 = 4; ∂y = 2y = 2.
    check_shape(Shape::Gerono { a: 2.0 }, (2.0, 1.0), 1.0, (4.0, 2.0));
    // Line offset 1.5, d' = (3, 1): y − 1.5 = −½; ∇' = (0, 1).
    check_shape(Shape::Line { offset: 1.5 }, (3.0, 1.0), -0.5, (0.0, 1.0));
    // Typed x²/9 + y − 1 at d' = (3, 2): 1 + 2 − 1 = 2; ∇' = (2x/9, 1) = (⅔, 1).
    let t = typed("x^2/9 + y - 1", PSI);
    let (phi, g) = t.phi_grad(rot((3.0, 2.0))).expect("implicit");
    assert!((phi - 2.0).abs() < 1e-12, "typed φ = {phi}");
    close("typed ∇φ", g, rot((2.0 / 3.0, 1.0)), 1e-12);
}

/// The target at (1, −1) moving at ċ = (0.5, 0); gains G = 2, H = 3, L = 1.
fn moving() -> TargetState {
    TargetState {
        position: DVec2::new(1.0, -1.0),
        velocity: DVec2::new(0.5, 0.0),
    }
}

fn gains(orbit: Orbit) -> FieldConfig {
    FieldConfig {
        guidance: GuidanceParams {
            g: 2.0,
            h: 3.0,
            l: 1.0,
            plane_offset: 0.5,
            orbit,
            ..Default::default()
        },
        vehicle_speed: 1.5,
        wind: DVec2::new(0.0, 0.2),
        ..Default::default()
    }
}

#[test]
fn gvf_sum_and_normalized_on_an_ellipse_at_30_degrees_with_a_moving_target() {
    // Ellipse a = 4, b = 2 at ψ = 30°; the point with d' = (2, 1), so
    // φ = −4, ∇' = (2, 4), world ∇φ = R(30°)(2, 4) = (√3 − 2, 1 + 2√3),
    // |∇φ|² = 20, ∇φ·ċ = 0.5(√3 − 2).
    let e = path(Shape::Ellipse { a: 4.0, b: 2.0 }, PSI);
    let target = moving();
    let p = target.position + rot((2.0, 1.0));
    let g = DVec2::new(s3() - 2.0, 1.0 + 2.0 * s3());
    let gdotc = 0.5 * (s3() - 2.0);
    for (orbit, s) in [(Orbit::Ccw, 1.0), (Orbit::Cw, -1.0)] {
        let config = gains(orbit);
        let f = ImplicitField::<f64>::new(&e, &config, &target).expect("implicit");
        // gvf-sum: (−Gφ + L(∇φ·ċ)/|∇φ|²)∇φ + Hs(−∂yφ, ∂xφ)
        // = (8 + (√3 − 2)/40)∇φ + 3s(−(1 + 2√3), √3 − 2).
        let radial = 8.0 + gdotc / 20.0;
        let want = g * radial + DVec2::new(-g.y, g.x) * (3.0 * s);
        close(
            &format!("gvf-sum {orbit:?}"),
            f.law(GvfMode::Sum, p).vector,
            want,
            1e-12,
        );
        // gvf-normalized: G û3(V_conv)_h + H û(V_circ) + L û(V_tv), where
        // V_conv = (−φ∇φ, −Δz) = (4∇φ, −0.5), |V_conv| = √(16·20 + ¼);
        // û(V_circ) = s(−g_y, g_x)/√20; V_tv ∥ ∇φ with the sign of ∇φ·ċ
        // (< 0 here), so û(V_tv) = −∇φ/√20.
        let n_conv = (16.0 * 20.0 + 0.25f64).sqrt();
        let want = g * (2.0 * 4.0 / n_conv) + DVec2::new(-g.y, g.x) * (3.0 * s / 20f64.sqrt())
            - g * (1.0 / 20f64.sqrt());
        close(
            &format!("gvf-normalized {orbit:?}"),
            f.law(GvfMode::Normalized, p).vector,
            want,
            1e-12,
        );
    }
}

#[test]
fn gvf_parametric_chi_with_unequal_gains_and_beta_at_30_degrees() {
    // Ellipse f(w) = (4 cos w, 2 sin w), ψ = 30°, k1 = 2, k2 = ½, β = 2,
    // η = π/8. ccw (s = +1): w = sβη = π/4, f = (2√2, √2),
    // f′ = (−4 sin w, 2 cos w) = (−2√2, √2), F′ = sβ f′ = (−4√2, 2√2).
    // cw (s = −1): w = −π/4, f = (2√2, −√2), f′ = (2√2, √2),
    // F′ = −2 f′ = (−4√2, −2√2).
    // The point is d' = f + (1, −1): φ1 = 1, φ2 = −1, so
    // χ1 = F1′ − k1φ1 = F1′ − 2, χ2 = F2′ − k2φ2 = F2′ + ½,
    // χ3 = 1 + k1φ1F1′ + k2φ2F2′ = 1 + 2F1′ − ½F2′.
    let e = path(Shape::Ellipse { a: 4.0, b: 2.0 }, PSI);
    let target = moving();
    let pg = ParametricGains {
        k1: 2.0,
        k2: 0.5,
        beta: 2.0,
    };
    let r2 = 2f64.sqrt();
    let eta = std::f64::consts::PI / 8.0;
    for (orbit, f, f1) in [
        (Orbit::Ccw, (2.0 * r2, r2), (-4.0 * r2, 2.0 * r2)),
        (Orbit::Cw, (2.0 * r2, -r2), (-4.0 * r2, -2.0 * r2)),
    ] {
        let config = gains(orbit);
        let field = ParametricField::new(&e, &config, pg, &target).expect("parametric");
        let p = target.position + rot((f.0 + 1.0, f.1 - 1.0));
        let chi = field.chi(p, eta);
        let local = (f1.0 - 2.0, f1.1 + 0.5);
        close(&format!("χ_h {orbit:?}"), chi.h, rot(local), 1e-12);
        let z = 1.0 + 2.0 * f1.0 - 0.5 * f1.1;
        assert!(
            (chi.z - z).abs() <= 1e-12 * (1.0 + z.abs()),
            "χ3 {orbit:?}: got {}, want {z}",
            chi.z
        );
        // The law's vector: v û(χ_h) + c, c = ċ − w = (0.5, 0) − (0, 0.2).
        let u = rot(local) / (local.0 * local.0 + local.1 * local.1).sqrt();
        close(
            &format!("law vector {orbit:?}"),
            field.law_vector(p, eta),
            u * 1.5 + DVec2::new(0.5, -0.2),
            1e-12,
        );
        // η̇ = u χ3 / |χ_h| (|χ_h| ≫ 1e-3|χ| here), with u = 2.
        let hl = (local.0 * local.0 + local.1 * local.1).sqrt();
        let rate = field.eta_rate(p, eta, 2.0);
        assert!(
            (rate - 2.0 * z / hl).abs() <= 1e-12 * (1.0 + rate.abs()),
            "η̇ {orbit:?}: got {rate}, want {}",
            2.0 * z / hl
        );
    }
}

#[test]
fn parametric_curves_of_lissajous_trefoil_and_gerono_by_hand() {
    let target = TargetState::default();
    let config = gains(Orbit::Ccw);
    let pg = ParametricGains {
        k1: 1.0,
        k2: 1.0,
        beta: 1.0,
    };
    // Lissajous ax = 3, ay = 2, fx = 1, fy = 2, δ = π/2 at w = π/4:
    // f = (3 sin(π/4 + π/2), 2 sin(π/2)) = (3/√2, 2);
    // f′ = (3 cos(3π/4), 4 cos(π/2)) = (−3/√2, 0);
    // f″ = (−3 sin(3π/4), −8 sin(π/2)) = (−3/√2, −8).
    let l = path(
        Shape::Lissajous {
            ax: 3.0,
            ay: 2.0,
            fx: 1.0,
            fy: 2.0,
            phase_rad: std::f64::consts::FRAC_PI_2,
        },
        PSI,
    );
    let f = ParametricField::new(&l, &config, pg, &target).expect("parametric");
    let (a, b, c) = f.curve(std::f64::consts::FRAC_PI_4);
    let h = 1.0 / 2f64.sqrt();
    close("lissajous f", a, DVec2::new(3.0 * h, 2.0), 1e-12);
    close("lissajous f′", b, DVec2::new(-3.0 * h, 0.0), 1e-12);
    close("lissajous f″", c, DVec2::new(-3.0 * h, -8.0), 1e-12);
    // Trefoil R = 4, r = 1, ω1 = 1, ω2 = 3 at w = π/3: ρ = R + r cos(π) = 3,
    // e = (½, √3/2), n = (−√3/2, ½), ρ′ = −r ω2 sin(π) = 0,
    // f = 3e, f′ = ρ′e + ρω1 n = 3n, f″ = ρ″e + 2ρ′ω1 n − ρω1²e with
    // ρ″ = −r ω2² cos(π) = 9: f″ = 9e − 3e = 6e.
    let t = path(
        Shape::Trefoil {
            big_r: 4.0,
            small_r: 1.0,
            w1: 1.0,
            w2: 3.0,
        },
        PSI,
    );
    let f = ParametricField::new(&t, &config, pg, &target).expect("parametric");
    let (a, b, c) = f.curve(std::f64::consts::FRAC_PI_3);
    let e = DVec2::new(0.5, s3() / 2.0);
    let n = DVec2::new(-s3() / 2.0, 0.5);
    close("trefoil f", a, e * 3.0, 1e-12);
    close("trefoil f′", b, n * 3.0, 1e-12);
    close("trefoil f″", c, e * 6.0, 1e-12);
    // Gerono a = 2 at w = π/6: f = (2 cos w, 2 sin w cos w) = (√3, √3/2);
    // f′ = (−2 sin w, 2 cos 2w) = (−1, 1); f″ = (−2 cos w, −4 sin 2w) = (−√3, −2√3).
    let g = path(Shape::Gerono { a: 2.0 }, PSI);
    let f = ParametricField::new(&g, &config, pg, &target).expect("parametric");
    let (a, b, c) = f.curve(std::f64::consts::FRAC_PI_6);
    close("gerono f", a, DVec2::new(s3(), s3() / 2.0), 1e-12);
    close("gerono f′", b, DVec2::new(-1.0, 1.0), 1e-12);
    close("gerono f″", c, DVec2::new(-s3(), -2.0 * s3()), 1e-12);
}
