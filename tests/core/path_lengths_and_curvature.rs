//! maths §10.7: a path's length (closed shapes; a line has none) and its
//! smallest radius of curvature (the circle's r, the ellipse's b²/a),
//! against closed forms and integrals computed here.

use crate::common::paths;

use circumnav::field::path::{PathGeometry, Shape};
use glam::DVec2;
use paths::{path, typed};

/// Gauss's arithmetic–geometric mean.
fn agm(mut x: f64, mut y: f64) -> f64 {
    for _ in 0..60 {
        (x, y) = (0.5 * (x + y), (x * y).sqrt());
    }
    x
}

/// The ellipse's perimeter by the AGM series:
/// `C = 2π/M(a, b) · (a² − Σ_{n≥0} 2ⁿ⁻¹ c_n²)`, `c_0² = a² − b²`,
/// `c_{n+1} = (a_n − b_n)/2`.
fn ellipse_perimeter(a: f64, b: f64) -> f64 {
    let (mut an, mut bn) = (a, b);
    let mut sum = 0.5 * (a * a - b * b);
    for n in 1..60 {
        let cn = 0.5 * (an - bn);
        (an, bn) = (0.5 * (an + bn), (an * bn).sqrt());
        sum += 2f64.powi(n - 1) * cn * cn;
    }
    std::f64::consts::TAU / an * (a * a - sum)
}

/// `∫ |f′|` over a period by composite Simpson with `n` (even) intervals.
fn simpson(df: impl Fn(f64) -> DVec2, period: f64, n: usize) -> f64 {
    let h = period / n as f64;
    let mut s = df(0.0).length() + df(period).length();
    for i in 1..n {
        s += df(i as f64 * h).length() * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    s * h / 3.0
}

#[track_caller]
fn close(got: Option<f64>, want: f64, rel: f64, what: &str) {
    let got = got.unwrap_or_else(|| panic!("{what}: none"));
    assert!(
        (got - want).abs() <= rel * want,
        "{what}: {got} vs {want} (rel {:e})",
        (got - want).abs() / want
    );
}

#[test]
fn lengths() {
    let geo = |s, psi| PathGeometry::new(&path(s, psi)).expect("geometry");
    close(
        geo(Shape::Circle { r: 4.0 }, 0.0).length(),
        std::f64::consts::TAU * 4.0,
        1e-15,
        "circle",
    );
    let (a, b) = (45.0, 15.0);
    let want = ellipse_perimeter(a, b);
    close(
        geo(Shape::Ellipse { a, b }, 0.7).length(),
        want,
        1e-12,
        "ellipse (parametric)",
    );
    // Traced (implicit only): chords lengthened by the curvature.
    close(
        geo(Shape::Superellipse { a, b, n: 2.0 }, 0.7).length(),
        want,
        1e-9,
        "ellipse (traced)",
    );
    let typed_geo =
        PathGeometry::new(&typed("45*15*((x/45)^2 + (y/15)^2 - 1)", 0.0)).expect("geometry");
    close(typed_geo.length(), want, 1e-9, "ellipse (typed)");
    // Cassini with b = a is Bernoulli's lemniscate ρ² = c² cos 2θ with
    // c = a√2 (a singular crossing at the target): length 2ϖc, ϖ = π/M(1, √2).
    let a8 = 10.0;
    let varpi = std::f64::consts::PI / agm(1.0, 2f64.sqrt());
    close(
        geo(Shape::Cassini { a: a8, b: a8 }, 0.3).length(),
        2.0 * varpi * a8 * 2f64.sqrt(),
        1e-9,
        "lemniscate",
    );
    // Gerono (a cos w, a sin w cos w) and the Lissajous curve
    // (2a sin w, a sin 2w)/... that traces the same figure-8.
    let ag = 20.0;
    let gerono = simpson(
        |w| DVec2::new(-ag * w.sin(), ag * (2.0 * w).cos()),
        std::f64::consts::TAU,
        200_000,
    );
    close(
        geo(Shape::Gerono { a: ag }, 0.0).length(),
        gerono,
        1e-12,
        "gerono",
    );
    close(
        geo(
            Shape::Lissajous {
                ax: ag,
                ay: ag / 2.0,
                fx: 1.0,
                fy: 2.0,
                phase_rad: 0.0,
            },
            0.0,
        )
        .length(),
        gerono,
        1e-12,
        "lissajous 1:2",
    );
    // Trefoil, over its period 2π·q/ω1 (ω2/ω1 = 3/2).
    let (br, sr, w1, w2) = (12.0, 6.0, 0.02, 0.03);
    let tre = simpson(
        |w| {
            let rho = br + sr * (w2 * w).cos();
            let drho = -sr * w2 * (w2 * w).sin();
            DVec2::new(
                drho * (w1 * w).cos() - rho * w1 * (w1 * w).sin(),
                drho * (w1 * w).sin() + rho * w1 * (w1 * w).cos(),
            )
        },
        2.0 * std::f64::consts::TAU / w1,
        400_000,
    );
    close(
        geo(
            Shape::Trefoil {
                big_r: br,
                small_r: sr,
                w1,
                w2,
            },
            0.0,
        )
        .length(),
        tre,
        1e-12,
        "trefoil",
    );
    assert_eq!(geo(Shape::Line { offset: 1.0 }, 0.0).length(), None, "line");
}

#[test]
fn smallest_radius_of_curvature() {
    let geo = |s, psi| PathGeometry::new(&path(s, psi)).expect("geometry");
    close(
        geo(Shape::Circle { r: 4.0 }, 0.0).min_radius_of_curvature(),
        4.0,
        0.0,
        "circle",
    );
    // Ellipse: b²/a at the ends of the major axis.
    close(
        geo(Shape::Ellipse { a: 45.0, b: 15.0 }, 0.2).min_radius_of_curvature(),
        5.0,
        1e-9,
        "ellipse",
    );
    close(
        geo(Shape::Ellipse { a: 10.0, b: 30.0 }, 0.0).min_radius_of_curvature(),
        100.0 / 30.0,
        1e-9,
        "tall ellipse",
    );
    close(
        geo(
            Shape::Superellipse {
                a: 45.0,
                b: 15.0,
                n: 2.0,
            },
            0.2,
        )
        .min_radius_of_curvature(),
        5.0,
        1e-7,
        "ellipse (traced)",
    );
    // Lemniscate ρ² = c² cos 2θ: κ = 3ρ/c², largest at the tips ρ = c.
    let c = 10.0 * 2f64.sqrt();
    close(
        geo(Shape::Cassini { a: 10.0, b: 10.0 }, 0.0).min_radius_of_curvature(),
        c / 3.0,
        1e-6,
        "lemniscate",
    );
    // Gerono: the largest of |f′ × f″|/|f′|³ on a fine grid here.
    let a = 20.0;
    let kmax = (0..2_000_000)
        .map(|i| {
            let w = std::f64::consts::TAU * i as f64 / 2e6;
            let d1 = DVec2::new(-a * w.sin(), a * (2.0 * w).cos());
            let d2 = DVec2::new(-a * w.cos(), -2.0 * a * (2.0 * w).sin());
            d1.perp_dot(d2).abs() / d1.length().powi(3)
        })
        .fold(0.0, f64::max);
    close(
        geo(Shape::Gerono { a }, 0.0).min_radius_of_curvature(),
        1.0 / kmax,
        1e-9,
        "gerono",
    );
    // The figure-8: a = 20 bends at about 1.46 R_min for R_min = 1/0.35.
    let r = geo(Shape::Gerono { a }, 0.0)
        .min_radius_of_curvature()
        .expect("curved");
    assert!((r * 0.35 - 1.46).abs() < 0.01, "{} R_min", r * 0.35);
    assert_eq!(
        geo(Shape::Line { offset: 0.0 }, 0.0).min_radius_of_curvature(),
        None
    );
    // A typed rectangle has corners: no radius of curvature at all, and the
    // traced chain says so (its corners are resolved to the grid, h ≈ 0.04
    // here), where the smooth formula alone would see straight sides.
    let rect = PathGeometry::new(&typed("max(abs(x) - 20, abs(y) - 5)", 0.0)).expect("geometry");
    let r = rect.min_radius_of_curvature().expect("corners");
    assert!(r < 0.2, "rectangle corner radius {r}");
    close(rect.length(), 100.0, 2e-3, "rectangle");
}
