//! The guidance fields of the seed paper, as pure maths (maths §1–4).
//!
//! `maths §N` in this module and elsewhere is section N of `docs/maths.md`,
//! the project's account of the maths as implemented (its corrections to the
//! paper included); `maths §N.M` is a subsection.
//!
//! # Conventions (written once, here; maths §1)
//! - World frame: x east, y north. Headings in radians, counter-clockwise
//!   from +x, wrapped to [−π, π) (see [`wrap_angle`]).
//! - `d = p − c` is the position relative to the target centre `c`, `ρ = |d|`,
//!   `r` the standoff radius, `v` the vehicle's airspeed, `ċ` the target's
//!   velocity, `w` the wind.
//! - Every function returns the *horizontal* guidance vector as a
//!   [`glam::DVec2`]. `û(0) = 0`: nothing here ever divides by a zero length,
//!   and no NaN or infinity leaves this module (a non-finite result is
//!   replaced by the zero vector, which the vehicle reads as "hold heading").
//! - The maths is written once, generic over [`Real`] (`f32` and `f64`), so the
//!   simulation (f64) and the batch evaluator that feeds the quiver (f32 or
//!   f64) compute the same field.
//!
//! # Map
//! - [`gvf`]: the Gonçalves circle field, its three parts and both
//!   combinations (maths §2).
//! - [`lyapunov`]: the Lyapunov field and its moving-target modes (maths §3).
//! - [`obstacle`]: repulsion and activation (maths §4).
//! - [`law`]: the [`GuidanceLaw`] trait, the three built-in laws, the total
//!   field of Eq. 22 and the parts a picture can show.
//! - [`bulk`]: any law or part on many points at once.
//! - [`path`]: paths of any shape — implicit, typed and parametric — their
//!   fields and their geometry (maths §10).

pub mod bulk;
pub mod gvf;
pub mod law;
pub mod lyapunov;
pub mod obstacle;
pub mod path;
mod real;
pub mod schedule;
pub mod singular;

pub use law::{
    BuiltinLaw, FieldConfig, GuidanceLaw, GuidanceParams, LawKind, LawSample, LyapunovMode, Orbit,
    Part, TargetState,
};
pub use obstacle::{Activation, Obstacle};
pub use real::Real;
pub(crate) use real::V2;

/// Wraps an angle to `[−π, π)`.
pub fn wrap_angle(a: f64) -> f64 {
    use std::f64::consts::PI;
    if (-PI..PI).contains(&a) {
        return a;
    }
    let w = (a + PI).rem_euclid(2.0 * PI) - PI;
    // `rem_euclid` can round up to exactly 2π for tiny negative inputs.
    if w >= PI { w - 2.0 * PI } else { w }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn wrap_angle_range() {
        for &a in &[0.0, PI, -PI, 3.0 * PI, -3.0 * PI, 7.5, -7.5, 1e-18, -1e-18] {
            let w = wrap_angle(a);
            assert!((-PI..PI).contains(&w), "wrap({a}) = {w}");
            let diff = (w - a).rem_euclid(2.0 * PI);
            assert!(diff < 1e-12 || (2.0 * PI - diff) < 1e-12, "wrap({a}) = {w}");
        }
        assert_eq!(wrap_angle(PI), -PI);
    }
}
