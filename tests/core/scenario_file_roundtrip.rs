//! Scenario files: every preset parses, defaults apply, and writing then
//! reading a scenario gives it back bit for bit (degrees at the edge).

use crate::common;

use circumnav::field::{Activation, LawKind, LyapunovMode, Orbit};
use circumnav::sim::{AfterLastLeg, HeadingMode, Scenario};

#[test]
fn presets_round_trip_exactly() {
    for (name, _) in circumnav::presets::SCENARIO_PRESETS {
        let s = common::preset(name);
        let text = s.to_toml_string();
        let back = Scenario::from_toml_str(&text, "roundtrip", "x")
            .unwrap_or_else(|e| panic!("{e}\n{text}"));
        assert_eq!(s, back, "{name}");
    }
}

#[test]
fn seed_pulse_has_the_spec_numbers() {
    let s = common::preset("seed-pulse");
    assert_eq!(s.vehicle.turn_rate_max_rad_s, 0.35);
    assert_eq!(s.guidance.standoff_radius, Some(1.5 / 0.35));
    assert_eq!(s.steps(), 3000);
    assert_eq!(s.target.legs.len(), 4);
    assert_eq!(s.target.stop_time(), Some(200.0));
    assert_eq!(s.laws, LawKind::SEED.to_vec());
    let o = common::preset("seed-obstacles").obstacles;
    assert_eq!(o.len(), 2);
    assert!(
        o.iter()
            .all(|o| o.activation == Activation::SeedCode && o.weight == 50.0)
    );
}

#[test]
fn only_the_required_fields_give_the_documented_defaults() {
    let text = r#"
        dt_s = 0.05
        duration_s = 10
        [guidance]
        standoff_radius = 3
        [vehicle]
        speed = 2
        turn_rate_max_deg_s = 30
        start = [1, 2]
        [target]
        [[target.legs]]
        speed = 0
        duration_s = 1
        [[obstacles]]
        center = [5, 5]
        radius = 1
    "#;
    let s =
        Scenario::from_toml_str(text, "minimal.toml", "minimal").unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(s.name, "minimal");
    assert_eq!(s.laws, LawKind::SEED.to_vec());
    assert_eq!(
        (
            s.guidance.g,
            s.guidance.h,
            s.guidance.l,
            s.guidance.plane_offset
        ),
        (1.0, 1.0, 1.0, 1.0)
    );
    assert_eq!(s.guidance.orbit, Orbit::Cw);
    assert_eq!(s.guidance.lyapunov_mode, LyapunovMode::Add);
    assert_eq!(s.vehicle.heading_mode, HeadingMode::BangBang);
    assert_eq!(s.vehicle.start_heading_rad, 0.0);
    assert_eq!(s.wind.speed, 0.0);
    assert_eq!(s.target.after_last_leg, AfterLastLeg::Stop);
    assert_eq!(s.epsilon(), 0.1 * 3.0);
    assert_eq!(s.obstacles[0].weight, 1.0);
    assert_eq!(s.obstacles[0].inner_radius, 0.01);
    assert_eq!(s.obstacles[0].activation, Activation::Paper);
}
