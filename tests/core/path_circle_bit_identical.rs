//! maths §10.1: the circle path gives the circle code's results to the bit
//! — every law and part (obstacles included), the batch in f32 and f64,
//! and the distance `|d| − r`.

use crate::common;
use circumnav::choice::Choice as _;

use circumnav::field::bulk::BulkSpec;
use circumnav::field::gvf::GvfMode;
use circumnav::field::path::{
    ImplicitField, Path, PathBulkSpec, PathGeometry, PathGvfLaw, PathLaw,
};
use circumnav::field::{
    Activation, BuiltinLaw, FieldConfig, GuidanceLaw, GuidanceParams, LawKind, Obstacle, Orbit,
    Part, TargetState,
};
use common::Rng;
use glam::DVec2;

fn config(orbit: Orbit, r: f64) -> FieldConfig {
    FieldConfig {
        guidance: GuidanceParams {
            standoff_radius: Some(r),
            g: 1.3,
            h: 0.8,
            l: 1.1,
            plane_offset: 1.0,
            orbit,
            ..Default::default()
        },
        vehicle_speed: 1.0,
        wind: DVec2::new(0.05, -0.02),
        obstacles: vec![Obstacle {
            center: DVec2::new(5.0, 10.0),
            radius: 5.0,
            weight: 50.0,
            inner_radius: 0.01,
            activation: Activation::SeedCode,
        }],
        geometry: None,
        path: None,
    }
}

fn points(rng: &mut Rng, c: DVec2, n: usize) -> Vec<DVec2> {
    (0..n)
        .map(|_| c + DVec2::new(rng.uniform(-15.0, 15.0), rng.uniform(-15.0, 15.0)))
        .collect()
}

#[test]
fn scalar_law_and_parts_are_the_circle_code() {
    let mut rng = Rng::new(21);
    for orbit in [Orbit::Cw, Orbit::Ccw] {
        let r = 1.5 / 0.35;
        let cfg = config(orbit, r);
        let target = TargetState {
            position: DVec2::new(2.0, -1.0),
            velocity: DVec2::new(0.2, 0.0),
        };
        // Turning a circle changes nothing: the circle code never rotates.
        for psi in [0.0, 1.234] {
            let path = Path::new(circumnav::field::path::Shape::Circle { r }, psi).expect("valid");
            let field = ImplicitField::<f64>::new(&path, &cfg, &target).expect("implicit");
            for p in points(&mut rng, target.position, 5000) {
                for (law, mode) in [
                    (LawKind::GvfSum, GvfMode::Sum),
                    (LawKind::GvfNormalized, GvfMode::Normalized),
                ] {
                    let want = BuiltinLaw(law).law_vector(&cfg, &target, p).vector;
                    let got = field.law(mode, p).vector;
                    // The same through the GuidanceLaw the world flies, and Eq. 22.
                    let as_law = PathGvfLaw {
                        path: path.clone(),
                        mode,
                    };
                    assert_eq!(as_law.name(), law.name());
                    let (t_want, _) = cfg.total(&BuiltinLaw(law), &target, p);
                    let (t_got, s) = cfg.total(&as_law, &target, p);
                    assert_eq!(
                        s.vector.to_array().map(f64::to_bits),
                        want.to_array().map(f64::to_bits)
                    );
                    assert_eq!(
                        t_want.to_array().map(f64::to_bits),
                        t_got.to_array().map(f64::to_bits)
                    );
                    assert_eq!(
                        want.to_array().map(f64::to_bits),
                        got.to_array().map(f64::to_bits),
                        "{law} at {p}"
                    );
                    for &part in Part::ALL {
                        let want = cfg.part(law.law(), part, &target, p).expect("part");
                        let got = field.part(mode, part, p).vector;
                        assert_eq!(
                            want.to_array().map(f64::to_bits),
                            got.to_array().map(f64::to_bits),
                            "{law} {part:?} at {p}"
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn batch_is_the_circle_code_in_f32_and_f64() {
    let mut rng = Rng::new(22);
    let r = 20.0;
    let cfg = config(Orbit::Cw, r);
    let target = TargetState {
        position: DVec2::new(1.0, 2.0),
        velocity: DVec2::new(1.0, 0.5),
    };
    let path = Path::circle(r).expect("valid");
    let pts = points(&mut rng, target.position, 40_000);
    let xd: Vec<f64> = pts.iter().map(|p| p.x).collect();
    let yd: Vec<f64> = pts.iter().map(|p| p.y).collect();
    let xf: Vec<f32> = xd.iter().map(|&v| v as f32).collect();
    let yf: Vec<f32> = yd.iter().map(|&v| v as f32).collect();
    let n = pts.len();
    for (law, plaw) in [
        (LawKind::GvfSum, PathLaw::GvfSum),
        (LawKind::GvfNormalized, PathLaw::GvfNormalized),
    ] {
        for &part in Part::ALL {
            let old = BulkSpec {
                config: &cfg,
                target,
                law: law.law(),
                part,
            };
            let new = PathBulkSpec {
                config: &cfg,
                target,
                path: &path,
                geometry: None,
                law: plaw,
                part,
            };
            let (mut ax, mut ay, mut bx, mut by) =
                (vec![0f32; n], vec![0f32; n], vec![0f32; n], vec![0f32; n]);
            old.eval_par(&xf, &yf, &mut ax, &mut ay).expect("old");
            new.eval_par(&xf, &yf, &mut bx, &mut by).expect("new");
            assert!(
                ax.iter().zip(&bx).all(|(a, b)| a.to_bits() == b.to_bits())
                    && ay.iter().zip(&by).all(|(a, b)| a.to_bits() == b.to_bits()),
                "f32 {law} {part:?}"
            );
            let (mut ax, mut ay, mut bx, mut by) =
                (vec![0f64; n], vec![0f64; n], vec![0f64; n], vec![0f64; n]);
            old.eval(&xd, &yd, &mut ax, &mut ay).expect("old");
            new.eval(&xd, &yd, &mut bx, &mut by).expect("new");
            assert!(
                ax.iter().zip(&bx).all(|(a, b)| a.to_bits() == b.to_bits())
                    && ay.iter().zip(&by).all(|(a, b)| a.to_bits() == b.to_bits()),
                "f64 {law} {part:?}"
            );
        }
    }
}

#[test]
fn distance_is_radial_error_to_the_bit() {
    let mut rng = Rng::new(23);
    for r in [0.3, 4.285714285714286, 80.0] {
        // The orientation does not move a circle: any ψ gives the same bits.
        for psi in [0.0, 1.234] {
            let path = Path::new(circumnav::field::path::Shape::Circle { r }, psi).expect("valid");
            let geo = PathGeometry::new(&path).expect("geometry");
            for _ in 0..5000 {
                let p = DVec2::new(rng.uniform(-200.0, 200.0), rng.uniform(-200.0, 200.0));
                let c = DVec2::new(rng.uniform(-20.0, 20.0), rng.uniform(-20.0, 20.0));
                let want = (p - c).length() - r;
                let got = geo.distance(p - c).expect("finite");
                assert_eq!(want.to_bits(), got.to_bits(), "r {r} at {p}");
                assert_eq!(
                    geo.project(p - c).expect("finite").distance.to_bits(),
                    want.to_bits()
                );
            }
            assert_eq!(geo.length(), Some(std::f64::consts::TAU * r));
            assert_eq!(geo.min_radius_of_curvature(), Some(r));
            assert_eq!(geo.size(), Some(2.0 * r));
        }
    }
}
