//! The f32 fast path (`sim/batch.rs`) flies wind, the rate-limited heading
//! and an estimated target as the f64 path (the world's own arithmetic,
//! bit for bit: `batch_f64_equals_world`) does, within stated tolerances:
//!
//! - after 60 steps (before rounding differences can grow through the
//!   feedback loop), every vehicle is within 1e-3 m of its f64 twin and its
//!   heading within 1e-3 rad (f32 keeps positions to ~1e-6 relative at
//!   these sizes, ~1e-5 m a step at most);
//! - over the whole flight (3000 steps) the verdicts agree for all but 8
//!   of the 64 starts (measured: 6 differ in the windy rate-limited case,
//!   each a start hovering at the band's edge that settles after 70–160 s
//!   in one precision and never in the other; the first 60 steps agree to
//!   1e-3, so the difference is the loop's sensitivity, not the step),
//!   and of the starts converged in both, the settled convergence times
//!   agree to the step for at least 80 % and within 1 s for all;
//! - flown step counts: with `stop_when_final = false` exactly the steps
//!   asked; with it, the fast path stops a chunk at a multiple of 64 steps
//!   (or `N`), and every outcome's count is the steps it really flew: the
//!   same start flown that many steps without stopping ends at the same
//!   bits; stopping changes no verdict or time.
//!
//! And the fast path's plain loop, forced, gives the automatic choice's
//! numbers to the bit (the AVX2 loop where the CPU has it); under `CI` a
//! CPU without AVX2 fails the test instead of passing untested.

use crate::common;

use std::io::Write as _;

use circumnav::field::LawKind;
use circumnav::sim::batch::{BatchSetup, FlightOutcome, FlyOptions, Precision, Start, Verdict};
use circumnav::sim::{EstimateConfig, HeadingMode, Scenario, Wind};
use glam::DVec2;

fn starts(scale: f64) -> Vec<Start> {
    let mut v = Vec::new();
    for i in 0..8 {
        for j in 0..8 {
            v.push(Start {
                position: DVec2::new(
                    (i as f64 / 3.5 - 1.0) * 2.5 * scale,
                    (j as f64 / 3.5 - 1.0) * 2.5 * scale,
                ),
                heading_rad: -3.0 + 0.77 * ((i * 8 + j) % 8) as f64,
            });
        }
    }
    v
}

/// The seed's pulse with wind, the rate-limited heading and an estimated
/// (noisy, delayed) target.
fn windy_estimated(mode: HeadingMode) -> Scenario {
    let mut s = common::preset("seed-pulse");
    s.vehicle.heading_mode = mode;
    s.wind = Wind {
        speed: 0.3,
        direction_rad: 0.7,
    };
    s.estimate = Some(EstimateConfig {
        position_noise: 0.3,
        velocity_noise: 0.05,
        delay_s: 0.5,
        seed: 7,
    });
    s
}

fn fly(
    setup: &BatchSetup,
    starts: &[Start],
    steps: Option<u64>,
    stop: bool,
    p: Precision,
) -> Vec<FlightOutcome> {
    setup
        .fly(
            starts,
            &FlyOptions {
                steps,
                stop_when_final: stop,
                precision: p,
            },
            None,
            None,
        )
        .expect("not interrupted")
}

fn heading_gap(a: f64, b: f64) -> f64 {
    circumnav::field::wrap_angle(a - b).abs()
}

fn check_short(s: &Scenario, law: LawKind, scale: f64, tag: &str) {
    let setup = BatchSetup::new(s, law).unwrap_or_else(|e| panic!("{tag}: {e}"));
    assert!(setup.has_f32_path(), "{tag} {law}: no fast path");
    let st = starts(scale);
    let a = fly(&setup, &st, Some(60), false, Precision::F32);
    let b = fly(&setup, &st, Some(60), false, Precision::F64);
    let mut worst = (0.0f64, 0.0f64);
    for (i, (x, y)) in a.iter().zip(&b).enumerate() {
        assert_eq!(x.steps, 60, "{tag} {law} start {i}: f32 steps");
        assert_eq!(y.steps, 60, "{tag} {law} start {i}: f64 steps");
        let dp = (x.position - y.position).length();
        let dh = heading_gap(x.heading, y.heading);
        worst = (worst.0.max(dp), worst.1.max(dh));
        assert!(
            dp <= 1e-3 && dh <= 1e-3,
            "{tag} {law} start {i} after 60 steps: f32 at {} heading {}, f64 at {} heading {} \
             (Δp {dp:e} m, Δθ {dh:e} rad)",
            x.position,
            x.heading,
            y.position,
            y.heading
        );
    }
    eprintln!(
        "{tag} {law}: worst Δp {:e} m, Δθ {:e} rad after 60 steps",
        worst.0, worst.1
    );
}

/// The whole flight; returns (starts converged in both precisions, of
/// them with the same settled time to the step).
fn check_whole(s: &Scenario, law: LawKind, scale: f64, tag: &str) -> (usize, usize) {
    let setup = BatchSetup::new(s, law).unwrap_or_else(|e| panic!("{tag}: {e}"));
    let st = starts(scale);
    let n = setup.steps();
    let a = fly(&setup, &st, None, false, Precision::F32);
    let b = fly(&setup, &st, None, false, Precision::F64);
    let (mut same, mut both, mut differ) = (0, 0, Vec::new());
    for (i, (x, y)) in a.iter().zip(&b).enumerate() {
        assert_eq!((x.steps, y.steps), (n, n), "{tag} {law} start {i}: steps");
        if x.verdict != y.verdict {
            differ.push((
                i,
                x.verdict,
                y.verdict,
                x.convergence_time_s,
                y.convergence_time_s,
            ));
        }
        if let (Some(t32), Some(t64)) = (x.convergence_time_s, y.convergence_time_s) {
            both += 1;
            same += usize::from(t32 == t64);
            assert!(
                (t32 - t64).abs() <= 1.0,
                "{tag} {law} start {i}: settled at {t32} s in f32, {t64} s in f64"
            );
        }
    }
    eprintln!(
        "{tag} {law}: {same} of {both} convergence times equal to the step; verdicts differ {differ:?}"
    );
    assert!(
        differ.len() <= 8,
        "{tag} {law}: verdicts differ for {differ:?}"
    );
    check_stopping(&setup, &st, &a, &b, law, tag);
    (both, same)
}

/// Stopping at final verdicts: the fast path stops a whole chunk (here
/// one: 64 starts) at a multiple of 64 steps or at `N`; each outcome's
/// step count is the steps really flown (the same start flown that many
/// steps without stopping ends at the same bits), in either precision; and
/// stopping changes no verdict and no time (`a`, `b`: the flights to the
/// end).
fn check_stopping(
    setup: &BatchSetup,
    st: &[Start],
    a: &[FlightOutcome],
    b: &[FlightOutcome],
    law: LawKind,
    tag: &str,
) {
    let n = setup.steps();
    for (p, full) in [(Precision::F32, a), (Precision::F64, b)] {
        let stop = fly(setup, st, None, true, p);
        let bits = |o: &FlightOutcome| {
            (
                o.position.x.to_bits(),
                o.position.y.to_bits(),
                o.heading.to_bits(),
            )
        };
        for (i, x) in stop.iter().enumerate() {
            if p == Precision::F32 {
                assert!(
                    x.steps == n || (x.steps % 64 == 0 && x.steps == stop[0].steps),
                    "{tag} {law} start {i}: f32 stopped after {} steps (N = {n}, lane 0: {})",
                    x.steps,
                    stop[0].steps
                );
            }
            assert_eq!(
                (x.verdict, x.convergence_time_s),
                (full[i].verdict, full[i].convergence_time_s),
                "{tag} {law} start {i}: {p} verdict when stopping vs flying to the end"
            );
            let again = fly(setup, &st[i..=i], Some(x.steps), false, p);
            assert_eq!(
                bits(x),
                bits(&again[0]),
                "{tag} {law} start {i}: {p} says {} steps flown, but flying that many ends elsewhere",
                x.steps
            );
        }
    }
}

#[test]
fn circle_with_wind_bang_bang_and_estimate() {
    let s = windy_estimated(HeadingMode::BangBang);
    for law in LawKind::SEED {
        check_short(&s, law, 4.0, "seed-pulse wind+estimate bang-bang");
    }
}

#[test]
fn stopping_at_final_verdicts_bang_bang_with_wind_and_estimate() {
    let s = windy_estimated(HeadingMode::BangBang);
    let st = starts(4.0);
    for law in LawKind::SEED {
        let setup = BatchSetup::new(&s, law).expect("setup");
        let a = fly(&setup, &st, None, false, Precision::F32);
        let b = fly(&setup, &st, None, false, Precision::F64);
        check_stopping(
            &setup,
            &st,
            &a,
            &b,
            law,
            "seed-pulse wind+estimate bang-bang",
        );
    }
}

#[test]
fn circle_with_wind_rate_limited_and_estimate() {
    let s = windy_estimated(HeadingMode::RateLimited);
    let (mut both, mut same) = (0, 0);
    for law in LawKind::SEED {
        check_short(&s, law, 4.0, "seed-pulse wind+estimate rate-limited");
        let (b, m) = check_whole(&s, law, 4.0, "seed-pulse wind+estimate rate-limited");
        both += b;
        same += m;
    }
    // Over the three laws (gvf-sum barely settles in this wind: it may
    // have none converged in both), the settled times of the starts
    // converged in both precisions agree to the step for 80 % or more.
    eprintln!("rate-limited: {same} of {both} convergence times equal to the step");
    assert!(
        both > 0,
        "no start converged in both precisions (the test needs some)"
    );
    assert!(
        same * 5 >= both * 4,
        "only {same} of {both} convergence times equal to the step"
    );
}

#[test]
fn implicit_path_with_wind_rate_limited_and_estimate() {
    let mut s = common::preset("ellipse-convoy");
    s.duration_s = s.duration_s.min(200.0);
    s.vehicle.heading_mode = HeadingMode::RateLimited;
    s.wind = Wind {
        speed: 0.2,
        direction_rad: -1.1,
    };
    s.estimate = Some(EstimateConfig {
        position_noise: 0.2,
        velocity_noise: 0.02,
        delay_s: 0.3,
        seed: 3,
    });
    let scale = s.path_scale();
    for law in s.laws.clone() {
        if law == LawKind::GvfParametric {
            continue;
        }
        check_short(&s, law, scale * 0.8, "ellipse-convoy wind+estimate");
    }
}

#[test]
fn plain_loop_gives_the_automatic_choice_to_the_bit() {
    let s = windy_estimated(HeadingMode::RateLimited);
    for mode in [HeadingMode::BangBang, HeadingMode::RateLimited] {
        let mut s = s.clone();
        s.vehicle.heading_mode = mode;
        for law in LawKind::SEED {
            let auto = BatchSetup::new(&s, law).expect("setup");
            let mut plain = BatchSetup::new(&s, law).expect("setup");
            plain.force_plain_loop(true);
            assert!(!plain.uses_avx2_loop());
            let st = starts(4.0);
            let a = fly(&auto, &st, None, true, Precision::F32);
            let b = fly(&plain, &st, None, true, Precision::F32);
            for (i, (x, y)) in a.iter().zip(&b).enumerate() {
                let bits = |o: &FlightOutcome| {
                    (
                        o.position.x.to_bits(),
                        o.position.y.to_bits(),
                        o.heading.to_bits(),
                        o.steps,
                        o.convergence_time_s.map(f64::to_bits),
                        o.verdict == Verdict::Converged,
                    )
                };
                assert_eq!(
                    bits(x),
                    bits(y),
                    "{mode} {law} start {i}: auto {x:?} plain {y:?}"
                );
            }
        }
    }
    let auto = BatchSetup::new(&s, LawKind::GvfSum).expect("setup");
    if !auto.uses_avx2_loop() {
        assert!(
            std::env::var_os("CI").is_none(),
            "CI is set and this CPU has no AVX2: the fast path's AVX2 loop was not tested"
        );
        let _ = writeln!(
            std::io::stderr(),
            "\n*** plain_loop_gives_the_automatic_choice_to_the_bit: this CPU has no AVX2, so \
             the automatic choice was the plain loop too: the AVX2 loop was NOT tested ***\n"
        );
    }
}
