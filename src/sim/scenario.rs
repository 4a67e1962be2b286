//! Scenarios: what is flown, read from and written to TOML (the format is
//! documented field by field in the README).
//!
//! Degrees live only in the file (`*_deg`, `*_deg_s`); everything in memory is
//! in radians, converted once here. Every error names the file, the field and
//! the value.

use std::path::Path;

use glam::DVec2;

use crate::field::{
    Activation, FieldConfig, GuidanceParams, LawKind, LyapunovMode, Obstacle, Orbit,
};

use super::estimate::EstimateConfig;
use super::target::{AfterLastLeg, Leg, TargetPath};
use super::vehicle::HeadingMode;

/// The most steps a scenario may ask for (`duration_s / dt_s`), so that a typo
/// cannot exhaust memory.
pub const MAX_STEPS: f64 = 1e8;

/// The largest size of any number in a scenario (lengths, speeds, times,
/// gains, angles in degrees): far beyond any real scenario, and small
/// enough that the squares, products and sums over [`MAX_STEPS`] steps of
/// a run stay finite (1e308 coordinates overflowed the metrics to ∞).
pub const MAX_MAGNITUDE: f64 = 1e9;

/// The smallest value of a number that must be positive (a time step, a
/// radius, a speed, a turn rate): ratios by it stay finite (a 1e-310
/// obstacle radius made `min_distance_over_radius` ∞).
pub const MIN_POSITIVE: f64 = 1e-9;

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
    fn invalid(file: &str, field: &str, value: impl ToString, reason: impl ToString) -> Self {
        Self::Invalid {
            file: file.to_owned(),
            field: field.to_owned(),
            value: value.to_string(),
            reason: reason.to_string(),
        }
    }
}

/// The vehicle: a Dubins airplane (maths §5).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VehicleConfig {
    /// Airspeed `v`.
    pub speed: f64,
    /// Turn-rate limit `ω_max` in rad/s.
    pub turn_rate_max_rad_s: f64,
    /// Start position.
    pub start: DVec2,
    /// Start heading in radians.
    pub start_heading_rad: f64,
    /// How the heading follows the command.
    pub heading_mode: HeadingMode,
}

impl VehicleConfig {
    /// `R_min = v / ω_max`.
    pub fn min_turn_radius(&self) -> f64 {
        self.speed / self.turn_rate_max_rad_s
    }
}

/// Constant wind.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Wind {
    /// Wind speed.
    pub speed: f64,
    /// Direction the air moves towards, radians counter-clockwise from +x.
    pub direction_rad: f64,
}

impl Wind {
    /// The wind vector `w`.
    pub fn vector(&self) -> DVec2 {
        self.speed * DVec2::from_angle(self.direction_rad)
    }
}

/// A complete scenario, in radians.
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    /// Short name (the file stem when the file has none).
    pub name: String,
    /// One line on what it shows.
    pub description: String,
    /// Fixed time step `dt`.
    pub dt_s: f64,
    /// Duration `T`; the run has `N = round(T/dt)` steps.
    pub duration_s: f64,
    /// Which built-in laws fly, side by side.
    pub laws: Vec<LawKind>,
    /// Tracking band `ε`; `None` means `0.1 r`.
    pub epsilon: Option<f64>,
    /// `peak_abs_error` counts samples from this time on.
    pub peak_after_s: f64,
    /// The field's parameters.
    pub guidance: GuidanceParams,
    /// The vehicle.
    pub vehicle: VehicleConfig,
    /// The wind.
    pub wind: Wind,
    /// The target's path (unknown to the guidance).
    pub target: TargetPath,
    /// Obstacles.
    pub obstacles: Vec<Obstacle>,
    /// A delayed, noisy target estimate for the guidance (`None`: the truth).
    pub estimate: Option<EstimateConfig>,
}

impl Scenario {
    /// `N = round(T/dt)`.
    pub fn steps(&self) -> u64 {
        (self.duration_s / self.dt_s).round() as u64
    }

    /// `ε`, defaulting to `0.1 r`.
    pub fn epsilon(&self) -> f64 {
        self.epsilon.unwrap_or(0.1 * self.guidance.standoff_radius)
    }

    /// The field's constants for this scenario.
    pub fn field_config(&self) -> FieldConfig {
        FieldConfig {
            guidance: self.guidance,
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
        let scenario = parse(&table, file, default_name)?;
        scenario.validate(file)?;
        Ok(scenario)
    }

    /// Checks every value's range; `file` names the source in the error.
    pub fn validate(&self, file: &str) -> Result<(), ScenarioError> {
        let bad = |field: &str, v: f64, why: &str| {
            Err(ScenarioError::invalid(file, field, fmt_num(v), why))
        };
        // NaN fails every comparison, so it is rejected by each check.
        let positive = |field: &str, v: f64| {
            if (MIN_POSITIVE..=MAX_MAGNITUDE).contains(&v) {
                Ok(())
            } else {
                bad(field, v, "must be a number from 1e-9 to 1e9")
            }
        };
        let non_negative = |field: &str, v: f64| {
            if (0.0..=MAX_MAGNITUDE).contains(&v) {
                Ok(())
            } else {
                bad(field, v, "must be a number ≥ 0 and at most 1e9")
            }
        };
        let finite = |field: &str, v: f64| {
            if v.abs() <= MAX_MAGNITUDE {
                Ok(())
            } else {
                bad(field, v, "must be a number from -1e9 to 1e9")
            }
        };
        // Angles are checked in radians, against the bound converted the same
        // way (the conversion is monotone), so a file's 1e9 passes exactly;
        // the message shows degrees, as the file has them.
        let (min_rad, max_rad) = (MIN_POSITIVE.to_radians(), MAX_MAGNITUDE.to_radians());
        let positive_deg = |field: &str, rad: f64| {
            if (min_rad..=max_rad).contains(&rad) {
                Ok(())
            } else {
                bad(
                    field,
                    degrees_for_file(rad),
                    "must be a number from 1e-9 to 1e9",
                )
            }
        };
        let finite_deg = |field: &str, rad: f64| {
            if rad.abs() <= max_rad {
                Ok(())
            } else {
                bad(
                    field,
                    degrees_for_file(rad),
                    "must be a number from -1e9 to 1e9",
                )
            }
        };
        positive("dt_s", self.dt_s)?;
        positive("duration_s", self.duration_s)?;
        let steps = self.duration_s / self.dt_s;
        if steps.round() < 1.0 {
            return bad(
                "duration_s",
                self.duration_s,
                "must be at least one time step (dt_s)",
            );
        }
        if steps > MAX_STEPS {
            return bad(
                "duration_s",
                self.duration_s,
                &format!("asks for more than {MAX_STEPS:e} steps of dt_s"),
            );
        }
        if self.laws.is_empty() {
            return Err(ScenarioError::invalid(
                file,
                "laws",
                "[]",
                "must name at least one law",
            ));
        }
        for (i, law) in self.laws.iter().enumerate() {
            if self.laws[..i].contains(law) {
                return Err(ScenarioError::invalid(
                    file,
                    &format!("laws[{i}]"),
                    format!("\"{law}\""),
                    "is listed twice",
                ));
            }
        }
        if let Some(e) = self.epsilon {
            positive("epsilon", e)?;
        }
        non_negative("peak_after_s", self.peak_after_s)?;

        let g = &self.guidance;
        positive("guidance.standoff_radius", g.standoff_radius)?;
        non_negative("guidance.g", g.g)?;
        non_negative("guidance.h", g.h)?;
        non_negative("guidance.l", g.l)?;
        non_negative("guidance.plane_offset", g.plane_offset)?;

        let v = &self.vehicle;
        positive("vehicle.speed", v.speed)?;
        positive_deg("vehicle.turn_rate_max_deg_s", v.turn_rate_max_rad_s)?;
        finite("vehicle.start[0]", v.start.x)?;
        finite("vehicle.start[1]", v.start.y)?;
        finite_deg("vehicle.heading_deg", v.start_heading_rad)?;

        non_negative("wind.speed", self.wind.speed)?;
        finite_deg("wind.direction_deg", self.wind.direction_rad)?;

        let t = &self.target;
        finite("target.start[0]", t.start.x)?;
        finite("target.start[1]", t.start.y)?;
        if t.legs.is_empty() {
            return Err(ScenarioError::invalid(
                file,
                "target.legs",
                "[]",
                "needs at least one leg (a still target is one leg of speed 0)",
            ));
        }
        for (i, leg) in t.legs.iter().enumerate() {
            finite_deg(&format!("target.legs[{i}].heading_deg"), leg.heading_rad)?;
            non_negative(&format!("target.legs[{i}].speed"), leg.speed)?;
            positive(&format!("target.legs[{i}].duration_s"), leg.duration_s)?;
        }

        if let Some(e) = &self.estimate {
            non_negative("estimate.position_noise", e.position_noise)?;
            non_negative("estimate.velocity_noise", e.velocity_noise)?;
            non_negative("estimate.delay_s", e.delay_s)?;
        }
        for (i, o) in self.obstacles.iter().enumerate() {
            finite(&format!("obstacles[{i}].center[0]"), o.center.x)?;
            finite(&format!("obstacles[{i}].center[1]"), o.center.y)?;
            positive(&format!("obstacles[{i}].radius"), o.radius)?;
            non_negative(&format!("obstacles[{i}].weight"), o.weight)?;
            positive(&format!("obstacles[{i}].inner_radius"), o.inner_radius)?;
            if o.inner_radius >= o.radius {
                return bad(
                    &format!("obstacles[{i}].inner_radius"),
                    o.inner_radius,
                    &format!(
                        "must be smaller than the obstacle's radius {}",
                        fmt_num(o.radius)
                    ),
                );
            }
        }
        Ok(())
    }

    /// The scenario as TOML, in the file format (degrees at the edge). Reading
    /// it back gives the same scenario, bit for bit.
    pub fn to_toml_string(&self) -> String {
        use toml::Value;
        let num = Value::Float;
        let deg = |rad: f64| Value::Float(degrees_for_file(rad));
        let pair = |v: DVec2| Value::Array(vec![num(v.x), num(v.y)]);
        let mut root = toml::Table::new();
        root.insert("name".into(), Value::String(self.name.clone()));
        if !self.description.is_empty() {
            root.insert(
                "description".into(),
                Value::String(self.description.clone()),
            );
        }
        root.insert("dt_s".into(), num(self.dt_s));
        root.insert("duration_s".into(), num(self.duration_s));
        root.insert(
            "laws".into(),
            Value::Array(
                self.laws
                    .iter()
                    .map(|l| Value::String(l.name().into()))
                    .collect(),
            ),
        );
        if let Some(e) = self.epsilon {
            root.insert("epsilon".into(), num(e));
        }
        root.insert("peak_after_s".into(), num(self.peak_after_s));

        let g = &self.guidance;
        let mut gt = toml::Table::new();
        gt.insert("standoff_radius".into(), num(g.standoff_radius));
        gt.insert("g".into(), num(g.g));
        gt.insert("h".into(), num(g.h));
        gt.insert("l".into(), num(g.l));
        gt.insert("plane_offset".into(), num(g.plane_offset));
        gt.insert("orbit".into(), Value::String(g.orbit.name().into()));
        gt.insert(
            "lyapunov_mode".into(),
            Value::String(g.lyapunov_mode.name().into()),
        );
        root.insert("guidance".into(), Value::Table(gt));

        let v = &self.vehicle;
        let mut vt = toml::Table::new();
        vt.insert("speed".into(), num(v.speed));
        vt.insert("turn_rate_max_deg_s".into(), deg(v.turn_rate_max_rad_s));
        vt.insert("start".into(), pair(v.start));
        vt.insert("heading_deg".into(), deg(v.start_heading_rad));
        vt.insert(
            "heading_mode".into(),
            Value::String(v.heading_mode.name().into()),
        );
        root.insert("vehicle".into(), Value::Table(vt));

        let mut wt = toml::Table::new();
        wt.insert("speed".into(), num(self.wind.speed));
        wt.insert("direction_deg".into(), deg(self.wind.direction_rad));
        root.insert("wind".into(), Value::Table(wt));

        let t = &self.target;
        let mut tt = toml::Table::new();
        tt.insert("start".into(), pair(t.start));
        tt.insert(
            "after_last_leg".into(),
            Value::String(t.after_last_leg.name().into()),
        );
        let legs = t
            .legs
            .iter()
            .map(|l| {
                let mut lt = toml::Table::new();
                lt.insert("heading_deg".into(), deg(l.heading_rad));
                lt.insert("speed".into(), num(l.speed));
                lt.insert("duration_s".into(), num(l.duration_s));
                Value::Table(lt)
            })
            .collect();
        tt.insert("legs".into(), Value::Array(legs));
        root.insert("target".into(), Value::Table(tt));

        if let Some(e) = &self.estimate {
            let mut et = toml::Table::new();
            et.insert("position_noise".into(), num(e.position_noise));
            et.insert("velocity_noise".into(), num(e.velocity_noise));
            et.insert("delay_s".into(), num(e.delay_s));
            et.insert("seed".into(), Value::Integer(e.seed as i64));
            root.insert("estimate".into(), Value::Table(et));
        }
        if !self.obstacles.is_empty() {
            let obs = self
                .obstacles
                .iter()
                .map(|o| {
                    let mut ot = toml::Table::new();
                    ot.insert("center".into(), pair(o.center));
                    ot.insert("radius".into(), num(o.radius));
                    ot.insert("weight".into(), num(o.weight));
                    ot.insert("inner_radius".into(), num(o.inner_radius));
                    ot.insert(
                        "activation".into(),
                        Value::String(o.activation.name().into()),
                    );
                    Value::Table(ot)
                })
                .collect();
            root.insert("obstacles".into(), Value::Array(obs));
        }
        toml::to_string(&root).unwrap_or_default()
    }
}

/// A number as an error message shows it: exponent form where plain
/// decimals would run past 16 digits (1e308, 5e-324).
pub(crate) fn fmt_num(v: f64) -> String {
    if v.is_nan() {
        "nan".to_owned()
    } else if v != 0.0 && v.is_finite() && !(1e-6..1e16).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// The degrees value to write for `rad` such that reading it back
/// (`to_radians`) gives `rad` exactly, when one within a few ulps exists.
pub fn degrees_for_file(rad: f64) -> f64 {
    let d0 = rad.to_degrees();
    let mut lo = d0;
    let mut hi = d0;
    for _ in 0..8 {
        for d in [lo, hi] {
            if d.to_radians() == rad {
                return d;
            }
        }
        lo = lo.next_down();
        hi = hi.next_up();
    }
    d0
}

// ---------------------------------------------------------------------------
// Reading: a small typed walk over the TOML table, so that every message can
// name the field's full path.

struct Fields<'a> {
    file: &'a str,
    path: String,
    table: &'a toml::Table,
    allowed: &'static [&'static str],
}

impl<'a> Fields<'a> {
    fn new(
        file: &'a str,
        path: String,
        table: &'a toml::Table,
        allowed: &'static [&'static str],
    ) -> Result<Self, ScenarioError> {
        let f = Self {
            file,
            path,
            table,
            allowed,
        };
        // Unknown keys first: a misspelt key is the likeliest cause of a
        // "missing" one.
        let mut keys: Vec<&String> = table.keys().collect();
        keys.sort();
        for key in keys {
            if !allowed.contains(&key.as_str()) {
                return Err(ScenarioError::invalid(
                    file,
                    &f.key_path(key),
                    describe(&table[key.as_str()]),
                    format!("unknown field (expected one of: {})", allowed.join(", ")),
                ));
            }
        }
        Ok(f)
    }

    fn key_path(&self, key: &str) -> String {
        if self.path.is_empty() {
            key.to_owned()
        } else {
            format!("{}.{key}", self.path)
        }
    }

    fn err(&self, key: &str, value: impl ToString, reason: impl ToString) -> ScenarioError {
        debug_assert!(self.allowed.contains(&key), "{key} not in the allowed list");
        ScenarioError::invalid(self.file, &self.key_path(key), value, reason)
    }

    fn missing(&self, key: &str, what: &str) -> ScenarioError {
        self.err(key, "(missing)", format!("required: {what}"))
    }

    fn get(&self, key: &str) -> Option<&'a toml::Value> {
        self.table.get(key)
    }

    fn opt_f64(&self, key: &str) -> Result<Option<f64>, ScenarioError> {
        match self.get(key) {
            None => Ok(None),
            Some(v) => as_f64(v)
                .map(Some)
                .ok_or_else(|| self.err(key, describe(v), "expected a number")),
        }
    }

    fn f64_or(&self, key: &str, default: f64) -> Result<f64, ScenarioError> {
        Ok(self.opt_f64(key)?.unwrap_or(default))
    }

    fn req_f64(&self, key: &str, what: &str) -> Result<f64, ScenarioError> {
        self.opt_f64(key)?.ok_or_else(|| self.missing(key, what))
    }

    fn opt_str(&self, key: &str) -> Result<Option<&'a str>, ScenarioError> {
        match self.get(key) {
            None => Ok(None),
            Some(toml::Value::String(s)) => Ok(Some(s)),
            Some(v) => Err(self.err(key, describe(v), "expected a string")),
        }
    }

    fn choice<T: Copy>(
        &self,
        key: &str,
        default: T,
        names: &[&str],
        parse: impl Fn(&str) -> Option<T>,
    ) -> Result<T, ScenarioError> {
        match self.opt_str(key)? {
            None => Ok(default),
            Some(s) => parse(s).ok_or_else(|| {
                self.err(
                    key,
                    format!("\"{s}\""),
                    format!("expected one of: {}", names.join(", ")),
                )
            }),
        }
    }

    fn opt_pair(&self, key: &str) -> Result<Option<DVec2>, ScenarioError> {
        match self.get(key) {
            None => Ok(None),
            Some(v) => {
                let pair = match v {
                    toml::Value::Array(a) if a.len() == 2 => as_f64(&a[0]).zip(as_f64(&a[1])),
                    _ => None,
                };
                pair.map(|(x, y)| Some(DVec2::new(x, y)))
                    .ok_or_else(|| self.err(key, describe(v), "expected [x, y], two numbers"))
            }
        }
    }

    fn req_pair(&self, key: &str, what: &str) -> Result<DVec2, ScenarioError> {
        self.opt_pair(key)?.ok_or_else(|| self.missing(key, what))
    }

    fn opt_table(&self, key: &str) -> Result<Option<&'a toml::Table>, ScenarioError> {
        match self.get(key) {
            None => Ok(None),
            Some(toml::Value::Table(t)) => Ok(Some(t)),
            Some(v) => Err(self.err(key, describe(v), "expected a table")),
        }
    }

    fn req_table(&self, key: &str, what: &str) -> Result<&'a toml::Table, ScenarioError> {
        self.opt_table(key)?.ok_or_else(|| self.missing(key, what))
    }

    fn opt_array(&self, key: &str) -> Result<Option<&'a Vec<toml::Value>>, ScenarioError> {
        match self.get(key) {
            None => Ok(None),
            Some(toml::Value::Array(a)) => Ok(Some(a)),
            Some(v) => Err(self.err(key, describe(v), "expected an array")),
        }
    }

    fn sub(
        &self,
        key: &str,
        t: &'a toml::Table,
        allowed: &'static [&'static str],
    ) -> Result<Fields<'a>, ScenarioError> {
        Fields::new(self.file, self.key_path(key), t, allowed)
    }

    fn element(
        &self,
        key: &str,
        i: usize,
        v: &'a toml::Value,
        allowed: &'static [&'static str],
    ) -> Result<Fields<'a>, ScenarioError> {
        let path = format!("{}[{i}]", self.key_path(key));
        match v {
            toml::Value::Table(t) => Fields::new(self.file, path, t, allowed),
            other => Err(ScenarioError::invalid(
                self.file,
                &path,
                describe(other),
                "expected a table",
            )),
        }
    }
}

fn as_f64(v: &toml::Value) -> Option<f64> {
    match v {
        toml::Value::Float(f) => Some(*f),
        toml::Value::Integer(i) => Some(*i as f64),
        _ => None,
    }
}

/// A TOML value as an error message shows it.
pub(crate) fn describe(v: &toml::Value) -> String {
    match v {
        toml::Value::String(s) => format!("\"{s}\" (a string)"),
        toml::Value::Integer(i) => i.to_string(),
        toml::Value::Float(f) => fmt_num(*f),
        toml::Value::Boolean(b) => format!("{b} (a boolean)"),
        toml::Value::Datetime(d) => format!("{d} (a date)"),
        toml::Value::Array(a) => {
            let inner: Vec<String> = a.iter().take(4).map(describe).collect();
            let more = if a.len() > 4 { ", …" } else { "" };
            format!("[{}{more}]", inner.join(", "))
        }
        toml::Value::Table(_) => "(a table)".to_owned(),
    }
}

fn parse(root: &toml::Table, file: &str, default_name: &str) -> Result<Scenario, ScenarioError> {
    let top = Fields::new(
        file,
        String::new(),
        root,
        &[
            "name",
            "description",
            "dt_s",
            "duration_s",
            "laws",
            "epsilon",
            "peak_after_s",
            "guidance",
            "vehicle",
            "wind",
            "target",
            "obstacles",
            "estimate",
        ],
    )?;
    let name = top.opt_str("name")?.unwrap_or(default_name).to_owned();
    let description = top.opt_str("description")?.unwrap_or_default().to_owned();
    let dt_s = top.req_f64("dt_s", "the time step in seconds")?;
    let duration_s = top.req_f64("duration_s", "the run's duration in seconds")?;
    let laws = match top.opt_array("laws")? {
        None => LawKind::ALL.to_vec(),
        Some(items) => {
            let names: Vec<&str> = LawKind::ALL.iter().map(|l| l.name()).collect();
            items
                .iter()
                .enumerate()
                .map(|(i, v)| match v {
                    toml::Value::String(s) => LawKind::from_name(s).ok_or_else(|| {
                        ScenarioError::invalid(
                            file,
                            &format!("laws[{i}]"),
                            format!("\"{s}\""),
                            format!("unknown law (expected one of: {})", names.join(", ")),
                        )
                    }),
                    other => Err(ScenarioError::invalid(
                        file,
                        &format!("laws[{i}]"),
                        describe(other),
                        "expected a law name (a string)",
                    )),
                })
                .collect::<Result<Vec<_>, _>>()?
        }
    };
    let epsilon = top.opt_f64("epsilon")?;
    let peak_after_s = top.f64_or("peak_after_s", 0.0)?;

    let gt = top.req_table(
        "guidance",
        "a [guidance] table with at least standoff_radius",
    )?;
    let gf = top.sub(
        "guidance",
        gt,
        &[
            "standoff_radius",
            "g",
            "h",
            "l",
            "plane_offset",
            "orbit",
            "lyapunov_mode",
        ],
    )?;
    let guidance = GuidanceParams {
        standoff_radius: gf.req_f64("standoff_radius", "the orbit radius r")?,
        g: gf.f64_or("g", 1.0)?,
        h: gf.f64_or("h", 1.0)?,
        l: gf.f64_or("l", 1.0)?,
        plane_offset: gf.f64_or("plane_offset", 1.0)?,
        orbit: gf.choice("orbit", Orbit::Cw, &["cw", "ccw"], Orbit::from_name)?,
        lyapunov_mode: gf.choice(
            "lyapunov_mode",
            LyapunovMode::Add,
            &["add", "exact"],
            LyapunovMode::from_name,
        )?,
    };

    let vt = top.req_table("vehicle", "a [vehicle] table")?;
    let vf = top.sub(
        "vehicle",
        vt,
        &[
            "speed",
            "turn_rate_max_deg_s",
            "start",
            "heading_deg",
            "heading_mode",
        ],
    )?;
    let vehicle = VehicleConfig {
        speed: vf.req_f64("speed", "the vehicle's airspeed")?,
        turn_rate_max_rad_s: vf
            .req_f64(
                "turn_rate_max_deg_s",
                "the turn-rate limit in degrees per second",
            )?
            .to_radians(),
        start: vf.req_pair("start", "the start position [x, y]")?,
        start_heading_rad: vf.f64_or("heading_deg", 0.0)?.to_radians(),
        heading_mode: vf.choice(
            "heading_mode",
            HeadingMode::BangBang,
            &["bang-bang", "rate-limited"],
            HeadingMode::from_name,
        )?,
    };

    let wind = match top.opt_table("wind")? {
        None => Wind::default(),
        Some(t) => {
            let wf = top.sub("wind", t, &["speed", "direction_deg"])?;
            Wind {
                speed: wf.f64_or("speed", 0.0)?,
                direction_rad: wf.f64_or("direction_deg", 0.0)?.to_radians(),
            }
        }
    };

    let tt = top.req_table("target", "a [target] table with [[target.legs]]")?;
    let tf = top.sub("target", tt, &["start", "after_last_leg", "legs"])?;
    let legs = match tf.opt_array("legs")? {
        None => {
            return Err(tf.missing(
                "legs",
                "a list of [[target.legs]] (a still target is one leg of speed 0)",
            ));
        }
        Some(items) => items
            .iter()
            .enumerate()
            .map(|(i, v)| {
                let lf = tf.element("legs", i, v, &["heading_deg", "speed", "duration_s"])?;
                Ok(Leg {
                    heading_rad: lf.f64_or("heading_deg", 0.0)?.to_radians(),
                    speed: lf.req_f64("speed", "the leg's speed")?,
                    duration_s: lf.req_f64("duration_s", "the leg's duration in seconds")?,
                })
            })
            .collect::<Result<Vec<_>, ScenarioError>>()?,
    };
    let target = TargetPath {
        start: tf.opt_pair("start")?.unwrap_or(DVec2::ZERO),
        legs,
        after_last_leg: tf.choice(
            "after_last_leg",
            AfterLastLeg::Stop,
            &["stop", "hold"],
            AfterLastLeg::from_name,
        )?,
    };

    let obstacles = match top.opt_array("obstacles")? {
        None => Vec::new(),
        Some(items) => items
            .iter()
            .enumerate()
            .map(|(i, v)| {
                let of = top.element(
                    "obstacles",
                    i,
                    v,
                    &["center", "radius", "weight", "inner_radius", "activation"],
                )?;
                Ok(Obstacle {
                    center: of.req_pair("center", "the obstacle's centre [x, y]")?,
                    radius: of.req_f64("radius", "the obstacle's keep-out radius R")?,
                    weight: of.f64_or("weight", 1.0)?,
                    inner_radius: of.f64_or("inner_radius", Obstacle::DEFAULT_INNER_RADIUS)?,
                    activation: of.choice(
                        "activation",
                        Activation::Paper,
                        &["paper", "seed-code"],
                        Activation::from_name,
                    )?,
                })
            })
            .collect::<Result<Vec<_>, ScenarioError>>()?,
    };

    let estimate = match top.opt_table("estimate")? {
        None => None,
        Some(t) => {
            let ef = top.sub(
                "estimate",
                t,
                &["position_noise", "velocity_noise", "delay_s", "seed"],
            )?;
            let seed = match ef.get("seed") {
                None => 0,
                Some(toml::Value::Integer(i)) if *i >= 0 => *i as u64,
                Some(v) => return Err(ef.err("seed", describe(v), "expected an integer ≥ 0")),
            };
            Some(EstimateConfig {
                position_noise: ef.f64_or("position_noise", 0.0)?,
                velocity_noise: ef.f64_or("velocity_noise", 0.0)?,
                delay_s: ef.f64_or("delay_s", 0.0)?,
                seed,
            })
        }
    };

    Ok(Scenario {
        name,
        description,
        dt_s,
        duration_s,
        laws,
        epsilon,
        peak_after_s,
        guidance,
        vehicle,
        wind,
        target,
        obstacles,
        estimate,
    })
}
