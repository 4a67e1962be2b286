//! Every number in a scenario is at most 1e9 in size and every one that
//! must be positive at least 1e-9 (README, scenario files): the bounds
//! themselves are accepted (in degrees too, where the file has degrees),
//! the next values out are rejected naming the field, and so are NaN and
//! the infinities.

use circumnav::sim::{Scenario, ScenarioError};

const BASE: &str = r#"dt_s = 0.1
duration_s = 1.0
[guidance]
standoff_radius = 4.0
[vehicle]
speed = 1.0
turn_rate_max_deg_s = 20.0
start = [-10.0, 0.0]
heading_deg = 0.0
[wind]
speed = 0.0
direction_deg = 0.0
[target]
start = [0.0, 0.0]
[[target.legs]]
heading_deg = 0.0
speed = 0.2
duration_s = 5.0
[[obstacles]]
center = [5.0, 10.0]
radius = 5.0
weight = 1.0
"#;

/// `BASE` with `line` (as written there) replaced.
fn with(line: &str, by: &str) -> String {
    assert!(BASE.contains(line), "{line}");
    BASE.replacen(line, by, 1)
}

fn read(text: &str) -> Result<Scenario, ScenarioError> {
    Scenario::from_toml_str(text, "bounds.toml", "bounds")
}

#[test]
fn the_bounds_are_accepted() {
    for (line, by) in [
        ("start = [-10.0, 0.0]", "start = [1e9, -1e9]"),
        ("speed = 1.0", "speed = 1e9"),
        ("speed = 1.0", "speed = 1e-9"),
        ("turn_rate_max_deg_s = 20.0", "turn_rate_max_deg_s = 1e9"),
        ("turn_rate_max_deg_s = 20.0", "turn_rate_max_deg_s = 1e-9"),
        ("heading_deg = 0.0\n[wind]", "heading_deg = -1e9\n[wind]"),
        ("direction_deg = 0.0", "direction_deg = 1e9"),
        ("radius = 5.0\nweight", "radius = 1e9\nweight"),
        ("weight = 1.0", "weight = 1e9"),
        ("standoff_radius = 4.0", "standoff_radius = 1e-9"),
    ] {
        let text = with(line, by);
        read(&text).unwrap_or_else(|e| panic!("`{by}` rejected: {e}"));
    }
}

#[test]
fn beyond_the_bounds_is_rejected_by_name() {
    for (line, by, field) in [
        (
            "start = [-10.0, 0.0]",
            "start = [1.000001e9, 0.0]",
            "vehicle.start[0]",
        ),
        (
            "start = [0.0, 0.0]",
            "start = [0.0, -1e10]",
            "target.start[1]",
        ),
        ("speed = 1.0", "speed = 1.000001e9", "vehicle.speed"),
        ("speed = 1.0", "speed = 9e-10", "vehicle.speed"),
        ("speed = 1.0", "speed = 5e-324", "vehicle.speed"),
        (
            "turn_rate_max_deg_s = 20.0",
            "turn_rate_max_deg_s = 1.000001e9",
            "vehicle.turn_rate_max_deg_s",
        ),
        (
            "turn_rate_max_deg_s = 20.0",
            "turn_rate_max_deg_s = 9e-10",
            "vehicle.turn_rate_max_deg_s",
        ),
        (
            "direction_deg = 0.0",
            "direction_deg = -1.1e9",
            "wind.direction_deg",
        ),
        (
            "heading_deg = 0.0\nspeed = 0.2",
            "heading_deg = inf\nspeed = 0.2",
            "target.legs[0].heading_deg",
        ),
        (
            "duration_s = 5.0",
            "duration_s = 1e308",
            "target.legs[0].duration_s",
        ),
        ("weight = 1.0", "weight = 2e9", "obstacles[0].weight"),
        (
            "center = [5.0, 10.0]",
            "center = [-1e308, 10.0]",
            "obstacles[0].center[0]",
        ),
        (
            "radius = 5.0\nweight",
            "radius = nan\nweight",
            "obstacles[0].radius",
        ),
        ("speed = 0.0", "speed = -inf", "wind.speed"),
    ] {
        let text = with(line, by);
        match read(&text) {
            Ok(_) => panic!("`{by}` accepted"),
            Err(e) => {
                let msg = e.to_string();
                assert!(
                    msg.contains(&format!("`{field}`")) && msg.contains("bounds.toml"),
                    "`{by}`: {msg}"
                );
            }
        }
    }
}
