//! Scenarios for the formation tests (maths §12).

use circumnav::sim::Scenario;

/// A still target at the origin, seed-pulse's vehicle and radius, the
/// given laws and duration, and `formation` appended as TOML (a
/// `[formation]` table, or nothing).
pub fn still_target(laws: &str, duration_s: f64, formation: &str) -> String {
    format!(
        r#"dt_s = 0.1
duration_s = {duration_s:?}
laws = [{laws}]
[guidance]
standoff_radius = 4.285714285714286
[vehicle]
speed = 1.0
turn_rate_max_deg_s = 20.05352282957881
start = [-10.0, 0.0]
heading_deg = 0.0
[target]
start = [0.0, 0.0]
[[target.legs]]
heading_deg = 0.0
speed = 0.0
duration_s = 1.0
{formation}
"#
    )
}

/// `[x, y, heading_deg]` of a point on the circle of radius `r` about the
/// origin at angle `deg` (counter-clockwise from +x), heading along the
/// clockwise orbit.
pub fn on_circle(r: f64, deg: f64) -> String {
    let a = deg.to_radians();
    format!("[{:?}, {:?}, {:?}]", r * a.cos(), r * a.sin(), deg - 90.0)
}

/// Parses `text`, panicking with the message.
#[track_caller]
pub fn parse(text: &str) -> Scenario {
    Scenario::from_toml_str(text, "formation-test", "formation-test")
        .unwrap_or_else(|e| panic!("{e}\n{text}"))
}

/// seed-pulse's radius.
pub const R: f64 = 4.285714285714286;
