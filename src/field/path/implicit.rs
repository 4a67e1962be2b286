//! The Gonçalves field for any implicit path (maths §10.5): §2's three
//! parts with `α1 = φ`,
//! `V_conv = (−φ∇φ, −Δz)`, `V_circ = s(−∂yφ, ∂xφ)` (`s = +1` ccw, `−1`
//! cw), `V_tv = ((∇φ·ċ)/|∇φ|²)∇φ` (0 where `∇φ = 0`), combined by
//! `gvf-sum` (fused: `(−Gφ + (∇φ·Lċ)/|∇φ|²)∇φ + H V_circ`) or
//! `gvf-normalized`.
//!
//! The circle takes exactly the circle code's path ([`gvf::parts`],
//! [`gvf::sum_fused`], with `r²` and `d`, no rotation), so its results are
//! the circle code's to the bit.

use glam::DVec2;

use super::Path;
use super::float::PathFloat;
use super::shapes::{Grad, Implicit};
use crate::field::gvf::{self, GvfMode, Parts};
use crate::field::law::{FieldConfig, GuidanceLaw, LawSample, Part, TargetState, repulsion_sum};
use crate::field::obstacle::Obstacle;
use crate::field::real::V2;

/// An implicit field's output at one point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ImplicitSample {
    /// The vector (finite; zero where it has no direction or where φ is
    /// not finite).
    pub vector: DVec2,
    /// φ and ∇φ were finite here (a typed φ may not be: then the field is
    /// zero, and a warning counts such points).
    pub phi_finite: bool,
}

/// The field's constants at one instant for one implicit path, in the
/// evaluation's float type (built per step, like the circle code's).
#[derive(Clone, Copy, Debug)]
pub struct ImplicitField<'a, T> {
    pub(crate) shape: Implicit<'a, T>,
    circle: bool,
    center: V2<T>,
    cos: T,
    sin: T,
    cdot: V2<T>,
    dz: T,
    ccw_sign: T,
    g: T,
    h: T,
    l: T,
    /// The circle's `r²` and its folded gvf-sum weights (as the circle
    /// code folds them: `−2G`, `2Hs`, `Lċ`).
    r2: T,
    k_conv: T,
    k_circ: T,
    l_cdot: V2<T>,
    /// Any other shape's: `−G` and `Hs`.
    neg_g: T,
    hs: T,
    pub(crate) obstacles: &'a [Obstacle],
    /// The guidance parameters, for the scheduled gains (maths §13.2).
    params: &'a crate::field::GuidanceParams,
    /// The target's velocity in f64 (`L ċ` is folded in f64).
    velocity: DVec2,
}

impl<'a, T: PathFloat> ImplicitField<'a, T> {
    /// The field of `path` with `config`'s gains (`G, H, L`, `Δz`, orbit)
    /// and obstacles at the target's current state; `None` when the path
    /// has no implicit form (lissajous, trefoil). The circle's radius is
    /// the path's (`config.guidance.standoff_radius` is not read).
    pub fn new(path: &'a Path, config: &'a FieldConfig, target: &TargetState) -> Option<Self> {
        let shape = Implicit::new(path.shape())?;
        let f = T::from_f64;
        let gp = &config.guidance;
        let (cos, sin) = path.cos_sin();
        let r = match path.shape() {
            super::Shape::Circle { r } => *r,
            _ => 0.0,
        };
        let s = gp.orbit.ccw_sign::<f64>();
        Some(Self {
            shape,
            circle: matches!(path.shape(), super::Shape::Circle { .. }),
            center: V2::new(f(target.position.x), f(target.position.y)),
            cos: f(cos),
            sin: f(sin),
            cdot: V2::new(f(target.velocity.x), f(target.velocity.y)),
            dz: f(gp.plane_offset),
            ccw_sign: gp.orbit.ccw_sign(),
            g: f(gp.g),
            h: f(gp.h),
            l: f(gp.l),
            r2: f(r * r),
            k_conv: f(-2.0 * gp.g),
            k_circ: f(2.0 * gp.h * s),
            l_cdot: V2::new(f(gp.l * target.velocity.x), f(gp.l * target.velocity.y)),
            neg_g: f(-gp.g),
            hs: f(gp.h * s),
            obstacles: &config.obstacles,
            params: gp,
            velocity: target.velocity,
        })
    }

    /// With scheduled gains: the field with the gains at the distance
    /// `|e|` of maths §13.2 at `p`, folded as [`ImplicitField::new`] folds
    /// the constant ones (the same operations: the same bits). `None`: no
    /// schedule.
    #[inline]
    pub(crate) fn scheduled_at(&self, p: V2<T>, pg: Grad<T>) -> Option<Self> {
        if !self.params.is_scheduled() {
            return None;
        }
        let e = crate::field::law::abs(self.distance_estimate_at(p, pg)).to_f64();
        let [g, h, l] = self.params.gains_at(e);
        let f = T::from_f64;
        let s = self.params.orbit.ccw_sign::<f64>();
        Some(Self {
            g: f(g),
            h: f(h),
            l: f(l),
            k_conv: f(-2.0 * g),
            k_circ: f(2.0 * h * s),
            l_cdot: V2::new(f(l * self.velocity.x), f(l * self.velocity.y)),
            neg_g: f(-g),
            hs: f(h * s),
            ..*self
        })
    }

    /// Whether this is the circle (which keeps the circle code's
    /// arithmetic).
    pub fn is_circle(&self) -> bool {
        self.circle
    }

    /// `d' = R(−ψ)(p − c)`.
    #[inline(always)]
    pub(crate) fn local(&self, p: V2<T>) -> V2<T> {
        let d = p.sub(self.center);
        V2::new(
            self.cos * d.x + self.sin * d.y,
            self.cos * d.y - self.sin * d.x,
        )
    }

    /// `R(ψ) v`.
    #[inline(always)]
    fn world(&self, v: V2<T>) -> V2<T> {
        V2::new(
            self.cos * v.x - self.sin * v.y,
            self.sin * v.x + self.cos * v.y,
        )
    }

    /// φ and the world-frame ∇φ from the path-frame `(φ, ∇_{d'}φ)`, and
    /// whether they are finite.
    #[inline(always)]
    fn grad_world(&self, pg: Grad<T>) -> (T, V2<T>, bool) {
        let (phi, gx, gy) = pg;
        let g = self.world(V2::new(gx, gy));
        let ok = T::ZERO * phi + T::ZERO * g.x + T::ZERO * g.y == T::ZERO;
        (phi, g, ok)
    }

    /// The three raw parts from φ and the world gradient.
    #[inline(always)]
    fn parts_of(&self, phi: T, g: V2<T>) -> Parts<T> {
        let g2 = g.length_squared();
        let s = self.ccw_sign;
        Parts {
            conv_h: g.scale(-phi),
            conv_z: -self.dz,
            circ: V2::new(-(s * g.y), s * g.x),
            tv: g.scale(g.dot(self.cdot) / g2).keep_if(g2 > T::ZERO),
        }
    }

    #[inline(always)]
    fn circle_d(&self, p: V2<T>) -> V2<T> {
        p.sub(self.center)
    }

    /// The weighted parts `[conv, circ, tv]` at `p`, given the path-frame
    /// `(φ, ∇φ)` there (ignored for the circle).
    #[inline(always)]
    pub(crate) fn weighted_at(&self, mode: GvfMode, p: V2<T>, pg: Grad<T>) -> ([V2<T>; 3], bool) {
        if self.circle {
            let d = self.circle_d(p);
            let parts = gvf::parts(d, self.r2, self.dz, self.ccw_sign, self.cdot);
            return (gvf::weighted(&parts, mode, self.g, self.h, self.l), true);
        }
        let (phi, g, ok) = self.grad_world(pg);
        let parts = self.parts_of(phi, g);
        let w = gvf::weighted(&parts, mode, self.g, self.h, self.l);
        if ok {
            (w, true)
        } else {
            ([V2::ZERO; 3], false)
        }
    }

    /// The law's vector at `p` given the path-frame `(φ, ∇φ)` there.
    #[inline(always)]
    pub(crate) fn law_at(&self, mode: GvfMode, p: V2<T>, pg: Grad<T>) -> (V2<T>, bool) {
        match mode {
            GvfMode::Sum => {
                if self.circle {
                    let d = self.circle_d(p);
                    let v = gvf::sum_fused(d, self.r2, self.k_conv, self.k_circ, self.l_cdot);
                    return (v, true);
                }
                let (phi, g, ok) = self.grad_world(pg);
                let g2 = g.length_squared();
                // At ∇φ = 0 the numerator is 0 too, so the floor changes
                // nothing else.
                let radial = phi * self.neg_g + g.dot(self.l_cdot) / g2.max(T::MIN_POSITIVE);
                let v = V2::new(g.x * radial - self.hs * g.y, g.y * radial + self.hs * g.x)
                    .finite_or_zero();
                (v.keep_if(ok), ok)
            }
            GvfMode::Normalized => {
                let ([a, b, c], ok) = self.weighted_at(mode, p, pg);
                (a.add(b).add(c).finite_or_zero(), ok)
            }
        }
    }

    /// Any part at `p` given the path-frame `(φ, ∇φ)` there (`obstacles`
    /// passed in, so a batch with none can say so at compile time).
    #[inline(always)]
    pub(crate) fn eval_at(
        &self,
        mode: GvfMode,
        part: Part,
        obstacles: &[Obstacle],
        p: V2<T>,
        pg: Grad<T>,
    ) -> (V2<T>, bool) {
        match part {
            Part::Law => self.law_at(mode, p, pg),
            Part::Total => {
                let (v, ok) = self.law_at(mode, p, pg);
                (
                    v.normalize_or_zero()
                        .add(repulsion_sum(obstacles, p))
                        .finite_or_zero(),
                    ok,
                )
            }
            Part::Repulsion => (repulsion_sum(obstacles, p), true),
            Part::Convergence | Part::Circulation | Part::TimeVarying => {
                let i = match part {
                    Part::Convergence => 0,
                    Part::Circulation => 1,
                    _ => 2,
                };
                let (w, ok) = self.weighted_at(mode, p, pg);
                (w[i].finite_or_zero(), ok)
            }
        }
    }

    /// The distance estimate of maths §13.1 at `p`: `ρ − r` on the circle,
    /// `φ/|∇φ|` elsewhere (NaN where ∇φ = 0 or φ is not finite).
    #[inline(always)]
    pub(crate) fn distance_estimate_at(&self, p: V2<T>, pg: Grad<T>) -> T {
        if self.circle {
            return self.circle_d(p).length_squared().sqrt() - self.r2.sqrt();
        }
        let (phi, g, _) = self.grad_world(pg);
        let n = g.length_squared().sqrt();
        if n > T::ZERO {
            phi / n
        } else {
            T::from_f64(f64::NAN)
        }
    }

    /// gvf-blend's vector at `p` (maths §13.1), given the path-frame
    /// `(φ, ∇φ)` there.
    #[inline(always)]
    pub(crate) fn blend_at(&self, p: V2<T>, pg: Grad<T>, e_in: T, e_out: T) -> (V2<T>, bool) {
        let (v_sum, ok) = self.law_at(GvfMode::Sum, p, pg);
        let (v_norm, _) = self.law_at(GvfMode::Normalized, p, pg);
        let e = crate::field::law::abs(self.distance_estimate_at(p, pg));
        let v = crate::field::law::blend(v_sum, v_norm, e, e_in, e_out);
        (v.keep_if(ok), ok)
    }

    /// The path-frame `(φ, ∇φ)` at `p` (one point; the batch evaluates a
    /// typed φ a block at a time).
    #[inline(always)]
    pub(crate) fn phi_at(&self, p: V2<T>) -> Grad<T> {
        if self.circle {
            // Not read by the circle's arithmetic.
            return (T::ZERO, T::ZERO, T::ZERO);
        }
        let q = self.local(p);
        self.shape.phi_grad(q.x, q.y)
    }
}

impl ImplicitField<'_, f64> {
    /// The distance estimate of maths §13.1 at the world point `p`.
    pub fn distance_estimate(&self, p: DVec2) -> f64 {
        let p = V2::from_glam(p);
        self.distance_estimate_at(p, self.phi_at(p))
    }

    /// gvf-blend's vector at `p` (maths §13.1).
    pub fn blend(&self, p: DVec2, e_in: f64, e_out: f64) -> ImplicitSample {
        let p = V2::from_glam(p);
        let pg = self.phi_at(p);
        let (v, ok) = match self.scheduled_at(p, pg) {
            Some(me) => me.blend_at(p, pg, e_in, e_out),
            None => self.blend_at(p, pg, e_in, e_out),
        };
        ImplicitSample {
            vector: v.to_glam(),
            phi_finite: ok,
        }
    }

    /// φ and its world-frame gradient at the world point `p`.
    pub fn phi_grad(&self, p: DVec2) -> (f64, DVec2) {
        let q = if self.circle {
            self.circle_d(V2::from_glam(p))
        } else {
            self.local(V2::from_glam(p))
        };
        let (phi, gx, gy) = self.shape.phi_grad(q.x, q.y);
        if self.circle {
            (phi, DVec2::new(gx, gy))
        } else {
            (phi, self.world(V2::new(gx, gy)).to_glam())
        }
    }

    /// The law's vector (`gvf-sum` or `gvf-normalized`) at `p` (with
    /// scheduled gains, at `p`'s gains).
    pub fn law(&self, mode: GvfMode, p: DVec2) -> ImplicitSample {
        let p = V2::from_glam(p);
        let pg = self.phi_at(p);
        let (v, ok) = match self.scheduled_at(p, pg) {
            Some(me) => me.law_at(mode, p, pg),
            None => self.law_at(mode, p, pg),
        };
        ImplicitSample {
            vector: v.to_glam(),
            phi_finite: ok,
        }
    }

    /// One part of the law at `p` (see [`Part`]).
    pub fn part(&self, mode: GvfMode, part: Part, p: DVec2) -> ImplicitSample {
        let p = V2::from_glam(p);
        let pg = self.phi_at(p);
        let (v, ok) = match self.scheduled_at(p, pg) {
            Some(me) => me.eval_at(mode, part, self.obstacles, p, pg),
            None => self.eval_at(mode, part, self.obstacles, p, pg),
        };
        ImplicitSample {
            vector: v.to_glam(),
            phi_finite: ok,
        }
    }

    /// `∂φ/∂t = −∇φ·ċ` at a fixed point `p` (the path moves with the target).
    pub fn phi_time_derivative(&self, p: DVec2) -> f64 {
        let (_, g) = self.phi_grad(p);
        -g.dot(DVec2::new(self.cdot.x, self.cdot.y))
    }
}

/// `gvf-sum` or `gvf-normalized` on a path, as a [`GuidanceLaw`]: what the
/// world's per-step code can fly beside the built-in laws (on a circle path
/// it is [`crate::field::BuiltinLaw`]'s GVF to the bit). Where a typed φ is
/// not finite the vector is zero (hold heading); [`ImplicitField::law`]
/// says so, for counting.
#[derive(Clone, Debug, PartialEq)]
pub struct PathGvfLaw {
    /// The path.
    pub path: Path,
    /// `Sum` (`gvf-sum`) or `Normalized` (`gvf-normalized`).
    pub mode: GvfMode,
}

impl GuidanceLaw for PathGvfLaw {
    fn name(&self) -> &str {
        match self.mode {
            GvfMode::Sum => "gvf-sum",
            GvfMode::Normalized => "gvf-normalized",
        }
    }

    fn law_vector(&self, config: &FieldConfig, target: &TargetState, p: DVec2) -> LawSample {
        let vector = ImplicitField::<f64>::new(&self.path, config, target)
            .map_or(DVec2::ZERO, |f| f.law(self.mode, p).vector);
        LawSample {
            vector,
            exact_fallback: false,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::field::law::{GuidanceParams, LawKind, Orbit, Prepared};

    /// The circle path and the circle code give the same bits for every
    /// law, part and point, in f64 and f32.
    #[test]
    fn circle_is_the_circle_code_bitwise() {
        for orbit in [Orbit::Cw, Orbit::Ccw] {
            let config = FieldConfig {
                guidance: GuidanceParams {
                    standoff_radius: Some(4.285714285714286),
                    g: 1.3,
                    h: 0.7,
                    l: 0.9,
                    plane_offset: 1.0,
                    orbit,
                    ..Default::default()
                },
                vehicle_speed: 1.0,
                ..Default::default()
            };
            let target = TargetState {
                position: DVec2::new(1.5, -2.0),
                velocity: DVec2::new(0.2, 0.1),
            };
            let path =
                Path::circle(config.guidance.standoff_radius.expect("a radius")).expect("valid");
            let prep = Prepared::<f64>::new(&config, &target);
            let field = ImplicitField::<f64>::new(&path, &config, &target).expect("implicit");
            let prep32 = Prepared::<f32>::new(&config, &target);
            let field32 = ImplicitField::<f32>::new(&path, &config, &target).expect("implicit");
            for i in 0..400 {
                let a = i as f64 * 0.731;
                let rho = 0.01 + 0.05 * i as f64;
                let p = V2::new(1.5 + rho * a.cos(), -2.0 + rho * a.sin());
                let p32 = V2::new(p.x as f32, p.y as f32);
                for (law, mode) in [
                    (LawKind::GvfSum, GvfMode::Sum),
                    (LawKind::GvfNormalized, GvfMode::Normalized),
                ] {
                    for &part in <Part as crate::choice::Choice>::ALL {
                        let want = prep.eval(law, part, &[], p);
                        let (got, _) = field.eval_at(mode, part, &[], p, field.phi_at(p));
                        assert_eq!(
                            (want.x.to_bits(), want.y.to_bits()),
                            (got.x.to_bits(), got.y.to_bits()),
                            "{law:?} {part:?} at {p:?}"
                        );
                        let want = prep32.eval(law, part, &[], p32);
                        let (got, _) = field32.eval_at(mode, part, &[], p32, field32.phi_at(p32));
                        assert_eq!(
                            (want.x.to_bits(), want.y.to_bits()),
                            (got.x.to_bits(), got.y.to_bits()),
                            "f32 {law:?} {part:?}"
                        );
                    }
                }
            }
        }
    }
}
