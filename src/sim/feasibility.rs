//! The three feasibility warnings of maths §5.4: a scenario that cannot be flown
//! is said to be so, not quietly flown.

use serde::Serialize;

use super::scenario::Scenario;

/// Which bound a scenario breaks.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum WarningKind {
    /// `r < R_min`: the orbit cannot be flown even around a still target.
    OrbitBelowMinTurnRadius,
    /// `|ċ − w| ≥ v` on some leg: the vehicle cannot keep up.
    TargetTooFast,
    /// `r < (v + |c|)² / (v ω_max)`: holding the orbit around the moving
    /// target needs more than `ω_max` somewhere on it.
    MovingOrbitNeedsMoreTurnRate,
}

/// One warning, with a message that gives the numbers.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Warning {
    /// The bound broken.
    pub code: WarningKind,
    /// What it means, with the numbers.
    pub message: String,
}

/// Checks the three bounds, with `c = ċ − w` over every velocity the target
/// takes (each leg, and standing still after the last when it stops).
pub fn feasibility_warnings(s: &Scenario) -> Vec<Warning> {
    let v = s.vehicle.speed;
    let omega = s.vehicle.turn_rate_max_rad_s;
    let r = s.guidance.standoff_radius;
    let r_min = v / omega;
    let w = s.wind.vector();
    let max_c = s
        .target
        .velocities()
        .map(|cdot| (cdot - w).length())
        .fold(0.0, f64::max);
    let mut out = Vec::new();
    if r < r_min {
        out.push(Warning {
            code: WarningKind::OrbitBelowMinTurnRadius,
            message: format!(
                "standoff radius r = {r:.4} is below the minimum turn radius R_min = v/ω_max = {r_min:.4}: \
                 the orbit cannot be flown even around a still target"
            ),
        });
    }
    if max_c >= v {
        out.push(Warning {
            code: WarningKind::TargetTooFast,
            message: format!(
                "the target moves at up to |ċ − w| = {max_c:.4} relative to the air, not slower than \
                 the vehicle's airspeed v = {v:.4}: the vehicle cannot keep up"
            ),
        });
    }
    let needed = (v + max_c).powi(2) / (v * omega);
    if max_c > 0.0 && r < needed {
        out.push(Warning {
            code: WarningKind::MovingOrbitNeedsMoreTurnRate,
            message: format!(
                "holding r = {r:.4} around a target moving at {max_c:.4} needs r ≥ (v + |c|)²/(v ω_max) = \
                 {needed:.4} ({:.3} R_min): the turn-rate limit is exceeded somewhere on the orbit",
                needed / r_min
            ),
        });
    }
    out
}
