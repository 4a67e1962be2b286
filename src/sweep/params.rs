//! Scenario parameters addressed by path, as a sweep names them. Paths are
//! those of the scenario file (degrees where the file has degrees), plus
//! `standoff_ratio` (`r / R_min`), `target.speed` (every leg's speed) and
//! `seed`.

use std::fmt;

use crate::sim::Scenario;

/// A numeric scenario parameter.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Param {
    /// `dt_s`.
    Dt,
    /// `duration_s`.
    Duration,
    /// `epsilon`.
    Epsilon,
    /// `peak_after_s`.
    PeakAfter,
    /// `guidance.g`.
    G,
    /// `guidance.h`.
    H,
    /// `guidance.l`.
    L,
    /// `guidance.standoff_radius`.
    StandoffRadius,
    /// `standoff_ratio`: the standoff radius over `R_min = v/ω_max`.
    StandoffRatio,
    /// `guidance.plane_offset`.
    PlaneOffset,
    /// `vehicle.speed`.
    VehicleSpeed,
    /// `vehicle.turn_rate_max_deg_s`.
    TurnRateDeg,
    /// `vehicle.start[i]`.
    VehicleStart(usize),
    /// `vehicle.heading_deg`.
    VehicleHeadingDeg,
    /// `target.speed`: every leg's speed.
    TargetSpeed,
    /// `target.start[i]`.
    TargetStart(usize),
    /// `target.legs[i].speed`.
    LegSpeed(usize),
    /// `target.legs[i].heading_deg`.
    LegHeadingDeg(usize),
    /// `target.legs[i].duration_s`.
    LegDuration(usize),
    /// `wind.speed`.
    WindSpeed,
    /// `wind.direction_deg`.
    WindDirectionDeg,
    /// `obstacles[i].weight`.
    ObstacleWeight(usize),
    /// `obstacles[i].radius`.
    ObstacleRadius(usize),
    /// `obstacles[i].inner_radius`.
    ObstacleInnerRadius(usize),
    /// `obstacles[i].center[j]`.
    ObstacleCenter(usize, usize),
    /// `estimate.position_noise`.
    PositionNoise,
    /// `estimate.velocity_noise`.
    VelocityNoise,
    /// `estimate.delay_s`.
    Delay,
    /// `seed`: the Monte Carlo seed (random target path, estimate noise).
    Seed,
}

/// The paths a sweep accepts, for messages and the README.
pub fn describe_params() -> &'static str {
    "dt_s, duration_s, epsilon, peak_after_s, guidance.{g,h,l,standoff_radius,plane_offset} \
     (also g, h, l, standoff_radius), standoff_ratio, vehicle.{speed,turn_rate_max_deg_s,heading_deg,start[0],start[1]}, \
     target.speed, target.start[0|1], target.legs[i].{speed,heading_deg,duration_s}, wind.{speed,direction_deg}, \
     obstacles[i].{weight,radius,inner_radius,center[0],center[1]}, estimate.{position_noise,velocity_noise,delay_s}, seed"
}

/// `name[i]` → `(name, i)`.
fn indexed(s: &str) -> Option<(&str, usize)> {
    let (name, rest) = s.split_once('[')?;
    let idx = rest.strip_suffix(']')?.parse().ok()?;
    Some((name, idx))
}

impl Param {
    /// Parses a path.
    pub fn parse(path: &str) -> Result<Self, String> {
        use Param::*;
        let simple = match path {
            "dt_s" => Some(Dt),
            "duration_s" => Some(Duration),
            "epsilon" => Some(Epsilon),
            "peak_after_s" => Some(PeakAfter),
            "g" | "guidance.g" => Some(G),
            "h" | "guidance.h" => Some(H),
            "l" | "guidance.l" => Some(L),
            "standoff_radius" | "guidance.standoff_radius" => Some(StandoffRadius),
            "standoff_ratio" => Some(StandoffRatio),
            "guidance.plane_offset" => Some(PlaneOffset),
            "vehicle.speed" => Some(VehicleSpeed),
            "vehicle.turn_rate_max_deg_s" => Some(TurnRateDeg),
            "vehicle.heading_deg" => Some(VehicleHeadingDeg),
            "target.speed" => Some(TargetSpeed),
            "wind.speed" => Some(WindSpeed),
            "wind.direction_deg" => Some(WindDirectionDeg),
            "estimate.position_noise" => Some(PositionNoise),
            "estimate.velocity_noise" => Some(VelocityNoise),
            "estimate.delay_s" => Some(Delay),
            "seed" => Some(Seed),
            _ => None,
        };
        if let Some(p) = simple {
            return Ok(p);
        }
        let unknown = || {
            format!(
                "unknown parameter `{path}` (parameters: {})",
                describe_params()
            )
        };
        let coord = |s: &str| match s {
            "start[0]" | "center[0]" => Some(0),
            "start[1]" | "center[1]" => Some(1),
            _ => None,
        };
        if let Some(rest) = path.strip_prefix("vehicle.") {
            return coord(rest)
                .filter(|_| rest.starts_with("start"))
                .map(VehicleStart)
                .ok_or_else(unknown);
        }
        if let Some(rest) = path.strip_prefix("target.") {
            if let Some(i) = coord(rest).filter(|_| rest.starts_with("start")) {
                return Ok(TargetStart(i));
            }
            let (head, field) = rest.split_once('.').ok_or_else(unknown)?;
            let (_, i) = indexed(head)
                .filter(|(n, _)| *n == "legs")
                .ok_or_else(unknown)?;
            return match field {
                "speed" => Ok(LegSpeed(i)),
                "heading_deg" => Ok(LegHeadingDeg(i)),
                "duration_s" => Ok(LegDuration(i)),
                _ => Err(unknown()),
            };
        }
        if path.starts_with("obstacles[") {
            let (head, field) = path
                .split_once("].")
                .map(|(h, f)| (format!("{h}]"), f))
                .ok_or_else(unknown)?;
            let (_, i) = indexed(&head).ok_or_else(unknown)?;
            return match field {
                "weight" => Ok(ObstacleWeight(i)),
                "radius" => Ok(ObstacleRadius(i)),
                "inner_radius" => Ok(ObstacleInnerRadius(i)),
                f => coord(f)
                    .filter(|_| f.starts_with("center"))
                    .map(|j| ObstacleCenter(i, j))
                    .ok_or_else(unknown),
            };
        }
        Err(unknown())
    }

    /// Checks that the parameter exists in `s` (an obstacle or leg index in
    /// range, an estimate present).
    pub fn check(&self, s: &Scenario) -> Result<(), String> {
        use Param::*;
        let legs = s.target.legs.len();
        let obstacles = s.obstacles.len();
        match *self {
            LegSpeed(i) | LegHeadingDeg(i) | LegDuration(i) if i >= legs => {
                Err(format!("`{self}`: the base target has {legs} legs"))
            }
            ObstacleWeight(i)
            | ObstacleRadius(i)
            | ObstacleInnerRadius(i)
            | ObstacleCenter(i, _)
                if i >= obstacles =>
            {
                Err(format!(
                    "`{self}`: the base scenario has {obstacles} obstacles"
                ))
            }
            PositionNoise | VelocityNoise | Delay if s.estimate.is_none() => {
                Err(format!("`{self}`: the base scenario has no [estimate]"))
            }
            _ => Ok(()),
        }
    }

    /// Sets the parameter (indices already checked; out of range does nothing).
    pub fn set(&self, s: &mut Scenario, v: f64) {
        use Param::*;
        match *self {
            Dt => s.dt_s = v,
            Duration => s.duration_s = v,
            Epsilon => s.epsilon = Some(v),
            PeakAfter => s.peak_after_s = v,
            G => s.guidance.g = v,
            H => s.guidance.h = v,
            L => s.guidance.l = v,
            StandoffRadius => s.guidance.standoff_radius = v,
            StandoffRatio => s.guidance.standoff_radius = v * s.vehicle.min_turn_radius(),
            PlaneOffset => s.guidance.plane_offset = v,
            VehicleSpeed => s.vehicle.speed = v,
            TurnRateDeg => s.vehicle.turn_rate_max_rad_s = v.to_radians(),
            VehicleStart(0) => s.vehicle.start.x = v,
            VehicleStart(_) => s.vehicle.start.y = v,
            VehicleHeadingDeg => s.vehicle.start_heading_rad = v.to_radians(),
            TargetSpeed => s.target.legs.iter_mut().for_each(|l| l.speed = v),
            TargetStart(0) => s.target.start.x = v,
            TargetStart(_) => s.target.start.y = v,
            LegSpeed(i) => s
                .target
                .legs
                .get_mut(i)
                .into_iter()
                .for_each(|l| l.speed = v),
            LegHeadingDeg(i) => s
                .target
                .legs
                .get_mut(i)
                .into_iter()
                .for_each(|l| l.heading_rad = v.to_radians()),
            LegDuration(i) => s
                .target
                .legs
                .get_mut(i)
                .into_iter()
                .for_each(|l| l.duration_s = v),
            WindSpeed => s.wind.speed = v,
            WindDirectionDeg => s.wind.direction_rad = v.to_radians(),
            ObstacleWeight(i) => s
                .obstacles
                .get_mut(i)
                .into_iter()
                .for_each(|o| o.weight = v),
            ObstacleRadius(i) => s
                .obstacles
                .get_mut(i)
                .into_iter()
                .for_each(|o| o.radius = v),
            ObstacleInnerRadius(i) => s
                .obstacles
                .get_mut(i)
                .into_iter()
                .for_each(|o| o.inner_radius = v),
            ObstacleCenter(i, 0) => s
                .obstacles
                .get_mut(i)
                .into_iter()
                .for_each(|o| o.center.x = v),
            ObstacleCenter(i, _) => s
                .obstacles
                .get_mut(i)
                .into_iter()
                .for_each(|o| o.center.y = v),
            PositionNoise => s.estimate.iter_mut().for_each(|e| e.position_noise = v),
            VelocityNoise => s.estimate.iter_mut().for_each(|e| e.velocity_noise = v),
            Delay => s.estimate.iter_mut().for_each(|e| e.delay_s = v),
            Seed => {}
        }
    }

    /// Reads the parameter (for links).
    pub fn get(&self, s: &Scenario) -> f64 {
        use Param::*;
        match *self {
            Dt => s.dt_s,
            Duration => s.duration_s,
            Epsilon => s.epsilon(),
            PeakAfter => s.peak_after_s,
            G => s.guidance.g,
            H => s.guidance.h,
            L => s.guidance.l,
            StandoffRadius => s.guidance.standoff_radius,
            StandoffRatio => s.guidance.standoff_radius / s.vehicle.min_turn_radius(),
            PlaneOffset => s.guidance.plane_offset,
            VehicleSpeed => s.vehicle.speed,
            TurnRateDeg => s.vehicle.turn_rate_max_rad_s.to_degrees(),
            VehicleStart(0) => s.vehicle.start.x,
            VehicleStart(_) => s.vehicle.start.y,
            VehicleHeadingDeg => s.vehicle.start_heading_rad.to_degrees(),
            TargetSpeed => s.target.legs.first().map_or(0.0, |l| l.speed),
            TargetStart(0) => s.target.start.x,
            TargetStart(_) => s.target.start.y,
            LegSpeed(i) => s.target.legs.get(i).map_or(0.0, |l| l.speed),
            LegHeadingDeg(i) => s
                .target
                .legs
                .get(i)
                .map_or(0.0, |l| l.heading_rad.to_degrees()),
            LegDuration(i) => s.target.legs.get(i).map_or(0.0, |l| l.duration_s),
            WindSpeed => s.wind.speed,
            WindDirectionDeg => s.wind.direction_rad.to_degrees(),
            ObstacleWeight(i) => s.obstacles.get(i).map_or(0.0, |o| o.weight),
            ObstacleRadius(i) => s.obstacles.get(i).map_or(0.0, |o| o.radius),
            ObstacleInnerRadius(i) => s.obstacles.get(i).map_or(0.0, |o| o.inner_radius),
            ObstacleCenter(i, 0) => s.obstacles.get(i).map_or(0.0, |o| o.center.x),
            ObstacleCenter(i, _) => s.obstacles.get(i).map_or(0.0, |o| o.center.y),
            PositionNoise => s.estimate.map_or(0.0, |e| e.position_noise),
            VelocityNoise => s.estimate.map_or(0.0, |e| e.velocity_noise),
            Delay => s.estimate.map_or(0.0, |e| e.delay_s),
            Seed => s.estimate.map_or(0.0, |e| e.seed as f64),
        }
    }
}

impl fmt::Display for Param {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use Param::*;
        match self {
            Dt => write!(f, "dt_s"),
            Duration => write!(f, "duration_s"),
            Epsilon => write!(f, "epsilon"),
            PeakAfter => write!(f, "peak_after_s"),
            G => write!(f, "guidance.g"),
            H => write!(f, "guidance.h"),
            L => write!(f, "guidance.l"),
            StandoffRadius => write!(f, "guidance.standoff_radius"),
            StandoffRatio => write!(f, "standoff_ratio"),
            PlaneOffset => write!(f, "guidance.plane_offset"),
            VehicleSpeed => write!(f, "vehicle.speed"),
            TurnRateDeg => write!(f, "vehicle.turn_rate_max_deg_s"),
            VehicleStart(i) => write!(f, "vehicle.start[{i}]"),
            VehicleHeadingDeg => write!(f, "vehicle.heading_deg"),
            TargetSpeed => write!(f, "target.speed"),
            TargetStart(i) => write!(f, "target.start[{i}]"),
            LegSpeed(i) => write!(f, "target.legs[{i}].speed"),
            LegHeadingDeg(i) => write!(f, "target.legs[{i}].heading_deg"),
            LegDuration(i) => write!(f, "target.legs[{i}].duration_s"),
            WindSpeed => write!(f, "wind.speed"),
            WindDirectionDeg => write!(f, "wind.direction_deg"),
            ObstacleWeight(i) => write!(f, "obstacles[{i}].weight"),
            ObstacleRadius(i) => write!(f, "obstacles[{i}].radius"),
            ObstacleInnerRadius(i) => write!(f, "obstacles[{i}].inner_radius"),
            ObstacleCenter(i, j) => write!(f, "obstacles[{i}].center[{j}]"),
            PositionNoise => write!(f, "estimate.position_noise"),
            VelocityNoise => write!(f, "estimate.velocity_noise"),
            Delay => write!(f, "estimate.delay_s"),
            Seed => write!(f, "seed"),
        }
    }
}
