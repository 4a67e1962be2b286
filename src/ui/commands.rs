//! What widgets ask for. Panels never touch the simulation while they are
//! drawn: they push [`Command`]s, and the app applies them after the frame's
//! layout (the egui demo app's `Command`/`run_cmd` pattern).
//!
//! [`Param`] is the single table of every scenario slider: its label, its
//! range (documented in `docs/app.md`) and how it reads and writes the
//! scenario. Every value in a range gives a scenario that passes
//! [`Scenario::validate`].

use std::ops::RangeInclusive;

use glam::DVec2;

use crate::field::{Activation, LawKind, LyapunovMode, Orbit, Part};
use crate::sim::{HeadingMode, Scenario};

/// A scalar scenario parameter with a slider.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Param {
    /// Convergence gain G.
    G,
    /// Circulation gain H.
    H,
    /// Time-varying gain L.
    L,
    /// Standoff radius `r`.
    StandoffRadius,
    /// `Δz`, the height above the guidance plane.
    PlaneOffset,
    /// Vehicle airspeed `v`.
    VehicleSpeed,
    /// Turn-rate limit, degrees per second on the slider.
    TurnRateDegS,
    /// The target's fastest leg speed; every leg is scaled with it.
    TargetSpeed,
    /// Wind speed.
    WindSpeed,
    /// Wind direction, degrees counter-clockwise from +x on the slider.
    WindDirectionDeg,
}

impl Param {
    /// Every parameter, in the order the panel shows them.
    pub const ALL: [Self; 10] = [
        Self::G,
        Self::H,
        Self::L,
        Self::StandoffRadius,
        Self::PlaneOffset,
        Self::VehicleSpeed,
        Self::TurnRateDegS,
        Self::TargetSpeed,
        Self::WindSpeed,
        Self::WindDirectionDeg,
    ];

    /// The slider's label (tests find sliders by it).
    pub fn label(self) -> &'static str {
        match self {
            Self::G => "G",
            Self::H => "H",
            Self::L => "L",
            Self::StandoffRadius => "standoff radius r",
            Self::PlaneOffset => "plane offset Δz",
            Self::VehicleSpeed => "vehicle speed v",
            Self::TurnRateDegS => "turn-rate limit (°/s)",
            Self::TargetSpeed => "target speed",
            Self::WindSpeed => "wind speed",
            Self::WindDirectionDeg => "wind direction (°)",
        }
    }

    /// The slider's range. Every value in it gives a valid scenario.
    pub fn range(self) -> RangeInclusive<f64> {
        match self {
            Self::G | Self::H | Self::L => 0.0..=10.0,
            Self::StandoffRadius => 0.2..=50.0,
            Self::PlaneOffset => 0.0..=5.0,
            Self::VehicleSpeed => 0.1..=20.0,
            Self::TurnRateDegS => 1.0..=90.0,
            Self::TargetSpeed => 0.0..=20.0,
            Self::WindSpeed => 0.0..=10.0,
            Self::WindDirectionDeg => -180.0..=180.0,
        }
    }

    /// Whether the slider is logarithmic (ranges over decades).
    pub fn logarithmic(self) -> bool {
        matches!(
            self,
            Self::StandoffRadius | Self::VehicleSpeed | Self::TurnRateDegS
        )
    }

    /// The value in the scenario, in slider units.
    pub fn get(self, s: &Scenario) -> f64 {
        match self {
            Self::G => s.guidance.g,
            Self::H => s.guidance.h,
            Self::L => s.guidance.l,
            Self::StandoffRadius => s.guidance.standoff_radius,
            Self::PlaneOffset => s.guidance.plane_offset,
            Self::VehicleSpeed => s.vehicle.speed,
            Self::TurnRateDegS => s.vehicle.turn_rate_max_rad_s.to_degrees(),
            Self::TargetSpeed => s.target.legs.iter().map(|l| l.speed).fold(0.0, f64::max),
            Self::WindSpeed => s.wind.speed,
            Self::WindDirectionDeg => s.wind.direction_rad.to_degrees(),
        }
    }

    /// Writes `value` (clamped to the range; NaN is ignored) into the
    /// scenario. `base_legs` are the legs as loaded, which the target-speed
    /// slider scales (so that going through 0 loses nothing).
    pub fn set(self, s: &mut Scenario, value: f64, base_legs: &[crate::sim::Leg]) {
        if !value.is_finite() {
            return;
        }
        let r = self.range();
        let v = value.clamp(*r.start(), *r.end());
        match self {
            Self::G => s.guidance.g = v,
            Self::H => s.guidance.h = v,
            Self::L => s.guidance.l = v,
            Self::StandoffRadius => s.guidance.standoff_radius = v,
            Self::PlaneOffset => s.guidance.plane_offset = v,
            Self::VehicleSpeed => s.vehicle.speed = v,
            Self::TurnRateDegS => s.vehicle.turn_rate_max_rad_s = v.to_radians(),
            Self::TargetSpeed => {
                let base_max = base_legs.iter().map(|l| l.speed).fold(0.0, f64::max);
                if base_legs.len() == s.target.legs.len() {
                    for (leg, base) in s.target.legs.iter_mut().zip(base_legs) {
                        leg.speed = if base_max > 0.0 {
                            base.speed * v / base_max
                        } else {
                            v
                        };
                    }
                } else {
                    for leg in &mut s.target.legs {
                        leg.speed = v;
                    }
                }
            }
            Self::WindSpeed => s.wind.speed = v,
            Self::WindDirectionDeg => s.wind.direction_rad = v.to_radians(),
        }
    }
}

/// The editable properties of one obstacle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ObstacleParam {
    /// Keep-out radius `R`.
    Radius,
    /// Weight `W`.
    Weight,
}

impl ObstacleParam {
    /// The slider's label.
    pub fn label(self) -> &'static str {
        match self {
            Self::Radius => "obstacle radius R",
            Self::Weight => "obstacle weight W",
        }
    }

    /// The slider's range (the radius stays above the inner radius, which
    /// the app keeps at most half the radius).
    pub fn range(self) -> RangeInclusive<f64> {
        match self {
            Self::Radius => OBSTACLE_RADIUS_MIN..=OBSTACLE_RADIUS_MAX,
            Self::Weight => 0.0..=200.0,
        }
    }
}

/// Smallest obstacle radius (slider and rim drag).
pub const OBSTACLE_RADIUS_MIN: f64 = 0.1;
/// Largest obstacle radius (slider and rim drag).
pub const OBSTACLE_RADIUS_MAX: f64 = 100.0;

/// A change the user asked for, applied after the panels are laid out.
#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    /// Set a scenario slider.
    SetParam(Param, f64),
    /// Orbit direction.
    SetOrbit(Orbit),
    /// Heading mode.
    SetHeadingMode(HeadingMode),
    /// The Lyapunov law's moving-target mode.
    SetLyapunovMode(LyapunovMode),
    /// Fly (or stop flying) a law.
    SetLawFlown(LawKind, bool),
    /// Move obstacle `index`'s centre to `to` (world).
    MoveObstacle {
        /// Which obstacle.
        index: usize,
        /// New centre, world coordinates.
        to: DVec2,
    },
    /// Add an obstacle centred at `at` (world); it becomes the selection.
    AddObstacle {
        /// Centre, world coordinates.
        at: DVec2,
    },
    /// Set obstacle `index`'s keep-out radius.
    ResizeObstacle {
        /// Which obstacle.
        index: usize,
        /// New radius (clamped to the obstacle slider's range).
        radius: f64,
    },
    /// Set obstacle `index`'s weight.
    SetObstacleWeight {
        /// Which obstacle.
        index: usize,
        /// New weight.
        weight: f64,
    },
    /// Set obstacle `index`'s activation shape.
    SetObstacleActivation {
        /// Which obstacle.
        index: usize,
        /// New shape.
        activation: Activation,
    },
    /// Remove obstacle `index`.
    DeleteObstacle {
        /// Which obstacle.
        index: usize,
    },
    /// Select an obstacle (or none).
    Select(Option<usize>),
    /// Load a built-in preset by name.
    LoadPreset(String),
    /// Load a scenario file (or preset name).
    LoadFile(String),
    /// Save the edited scenario to a file.
    SaveFile(String),
    /// Restart the flight from `t = 0`.
    Reset,
    /// Run.
    Play,
    /// Pause.
    Pause,
    /// Pause and take exactly one step.
    Step,
    /// After the end mark: keep flying past the scenario's duration.
    Continue,
    /// Simulation speed (× real time).
    SetSimSpeed(f64),
    /// Which law and part the quiver shows.
    SetQuiver(LawKind, Part),
    /// Fit the view to the scenario.
    ResetView,
}
