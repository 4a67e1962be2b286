//! maths §10.7: the distance from a point to the path by projection, to
//! 1e-9 of the path's size, signed by φ where the shape has an implicit
//! form — parametric shapes against a brute-force minimisation written
//! here, traced shapes against their closed forms.

use crate::common;
use crate::common::paths;

use circumnav::field::path::{Path, PathGeometry, Shape};
use common::Rng;
use glam::DVec2;
use paths::{path, typed};

/// The distance from `q` to the curve `f` over `[0, period)`: the best of
/// `n` samples, then a ternary search around it (written independently of
/// the library's projection).
fn brute(f: impl Fn(f64) -> DVec2, period: f64, q: DVec2, n: usize) -> f64 {
    let d2 = |w: f64| (f(w) - q).length_squared();
    let dw = period / n as f64;
    let (mut best, mut bw) = (f64::INFINITY, 0.0);
    for i in 0..n {
        let w = i as f64 * dw;
        let v = d2(w);
        if v < best {
            best = v;
            bw = w;
        }
    }
    let (mut a, mut b) = (bw - dw, bw + dw);
    for _ in 0..200 {
        let (m1, m2) = (a + (b - a) / 3.0, b - (b - a) / 3.0);
        if d2(m1) < d2(m2) {
            b = m2;
        } else {
            a = m1;
        }
    }
    d2(0.5 * (a + b)).sqrt()
}

fn random_points(rng: &mut Rng, half: f64, n: usize) -> Vec<DVec2> {
    (0..n)
        .map(|_| DVec2::new(rng.uniform(-half, half), rng.uniform(-half, half)))
        .collect()
}

/// `d'` → world-relative `d` for a rotated path.
fn world(p: &Path, q: DVec2) -> DVec2 {
    p.from_path_frame(q)
}

#[test]
fn parametric_ellipse_against_brute_force() {
    let (a, b, psi) = (45.0, 15.0, 0.3);
    let p = path(Shape::Ellipse { a, b }, psi);
    let geo = PathGeometry::new(&p).expect("geometry");
    let size = geo.size().expect("closed");
    assert!((size - 90.0).abs() <= 1e-9 * 90.0, "size {size}");
    let mut rng = Rng::new(41);
    for q in random_points(&mut rng, 120.0, 400) {
        let want = brute(
            |w| DVec2::new(a * w.cos(), b * w.sin()),
            std::f64::consts::TAU,
            q,
            20_000,
        );
        let inside = (q.x / a).powi(2) + (q.y / b).powi(2) < 1.0;
        let got = geo.distance(world(&p, q)).expect("finite");
        assert_eq!(got < 0.0, inside, "sign at {q}: {got}");
        assert!(
            (got.abs() - want).abs() <= 1e-9 * size,
            "at {q}: {got} vs {want}"
        );
    }
}

#[test]
fn traced_ellipse_equals_parametric() {
    // The same ellipse as an implicit-only shape (superellipse n = 2) and
    // as a typed φ: traced, then projected by Newton on φ.
    let (a, b, psi) = (45.0, 15.0, -0.6);
    let reference = PathGeometry::new(&path(Shape::Ellipse { a, b }, psi)).expect("geometry");
    let traced = [
        path(Shape::Superellipse { a, b, n: 2.0 }, psi),
        typed("45*15*((x/45)^2 + (y/15)^2 - 1)", psi),
    ];
    let mut rng = Rng::new(42);
    let pts = random_points(&mut rng, 120.0, 2000);
    for t in &traced {
        let geo = PathGeometry::new(t).expect("geometry");
        let size = geo.size().expect("closed");
        assert!(
            (size - 90.0).abs() <= 1e-9 * 90.0,
            "{:?} size {size}",
            t.kind()
        );
        for &d in &pts {
            let want = reference.distance(d).expect("finite");
            let got = geo.distance(d).expect("finite");
            assert!(
                (got - want).abs() <= 1e-9 * size,
                "{:?} at {d}: {got} vs {want}",
                t.kind()
            );
        }
    }
}

#[test]
fn traced_circle_is_radial_error() {
    let geo = PathGeometry::new(&typed("x^2 + y^2 - 16", 0.0)).expect("geometry");
    let mut rng = Rng::new(43);
    for d in random_points(&mut rng, 30.0, 2000) {
        let want = d.length() - 4.0;
        let got = geo.distance(d).expect("finite");
        assert!((got - want).abs() <= 1e-9 * 8.0, "at {d}: {got} vs {want}");
    }
}

#[test]
fn traced_cassini_against_its_polar_form() {
    // b > a: one loop, ρ(θ)² = a² cos 2θ + √(b⁴ − a⁴ sin² 2θ).
    let (a, b, psi) = (10.0f64, 12.0f64, 0.2);
    let p = path(Shape::Cassini { a, b }, psi);
    let geo = PathGeometry::new(&p).expect("geometry");
    let size = geo.size().expect("closed");
    let f = |t: f64| {
        let r2 = a * a * (2.0 * t).cos() + (b.powi(4) - a.powi(4) * (2.0 * t).sin().powi(2)).sqrt();
        let r = r2.sqrt();
        DVec2::new(r * t.cos(), r * t.sin())
    };
    // Its extent: x' reaches √(a² + b²).
    assert!(
        (size - 2.0 * (a * a + b * b).sqrt()).abs() <= 1e-9 * size,
        "size {size}"
    );
    let mut rng = Rng::new(44);
    for q in random_points(&mut rng, 40.0, 400) {
        let want = brute(f, std::f64::consts::TAU, q, 20_000);
        let got = geo.distance(world(&p, q)).expect("finite");
        let phi = p.phi_grad(world(&p, q)).expect("implicit").0;
        assert_eq!(got < 0.0, phi < 0.0, "sign at {q}");
        assert!(
            (got.abs() - want).abs() <= 1e-9 * size,
            "at {q}: {got} vs {want}"
        );
    }
}

#[test]
fn parametric_only_shapes_are_unsigned() {
    let p = path(
        Shape::Trefoil {
            big_r: 12.0,
            small_r: 6.0,
            w1: 0.02,
            w2: 0.03,
        },
        0.0,
    );
    let geo = PathGeometry::new(&p).expect("geometry");
    let f = |w: f64| {
        let rho = 12.0 + 6.0 * (0.03 * w).cos();
        DVec2::new(rho * (0.02 * w).cos(), rho * (0.02 * w).sin())
    };
    let period = 200.0 * std::f64::consts::PI;
    let size = geo.size().expect("closed");
    let mut rng = Rng::new(45);
    for q in random_points(&mut rng, 30.0, 300) {
        let want = brute(f, period, q, 40_000);
        let got = geo.distance(q).expect("finite");
        assert!(got >= 0.0);
        assert!((got - want).abs() <= 1e-9 * size, "at {q}: {got} vs {want}");
    }
}

#[test]
fn line_distance_is_signed_offset() {
    let p = path(Shape::Line { offset: 2.0 }, 0.5);
    let geo = PathGeometry::new(&p).expect("geometry");
    let mut rng = Rng::new(46);
    for q in random_points(&mut rng, 50.0, 200) {
        let got = geo.distance(world(&p, q)).expect("finite");
        assert!(
            (got - (q.y - 2.0)).abs() <= 1e-12 * 50.0,
            "{got} vs {}",
            q.y - 2.0
        );
    }
    assert_eq!(geo.length(), None);
    assert_eq!(geo.size(), None);
}

#[test]
fn open_typed_curve_through_the_target() {
    // x² − y² = 0 is the two diagonals: distance min(|x − y|, |x + y|)/√2,
    // signed by φ, also far beyond the part traced near the target.
    let p = typed("x^2 - y^2", 0.0);
    let geo = PathGeometry::new(&p).expect("geometry");
    assert_eq!(geo.length(), None);
    let mut rng = Rng::new(47);
    for q in random_points(&mut rng, 400.0, 500) {
        let want = (q.x - q.y).abs().min((q.x + q.y).abs()) / 2f64.sqrt();
        let got = geo.distance(q).expect("finite");
        let sign = if q.x * q.x - q.y * q.y < 0.0 {
            -1.0
        } else {
            1.0
        };
        assert!(
            (got - sign * want).abs() <= 1e-9 * (1.0 + want),
            "at {q}: {got} vs {}",
            sign * want
        );
    }
}
