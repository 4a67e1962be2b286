//! The circulation part alone (maths §2), computed on the CPU by the scalar
//! code and by the batch evaluator in f64 and f32, against hand values:
//! `V_circ = (2 d_y, −2 d_x)` clockwise, its negative counter-clockwise;
//! gvf-sum adds `H V_circ`, gvf-normalized `H û(V_circ)`. It depends on
//! nothing but `d`, the orbit and H.

use circumnav::field::batch::{BatchSpec, Kernel};
use circumnav::field::gvf::circulation;
use circumnav::field::{FieldConfig, GuidanceParams, LawKind, Orbit, Part, TargetState};
use glam::DVec2;

/// `(d, V_circ clockwise)` by hand; counter-clockwise is the negative.
fn cases() -> [(DVec2, DVec2); 4] {
    [
        // d = (3, 4): (2·4, −2·3) = (8, −6); |·| = 10.
        (DVec2::new(3.0, 4.0), DVec2::new(8.0, -6.0)),
        // d = (−1, 0), west of the target: (0, 2), northwards, i.e.
        // clockwise (west → north → east).
        (DVec2::new(-1.0, 0.0), DVec2::new(0.0, 2.0)),
        // d = (0, 0.25), north, close in: (0.5, 0), eastwards.
        (DVec2::new(0.0, 0.25), DVec2::new(0.5, 0.0)),
        // d = (−6, −8): (−16, 12); |·| = 20.
        (DVec2::new(-6.0, -8.0), DVec2::new(-16.0, 12.0)),
    ]
}

#[track_caller]
fn assert_vec(got: DVec2, want: DVec2, tol: f64, what: &str) {
    assert!(
        (got - want).length() <= tol * want.length().max(1.0),
        "{what}: got {got}, by hand {want}"
    );
}

#[test]
fn the_part_function_gives_the_hand_values() {
    for (d, cw) in cases() {
        let got_cw = circulation(d, Orbit::Cw);
        let got_ccw = circulation(d, Orbit::Ccw);
        assert_eq!((got_cw.z, got_ccw.z), (0.0, 0.0));
        assert_vec(got_cw.truncate(), cw, 1e-15, &format!("cw at {d}"));
        assert_vec(got_ccw.truncate(), -cw, 1e-15, &format!("ccw at {d}"));
    }
}

/// Parameters that must not change the part: radius, G, L, Δz, the target's
/// velocity, the wind and the airspeed all differ between the two.
fn configs(orbit: Orbit, h: f64) -> [(FieldConfig, TargetState); 2] {
    let a = FieldConfig {
        guidance: GuidanceParams {
            standoff_radius: Some(1.5),
            g: 0.3,
            h,
            l: 2.0,
            plane_offset: 1.0,
            orbit,
            ..Default::default()
        },
        vehicle_speed: 1.0,
        ..Default::default()
    };
    let b = FieldConfig {
        guidance: GuidanceParams {
            standoff_radius: Some(40.0),
            g: 7.0,
            h,
            l: 0.0,
            plane_offset: 0.0,
            orbit,
            ..Default::default()
        },
        vehicle_speed: 9.0,
        wind: DVec2::new(0.4, -0.1),
        ..Default::default()
    };
    let ta = TargetState {
        position: DVec2::new(2.0, -3.0),
        velocity: DVec2::ZERO,
    };
    let tb = TargetState {
        position: DVec2::new(2.0, -3.0),
        velocity: DVec2::new(-1.5, 0.7),
    };
    [(a, ta), (b, tb)]
}

#[test]
fn both_gvf_laws_add_it_on_the_cpu_in_f64_and_f32() {
    let h = 0.5;
    for orbit in [Orbit::Cw, Orbit::Ccw] {
        let sign = if orbit == Orbit::Cw { 1.0 } else { -1.0 };
        for (cfg, target) in configs(orbit, h) {
            // gvf-sum: H V_circ. For d = (3, 4), cw: 0.5 (8, −6) = (4, −3).
            // gvf-normalized: H û(V_circ). For d = (3, 4), cw:
            // 0.5 (0.8, −0.6) = (0.4, −0.3).
            for law in [LawKind::GvfSum, LawKind::GvfNormalized] {
                let want: Vec<DVec2> = cases()
                    .iter()
                    .map(|&(_, cw)| {
                        let v = sign * cw;
                        h * if law == LawKind::GvfSum {
                            v
                        } else {
                            v / v.length()
                        }
                    })
                    .collect();
                let points: Vec<DVec2> =
                    cases().iter().map(|&(d, _)| target.position + d).collect();
                let what = |i: usize| format!("{law} {orbit:?} at d = {}", cases()[i].0);
                // The scalar code.
                for (i, &p) in points.iter().enumerate() {
                    let got = cfg
                        .part(law.law(), Part::Circulation, &target, p)
                        .unwrap_or_default();
                    assert_vec(got, want[i], 1e-15, &what(i));
                }
                // The batch evaluator, both code paths, f64 and f32.
                let spec = BatchSpec {
                    config: &cfg,
                    target,
                    law: law.law(),
                    part: Part::Circulation,
                };
                for kernel in [Kernel::Auto, Kernel::Generic] {
                    let xs: Vec<f64> = points.iter().map(|p| p.x).collect();
                    let ys: Vec<f64> = points.iter().map(|p| p.y).collect();
                    let (mut ox, mut oy) = (vec![0.0; 4], vec![0.0; 4]);
                    spec.eval_with(kernel, &xs, &ys, &mut ox, &mut oy)
                        .unwrap_or_else(|e| panic!("{e}"));
                    let xs32: Vec<f32> = xs.iter().map(|&x| x as f32).collect();
                    let ys32: Vec<f32> = ys.iter().map(|&y| y as f32).collect();
                    let (mut fx, mut fy) = (vec![0.0f32; 4], vec![0.0f32; 4]);
                    spec.eval_with(kernel, &xs32, &ys32, &mut fx, &mut fy)
                        .unwrap_or_else(|e| panic!("{e}"));
                    for i in 0..4 {
                        assert_vec(
                            DVec2::new(ox[i], oy[i]),
                            want[i],
                            1e-15,
                            &format!("{} batch f64 {kernel:?}", what(i)),
                        );
                        // f32: a few units in the last place of a number ~20.
                        assert_vec(
                            DVec2::new(f64::from(fx[i]), f64::from(fy[i])),
                            want[i],
                            1e-6,
                            &format!("{} batch f32 {kernel:?}", what(i)),
                        );
                    }
                }
            }
        }
    }
}
