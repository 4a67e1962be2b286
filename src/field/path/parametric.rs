//! The singularity-free guiding vector field for parametric paths (Yao, de
//! Marina, Lin & Cao, IEEE T-RO 2021; Paparazzi's `gvf_parametric`; maths
//! §10.6).
//!
//! The path is `F(η) = f(sβη)` in the path frame, `η` a virtual coordinate
//! the guidance carries, `s = +1` for `ccw` (η increasing along `f`) and
//! `−1` for `cw` (`F(−η)`): `F′ = sβ f′`, `F″ = β² f″`. With
//! `φ_i = d'_i − F_i(η)`,
//! `χ = (F1′ − k1φ1, F2′ − k2φ2, 1 + k1φ1F1′ + k2φ2F2′)`,
//! `χ_h = R(ψ)(χ1, χ2)`; the law's vector is `v û(χ_h) + c` (`c = ċ − w`),
//! and `η̇ = u χ3 / max(|χ_h|, 1e-3 |χ|)`.

use glam::DVec2;

use super::shapes::Param;
use super::{Path, ShapeError};
use crate::field::law::{FieldConfig, Part, TargetState, repulsion_sum};
use crate::field::obstacle::Obstacle;
use crate::field::real::V2;

/// The gains of `gvf-parametric`: `[guidance] k1`, `k2`, `beta`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParametricGains {
    /// Convergence gain along x' (`k1`).
    pub k1: f64,
    /// Convergence gain along y' (`k2`).
    pub k2: f64,
    /// Parameter scale `β`: `F(η) = f(βη)`.
    pub beta: f64,
}

impl Default for ParametricGains {
    fn default() -> Self {
        Self {
            k1: 1.0,
            k2: 1.0,
            beta: 1.0,
        }
    }
}

impl ParametricGains {
    /// Each gain must be finite and > 0; the error names it (`k1`, `k2`,
    /// `beta`).
    pub fn validate(&self) -> Result<(), ShapeError> {
        for (key, v) in [("k1", self.k1), ("k2", self.k2), ("beta", self.beta)] {
            if !(v.is_finite() && v > 0.0) {
                return Err(ShapeError {
                    key,
                    value: v,
                    reason: "must be a finite number > 0",
                });
            }
        }
        Ok(())
    }
}

/// `χ` at one point and `η`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Chi {
    /// `χ_h = R(ψ)(χ1, χ2)`, world axes.
    pub h: DVec2,
    /// `χ3`.
    pub z: f64,
}

impl Chi {
    /// `|χ|`, the 3-D length.
    pub fn norm(&self) -> f64 {
        (self.h.length_squared() + self.z * self.z).sqrt()
    }
}

/// The field's constants at one instant for one parametric path (f64: the
/// simulation's type; pictures cast).
#[derive(Clone, Copy, Debug)]
pub struct ParametricField<'a> {
    param: Param,
    path: &'a Path,
    gains: ParametricGains,
    /// `s`: +1 ccw, −1 cw.
    dir: f64,
    center: DVec2,
    c_rel: DVec2,
    speed: f64,
    obstacles: &'a [Obstacle],
}

impl<'a> ParametricField<'a> {
    /// The field of `path` with `gains`, `config`'s orbit, airspeed, wind
    /// and obstacles, at the target's state; `None` when the path has no
    /// parametric form.
    pub fn new(
        path: &'a Path,
        config: &'a FieldConfig,
        gains: ParametricGains,
        target: &TargetState,
    ) -> Option<Self> {
        Some(Self {
            param: Param::new(path.shape())?,
            path,
            gains,
            dir: config.guidance.orbit.ccw_sign::<f64>(),
            center: target.position,
            c_rel: target.velocity - config.wind,
            speed: config.vehicle_speed,
            obstacles: &config.obstacles,
        })
    }

    /// `f`'s parameter at `η`: `w = sβη`.
    pub fn w_of_eta(&self, eta: f64) -> f64 {
        self.dir * self.gains.beta * eta
    }

    /// `η` at `f`'s parameter `w` (the inverse of [`Self::w_of_eta`]); with
    /// [`super::PathGeometry::closest_param`] it gives the initial `η` and
    /// the `η` a picture evaluates each point with.
    pub fn eta_of_w(&self, w: f64) -> f64 {
        w / (self.dir * self.gains.beta)
    }

    /// `F(η), F′(η), F″(η)` in the path frame.
    pub fn curve(&self, eta: f64) -> (DVec2, DVec2, DVec2) {
        let b = self.gains.beta;
        let (f, f1, f2) = self.param.eval(self.w_of_eta(eta));
        (f, f1 * (self.dir * b), f2 * (b * b))
    }

    /// `χ` at the world point `p` and `η`.
    pub fn chi(&self, p: DVec2, eta: f64) -> Chi {
        let q = self.path.to_path_frame(p - self.center);
        let (f, f1, _) = self.curve(eta);
        let (k1, k2) = (self.gains.k1, self.gains.k2);
        let (phi1, phi2) = (q.x - f.x, q.y - f.y);
        let local = DVec2::new(f1.x - k1 * phi1, f1.y - k2 * phi2);
        Chi {
            h: self.path.from_path_frame(local),
            z: 1.0 + k1 * phi1 * f1.x + k2 * phi2 * f1.y,
        }
    }

    /// The law's vector `v û(χ_h) + c` at `p` and `η` (finite; `c` alone
    /// where `χ_h = 0`).
    pub fn law_vector(&self, p: DVec2, eta: f64) -> DVec2 {
        let chi = self.chi(p, eta);
        let v = chi.h.normalize_or_zero() * self.speed + self.c_rel;
        if v.is_finite() { v } else { DVec2::ZERO }
    }

    /// One part at `p` and `η`: `law`, `total` (`û(law) + Σ W·P·û(repulsion)`)
    /// or `repulsion`; `None` for the GVF-only parts.
    pub fn part(&self, part: Part, p: DVec2, eta: f64) -> Option<DVec2> {
        let rep = || repulsion_sum(self.obstacles, V2::from_glam(p)).to_glam();
        match part {
            Part::Law => Some(self.law_vector(p, eta)),
            Part::Total => {
                let t = self.law_vector(p, eta).normalize_or_zero() + rep();
                Some(if t.is_finite() { t } else { DVec2::ZERO })
            }
            Part::Repulsion => Some(rep()),
            Part::Convergence | Part::Circulation | Part::TimeVarying => None,
        }
    }

    /// `η̇ = u χ3 / max(|χ_h|, 1e-3 |χ|)`, `u` the speed relative to the
    /// path, `|v ê(θ) + w − ċ|`; the guard only stops the division (`χ`
    /// never vanishes: where `χ_h = 0`, `χ3 = 1 + |F′|²`-like terms > 0).
    pub fn eta_rate(&self, p: DVec2, eta: f64, u: f64) -> f64 {
        let chi = self.chi(p, eta);
        let den = chi.h.length().max(1e-3 * chi.norm());
        let r = u * chi.z / den;
        if r.is_finite() { r } else { 0.0 }
    }

    /// One step of the virtual coordinate: `η + η̇ dt`, with `χ` at `(p, η)`.
    pub fn step_eta(&self, p: DVec2, eta: f64, u: f64, dt: f64) -> f64 {
        eta + self.eta_rate(p, eta, u) * dt
    }
}
