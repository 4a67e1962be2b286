//! Both f32 code paths of gvf-sum's batch evaluation (the hand-written
//! AVX2+FMA kernel and the generic per-point code) against the f64 field
//! (maths §7): on every machine the generic path is forced with
//! [`Kernel::Generic`]; the kernel runs under [`Kernel::Auto`] where the CPU
//! has AVX2 and FMA, and where it does not, the test says so on the
//! terminal instead of passing quietly (and fails when `CI` is set).
//!
//! The bound: the f32 arrow is within 1e-3 rad of the f64 one wherever the
//! field is not near zero, i.e. where `|V| ≥ 1e-3 (|G V_conv| + |H V_circ| +
//! |L V_tv|)` (the terms gvf-sum adds). Where the terms cancel further, f32
//! rounding decides the direction, as in any f32 code. `total` without
//! obstacles is `û(V)`: the same direction, the same bound.

use crate::common;
use circumnav::choice::Choice as _;

use std::io::Write as _;

use circumnav::field::bulk::{BulkSpec, Kernel, hand_kernel_available};
use circumnav::field::{FieldConfig, GuidanceParams, LawKind, Orbit, Part, TargetState};
use common::Rng;
use glam::DVec2;

/// Fields and point clouds that stress different terms: the seed's numbers,
/// a large radius (the convergence part dominates), and close to a fast
/// target (the time-varying part dominates), both orbit directions.
fn cases() -> Vec<(FieldConfig, TargetState, Vec<f32>, Vec<f32>)> {
    let mut rng = Rng::new(5);
    let mut out = Vec::new();
    let setups = [
        (4.2857, 1.0, 1.0, 1.0, DVec2::new(0.2, 0.0), 30.0, Orbit::Cw),
        (
            100.0,
            0.01,
            2.0,
            1.0,
            DVec2::new(3.0, -2.0),
            300.0,
            Orbit::Ccw,
        ),
        (1.0, 1.0, 0.5, 2.0, DVec2::new(3.0, -2.0), 2.0, Orbit::Cw),
        (14.3, 3.0, 0.2, 1.0, DVec2::new(-1.0, 0.5), 60.0, Orbit::Ccw),
    ];
    for (r, g, h, l, cdot, half_width, orbit) in setups {
        let cfg = FieldConfig {
            guidance: GuidanceParams {
                standoff_radius: Some(r),
                g,
                h,
                l,
                plane_offset: 1.0,
                orbit,
                ..Default::default()
            },
            vehicle_speed: 1.0,
            ..Default::default()
        };
        let target = TargetState {
            position: DVec2::new(rng.uniform(-5.0, 5.0), rng.uniform(-5.0, 5.0)),
            velocity: cdot,
        };
        // 20 003 points: not a multiple of 8 or 16, so the kernel's padded
        // head and tail run too.
        let n = 20_003;
        let xs = (0..n)
            .map(|_| (target.position.x + rng.uniform(-half_width, half_width)) as f32)
            .collect();
        let ys = (0..n)
            .map(|_| (target.position.y + rng.uniform(-half_width, half_width)) as f32)
            .collect();
        out.push((cfg, target, xs, ys));
    }
    out
}

fn eval32(
    spec: &BulkSpec,
    kernel: Kernel,
    xs: &[f32],
    ys: &[f32],
    par: bool,
) -> (Vec<f32>, Vec<f32>) {
    let (mut ox, mut oy) = (vec![0.0f32; xs.len()], vec![0.0f32; xs.len()]);
    let r = if par {
        spec.eval_par_with(kernel, xs, ys, &mut ox, &mut oy)
    } else {
        spec.eval_with(kernel, xs, ys, &mut ox, &mut oy)
    };
    r.unwrap_or_else(|e| panic!("{e}"));
    (ox, oy)
}

/// Checks one kernel against f64 on every case; returns the worst angle.
fn check_against_f64(kernel: Kernel) -> f64 {
    let mut worst = 0.0f64;
    for (ci, (cfg, target, xs, ys)) in cases().iter().enumerate() {
        for part in [Part::Law, Part::Total] {
            let spec = BulkSpec {
                config: cfg,
                target: *target,
                law: LawKind::GvfSum.law(),
                part,
            };
            let (fx, fy) = eval32(&spec, kernel, xs, ys, true);
            let mut checked = 0;
            for i in 0..xs.len() {
                // The f64 field at the f32 point: only the evaluation differs.
                let p = DVec2::new(f64::from(xs[i]), f64::from(ys[i]));
                let exact = cfg
                    .part(LawKind::GvfSum.law(), part, target, p)
                    .unwrap_or_default();
                let law = cfg
                    .part(LawKind::GvfSum.law(), Part::Law, target, p)
                    .unwrap_or_default();
                let terms: f64 = [Part::Convergence, Part::Circulation, Part::TimeVarying]
                    .iter()
                    .map(|&q| {
                        cfg.part(LawKind::GvfSum.law(), q, target, p)
                            .unwrap_or_default()
                            .length()
                    })
                    .sum();
                if law.length() < 1e-3 * terms {
                    continue;
                }
                checked += 1;
                let got = DVec2::new(f64::from(fx[i]), f64::from(fy[i]));
                let angle = exact.angle_to(got).abs();
                assert!(
                    angle <= 1e-3,
                    "{kernel:?}, case {ci}, {part:?} at {p}: f32 {got} vs f64 {exact}: {angle} rad"
                );
                worst = worst.max(angle);
            }
            assert!(
                checked > xs.len() / 2,
                "case {ci}: only {checked} points checked"
            );
        }
    }
    worst
}

#[test]
fn the_generic_f32_path_points_within_a_milliradian() {
    let worst = check_against_f64(Kernel::Generic);
    println!("generic f32 path: worst angle {worst:e} rad");
}

#[test]
fn the_avx2_fma_kernel_points_within_a_milliradian() {
    if !hand_kernel_available() {
        // Under CI a machine without the kernel's instructions must not
        // pass this test untested.
        assert!(
            std::env::var_os("CI").is_none(),
            "CI is set and this CPU has no AVX2+FMA: the hand-written gvf-sum kernel \
             cannot be tested here"
        );
        // Straight to the terminal: the test harness captures `eprintln!`
        // of a passing test, not writes to the stream itself.
        let _ = writeln!(
            std::io::stderr(),
            "\n*** the_avx2_fma_kernel_points_within_a_milliradian: this CPU has no \
             AVX2+FMA, so the hand-written gvf-sum kernel was NOT tested here; only the \
             generic f32 path was (see the other tests in this file). ***\n"
        );
        return;
    }
    let worst = check_against_f64(Kernel::Auto);
    println!("AVX2+FMA kernel: worst angle {worst:e} rad");
    // And it really is another code path: its reciprocal estimate and fused
    // operations round differently from the generic code on some points.
    let (cfg, target, xs, ys) = &cases()[0];
    let spec = BulkSpec {
        config: cfg,
        target: *target,
        law: LawKind::GvfSum.law(),
        part: Part::Law,
    };
    let auto = eval32(&spec, Kernel::Auto, xs, ys, false);
    let generic = eval32(&spec, Kernel::Generic, xs, ys, false);
    let differ = (0..xs.len())
        .filter(|&i| {
            auto.0[i].to_bits() != generic.0[i].to_bits()
                || auto.1[i].to_bits() != generic.1[i].to_bits()
        })
        .count();
    println!(
        "{differ} of {} points differ in their bits between the paths",
        xs.len()
    );
    assert!(
        differ > 0,
        "Kernel::Auto gave the generic path's bits everywhere"
    );
}

#[test]
fn the_switch_changes_nothing_where_there_is_no_kernel() {
    // f64 everywhere, f32 for the other laws and parts, and gvf-sum's total
    // with an obstacle: one code path, whatever the switch says. Parallel
    // equals serial for both choices.
    let (mut cfg, target, xs, ys) = cases().remove(0);
    let xd: Vec<f64> = xs.iter().map(|&x| f64::from(x)).collect();
    let yd: Vec<f64> = ys.iter().map(|&y| f64::from(y)).collect();
    let n = xs.len();
    for &law in LawKind::ALL {
        for part in Part::ALL.iter().copied().filter(|p| p.applies_to(law)) {
            let spec = BulkSpec {
                config: &cfg,
                target,
                law: law.law(),
                part,
            };
            let mut outs = Vec::new();
            for kernel in [Kernel::Auto, Kernel::Generic] {
                let (mut ox, mut oy) = (vec![0.0; n], vec![0.0; n]);
                spec.eval_with(kernel, &xd, &yd, &mut ox, &mut oy)
                    .unwrap_or_else(|e| panic!("{e}"));
                let (mut px, mut py) = (vec![0.0; n], vec![0.0; n]);
                spec.eval_par_with(kernel, &xd, &yd, &mut px, &mut py)
                    .unwrap_or_else(|e| panic!("{e}"));
                assert!(bits64(&ox) == bits64(&px) && bits64(&oy) == bits64(&py));
                outs.push((bits64(&ox), bits64(&oy)));
            }
            assert!(
                outs[0] == outs[1],
                "f64 {law} {part:?}: the switch changed bits"
            );
            let hand = law == LawKind::GvfSum && matches!(part, Part::Law | Part::Total);
            if !hand {
                let a = eval32(&spec, Kernel::Auto, &xs, &ys, false);
                let g = eval32(&spec, Kernel::Generic, &xs, &ys, true);
                assert!(
                    bits32(&a.0) == bits32(&g.0) && bits32(&a.1) == bits32(&g.1),
                    "f32 {law} {part:?}: the switch changed bits"
                );
            }
        }
    }
    cfg.obstacles.push(circumnav::field::Obstacle {
        center: DVec2::new(5.0, 5.0),
        radius: 3.0,
        weight: 10.0,
        inner_radius: 0.01,
        activation: circumnav::field::Activation::Paper,
    });
    let spec = BulkSpec {
        config: &cfg,
        target,
        law: LawKind::GvfSum.law(),
        part: Part::Total,
    };
    let a = eval32(&spec, Kernel::Auto, &xs, &ys, true);
    let g = eval32(&spec, Kernel::Generic, &xs, &ys, false);
    assert!(bits32(&a.0) == bits32(&g.0) && bits32(&a.1) == bits32(&g.1));
}

fn bits64(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

fn bits32(v: &[f32]) -> Vec<u32> {
    v.iter().map(|x| x.to_bits()).collect()
}
