//! maths §10.4: a typed φ equal to a built-in shape's gives the same field
//! to 1e-12 relative — every law and part, one point at a time and in
//! batches, rotated.

use crate::common;
use crate::common::paths;
use circumnav::choice::Choice as _;

use circumnav::field::gvf::GvfMode;
use circumnav::field::path::{ImplicitField, Path, PathBulkSpec, PathLaw, Shape, TargetSign};
use circumnav::field::{Orbit, Part, TargetState};
use common::Rng;
use glam::DVec2;
use paths::{path, typed};

/// Built-in shapes beside the same φ typed as SPEC writes it.
fn pairs() -> Vec<(Path, Path)> {
    let psi = 0.4;
    vec![
        (
            path(Shape::Circle { r: 4.0 }, 0.0),
            typed("x^2 + y^2 - 16", 0.0),
        ),
        (
            path(Shape::Ellipse { a: 45.0, b: 15.0 }, psi),
            typed("45*15*((x/45)^2 + (y/15)^2 - 1)", psi),
        ),
        (
            path(
                Shape::Superellipse {
                    a: 30.0,
                    b: 10.0,
                    n: 4.0,
                },
                psi,
            ),
            typed("30*10*(abs(x/30)^4 + abs(y/10)^4 - 1)", psi),
        ),
        (
            path(
                Shape::Superellipse {
                    a: 30.0,
                    b: 10.0,
                    n: 3.5,
                },
                -psi,
            ),
            typed("30*10*(abs(x/30)^3.5 + abs(y/10)^3.5 - 1)", -psi),
        ),
        (
            path(Shape::Cassini { a: 10.0, b: 12.0 }, psi),
            typed("(((x - 10)^2 + y^2)*((x + 10)^2 + y^2) - 12^4)/12^2", psi),
        ),
        (
            path(Shape::Gerono { a: 20.0 }, psi),
            typed("x^4/20^2 - (x^2 - y^2)", psi),
        ),
        (path(Shape::Line { offset: 3.0 }, psi), typed("y - 3", psi)),
    ]
}

#[test]
fn same_field_point_by_point() {
    let mut rng = Rng::new(31);
    for (builtin, expr) in pairs() {
        if let Shape::Expression(e) = expr.shape() {
            assert_ne!(e.target_sign(), TargetSign::Negated, "{}", e.text());
        }
        for i in 0..1500 {
            let orbit = if i % 2 == 0 { Orbit::Cw } else { Orbit::Ccw };
            let config = paths::config(
                rng.uniform(0.1, 3.0),
                rng.uniform(0.1, 3.0),
                rng.uniform(0.0, 2.0),
                rng.uniform(0.0, 2.0),
                orbit,
            );
            let target = TargetState {
                position: DVec2::new(rng.uniform(-10.0, 10.0), rng.uniform(-10.0, 10.0)),
                velocity: DVec2::new(rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0)),
            };
            let p =
                target.position + DVec2::new(rng.uniform(-70.0, 70.0), rng.uniform(-70.0, 70.0));
            let a = ImplicitField::<f64>::new(&builtin, &config, &target).expect("implicit");
            let b = ImplicitField::<f64>::new(&expr, &config, &target).expect("implicit");
            for mode in [GvfMode::Sum, GvfMode::Normalized] {
                // The scale of the sum: the lengths of the parts it adds.
                let parts = [Part::Convergence, Part::Circulation, Part::TimeVarying];
                let scale: f64 = parts
                    .iter()
                    .map(|&q| a.part(mode, q, p).vector.length())
                    .sum();
                let law = a.law(mode, p).vector.length();
                for &part in Part::ALL {
                    let va = a.part(mode, part, p).vector;
                    let vb = b.part(mode, part, p).vector;
                    // Total is the law normalized: relative to the law's length.
                    let tol = match part {
                        Part::Total => 1e-12 * scale / law.max(1e-300),
                        Part::Repulsion => 0.0,
                        _ => 1e-12 * scale,
                    };
                    if part == Part::Total && law < 1e-6 * scale {
                        continue;
                    }
                    assert!(
                        (va - vb).length() <= tol,
                        "{:?} {mode:?} {part:?} at {p}: {va} vs {vb} (tol {tol:e})",
                        builtin.kind()
                    );
                }
            }
        }
    }
}

#[test]
fn same_field_in_batches() {
    let mut rng = Rng::new(32);
    let n = 10_000;
    let xs: Vec<f64> = (0..n).map(|_| rng.uniform(-60.0, 60.0)).collect();
    let ys: Vec<f64> = (0..n).map(|_| rng.uniform(-60.0, 60.0)).collect();
    let config = paths::config(1.0, 1.0, 1.0, 1.0, Orbit::Cw);
    let target = TargetState {
        position: DVec2::new(1.0, -2.0),
        velocity: DVec2::new(0.3, 0.1),
    };
    for (builtin, expr) in pairs() {
        for law in [PathLaw::GvfSum, PathLaw::GvfNormalized] {
            let run = |path: &Path, part| {
                let spec = PathBulkSpec {
                    config: &config,
                    target,
                    path,
                    geometry: None,
                    law,
                    part,
                };
                let (mut ox, mut oy) = (vec![0.0; n], vec![0.0; n]);
                let stats = spec.eval_par(&xs, &ys, &mut ox, &mut oy).expect("batch");
                assert_eq!(stats.non_finite, 0);
                (ox, oy)
            };
            let (ax, ay) = run(&builtin, Part::Law);
            let (bx, by) = run(&expr, Part::Law);
            let parts: Vec<_> = [Part::Convergence, Part::Circulation, Part::TimeVarying]
                .into_iter()
                .map(|q| run(&builtin, q))
                .collect();
            for i in 0..n {
                let scale: f64 = parts
                    .iter()
                    .map(|(x, y)| DVec2::new(x[i], y[i]).length())
                    .sum();
                let d = DVec2::new(ax[i] - bx[i], ay[i] - by[i]).length();
                assert!(
                    d <= 1e-12 * scale,
                    "{:?} {law:?} point {i}: {d:e} vs scale {scale:e}",
                    builtin.kind()
                );
            }
        }
    }
}
