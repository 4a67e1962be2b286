//! The deadband baseline (`heading_mode = "bang-bang-deadband"`): the turn
//! rate is zero while the heading error is below the deadband and full
//! bang-bang beyond it; it chatters less than bang-bang on seed-pulse; a
//! batch asked for the fast path flies it as the world does (the fast path
//! has no deadband and falls back to f64).

use crate::common;

use circumnav::field::LawKind;
use circumnav::sim::batch::{BatchSetup, FlyOptions, Precision, Start};
use circumnav::sim::vehicle::turn;
use circumnav::sim::{HeadingMode, World};
use glam::DVec2;

#[test]
fn turn_holds_inside_the_deadband_by_hand() {
    let db = 2f64.to_radians();
    let step = 0.035;
    let h = 0.3;
    // 1° left of the heading: inside, held.
    let t = turn(
        h,
        Some(h + 1f64.to_radians()),
        HeadingMode::BangBangDeadband,
        step,
        db,
    );
    assert_eq!((t.increment, t.saturated), (0.0, false));
    // 1° right: held too.
    let t = turn(
        h,
        Some(h - 1f64.to_radians()),
        HeadingMode::BangBangDeadband,
        step,
        db,
    );
    assert_eq!(t.increment, 0.0);
    // 3° left and right: the full rate.
    let t = turn(
        h,
        Some(h + 3f64.to_radians()),
        HeadingMode::BangBangDeadband,
        step,
        db,
    );
    assert_eq!((t.increment, t.saturated), (step, true));
    let t = turn(
        h,
        Some(h - 3f64.to_radians()),
        HeadingMode::BangBangDeadband,
        step,
        db,
    );
    assert_eq!(t.increment, -step);
    // Plain bang-bang ignores the deadband.
    let t = turn(
        h,
        Some(h + 1f64.to_radians()),
        HeadingMode::BangBang,
        step,
        db,
    );
    assert_eq!(t.increment, step);
    // Across ±π the error is wrapped: 1° apart, held.
    let t = turn(
        3.13,
        Some(3.13 + 1f64.to_radians() - std::f64::consts::TAU),
        HeadingMode::BangBangDeadband,
        step,
        db,
    );
    assert_eq!(t.increment, 0.0);
}

#[test]
fn world_holds_inside_the_deadband_and_chatters_less() {
    let base = common::preset("seed-pulse");
    let mut s = base.clone();
    s.vehicle.heading_mode = HeadingMode::BangBangDeadband;
    s.vehicle.heading_deadband_rad = 3f64.to_radians();
    let mut w = World::new(&s);
    w.record_series();
    w.run_to_end();
    for f in w.flights() {
        let mut h_before = s.vehicle.start_heading_rad;
        for x in f.series() {
            if let Some(c) = x.commanded_heading {
                let err = circumnav::field::wrap_angle(c - h_before).abs();
                if err < s.vehicle.heading_deadband_rad {
                    assert_eq!(x.turn_rate, 0.0, "{} at t = {}", f.name(), x.t);
                } else {
                    assert!(x.turn_rate != 0.0, "{} at t = {}", f.name(), x.t);
                }
            }
            h_before = x.heading;
        }
    }
    let mut plain = World::new(&base);
    plain.run_to_end();
    let flips = |m: &circumnav::sim::LawMetrics| m.steady_turn_rate_sign_flips_per_s;
    for (d, b) in w.metrics().iter().zip(plain.metrics()) {
        if d.law == "lyapunov" {
            continue;
        }
        let (fd, fb) = (flips(d).unwrap_or(f64::NAN), flips(&b).unwrap_or(f64::NAN));
        assert!(fd < fb, "{}: deadband {fd} flips/s, bang-bang {fb}", d.law);
    }
}

#[test]
fn batch_fast_path_falls_back_and_equals_the_world() {
    let mut s = common::preset("seed-pulse");
    s.vehicle.heading_mode = HeadingMode::BangBangDeadband;
    s.vehicle.heading_deadband_rad = 3f64.to_radians();
    let starts: Vec<Start> = [(-10.0, 0.0, 0.0), (4.0, 3.0, 2.0), (0.5, -6.0, -1.2)]
        .iter()
        .map(|&(x, y, h)| Start {
            position: DVec2::new(x, y),
            heading_rad: h,
        })
        .collect();
    for law in [LawKind::GvfSum, LawKind::GvfNormalized, LawKind::Lyapunov] {
        let setup = BatchSetup::new(&s, law).expect("a batch");
        assert!(
            !setup.has_f32_path(),
            "{law}: the fast path has no deadband"
        );
        let fly = |precision| {
            let opts = FlyOptions {
                steps: Some(600),
                stop_when_final: false,
                precision,
            };
            setup
                .fly(&starts, &opts, None, None)
                .expect("not interrupted")
        };
        let (fast, exact) = (fly(Precision::F32), fly(Precision::F64));
        for (i, (a, b)) in fast.iter().zip(&exact).enumerate() {
            assert_eq!(a.position, b.position, "{law} start {i}");
            let mut one = s.clone();
            one.laws = vec![law];
            one.vehicle.start = starts[i].position;
            one.vehicle.start_heading_rad = starts[i].heading_rad;
            let mut w = World::new(&one);
            for _ in 0..600 {
                w.step();
            }
            assert_eq!(
                a.position.x.to_bits(),
                w.flights()[0].vehicle.position.x.to_bits(),
                "{law} start {i}: batch and world"
            );
        }
    }
}
