//! Maths §12: a formation of one vehicle is today's flight: the same
//! samples and metrics, bit for bit, as the scenario without `[formation]`
//! (radio or not), no formation metrics, and an explicit start is where it
//! starts.

use crate::common;

use circumnav::sim::World;
use common::formation::{parse, still_target};

#[test]
fn one_vehicle_flies_as_without_a_formation() {
    let laws = "\"gvf-sum\", \"gvf-normalized\", \"lyapunov\"";
    let plain = parse(&still_target(laws, 60.0, ""));
    let one = parse(&still_target(
        laws,
        60.0,
        "[formation]\nvehicles = 1\nmethod = \"speed\"\n[formation.radio]\nloss = 0.5\ndelay_s = 0.3\n",
    ));
    let fly = |s: &circumnav::sim::Scenario| {
        let mut w = World::new(s);
        w.record_series();
        w.run_to_end();
        w
    };
    let (a, b) = (fly(&plain), fly(&one));
    assert_eq!(b.vehicles_per_law(), 1);
    assert_eq!(a.metrics(), b.metrics());
    for (x, y) in a.flights().iter().zip(b.flights()) {
        assert_eq!(x.series(), y.series(), "{:?}", x.id);
        assert_eq!(y.formation_command(), None);
    }
    assert!((0..3).all(|l| b.formation_metrics(l).is_none()));

    let moved = parse(&still_target(
        laws,
        1.0,
        "[formation]\nvehicles = 1\nstarts = [[3.0, -7.0, 45.0]]\n",
    ));
    let w = World::new(&moved);
    for f in w.flights() {
        assert_eq!(f.vehicle.position, glam::DVec2::new(3.0, -7.0));
        assert_eq!(f.vehicle.heading, 45f64.to_radians());
    }
}
