//! The Dubins vehicle (Eq. 12–14; maths §5): constant airspeed, heading turned
//! towards the field's angle at most `ω_max` per second.

use glam::DVec2;

use crate::field::wrap_angle;

/// How the heading follows the commanded angle (maths §5.2).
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
pub enum HeadingMode {
    /// Turn at the full rate towards the command every step (the seed's code).
    #[default]
    BangBang,
    /// Turn by the heading error, clamped to `±ω_max dt`.
    RateLimited,
    /// Bang-bang, but hold the heading (turn rate zero) while the heading
    /// error is below `heading_deadband_deg` (the common fix for chatter).
    BangBangDeadband,
}

impl crate::choice::Choice for HeadingMode {}

/// The vehicle's state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vehicle {
    /// Position in the world frame.
    pub position: DVec2,
    /// Heading in radians, wrapped to [−π, π).
    pub heading: f64,
}

/// What one heading update did.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Turn {
    /// The increment applied, `Δθ` (radians, before wrapping).
    pub increment: f64,
    /// Whether the turn-rate limit was applied (decided by the branch taken).
    pub saturated: bool,
}

/// The heading increment for one step towards `command` (`None`: the field
/// is zero there, hold); `deadband` (radians) is read by
/// [`HeadingMode::BangBangDeadband`] only.
pub fn turn(
    heading: f64,
    command: Option<f64>,
    mode: HeadingMode,
    max_step: f64,
    deadband: f64,
) -> Turn {
    let Some(command) = command else {
        return Turn {
            increment: 0.0,
            saturated: false,
        };
    };
    let delta = wrap_angle(command - heading);
    match mode {
        HeadingMode::BangBangDeadband if delta.abs() < deadband => Turn {
            increment: 0.0,
            saturated: false,
        },
        HeadingMode::BangBang | HeadingMode::BangBangDeadband => {
            if delta > 0.0 {
                Turn {
                    increment: max_step,
                    saturated: true,
                }
            } else if delta < 0.0 {
                Turn {
                    increment: -max_step,
                    saturated: true,
                }
            } else {
                Turn {
                    increment: 0.0,
                    saturated: false,
                }
            }
        }
        HeadingMode::RateLimited => {
            if delta > max_step {
                Turn {
                    increment: max_step,
                    saturated: true,
                }
            } else if delta < -max_step {
                Turn {
                    increment: -max_step,
                    saturated: true,
                }
            } else {
                Turn {
                    increment: delta,
                    saturated: false,
                }
            }
        }
    }
}

impl Vehicle {
    /// Steps 2 and 3 of maths §5.2: turn, then move with the new heading
    /// (`deadband` in radians, for [`HeadingMode::BangBangDeadband`]).
    #[allow(clippy::too_many_arguments)]
    pub fn step(
        &mut self,
        command: Option<f64>,
        mode: HeadingMode,
        deadband: f64,
        speed: f64,
        turn_rate_max_rad_s: f64,
        wind: DVec2,
        dt: f64,
    ) -> Turn {
        let t = turn(
            self.heading,
            command,
            mode,
            turn_rate_max_rad_s * dt,
            deadband,
        );
        self.heading = wrap_angle(self.heading + t.increment);
        self.position += (speed * DVec2::from_angle(self.heading) + wind) * dt;
        t
    }
}
