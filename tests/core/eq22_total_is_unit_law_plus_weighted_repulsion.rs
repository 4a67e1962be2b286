//! Eq. 22 (maths §4) against hand values, with one and with two obstacles:
//! `total = û(law) + Σ W·P(ρ_o)·û((|d_o|² − r_o²) d_o)` to 1e-12, linear in
//! each W, and the heading a vehicle is commanded in a `World` step is the
//! angle of that total.
//!
//! The hand cases put the vehicle where each activation is exactly ½:
//! `paper` at `ρ_o = R/2` (`½(1 + tanh(π − π)) = ½`), `seed-code` at
//! `ρ_o = 2R/3` (`½(1 − tanh(4 − 4)) = ½`).

use crate::common;

use std::f64::consts::PI;

use circumnav::field::{
    Activation, BuiltinLaw, FieldConfig, GuidanceParams, LawKind, Obstacle, Orbit, Part,
    TargetState,
};
use circumnav::sim::World;
use common::{ConstantLaw, Rng};
use glam::DVec2;

/// The vehicle in every hand case.
const P: DVec2 = DVec2::new(3.0, 4.0);

/// Paper activation, R = 4, centre (1, 4): `p − o = (2, 0)`, `ρ_o = 2 = R/2`,
/// `P = ½`; `(|d_o|² − r_o²) d_o = (4 − 0.0001)(2, 0)`, `û = (1, 0)`.
fn first(weight: f64) -> Obstacle {
    Obstacle {
        center: DVec2::new(1.0, 4.0),
        radius: 4.0,
        weight,
        inner_radius: 0.01,
        activation: Activation::Paper,
    }
}

/// Seed-code activation, R = 3, centre (3, 6): `p − o = (0, −2)`,
/// `ρ_o = 2 = 2R/3`, `P = ½`, `û = (0, −1)`.
fn second(weight: f64) -> Obstacle {
    Obstacle {
        center: DVec2::new(3.0, 6.0),
        radius: 3.0,
        weight,
        inner_radius: 0.01,
        activation: Activation::SeedCode,
    }
}

fn config(obstacles: Vec<Obstacle>) -> FieldConfig {
    FieldConfig {
        guidance: GuidanceParams {
            standoff_radius: Some(1.0),
            orbit: Orbit::Ccw,
            ..Default::default()
        },
        vehicle_speed: 5.0,
        obstacles,
        ..Default::default()
    }
}

const STILL: TargetState = TargetState {
    position: DVec2::ZERO,
    velocity: DVec2::ZERO,
};

#[track_caller]
fn assert_vec(got: DVec2, want: DVec2, what: &str) {
    assert!(
        (got - want).length() <= 1e-12 * want.length().max(1.0),
        "{what}: got {got}, by hand {want}"
    );
}

#[test]
fn hand_values_with_a_constant_law() {
    // A law returning (3, 4): û(law) = (0.6, 0.8).
    let law = ConstantLaw(DVec2::new(3.0, 4.0));
    // One obstacle, W = 3: (0.6, 0.8) + 3·½·(1, 0) = (2.1, 0.8).
    let one = config(vec![first(3.0)]);
    let (total, _) = one.total(&law, &STILL, P);
    assert_vec(total, DVec2::new(2.1, 0.8), "one obstacle");
    assert_vec(one.repulsion(P), DVec2::new(1.5, 0.0), "its repulsion");
    // Two obstacles, W = 3 and 4: + 4·½·(0, −1) = (2.1, −1.2).
    let two = config(vec![first(3.0), second(4.0)]);
    let (total, _) = two.total(&law, &STILL, P);
    assert_vec(total, DVec2::new(2.1, -1.2), "two obstacles");
    assert_vec(two.repulsion(P), DVec2::new(1.5, -2.0), "their repulsion");
    // No obstacle: û(law) alone, whatever the law's length.
    let (total, _) = config(vec![]).total(&law, &STILL, P);
    assert_vec(total, DVec2::new(0.6, 0.8), "no obstacle");
}

#[test]
fn hand_values_with_the_lyapunov_law() {
    // Lyapunov, ccw, r = 1, v = 5, still target at the origin, vehicle at
    // d = (3, 4): V_L = (−56/13, −33/13) (worked out in
    // lyapunov_published_form_hand_values.rs), |V_L| = 5, so
    // û(law) = (−56/65, −33/65).
    let unit_law = DVec2::new(-56.0 / 65.0, -33.0 / 65.0);
    let law = BuiltinLaw(LawKind::Lyapunov);
    let one = config(vec![first(3.0)]);
    let (total, sample) = one.total(&law, &STILL, P);
    assert_vec(
        sample.vector,
        DVec2::new(-56.0 / 13.0, -33.0 / 13.0),
        "the law's own vector",
    );
    assert_vec(total, unit_law + DVec2::new(1.5, 0.0), "one obstacle");
    let two = config(vec![first(3.0), second(4.0)]);
    let (total, _) = two.total(&law, &STILL, P);
    assert_vec(total, unit_law + DVec2::new(1.5, -2.0), "two obstacles");
    // The part `total` of the batch/picture code is the same sum.
    let part = two
        .part(LawKind::Lyapunov.law(), Part::Total, &STILL, P)
        .unwrap_or_default();
    assert_vec(part, unit_law + DVec2::new(1.5, -2.0), "part total");
}

/// `P(ρ_o)` as maths §4 prints it (tanh forms).
fn activation_by_spec(a: Activation, rho: f64, radius: f64) -> f64 {
    match a {
        Activation::Paper => 0.5 * (1.0 + (PI - 2.0 * PI * rho / radius).tanh()),
        Activation::SeedCode => 0.5 * (1.0 - (6.0 * rho / radius - 4.0).tanh()),
    }
}

/// Eq. 22 written out in the test: û(law) + Σ W·P·û((|d_o|² − r_o²) d_o).
fn eq22_by_spec(law: DVec2, obstacles: &[Obstacle], p: DVec2) -> DVec2 {
    let unit = |v: DVec2| {
        let l = v.length();
        if l > 0.0 { v / l } else { DVec2::ZERO }
    };
    let mut sum = unit(law);
    for o in obstacles {
        let d = p - o.center;
        let rho = d.length();
        let push = unit((d.length_squared() - o.inner_radius * o.inner_radius) * d);
        sum += o.weight * activation_by_spec(o.activation, rho, o.radius) * push;
    }
    sum
}

#[test]
fn the_total_is_the_sum_everywhere_and_linear_in_each_weight() {
    let mut rng = Rng::new(22);
    let target = TargetState {
        position: DVec2::new(-1.0, 2.0),
        velocity: DVec2::new(0.2, -0.1),
    };
    for i in 0..2000 {
        let w1 = rng.uniform(0.0, 60.0);
        let w2 = rng.uniform(0.0, 60.0);
        let obstacles = vec![
            Obstacle {
                center: DVec2::new(rng.uniform(-10.0, 10.0), rng.uniform(-10.0, 10.0)),
                radius: rng.uniform(0.5, 8.0),
                weight: w1,
                inner_radius: 0.01,
                activation: Activation::Paper,
            },
            Obstacle {
                center: DVec2::new(rng.uniform(-10.0, 10.0), rng.uniform(-10.0, 10.0)),
                radius: rng.uniform(0.5, 8.0),
                weight: w2,
                inner_radius: 0.2,
                activation: Activation::SeedCode,
            },
        ];
        let p = DVec2::new(rng.uniform(-15.0, 15.0), rng.uniform(-15.0, 15.0));
        let kind = LawKind::SEED[i % 3];
        let cfg = config(obstacles.clone());
        let (total, sample) = cfg.total(&BuiltinLaw(kind), &target, p);
        let want = eq22_by_spec(sample.vector, &obstacles, p);
        let scale = 1.0 + w1 + w2;
        assert!(
            (total - want).length() <= 1e-12 * scale,
            "{kind} at {p}: {total} vs {want}"
        );
        // Linear in W: scaling one weight by k scales its term by k. With
        // both weights 0 the total is û(law) alone.
        let total_with = |w1: f64, w2: f64| {
            let mut o = obstacles.clone();
            o[0].weight = w1;
            o[1].weight = w2;
            config(o).total(&BuiltinLaw(kind), &target, p).0
        };
        let unit_law = total_with(0.0, 0.0);
        assert!(
            (unit_law - sample.vector / sample.vector.length()).length() <= 1e-15,
            "W = 0: not û(law) at {p}"
        );
        let term = |w1: f64, w2: f64| total_with(w1, w2) - unit_law;
        let (only1, only2) = (term(w1, 0.0), term(0.0, w2));
        let k = rng.uniform(0.0, 4.0);
        assert!(
            (term(k * w1, 0.0) - k * only1).length() <= 1e-12 * (1.0 + k) * scale,
            "not linear in W1 at {p}"
        );
        assert!(
            (term(w1, w2) - (only1 + only2)).length() <= 1e-12 * scale,
            "the obstacles' terms do not add at {p}"
        );
        assert_eq!(term(0.0, 0.0), DVec2::ZERO, "W = 0 adds nothing");
    }
}

/// A scenario with both hand obstacles around the vehicle at `P`.
fn scenario(orbit: &str) -> circumnav::sim::Scenario {
    common::scenario(
        &format!(
            r#"
dt_s = 0.1
duration_s = 1.0
laws = ["lyapunov"]
[guidance]
standoff_radius = 1.0
orbit = "{orbit}"
[vehicle]
speed = 5.0
turn_rate_max_deg_s = 20.0
start = [3.0, 4.0]
heading_deg = 90.0
[target]
start = [0.0, 0.0]
[[target.legs]]
speed = 0.0
duration_s = 1.0
[[obstacles]]
center = [1.0, 4.0]
radius = 4.0
weight = 3.0
inner_radius = 0.01
activation = "paper"
[[obstacles]]
center = [3.0, 6.0]
radius = 3.0
weight = 4.0
inner_radius = 0.01
activation = "seed-code"
"#
        ),
        "eq22",
    )
}

#[test]
fn a_world_step_commands_the_angle_of_the_total() {
    // The constant law: total (2.1, −1.2), commanded heading atan2(−1.2, 2.1).
    let s = scenario("ccw");
    let mut world = World::with_laws(&s, vec![Box::new(ConstantLaw(DVec2::new(3.0, 4.0)))]);
    world.step();
    let sample = world.flights()[0]
        .last
        .unwrap_or_else(|| panic!("no sample"));
    let want = (-1.2f64).atan2(2.1);
    let got = sample
        .commanded_heading
        .unwrap_or_else(|| panic!("no command"));
    common::assert_close(got, want, 1e-12, "constant law's command");
    // Bang-bang from heading 90°: the command (−29.7°) is clockwise of it.
    assert!(sample.turn_rate < 0.0, "turned the wrong way: {sample:?}");

    // Lyapunov, ccw: total (−56/65 + 1.5, −33/65 − 2).
    let mut world = World::new(&s);
    world.step();
    let sample = world.flights()[0]
        .last
        .unwrap_or_else(|| panic!("no sample"));
    let want = (-33.0f64 / 65.0 - 2.0).atan2(-56.0 / 65.0 + 1.5);
    let got = sample
        .commanded_heading
        .unwrap_or_else(|| panic!("no command"));
    common::assert_close(got, want, 1e-12, "Lyapunov's command");

    // Clockwise: V_L = (−16/13, −63/13) at d = (3, 4), û = (−16/65, −63/65).
    let mut world = World::new(&scenario("cw"));
    world.step();
    let sample = world.flights()[0]
        .last
        .unwrap_or_else(|| panic!("no sample"));
    let want = (-63.0f64 / 65.0 - 2.0).atan2(-16.0 / 65.0 + 1.5);
    let got = sample
        .commanded_heading
        .unwrap_or_else(|| panic!("no command"));
    common::assert_close(got, want, 1e-12, "Lyapunov cw's command");
}
