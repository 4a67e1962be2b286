//! The Lyapunov guidance vector field (Lawrence; Frew, Lawrence & Morris
//! 2008), in its published form (maths §3).
//!
//! Counter-clockwise:
//! `V_L = −v / (ρ (ρ² + r²)) · [d_x (ρ² − r²) + 2ρr d_y, d_y (ρ² − r²) − 2ρr d_x]`;
//! clockwise flips the sign of the two `2ρr` terms. `|V_L| = v` for every
//! `ρ > 0`, and `V_L := 0` at `ρ = 0`.
//!
//! The paper's Eq. 1 lacks the `1/ρ` factor, writes `2ρr²` for `2ρr` and flips
//! the sign of the x term in its second row; this is the corrected field.

use glam::DVec2;

use super::law::{LyapunovMode, Orbit};
use super::real::{Real, V2};

#[inline(always)]
pub(crate) fn field<T: Real>(d: V2<T>, r: T, v: T, ccw_sign: T) -> V2<T> {
    let rho2 = d.length_squared();
    let rho = rho2.sqrt();
    let denom = rho * (rho2 + r * r);
    let k = -(v / denom);
    let radial = rho2 - r * r;
    let cross = ccw_sign * T::TWO * rho * r;
    V2::new(
        k * (d.x * radial + cross * d.y),
        k * (d.y * radial - cross * d.x),
    )
    .keep_if(denom > T::ZERO)
    .finite_or_zero()
}

/// The command for a moving target: `(vector, used_fallback)`, with
/// `c = ċ − w` the target's velocity relative to the air.
#[inline(always)]
pub(crate) fn moving<T: Real>(vl: V2<T>, c: V2<T>, v: T, mode: LyapunovMode) -> (V2<T>, bool) {
    match mode {
        LyapunovMode::Add => (vl.add(c), false),
        LyapunovMode::Exact => {
            let h = vl.normalize_or_zero();
            let hc = h.dot(c);
            let disc = hc * hc + v * v - c.length_squared();
            let alpha = -hc + disc.sqrt();
            // NaN compares false: a negative discriminant falls back too.
            let solved = (h != V2::ZERO) & (disc >= T::ZERO) & (alpha > T::ZERO);
            let exact = h.scale(alpha).add(c);
            let add = vl.add(c);
            let pick = |a: T, b: T| if solved { a } else { b };
            (V2::new(pick(exact.x, add.x), pick(exact.y, add.y)), !solved)
        }
    }
}

/// `V_L` at `d = p − c` for standoff radius `r` and airspeed `v`.
pub fn lyapunov(d: DVec2, standoff_radius: f64, speed: f64, orbit: Orbit) -> DVec2 {
    field(V2::from_glam(d), standoff_radius, speed, orbit.ccw_sign()).to_glam()
}

/// The moving-target command built on `V_L` (maths §3.3–3.4), with
/// `relative_target_velocity = ċ − w`. Returns the commanded vector and whether
/// the `exact` mode had to fall back to `add` at this point.
pub fn lyapunov_moving(
    v_l: DVec2,
    relative_target_velocity: DVec2,
    speed: f64,
    mode: LyapunovMode,
) -> (DVec2, bool) {
    let (v, fb) = moving(
        V2::from_glam(v_l),
        V2::from_glam(relative_target_velocity),
        speed,
        mode,
    );
    (v.finite_or_zero().to_glam(), fb)
}
