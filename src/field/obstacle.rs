//! Repulsive obstacle fields (paper §VIII.A, Eq. 20–22; maths §4).
//!
//! An obstacle pushes with the inverted convergence field of a tiny circle
//! (radius `r_o`) around its centre, as a unit vector, weighted by `W` and an
//! activation `P(ρ_o)` that falls from 1 at the centre to 0 beyond the
//! keep-out radius `R`. There is no cut-off and no guarantee of clearance.

use glam::DVec2;

use super::real::{Real, V2};

/// How the activation falls off with the distance `ρ_o` to the centre
/// (maths §4.2).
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
pub enum Activation {
    /// `P = ½ (1 + tanh(π − 2π ρ_o/R))`: Eq. 20 read with the normalized
    /// depth `1 − ρ_o/R` and without its leading factor `R`. `P(R/2) = ½`.
    #[default]
    Paper,
    /// `P = ½ (1 − tanh(6 ρ_o/R − 4))`: the seed authors' `hyper` decay.
    /// `P(2R/3) = ½`.
    SeedCode,
}

impl crate::choice::Choice for Activation {}

impl Activation {
    /// `P(ρ_o)` for keep-out radius `radius`.
    pub fn eval(self, rho_o: f64, radius: f64) -> f64 {
        activation(self, rho_o, radius)
    }

    /// The distance, as a fraction of `R`, at which `P = ½` (the faint ring
    /// the renderer draws).
    pub fn half_radius_fraction(self) -> f64 {
        match self {
            Self::Paper => 0.5,
            Self::SeedCode => 2.0 / 3.0,
        }
    }
}

/// `½(1 ± tanh x)` written as the logistic `1 / (1 + e^{∓2x})`: the same
/// value, but without the cancellation `1 − tanh x` suffers in the far tail
/// (in f32 it would round to exactly zero a few radii out).
#[inline(always)]
pub(crate) fn activation<T: Real>(shape: Activation, rho_o: T, radius: T) -> T {
    let s = rho_o / radius;
    let exponent = match shape {
        // ½(1 + tanh(π − 2πs)) = 1 / (1 + e^{2π(2s − 1)})
        Activation::Paper => T::TWO * T::PI * (T::TWO * s - T::ONE),
        // ½(1 − tanh(6s − 4)) = 1 / (1 + e^{12s − 8})
        Activation::SeedCode => T::from_f64(12.0) * s - T::from_f64(8.0),
    };
    T::ONE / (T::ONE + exponent.exp())
}

/// One circular obstacle (`[[obstacles]]`).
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
#[fields(rules = Obstacle::check_rules)]
pub struct Obstacle {
    /// Centre o in world coordinates.
    #[field(unit("length"))]
    pub center: DVec2,
    /// Keep-out radius R (drawn, and used by the clearance metric).
    #[field(
        unit("length"),
        rule(Positive),
        slider("obstacle radius R", 0.1, 100.0, true)
    )]
    pub radius: f64,
    /// Weight W of the repulsion in Eq. 22.
    #[serde(default = "crate::decl::one")]
    #[field(rule(NonNegative), slider("obstacle weight W", 0.0, 200.0, false))]
    pub weight: f64,
    /// Radius r_o of the tiny inverted circle, less than R; the field flips inside it.
    #[serde(default = "Obstacle::default_inner_radius")]
    #[field(unit("length"), rule(Positive))]
    pub inner_radius: f64,
    /// Activation shape (maths §4.2).
    #[serde(default)]
    pub activation: Activation,
}

impl Obstacle {
    fn check_rules(&self, at: &crate::decl::At) -> Result<(), crate::decl::Invalid> {
        if self.inner_radius >= self.radius {
            return Err(crate::decl::Invalid::new(
                at.key("inner_radius"),
                crate::decl::fmt_num(self.inner_radius),
                format!(
                    "must be smaller than the obstacle's radius {}",
                    crate::decl::fmt_num(self.radius)
                ),
            ));
        }
        Ok(())
    }

    fn default_inner_radius() -> f64 {
        Self::DEFAULT_INNER_RADIUS
    }
}

impl Obstacle {
    /// Default inner radius `r_o` (the paper's 0.01).
    pub const DEFAULT_INNER_RADIUS: f64 = 0.01;

    /// `û((|d_o|² − r_o²) d_o)` with `d_o = p − o`: away from `o` outside `r_o`.
    pub fn repulsion_direction(&self, p: DVec2) -> DVec2 {
        repulsion_dir(
            V2::from_glam(p - self.center),
            self.inner_radius * self.inner_radius,
        )
        .to_glam()
    }

    /// `W · P(ρ_o) · û(repulsion)` at `p`.
    pub fn repulsion(&self, p: DVec2) -> DVec2 {
        repulsion(self, V2::from_glam(p)).to_glam()
    }
}

#[inline(always)]
pub(crate) fn repulsion_dir<T: Real>(d_o: V2<T>, ro2: T) -> V2<T> {
    d_o.scale(d_o.length_squared() - ro2).normalize_or_zero()
}

#[inline(always)]
pub(crate) fn repulsion<T: Real>(o: &Obstacle, p: V2<T>) -> V2<T> {
    let c = V2::new(T::from_f64(o.center.x), T::from_f64(o.center.y));
    let d_o = p.sub(c);
    let r = T::from_f64(o.radius);
    let ri = T::from_f64(o.inner_radius);
    let rho = d_o.length_squared().sqrt();
    let w = T::from_f64(o.weight) * activation(o.activation, rho, r);
    repulsion_dir(d_o, ri * ri).scale(w).finite_or_zero()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn activation_values_match_spec() {
        let r = 5.0;
        // (value, decimals printed in maths §4.3) at ρ_o = 0, R/2, 2R/3, R.
        let table = [
            (
                Activation::Paper,
                [(0.998, 3), (0.5, 1), (0.110, 3), (0.0019, 4)],
            ),
            (
                Activation::SeedCode,
                [(0.9997, 4), (0.881, 3), (0.5, 1), (0.018, 3)],
            ),
        ];
        for (shape, want) in table {
            for (rho, (w, decimals)) in [0.0, r / 2.0, 2.0 * r / 3.0, r].into_iter().zip(want) {
                let got = shape.eval(rho, r);
                let tol = 0.5 * 10f64.powi(-decimals);
                assert!(
                    (got - w).abs() <= tol,
                    "{shape:?} P({rho}) = {got}, maths §4.2 {w}"
                );
            }
            let half = shape.eval(shape.half_radius_fraction() * r, r);
            assert!((half - 0.5).abs() < 1e-12, "{shape:?} half at {half}");
        }
    }

    #[test]
    fn repulsion_points_away_outside_inner_radius() {
        let o = Obstacle {
            center: DVec2::new(3.0, -2.0),
            radius: 5.0,
            weight: 2.0,
            inner_radius: 0.5,
            activation: Activation::Paper,
        };
        for p in [
            DVec2::new(4.0, -2.0),
            DVec2::new(3.0, 1.0),
            DVec2::new(-1.0, -5.0),
        ] {
            let r = o.repulsion_direction(p);
            assert!((r - (p - o.center).normalize_or_zero()).length() < 1e-12);
        }
        // Inside the inner radius the inverted field flips.
        let inside = DVec2::new(3.2, -2.0);
        assert!(o.repulsion_direction(inside).x < 0.0);
        // At the centre and on the inner circle: zero, never NaN.
        assert_eq!(o.repulsion(o.center), DVec2::ZERO);
        assert_eq!(o.repulsion(DVec2::new(3.5, -2.0)), DVec2::ZERO);
    }

    #[test]
    fn logistic_form_equals_the_tanh_form() {
        for i in 0..=400 {
            let s = i as f64 / 100.0;
            let paper =
                0.5 * (1.0 + (std::f64::consts::PI - 2.0 * std::f64::consts::PI * s).tanh());
            let seed = 0.5 * (1.0 - (6.0 * s - 4.0).tanh());
            for (shape, want) in [(Activation::Paper, paper), (Activation::SeedCode, seed)] {
                let got = shape.eval(s, 1.0);
                assert!(
                    (got - want).abs() <= 1e-15,
                    "{shape:?} at {s}: {got} vs {want}"
                );
            }
        }
        // The far tail stays positive in f32 instead of rounding to zero.
        assert!(activation(Activation::SeedCode, 3.0f32, 1.0) > 0.0);
    }
}
