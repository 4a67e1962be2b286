//! No NaN or infinity leaves the field code: on a dense grid through every
//! singular place (the centre, the circle, each obstacle's centre and inner
//! circle), and at random points with random parameters.

use crate::common;
use circumnav::choice::Choice as _;

use circumnav::field::bulk::BulkSpec;
use circumnav::field::schedule::Schedule;
use circumnav::field::{
    Activation, FieldConfig, GuidanceParams, LawKind, LyapunovMode, Obstacle, Orbit, Part,
    TargetState,
};
use common::Rng;
use glam::DVec2;

fn obstacles() -> Vec<Obstacle> {
    vec![
        Obstacle {
            center: DVec2::new(5.0, 10.0),
            radius: 5.0,
            weight: 50.0,
            inner_radius: 0.01,
            activation: Activation::SeedCode,
        },
        Obstacle {
            center: DVec2::new(-3.0, 2.0),
            radius: 1.0,
            weight: 2.0,
            inner_radius: 0.5,
            activation: Activation::Paper,
        },
    ]
}

fn check(cfg: &FieldConfig, target: TargetState, points: &[DVec2]) {
    let xs: Vec<f64> = points.iter().map(|p| p.x).collect();
    let ys: Vec<f64> = points.iter().map(|p| p.y).collect();
    let xs32: Vec<f32> = xs.iter().map(|&x| x as f32).collect();
    let ys32: Vec<f32> = ys.iter().map(|&y| y as f32).collect();
    for &law in LawKind::ALL {
        for part in Part::ALL.iter().copied().filter(|p| p.applies_to(law)) {
            let spec = BulkSpec {
                config: cfg,
                target,
                law: law.law(),
                part,
            };
            let (mut ox, mut oy) = (vec![0.0; xs.len()], vec![0.0; xs.len()]);
            spec.eval(&xs, &ys, &mut ox, &mut oy)
                .unwrap_or_else(|e| panic!("{e}"));
            let (mut fx, mut fy) = (vec![0.0f32; xs.len()], vec![0.0f32; xs.len()]);
            spec.eval(&xs32, &ys32, &mut fx, &mut fy)
                .unwrap_or_else(|e| panic!("{e}"));
            for i in 0..xs.len() {
                assert!(
                    ox[i].is_finite()
                        && oy[i].is_finite()
                        && fx[i].is_finite()
                        && fy[i].is_finite(),
                    "{law} {part:?} at {}: f64 ({}, {}), f32 ({}, {})",
                    points[i],
                    ox[i],
                    oy[i],
                    fx[i],
                    fy[i]
                );
            }
            for &p in points {
                let v = cfg.part(law.law(), part, &target, p).unwrap_or_default();
                assert!(v.is_finite(), "{law} {part:?} at {p}: {v}");
            }
        }
    }
}

#[test]
fn dense_grid_through_every_singular_place() {
    for (orbit, mode) in [
        (Orbit::Cw, LyapunovMode::Add),
        (Orbit::Ccw, LyapunovMode::Exact),
    ] {
        for dz in [0.0, 1.0] {
            let cfg = FieldConfig {
                guidance: GuidanceParams {
                    standoff_radius: Some(4.0),
                    plane_offset: dz,
                    orbit,
                    lyapunov_mode: mode,
                    ..Default::default()
                },
                vehicle_speed: 1.0,
                wind: DVec2::new(0.1, 0.0),
                obstacles: obstacles(),
                geometry: None,
                path: None,
            };
            for velocity in [DVec2::ZERO, DVec2::new(0.2, 0.0), DVec2::new(3.0, 0.0)] {
                let c = DVec2::new(1.0, -1.0);
                let target = TargetState {
                    position: c,
                    velocity,
                };
                let mut pts = Vec::new();
                for i in 0..=120 {
                    for j in 0..=120 {
                        pts.push(c + DVec2::new(i as f64 - 60.0, j as f64 - 60.0) * 0.25);
                    }
                }
                pts.push(c);
                for k in 0..360 {
                    let u = DVec2::from_angle((k as f64).to_radians());
                    pts.push(c + u * 4.0);
                    for o in obstacles() {
                        pts.push(o.center + u * o.inner_radius);
                        pts.push(o.center + u * o.radius);
                    }
                }
                for o in obstacles() {
                    pts.push(o.center);
                }
                check(&cfg, target, &pts);
            }
        }
    }
}

#[test]
fn random_points_and_parameters() {
    let mut rng = Rng::new(99);
    for _ in 0..300 {
        let scale = 10f64.powf(rng.uniform(-3.0, 3.0));
        let cfg = FieldConfig {
            guidance: GuidanceParams {
                standoff_radius: Some(10f64.powf(rng.uniform(-2.0, 2.0))),
                g: rng.uniform(0.0, 10.0),
                h: rng.uniform(0.0, 10.0),
                l: rng.uniform(0.0, 10.0),
                plane_offset: rng.uniform(0.0, 2.0),
                orbit: if rng.uniform(0.0, 1.0) < 0.5 {
                    Orbit::Cw
                } else {
                    Orbit::Ccw
                },
                lyapunov_mode: if rng.uniform(0.0, 1.0) < 0.5 {
                    LyapunovMode::Add
                } else {
                    LyapunovMode::Exact
                },
                beta: 1.0,
                k1: 1.0,
                k2: 1.0,
                blend_in: 0.1,
                blend_out: 1.0,
                g_schedule: if rng.uniform(0.0, 1.0) < 0.5 {
                    Schedule::new(&[[0.0, rng.uniform(0.0, 10.0)], [1.0, 0.5]]).unwrap_or_default()
                } else {
                    Schedule::default()
                },
                h_schedule: Schedule::default(),
                l_schedule: Schedule::new(&[[0.5, 0.0]]).unwrap_or_default(),
            },
            vehicle_speed: rng.uniform(0.1, 10.0),
            wind: DVec2::new(rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0)),
            obstacles: obstacles(),
            geometry: None,
            path: None,
        };
        let target = TargetState {
            position: DVec2::new(rng.uniform(-5.0, 5.0), rng.uniform(-5.0, 5.0)),
            velocity: DVec2::new(rng.uniform(-5.0, 5.0), rng.uniform(-5.0, 5.0)),
        };
        let pts: Vec<DVec2> = (0..200)
            .map(|_| DVec2::new(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)) * scale)
            .collect();
        check(&cfg, target, &pts);
    }
}
