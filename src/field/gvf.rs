//! The Gonçalves gradient vector field for a circle around a moving target
//! (maths §2).
//!
//! Surfaces: `α1 = ρ² − r²` (a cylinder moving with the target) and the
//! guidance plane `α2`, which the vehicle sees at a constant offset
//! `Δz = plane_offset`. With `∇α1 = (2d, 0)` and `∇α2 = e_z`:
//! - convergence `V_conv = (−2 α1 d, −Δz)`,
//! - circulation `V_circ = (2 d_y, −2 d_x, 0)` clockwise (negated for ccw),
//! - time-varying `V_tv = ((d·ċ)/ρ²) d`, the radial part of the target's
//!   velocity.
//!
//! `gvf-sum` adds them weighted by G, H, L (Eq. 4); `gvf-normalized` adds their
//! unit vectors, each normalized with its full 3-D length (Eq. 11).

use glam::{DVec2, DVec3};

use super::law::Orbit;
use super::real::{Real, V2};

/// How the three parts are combined.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GvfMode {
    /// Eq. 4: `G V_conv + H V_circ + L V_tv`.
    Sum,
    /// Eq. 11: `G û(V_conv) + H û(V_circ) + L û(V_tv)`.
    Normalized,
}

/// The three raw parts at one point (horizontal components, plus the
/// convergence part's vertical one, which the normalized mode needs).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Parts<T> {
    pub conv_h: V2<T>,
    pub conv_z: T,
    pub circ: V2<T>,
    pub tv: V2<T>,
}

#[inline(always)]
pub(crate) fn parts<T: Real>(d: V2<T>, r2: T, dz: T, ccw_sign: T, cdot: V2<T>) -> Parts<T> {
    let rho2 = d.length_squared();
    let alpha1 = rho2 - r2;
    let conv_h = d.scale(-(T::TWO * alpha1));
    // Clockwise: ∇α1 × ∇α2 = (2 d_y, −2 d_x); counter-clockwise its negative.
    let two_s = T::TWO * ccw_sign;
    let circ = V2::new(-(two_s * d.y), two_s * d.x);
    let tv = d.scale(d.dot(cdot) / rho2).keep_if(rho2 > T::ZERO);
    Parts {
        conv_h,
        conv_z: -dz,
        circ,
        tv,
    }
}

/// The weighted parts as the chosen mode adds them: `[conv, circ, tv]`.
#[inline(always)]
pub(crate) fn weighted<T: Real>(p: &Parts<T>, mode: GvfMode, g: T, h: T, l: T) -> [V2<T>; 3] {
    match mode {
        GvfMode::Sum => [p.conv_h.scale(g), p.circ.scale(h), p.tv.scale(l)],
        GvfMode::Normalized => {
            // û of the 3-D convergence vector, horizontal part only.
            let n2 = p.conv_h.length_squared() + p.conv_z * p.conv_z;
            let conv = p
                .conv_h
                .scale(g / n2.sqrt())
                .keep_if((n2 > T::ZERO) & n2.is_finite());
            [
                conv,
                p.circ.normalize_or_zero().scale(h),
                p.tv.normalize_or_zero().scale(l),
            ]
        }
    }
}

/// The whole `gvf-sum` horizontal vector, fused (maths §2.5): `V_conv` and `V_tv` are both
/// along `d`, so `G V_conv + L V_tv = (−2Gα1 + L(d·ċ)/ρ²) d`, plus
/// `H V_circ`. The same value as adding [`weighted`]'s parts (up to rounding),
/// in a third of the operations: this is the hot path of the batch
/// evaluator and of the simulation.
///
/// `k_conv = −2G`, `k_circ = 2H·(+1 ccw, −1 cw)`, `l_cdot = L ċ`.
#[inline(always)]
pub(crate) fn sum_fused<T: Real>(d: V2<T>, r2: T, k_conv: T, k_circ: T, l_cdot: V2<T>) -> V2<T> {
    let rho2 = d.length_squared();
    // At d = 0 the numerator is 0 too, so the guard changes nothing else.
    let radial = (rho2 - r2) * k_conv + d.dot(l_cdot) / rho2.max(T::MIN_POSITIVE);
    V2::new(d.x * radial - k_circ * d.y, d.y * radial + k_circ * d.x).finite_or_zero()
}

/// `V_conv = −(α1 ∇α1 + α2 ∇α2)` at `d = p − c`, as a 3-D vector.
pub fn convergence(d: DVec2, standoff_radius: f64, plane_offset: f64) -> DVec3 {
    let p = parts(
        V2::from_glam(d),
        standoff_radius * standoff_radius,
        plane_offset,
        -1.0,
        V2::ZERO,
    );
    finite3(DVec3::new(p.conv_h.x, p.conv_h.y, p.conv_z))
}

/// `V_circ = ±∇α1 × ∇α2` at `d = p − c` (sign by the orbit direction).
pub fn circulation(d: DVec2, orbit: Orbit) -> DVec3 {
    let p = parts(V2::from_glam(d), 0.0, 0.0, orbit.ccw_sign(), V2::ZERO);
    finite3(DVec3::new(p.circ.x, p.circ.y, 0.0))
}

/// `V_tv = −M⁻¹ a = ((d·ċ)/ρ²) d` at `d = p − c`; zero at `d = 0`.
pub fn time_varying(d: DVec2, target_velocity: DVec2) -> DVec3 {
    let p = parts(
        V2::from_glam(d),
        0.0,
        0.0,
        -1.0,
        V2::from_glam(target_velocity),
    );
    finite3(DVec3::new(p.tv.x, p.tv.y, 0.0))
}

/// `∂α1/∂t = −2 d·ċ` at a fixed point.
pub fn alpha1_time_derivative(d: DVec2, target_velocity: DVec2) -> f64 {
    -2.0 * d.dot(target_velocity)
}

fn finite3(v: DVec3) -> DVec3 {
    if v.is_finite() { v } else { DVec3::ZERO }
}
