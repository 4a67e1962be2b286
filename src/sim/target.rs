//! The target: piecewise-constant velocity legs (maths §6), unknown to the
//! guidance, which sees only its current position and velocity.

use glam::DVec2;

use crate::field::TargetState;

/// What the target does after its last leg.
#[derive(
    Default,
    Clone,
    Copy,
    Debug,
    PartialEq,
    Eq,
    Hash,
    serde::Serialize,
    serde::Deserialize,
    strum::VariantArray,
    strum::IntoStaticStr,
    strum::EnumString,
    strum::Display,
)]
#[serde(rename_all = "kebab-case")]
#[strum(serialize_all = "kebab-case")]
pub enum AfterLastLeg {
    /// It stops where the last leg ends.
    #[default]
    Stop,
    /// It keeps the last leg's velocity.
    Hold,
}

impl crate::choice::Choice for AfterLastLeg {}

/// One leg of the target's path: constant velocity for a while
/// (`[[target.legs]]`).
#[derive(
    Clone,
    Copy,
    Debug,
    PartialEq,
    Default,
    serde::Serialize,
    serde::Deserialize,
    crate::decl::Fields,
)]
#[serde(deny_unknown_fields)]
pub struct Leg {
    /// Heading, counter-clockwise from +x.
    #[serde(rename = "heading_deg", with = "crate::decl::degrees", default)]
    #[field(degrees)]
    pub heading_rad: f64,
    /// Speed (0 for a still target).
    #[field(unit("length/s"), rule(NonNegative))]
    pub speed: f64,
    /// How long the leg lasts.
    #[field(unit("s"), rule(Positive))]
    pub duration_s: f64,
}

impl Leg {
    /// The leg's velocity.
    pub fn velocity(&self) -> DVec2 {
        self.speed * DVec2::from_angle(self.heading_rad)
    }
}

/// The target's whole path, unknown to the guidance (`[target]`).
#[derive(
    Clone, Debug, PartialEq, Default, serde::Serialize, serde::Deserialize, crate::decl::Fields,
)]
#[serde(deny_unknown_fields)]
#[fields(rules = TargetPath::check_rules)]
pub struct TargetPath {
    /// Position at t = 0.
    #[serde(default)]
    #[field(unit("length"))]
    pub start: DVec2,
    /// What the target does after its last leg.
    #[serde(default)]
    pub after_last_leg: AfterLastLeg,
    /// The legs, flown in order from t = 0 (a still target is one leg of speed 0).
    pub legs: Vec<Leg>,
}

impl TargetPath {
    fn check_rules(&self, at: &crate::decl::At) -> Result<(), crate::decl::Invalid> {
        if self.legs.is_empty() {
            return Err(crate::decl::Invalid::new(
                at.key("legs"),
                "[]",
                "needs at least one leg (a still target is one leg of speed 0)",
            ));
        }
        Ok(())
    }
}

impl TargetPath {
    /// A target that stays at `start`.
    pub fn still(start: DVec2) -> Self {
        Self {
            start,
            legs: vec![Leg {
                heading_rad: 0.0,
                speed: 0.0,
                duration_s: 1.0,
            }],
            after_last_leg: AfterLastLeg::Stop,
        }
    }

    /// The time after which the target never moves again, when it moved
    /// before; `None` when it keeps moving or never moves.
    pub fn stop_time(&self) -> Option<f64> {
        if self.after_last_leg == AfterLastLeg::Hold
            && self.legs.last().is_some_and(|l| l.speed > 0.0)
        {
            return None;
        }
        self.legs
            .iter()
            .scan(0.0, |t, leg| {
                *t += leg.duration_s;
                Some((*t, leg.speed > 0.0))
            })
            .filter(|&(_, moving)| moving)
            .map(|(end, _)| end)
            .last()
    }

    /// Every velocity the target takes: each leg's, and zero after the last
    /// leg when it stops.
    pub fn velocities(&self) -> impl Iterator<Item = DVec2> + '_ {
        let stop = (self.after_last_leg == AfterLastLeg::Stop).then_some(DVec2::ZERO);
        self.legs.iter().map(Leg::velocity).chain(stop)
    }
}

/// A [`TargetPath`] with its leg start times and positions precomputed, so the
/// state at any time is in closed form from the leg's start (never
/// accumulated step by step).
#[derive(Clone, Debug)]
pub struct TargetTrack {
    /// `(start time, start position, velocity)` of each leg.
    legs: Vec<(f64, DVec2, DVec2)>,
    end_time: f64,
    end_position: DVec2,
    after: AfterLastLeg,
}

impl TargetTrack {
    /// Precomputes the legs of `path`.
    pub fn new(path: &TargetPath) -> Self {
        let mut t = 0.0;
        let mut p = path.start;
        let mut legs = Vec::with_capacity(path.legs.len());
        for leg in &path.legs {
            let v = leg.velocity();
            legs.push((t, p, v));
            p += v * leg.duration_s;
            t += leg.duration_s;
        }
        Self {
            legs,
            end_time: t,
            end_position: p,
            after: path.after_last_leg,
        }
    }

    /// Position and velocity at time `t`. Leg `i` is active on
    /// `[T_i, T_{i+1})`.
    pub fn state_at(&self, t: f64) -> TargetState {
        if t >= self.end_time {
            return match (self.after, self.legs.last()) {
                (AfterLastLeg::Hold, Some(&(t0, p0, v))) => TargetState {
                    position: p0 + v * (t - t0),
                    velocity: v,
                },
                _ => TargetState {
                    position: self.end_position,
                    velocity: DVec2::ZERO,
                },
            };
        }
        let i = self.legs.partition_point(|&(t0, _, _)| t0 <= t).max(1) - 1;
        let (t0, p0, v) = self.legs[i];
        TargetState {
            position: p0 + v * (t - t0),
            velocity: v,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pulse() -> TargetPath {
        let leg = |deg: f64| Leg {
            heading_rad: deg.to_radians(),
            speed: 0.2,
            duration_s: 50.0,
        };
        TargetPath {
            start: DVec2::ZERO,
            legs: vec![leg(0.0), leg(90.0), leg(0.0), leg(-90.0)],
            after_last_leg: AfterLastLeg::Stop,
        }
    }

    #[test]
    fn pulse_path_positions() {
        let track = TargetTrack::new(&pulse());
        let at = |t| track.state_at(t).position;
        assert!((at(25.0) - DVec2::new(5.0, 0.0)).length() < 1e-12);
        assert!((at(50.0) - DVec2::new(10.0, 0.0)).length() < 1e-12);
        assert!((at(100.0) - DVec2::new(10.0, 10.0)).length() < 1e-12);
        assert!((at(200.0) - DVec2::new(20.0, 0.0)).length() < 1e-12);
        assert!((at(290.0) - DVec2::new(20.0, 0.0)).length() < 1e-12);
        assert_eq!(track.state_at(250.0).velocity, DVec2::ZERO);
        // Leg boundaries belong to the next leg.
        assert!((track.state_at(50.0).velocity - DVec2::new(0.0, 0.2)).length() < 1e-12);
        assert_eq!(pulse().stop_time(), Some(200.0));
    }

    #[test]
    fn hold_keeps_last_velocity() {
        let mut path = pulse();
        path.after_last_leg = AfterLastLeg::Hold;
        let track = TargetTrack::new(&path);
        assert!((track.state_at(210.0).position - DVec2::new(20.0, -2.0)).length() < 1e-12);
        assert_eq!(path.stop_time(), None);
        assert_eq!(TargetPath::still(DVec2::ZERO).stop_time(), None);
    }
}
