//! The feasibility warnings of maths §5.4 (on any path, with the path's
//! smallest radius of curvature in place of r, maths §10.7): a scenario
//! that cannot be flown is said to be so, not quietly flown. Also the
//! warnings about the path itself (a radius given and ignored, a typed φ
//! negated).

use crate::choice::Choice as _;
use serde::Serialize;

use crate::field::path::{PathGeometry, Shape, ShapeKind, TargetSign};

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
    /// `[guidance] standoff_radius` given for a path that is not a circle.
    StandoffRadiusIgnored,
    /// A typed φ that is positive at the target was negated, so that `cw`
    /// means clockwise (maths §10.4).
    PhiNegated,
    /// Two vehicles of a formation start at the same point (maths §12).
    FormationSameStart,
    /// A formation's explicit edges ask two vehicles for the same place,
    /// or list one link twice ([`super::sanity::formation_warnings`]).
    FormationEdges,
    /// The default tracking band off circles already holds the vehicle's
    /// start ([`super::sanity::epsilon_holds_start`]).
    EpsilonHoldsStart,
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
/// takes (each leg, and standing still after the last when it stops), and
/// the path (builds its geometry: see [`feasibility_warnings_on`]).
pub fn feasibility_warnings(s: &Scenario) -> Vec<Warning> {
    feasibility_warnings_on(s, &s.geometry())
}

/// [`feasibility_warnings`] with the path's geometry at hand.
pub fn feasibility_warnings_on(s: &Scenario, geometry: &PathGeometry) -> Vec<Warning> {
    let v = s.vehicle.speed;
    let omega = s.vehicle.turn_rate_max_rad_s;
    let r_min = v / omega;
    let circle = geometry.path().circle_radius();
    // A line has no curvature: nothing to turn for.
    let curvature = circle.or_else(|| geometry.min_radius_of_curvature());
    let what = |r: f64| match circle {
        Some(_) => format!("standoff radius r = {r:.4}"),
        None => format!("the path's smallest radius of curvature {r:.4}"),
    };
    let w = s.wind.vector();
    let max_c = s
        .target
        .velocities()
        .map(|cdot| (cdot - w).length())
        .fold(0.0, f64::max);
    let mut out = path_warnings(s, geometry);
    if let Some(message) = super::formation::same_start_warning(s) {
        out.push(Warning {
            code: WarningKind::FormationSameStart,
            message,
        });
    }
    if let Some(message) = super::sanity::epsilon_holds_start(s, geometry) {
        out.push(Warning {
            code: WarningKind::EpsilonHoldsStart,
            message,
        });
    }
    if let Some(spec) = &s.formation {
        for message in super::sanity::formation_warnings(spec) {
            out.push(Warning {
                code: WarningKind::FormationEdges,
                message,
            });
        }
    }
    if let Some(r) = curvature.filter(|&r| r < r_min) {
        out.push(Warning {
            code: WarningKind::OrbitBelowMinTurnRadius,
            message: format!(
                "{} is below the minimum turn radius R_min = v/ω_max = {r_min:.4}: \
                 the {} cannot be flown even around a still target",
                what(r),
                if circle.is_some() { "orbit" } else { "path" }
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
    if let Some(r) = curvature.filter(|&r| max_c > 0.0 && r < needed) {
        out.push(Warning {
            code: WarningKind::MovingOrbitNeedsMoreTurnRate,
            message: match circle {
                Some(_) => format!(
                    "holding r = {r:.4} around a target moving at {max_c:.4} needs r ≥ (v + |c|)²/(v ω_max) = \
                     {needed:.4} ({:.3} R_min): the turn-rate limit is exceeded somewhere on the orbit",
                    needed / r_min
                ),
                None => format!(
                    "holding {} around a target moving at {max_c:.4} needs at least (v + |c|)²/(v ω_max) = \
                     {needed:.4} ({:.3} R_min): the turn-rate limit is exceeded somewhere on the path",
                    what(r),
                    needed / r_min
                ),
            },
        });
    }
    out
}

/// What the path itself deserves a word about.
fn path_warnings(s: &Scenario, geometry: &PathGeometry) -> Vec<Warning> {
    let mut out = Vec::new();
    if let (Some(r), false) = (
        s.guidance.standoff_radius,
        s.path.kind() == ShapeKind::Circle,
    ) {
        out.push(Warning {
            code: WarningKind::StandoffRadiusIgnored,
            message: format!(
                "[guidance] standoff_radius = {r} is ignored: the path is a {}, not a circle",
                s.path.kind().name()
            ),
        });
    }
    if let Shape::Expression(e) = geometry.path().shape()
        && e.target_sign() == TargetSign::Negated
    {
        out.push(Warning {
            code: WarningKind::PhiNegated,
            message: format!(
                "the typed φ = {} is positive at the target; it is negated so that φ < 0 inside \
                 and `cw` flies clockwise",
                e.text()
            ),
        });
    }
    out
}
