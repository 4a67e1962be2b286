//! The entity paths and timelines of a recording (one place, so the
//! blueprint, the logger and the docs agree).

/// Timeline: simulated time `t_k = k·dt`, in seconds.
pub const SIM_TIME: &str = "sim_time";
/// Timeline: the step index `k`.
pub const STEP: &str = "step";

/// Static: the scenario as flown, in its canonical TOML form.
pub const SCENARIO: &str = "scenario";
/// Static: the world frame (x east, y north, z up) and the display flip.
pub const WORLD: &str = "world";
/// Static: each obstacle's keep-out circle `R`.
pub const OBSTACLES: &str = "world/obstacles";
/// Static: the obstacles' centres.
pub const OBSTACLE_CENTERS: &str = "world/obstacles/centers";
/// Per step: the target's position `c_k`.
pub const TARGET: &str = "world/target";
/// Per step: the standoff circle of radius `r` (static geometry around the
/// origin, moved to the target by a per-step translation).
pub const STANDOFF: &str = "world/standoff";
/// Every `--field-every` seconds: the quiver, centred on the target.
pub const FIELD: &str = "world/field";
/// Text events: convergence, obstacles, warnings, metrics, interruption.
pub const EVENTS: &str = "events";

/// Per step: a vehicle's position `p_k` (drawn with a trail).
pub fn vehicle(law: &str) -> String {
    format!("world/vehicles/{law}")
}

/// Per step: a vehicle's heading, as an arrow from its position.
pub fn heading(law: &str) -> String {
    format!("world/vehicles/{law}/heading")
}

/// Per step: the signed radial error `e_k = |p_k − c_k| − r`.
pub fn radial_error(law: &str) -> String {
    format!("plots/radial_error/{law}")
}

/// Per step: the turn rate `θ̇_k`.
pub fn turn_rate(law: &str) -> String {
    format!("plots/turn_rate/{law}")
}

/// Per step: `wrap(θ_c − θ_k)`, the commanded minus the actual heading
/// (0 where the field is zero and the vehicle holds its heading).
pub fn heading_error(law: &str) -> String {
    format!("plots/heading_error/{law}")
}

/// Every second of simulated time and at the end: metric `key` of a law
/// over the samples so far (one series per declared metric).
pub fn metric(law: &str, key: &str) -> String {
    format!("metrics/{key}/{law}")
}

/// How often the metric series are logged, in simulated seconds.
pub const METRICS_EVERY_S: f64 = 1.0;
