//! The Dubins vehicle (maths §5): the heading never changes by more than
//! `ω_max·dt` in a step, the airspeed is constant, and bang-bang turns at the
//! full rate whenever the field is non-zero and the command differs.

use crate::common;

use circumnav::field::wrap_angle;
use circumnav::sim::{HeadingMode, Wind, World};
use glam::DVec2;

#[test]
fn heading_steps_and_airspeed_for_both_modes_with_wind() {
    for mode in [HeadingMode::BangBang, HeadingMode::RateLimited] {
        for preset in ["seed-pulse", "seed-obstacles", "seed-text"] {
            let mut s = common::preset(preset);
            s.vehicle.heading_mode = mode;
            s.wind = Wind {
                speed: 0.1,
                direction_rad: 0.7,
            };
            let mut world = World::new(&s);
            let w = s.wind.vector();
            let max_step = s.vehicle.turn_rate_max_rad_s * s.dt_s;
            let mut prev: Vec<(DVec2, f64)> = world
                .flights()
                .iter()
                .map(|f| (f.vehicle.position, f.vehicle.heading))
                .collect();
            for _ in 0..s.steps() {
                world.step();
                for (f, (p0, h0)) in world.flights().iter().zip(&mut prev) {
                    let dh = wrap_angle(f.vehicle.heading - *h0);
                    assert!(
                        dh.abs() <= max_step * (1.0 + 1e-12),
                        "{preset} {mode:?}: Δθ = {dh}"
                    );
                    let air = (f.vehicle.position - *p0) / s.dt_s - w;
                    common::assert_close(air.length(), s.vehicle.speed, 1e-9, "airspeed");
                    // The air velocity points along the new heading.
                    assert!(
                        air.normalize_or_zero()
                            .dot(DVec2::from_angle(f.vehicle.heading))
                            > 1.0 - 1e-9
                    );
                    let sample = f.last.unwrap_or_else(|| panic!("no sample"));
                    if mode == HeadingMode::BangBang {
                        match sample.commanded_heading {
                            Some(c) if wrap_angle(c - *h0) != 0.0 => {
                                // θ̇ = (ω_max dt)/dt: equal to ω_max up to one rounding.
                                common::assert_close(
                                    sample.turn_rate.abs(),
                                    s.vehicle.turn_rate_max_rad_s,
                                    1e-15,
                                    "not full rate",
                                );
                                assert!(sample.saturated);
                                assert_eq!(sample.turn_rate.signum(), wrap_angle(c - *h0).signum());
                            }
                            _ => assert_eq!(sample.turn_rate, 0.0),
                        }
                    }
                    *p0 = f.vehicle.position;
                    *h0 = f.vehicle.heading;
                }
            }
        }
    }
}

#[test]
fn rate_limited_reaches_the_command_when_it_can() {
    let mut s = common::preset("seed-pulse");
    s.vehicle.heading_mode = HeadingMode::RateLimited;
    let mut world = World::new(&s);
    let max_rate = s.vehicle.turn_rate_max_rad_s;
    let (mut unsaturated, mut saturated) = (0, 0);
    for _ in 0..s.steps() {
        let before: Vec<f64> = world.flights().iter().map(|f| f.vehicle.heading).collect();
        world.step();
        for (f, h0) in world.flights().iter().zip(before) {
            let x = f.last.unwrap_or_else(|| panic!("no sample"));
            let c = x.commanded_heading.unwrap_or(h0);
            let delta = wrap_angle(c - h0);
            if !x.saturated {
                unsaturated += 1;
                assert!(
                    wrap_angle(f.vehicle.heading - c).abs() < 1e-12,
                    "did not reach the command"
                );
                assert!(x.turn_rate.abs() <= max_rate);
            } else {
                // Saturated: the command was out of reach, and the vehicle
                // turned towards it at the full rate.
                saturated += 1;
                assert!(delta.abs() >= max_rate * s.dt_s, "saturated within reach");
                common::assert_close(x.turn_rate.abs(), max_rate, 1e-12, "full rate");
                assert_eq!(x.turn_rate.signum(), delta.signum());
            }
        }
    }
    // Both branches must have been taken for the test to say anything; how
    // often each is depends on the flight.
    println!("{unsaturated} unsaturated and {saturated} saturated steps");
    assert!(
        unsaturated > 0 && saturated > 0,
        "{unsaturated} unsaturated, {saturated} saturated steps"
    );
}

#[test]
fn a_vehicle_on_the_target_holds_its_heading() {
    // At d = 0 every GVF part vanishes: the command is "hold".
    let mut s = common::preset("seed-pulse");
    s.vehicle.start = DVec2::ZERO;
    s.target.legs.truncate(1);
    s.target.legs[0].speed = 0.0;
    s.laws = vec![circumnav::field::LawKind::GvfSum];
    let mut world = World::new(&s);
    world.step();
    let x = world.flights()[0]
        .last
        .unwrap_or_else(|| panic!("no sample"));
    assert_eq!(x.commanded_heading, None);
    assert_eq!(x.turn_rate, 0.0);
    assert_eq!(
        world.flights()[0].vehicle.heading,
        s.vehicle.start_heading_rad
    );
}
