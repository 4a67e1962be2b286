//! Issue 13's sweep parameters come from the declarations: `formation.vehicles`
//! (a whole number), `formation.gain`, `formation.radio.loss` and
//! `formation.radio.delay_s` read and set a formation scenario, and what
//! they set is what the world flies.

use crate::common;

use circumnav::sim::World;
use circumnav::sim::params::Param;

#[test]
fn formation_parameters_read_set_and_fly() {
    let mut s = common::preset("formation-3");
    let get = |s: &circumnav::sim::Scenario, p: &str| {
        Param::parse(p)
            .and_then(|p| p.get(s))
            .unwrap_or_else(|e| panic!("{e}"))
    };
    assert_eq!(get(&s, "formation.vehicles"), 3.0);
    assert_eq!(get(&s, "formation.gain"), 0.5357142857142857);
    assert_eq!(get(&s, "formation.radio.loss"), 0.0);
    assert_eq!(get(&s, "formation.radio.delay_s"), 0.0);
    for (p, v) in [
        ("formation.vehicles", 5.0),
        ("formation.gain", 0.2),
        ("formation.radio.loss", 0.25),
        ("formation.radio.delay_s", 0.4),
    ] {
        let param = Param::parse(p).unwrap_or_else(|e| panic!("{e}"));
        param.set(&mut s, v).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(param.get(&s), Ok(v), "{p}");
    }
    s.validate("test").unwrap_or_else(|e| panic!("{e}"));
    let f = s.formation.clone().unwrap_or_default();
    assert_eq!(
        (f.vehicles, f.gain, f.radio.loss, f.radio.delay_s),
        (5, Some(0.2), 0.25, 0.4)
    );
    let w = World::new(&s);
    assert_eq!(w.vehicles_per_law(), 5);
    assert_eq!(w.flights().len(), 5 * 3);
    let plan = w.formation_plan().unwrap_or_else(|| panic!("no plan"));
    assert_eq!(
        (plan.gain, plan.radio.loss, plan.radio.delay_s),
        (0.2, 0.25, 0.4)
    );

    // The vehicle count is a whole number, and out of range is refused by
    // validation naming it.
    let vehicles = Param::parse("formation.vehicles").unwrap_or_else(|e| panic!("{e}"));
    assert!(vehicles.set(&mut s, 2.5).is_err());
    vehicles.set(&mut s, 65.0).unwrap_or_else(|e| panic!("{e}"));
    let err = s
        .validate("test")
        .err()
        .map(|e| e.to_string())
        .unwrap_or_default();
    assert!(err.contains("formation.vehicles"), "{err}");

    // A scenario without [formation] says the table is absent.
    let plain = common::preset("seed-pulse");
    let missing = Param::parse("formation.radio.loss").and_then(|p| p.get(&plain));
    assert!(missing.is_err());
}
