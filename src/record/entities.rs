//! The entity paths and timelines of a recording (one place, so the
//! blueprint, the logger and the docs agree). A flight's paths are named by
//! [`flight`], from its law's name and its [`FlightId`].

use crate::sim::FlightId;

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
/// Per step: the path and its ±ε band (static geometry around the
/// origin, moved to the target by a per-step translation).
pub const PATH: &str = "world/path";
/// Every `--field-every` seconds: the quiver, centred on the target.
pub const FIELD: &str = "world/field";
/// Text events: convergence, obstacles, warnings, metrics, interruption.
pub const EVENTS: &str = "events";

/// The part of a flight's entity paths that names it: the law's name
/// (escaped as an entity path part) for a law's first vehicle, as the laws
/// fly today, and `<law>/<vehicle>` for vehicle 1 and on (formations).
pub fn flight(name: &str, id: FlightId) -> String {
    let law = rerun::EntityPathPart::new(name).escaped_string();
    if id.vehicle == 0 {
        law
    } else {
        format!("{law}/{}", id.vehicle)
    }
}

/// Per step: a vehicle's position `p_k` (drawn with a trail); `flight` is
/// [`flight`]'s.
pub fn vehicle(flight: &str) -> String {
    format!("world/vehicles/{flight}")
}

/// Per step: a vehicle's heading, as an arrow from its position.
pub fn heading(flight: &str) -> String {
    format!("world/vehicles/{flight}/heading")
}

/// Per step: the signed radial error `e_k = |p_k − c_k| − r`.
pub fn radial_error(flight: &str) -> String {
    format!("plots/radial_error/{flight}")
}

/// Per step: gvf-blend's weight `w` of gvf-sum (maths §13.1).
pub fn blend_weight(flight: &str) -> String {
    format!("plots/blend_weight/{flight}")
}

/// Per step: the turn rate `θ̇_k`.
pub fn turn_rate(flight: &str) -> String {
    format!("plots/turn_rate/{flight}")
}

/// Per step: `wrap(θ_c − θ_k)`, the commanded minus the actual heading
/// (0 where the field is zero and the vehicle holds its heading).
pub fn heading_error(flight: &str) -> String {
    format!("plots/heading_error/{flight}")
}

/// Per step, in a formation: law `law`'s radio links (its
/// [`flight`] name for vehicle 0), half a strip per directed link coloured
/// by its news age, as the app draws them.
pub fn links(law: &str) -> String {
    format!("world/links/{law}")
}

/// Per step, in a formation: law `law`'s true phase error `e_ij` (degrees)
/// on the edge from vehicle `i` to vehicle `j`.
pub fn phase_error(law: &str, i: usize, j: usize) -> String {
    format!("plots/phase_error/{law}/e_{i}_{j}")
}

/// Every second of simulated time and at the end: metric `key` of a flight
/// over the samples so far (one series per declared metric).
pub fn metric(flight: &str, key: &str) -> String {
    format!("metrics/{key}/{flight}")
}

/// How often the metric series are logged, in simulated seconds.
pub const METRICS_EVERY_S: f64 = 1.0;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_flight_is_named_by_its_law_and_vehicle() {
        let id = |vehicle| FlightId { law: 1, vehicle };
        assert_eq!(flight("gvf-sum", id(0)), "gvf-sum");
        assert_eq!(flight("gvf-sum", id(2)), "gvf-sum/2");
        assert_eq!(
            vehicle(&flight("gvf-sum", id(2))),
            "world/vehicles/gvf-sum/2"
        );
        // A law's own name cannot add a level to the path.
        let odd = flight("my/law", id(0));
        let parts = rerun::EntityPath::parse_forgiving(&vehicle(&odd));
        assert_eq!(parts.len(), 3, "{odd}");
    }
}
