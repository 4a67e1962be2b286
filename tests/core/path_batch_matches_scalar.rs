//! The path batch (maths §10.8): f64 batches equal the one-point
//! field bit for bit, whatever the thread count; f32 arrows point within
//! 1e-3 rad of f64's wherever the vector is not near zero (shorter than
//! 1e-3 of the summed lengths of the parts it adds up).

use crate::common;
use crate::common::paths;
use circumnav::choice::Choice as _;

use circumnav::field::gvf::GvfMode;
use circumnav::field::path::{ImplicitField, PathBulkSpec, PathLaw};
use circumnav::field::{Orbit, Part, TargetState};
use common::Rng;
use glam::DVec2;

#[test]
fn batch_equals_scalar_and_threads_do_not_matter() {
    let mut rng = Rng::new(61);
    let n = 70_000; // several parallel chunks and a ragged block at the end
    let target = TargetState {
        position: DVec2::new(2.0, -3.0),
        velocity: DVec2::new(0.4, 0.2),
    };
    let xs: Vec<f64> = (0..n).map(|_| rng.uniform(-70.0, 70.0)).collect();
    let ys: Vec<f64> = (0..n).map(|_| rng.uniform(-70.0, 70.0)).collect();
    let config = paths::config(1.2, 0.9, 1.0, 1.0, Orbit::Ccw);
    for (name, path) in paths::implicit_paths() {
        for (law, mode) in [
            (PathLaw::GvfSum, GvfMode::Sum),
            (PathLaw::GvfNormalized, GvfMode::Normalized),
        ] {
            for &part in Part::ALL {
                let spec = PathBulkSpec {
                    config: &config,
                    target,
                    path: &path,
                    geometry: None,
                    law,
                    part,
                };
                let (mut ax, mut ay) = (vec![0.0; n], vec![0.0; n]);
                let (mut bx, mut by) = (vec![0.0; n], vec![0.0; n]);
                let sa = spec.eval(&xs, &ys, &mut ax, &mut ay).expect("batch");
                let sb = spec.eval_par(&xs, &ys, &mut bx, &mut by).expect("batch");
                assert_eq!(sa, sb, "{name}");
                let field = ImplicitField::<f64>::new(&path, &config, &target).expect("implicit");
                for i in (0..n).step_by(7) {
                    let want = field.part(mode, part, DVec2::new(xs[i], ys[i])).vector;
                    assert_eq!(
                        (ax[i].to_bits(), ay[i].to_bits()),
                        (want.x.to_bits(), want.y.to_bits()),
                        "{name} {law:?} {part:?} point {i}"
                    );
                }
                assert!(
                    ax.iter().zip(&bx).all(|(a, b)| a.to_bits() == b.to_bits()),
                    "{name} threads"
                );
                assert!(
                    ay.iter().zip(&by).all(|(a, b)| a.to_bits() == b.to_bits()),
                    "{name} threads"
                );
            }
        }
    }
}

#[test]
fn f32_arrows_follow_f64() {
    let mut rng = Rng::new(62);
    let n = 20_000;
    let target = TargetState {
        position: DVec2::new(2.0, -3.0),
        velocity: DVec2::new(0.4, 0.2),
    };
    let xs: Vec<f64> = (0..n).map(|_| rng.uniform(-70.0, 70.0)).collect();
    let ys: Vec<f64> = (0..n).map(|_| rng.uniform(-70.0, 70.0)).collect();
    let xf: Vec<f32> = xs.iter().map(|&v| v as f32).collect();
    let yf: Vec<f32> = ys.iter().map(|&v| v as f32).collect();
    // f32 inputs, compared with f64 at the same (rounded) points.
    let xr: Vec<f64> = xf.iter().map(|&v| v as f64).collect();
    let yr: Vec<f64> = yf.iter().map(|&v| v as f64).collect();
    let config = paths::config(1.0, 1.0, 1.0, 1.0, Orbit::Cw);
    let mut compared = 0;
    for (name, path) in paths::implicit_paths() {
        for (law, mode) in [
            (PathLaw::GvfSum, GvfMode::Sum),
            (PathLaw::GvfNormalized, GvfMode::Normalized),
        ] {
            let spec = PathBulkSpec {
                config: &config,
                target,
                path: &path,
                geometry: None,
                law,
                part: Part::Law,
            };
            let (mut ox, mut oy) = (vec![0f32; n], vec![0f32; n]);
            spec.eval_par(&xf, &yf, &mut ox, &mut oy).expect("batch");
            let field = ImplicitField::<f64>::new(&path, &config, &target).expect("implicit");
            for i in 0..n {
                let p = DVec2::new(xr[i], yr[i]);
                let want = field.law(mode, p).vector;
                let parts: f64 = [Part::Convergence, Part::Circulation, Part::TimeVarying]
                    .iter()
                    .map(|&q| field.part(mode, q, p).vector.length())
                    .sum();
                if want.length() <= 1e-3 * parts || !parts.is_finite() {
                    continue;
                }
                let got = DVec2::new(ox[i] as f64, oy[i] as f64);
                let angle = want.angle_to(got).abs();
                assert!(
                    angle <= 1e-3,
                    "{name} {law:?} at {p}: {angle} rad ({want} vs {got})"
                );
                compared += 1;
            }
        }
    }
    assert!(compared > 300_000, "{compared}");
}
