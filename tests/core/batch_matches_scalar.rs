//! The batch evaluator computes the scalar field: f64 bit for bit, parallel
//! equal to serial, f32 arrows within 1e-3 rad of the f64 ones wherever the
//! field is not near zero. "Near zero" is relative to the terms summed: the
//! bound holds where |V| ≥ 1e-3 · Σ|terms| (the law's weighted parts, or its
//! `V_L` and `c`; each obstacle's repulsion; 1 for the normalized law in
//! `total`). Where the terms cancel further, f32 rounding decides the
//! direction, as it would in any f32 code; and below 1e-30 (the repulsion's
//! far tail) f32 has no such numbers.

use crate::common;
use circumnav::choice::Choice as _;

use circumnav::field::bulk::{BulkError, BulkSpec};
use circumnav::field::{FieldConfig, LawKind, Part, TargetState};
use common::Rng;
use glam::DVec2;

fn setup() -> (FieldConfig, TargetState, Vec<f64>, Vec<f64>) {
    let s = common::preset("seed-obstacles");
    let mut cfg = s.field_config();
    cfg.wind = DVec2::new(0.05, -0.02);
    let target = TargetState {
        position: DVec2::new(3.0, 1.0),
        velocity: DVec2::new(0.2, 0.1),
    };
    let mut rng = Rng::new(7);
    let n = 50_000;
    let xs = (0..n).map(|_| rng.uniform(-30.0, 30.0)).collect();
    let ys = (0..n).map(|_| rng.uniform(-30.0, 30.0)).collect();
    (cfg, target, xs, ys)
}

#[test]
fn batch_f64_equals_scalar_and_parallel_equals_serial() {
    let (cfg, target, xs, ys) = setup();
    let n = xs.len();
    for &law in LawKind::ALL {
        for part in Part::ALL.iter().copied().filter(|p| p.applies_to(law)) {
            let spec = BulkSpec {
                config: &cfg,
                target,
                law: law.law(),
                part,
            };
            let (mut ox, mut oy) = (vec![0.0; n], vec![0.0; n]);
            spec.eval(&xs, &ys, &mut ox, &mut oy)
                .unwrap_or_else(|e| panic!("{e}"));
            let (mut px, mut py) = (vec![0.0; n], vec![0.0; n]);
            spec.eval_par(&xs, &ys, &mut px, &mut py)
                .unwrap_or_else(|e| panic!("{e}"));
            for i in 0..n {
                let p = DVec2::new(xs[i], ys[i]);
                let want = cfg.part(law.law(), part, &target, p).unwrap_or_default();
                assert_eq!(
                    (ox[i].to_bits(), oy[i].to_bits()),
                    (want.x.to_bits(), want.y.to_bits()),
                    "{law} {part:?} at {p}"
                );
                assert_eq!(
                    (px[i].to_bits(), py[i].to_bits()),
                    (ox[i].to_bits(), oy[i].to_bits())
                );
            }
        }
    }
}

#[test]
fn batch_f32_points_within_a_milliradian() {
    let (cfg, target, xs, ys) = setup();
    let n = xs.len();
    let xs32: Vec<f32> = xs.iter().map(|&x| x as f32).collect();
    let ys32: Vec<f32> = ys.iter().map(|&y| y as f32).collect();
    let mut worst = 0.0f64;
    for &law in LawKind::ALL {
        for part in Part::ALL.iter().copied().filter(|p| p.applies_to(law)) {
            let spec = BulkSpec {
                config: &cfg,
                target,
                law: law.law(),
                part,
            };
            let (mut fx, mut fy) = (vec![0.0f32; n], vec![0.0f32; n]);
            spec.eval_par(&xs32, &ys32, &mut fx, &mut fy)
                .unwrap_or_else(|e| panic!("{e}"));
            let exact: Vec<DVec2> = (0..n)
                .map(|i| {
                    // The f64 field at the f32 point: isolates evaluation error.
                    let p = DVec2::new(xs32[i] as f64, ys32[i] as f64);
                    cfg.part(law.law(), part, &target, p).unwrap_or_default()
                })
                .collect();
            for i in 0..n {
                let p = DVec2::new(xs32[i] as f64, ys32[i] as f64);
                let near_zero = 1e-3 * term_scale(&cfg, &target, law, part, p);
                // Below 1e-30, f32 cannot hold the value at all (its
                // smallest normal number is 1.2e-38).
                if exact[i].length() < near_zero.max(1e-30) {
                    continue;
                }
                let got = DVec2::new(fx[i] as f64, fy[i] as f64);
                let angle = exact[i].angle_to(got).abs();
                worst = worst.max(angle);
                assert!(
                    angle <= 1e-3,
                    "{law} {part:?} at ({}, {}): {angle} rad",
                    xs32[i],
                    ys32[i]
                );
            }
        }
    }
    eprintln!("worst f32 angle error: {worst:e} rad");
}

/// Σ |terms| that the part adds up at `p`.
fn term_scale(cfg: &FieldConfig, t: &TargetState, law: LawKind, part: Part, p: DVec2) -> f64 {
    let obstacles: f64 = cfg.obstacles.iter().map(|o| o.repulsion(p).length()).sum();
    let law_terms = || match law {
        LawKind::Lyapunov => cfg.vehicle_speed + (t.velocity - cfg.wind).length(),
        _ => [Part::Convergence, Part::Circulation, Part::TimeVarying]
            .iter()
            .map(|&q| cfg.part(law.law(), q, t, p).unwrap_or_default().length())
            .sum(),
    };
    match part {
        Part::Total => 1.0 + obstacles,
        Part::Repulsion => obstacles,
        Part::Law => law_terms(),
        _ => cfg.part(law.law(), part, t, p).unwrap_or_default().length(),
    }
}

#[test]
fn batch_rejects_mismatched_slices_and_missing_parts() {
    let (cfg, target, xs, ys) = setup();
    let spec = BulkSpec {
        config: &cfg,
        target,
        law: LawKind::GvfSum.law(),
        part: Part::Law,
    };
    let (mut ox, mut oy) = (vec![0.0; 3], vec![0.0; xs.len()]);
    assert!(matches!(
        spec.eval(&xs, &ys, &mut ox, &mut oy),
        Err(BulkError::LengthMismatch { .. })
    ));
    let lyap = BulkSpec {
        law: LawKind::Lyapunov.law(),
        part: Part::Circulation,
        ..spec
    };
    let mut ox = vec![0.0; xs.len()];
    assert!(matches!(
        lyap.eval(&xs, &ys, &mut ox, &mut oy),
        Err(BulkError::PartNotForLaw { .. })
    ));
}

#[test]
fn batch_f32_holds_near_a_fast_target() {
    // Near the centre of a fast target the time-varying part dominates: the
    // f32 reciprocal there must be exact enough too.
    let s = common::preset("seed-pulse");
    let cfg = s.field_config();
    let target = TargetState {
        position: DVec2::new(1.0, -2.0),
        velocity: DVec2::new(3.0, -2.0),
    };
    let mut rng = Rng::new(11);
    let n = 20_000;
    let xs32: Vec<f32> = (0..n)
        .map(|_| (1.0 + rng.uniform(-2.0, 2.0)) as f32)
        .collect();
    let ys32: Vec<f32> = (0..n)
        .map(|_| (-2.0 + rng.uniform(-2.0, 2.0)) as f32)
        .collect();
    for law in [LawKind::GvfSum, LawKind::GvfNormalized] {
        for part in [Part::Law, Part::Total] {
            let spec = BulkSpec {
                config: &cfg,
                target,
                law: law.law(),
                part,
            };
            let (mut fx, mut fy) = (vec![0.0f32; n], vec![0.0f32; n]);
            spec.eval_par(&xs32, &ys32, &mut fx, &mut fy)
                .unwrap_or_else(|e| panic!("{e}"));
            for i in 0..n {
                let p = DVec2::new(xs32[i] as f64, ys32[i] as f64);
                let exact = cfg.part(law.law(), part, &target, p).unwrap_or_default();
                if exact.length() < 1e-3 * term_scale(&cfg, &target, law, part, p) {
                    continue;
                }
                let angle = exact.angle_to(DVec2::new(fx[i] as f64, fy[i] as f64)).abs();
                assert!(angle <= 1e-3, "{law} {part:?} at {p}: {angle} rad");
            }
        }
    }
}
