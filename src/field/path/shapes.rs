//! The built-in shapes in closed form (maths §10.2–10.3): implicit `φ` with
//! its gradient (generic, for the fields) and Hessian (f64, for the
//! geometry), and parametric `f(w)` with `f′`, `f″`. All in the path frame
//! (`x, y` are the rotated coordinates `x', y'`).

use glam::DVec2;

use super::expr::tape::Tape;
use super::float::PathFloat;

/// `(φ, ∂xφ, ∂yφ)`.
pub(crate) type Grad<T> = (T, T, T);

/// An implicit shape's constants in the evaluation's float type.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Implicit<'a, T> {
    /// `ρ² − r²`.
    Circle { r2: T },
    /// `ab((x/a)² + (y/b)² − 1) = (b/a)x² + (a/b)y² − ab`.
    Ellipse { ka: T, kb: T, ab: T },
    /// `ab(|x/a|ⁿ + |y/b|ⁿ − 1)`.
    Superellipse {
        ia: T,
        ib: T,
        ab: T,
        bn: T,
        an: T,
        nm2: T,
    },
    /// `(((x−a)² + y²)((x+a)² + y²) − b⁴)/b²`.
    Cassini { a: T, b4: T, inv_b2: T },
    /// `x⁴/a² − (x² − y²)`.
    Gerono { inv_a2: T },
    /// `y − offset`.
    Line { offset: T },
    /// A typed expression.
    Expr(&'a Tape),
}

impl<'a, T: PathFloat> Implicit<'a, T> {
    /// The constants of `shape`, or `None` when it has no implicit form.
    pub fn new(shape: &'a super::Shape) -> Option<Self> {
        use super::Shape as S;
        let f = T::from_f64;
        Some(match shape {
            S::Circle { r } => Self::Circle { r2: f(r * r) },
            S::Ellipse { a, b } => Self::Ellipse {
                ka: f(b / a),
                kb: f(a / b),
                ab: f(a * b),
            },
            S::Superellipse { a, b, n } => Self::Superellipse {
                ia: f(1.0 / a),
                ib: f(1.0 / b),
                ab: f(a * b),
                bn: f(b * n),
                an: f(a * n),
                nm2: f(n - 2.0),
            },
            S::Cassini { a, b } => Self::Cassini {
                a: f(*a),
                b4: f(b * b * b * b),
                inv_b2: f(1.0 / (b * b)),
            },
            S::Gerono { a } => Self::Gerono {
                inv_a2: f(1.0 / (a * a)),
            },
            S::Line { offset } => Self::Line { offset: f(*offset) },
            S::Expression(e) => Self::Expr(e.tape()),
            S::Lissajous { .. } | S::Trefoil { .. } => return None,
        })
    }

    /// `(φ, ∇φ)` at `(x, y)` in the path frame.
    #[inline(always)]
    pub fn phi_grad(&self, x: T, y: T) -> Grad<T> {
        let two = T::TWO;
        match *self {
            Self::Circle { r2 } => (x * x + y * y - r2, two * x, two * y),
            Self::Ellipse { ka, kb, ab } => {
                (ka * x * x + kb * y * y - ab, two * ka * x, two * kb * y)
            }
            Self::Superellipse {
                ia,
                ib,
                ab,
                bn,
                an,
                nm2,
            } => {
                let (u, v) = (x * ia, y * ib);
                // |u|ⁿ⁻² is finite at u = 0 for n ≥ 2 (1 for n = 2), so
                // ∂x = b n |u|ⁿ⁻² u needs no sign.
                let (pu, pv) = (u.abs().powf(nm2), v.abs().powf(nm2));
                (
                    ab * (pu * u * u + pv * v * v - T::ONE),
                    bn * pu * u,
                    an * pv * v,
                )
            }
            Self::Cassini { a, b4, inv_b2 } => {
                let (xm, xp, y2) = (x - a, x + a, y * y);
                let p = xm * xm + y2;
                let q = xp * xp + y2;
                (
                    (p * q - b4) * inv_b2,
                    two * (xm * q + xp * p) * inv_b2,
                    two * y * (p + q) * inv_b2,
                )
            }
            Self::Gerono { inv_a2 } => {
                let x2 = x * x;
                (
                    x2 * x2 * inv_a2 - (x2 - y * y),
                    T::from_f64(4.0) * x2 * x * inv_a2 - two * x,
                    two * y,
                )
            }
            Self::Line { offset } => (y - offset, T::ZERO, T::ONE),
            Self::Expr(tape) => {
                let d = tape.eval(x, y);
                (d.v, d.x, d.y)
            }
        }
    }
}

/// `(φ, ∇φ, Hessian [hxx, hxy, hyy])` of an implicit shape in f64.
pub(crate) fn hessian(shape: &super::Shape, x: f64, y: f64) -> Option<(f64, DVec2, [f64; 3])> {
    use super::Shape as S;
    Some(match shape {
        S::Circle { r } => (
            x * x + y * y - r * r,
            DVec2::new(2.0 * x, 2.0 * y),
            [2.0, 0.0, 2.0],
        ),
        S::Ellipse { a, b } => {
            let (ka, kb) = (b / a, a / b);
            (
                ka * x * x + kb * y * y - a * b,
                DVec2::new(2.0 * ka * x, 2.0 * kb * y),
                [2.0 * ka, 0.0, 2.0 * kb],
            )
        }
        S::Superellipse { a, b, n } => {
            let (u, v) = (x / a, y / b);
            let (pu, pv) = (u.abs().powf(n - 2.0), v.abs().powf(n - 2.0));
            (
                a * b * (pu * u * u + pv * v * v - 1.0),
                DVec2::new(b * n * pu * u, a * n * pv * v),
                [b / a * n * (n - 1.0) * pu, 0.0, a / b * n * (n - 1.0) * pv],
            )
        }
        S::Cassini { a, b } => {
            let b2 = b * b;
            let (xm, xp, y2) = (x - a, x + a, y * y);
            let p = xm * xm + y2;
            let q = xp * xp + y2;
            (
                (p * q - b2 * b2) / b2,
                DVec2::new(2.0 * (xm * q + xp * p) / b2, 2.0 * y * (p + q) / b2),
                [
                    (2.0 * (p + q) + 8.0 * (x * x - a * a)) / b2,
                    8.0 * x * y / b2,
                    (2.0 * (p + q) + 8.0 * y2) / b2,
                ],
            )
        }
        S::Gerono { a } => {
            let a2 = a * a;
            (
                x.powi(4) / a2 - (x * x - y * y),
                DVec2::new(4.0 * x.powi(3) / a2 - 2.0 * x, 2.0 * y),
                [12.0 * x * x / a2 - 2.0, 0.0, 2.0],
            )
        }
        S::Line { offset } => (y - offset, DVec2::new(0.0, 1.0), [0.0; 3]),
        S::Expression(e) => {
            let h = e.tape().eval_hessian(x, y);
            (h.v, DVec2::new(h.gx, h.gy), [h.hxx, h.hxy, h.hyy])
        }
        S::Lissajous { .. } | S::Trefoil { .. } => return None,
    })
}

/// A parametric shape `f(w)` (maths §10.3), in f64.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Param {
    /// `(r cos w, r sin w)`.
    Circle { r: f64 },
    /// `(a cos w, b sin w)`.
    Ellipse { a: f64, b: f64 },
    /// `(a cos w, a sin w cos w)`.
    Gerono { a: f64 },
    /// `(ax sin(fx w + δ), ay sin(fy w))`; `period` from `fx/fy = p/q`.
    Lissajous {
        ax: f64,
        ay: f64,
        fx: f64,
        fy: f64,
        phase: f64,
        period: f64,
    },
    /// `(R + r cos(ω2 w))(cos ω1 w, sin ω1 w)`; `period` from `ω2/ω1 = p/q`.
    Trefoil {
        big_r: f64,
        small_r: f64,
        w1: f64,
        w2: f64,
        period: f64,
    },
}

/// `f(w), f′(w), f″(w)`.
pub(crate) type Jet2 = (DVec2, DVec2, DVec2);

impl Param {
    /// The parametric form of `shape`, or `None` when it has none.
    pub fn new(shape: &super::Shape) -> Option<Self> {
        use super::Shape as S;
        Some(match *shape {
            S::Circle { r } => Self::Circle { r },
            S::Ellipse { a, b } => Self::Ellipse { a, b },
            S::Gerono { a } => Self::Gerono { a },
            S::Lissajous {
                ax,
                ay,
                fx,
                fy,
                phase_rad,
            } => {
                let (_, q) = super::ratio(fx, fy)?;
                Self::Lissajous {
                    ax,
                    ay,
                    fx,
                    fy,
                    phase: phase_rad,
                    period: std::f64::consts::TAU * q as f64 / fy,
                }
            }
            S::Trefoil {
                big_r,
                small_r,
                w1,
                w2,
            } => {
                let (_, q) = super::ratio(w2, w1)?;
                Self::Trefoil {
                    big_r,
                    small_r,
                    w1,
                    w2,
                    period: std::f64::consts::TAU * q as f64 / w1,
                }
            }
            S::Superellipse { .. } | S::Cassini { .. } | S::Line { .. } | S::Expression(_) => {
                return None;
            }
        })
    }

    /// One traversal of the closed curve, in `w`.
    pub fn period(&self) -> f64 {
        match *self {
            Self::Circle { .. } | Self::Ellipse { .. } | Self::Gerono { .. } => {
                std::f64::consts::TAU
            }
            Self::Lissajous { period, .. } | Self::Trefoil { period, .. } => period,
        }
    }

    /// `f(w), f′(w), f″(w)`.
    #[inline]
    pub fn eval(&self, w: f64) -> Jet2 {
        let v = DVec2::new;
        match *self {
            Self::Circle { r } => {
                let (s, c) = w.sin_cos();
                (v(r * c, r * s), v(-r * s, r * c), v(-r * c, -r * s))
            }
            Self::Ellipse { a, b } => {
                let (s, c) = w.sin_cos();
                (v(a * c, b * s), v(-a * s, b * c), v(-a * c, -b * s))
            }
            Self::Gerono { a } => {
                let (s, c) = w.sin_cos();
                let (s2, c2) = (2.0 * w).sin_cos();
                (
                    v(a * c, a * s * c),
                    v(-a * s, a * c2),
                    v(-a * c, -2.0 * a * s2),
                )
            }
            Self::Lissajous {
                ax,
                ay,
                fx,
                fy,
                phase,
                ..
            } => {
                let (sx, cx) = (fx * w + phase).sin_cos();
                let (sy, cy) = (fy * w).sin_cos();
                (
                    v(ax * sx, ay * sy),
                    v(ax * fx * cx, ay * fy * cy),
                    v(-ax * fx * fx * sx, -ay * fy * fy * sy),
                )
            }
            Self::Trefoil {
                big_r,
                small_r,
                w1,
                w2,
                ..
            } => {
                let (s2, c2) = (w2 * w).sin_cos();
                let (s1, c1) = (w1 * w).sin_cos();
                let rho = big_r + small_r * c2;
                let drho = -small_r * w2 * s2;
                let ddrho = -small_r * w2 * w2 * c2;
                let e = v(c1, s1);
                let n = v(-s1, c1);
                (
                    rho * e,
                    drho * e + rho * w1 * n,
                    ddrho * e + 2.0 * drho * w1 * n - rho * w1 * w1 * e,
                )
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::Shape;
    use super::*;

    /// The Hessian's value and gradient agree with the generic evaluation,
    /// and its second derivatives with central differences of the exact
    /// gradient (a check of the hand-derived formulas, not a method).
    #[test]
    fn hessians_agree_with_gradients() {
        let shapes = [
            Shape::Circle { r: 3.0 },
            Shape::Ellipse { a: 4.0, b: 2.0 },
            Shape::Superellipse {
                a: 4.0,
                b: 2.0,
                n: 3.5,
            },
            Shape::Cassini { a: 2.0, b: 2.5 },
            Shape::Gerono { a: 5.0 },
            Shape::Line { offset: 1.5 },
        ];
        for s in &shapes {
            let imp = Implicit::<f64>::new(s).expect("implicit");
            for &(x, y) in &[(1.3, 0.7), (-2.2, 1.9), (0.4, -3.1)] {
                let (p, gx, gy) = imp.phi_grad(x, y);
                let (ph, g, h) = hessian(s, x, y).expect("hessian");
                assert!(
                    (p - ph).abs() <= 1e-12 * (1.0 + p.abs()),
                    "{s:?} φ {p} vs {ph}"
                );
                assert!((gx - g.x).abs() <= 1e-12 * (1.0 + gx.abs()), "{s:?} ∂x");
                assert!((gy - g.y).abs() <= 1e-12 * (1.0 + gy.abs()), "{s:?} ∂y");
                let e = 1e-6;
                let gxp = imp.phi_grad(x + e, y);
                let gxm = imp.phi_grad(x - e, y);
                let gyp = imp.phi_grad(x, y + e);
                let gym = imp.phi_grad(x, y - e);
                let hxx = (gxp.1 - gxm.1) / (2.0 * e);
                let hxy = (gyp.1 - gym.1) / (2.0 * e);
                let hyy = (gyp.2 - gym.2) / (2.0 * e);
                for (a, b, n) in [(h[0], hxx, "xx"), (h[1], hxy, "xy"), (h[2], hyy, "yy")] {
                    assert!(
                        (a - b).abs() <= 1e-5 * (1.0 + a.abs()),
                        "{s:?} H{n}: {a} vs {b}"
                    );
                }
            }
        }
    }

    /// `f′` and `f″` agree with central differences of `f` (again a check of
    /// the closed forms).
    #[test]
    fn parametric_derivatives_agree() {
        let params = [
            Param::Circle { r: 3.0 },
            Param::Ellipse { a: 4.0, b: 2.0 },
            Param::Gerono { a: 5.0 },
            Param::Lissajous {
                ax: 3.0,
                ay: 2.0,
                fx: 1.0,
                fy: 2.0,
                phase: 0.3,
                period: std::f64::consts::TAU,
            },
            Param::Trefoil {
                big_r: 12.0,
                small_r: 6.0,
                w1: 0.02,
                w2: 0.03,
                period: 200.0 * std::f64::consts::PI,
            },
        ];
        for p in &params {
            for &w in &[0.3, 1.7, 4.4, 50.0] {
                let (_, d1, d2) = p.eval(w);
                let e = 1e-5;
                let (fp, dp, _) = p.eval(w + e);
                let (fm, dm, _) = p.eval(w - e);
                let n1 = (fp - fm) / (2.0 * e);
                let n2 = (dp - dm) / (2.0 * e);
                assert!(
                    (d1 - n1).length() <= 1e-6 * (1.0 + d1.length()),
                    "{p:?} f′ at {w}"
                );
                assert!(
                    (d2 - n2).length() <= 1e-6 * (1.0 + d2.length()),
                    "{p:?} f″ at {w}"
                );
            }
            // Closed: f(w + period) = f(w).
            let (a, _, _) = p.eval(0.7);
            let (b, _, _) = p.eval(0.7 + p.period());
            assert!(
                (a - b).length() <= 1e-9 * (1.0 + a.length()),
                "{p:?} not closed"
            );
        }
    }
}
