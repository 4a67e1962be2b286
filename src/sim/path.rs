//! The scenario's `[path]` table (maths §10): which curve the vehicles
//! circle, in the target's frame. Its `shape` tags a struct of the shape's
//! own keys, which sit beside the tag in the file (`shape = "ellipse"`,
//! `a = 30`, `b = 20`); absent, the shape is the circle, whose radius is
//! `[guidance] standoff_radius`.
//!
//! serde reads a tag only from a table of its own, so the file's table is
//! rewritten before it is read ([`PathSpec::untag`]) and after it is
//! written ([`PathSpec::retag`]); errors are named by the file's keys
//! ([`PathSpec::file_error`]).

use serde::{Deserialize, Serialize};

use crate::choice::Choice as _;
use crate::decl::{AnyChoice, At, Decl, Fields, Invalid, Node, Slot, Tagged, fmt_num};
use crate::field::path::{Expression, Path, Shape, ShapeError, ShapeKind};

/// The path the vehicles circle, drawn in the target's frame and moving
/// with it (`[path]`).
#[derive(Clone, Debug, PartialEq, Default, Deserialize, Fields)]
#[serde(deny_unknown_fields)]
pub struct PathSpec {
    /// The curve's shape.
    #[serde(default)]
    pub shape: ShapeSpec,
    /// Rotation of the shape, counter-clockwise.
    #[serde(rename = "orientation_deg", with = "crate::decl::degrees", default)]
    #[field(degrees, slider("path orientation (°)", -180.0, 180.0, false))]
    pub orientation_rad: f64,
    /// gvf-parametric's first η (absent: the closest path point's to the start).
    #[serde(default)]
    #[field(absent("the start's closest path point"))]
    pub eta0: Option<f64>,
}

/// The circle: its radius is `[guidance] standoff_radius`.
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize, Fields)]
#[serde(deny_unknown_fields)]
pub struct CircleSpec {}

/// `φ = ab((x'/a)² + (y'/b)² − 1)`.
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize, Fields)]
#[serde(deny_unknown_fields)]
pub struct EllipseSpec {
    /// Semi-axis or half-width along x' (ellipse, superellipse, Gerono); half the foci's distance (Cassini).
    #[field(unit("length"), slider("path a", 0.5, 200.0, true))]
    pub a: f64,
    /// Semi-axis or half-width along y'; b² is the product of the distances to the foci (Cassini).
    #[field(unit("length"), slider("path b", 0.5, 200.0, true))]
    pub b: f64,
}

/// `φ = ab(|x'/a|ⁿ + |y'/b|ⁿ − 1)`: a racetrack for large `n`.
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize, Fields)]
#[serde(deny_unknown_fields)]
pub struct SuperellipseSpec {
    /// Half-width along x'.
    #[field(unit("length"))]
    pub a: f64,
    /// Half-width along y'.
    #[field(unit("length"))]
    pub b: f64,
    /// The superellipse's exponent (2: an ellipse; large: a racetrack).
    #[serde(default = "SuperellipseSpec::default_n")]
    #[field(slider("path n", 2.0, 20.0, false))]
    pub n: f64,
}

impl SuperellipseSpec {
    fn default_n() -> f64 {
        4.0
    }
}

/// The Cassini oval `(((x'−a)² + y'²)((x'+a)² + y'²) − b⁴)/b²`.
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize, Fields)]
#[serde(deny_unknown_fields)]
pub struct CassiniSpec {
    /// Half the distance between the foci.
    #[field(unit("length"))]
    pub a: f64,
    /// b² is the product of the distances to the foci.
    #[field(unit("length"))]
    pub b: f64,
}

/// The Gerono figure-8 `x'⁴/a² − (x'² − y'²)`.
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize, Fields)]
#[serde(deny_unknown_fields)]
pub struct GeronoSpec {
    /// Half-width along x'.
    #[field(unit("length"))]
    pub a: f64,
}

/// The line `y' = offset` (open).
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize, Fields)]
#[serde(deny_unknown_fields)]
pub struct LineSpec {
    /// The line's distance from the target, along y'.
    #[serde(default)]
    #[field(unit("length"), slider("path offset", -100.0, 100.0, false))]
    pub offset: f64,
}

/// The Lissajous curve `(ax sin(fx w + δ), ay sin(fy w))` (parametric only).
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize, Fields)]
#[serde(deny_unknown_fields)]
pub struct LissajousSpec {
    /// Lissajous amplitude along x'.
    #[field(unit("length"), slider("path ax", 0.5, 200.0, true))]
    pub ax: f64,
    /// Lissajous amplitude along y'.
    #[field(unit("length"), slider("path ay", 0.5, 200.0, true))]
    pub ay: f64,
    /// Lissajous frequency along x' (fx/fy a ratio of small whole numbers).
    pub fx: f64,
    /// Lissajous frequency along y'.
    pub fy: f64,
    /// Lissajous phase δ.
    #[serde(rename = "phase_deg", with = "crate::decl::degrees", default)]
    #[field(degrees)]
    pub phase_rad: f64,
}

/// The trefoil `(R + r cos(ω2 w))(cos ω1 w, sin ω1 w)` (parametric only).
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize, Fields)]
#[serde(deny_unknown_fields)]
pub struct TrefoilSpec {
    /// Trefoil's R.
    #[field(unit("length"), slider("path R", 0.5, 200.0, true))]
    pub big_r: f64,
    /// Trefoil's r.
    #[field(unit("length"), slider("path r", 0.5, 200.0, true))]
    pub small_r: f64,
    /// Trefoil's ω1 (Paparazzi's default 0.02).
    #[serde(default = "TrefoilSpec::default_w1")]
    pub w1: f64,
    /// Trefoil's ω2 (Paparazzi's default 0.03; w2/w1 a ratio of small whole numbers).
    #[serde(default = "TrefoilSpec::default_w2")]
    pub w2: f64,
}

impl TrefoilSpec {
    fn default_w1() -> f64 {
        0.02
    }
    fn default_w2() -> f64 {
        0.03
    }
}

/// A typed `φ(x, y)`.
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize, Fields)]
#[serde(deny_unknown_fields)]
pub struct ExpressionSpec {
    /// A typed φ(x, y) in the target frame, zero on the path.
    pub phi: String,
}

/// A shape and its own keys, tagged by its name.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ShapeSpec {
    /// `circle`
    Circle(CircleSpec),
    /// `ellipse`
    Ellipse(EllipseSpec),
    /// `superellipse`
    Superellipse(SuperellipseSpec),
    /// `cassini`
    Cassini(CassiniSpec),
    /// `gerono`
    Gerono(GeronoSpec),
    /// `line`
    Line(LineSpec),
    /// `lissajous`
    Lissajous(LissajousSpec),
    /// `trefoil`
    Trefoil(TrefoilSpec),
    /// `expression`
    Expression(ExpressionSpec),
}

impl Default for ShapeSpec {
    fn default() -> Self {
        Self::Circle(CircleSpec {})
    }
}

/// `$body` with `$v` bound to the shape's own struct, whichever it is.
macro_rules! each_shape {
    ($spec:expr, $v:ident => $body:expr) => {
        match $spec {
            ShapeSpec::Circle($v) => $body,
            ShapeSpec::Ellipse($v) => $body,
            ShapeSpec::Superellipse($v) => $body,
            ShapeSpec::Cassini($v) => $body,
            ShapeSpec::Gerono($v) => $body,
            ShapeSpec::Line($v) => $body,
            ShapeSpec::Lissajous($v) => $body,
            ShapeSpec::Trefoil($v) => $body,
            ShapeSpec::Expression($v) => $body,
        }
    };
}

impl ShapeSpec {
    /// Which shape it is.
    pub fn kind(&self) -> ShapeKind {
        match self {
            Self::Circle(_) => ShapeKind::Circle,
            Self::Ellipse(_) => ShapeKind::Ellipse,
            Self::Superellipse(_) => ShapeKind::Superellipse,
            Self::Cassini(_) => ShapeKind::Cassini,
            Self::Gerono(_) => ShapeKind::Gerono,
            Self::Line(_) => ShapeKind::Line,
            Self::Lissajous(_) => ShapeKind::Lissajous,
            Self::Trefoil(_) => ShapeKind::Trefoil,
            Self::Expression(_) => ShapeKind::Expression,
        }
    }

    /// The shape `kind` with its defaults (zero where the file must give a value).
    pub fn of_kind(kind: ShapeKind) -> Self {
        match kind {
            ShapeKind::Circle => Self::Circle(CircleSpec {}),
            ShapeKind::Ellipse => Self::Ellipse(EllipseSpec::default()),
            ShapeKind::Superellipse => Self::Superellipse(SuperellipseSpec {
                n: SuperellipseSpec::default_n(),
                ..Default::default()
            }),
            ShapeKind::Cassini => Self::Cassini(CassiniSpec::default()),
            ShapeKind::Gerono => Self::Gerono(GeronoSpec::default()),
            ShapeKind::Line => Self::Line(LineSpec::default()),
            ShapeKind::Lissajous => Self::Lissajous(LissajousSpec::default()),
            ShapeKind::Trefoil => Self::Trefoil(TrefoilSpec {
                w1: TrefoilSpec::default_w1(),
                w2: TrefoilSpec::default_w2(),
                ..Default::default()
            }),
            ShapeKind::Expression => Self::Expression(ExpressionSpec::default()),
        }
    }
}

impl Fields for ShapeSpec {
    fn fields(&mut self, f: &mut dyn FnMut(&Decl, &mut dyn Node)) {
        each_shape!(self, v => v.fields(f))
    }
    fn fields_ref(&self, f: &mut dyn FnMut(&Decl, &dyn Node)) {
        each_shape!(self, v => v.fields_ref(f))
    }
}

impl AnyChoice for ShapeSpec {
    fn name(&self) -> &'static str {
        self.kind().name()
    }
    fn names(&self) -> Vec<&'static str> {
        ShapeKind::ALL.iter().map(|k| k.name()).collect()
    }
    fn set(&mut self, name: &str) -> Result<(), String> {
        let kind = ShapeKind::from_name(name).ok_or_else(|| {
            format!(
                "\"{name}\": expected one of {}",
                <ShapeKind as crate::choice::Choice>::names()
            )
        })?;
        *self = Self::of_kind(kind);
        Ok(())
    }
}

impl Tagged for ShapeSpec {
    fn tag(&mut self) -> &mut dyn AnyChoice {
        self
    }
    fn variant(&mut self) -> &mut dyn Fields {
        self
    }
    fn variants(&self) -> Vec<(&'static str, Box<dyn Fields>)> {
        ShapeKind::ALL
            .iter()
            .map(|&k| (k.name(), Box::new(Self::of_kind(k)) as Box<dyn Fields>))
            .collect()
    }
}

impl Node for ShapeSpec {
    fn slot(&mut self) -> Slot<'_> {
        Slot::Tagged(self)
    }
    fn check(&self, _: &Decl, at: &str) -> Result<(), Invalid> {
        // The shape's keys sit beside `shape`, in the table that holds it.
        let table = at.rsplit_once('.').map_or("", |(t, _)| t);
        crate::decl::check(self, &At(table.to_owned()))
    }
    fn show(&self, _: &Decl) -> String {
        format!("`{}`", self.name())
    }
    fn kind(&self) -> String {
        crate::decl::choice_kind::<ShapeKind>()
    }
}

/// The file's form: `shape` then the shape's keys, then the table's own.
impl Serialize for PathSpec {
    fn serialize<S: serde::Serializer>(&self, ser: S) -> Result<S::Ok, S::Error> {
        use serde::ser::{Error as _, SerializeMap as _};
        let own =
            each_shape!(&self.shape, v => toml::Table::try_from(v)).map_err(S::Error::custom)?;
        let mut map = ser.serialize_map(None)?;
        map.serialize_entry("shape", self.shape.name())?;
        for (k, v) in &own {
            map.serialize_entry(k, v)?;
        }
        map.serialize_entry(
            "orientation_deg",
            &crate::decl::degrees_for_file(self.orientation_rad),
        )?;
        if let Some(eta0) = self.eta0 {
            map.serialize_entry("eta0", &eta0)?;
        }
        map.end()
    }
}

impl PathSpec {
    /// Which shape it is.
    pub fn kind(&self) -> ShapeKind {
        self.shape.kind()
    }

    /// The shapes that have a key `key` (in picker order).
    pub fn shapes_with(key: &str) -> Vec<ShapeKind> {
        ShapeKind::ALL
            .iter()
            .copied()
            .filter(|&k| {
                let mut has = false;
                ShapeSpec::of_kind(k).fields_ref(&mut |d, _| has |= d.key == key);
                has
            })
            .collect()
    }

    /// The typed φ of an `expression` path (empty for another shape).
    pub fn phi(&self) -> &str {
        match &self.shape {
            ShapeSpec::Expression(e) => &e.phi,
            _ => "",
        }
    }

    /// Sets the typed φ (an `expression` path only).
    pub fn set_phi(&mut self, phi: &str) {
        if let ShapeSpec::Expression(e) = &mut self.shape {
            phi.clone_into(&mut e.phi);
        }
    }

    /// The file's `[path]` table as serde reads it: the shape's keys moved
    /// under their tag, `shape = { ellipse = { a = …, b = … } }` (no
    /// `shape`: the circle). A `shape` that is not a name is left for serde
    /// to refuse.
    pub fn untag(table: &mut toml::Table) {
        let mut own = Vec::new();
        Self::default().fields_ref(&mut |d, _| own.push(d.key));
        let tag = match table.remove("shape") {
            None => ShapeSpec::default().name().to_owned(),
            Some(toml::Value::String(s)) => s,
            Some(other) => {
                table.insert("shape".to_owned(), other);
                return;
            }
        };
        let keys: Vec<String> = table
            .keys()
            .filter(|k| !own.contains(&k.as_str()))
            .cloned()
            .collect();
        let mut inner = toml::Table::new();
        for k in keys {
            if let Some(v) = table.remove(&k) {
                inner.insert(k, v);
            }
        }
        let mut tagged = toml::Table::new();
        tagged.insert(tag, toml::Value::Table(inner));
        table.insert("shape".to_owned(), toml::Value::Table(tagged));
    }

    /// A serde error's path in the untagged table (`path.shape.ellipse.a`)
    /// as the file names it (`path.a`), with the reason where the file's
    /// view differs (a key of another shape, a key the shape needs).
    pub fn file_error(path: &str, message: &str) -> (String, Option<String>) {
        let Some((head, rest)) = path.split_once("path.shape.") else {
            return (path.to_owned(), None);
        };
        let (shape, key) = rest.split_once('.').unwrap_or((rest, ""));
        let file = format!("{head}path.{key}");
        let reason = if message.starts_with("unknown field") {
            let spec = ShapeSpec::default();
            let owners: Vec<&str> = spec
                .variants()
                .into_iter()
                .filter(|(_, v)| {
                    let mut has = false;
                    v.fields_ref(&mut |d, _| has |= d.key == key);
                    has
                })
                .map(|(name, _)| name)
                .collect();
            (!owners.is_empty()).then(|| {
                format!(
                    "is not a parameter of shape `{shape}` (it belongs to {})",
                    owners.join(", ")
                )
            })
        } else if message.starts_with("missing field") {
            Some(format!("required for shape `{shape}`"))
        } else {
            None
        };
        (file, reason)
    }
}

impl PathSpec {
    /// This table turned into a `kind`: the new shape's own parameters kept
    /// where the old shape had keys of the same name, the required ones
    /// filled in from `scale` (the path's half-size now, as
    /// [`Scenario::path_scale`](super::Scenario::path_scale) gives it), so
    /// the new path is about as large as the old: an ellipse 1.5 × 1 scale,
    /// a superellipse 2 × 1 (n = 4), a Cassini oval of one loop (a = 0.8,
    /// b = 1), a Gerono figure-8 and a Lissajous curve 2 scales wide
    /// (1 : 2), a trefoil R = scale, r = scale/2, a typed circle of radius
    /// scale. The app's path picker does this.
    pub fn reshaped(&self, kind: ShapeKind, scale: f64) -> Self {
        let mut shape = ShapeSpec::of_kind(kind);
        match &mut shape {
            ShapeSpec::Circle(_) | ShapeSpec::Line(_) => {}
            ShapeSpec::Ellipse(e) => (e.a, e.b) = (1.5 * scale, scale),
            ShapeSpec::Superellipse(e) => (e.a, e.b) = (2.0 * scale, scale),
            ShapeSpec::Cassini(c) => (c.a, c.b) = (0.8 * scale, scale),
            ShapeSpec::Gerono(g) => g.a = 2.0 * scale,
            ShapeSpec::Lissajous(l) => (l.ax, l.ay, l.fx, l.fy) = (2.0 * scale, scale, 1.0, 2.0),
            ShapeSpec::Trefoil(t) => (t.big_r, t.small_r) = (scale, 0.5 * scale),
            ShapeSpec::Expression(e) => {
                e.phi = match &self.shape {
                    ShapeSpec::Expression(old) if !old.phi.trim().is_empty() => old.phi.clone(),
                    _ => format!("x^2 + y^2 - {}", fmt_num(scale * scale)),
                }
            }
        }
        // Keep the old shape's values of keys the new shape shares.
        let mut old = self.shape.clone();
        let mut kept = Vec::new();
        old.fields(&mut |d, n| {
            if let Slot::Num(v) = n.slot() {
                kept.push((d.key, *v));
            }
        });
        shape.fields(&mut |d, n| {
            if let (Slot::Num(v), Some((_, old))) =
                (n.slot(), kept.iter().find(|(k, _)| *k == d.key))
            {
                *v = *old;
            }
        });
        Self {
            shape,
            orientation_rad: self.orientation_rad,
            eta0: None,
        }
    }

    /// The path this table describes, with `standoff_radius` for a circle;
    /// `at` is the table's key path (`path`), and an out-of-range value is
    /// named by its key there (the circle's radius by
    /// `guidance.standoff_radius`).
    pub fn build(&self, standoff_radius: Option<f64>, at: &At) -> Result<Path, Invalid> {
        let shape = match &self.shape {
            ShapeSpec::Circle(_) => Shape::Circle {
                r: standoff_radius.ok_or_else(|| {
                    Invalid::new(
                        "guidance.standoff_radius",
                        "(missing)",
                        "required: the circle's radius",
                    )
                })?,
            },
            &ShapeSpec::Ellipse(EllipseSpec { a, b }) => Shape::Ellipse { a, b },
            &ShapeSpec::Superellipse(SuperellipseSpec { a, b, n }) => {
                Shape::Superellipse { a, b, n }
            }
            &ShapeSpec::Cassini(CassiniSpec { a, b }) => Shape::Cassini { a, b },
            &ShapeSpec::Gerono(GeronoSpec { a }) => Shape::Gerono { a },
            &ShapeSpec::Line(LineSpec { offset }) => Shape::Line { offset },
            &ShapeSpec::Lissajous(LissajousSpec {
                ax,
                ay,
                fx,
                fy,
                phase_rad,
            }) => Shape::Lissajous {
                ax,
                ay,
                fx,
                fy,
                phase_rad,
            },
            &ShapeSpec::Trefoil(TrefoilSpec {
                big_r,
                small_r,
                w1,
                w2,
            }) => Shape::Trefoil {
                big_r,
                small_r,
                w1,
                w2,
            },
            ShapeSpec::Expression(e) => {
                Shape::Expression(Expression::parse(&e.phi).map_err(|err| {
                    Invalid::new(at.key("phi"), crate::decl::quoted(&e.phi), err.to_string())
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
