//! The scenario's `[path]` table (maths §10): which curve the vehicles
//! circle, in the target's frame. The circle (the default) takes its radius
//! from `[guidance] standoff_radius`; every other shape has keys of its own
//! here, declared once with the shapes they belong to.

use crate::choice::Choice as _;
use crate::decl::{At, Invalid, Meta, fmt_num};
use crate::field::path::{Expression, Path, Shape, ShapeError, ShapeKind};

crate::decl::section! {
    /// The path the vehicles circle, drawn in the target's frame and moving
    /// with it (`[path]`).
    #[derive(Clone, Debug, PartialEq)]
    pub struct PathSpec, file PathFile {
        /// The curve's shape.
        shape "shape": ShapeKind = Meta::new().or_name("circle"),
        /// Rotation of the shape, counter-clockwise.
        orientation_rad "orientation_deg": f64 = Meta::new()
            .degrees()
            .or(0.0)
            .slider("path orientation (°)", -180.0, 180.0, false),
        /// Semi-axis or half-width along x' (ellipse, superellipse, Gerono); half the foci's distance (Cassini).
        a "a": Option<f64> = Meta::new()
            .unit("length")
            .derived("required")
            .only_for(&["ellipse", "superellipse", "cassini", "gerono"])
            .slider("path a", 0.5, 200.0, true),
        /// Semi-axis or half-width along y'; b² is the product of the distances to the foci (Cassini).
        b "b": Option<f64> = Meta::new()
            .unit("length")
            .derived("required")
            .only_for(&["ellipse", "superellipse", "cassini"])
            .slider("path b", 0.5, 200.0, true),
        /// The superellipse's exponent (2: an ellipse; large: a racetrack).
        n "n": Option<f64> = Meta::new()
            .derived("4")
            .only_for(&["superellipse"])
            .slider("path n", 2.0, 20.0, false),
        /// The line's distance from the target, along y'.
        offset "offset": Option<f64> = Meta::new()
            .unit("length")
            .derived("0")
            .only_for(&["line"])
            .slider("path offset", -100.0, 100.0, false),
        /// Lissajous amplitude along x'.
        ax "ax": Option<f64> = Meta::new()
            .unit("length")
            .derived("required")
            .only_for(&["lissajous"])
            .slider("path ax", 0.5, 200.0, true),
        /// Lissajous amplitude along y'.
        ay "ay": Option<f64> = Meta::new()
            .unit("length")
            .derived("required")
            .only_for(&["lissajous"])
            .slider("path ay", 0.5, 200.0, true),
        /// Lissajous frequency along x' (fx/fy a ratio of small whole numbers).
        fx "fx": Option<f64> = Meta::new()
            .derived("required")
            .only_for(&["lissajous"]),
        /// Lissajous frequency along y'.
        fy "fy": Option<f64> = Meta::new()
            .derived("required")
            .only_for(&["lissajous"]),
        /// Lissajous phase δ.
        phase_rad "phase_deg": Option<f64> = Meta::new()
            .degrees()
            .derived("0")
            .only_for(&["lissajous"]),
        /// Trefoil's R.
        big_r "big_r": Option<f64> = Meta::new()
            .unit("length")
            .derived("required")
            .only_for(&["trefoil"])
            .slider("path R", 0.5, 200.0, true),
        /// Trefoil's r.
        small_r "small_r": Option<f64> = Meta::new()
            .unit("length")
            .derived("required")
            .only_for(&["trefoil"])
            .slider("path r", 0.5, 200.0, true),
        /// Trefoil's ω1 (Paparazzi's default 0.02).
        w1 "w1": Option<f64> = Meta::new()
            .derived("0.02")
            .only_for(&["trefoil"]),
        /// Trefoil's ω2 (Paparazzi's default 0.03; w2/w1 a ratio of small whole numbers).
        w2 "w2": Option<f64> = Meta::new()
            .derived("0.03")
            .only_for(&["trefoil"]),
        /// A typed φ(x, y) in the target frame, zero on the path.
        phi "phi": String = Meta::new()
            .derived("required")
            .only_for(&["expression"]),
        /// gvf-parametric's first η (absent: the closest path point's to the start).
        eta0 "eta0": Option<f64> = Meta::new().derived("the start's closest path point"),
    }
}

impl Default for PathSpec {
    fn default() -> Self {
        Self {
            shape: ShapeKind::Circle,
            orientation_rad: 0.0,
            a: None,
            b: None,
            n: None,
            offset: None,
            ax: None,
            ay: None,
            fx: None,
            fy: None,
            phase_rad: None,
            big_r: None,
            small_r: None,
            w1: None,
            w2: None,
            phi: String::new(),
            eta0: None,
        }
    }
}

impl crate::decl::Section for PathSpec {
    fn variant(&self) -> Option<&'static str> {
        Some(self.shape.name())
    }

    fn check_more(&self, at: &At) -> Result<(), Invalid> {
        // A key of another shape is a mistake, not something to ignore.
        for e in <Self as crate::decl::SectionFields>::entries() {
            let only = e.meta().only_for;
            let given = e.get_at(self, &[]).is_ok() || (e.key() == "phi" && !self.phi.is_empty());
            if !only.is_empty() && given && !only.contains(&self.shape.name()) {
                return Err(Invalid::new(
                    at.key(e.key()),
                    e.get_at(self, &[])
                        .map_or_else(|_| crate::decl::quoted(&self.phi), fmt_num),
                    format!(
                        "is not a parameter of shape `{}` (it belongs to {})",
                        self.shape.name(),
                        only.join(", ")
                    ),
                ));
            }
        }
        Ok(())
    }
}

/// Why a path could not be built from a scenario.
fn missing(at: &At, key: &str, shape: ShapeKind) -> Invalid {
    Invalid::new(
        at.key(key),
        "(missing)",
        format!("required for shape `{}`", shape.name()),
    )
}

impl PathSpec {
    /// This table turned into a `kind`: the new shape's own parameters kept
    /// where they are set, the required ones filled in from `scale` (the
    /// path's half-size now, as [`Scenario::path_scale`](super::Scenario::path_scale)
    /// gives it), so the new path is about as large as the old: an ellipse
    /// 1.5 × 1 scale, a superellipse 2 × 1 (n = 4), a Cassini oval of one
    /// loop (a = 0.8, b = 1), a Gerono figure-8 and a Lissajous curve 2
    /// scales wide (1 : 2), a trefoil R = scale, r = scale/2, a typed circle
    /// of radius scale. The app's path picker does this.
    pub fn reshaped(&self, kind: ShapeKind, scale: f64) -> Self {
        // Keys of other shapes would be refused: start from none of them.
        let mut p = Self {
            shape: kind,
            orientation_rad: self.orientation_rad,
            ..Self::default()
        };
        let keep = |v: Option<f64>, x: f64| Some(v.unwrap_or(x));
        match kind {
            ShapeKind::Circle => {}
            ShapeKind::Line => p.offset = self.offset,
            ShapeKind::Ellipse => {
                p.a = keep(self.a, 1.5 * scale);
                p.b = keep(self.b, scale);
            }
            ShapeKind::Superellipse => {
                p.a = keep(self.a, 2.0 * scale);
                p.b = keep(self.b, scale);
                p.n = keep(self.n, 4.0);
            }
            ShapeKind::Cassini => {
                p.a = keep(self.a, 0.8 * scale);
                p.b = keep(self.b, scale);
            }
            ShapeKind::Gerono => p.a = keep(self.a, 2.0 * scale),
            ShapeKind::Lissajous => {
                p.ax = keep(self.ax, 2.0 * scale);
                p.ay = keep(self.ay, scale);
                p.fx = keep(self.fx, 1.0);
                p.fy = keep(self.fy, 2.0);
                p.phase_rad = self.phase_rad;
            }
            ShapeKind::Trefoil => {
                p.big_r = keep(self.big_r, scale);
                p.small_r = keep(self.small_r, 0.5 * scale);
                p.w1 = self.w1;
                p.w2 = self.w2;
            }
            ShapeKind::Expression => {
                p.phi = if self.phi.trim().is_empty() {
                    format!("x^2 + y^2 - {}", crate::decl::fmt_num(scale * scale))
                } else {
                    self.phi.clone()
                };
            }
        }
        p
    }

    /// The path this table describes, with `standoff_radius` for a circle;
    /// `at` is the table's key path (`path`), and an out-of-range value is
    /// named by its key there (the circle's radius by
    /// `guidance.standoff_radius`).
    pub fn build(&self, standoff_radius: Option<f64>, at: &At) -> Result<Path, Invalid> {
        let need = |v: Option<f64>, key: &str| v.ok_or_else(|| missing(at, key, self.shape));
        let shape = match self.shape {
            ShapeKind::Circle => Shape::Circle {
                r: standoff_radius.ok_or_else(|| {
                    Invalid::new(
                        "guidance.standoff_radius",
                        "(missing)",
                        "required: the circle's radius",
                    )
                })?,
            },
            ShapeKind::Ellipse => Shape::Ellipse {
                a: need(self.a, "a")?,
                b: need(self.b, "b")?,
            },
            ShapeKind::Superellipse => Shape::Superellipse {
                a: need(self.a, "a")?,
                b: need(self.b, "b")?,
                n: self.n.unwrap_or(4.0),
            },
            ShapeKind::Cassini => Shape::Cassini {
                a: need(self.a, "a")?,
                b: need(self.b, "b")?,
            },
            ShapeKind::Gerono => Shape::Gerono {
                a: need(self.a, "a")?,
            },
            ShapeKind::Line => Shape::Line {
                offset: self.offset.unwrap_or(0.0),
            },
            ShapeKind::Lissajous => Shape::Lissajous {
                ax: need(self.ax, "ax")?,
                ay: need(self.ay, "ay")?,
                fx: need(self.fx, "fx")?,
                fy: need(self.fy, "fy")?,
                phase_rad: self.phase_rad.unwrap_or(0.0),
            },
            ShapeKind::Trefoil => Shape::Trefoil {
                big_r: need(self.big_r, "big_r")?,
                small_r: need(self.small_r, "small_r")?,
                w1: self.w1.unwrap_or(0.02),
                w2: self.w2.unwrap_or(0.03),
            },
            ShapeKind::Expression => {
                if self.phi.is_empty() {
                    return Err(missing(at, "phi", self.shape));
                }
                Shape::Expression(Expression::parse(&self.phi).map_err(|e| {
                    Invalid::new(at.key("phi"), crate::decl::quoted(&self.phi), e.to_string())
                })?)
            }
        };
        Path::new(shape, self.orientation_rad).map_err(|e: ShapeError| {
            let field = if e.key == "r" {
                "guidance.standoff_radius".to_owned()
            } else {
                at.key(e.key)
            };
            Invalid::new(field, fmt_num(e.value), e.reason)
        })
    }
}
