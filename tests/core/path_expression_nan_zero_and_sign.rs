//! maths §10.4: where a typed φ is NaN or infinite the field is zero and
//! the points are counted; a typed φ positive at the target is negated
//! (and says so), so that cw means clockwise.

use crate::common::paths;

use circumnav::field::gvf::GvfMode;
use circumnav::field::path::{ImplicitField, PathBulkSpec, PathLaw, Shape, TargetSign};
use circumnav::field::{Orbit, Part, TargetState};
use glam::DVec2;
use paths::{path, typed};

#[test]
fn non_finite_phi_gives_zero_field_and_is_counted() {
    // √x is NaN for x < 0: half of a grid centred on the target.
    let p = typed("sqrt(x) + y - 2", 0.0);
    let config = paths::config(1.0, 1.0, 1.0, 1.0, Orbit::Cw);
    let target = TargetState {
        position: DVec2::new(3.0, -1.0),
        velocity: DVec2::new(0.2, 0.0),
    };
    let (mut xs, mut ys) = (Vec::new(), Vec::new());
    for j in 0..50 {
        for i in 0..50 {
            // x from −24.5 to 24.5 relative to the target: none on x = 0.
            xs.push(target.position.x - 24.5 + i as f64);
            ys.push(target.position.y - 24.5 + j as f64);
        }
    }
    let n = xs.len();
    let want_bad = xs.iter().filter(|&&x| x < target.position.x).count();
    for law in [PathLaw::GvfSum, PathLaw::GvfNormalized] {
        for part in [Part::Law, Part::Total, Part::Convergence] {
            let spec = PathBulkSpec {
                config: &config,
                target,
                path: &p,
                geometry: None,
                law,
                part,
            };
            let (mut ox, mut oy) = (vec![1.0; n], vec![1.0; n]);
            let stats = spec.eval(&xs, &ys, &mut ox, &mut oy).expect("batch");
            assert_eq!(stats.non_finite, want_bad, "{law:?} {part:?}");
            let par = spec.eval_par(&xs, &ys, &mut ox, &mut oy).expect("batch");
            assert_eq!(par, stats);
            for i in 0..n {
                let left = xs[i] < target.position.x;
                assert!(ox[i].is_finite() && oy[i].is_finite());
                if left {
                    assert_eq!((ox[i], oy[i]), (0.0, 0.0), "{law:?} {part:?} point {i}");
                } else {
                    assert_ne!((ox[i], oy[i]), (0.0, 0.0), "{law:?} {part:?} point {i}");
                }
            }
        }
    }
    // One point at a time, the same.
    let field = ImplicitField::<f64>::new(&p, &config, &target).expect("implicit");
    let s = field.law(GvfMode::Sum, target.position + DVec2::new(-1.0, 0.0));
    assert!(!s.phi_finite);
    assert_eq!(s.vector, DVec2::ZERO);
    let s = field.law(GvfMode::Sum, target.position + DVec2::new(1.0, 0.0));
    assert!(s.phi_finite && s.vector != DVec2::ZERO);
}

#[test]
fn positive_at_target_is_negated() {
    let flipped = typed("25 - x^2 - y^2", 0.0);
    let Shape::Expression(e) = flipped.shape() else {
        panic!("expression");
    };
    assert_eq!(e.target_sign(), TargetSign::Negated);
    // Negated, it is the circle r = 5: the same field, cw clockwise.
    let circle = path(Shape::Circle { r: 5.0 }, 0.0);
    let config = paths::config(1.0, 1.0, 1.0, 1.0, Orbit::Cw);
    let target = TargetState::default();
    let a = ImplicitField::<f64>::new(&circle, &config, &target).expect("implicit");
    let b = ImplicitField::<f64>::new(&flipped, &config, &target).expect("implicit");
    for p in [
        DVec2::new(5.0, 0.0),
        DVec2::new(1.0, 7.0),
        DVec2::new(-3.0, -0.5),
    ] {
        let va = a.law(GvfMode::Sum, p).vector;
        let vb = b.law(GvfMode::Sum, p).vector;
        assert!((va - vb).length() <= 1e-12 * va.length(), "{va} vs {vb}");
    }
    // Clockwise on the circle: at (5, 0) the field points to −y.
    let v = b.law(GvfMode::Sum, DVec2::new(5.0, 0.0)).vector;
    assert!(v.y < 0.0 && v.x.abs() < 1e-9 * v.y.abs(), "{v}");
    // Negative at the target as typed: kept.
    let kept = typed("x^2 + y^2 - 25", 0.0);
    let Shape::Expression(e) = kept.shape() else {
        panic!("expression");
    };
    assert_eq!(e.target_sign(), TargetSign::Negative);
}
