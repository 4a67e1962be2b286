//! Scenarios: what is flown, read from and written to TOML (the format is
//! documented field by field in the README).
//!
//! Degrees live only in the file (`*_deg`, `*_deg_s`); everything in memory is
//! in radians, converted once here. Every error names the file, the field and
//! the value.

use crate::choice::Choice as _;
use std::path::Path;

use glam::DVec2;

use serde::{Deserialize, Serialize};

use crate::decl::{At, Fields, Invalid, fmt_num};
use std::sync::Arc;

use crate::field::path::{Path as PathCurve, PathGeometry, ShapeKind};
use crate::field::{FieldConfig, GuidanceParams, LawKind, Obstacle};

use super::path::PathSpec;

use super::estimate::EstimateConfig;
use super::formation::FormationSpec;
use super::target::TargetPath;
use super::vehicle::HeadingMode;

pub use crate::decl::degrees_for_file;

/// The most steps a scenario may ask for (`duration_s / dt_s`), so that a typo
/// cannot exhaust memory.
pub const MAX_STEPS: f64 = 1e8;

/// A scenario file (or preset) that could not be used.
#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    /// The file could not be read.
    #[error("{file}: cannot read the file: {message}")]
    Io {
        /// The file as given.
        file: String,
        /// The operating system's reason.
        message: String,
    },
    /// The file is not TOML.
    #[error("{file}: not valid TOML: {message}")]
    Syntax {
        /// The file as given.
        file: String,
        /// The parser's message, with line and column.
        message: String,
    },
    /// A field is missing, unknown, of the wrong type or out of range.
    #[error("{file}: field `{field}` = {value}: {reason}")]
    Invalid {
        /// The file as given.
        file: String,
        /// The field's path, e.g. `vehicle.speed` or `obstacles[1].radius`.
        field: String,
        /// The value found (`(missing)` when absent).
        value: String,
        /// What is wrong and what is expected.
        reason: String,
    },
    /// Neither a readable file nor a preset name.
    #[error("`{name}`: no such scenario file, and not a preset (presets: {presets})")]
    NotFound {
        /// What was asked for.
        name: String,
        /// The preset names.
        presets: String,
    },
}

impl ScenarioError {
    /// A field of `file` that is not right.
    pub fn invalid(file: &str, e: Invalid) -> Self {
        Self::Invalid {
            file: file.to_owned(),
            field: e.field,
            value: e.value,
            reason: e.reason,
        }
    }
}

/// The vehicle: a Dubins airplane (maths §5; `[vehicle]`).
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize, Fields)]
#[serde(deny_unknown_fields)]
pub struct VehicleConfig {
    /// Airspeed v.
    #[field(
        unit("length/s"),
        rule(Positive),
        slider("vehicle speed v", 0.1, 20.0, true)
    )]
    pub speed: f64,
    /// Turn-rate limit ω_max.
    #[serde(rename = "turn_rate_max_deg_s", with = "crate::decl::degrees")]
    #[field(
        degrees_per_s,
        rule(Positive),
        slider("turn-rate limit (°/s)", 1.0, 90.0, true)
    )]
    pub turn_rate_max_rad_s: f64,
    /// Start position.
    #[field(unit("length"))]
    pub start: DVec2,
    /// Start heading, counter-clockwise from +x (east).
    #[serde(rename = "heading_deg", with = "crate::decl::degrees", default)]
    #[field(degrees)]
    pub start_heading_rad: f64,
    /// How the heading follows the command (the seed's is `bang-bang`).
    #[serde(default)]
    pub heading_mode: HeadingMode,
    /// `bang-bang-deadband`'s deadband: the turn rate is held at zero while
    /// the heading error is below it (other modes ignore it).
    #[serde(
        rename = "heading_deadband_deg",
        with = "crate::decl::degrees",
        default = "default_deadband"
    )]
    #[field(
        degrees,
        rule(Within(0.0, 180.0)),
        slider("heading deadband (°)", 0.0, 30.0, false)
    )]
    pub heading_deadband_rad: f64,
}

/// The deadband when the file gives none: 2°.
fn default_deadband() -> f64 {
    2f64.to_radians()
}

impl VehicleConfig {
    /// `R_min = v / ω_max`.
    pub fn min_turn_radius(&self) -> f64 {
        self.speed / self.turn_rate_max_rad_s
    }
}

/// Constant wind (`[wind]`).
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize, Fields)]
#[serde(deny_unknown_fields)]
pub struct Wind {
    /// Wind speed.
    #[serde(default)]
    #[field(
        unit("length/s"),
        rule(NonNegative),
        slider("wind speed", 0.0, 10.0, false)
    )]
    pub speed: f64,
    /// The direction the air moves towards, counter-clockwise from +x.
    #[serde(rename = "direction_deg", with = "crate::decl::degrees", default)]
    #[field(degrees, slider("wind direction (°)", -180.0, 180.0, false))]
    pub direction_rad: f64,
}

impl Wind {
    /// The wind vector `w`.
    pub fn vector(&self) -> DVec2 {
        self.speed * DVec2::from_angle(self.direction_rad)
    }
}

/// A complete scenario (radians inside, degrees in the file).
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize, Fields)]
#[serde(deny_unknown_fields)]
#[fields(rules = Scenario::check_rules)]
pub struct Scenario {
    /// Short name, shown in reports.
    #[serde(default, skip_serializing_if = "String::is_empty")]
    #[field(absent("the file's stem"))]
    pub name: String,
    /// One line on what it shows.
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub description: String,
    /// Fixed time step dt.
    #[field(unit("s"), rule(Positive))]
    pub dt_s: f64,
    /// Duration T; the run has N = round(T/dt) steps (at most 1e8).
    #[field(unit("s"), rule(Positive))]
    pub duration_s: f64,
    /// Which built-in laws fly, side by side, no repeats.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    #[field(absent(
        "a circle: the seed's three; another path: every law that flies it but gvf-blend"
    ))]
    pub laws: Vec<LawKind>,
    /// Tracking band ε of the metrics.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[field(
        unit("length"),
        rule(Positive),
        absent(
            "0.1 r on a circle; 0.05 × the path's size on another closed or bounded path; 0.1 R_min on a line"
        )
    )]
    pub epsilon: Option<f64>,
    /// `peak_abs_error` counts the samples with t_k ≥ this.
    #[serde(default)]
    #[field(unit("s"), rule(NonNegative))]
    pub peak_after_s: f64,
    /// The laws' parameters.
    #[serde(default)]
    pub guidance: GuidanceParams,
    /// The path the vehicles circle (absent: the circle of radius `standoff_radius`).
    #[serde(default)]
    pub path: PathSpec,
    /// The vehicle.
    pub vehicle: VehicleConfig,
    /// The wind.
    #[serde(default)]
    pub wind: Wind,
    /// The target's path (unknown to the guidance).
    pub target: TargetPath,
    /// Obstacles the vehicles must keep out of (maths §4), each with its repulsion.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub obstacles: Vec<Obstacle>,
    /// A delayed, noisy target estimate for the guidance (absent: the truth).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub estimate: Option<EstimateConfig>,
    /// Several vehicles per law, spaced in phase over a radio (absent: one vehicle per law).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub formation: Option<FormationSpec>,
}

impl Scenario {
    fn check_rules(&self, at: &At) -> Result<(), Invalid> {
        let steps = self.duration_s / self.dt_s;
        let bad = |why: String| {
            Err(Invalid::new(
                at.key("duration_s"),
                fmt_num(self.duration_s),
                why,
            ))
        };
        if steps.round() < 1.0 {
            return bad("must be at least one time step (dt_s)".to_owned());
        }
        if steps > MAX_STEPS {
            return bad(format!("asks for more than {MAX_STEPS:e} steps of dt_s"));
        }
        let path = self
            .path
            .build(self.guidance.standoff_radius, &at.sub("path"))?;
        super::sanity::check_zero_set(&path, &at.sub("path"))?;
        let shape = self.path.kind();
        for (i, law) in self.laws.iter().enumerate() {
            if !law.flies(shape) {
                let shapes: Vec<&str> = ShapeKind::ALL
                    .iter()
                    .filter(|&&k| law.flies(k))
                    .map(|k| k.name())
                    .collect();
                let flies = match law {
                    LawKind::Lyapunov => "circles only".to_owned(),
                    LawKind::GvfParametric => {
                        format!("parametric paths only ({})", shapes.join(", "))
                    }
                    _ => format!("implicit paths only ({})", shapes.join(", ")),
                };
                return Err(Invalid::new(
                    at.key(&format!("laws[{i}]")),
                    format!("\"{law}\""),
                    format!("`{law}` flies {flies}, and the path is a {}", shape.name()),
                ));
            }
        }
        if let Some(f) = &self.formation {
            f.check_in(self, &at.sub("formation"))?;
        }
        Ok(())
    }
}

impl Scenario {
    /// `N = round(T/dt)`.
    pub fn steps(&self) -> u64 {
        (self.duration_s / self.dt_s).round() as u64
    }

    /// The path (the scenario is validated, so it builds; an invalid one
    /// gives the unit circle).
    pub fn path(&self) -> PathCurve {
        self.path
            .build(self.guidance.standoff_radius, &At("path".to_owned()))
            .unwrap_or_default()
    }

    /// The path and its geometry (projections, length, curvature): built
    /// once per world, it costs up to tens of ms for a typed curve.
    pub fn geometry(&self) -> Arc<PathGeometry> {
        let path = self.path();
        Arc::new(PathGeometry::new(&path).unwrap_or_else(|_| {
            // A validated scenario's path always has a geometry; the unit
            // circle keeps callers total.
            PathGeometry::new(&PathCurve::default()).unwrap_or_else(|_| unreachable!())
        }))
    }

    /// A length that says how big the path is, for views, markers and
    /// arrows: the circle's radius, half the size of another bounded path,
    /// `R_min` for a line. (Builds the geometry for a path other than a
    /// circle; a world has it at hand: [`crate::sim::World::geometry`].)
    pub fn path_scale(&self) -> f64 {
        match (self.path.kind(), self.guidance.standoff_radius) {
            (ShapeKind::Circle, Some(r)) => r,
            _ => self
                .geometry()
                .size()
                .map_or(self.vehicle.min_turn_radius(), |size| 0.5 * size),
        }
    }

    /// `ε` given the path's geometry: the scenario's, else `0.1 r` on a
    /// circle, `0.05 ×` the path's size on another closed or bounded path
    /// (the same as 0.1 r for a circle), `0.1 R_min` on a line.
    pub fn epsilon_on(&self, geometry: &PathGeometry) -> f64 {
        self.epsilon
            .unwrap_or_else(|| match geometry.path().circle_radius() {
                Some(r) => 0.1 * r,
                None => geometry
                    .size()
                    .map_or(0.1 * self.vehicle.min_turn_radius(), |size| 0.05 * size),
            })
    }

    /// `ε` (see [`Scenario::epsilon_on`]; builds the geometry for a path
    /// other than a circle).
    pub fn epsilon(&self) -> f64 {
        match (
            self.epsilon,
            self.path.kind(),
            self.guidance.standoff_radius,
        ) {
            (Some(e), _, _) => e,
            (None, ShapeKind::Circle, Some(r)) => 0.1 * r,
            _ => self.epsilon_on(&self.geometry()),
        }
    }

    /// The field's constants for this scenario, with the path's geometry.
    pub fn field_config(&self) -> FieldConfig {
        let geometry = self.geometry();
        FieldConfig {
            guidance: self.guidance,
            path: (self.path.kind() != ShapeKind::Circle).then(|| geometry.path().clone()),
            geometry: Some(geometry),
            vehicle_speed: self.vehicle.speed,
            wind: self.wind.vector(),
            obstacles: self.obstacles.clone(),
        }
    }

    /// Reads a scenario file.
    pub fn from_file(path: &Path) -> Result<Self, ScenarioError> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| ScenarioError::Io {
            file: file.clone(),
            message: e.to_string(),
        })?;
        let stem = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        Self::from_toml_str(&text, &file, &stem)
    }

    /// Parses scenario TOML; `file` names it in errors, `default_name` is used
    /// when it has no `name`.
    pub fn from_toml_str(
        text: &str,
        file: &str,
        default_name: &str,
    ) -> Result<Self, ScenarioError> {
        let table: toml::Table =
            text.parse()
                .map_err(|e: toml::de::Error| ScenarioError::Syntax {
                    file: file.to_owned(),
                    message: e.to_string().trim_end().to_owned(),
                })?;
        Self::from_table(
            table,
            &crate::decl::Source::new(text),
            "",
            file,
            default_name,
        )
    }

    /// A scenario from its parsed table (`source` is the text it sits in,
    /// at `prefix`: a sweep file's `[base]`), named `default_name` when it
    /// has no `name`.
    pub fn from_table(
        mut table: toml::Table,
        source: &crate::decl::Source<'_>,
        prefix: &str,
        file: &str,
        default_name: &str,
    ) -> Result<Self, ScenarioError> {
        let shown = table.clone();
        Self::prepare(&mut table).map_err(|e| ScenarioError::invalid(file, e))?;
        let mut scenario: Scenario =
            crate::decl::read_table(table, &shown, source, prefix, PathSpec::file_error)
                .map_err(|e| ScenarioError::invalid(file, e))?;
        if scenario.name.is_empty() {
            scenario.name = default_name.to_owned();
        }
        scenario.fill_laws();
        scenario.validate(file)?;
        Ok(scenario)
    }

    /// The file's table before serde reads it: `laws = []` refused (absent
    /// means the default laws), `[path]`'s shape keys put under their tag.
    pub fn prepare(table: &mut toml::Table) -> Result<(), Invalid> {
        if table
            .get("laws")
            .and_then(toml::Value::as_array)
            .is_some_and(Vec::is_empty)
        {
            return Err(Invalid::new("laws", "[]", "must name at least one law"));
        }
        if let Some(toml::Value::Table(path)) = table.get_mut("path") {
            PathSpec::untag(path);
        }
        Ok(())
    }

    /// No `laws`: on a circle the seed's three, on another path every law
    /// that flies it but gvf-blend (which flies where it is named, so
    /// scenarios written before it fly what they flew).
    pub fn fill_laws(&mut self) {
        if self.laws.is_empty() {
            let shape = self.path.kind();
            self.laws = if shape == ShapeKind::Circle {
                LawKind::SEED.to_vec()
            } else {
                LawKind::ALL
                    .iter()
                    .copied()
                    .filter(|&l| l.flies(shape) && l != LawKind::GvfBlend)
                    .collect()
            };
        }
    }

    /// Checks every value's range; `file` names the source in the error.
    pub fn validate(&self, file: &str) -> Result<(), ScenarioError> {
        crate::decl::check(self, &At::default()).map_err(|e| ScenarioError::invalid(file, e))
    }

    /// The scenario as TOML, in the file format (degrees at the edge). Reading
    /// it back gives the same scenario, bit for bit.
    pub fn to_toml_string(&self) -> String {
        toml::to_string(self).unwrap_or_default()
    }
}
