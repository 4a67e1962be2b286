//! Guidance laws, the total field of Eq. 22, and the parts a picture shows.
//!
//! A law maps a position (and the target's current state) to a horizontal
//! vector. The total field normalizes that vector to unit length and adds the
//! obstacles' repulsion (maths §4.4); the vehicle flies the total's angle.

use crate::choice::Choice as _;
use glam::DVec2;
use serde::{Deserialize, Serialize};

use crate::decl::Invalid;

use super::path::{ImplicitField, ParametricField, ParametricGains, Path, PathGeometry, ShapeKind};

use super::gvf::{self, GvfMode};
use super::lyapunov;
use super::obstacle::{self, Obstacle};
use super::real::{Real, V2};
use super::schedule::Schedule;

/// Orbit direction, one scenario-wide choice for every law (maths §1).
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
pub enum Orbit {
    /// Clockwise (the seed's GVF figures).
    #[default]
    Cw,
    /// Counter-clockwise.
    Ccw,
}

impl crate::choice::Choice for Orbit {}

impl Orbit {
    /// +1 for counter-clockwise, −1 for clockwise.
    pub fn ccw_sign<T: Real>(self) -> T {
        match self {
            Self::Cw => -T::ONE,
            Self::Ccw => T::ONE,
        }
    }
}

/// How the Lyapunov field accounts for a moving target (maths §3.3).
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
pub enum LyapunovMode {
    /// Command the direction of `V_L + c`, `c = ċ − w` (the seed's).
    #[default]
    Add,
    /// Make the velocity relative to the target point along `V_L` (wind
    /// triangle), falling back to `add` where that has no solution.
    Exact,
}

impl crate::choice::Choice for LyapunovMode {}

/// The three built-in laws, in the order tables and plots show them.
#[derive(
    PartialOrd,
    Ord,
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
pub enum LawKind {
    /// The Gonçalves GVF, parts summed (Eq. 4).
    GvfSum,
    /// The Gonçalves GVF, parts normalized then weighted (Eq. 11).
    GvfNormalized,
    /// The Lyapunov field (maths §3), on circles.
    Lyapunov,
    /// The singularity-free parametric GVF (maths §10.6), on parametric
    /// paths.
    GvfParametric,
    /// gvf-sum far from the path, gvf-normalized near it, their unit
    /// vectors blended by the distance (maths §13.1), on implicit paths.
    GvfBlend,
}

impl crate::choice::Choice for LawKind {}

impl LawKind {
    /// The seed paper's three laws: what a circle flies when the scenario
    /// names none.
    pub const SEED: [Self; 3] = [Self::GvfSum, Self::GvfNormalized, Self::Lyapunov];

    /// Whether this is one of the two Gonçalves GVF laws (which have parts).
    pub fn is_gvf(self) -> bool {
        matches!(self, Self::GvfSum | Self::GvfNormalized)
    }

    /// The GVF combination mode of the two Gonçalves laws.
    pub fn gvf_mode(self) -> Option<GvfMode> {
        match self {
            Self::GvfSum => Some(GvfMode::Sum),
            Self::GvfNormalized => Some(GvfMode::Normalized),
            _ => None,
        }
    }

    /// Whether the law flies paths of `kind` (maths §10): the GVF laws
    /// every implicit shape, `gvf-parametric` every parametric one,
    /// Lyapunov circles only.
    pub fn flies(self, kind: ShapeKind) -> bool {
        match self {
            Self::GvfSum | Self::GvfNormalized | Self::GvfBlend => kind.has_implicit(),
            Self::GvfParametric => kind.has_parametric(),
            Self::Lyapunov => kind == ShapeKind::Circle,
        }
    }
}

/// The scenario's `laws`: names of built-in laws.
impl crate::decl::Node for Vec<LawKind> {
    fn check(&self, _: &crate::decl::Decl, at: &str) -> Result<(), Invalid> {
        for (i, law) in self.iter().enumerate() {
            if self[..i].contains(law) {
                return Err(Invalid::new(
                    format!("{at}[{i}]"),
                    format!("\"{law}\""),
                    "is listed twice",
                ));
            }
        }
        Ok(())
    }
    fn kind(&self) -> String {
        format!("list of {}", crate::decl::choice_kind::<LawKind>())
    }
}

/// What a picture (or a probe) evaluates.
#[derive(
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
pub enum Part {
    /// The whole Eq. 22 field: `û(law) + Σ W·P·û(repulsion)`.
    Total,
    /// The law's own vector.
    Law,
    /// GVF only: the convergence part as the law adds it.
    Convergence,
    /// GVF only: the circulation part as the law adds it.
    Circulation,
    /// GVF only: the time-varying part as the law adds it.
    TimeVarying,
    /// The obstacles' sum `Σ W·P·û(repulsion)` alone.
    Repulsion,
}

impl crate::choice::Choice for Part {}

impl Part {
    /// Whether the part exists for `law` (the three GVF parts only for the
    /// GVF laws).
    pub fn applies_to(self, law: LawKind) -> bool {
        law.is_gvf()
            || !matches!(
                self,
                Self::Convergence | Self::Circulation | Self::TimeVarying
            )
    }
}

/// The guidance parameters shared by the laws (`[guidance]`; every key but
/// a circle's `standoff_radius` has a default).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, crate::decl::Fields)]
#[serde(deny_unknown_fields, default)]
pub struct GuidanceParams {
    /// Standoff (orbit) radius r of a circle path (other shapes ignore it).
    #[serde(skip_serializing_if = "Option::is_none")]
    #[field(
        unit("length"),
        rule(Positive),
        absent("required for a circle"),
        slider("standoff radius r", 0.2, 50.0, true)
    )]
    pub standoff_radius: Option<f64>,
    /// Convergence gain G.
    #[field(rule(NonNegative), slider("G", 0.0, 10.0, false))]
    pub g: f64,
    /// Circulation gain H.
    #[field(rule(NonNegative), slider("H", 0.0, 10.0, false))]
    pub h: f64,
    /// Time-varying gain L.
    #[field(rule(NonNegative), slider("L", 0.0, 10.0, false))]
    pub l: f64,
    /// G as a function of the distance to the path, knots `[[distance, G], …]` (maths §13.2).
    #[serde(skip_serializing_if = "Schedule::is_empty")]
    #[field(absent("the constant `g`"))]
    pub g_schedule: Schedule,
    /// H as a function of the distance to the path, knots `[[distance, H], …]`.
    #[serde(skip_serializing_if = "Schedule::is_empty")]
    #[field(absent("the constant `h`"))]
    pub h_schedule: Schedule,
    /// L as a function of the distance to the path, knots `[[distance, L], …]`.
    #[serde(skip_serializing_if = "Schedule::is_empty")]
    #[field(absent("the constant `l`"))]
    pub l_schedule: Schedule,
    /// Δz, the vehicle's height above the guidance plane (maths §2.1, §2.6).
    #[field(
        unit("length"),
        rule(NonNegative),
        slider("plane offset Δz", 0.0, 5.0, false)
    )]
    pub plane_offset: f64,
    /// Orbit direction, for every law.
    pub orbit: Orbit,
    /// The Lyapunov law's moving-target mode (maths §3.3).
    pub lyapunov_mode: LyapunovMode,
    /// gvf-parametric's gain k1 (maths §10.6).
    #[field(rule(NonNegative), slider("k1", 0.0, 10.0, false))]
    pub k1: f64,
    /// gvf-parametric's gain k2.
    #[field(rule(NonNegative), slider("k2", 0.0, 10.0, false))]
    pub k2: f64,
    /// gvf-parametric's parameter scale β: F(η) = f(βη).
    #[field(rule(Positive), slider("beta β", 0.01, 10.0, true))]
    pub beta: f64,
    /// gvf-blend's inner distance e_in: gvf-normalized alone within it (maths §13.1).
    #[field(
        unit("length"),
        rule(NonNegative),
        slider("blend e_in", 0.0, 5.0, false)
    )]
    pub blend_in: f64,
    /// gvf-blend's outer distance e_out: gvf-sum alone beyond it (e_out ≤ e_in: a hard switch at e_in).
    #[field(
        unit("length"),
        rule(NonNegative),
        slider("blend e_out", 0.0, 5.0, false)
    )]
    pub blend_out: f64,
}

impl GuidanceParams {
    /// Whether any of G, H, L has a schedule (maths §13.2).
    pub fn is_scheduled(&self) -> bool {
        !(self.g_schedule.is_empty() && self.h_schedule.is_empty() && self.l_schedule.is_empty())
    }

    /// G, H, L at the distance `d = |e|` from the path: each its schedule's
    /// value, or the constant where it has none.
    pub fn gains_at(&self, d: f64) -> [f64; 3] {
        [
            self.g_schedule.at(d, self.g),
            self.h_schedule.at(d, self.h),
            self.l_schedule.at(d, self.l),
        ]
    }

    /// gvf-parametric's gains.
    pub fn parametric_gains(&self) -> ParametricGains {
        ParametricGains {
            k1: self.k1,
            k2: self.k2,
            beta: self.beta,
        }
    }
}

impl Default for GuidanceParams {
    fn default() -> Self {
        Self {
            standoff_radius: None,
            g: 1.0,
            h: 1.0,
            l: 1.0,
            g_schedule: Schedule::default(),
            h_schedule: Schedule::default(),
            l_schedule: Schedule::default(),
            plane_offset: 1.0,
            orbit: Orbit::Cw,
            lyapunov_mode: LyapunovMode::Add,
            k1: 1.0,
            k2: 1.0,
            beta: 1.0,
            blend_in: 0.1,
            blend_out: 1.0,
        }
    }
}

/// Everything the field needs besides the position and the target's state.
#[derive(Clone, Debug, Default)]
pub struct FieldConfig {
    /// Law parameters (and the circle's radius, `standoff_radius`).
    pub guidance: GuidanceParams,
    /// The path the laws fly, in the target's frame, when it is not the
    /// circle of radius `guidance.standoff_radius` (`None`: that circle).
    pub path: Option<Path>,
    /// The path's geometry (projections: gvf-parametric's η of a point, the
    /// metrics' distance); `None` where no one needs it.
    pub geometry: Option<std::sync::Arc<PathGeometry>>,
    /// The vehicle's airspeed `v` (the Lyapunov field's magnitude).
    pub vehicle_speed: f64,
    /// Constant wind `w`.
    pub wind: DVec2,
    /// The obstacles whose repulsion Eq. 22 adds (maths §4).
    pub obstacles: Vec<Obstacle>,
}

/// The target as the guidance sees it: position and velocity now, nothing of
/// its future path.
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct TargetState {
    /// Centre `c` of the orbit.
    pub position: DVec2,
    /// Velocity `ċ`.
    pub velocity: DVec2,
}

/// A law's output at one point.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct LawSample {
    /// The law's horizontal vector (finite; zero where it has no direction).
    pub vector: DVec2,
    /// For Lyapunov `exact`: this point fell back to `add`.
    pub exact_fallback: bool,
}

/// A guidance law: what a researcher implements to fly a law of their own
/// beside the built-in three (see `examples/custom_law.rs`).
///
/// The world normalizes the returned vector, adds the obstacles (Eq. 22) and
/// flies its angle, so only the direction matters to the vehicle. Return a
/// finite vector; a zero vector means "hold heading".
pub trait GuidanceLaw: Send + Sync {
    /// Name shown in tables, plots and files.
    fn name(&self) -> &str;

    /// The law's horizontal vector at `p`.
    fn law_vector(&self, config: &FieldConfig, target: &TargetState, p: DVec2) -> LawSample;

    /// Whether the law can fall back (Lyapunov `exact`), so the metrics
    /// report `exact_fallback_fraction`.
    fn reports_exact_fallback(&self, _config: &FieldConfig) -> bool {
        false
    }

    /// The built-in law this is, if it is one (the batch evaluator then
    /// takes that law's vectorised path; any other law is evaluated point
    /// by point through [`GuidanceLaw::law_vector`]).
    fn builtin(&self) -> Option<LawKind> {
        None
    }

    /// For a law that carries a virtual coordinate along its path
    /// (gvf-parametric's η, maths §10.6): its value for a vehicle starting
    /// at `p`. `None`: the law carries none.
    fn start_eta(&self, _config: &FieldConfig, _target: &TargetState, _p: DVec2) -> Option<f64> {
        None
    }

    /// The law's vector at `p` with its virtual coordinate at `eta`, and
    /// that coordinate's rate for a vehicle moving at `speed` relative to
    /// the path. A law without one: [`GuidanceLaw::law_vector`] and 0.
    fn law_vector_with_eta(
        &self,
        config: &FieldConfig,
        target: &TargetState,
        p: DVec2,
        _eta: f64,
        _speed: f64,
    ) -> (LawSample, f64) {
        (self.law_vector(config, target, p), 0.0)
    }

    /// gvf-blend's weight `w` of gvf-sum at `p` (maths §13.1); `None`: the
    /// law blends nothing.
    fn blend_weight(&self, _config: &FieldConfig, _target: &TargetState, _p: DVec2) -> Option<f64> {
        None
    }

    /// Whether a picture can show `part` of this law: `total`, `law` and
    /// `repulsion` for every law, the three GVF parts for the GVF laws.
    fn has_part(&self, part: Part) -> bool {
        match self.builtin() {
            Some(kind) => part.applies_to(kind),
            None => matches!(part, Part::Total | Part::Law | Part::Repulsion),
        }
    }
}

/// One of the three built-in laws as a [`GuidanceLaw`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BuiltinLaw(pub LawKind);

impl LawKind {
    /// The built-in law as a [`GuidanceLaw`] (for the batch evaluator and
    /// anything else that takes any law).
    pub fn law(self) -> &'static dyn GuidanceLaw {
        const LAWS: [BuiltinLaw; 5] = [
            BuiltinLaw(LawKind::GvfSum),
            BuiltinLaw(LawKind::GvfNormalized),
            BuiltinLaw(LawKind::Lyapunov),
            BuiltinLaw(LawKind::GvfParametric),
            BuiltinLaw(LawKind::GvfBlend),
        ];
        match self {
            Self::GvfSum => &LAWS[0],
            Self::GvfNormalized => &LAWS[1],
            Self::Lyapunov => &LAWS[2],
            Self::GvfParametric => &LAWS[3],
            Self::GvfBlend => &LAWS[4],
        }
    }
}

impl GuidanceLaw for BuiltinLaw {
    fn builtin(&self) -> Option<LawKind> {
        Some(self.0)
    }

    fn name(&self) -> &str {
        self.0.name()
    }

    fn law_vector(&self, config: &FieldConfig, target: &TargetState, p: DVec2) -> LawSample {
        let circle = config.circle_radius().is_some();
        match (self.0, self.0.gvf_mode()) {
            // Pictures of gvf-parametric: each point with the η of its
            // closest path point (maths §10.6).
            (LawKind::GvfParametric, _) => {
                let eta = self.start_eta(config, target, p).unwrap_or(0.0);
                self.law_vector_with_eta(config, target, p, eta, 0.0).0
            }
            (_, Some(mode)) if !circle => LawSample {
                vector: ImplicitField::<f64>::new(&config.path(), config, target)
                    .map_or(DVec2::ZERO, |f| f.law(mode, p).vector),
                exact_fallback: false,
            },
            (LawKind::GvfBlend, _) if !circle => {
                let gp = &config.guidance;
                LawSample {
                    vector: ImplicitField::<f64>::new(&config.path(), config, target)
                        .map_or(DVec2::ZERO, |f| {
                            f.blend(p, gp.blend_in, gp.blend_out).vector
                        }),
                    exact_fallback: false,
                }
            }
            // Lyapunov is defined on circles only (a scenario pairing it
            // with another shape is refused).
            (LawKind::Lyapunov, _) if !circle => LawSample::default(),
            _ => {
                let prep = Prepared::<f64>::new(config, target);
                let (v, fb) = prep.law(self.0, V2::from_glam(p));
                LawSample {
                    vector: v.to_glam(),
                    exact_fallback: fb,
                }
            }
        }
    }

    fn reports_exact_fallback(&self, config: &FieldConfig) -> bool {
        self.0 == LawKind::Lyapunov && config.guidance.lyapunov_mode == LyapunovMode::Exact
    }

    fn blend_weight(&self, config: &FieldConfig, target: &TargetState, p: DVec2) -> Option<f64> {
        if self.0 != LawKind::GvfBlend {
            return None;
        }
        let gp = &config.guidance;
        let e = config.path_distance_estimate(target, p)?;
        Some(blend_weight(e.abs(), gp.blend_in, gp.blend_out))
    }

    fn start_eta(&self, config: &FieldConfig, target: &TargetState, p: DVec2) -> Option<f64> {
        if self.0 != LawKind::GvfParametric {
            return None;
        }
        let path = config.path();
        let geometry = config.geometry_or_build().ok()?;
        let field =
            ParametricField::new(&path, config, config.guidance.parametric_gains(), target)?;
        Some(field.eta_of_w(geometry.closest_param(p - target.position)?))
    }

    fn law_vector_with_eta(
        &self,
        config: &FieldConfig,
        target: &TargetState,
        p: DVec2,
        eta: f64,
        speed: f64,
    ) -> (LawSample, f64) {
        if self.0 != LawKind::GvfParametric {
            return (self.law_vector(config, target, p), 0.0);
        }
        let gains = config.guidance.parametric_gains();
        match ParametricField::new(&config.path(), config, gains, target) {
            Some(field) => (
                LawSample {
                    vector: field.law_vector(p, eta),
                    exact_fallback: false,
                },
                field.eta_rate(p, eta, speed),
            ),
            None => (LawSample::default(), 0.0),
        }
    }
}

impl FieldConfig {
    /// The radius when the path is a circle (the laws then run the circle
    /// code of maths §2–§3).
    pub fn circle_radius(&self) -> Option<f64> {
        match &self.path {
            None => self.guidance.standoff_radius,
            Some(p) => p.circle_radius(),
        }
    }

    /// The path's geometry: the config's own, else built now from
    /// [`FieldConfig::path`] (a config made by hand carries none; building
    /// costs up to a few milliseconds, so long-lived configs should carry it).
    pub fn geometry_or_build(
        &self,
    ) -> Result<std::borrow::Cow<'_, PathGeometry>, super::path::GeometryError> {
        match &self.geometry {
            Some(g) => Ok(std::borrow::Cow::Borrowed(&**g)),
            None => PathGeometry::new(&self.path()).map(std::borrow::Cow::Owned),
        }
    }

    /// The path the laws fly.
    pub fn path(&self) -> std::borrow::Cow<'_, Path> {
        match &self.path {
            Some(p) => std::borrow::Cow::Borrowed(p),
            None => std::borrow::Cow::Owned(
                Path::circle(self.guidance.standoff_radius.unwrap_or(1.0)).unwrap_or_default(),
            ),
        }
    }

    /// The cheap distance to the path of maths §13.1 at `p`: `ρ − r` on a
    /// circle, `φ/|∇φ|` on another implicit path (`None`: the path has no
    /// implicit form).
    pub fn path_distance_estimate(&self, target: &TargetState, p: DVec2) -> Option<f64> {
        match self.circle_radius() {
            Some(r) => Some((p - target.position).length() - r),
            None => ImplicitField::<f64>::new(&self.path(), self, target)
                .map(|f| f.distance_estimate(p)),
        }
    }

    /// `Σ W·P(ρ_o)·û(repulsion)` at `p` (the part `repulsion`).
    pub fn repulsion(&self, p: DVec2) -> DVec2 {
        repulsion_sum(&self.obstacles, V2::from_glam(p)).to_glam()
    }

    /// The total field of Eq. 22 for any law: `û(law) + Σ W·P·û(repulsion)`,
    /// with the law's own sample.
    pub fn total(
        &self,
        law: &dyn GuidanceLaw,
        target: &TargetState,
        p: DVec2,
    ) -> (DVec2, LawSample) {
        self.total_of(law.law_vector(self, target, p), p)
    }

    /// Eq. 22 around a law's sample already taken at `p` (a law that
    /// carries η takes it with [`GuidanceLaw::law_vector_with_eta`]).
    pub fn total_of(&self, mut s: LawSample, p: DVec2) -> (DVec2, LawSample) {
        if !s.vector.is_finite() {
            s.vector = DVec2::ZERO;
        }
        let total = (s.vector.normalize_or_zero() + self.repulsion(p)).finite_or_zero();
        (total, s)
    }

    /// One part of any law at `p` (see [`Part`]); `None` when the part
    /// does not exist for the law.
    pub fn part(
        &self,
        law: &dyn GuidanceLaw,
        part: Part,
        target: &TargetState,
        p: DVec2,
    ) -> Option<DVec2> {
        if !law.has_part(part) {
            return None;
        }
        let circle_code = law
            .builtin()
            .filter(|&k| k != LawKind::GvfParametric && self.circle_radius().is_some());
        let mode = law.builtin().and_then(LawKind::gvf_mode);
        Some(match (circle_code, mode, part) {
            (Some(kind), _, _) => Prepared::<f64>::new(self, target)
                .eval(kind, part, &self.obstacles, V2::from_glam(p))
                .to_glam(),
            (None, Some(mode), Part::Convergence | Part::Circulation | Part::TimeVarying) => {
                ImplicitField::<f64>::new(&self.path(), self, target)
                    .map_or(DVec2::ZERO, |f| f.part(mode, part, p).vector)
            }
            _ => match part {
                Part::Law => law.law_vector(self, target, p).vector.finite_or_zero(),
                Part::Repulsion => self.repulsion(p),
                _ => self.total(law, target, p).0,
            },
        })
    }
}

trait FiniteOrZero {
    fn finite_or_zero(self) -> Self;
}

impl FiniteOrZero for DVec2 {
    fn finite_or_zero(self) -> Self {
        if self.is_finite() { self } else { DVec2::ZERO }
    }
}

/// The field's constants at one instant, in the evaluation's float type.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Prepared<T> {
    pub center: V2<T>,
    pub cdot: V2<T>,
    /// `c = ċ − w`, the target's velocity relative to the air.
    pub c_rel: V2<T>,
    pub r: T,
    pub r2: T,
    pub dz: T,
    pub ccw_sign: T,
    pub g: T,
    pub h: T,
    pub l: T,
    pub speed: T,
    pub lyapunov_mode: LyapunovMode,
    /// gvf-blend's `e_in`, `e_out`.
    pub blend_in: T,
    pub blend_out: T,
    /// gvf-sum's folded weights: `−2G`, `2H·(±1)`, `L ċ`.
    pub k_conv: T,
    pub k_circ: T,
    pub l_cdot: V2<T>,
    /// The guidance parameters, for the scheduled gains (maths §13.2).
    pub params: GuidanceParams,
    /// The target's velocity in f64 (`L ċ` is folded in f64).
    pub velocity: DVec2,
}

impl<T: Real> Prepared<T> {
    pub fn new(config: &FieldConfig, target: &TargetState) -> Self {
        let f = T::from_f64;
        let gp = &config.guidance;
        let c_rel = target.velocity - config.wind;
        // The circle's radius (other paths do not come here).
        let r = config.circle_radius().unwrap_or(0.0);
        Self {
            center: V2::new(f(target.position.x), f(target.position.y)),
            cdot: V2::new(f(target.velocity.x), f(target.velocity.y)),
            c_rel: V2::new(f(c_rel.x), f(c_rel.y)),
            r: f(r),
            r2: f(r * r),
            dz: f(gp.plane_offset),
            ccw_sign: gp.orbit.ccw_sign(),
            g: f(gp.g),
            h: f(gp.h),
            l: f(gp.l),
            speed: f(config.vehicle_speed),
            lyapunov_mode: gp.lyapunov_mode,
            blend_in: f(gp.blend_in),
            blend_out: f(gp.blend_out),
            k_conv: f(-2.0 * gp.g),
            k_circ: f(2.0 * gp.h * gp.orbit.ccw_sign::<f64>()),
            l_cdot: V2::new(f(gp.l * target.velocity.x), f(gp.l * target.velocity.y)),
            params: *gp,
            velocity: target.velocity,
        }
    }

    /// The constants with the gains `[G, H, L]`, folded as [`Prepared::new`]
    /// folds the constant ones (the same operations: the same bits).
    #[inline]
    pub fn with_gains(&self, [g, h, l]: [f64; 3]) -> Self {
        let f = T::from_f64;
        let s = self.params.orbit.ccw_sign::<f64>();
        Self {
            g: f(g),
            h: f(h),
            l: f(l),
            k_conv: f(-2.0 * g),
            k_circ: f(2.0 * h * s),
            l_cdot: V2::new(f(l * self.velocity.x), f(l * self.velocity.y)),
            ..*self
        }
    }

    /// With scheduled gains and a law that uses them: the constants with
    /// the gains at `p`'s distance `|ρ − r|` (maths §13.2).
    #[inline]
    fn scheduled_at(&self, law: LawKind, p: V2<T>) -> Option<Self> {
        if !self.params.is_scheduled()
            || !matches!(
                law,
                LawKind::GvfSum | LawKind::GvfNormalized | LawKind::GvfBlend
            )
        {
            return None;
        }
        let d = p.sub(self.center);
        let e = abs(d.length_squared().sqrt() - self.r).to_f64();
        let mut me = self.with_gains(self.params.gains_at(e));
        me.params.g_schedule = Schedule::default();
        me.params.h_schedule = Schedule::default();
        me.params.l_schedule = Schedule::default();
        Some(me)
    }

    #[inline(always)]
    pub fn gvf_weighted(&self, mode: GvfMode, p: V2<T>) -> [V2<T>; 3] {
        let d = p.sub(self.center);
        let parts = gvf::parts(d, self.r2, self.dz, self.ccw_sign, self.cdot);
        gvf::weighted(&parts, mode, self.g, self.h, self.l)
    }

    /// The law's vector and whether `exact` fell back (with scheduled
    /// gains, at `p`'s gains).
    #[inline(always)]
    pub fn law(&self, law: LawKind, p: V2<T>) -> (V2<T>, bool) {
        match self.scheduled_at(law, p) {
            Some(me) => me.law_unscheduled(law, p),
            None => self.law_unscheduled(law, p),
        }
    }

    /// [`Prepared::law`] with the constant gains (the batch's and the bulk
    /// evaluator's kernels, which never see a schedule).
    #[inline(always)]
    pub fn law_unscheduled(&self, law: LawKind, p: V2<T>) -> (V2<T>, bool) {
        match law {
            LawKind::GvfSum => {
                let d = p.sub(self.center);
                let v = gvf::sum_fused(d, self.r2, self.k_conv, self.k_circ, self.l_cdot);
                (v, false)
            }
            LawKind::GvfNormalized => {
                let [a, b, c] = self.gvf_weighted(GvfMode::Normalized, p);
                (a.add(b).add(c).finite_or_zero(), false)
            }
            LawKind::Lyapunov => {
                let d = p.sub(self.center);
                let vl = lyapunov::field(d, self.r, self.speed, self.ccw_sign);
                let (v, fb) = lyapunov::moving(vl, self.c_rel, self.speed, self.lyapunov_mode);
                (v.finite_or_zero(), fb)
            }
            LawKind::GvfBlend => {
                let d = p.sub(self.center);
                let v_sum = gvf::sum_fused(d, self.r2, self.k_conv, self.k_circ, self.l_cdot);
                let [a, b, c] = self.gvf_weighted(GvfMode::Normalized, p);
                let v_norm = a.add(b).add(c).finite_or_zero();
                let e = d.length_squared().sqrt() - self.r;
                let v = blend(v_sum, v_norm, abs(e), self.blend_in, self.blend_out);
                (v, false)
            }
            // It carries η: the path code evaluates it, never this one.
            LawKind::GvfParametric => (V2::ZERO, false),
        }
    }

    /// Any part of a built-in law (the caller checks [`Part::applies_to`];
    /// a GVF part asked of Lyapunov is zero).
    #[inline(always)]
    pub fn eval(&self, law: LawKind, part: Part, obstacles: &[Obstacle], p: V2<T>) -> V2<T> {
        match self.scheduled_at(law, p) {
            Some(me) => me.eval_unscheduled(law, part, obstacles, p),
            None => self.eval_unscheduled(law, part, obstacles, p),
        }
    }

    /// [`Prepared::eval`] with the constant gains.
    #[inline(always)]
    pub fn eval_unscheduled(
        &self,
        law: LawKind,
        part: Part,
        obstacles: &[Obstacle],
        p: V2<T>,
    ) -> V2<T> {
        let gvf_part = |i: usize| {
            let Some(mode) = law.gvf_mode() else {
                return V2::ZERO;
            };
            self.gvf_weighted(mode, p)[i].finite_or_zero()
        };
        match part {
            Part::Law => self.law_unscheduled(law, p).0,
            Part::Total => self
                .law_unscheduled(law, p)
                .0
                .normalize_or_zero()
                .add(repulsion_sum(obstacles, p))
                .finite_or_zero(),
            Part::Repulsion => repulsion_sum(obstacles, p),
            Part::Convergence => gvf_part(0),
            Part::Circulation => gvf_part(1),
            Part::TimeVarying => gvf_part(2),
        }
    }
}

#[inline(always)]
pub(crate) fn repulsion_sum<T: Real>(obstacles: &[Obstacle], p: V2<T>) -> V2<T> {
    let mut sum = V2::ZERO;
    for o in obstacles {
        sum = sum.add(obstacle::repulsion(o, p));
    }
    sum.finite_or_zero()
}

/// `|x|` (NaN stays NaN).
#[inline(always)]
pub(crate) fn abs<T: Real>(x: T) -> T {
    if x < T::ZERO { -x } else { x }
}

/// gvf-blend's weight of gvf-sum at the distance `e_abs = |e|` from the
/// path (maths §13.1): `smoothstep((|e| − e_in)/(e_out − e_in))`, 0 within
/// `e_in`, 1 beyond `e_out`; where `e_out ≤ e_in`, a hard switch at `e_in`
/// (0 below it, 1 from it on). A NaN distance weighs 0 (gvf-normalized).
///
/// ```
/// use circumnav::field::law::blend_weight;
/// assert_eq!(blend_weight(0.05, 0.1, 1.0), 0.0);
/// // Halfway between e_in = 0.25 and e_out = 1 (exact in binary): w = ½.
/// assert_eq!(blend_weight(0.625, 0.25, 1.0), 0.5);
/// assert_eq!(blend_weight(2.0, 0.1, 1.0), 1.0);
/// ```
#[inline(always)]
pub fn blend_weight<T: Real>(e_abs: T, e_in: T, e_out: T) -> T {
    // e_in and e_out are checked finite; a NaN |e| fails every comparison.
    if e_out <= e_in {
        return if e_abs >= e_in { T::ONE } else { T::ZERO };
    }
    let x = (e_abs - e_in) / (e_out - e_in);
    if x >= T::ONE {
        T::ONE
    } else if x > T::ZERO {
        x * x * (T::from_f64(3.0) - T::TWO * x)
    } else {
        T::ZERO
    }
}

/// gvf-blend's vector: `w û(V_sum) + (1 − w) û(V_norm)` with `w` of
/// [`blend_weight`] (zero, so "hold", where the two cancel).
#[inline(always)]
pub(crate) fn blend<T: Real>(v_sum: V2<T>, v_norm: V2<T>, e_abs: T, e_in: T, e_out: T) -> V2<T> {
    let w = blend_weight(e_abs, e_in, e_out);
    v_sum
        .normalize_or_zero()
        .scale(w)
        .add(v_norm.normalize_or_zero().scale(T::ONE - w))
        .finite_or_zero()
}
