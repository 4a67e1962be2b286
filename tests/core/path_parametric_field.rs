//! maths §10.6: the singularity-free parametric field. `χ_h` vanishes only
//! off the path, at `d' = F(η) + F′(η)/k`, where `χ3 > 0`; on the path it is
//! the tangent `F′` with `χ3 = 1`; `ccw` flies `F(η)` forwards and `cw`
//! `F(−η)`; `η̇ = u χ3/max(|χ_h|, 1e-3|χ|)`; the closest path point's `η`.

use crate::common;
use crate::common::paths;

use circumnav::field::path::{
    ParametricField, ParametricGains, Path, PathBulkSpec, PathGeometry, PathLaw, Shape,
};
use circumnav::field::{Orbit, Part, TargetState};
use common::Rng;
use glam::DVec2;
use paths::path;

fn shapes() -> Vec<Path> {
    vec![
        path(Shape::Circle { r: 5.0 }, 0.0),
        path(Shape::Ellipse { a: 45.0, b: 15.0 }, 0.4),
        path(Shape::Gerono { a: 20.0 }, -0.3),
        path(
            Shape::Lissajous {
                ax: 20.0,
                ay: 12.0,
                fx: 3.0,
                fy: 2.0,
                phase_rad: 0.5,
            },
            0.1,
        ),
        path(
            Shape::Trefoil {
                big_r: 12.0,
                small_r: 6.0,
                w1: 0.02,
                w2: 0.03,
            },
            0.7,
        ),
    ]
}

#[test]
fn chi_h_vanishes_only_where_spec_says() {
    let mut rng = Rng::new(51);
    let target = TargetState {
        position: DVec2::new(3.0, -2.0),
        velocity: DVec2::ZERO,
    };
    for p in shapes() {
        for orbit in [Orbit::Cw, Orbit::Ccw] {
            let config = paths::config(1.0, 1.0, 1.0, 1.0, orbit);
            let k = rng.uniform(0.2, 3.0);
            let gains = ParametricGains {
                k1: k,
                k2: k,
                beta: rng.uniform(0.3, 2.0),
            };
            let f = ParametricField::new(&p, &config, gains, &target).expect("parametric");
            for _ in 0..300 {
                let eta = rng.uniform(-50.0, 50.0);
                let (fv, f1, _) = f.curve(eta);
                // d' = F + F′/k: χ_h = 0 and χ3 = 1 + |F′|² > 0.
                let q = target.position + p.from_path_frame(fv + f1 / k);
                let chi = f.chi(q, eta);
                let scale = 1.0 + f1.length_squared();
                assert!(
                    chi.h.length() <= 1e-9 * scale,
                    "{:?}: χ_h = {}",
                    p.kind(),
                    chi.h
                );
                assert!(
                    (chi.z - scale).abs() <= 1e-9 * scale,
                    "{:?}: χ3 = {}",
                    p.kind(),
                    chi.z
                );
                // On the path: χ = (F′, 1), the tangent in the direction of travel.
                let on = target.position + p.from_path_frame(fv);
                let chi = f.chi(on, eta);
                assert!((chi.h - p.from_path_frame(f1)).length() <= 1e-9 * scale);
                assert!((chi.z - 1.0).abs() <= 1e-12);
                // Anywhere: |χ| > 0 (no singular point).
                let anywhere = target.position
                    + DVec2::new(rng.uniform(-60.0, 60.0), rng.uniform(-60.0, 60.0));
                assert!(f.chi(anywhere, eta).norm() > 0.0);
            }
        }
    }
}

#[test]
fn direction_of_travel_and_eta_rate() {
    let p = path(Shape::Circle { r: 5.0 }, 0.0);
    let target = TargetState::default();
    let gains = ParametricGains::default();
    // ccw: η increasing moves counter-clockwise; cw: F(−η) clockwise.
    for (orbit, sign) in [(Orbit::Ccw, 1.0), (Orbit::Cw, -1.0)] {
        let config = paths::config(1.0, 1.0, 1.0, 1.0, orbit);
        let f = ParametricField::new(&p, &config, gains, &target).expect("parametric");
        let (fv, f1, _) = f.curve(0.0);
        assert!((fv - DVec2::new(5.0, 0.0)).length() < 1e-12);
        // F′(0) = sβ f′(0) = s (0, 5).
        assert!(
            (f1 - DVec2::new(0.0, 5.0 * sign)).length() < 1e-12,
            "{orbit:?}: {f1}"
        );
        // On the path η̇ = u/|F′| moves the virtual point at speed u.
        let u = 1.7;
        let rate = f.eta_rate(DVec2::new(5.0, 0.0), 0.0, u);
        assert!((rate - u / 5.0).abs() < 1e-12, "{rate}");
        // The law flies the tangent at the airspeed: v û(χ_h) + c, c = 0 here.
        let v = f.law_vector(DVec2::new(5.0, 0.0), 0.0);
        assert!((v - DVec2::new(0.0, sign)).length() < 1e-12, "{v}");
        let eta1 = f.step_eta(DVec2::new(5.0, 0.0), 0.0, u, 0.1);
        assert!((eta1 - 0.1 * u / 5.0).abs() < 1e-15);
    }
    // The guard only stops the division: at χ_h = 0, η̇ = u χ3/(1e-3 |χ|).
    let config = paths::config(1.0, 1.0, 1.0, 1.0, Orbit::Ccw);
    let f = ParametricField::new(&p, &config, gains, &target).expect("parametric");
    let (fv, f1, _) = f.curve(0.3);
    let q = fv + f1; // k = 1
    let rate = f.eta_rate(q, 0.3, 2.0);
    let chi = f.chi(q, 0.3);
    assert!(
        (rate - 2.0 * chi.z / (1e-3 * chi.norm())).abs() <= 1e-6 * rate.abs(),
        "{rate}"
    );
}

#[test]
fn moving_target_and_wind_enter_as_c() {
    let p = path(Shape::Ellipse { a: 45.0, b: 15.0 }, 0.0);
    let mut config = paths::config(1.0, 1.0, 1.0, 1.0, Orbit::Ccw);
    config.vehicle_speed = 3.0;
    config.wind = DVec2::new(0.5, -0.25);
    let target = TargetState {
        position: DVec2::new(1.0, 1.0),
        velocity: DVec2::new(0.6, 0.0),
    };
    let f =
        ParametricField::new(&p, &config, ParametricGains::default(), &target).expect("parametric");
    let q = DVec2::new(20.0, 30.0);
    let chi = f.chi(q, 1.0);
    let want = chi.h.normalize_or_zero() * 3.0 + (target.velocity - config.wind);
    assert!((f.law_vector(q, 1.0) - want).length() < 1e-12);
}

#[test]
fn closest_eta_round_trips_and_pictures_use_it() {
    let target = TargetState {
        position: DVec2::new(-4.0, 2.0),
        velocity: DVec2::ZERO,
    };
    for p in shapes() {
        let geo = PathGeometry::new(&p).expect("geometry");
        for orbit in [Orbit::Cw, Orbit::Ccw] {
            let config = paths::config(1.0, 1.0, 1.0, 1.0, orbit);
            let gains = ParametricGains {
                k1: 0.5,
                k2: 0.5,
                beta: 0.7,
            };
            let f = ParametricField::new(&p, &config, gains, &target).expect("parametric");
            for i in 0..50 {
                let eta0 = 0.37 * i as f64;
                let (fv, _, _) = f.curve(eta0);
                let d = p.from_path_frame(fv);
                let w = geo.closest_param(d).expect("parametric");
                let eta = f.eta_of_w(w);
                // The same point of the path (η modulo a period).
                let (back, _, _) = f.curve(eta);
                assert!(
                    (back - fv).length() <= 1e-9 * geo.size().expect("closed"),
                    "{:?} η {eta0}",
                    p.kind()
                );
            }
            // A picture: each point evaluated with its closest point's η.
            let xs = [target.position.x + 7.0, target.position.x - 30.0];
            let ys = [target.position.y + 3.0, target.position.y + 11.0];
            let spec = PathBulkSpec {
                config: &config,
                target,
                path: &p,
                geometry: Some(&geo),
                law: PathLaw::GvfParametric(gains),
                part: Part::Law,
            };
            let (mut ox, mut oy) = ([0.0; 2], [0.0; 2]);
            spec.eval(&xs, &ys, &mut ox, &mut oy).expect("batch");
            for i in 0..2 {
                let q = DVec2::new(xs[i], ys[i]);
                let w = geo.closest_param(q - target.position).expect("parametric");
                let want = f.law_vector(q, f.eta_of_w(w));
                assert_eq!(DVec2::new(ox[i], oy[i]), want);
            }
        }
    }
}
