//! Each shape's φ and world-frame ∇φ at a few points, worked out by hand
//! (maths §10.2), through the public `Path::phi_grad`.

use crate::common::paths;

use circumnav::field::path::Shape;
use glam::DVec2;
use paths::{path, typed};

#[track_caller]
fn check(p: &circumnav::field::path::Path, d: (f64, f64), phi: f64, grad: (f64, f64)) {
    let (got, g) = p.phi_grad(DVec2::new(d.0, d.1)).expect("implicit");
    let tol = 1e-12 * (1.0 + phi.abs());
    assert!(
        (got - phi).abs() <= tol,
        "{:?} φ{d:?} = {got}, want {phi}",
        p.kind()
    );
    let want = DVec2::new(grad.0, grad.1);
    assert!(
        (g - want).length() <= 1e-12 * (1.0 + want.length()),
        "{:?} ∇φ{d:?} = {g}, want {want}",
        p.kind()
    );
}

#[test]
fn circle() {
    // r = 3 at (1, 2): 1 + 4 − 9 = −4, ∇ = 2d = (2, 4).
    check(
        &path(Shape::Circle { r: 3.0 }, 0.0),
        (1.0, 2.0),
        -4.0,
        (2.0, 4.0),
    );
}

#[test]
fn ellipse() {
    // a = 4, b = 2 at (2, 1): 8·(¼ + ¼ − 1) = −4; ∇ = ab(2x/a², 2y/b²) = 8(¼, ½) = (2, 4).
    let e = path(Shape::Ellipse { a: 4.0, b: 2.0 }, 0.0);
    check(&e, (2.0, 1.0), -4.0, (2.0, 4.0));
    // On the curve at (4, 0): 0, ∇ = (2b/a·4, 0) = (4, 0).
    check(&e, (4.0, 0.0), 0.0, (4.0, 0.0));
}

#[test]
fn ellipse_rotated() {
    // ψ = 90°: world d = (−1, 2) is d' = R(−ψ)d = (2, 1) (φ = −4 as above),
    // and ∇ = R(ψ)(2, 4) = (−4, 2).
    let e = path(
        Shape::Ellipse { a: 4.0, b: 2.0 },
        std::f64::consts::FRAC_PI_2,
    );
    check(&e, (-1.0, 2.0), -4.0, (-4.0, 2.0));
}

#[test]
fn superellipse() {
    let s = path(
        Shape::Superellipse {
            a: 2.0,
            b: 1.0,
            n: 4.0,
        },
        0.0,
    );
    // (1, 1): 2·((½)⁴ + 1 − 1) = ⅛; ∂x = b n |x/a|³ sgn = 1·4·⅛ = ½; ∂y = a n |y/b|³ = 8.
    check(&s, (1.0, 1.0), 0.125, (0.5, 8.0));
    // (−1, ½): 2·(1/16 + 1/16 − 1) = −7/4; ∂x = −½; ∂y = 2·4·⅛ = 1.
    check(&s, (-1.0, 0.5), -1.75, (-0.5, 1.0));
    // n = 2 is the ellipse.
    let s2 = path(
        Shape::Superellipse {
            a: 4.0,
            b: 2.0,
            n: 2.0,
        },
        0.0,
    );
    check(&s2, (2.0, 1.0), -4.0, (2.0, 4.0));
}

#[test]
fn cassini() {
    // a = 1, b = √2 (b² = 2, b⁴ = 4) at (1, 1): P = (x−a)² + y² = 1,
    // Q = (x+a)² + y² = 5; φ = (PQ − b⁴)/b² = ½;
    // ∂x = (2(x−a)Q + 2(x+a)P)/b² = (0 + 4)/2 = 2; ∂y = 2y(P + Q)/b² = 6.
    let c = path(
        Shape::Cassini {
            a: 1.0,
            b: 2f64.sqrt(),
        },
        0.0,
    );
    check(&c, (1.0, 1.0), 0.5, (2.0, 6.0));
    // The saddle at the target: P = Q = 1, φ = (1 − 4)/2, ∇ = 0.
    check(&c, (0.0, 0.0), -1.5, (0.0, 0.0));
    // The foci (±a, 0) are singular too: ∂x = 4x(ρ² − a²)/b² = 0.
    check(&c, (1.0, 0.0), -2.0, (0.0, 0.0));
}

#[test]
fn gerono() {
    // a = 2 at (1, 1): 1/4 − (1 − 1) = ¼; ∂x = 4x³/a² − 2x = −1; ∂y = 2y = 2.
    let g = path(Shape::Gerono { a: 2.0 }, 0.0);
    check(&g, (1.0, 1.0), 0.25, (-1.0, 2.0));
    // Singular at (a/√2, 0): ∂x = 4(a/√2)³/a² − 2a/√2 = 0; φ = a²/4 − a²/2 = −1.
    check(&g, (2f64.sqrt(), 0.0), -1.0, (0.0, 0.0));
}

#[test]
fn line() {
    // offset 1.5 at (3, 1): 1 − 1.5 = −½, ∇ = (0, 1).
    check(
        &path(Shape::Line { offset: 1.5 }, 0.0),
        (3.0, 1.0),
        -0.5,
        (0.0, 1.0),
    );
    // ψ = 90°: y' = −x, so at world (−2, 5): φ = 2 − 1.5 = ½, ∇ = R(ψ)(0, 1) = (−1, 0).
    check(
        &path(Shape::Line { offset: 1.5 }, std::f64::consts::FRAC_PI_2),
        (-2.0, 5.0),
        0.5,
        (-1.0, 0.0),
    );
}

#[test]
fn typed_expression() {
    // xy + y² − 3 at (1, 2): 2 + 4 − 3 = 3; ∇ = (y, x + 2y) = (2, 5).
    check(&typed("x*y + y^2 - 3", 0.0), (1.0, 2.0), 3.0, (2.0, 5.0));
}

#[test]
fn no_implicit_form_for_lissajous_and_trefoil() {
    let l = path(
        Shape::Lissajous {
            ax: 1.0,
            ay: 1.0,
            fx: 1.0,
            fy: 2.0,
            phase_rad: 0.0,
        },
        0.0,
    );
    assert!(l.phi_grad(DVec2::ONE).is_none());
    let t = path(
        Shape::Trefoil {
            big_r: 12.0,
            small_r: 6.0,
            w1: 0.02,
            w2: 0.03,
        },
        0.0,
    );
    assert!(t.phi_grad(DVec2::ONE).is_none());
}
