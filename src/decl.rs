//! Declarations: the scenario's sections are plain structs that serde's
//! derives read and write, and `#[derive(Fields)]` (the `circumnav-derive`
//! crate) lists each field with its key, doc line and [`Meta`] (unit, rule,
//! slider). One walk over those lists serves every face that needs the
//! fields one by one: range checks ([`check`]), parameter paths for sweeps
//! and sliders ([`get_path`], [`set_path`], [`info_path`], [`all_paths`]),
//! choices ([`choice_path`]) and the README's table ([`markdown_table`]).
//!
//! Degrees live only in the file: a field `*_rad` in memory is read and
//! written in degrees by `#[serde(with = "crate::decl::degrees")]`, declared
//! `#[field(degrees)]`.

pub use circumnav_derive::{Fields, Metrics};

pub use crate::choice::Choice;

/// The largest size of any number in a scenario file: beyond it the
/// simulation's products overflow (a 1e308 coordinate flew to ∞).
pub const MAX_MAGNITUDE: f64 = 1e9;

/// The smallest value of a number that must be positive (a time step, a
/// radius, a speed): ratios by it stay finite.
pub const MIN_POSITIVE: f64 = 1e-9;

/// What a number must satisfy, in the file's units (besides being finite
/// and at most [`MAX_MAGNITUDE`] in size, which every number must be).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Rule {
    /// Any finite number.
    Finite,
    /// A finite number > 0.
    Positive,
    /// A finite number ≥ 0.
    NonNegative,
    /// A finite number in `[lo, hi]`.
    Within(f64, f64),
    /// A finite number in `(lo, hi)`.
    Between(f64, f64),
    /// A whole number in `[lo, hi]`.
    Whole(f64, f64),
}

impl Rule {
    /// `Ok` when `v` satisfies the rule, else what was expected.
    pub fn check(self, v: f64) -> Result<(), String> {
        self.check_in(v, |b| b)
    }

    /// The same check on a value held in other units than the file's:
    /// `unit` converts each bound (degrees to radians), so a bound the file
    /// gives exactly passes exactly.
    pub fn check_in(self, v: f64, unit: impl Fn(f64) -> f64) -> Result<(), String> {
        let bounded = v.abs() <= unit(MAX_MAGNITUDE) || matches!(self, Self::Whole(..));
        let ok = bounded
            && v.is_finite()
            && match self {
                Self::Finite => true,
                Self::Positive => v >= unit(MIN_POSITIVE),
                Self::NonNegative => v >= 0.0,
                Self::Within(lo, hi) => (unit(lo)..=unit(hi)).contains(&v),
                Self::Between(lo, hi) => v > unit(lo) && v < unit(hi),
                Self::Whole(lo, hi) => v.fract() == 0.0 && (lo..=hi).contains(&v),
            };
        if ok {
            Ok(())
        } else {
            Err(format!("must be {}", self.text()))
        }
    }

    /// The rule in words (`a number from 1e-9 to 1e9`).
    pub fn text(self) -> String {
        match self {
            Self::Finite => "a number from -1e9 to 1e9".to_owned(),
            Self::Positive => "a number from 1e-9 to 1e9".to_owned(),
            Self::NonNegative => "a number ≥ 0 and at most 1e9".to_owned(),
            Self::Within(lo, hi) => format!("a number from {lo} to {hi}"),
            Self::Between(lo, hi) => format!("a number strictly between {lo} and {hi}"),
            Self::Whole(lo, hi) => format!("a whole number from {lo} to {hi}"),
        }
    }

    /// The rule as the README's table shows it (`> 0`).
    pub fn short(self) -> String {
        match self {
            Self::Finite => String::new(),
            Self::Positive => "> 0".to_owned(),
            Self::NonNegative => "≥ 0".to_owned(),
            Self::Within(lo, hi) => format!("{lo} to {hi}"),
            Self::Between(lo, hi) => format!("in ({lo}, {hi})"),
            Self::Whole(lo, hi) => format!("whole, {lo} to {hi}"),
        }
    }
}

/// A slider in the app, in the file's units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Slider {
    /// The slider's label (tests find sliders by it).
    pub label: &'static str,
    /// Smallest value.
    pub lo: f64,
    /// Largest value.
    pub hi: f64,
    /// Logarithmic (the range spans decades).
    pub log: bool,
}

/// What is declared about a field besides its key and type, written as
/// builder calls in `#[field(...)]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Meta {
    /// One line on what it is (the field's doc comment).
    pub doc: &'static str,
    /// The unit in memory (`length`, `rad/s`; empty for a pure number).
    pub unit: &'static str,
    /// Whether the file holds it in degrees (memory: radians).
    pub degrees: bool,
    /// Valid values (numbers, in the file's units).
    pub rule: Rule,
    /// The app's slider, if it has one.
    pub slider: Option<Slider>,
    /// What an absent key means, in words, where it is not a plain default
    /// value (`the file's stem`, `required for a circle`).
    pub absent: Option<&'static str>,
}

impl Meta {
    /// Nothing declared yet.
    pub const fn new() -> Self {
        Self {
            doc: "",
            unit: "",
            degrees: false,
            rule: Rule::Finite,
            slider: None,
            absent: None,
        }
    }
    /// With this doc line.
    pub const fn with_doc(mut self, doc: &'static str) -> Self {
        self.doc = doc;
        self
    }
    /// In this unit.
    pub const fn unit(mut self, unit: &'static str) -> Self {
        self.unit = unit;
        self
    }
    /// Radians in memory, degrees in the file.
    pub const fn degrees(mut self) -> Self {
        self.degrees = true;
        self.unit = "rad";
        self
    }
    /// Radians per second in memory, degrees per second in the file.
    pub const fn degrees_per_s(mut self) -> Self {
        self.degrees = true;
        self.unit = "rad/s";
        self
    }
    /// Must satisfy `rule` (in the file's units).
    pub const fn rule(mut self, rule: Rule) -> Self {
        self.rule = rule;
        self
    }
    /// Shown as a slider from `lo` to `hi` (file units).
    pub const fn slider(mut self, label: &'static str, lo: f64, hi: f64, log: bool) -> Self {
        self.slider = Some(Slider { label, lo, hi, log });
        self
    }
    /// Absent means what `how` says.
    pub const fn absent(mut self, how: &'static str) -> Self {
        self.absent = Some(how);
        self
    }
}

impl Default for Meta {
    fn default() -> Self {
        Self::new()
    }
}

/// One field as the walk sees it: key, declaration and default.
pub struct Decl {
    /// The key in the file.
    pub key: &'static str,
    /// The default as the README shows it (`None`: required, or absent
    /// means what [`Meta::absent`] says).
    pub default: Option<fn(&Decl) -> String>,
    /// Everything else.
    pub meta: Meta,
}

/// A field that is missing, unknown, of the wrong type or out of range, by
/// its full key path.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Invalid {
    /// The key path, e.g. `vehicle.speed` or `obstacles[1].radius`.
    pub field: String,
    /// The value found, as the file shows it (`(missing)` when absent).
    pub value: String,
    /// What is wrong and what is expected.
    pub reason: String,
}

impl Invalid {
    /// An invalid field.
    pub fn new(
        field: impl Into<String>,
        value: impl Into<String>,
        reason: impl Into<String>,
    ) -> Self {
        Self {
            field: field.into(),
            value: value.into(),
            reason: reason.into(),
        }
    }
}

/// A key path being built (`target.legs[2].speed`).
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct At(pub String);

impl At {
    /// The path of `key` inside this one.
    pub fn key(&self, key: &str) -> String {
        if self.0.is_empty() {
            key.to_owned()
        } else {
            format!("{}.{key}", self.0)
        }
    }
    /// The section `key` inside this one.
    pub fn sub(&self, key: &str) -> At {
        At(self.key(key))
    }
    /// Element `i` of the list `key` inside this one.
    pub fn item(&self, key: &str, i: usize) -> At {
        At(format!("{}[{i}]", self.key(key)))
    }
}

/// A number as messages and the README show it: `nan` for NaN, exponent
/// form outside [1e-6, 1e16) so that 1e308 is not 309 digits.
pub fn fmt_num(v: f64) -> String {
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
    let (mut lo, mut hi) = (d0, d0);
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

/// Radians in memory, degrees in the file: `#[serde(with = "crate::decl::degrees")]`.
pub mod degrees {
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    /// Writes `rad` as degrees that read back to it exactly.
    pub fn serialize<S: Serializer>(rad: &f64, s: S) -> Result<S::Ok, S::Error> {
        super::degrees_for_file(*rad).serialize(s)
    }
    /// Reads degrees as radians.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
        f64::deserialize(d).map(f64::to_radians)
    }
}

/// The most characters of a text value an error message echoes.
pub const MAX_ECHO: usize = 80;

/// Text as an error message echoes it: quoted, and cut to [`MAX_ECHO`]
/// characters with its length said when longer.
pub fn quoted(text: &str) -> String {
    let n = text.chars().count();
    if n <= MAX_ECHO {
        format!("\"{text}\"")
    } else {
        let head: String = text.chars().take(MAX_ECHO).collect();
        format!("\"{head}…\" ({n} characters)")
    }
}

/// A TOML value as an error message shows it.
pub fn describe(v: &toml::Value) -> String {
    match v {
        toml::Value::String(s) => format!("{} (a string)", quoted(s)),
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

mod walk;
pub use walk::*;

mod file;
pub use file::*;

/// The default `1` (`#[serde(default = "crate::decl::one")]`).
pub fn one() -> f64 {
    1.0
}

mod metric;
pub use metric::*;
