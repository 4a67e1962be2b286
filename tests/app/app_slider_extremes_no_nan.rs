//! Every scenario slider at either end of its range (alone and all at once),
//! and obstacles dropped onto the target and onto the vehicles, give a valid
//! scenario and a flight with no NaN and no panic.

use crate::app_support;

use circumnav::sim::params::sliders;
use circumnav::ui::{Command, Param};
use glam::DVec2;

fn fly_some(h: &mut egui_kittest::Harness<'static, circumnav::ui::App>) {
    for _ in 0..150 {
        h.state_mut().apply(Command::Step);
    }
    h.run_steps(2);
    assert!(app_support::all_finite(h.state()), "NaN in the flight");
    let q = h.state().quiver();
    assert!(
        q.vx.iter().chain(&q.vy).all(|v| v.is_finite()),
        "NaN in the quiver"
    );
}

#[test]
fn each_slider_at_each_end() {
    let mut h = app_support::app("extremes", "seed-obstacles");
    app_support::pause(&mut h);
    let all = sliders();
    assert!(all.len() >= 10, "{all:?}");
    for p in all {
        let Some(r) = p.info().meta.slider else {
            panic!("{p} has no slider")
        };
        // A shape's own parameter: on that shape (the first it belongs to).
        let name = p.to_string();
        let shape = name.strip_prefix("path.").and_then(|key| {
            circumnav::sim::path::PathSpec::shapes_with(key)
                .first()
                .copied()
        });
        for end in [r.lo, r.hi] {
            h.state_mut().apply(Command::Reset);
            if name.starts_with("formation.") {
                h.state_mut().apply(Command::SetFormation(true));
            }
            if let Some(kind) = shape {
                h.state_mut().apply(Command::SetShape(kind));
                assert_eq!(h.state().scenario().path.kind(), kind, "{p}");
            }
            h.state_mut().apply(Command::SetParam(p.clone(), end));
            let s = h.state().scenario().clone();
            assert!(s.validate("test").is_ok(), "{p} = {end}");
            let got = p.get(&s).unwrap_or(f64::NAN);
            assert!(
                (got - end).abs() <= 1e-9 * end.abs().max(1.0),
                "{p} = {end} took {got}"
            );
            fly_some(&mut h);
            // Back to the preset for the next one.
            h.state_mut()
                .apply(Command::LoadPreset("seed-obstacles".to_owned()));
            h.state_mut().apply(Command::Pause);
        }
    }
}

#[test]
fn all_sliders_at_once_at_each_end() {
    let mut h = app_support::app("extremes_all", "seed-pulse");
    app_support::pause(&mut h);
    for lo in [true, false] {
        for p in sliders() {
            let Some(r) = p.info().meta.slider else {
                continue;
            };
            h.state_mut()
                .apply(Command::SetParam(p, if lo { r.lo } else { r.hi }));
        }
        fly_some(&mut h);
    }
}

#[test]
fn obstacle_onto_target_and_vehicles() {
    let mut h = app_support::app("onto_target", "seed-obstacles");
    app_support::pause(&mut h);
    // Drag obstacle 0 with the pointer so its centre sits on the target.
    let o = h.state().scenario().obstacles[0].center;
    let target = h.state().world().target().position;
    let a = app_support::screen(&h, o);
    let b = app_support::screen(&h, target);
    app_support::drag(&mut h, a, b);
    let moved = h.state().scenario().obstacles[0].center;
    assert!((moved - target).length() < 0.5, "on the target: {moved}");
    // Exactly on the target, and the other one exactly on a vehicle.
    h.state_mut().apply(Command::MoveObstacle {
        index: 0,
        to: target,
    });
    let v = h.state().world().flights()[0].vehicle.position;
    h.state_mut()
        .apply(Command::MoveObstacle { index: 1, to: v });
    fly_some(&mut h);
    // Smallest and largest obstacles, zero and full weight.
    for (radius, weight) in [(0.0, 0.0), (1e9, 1e9), (f64::NAN, f64::NAN)] {
        h.state_mut()
            .apply(Command::ResizeObstacle { index: 0, radius });
        let w = Param::parse("obstacles[0].weight").unwrap_or_else(|e| panic!("{e}"));
        h.state_mut().apply(Command::SetParam(w, weight));
        assert!(h.state().scenario().validate("test").is_ok());
        fly_some(&mut h);
    }
    // A new obstacle exactly on the start point of the vehicles.
    h.state_mut().apply(Command::Reset);
    h.state_mut().apply(Command::AddObstacle {
        at: DVec2::new(-10.0, 0.0),
    });
    fly_some(&mut h);
}
