//! Maths §12: with `loss = 1` no news ever arrives, so no correction is
//! ever applied, and every vehicle of every law flies the plain law from
//! its start, bit for bit (radius method on a circle, speed method on an
//! ellipse).

use crate::common;

use circumnav::sim::{Scenario, World};
use common::formation::{parse, still_target};

fn check(s: &Scenario) {
    let mut w = World::new(s);
    w.record_series();
    let starts = s.formation.as_ref().map(|f| {
        let target0 = s.target.start;
        f.starts_in(s, target0)
    });
    let starts = starts.unwrap_or_default();
    assert_eq!(starts.len(), 3);
    while !w.is_finished() {
        w.step();
        for f in w.flights() {
            let c = f
                .formation_command()
                .unwrap_or_else(|| panic!("no command"));
            assert_eq!(c.correction, 0.0, "{:?} at step {}", f.id, w.step_index());
        }
    }
    for (i, start) in starts.iter().enumerate() {
        let mut plain = s.clone();
        plain.formation = None;
        plain.vehicle.start = start.position;
        plain.vehicle.start_heading_rad = start.heading_rad;
        let mut p = World::new(&plain);
        p.record_series();
        p.run_to_end();
        for (law, alone) in p.flights().iter().enumerate() {
            let f = &w.law_flights(law)[i];
            assert_eq!(f.series(), alone.series(), "law {law} vehicle {i}");
            assert_eq!(f.metrics(), alone.metrics(), "law {law} vehicle {i}");
        }
    }
}

#[test]
fn radius_method_on_a_circle() {
    check(&parse(&still_target(
        "\"gvf-sum\", \"gvf-normalized\", \"lyapunov\"",
        60.0,
        "[formation]\nvehicles = 3\nmethod = \"radius\"\n[formation.radio]\nloss = 1.0\n",
    )));
}

#[test]
fn speed_method_on_an_ellipse() {
    let text = still_target(
        "\"gvf-sum\", \"gvf-parametric\"",
        60.0,
        "[path]\nshape = \"ellipse\"\na = 7.0\nb = 5.0\n[formation]\nvehicles = 3\nmethod = \"speed\"\n[formation.radio]\nloss = 1.0\ndelay_s = 0.3\n",
    )
    .replace("standoff_radius = 4.285714285714286\n", "");
    check(&parse(&text));
}
