//! maths §10.7: the arclength position of a point's projection, from a
//! fixed origin on the path (the point of largest x'), counter-clockwise:
//! for the 360-bin coverage metric and the phase by arclength.

use crate::common;
use crate::common::paths;

use circumnav::field::path::{PathGeometry, Shape};
use common::Rng;
use glam::DVec2;
use paths::{path, typed};

#[test]
fn circle_arclength_is_r_theta() {
    let p = path(Shape::Circle { r: 4.0 }, 0.5);
    let geo = PathGeometry::new(&p).expect("geometry");
    for k in 0..36 {
        // Angle from the path's x' axis, counter-clockwise.
        let theta = 0.1 + k as f64 * 0.17;
        let d = p.from_path_frame(DVec2::new(theta.cos(), theta.sin()) * 9.0);
        let s = geo.arclength(d).expect("closed");
        assert!((s - 4.0 * theta).abs() < 1e-12, "{s} vs {}", 4.0 * theta);
        let phase = geo.phase(d).expect("closed");
        assert!((phase - theta).abs() < 1e-12);
    }
}

#[test]
fn ellipse_arclength_is_the_integral_of_speed() {
    let (a, b) = (45.0, 15.0);
    let p = path(Shape::Ellipse { a, b }, -0.2);
    let geo = PathGeometry::new(&p).expect("geometry");
    let length = geo.length().expect("closed");
    for k in 1..40 {
        let w = k as f64 * std::f64::consts::TAU / 40.0 - 0.01;
        // ∫₀ʷ |f′| by Simpson, here.
        let m = 20_000;
        let h = w / m as f64;
        let speed = |t: f64| DVec2::new(-a * t.sin(), b * t.cos()).length();
        let mut acc = speed(0.0) + speed(w);
        for i in 1..m {
            acc += speed(i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
        }
        let want = acc * h / 3.0;
        // A point off the curve along the normal projects onto f(w).
        let f = DVec2::new(a * w.cos(), b * w.sin());
        let n = DVec2::new(b * w.cos(), a * w.sin()).normalize_or_zero();
        let d = p.from_path_frame(f + n * 2.0);
        let s = geo.arclength(d).expect("closed");
        assert!((s - want).abs() <= 1e-9 * length, "w {w}: {s} vs {want}");
        assert!((0.0..length).contains(&s));
    }
}

#[test]
fn traced_and_parametric_ellipse_agree() {
    let (a, b, psi) = (45.0, 15.0, 0.8);
    let param = PathGeometry::new(&path(Shape::Ellipse { a, b }, psi)).expect("geometry");
    let traced =
        PathGeometry::new(&typed("45*15*((x/45)^2 + (y/15)^2 - 1)", psi)).expect("geometry");
    let super2 =
        PathGeometry::new(&path(Shape::Superellipse { a, b, n: 2.0 }, psi)).expect("geometry");
    let length = param.length().expect("closed");
    let mut rng = Rng::new(71);
    for _ in 0..2000 {
        let d = DVec2::new(rng.uniform(-100.0, 100.0), rng.uniform(-100.0, 100.0));
        let want = param.arclength(d).expect("closed");
        for g in [&traced, &super2] {
            let got = g.arclength(d).expect("closed");
            // Equal up to the wrap at the origin.
            let diff = (got - want).abs().min(length - (got - want).abs());
            assert!(diff <= 1e-8 * length, "at {d}: {got} vs {want}");
        }
    }
}

#[test]
fn open_paths_have_no_arclength() {
    let geo = PathGeometry::new(&path(Shape::Line { offset: 1.0 }, 0.0)).expect("geometry");
    assert_eq!(geo.arclength(DVec2::new(3.0, 4.0)), None);
    assert_eq!(geo.phase(DVec2::new(3.0, 4.0)), None);
    // A typed straight line is traced as an open chain.
    let geo = PathGeometry::new(&typed("y - 3", 0.0)).expect("geometry");
    assert_eq!(geo.length(), None);
    let pr = geo.project(DVec2::new(2.0, 10.0)).expect("finite");
    assert!((pr.distance - 7.0).abs() < 1e-9, "{pr:?}");
    assert_eq!(pr.arclength, None);
}
