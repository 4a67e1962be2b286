//! Paths of any shape (maths §10): the curve the vehicle circles, drawn in
//! the target's frame and moving with it.
//!
//! A [`Path`] is a [`Shape`] and an orientation `ψ`: with `d = p − c(t)`,
//! the path frame's coordinates are `d' = R(−ψ) d`, and a gradient computed
//! there is turned back to the world frame by `R(ψ)`.
//!
//! - **Implicit** shapes (`φ(d') = 0`, φ with an exact gradient, dimension
//!   length² except the line's `y' − offset`): `circle`, `ellipse`,
//!   `superellipse`, `cassini`, `gerono`, `line`, `expression`. They fly
//!   `gvf-sum` and `gvf-normalized` through [`ImplicitField`], the
//!   Gonçalves field of maths §2 with `α1 = φ` (maths §10.5).
//! - **Parametric** shapes (`F(η) = f(βη)` with `F′`, `F″` in closed form):
//!   `circle`, `ellipse`, `gerono`, `lissajous`, `trefoil`. They fly
//!   `gvf-parametric` through [`ParametricField`], the singularity-free
//!   field of Yao, de Marina, Lin & Cao (maths §10.6).
//! - Lyapunov (maths §3) flies circles only.
//!
//! The circle goes through exactly the arithmetic of [`crate::field::gvf`]
//! (and, in batches, of [`crate::field::bulk`]), so a circle path gives the
//! same bits as the circle code did before paths existed.
//!
//! [`PathGeometry`] holds what the metrics and the feasibility checks need:
//! distance by projection, arclength position, length, smallest radius of
//! curvature, size (maths §10.7).
//!
//! # Use
//! ```
//! use circumnav::field::path::{
//!     Expression, GvfMode, ImplicitField, ParametricField, ParametricGains, Path,
//!     PathGeometry, Shape,
//! };
//! use circumnav::field::{FieldConfig, TargetState};
//! use glam::DVec2;
//!
//! // Once per scenario: the path (validated) and its geometry.
//! let path = Path::new(Shape::Gerono { a: 20.0 }, 0.0)?;
//! let geometry = PathGeometry::new(&path)?;
//! let r_feasibility = geometry.min_radius_of_curvature(); // Some(4.175…)
//!
//! // Each step: the field at the target's current state.
//! let config = FieldConfig { vehicle_speed: 1.0, ..Default::default() };
//! let target = TargetState::default();
//! let p = DVec2::new(-40.0, 0.0);
//! let implicit = ImplicitField::<f64>::new(&path, &config, &target).expect("gerono is implicit");
//! let v = implicit.law(GvfMode::Normalized, p).vector;
//!
//! // gvf-parametric carries η: start at the closest path point's.
//! let gains = ParametricGains::default();
//! let field = ParametricField::new(&path, &config, gains, &target).expect("and parametric");
//! let mut eta = field.eta_of_w(geometry.closest_param(p - target.position).expect("closed"));
//! let w = field.law_vector(p, eta);
//! eta = field.step_eta(p, eta, 1.0, 0.1);
//!
//! // The metrics: signed distance, arclength position.
//! let e = geometry.distance(p - target.position).expect("finite");
//! let s = geometry.arclength(p - target.position);
//! # let _ = (r_feasibility, v, w, eta, e, s);
//! # let _ = Expression::parse("x^2 + y^2 - 16")?;
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod bulk;
pub mod expr;
mod float;
mod geometry;
mod implicit;
mod index;
mod parametric;
mod shapes;
mod trace;

use glam::DVec2;

pub use crate::field::gvf::GvfMode;
pub use bulk::{PathBulkError, PathBulkSpec, PathBulkStats, PathLaw};
pub use expr::{ExprError, ExprErrorKind, Expression, TargetSign};
pub use float::PathFloat;
pub use geometry::{GeometryError, PathGeometry, Projection};
pub use implicit::{ImplicitField, ImplicitSample, PathGvfLaw};
pub use parametric::{Chi, ParametricField, ParametricGains};

/// A path's shape, in the path frame (lengths in the scenario's units,
/// angles in radians).
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    /// `φ = ρ² − r²`; `f(w) = (r cos w, r sin w)`.
    Circle {
        /// Radius `r` (the scenario's `[guidance] standoff_radius`).
        r: f64,
    },
    /// `φ = ab((x'/a)² + (y'/b)² − 1)`; `f(w) = (a cos w, b sin w)`.
    Ellipse {
        /// Semi-axis along x'.
        a: f64,
        /// Semi-axis along y'.
        b: f64,
    },
    /// `φ = ab(|x'/a|ⁿ + |y'/b|ⁿ − 1)`: a racetrack for large `n`.
    Superellipse {
        /// Half-width along x'.
        a: f64,
        /// Half-width along y'.
        b: f64,
        /// Exponent, ≥ 2.
        n: f64,
    },
    /// `φ = (((x'−a)² + y'²)((x'+a)² + y'²) − b⁴)/b²`: one loop for
    /// `b > a`, two for `b < a`, a figure-8 with a singular crossing for
    /// `b = a`.
    Cassini {
        /// Half the distance between the foci, ≥ 0.
        a: f64,
        /// `b²` is the product of the distances to the foci, > 0.
        b: f64,
    },
    /// The Gerono figure-8: `φ = x'⁴/a² − (x'² − y'²)`;
    /// `f(w) = (a cos w, a sin w cos w)`.
    Gerono {
        /// Half-width along x'.
        a: f64,
    },
    /// `φ = y' − offset` (open; `cw` flies towards +x').
    Line {
        /// Distance from the target, along y'.
        offset: f64,
    },
    /// `f(w) = (ax sin(fx w + δ), ay sin(fy w))`, parametric only.
    Lissajous {
        /// Amplitude along x'.
        ax: f64,
        /// Amplitude along y'.
        ay: f64,
        /// Frequency along x'.
        fx: f64,
        /// Frequency along y'.
        fy: f64,
        /// Phase `δ`, radians (the scenario's `phase_deg`).
        phase_rad: f64,
    },
    /// `f(w) = (R + r cos(ω2 w))(cos ω1 w, sin ω1 w)`, parametric only.
    Trefoil {
        /// `R`.
        big_r: f64,
        /// `r`.
        small_r: f64,
        /// `ω1`.
        w1: f64,
        /// `ω2`.
        w2: f64,
    },
    /// A typed `φ(x, y)` in the target frame (rotated by the orientation).
    Expression(Expression),
}

/// The kinds of [`Shape`], by their scenario names, in the order pickers
/// show them.
#[derive(
    Clone,
    Copy,
    Debug,
    PartialEq,
    Eq,
    Hash,
    PartialOrd,
    Ord,
    serde::Serialize,
    serde::Deserialize,
    strum::VariantArray,
    strum::IntoStaticStr,
    strum::EnumString,
    strum::Display,
)]
#[serde(rename_all = "kebab-case")]
#[strum(serialize_all = "kebab-case")]
pub enum ShapeKind {
    /// `circle`
    Circle,
    /// `ellipse`
    Ellipse,
    /// `superellipse`
    Superellipse,
    /// `cassini`
    Cassini,
    /// `gerono`
    Gerono,
    /// `line`
    Line,
    /// `lissajous`
    Lissajous,
    /// `trefoil`
    Trefoil,
    /// `expression`
    Expression,
}

impl ShapeKind {
    /// Whether the shape has an implicit form (flies `gvf-sum`,
    /// `gvf-normalized`; its distances are signed).
    pub fn has_implicit(self) -> bool {
        !matches!(self, Self::Lissajous | Self::Trefoil)
    }

    /// Whether the shape has a parametric form (flies `gvf-parametric`).
    pub fn has_parametric(self) -> bool {
        matches!(
            self,
            Self::Circle | Self::Ellipse | Self::Gerono | Self::Lissajous | Self::Trefoil
        )
    }

    /// The parameter keys of the shape, as the scenario names them (the
    /// circle's radius is `[guidance] standoff_radius`; every shape also
    /// takes `orientation_deg`).
    pub fn keys(self) -> &'static [&'static str] {
        match self {
            Self::Circle => &["r"],
            Self::Ellipse => &["a", "b"],
            Self::Superellipse => &["a", "b", "n"],
            Self::Cassini => &["a", "b"],
            Self::Gerono => &["a"],
            Self::Line => &["offset"],
            Self::Lissajous => &["ax", "ay", "fx", "fy", "phase_deg"],
            Self::Trefoil => &["big_r", "small_r", "w1", "w2"],
            Self::Expression => &["phi"],
        }
    }
}

impl crate::choice::Choice for ShapeKind {}

/// A shape parameter out of range: `key` is the scenario's key (so the
/// scenario layer can say `path.<key>`).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("`{key}` = {value}: {reason}")]
pub struct ShapeError {
    /// The parameter's key (`a`, `n`, `orientation_deg`, ...).
    pub key: &'static str,
    /// The value given (in the scenario's units: degrees for `_deg` keys).
    pub value: f64,
    /// What it must be.
    pub reason: &'static str,
}

/// The largest denominator `q` accepted in a frequency ratio `p/q`.
pub const MAX_RATIO_DENOMINATOR: u32 = 100;

/// `num/den` as `p/q` in lowest terms with `q ≤` [`MAX_RATIO_DENOMINATOR`],
/// to 1e-9 relative; `None` if there is none (the curve would not close).
pub(crate) fn ratio(num: f64, den: f64) -> Option<(u64, u32)> {
    let r = num / den;
    if !(r.is_finite() && r > 0.0) {
        return None;
    }
    (1..=MAX_RATIO_DENOMINATOR).find_map(|q| {
        let p = (r * q as f64).round();
        ((r - p / q as f64).abs() <= 1e-9 * r && p >= 1.0).then_some((p as u64, q))
    })
}

fn positive(key: &'static str, v: f64) -> Result<(), ShapeError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(ShapeError {
            key,
            value: v,
            reason: "must be a finite number > 0",
        })
    }
}

fn finite(key: &'static str, v: f64) -> Result<(), ShapeError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(ShapeError {
            key,
            value: v,
            reason: "must be a finite number",
        })
    }
}

impl Shape {
    /// The shape's kind.
    pub fn kind(&self) -> ShapeKind {
        match self {
            Self::Circle { .. } => ShapeKind::Circle,
            Self::Ellipse { .. } => ShapeKind::Ellipse,
            Self::Superellipse { .. } => ShapeKind::Superellipse,
            Self::Cassini { .. } => ShapeKind::Cassini,
            Self::Gerono { .. } => ShapeKind::Gerono,
            Self::Line { .. } => ShapeKind::Line,
            Self::Lissajous { .. } => ShapeKind::Lissajous,
            Self::Trefoil { .. } => ShapeKind::Trefoil,
            Self::Expression(_) => ShapeKind::Expression,
        }
    }

    /// Checks every parameter's range; the error names the first one out
    /// of range by its key (`a ≤ 0`, `n < 2`, a Cassini `a < 0` or `b ≤ 0`,
    /// a frequency ratio that does not close the curve, ...).
    pub fn validate(&self) -> Result<(), ShapeError> {
        match *self {
            Self::Circle { r } => positive("r", r),
            Self::Ellipse { a, b } => positive("a", a).and(positive("b", b)),
            Self::Superellipse { a, b, n } => {
                positive("a", a)?;
                positive("b", b)?;
                if n.is_finite() && (2.0..=MAX_SUPERELLIPSE_N).contains(&n) {
                    Ok(())
                } else {
                    Err(ShapeError {
                        key: "n",
                        value: n,
                        reason: "must be a number from 2 to 100 (beyond, |x/a|ⁿ overflows f64 \
                                 a few path sizes away, where the field would stop steering, \
                                 and the corners are too sharp to trace)",
                    })
                }
            }
            Self::Cassini { a, b } => {
                if !(a.is_finite() && a >= 0.0) {
                    return Err(ShapeError {
                        key: "a",
                        value: a,
                        reason: "must be a finite number ≥ 0",
                    });
                }
                positive("b", b)
            }
            Self::Gerono { a } => positive("a", a),
            Self::Line { offset } => finite("offset", offset),
            Self::Lissajous {
                ax,
                ay,
                fx,
                fy,
                phase_rad,
            } => {
                positive("ax", ax)?;
                positive("ay", ay)?;
                positive("fx", fx)?;
                positive("fy", fy)?;
                finite("phase_deg", phase_rad.to_degrees())?;
                // Blame the frequency that is not a whole number (fy =
                // 3.14159 beside fx = 1 is fy's fault); fx when both are not.
                let (key, value) = if fx.fract() == 0.0 && fy.fract() != 0.0 {
                    ("fy", fy)
                } else {
                    ("fx", fx)
                };
                ratio(fx, fy).map(|_| ()).ok_or(ShapeError {
                    key,
                    value,
                    reason: "fx/fy must be a ratio p/q of whole numbers with q ≤ 100, so that the curve closes",
                })
            }
            Self::Trefoil {
                big_r,
                small_r,
                w1,
                w2,
            } => {
                positive("big_r", big_r)?;
                positive("small_r", small_r)?;
                positive("w1", w1)?;
                positive("w2", w2)?;
                ratio(w2, w1).map(|_| ()).ok_or(ShapeError {
                    key: "w2",
                    value: w2,
                    reason: "w2/w1 must be a ratio p/q of whole numbers with q ≤ 100, so that the curve closes",
                })
            }
            Self::Expression(_) => Ok(()),
        }
    }
}

/// The largest superellipse exponent `n`: `3ⁿ` (three half-sizes out, the
/// basin's default extent) stays far inside f64 (5e47), and the corners'
/// radius of curvature (~a/n) above the tracer's resolution.
pub const MAX_SUPERELLIPSE_N: f64 = 100.0;

/// A shape with its orientation: the path the vehicle flies, in the
/// target's frame (the default: the unit circle).
#[derive(Clone, Debug, PartialEq)]
pub struct Path {
    shape: Shape,
    orientation_rad: f64,
    /// `cos ψ`, `sin ψ`.
    cos: f64,
    sin: f64,
}

impl Default for Path {
    fn default() -> Self {
        Self {
            shape: Shape::Circle { r: 1.0 },
            orientation_rad: 0.0,
            cos: 1.0,
            sin: 0.0,
        }
    }
}

impl Path {
    /// A validated path (see [`Shape::validate`]); `orientation_rad` is `ψ`
    /// (the scenario's `orientation_deg`, converted once).
    pub fn new(shape: Shape, orientation_rad: f64) -> Result<Self, ShapeError> {
        shape.validate()?;
        finite("orientation_deg", orientation_rad.to_degrees())?;
        let (sin, cos) = orientation_rad.sin_cos();
        Ok(Self {
            shape,
            orientation_rad,
            cos,
            sin,
        })
    }

    /// The circle of radius `r` (today's orbit).
    pub fn circle(r: f64) -> Result<Self, ShapeError> {
        Self::new(Shape::Circle { r }, 0.0)
    }

    /// The shape.
    pub fn shape(&self) -> &Shape {
        &self.shape
    }

    /// The radius, when the path is a circle (the laws then run today's
    /// circle code).
    pub fn circle_radius(&self) -> Option<f64> {
        match self.shape {
            Shape::Circle { r } => Some(r),
            _ => None,
        }
    }

    /// The shape's kind.
    pub fn kind(&self) -> ShapeKind {
        self.shape.kind()
    }

    /// `ψ`, radians.
    pub fn orientation_rad(&self) -> f64 {
        self.orientation_rad
    }

    /// `d' = R(−ψ) d`: from target-relative world coordinates to the path
    /// frame.
    pub fn to_path_frame(&self, d: DVec2) -> DVec2 {
        DVec2::new(
            self.cos * d.x + self.sin * d.y,
            -self.sin * d.x + self.cos * d.y,
        )
    }

    /// `R(ψ) v`: from the path frame to world axes (for points and
    /// gradients alike).
    pub fn from_path_frame(&self, v: DVec2) -> DVec2 {
        DVec2::new(
            self.cos * v.x - self.sin * v.y,
            self.sin * v.x + self.cos * v.y,
        )
    }

    /// `φ` and its world-frame gradient at `d = p − c`; `None` for a shape
    /// with no implicit form.
    pub fn phi_grad(&self, d: DVec2) -> Option<(f64, DVec2)> {
        let imp = shapes::Implicit::<f64>::new(&self.shape)?;
        if matches!(self.shape, Shape::Circle { .. }) {
            let (p, gx, gy) = imp.phi_grad(d.x, d.y);
            return Some((p, DVec2::new(gx, gy)));
        }
        let q = self.to_path_frame(d);
        let (p, gx, gy) = imp.phi_grad(q.x, q.y);
        Some((p, self.from_path_frame(DVec2::new(gx, gy))))
    }

    pub(crate) fn cos_sin(&self) -> (f64, f64) {
        (self.cos, self.sin)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ratios() {
        assert_eq!(ratio(0.03, 0.02), Some((3, 2)));
        assert_eq!(ratio(1.0, 2.0), Some((1, 2)));
        assert_eq!(ratio(3.0, 3.0), Some((1, 1)));
        assert_eq!(ratio(2f64.sqrt(), 1.0), None);
    }

    #[test]
    fn validation_names_the_key() {
        let bad = [
            (Shape::Ellipse { a: 0.0, b: 1.0 }, "a"),
            (Shape::Ellipse { a: 1.0, b: -1.0 }, "b"),
            (
                Shape::Superellipse {
                    a: 1.0,
                    b: 1.0,
                    n: 1.5,
                },
                "n",
            ),
            (Shape::Cassini { a: -1.0, b: 1.0 }, "a"),
            (Shape::Cassini { a: 1.0, b: 0.0 }, "b"),
            (Shape::Gerono { a: f64::NAN }, "a"),
            (
                Shape::Line {
                    offset: f64::INFINITY,
                },
                "offset",
            ),
            (
                Shape::Lissajous {
                    ax: 1.0,
                    ay: 1.0,
                    fx: 2f64.sqrt(),
                    fy: 1.0,
                    phase_rad: 0.0,
                },
                "fx",
            ),
            (
                Shape::Trefoil {
                    big_r: 1.0,
                    small_r: 1.0,
                    w1: 1.0,
                    w2: 0.0,
                },
                "w2",
            ),
        ];
        for (s, key) in bad {
            assert_eq!(s.validate().expect_err("out of range").key, key, "{s:?}");
        }
        assert!(Shape::Cassini { a: 0.0, b: 1.0 }.validate().is_ok());
        let e = Path::new(Shape::Circle { r: 1.0 }, f64::NAN).expect_err("nan");
        assert_eq!(e.key, "orientation_deg");
    }

    #[test]
    fn rotation_round_trips() {
        let p = Path::new(Shape::Ellipse { a: 2.0, b: 1.0 }, 0.7).expect("valid");
        let d = DVec2::new(1.3, -0.4);
        let back = p.from_path_frame(p.to_path_frame(d));
        assert!((back - d).length() < 1e-15);
        // ψ = 90°: the world's +y is the path's +x.
        let p = Path::new(
            Shape::Ellipse { a: 2.0, b: 1.0 },
            std::f64::consts::FRAC_PI_2,
        )
        .expect("valid");
        let q = p.to_path_frame(DVec2::new(0.0, 1.0));
        assert!((q - DVec2::new(1.0, 0.0)).length() < 1e-15, "{q}");
    }
}
