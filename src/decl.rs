//! Declarations: every scenario parameter is written down once, and every
//! face of the product reads that one declaration.
//!
//! A scenario section (`[guidance]`, `[vehicle]`, `[[obstacles]]`, …) is
//! declared with [`section!`]: each field names its key in the file, its type
//! and a [`Meta`] (unit, unit in the file, default, valid range or rule, a
//! slider for the app, one doc line). From that the macro makes
//! - the section's type, as the simulation uses it (radians inside);
//! - its file form, a serde struct whose every key is optional and unknown
//!   keys are refused (`deny_unknown_fields`), read by the `toml` crate;
//! - the conversion between the two (defaults, required keys, degrees at the
//!   file's edge, converted once here);
//! - a table of [`Entry`]s, one per field, from which the validation, the
//!   TOML writer, the sweep's parameter paths, the app's sliders and the
//!   README's scenario table all come.
//!
//! Adding a plain numeric parameter is one line in a `section!` plus its use
//! in the maths.

use glam::DVec2;
use serde::{Serialize, de::DeserializeOwned};

/// The largest size of any number in a scenario file: beyond it the
/// simulation's products overflow (a 1e308 coordinate flew to ∞).
pub const MAX_MAGNITUDE: f64 = 1e9;

/// The smallest value of a number that must be positive (a time step, a
/// radius, a speed): ratios by it stay finite (a 1e-310 obstacle radius made
/// `min_distance_over_radius` ∞).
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
    /// `unit` converts each bound (e.g. degrees to radians), so a bound the
    /// file gives exactly passes exactly.
    pub fn check_in(self, v: f64, unit: impl Fn(f64) -> f64) -> Result<(), String> {
        let max = unit(MAX_MAGNITUDE);
        let bounded = v.abs() <= max || matches!(self, Self::Whole(..));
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

    /// The rule in words (`a finite number > 0`).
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

/// When a key may be left out, and what it then is (memory units).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Default {
    /// The file must give it.
    Required,
    /// This number.
    Num(f64),
    /// This point.
    Point(f64, f64),
    /// This whole number.
    Whole(u64),
    /// This name (a choice) or text.
    Name(&'static str),
    /// Absent means "derived from other values"; the words say how.
    Derived(&'static str),
}

/// What is declared about one field besides its name and type.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Meta {
    /// One line on what it is.
    pub doc: &'static str,
    /// The unit in memory (`length`, `rad/s`, `1` for a pure number).
    pub unit: &'static str,
    /// Whether the file holds it in degrees (memory: radians).
    pub degrees: bool,
    /// What an absent key means.
    pub default: Default,
    /// Valid values (numbers, in the file's units).
    pub rule: Rule,
    /// The app's slider, if it has one.
    pub slider: Option<Slider>,
    /// The shapes (variants of the section) the key belongs to; empty: all.
    pub only_for: &'static [&'static str],
}

impl std::default::Default for Meta {
    fn default() -> Self {
        Self::new()
    }
}

impl Meta {
    /// A field with default `Required`, no rule beyond finiteness, no slider
    /// (its doc line is the field's doc comment, set by [`section!`]).
    pub const fn new() -> Self {
        Self {
            doc: "",
            unit: "",
            degrees: false,
            default: Default::Required,
            rule: Rule::Finite,
            slider: None,
            only_for: &[],
        }
    }

    /// With this doc line (leading blanks and a final full stop dropped).
    pub const fn with_doc(mut self, doc: &'static str) -> Self {
        let doc = doc.trim_ascii();
        self.doc = match doc.as_bytes() {
            [.., b'.'] => match doc.split_at_checked(doc.len() - 1) {
                Some((head, _)) => head,
                None => doc,
            },
            _ => doc,
        };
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

    /// Defaults to the number `v` (memory units).
    pub const fn or(mut self, v: f64) -> Self {
        self.default = Default::Num(v);
        self
    }

    /// Defaults to the point `[x, y]`.
    pub const fn or_point(mut self, x: f64, y: f64) -> Self {
        self.default = Default::Point(x, y);
        self
    }

    /// Defaults to the whole number `v`.
    pub const fn or_whole(mut self, v: u64) -> Self {
        self.default = Default::Whole(v);
        self
    }

    /// Defaults to the choice (or text) `name`.
    pub const fn or_name(mut self, name: &'static str) -> Self {
        self.default = Default::Name(name);
        self
    }

    /// Absent means derived, as `how` says.
    pub const fn derived(mut self, how: &'static str) -> Self {
        self.default = Default::Derived(how);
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

    /// Belongs only to these variants of the section.
    pub const fn only_for(mut self, variants: &'static [&'static str]) -> Self {
        self.only_for = variants;
        self
    }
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

pub use crate::choice::Choice;

/// One segment of a parameter path: `obstacles[1].center[0]` is
/// `obstacles`, `1`, `center`, `0`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Seg<'a> {
    /// A key.
    Key(&'a str),
    /// An index into a list or a point.
    Index(usize),
}

/// Splits a parameter path into segments (`None`: not a path).
pub fn parse_path(path: &str) -> Option<Vec<Seg<'_>>> {
    let mut out = Vec::new();
    for part in path.split('.') {
        let (name, mut rest) = match part.find('[') {
            Some(i) => (&part[..i], &part[i..]),
            None => (part, ""),
        };
        if name.is_empty() {
            return None;
        }
        out.push(Seg::Key(name));
        while !rest.is_empty() {
            let close = rest.find(']')?;
            let idx = rest.strip_prefix('[')?.get(..close - 1)?.parse().ok()?;
            out.push(Seg::Index(idx));
            rest = &rest[close + 1..];
        }
    }
    Some(out)
}

/// The facts about one addressable number (a sweep path, a slider).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Info {
    /// Its field's declaration.
    pub meta: Meta,
}

/// A row of the README's scenario table.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Row {
    /// Where it is (`` [guidance] `g` ``).
    pub field: String,
    /// Whether the file must give it.
    pub required: bool,
    /// The default, as shown.
    pub default: String,
    /// What it is: doc, kind, unit, rule.
    pub meaning: String,
}

fn meaning(meta: &Meta, kind: &str) -> String {
    let mut m = meta.doc.to_owned();
    let mut extra = Vec::new();
    if kind != "number" && !kind.is_empty() {
        extra.push(kind.to_owned());
    }
    if meta.degrees {
        extra.push(if meta.unit == "rad/s" { "°/s" } else { "°" }.to_owned());
    } else if !meta.unit.is_empty() && meta.unit != "1" {
        extra.push(meta.unit.to_owned());
    }
    let rule = meta.rule.short();
    if !rule.is_empty() {
        extra.push(rule);
    }
    if !meta.only_for.is_empty() {
        extra.push(format!("shapes: {}", meta.only_for.join(", ")));
    }
    if !extra.is_empty() {
        m.push_str(&format!(" ({})", extra.join("; ")));
    }
    m
}

/// How a type of field is read from and written to the file, checked, and
/// seen by sweeps, sliders and the README.
pub trait Value: Sized + Clone {
    /// Its type in the file form.
    type File: Serialize + DeserializeOwned + Clone;
    /// From a value the file gives; `at` is its key path.
    fn from_file(file: Self::File, meta: &Meta, at: &str) -> Result<Self, Invalid>;
    /// The value a default stands for (`None`: the key is required).
    fn from_default(default: Default) -> Option<Self>;
    /// The file's value (`None`: leave the key out).
    fn write(&self, meta: &Meta) -> Option<Self::File>;
    /// Checks the rule; `at` is the key path.
    fn check(&self, _meta: &Meta, _at: &str) -> Result<(), Invalid> {
        Ok(())
    }
    /// The number at `rest` inside this value, in the file's units.
    fn get_at(&self, _meta: &Meta, _rest: &[Seg<'_>]) -> Result<f64, String> {
        Err("is not a number".to_owned())
    }
    /// Sets the number at `rest` (file units).
    fn set_at(&mut self, _meta: &Meta, _rest: &[Seg<'_>], _v: f64) -> Result<(), String> {
        Err("is not a number".to_owned())
    }
    /// What is declared about the number at `rest` (checked on the type
    /// alone, so a path can be checked before any scenario exists).
    fn info(_meta: &Meta, _rest: &[Seg<'_>]) -> Result<Info, String> {
        Err("is not a number".to_owned())
    }
    /// Every number path inside a value of this type, below `prefix`.
    fn paths(_prefix: &str, _out: &mut Vec<String>) {}
    /// The choice at `rest` inside this value: its current name and every
    /// name it can take.
    fn choice_at(&self, _rest: &[Seg<'_>]) -> Result<(&'static str, Vec<&'static str>), String> {
        Err("is not a choice".to_owned())
    }
    /// Sets the choice at `rest` by name.
    fn set_choice_at(&mut self, _rest: &[Seg<'_>], _name: &str) -> Result<(), String> {
        Err("is not a choice".to_owned())
    }
    /// Every choice path inside a value of this type, below `prefix`.
    fn choice_paths(_prefix: &str, _out: &mut Vec<String>) {}
    /// The README rows for this field (`key`) inside section `section`.
    fn rows(section: &str, key: &str, meta: &Meta, out: &mut Vec<Row>) {
        let field = if section.is_empty() {
            format!("`{key}`")
        } else {
            format!("{section} `{key}`")
        };
        out.push(Row {
            field,
            required: matches!(meta.default, Default::Required),
            default: default_text(meta),
            meaning: meaning(meta, &Self::kind()),
        });
    }
    /// The kind of value, for the README (`number`, `` `cw` or `ccw` ``).
    fn kind() -> String;

    /// From the file's value (`None`: absent), applying the default.
    fn read(file: Option<Self::File>, meta: &Meta, at: &str) -> Result<Self, Invalid> {
        match file {
            Some(f) => Self::from_file(f, meta, at),
            None => Self::from_default(meta.default)
                .ok_or_else(|| Invalid::new(at, "(missing)", format!("required: {}", meta.doc))),
        }
    }
}

/// The default as the README shows it (in the file's units).
pub fn default_text(meta: &Meta) -> String {
    match meta.default {
        Default::Required => String::new(),
        Default::Num(v) => fmt_num(to_file(meta.degrees, v)),
        Default::Point(x, y) => format!("`[{}, {}]`", fmt_num(x), fmt_num(y)),
        Default::Whole(v) => v.to_string(),
        Default::Name("") => "\"\"".to_owned(),
        Default::Name(n) => format!("`{n}`"),
        Default::Derived(how) => how.to_owned(),
    }
}

fn to_file(degrees: bool, v: f64) -> f64 {
    if degrees { degrees_for_file(v) } else { v }
}

fn from_file(degrees: bool, v: f64) -> f64 {
    if degrees { v.to_radians() } else { v }
}

/// Checks a number held in memory units (radians for a degree field,
/// against the rule's bounds converted likewise); the message shows the
/// file's value.
fn check_num(meta: &Meta, at: &str, v: f64) -> Result<(), Invalid> {
    let checked = if meta.degrees {
        meta.rule.check_in(v, f64::to_radians)
    } else {
        meta.rule.check(v)
    };
    checked.map_err(|reason| Invalid::new(at, fmt_num(to_file(meta.degrees, v)), reason))
}

fn leaf(rest: &[Seg<'_>]) -> Result<(), String> {
    if rest.is_empty() {
        Ok(())
    } else {
        Err("is a number: nothing is inside it".to_owned())
    }
}

impl Value for f64 {
    type File = f64;
    fn from_file(v: f64, meta: &Meta, _: &str) -> Result<Self, Invalid> {
        Ok(from_file(meta.degrees, v))
    }
    fn from_default(d: Default) -> Option<Self> {
        match d {
            Default::Num(v) => Some(v),
            _ => None,
        }
    }
    fn write(&self, meta: &Meta) -> Option<f64> {
        Some(to_file(meta.degrees, *self))
    }
    fn check(&self, meta: &Meta, at: &str) -> Result<(), Invalid> {
        check_num(meta, at, *self)
    }
    fn get_at(&self, meta: &Meta, rest: &[Seg<'_>]) -> Result<f64, String> {
        leaf(rest)?;
        Ok(to_file(meta.degrees, *self))
    }
    fn set_at(&mut self, meta: &Meta, rest: &[Seg<'_>], v: f64) -> Result<(), String> {
        leaf(rest)?;
        *self = from_file(meta.degrees, v);
        Ok(())
    }
    fn info(meta: &Meta, rest: &[Seg<'_>]) -> Result<Info, String> {
        leaf(rest)?;
        Ok(Info { meta: *meta })
    }
    fn paths(prefix: &str, out: &mut Vec<String>) {
        out.push(prefix.to_owned());
    }
    fn kind() -> String {
        "number".to_owned()
    }
}

/// An optional number: absent means "derived" (the default says how).
impl Value for Option<f64> {
    type File = f64;
    fn from_file(v: f64, meta: &Meta, _: &str) -> Result<Self, Invalid> {
        Ok(Some(from_file(meta.degrees, v)))
    }
    fn from_default(d: Default) -> Option<Self> {
        match d {
            Default::Num(v) => Some(Some(v)),
            Default::Derived(_) => Some(None),
            _ => None,
        }
    }
    fn write(&self, meta: &Meta) -> Option<f64> {
        self.map(|v| to_file(meta.degrees, v))
    }
    fn check(&self, meta: &Meta, at: &str) -> Result<(), Invalid> {
        self.map_or(Ok(()), |v| check_num(meta, at, v))
    }
    fn get_at(&self, meta: &Meta, rest: &[Seg<'_>]) -> Result<f64, String> {
        leaf(rest)?;
        self.map(|v| to_file(meta.degrees, v))
            .ok_or_else(|| format!("is not set (derived: {})", default_text(meta)))
    }
    fn set_at(&mut self, meta: &Meta, rest: &[Seg<'_>], v: f64) -> Result<(), String> {
        leaf(rest)?;
        *self = Some(from_file(meta.degrees, v));
        Ok(())
    }
    fn info(meta: &Meta, rest: &[Seg<'_>]) -> Result<Info, String> {
        leaf(rest)?;
        Ok(Info { meta: *meta })
    }
    fn paths(prefix: &str, out: &mut Vec<String>) {
        out.push(prefix.to_owned());
    }
    fn kind() -> String {
        "number".to_owned()
    }
}

fn coordinate(rest: &[Seg<'_>]) -> Result<usize, String> {
    match rest {
        [Seg::Index(i)] if *i < 2 => Ok(*i),
        _ => Err("is a point: address its coordinates as [0] and [1]".to_owned()),
    }
}

/// A point `[x, y]`.
impl Value for DVec2 {
    type File = Vec<f64>;
    fn from_file(v: Vec<f64>, _: &Meta, at: &str) -> Result<Self, Invalid> {
        match v[..] {
            [x, y] => Ok(DVec2::new(x, y)),
            _ => Err(Invalid::new(
                at,
                format!(
                    "[{}]",
                    v.iter().map(|x| fmt_num(*x)).collect::<Vec<_>>().join(", ")
                ),
                "expected [x, y], two numbers",
            )),
        }
    }
    fn from_default(d: Default) -> Option<Self> {
        match d {
            Default::Point(x, y) => Some(DVec2::new(x, y)),
            _ => None,
        }
    }
    fn write(&self, _: &Meta) -> Option<Vec<f64>> {
        Some(vec![self.x, self.y])
    }
    fn check(&self, meta: &Meta, at: &str) -> Result<(), Invalid> {
        check_num(meta, &format!("{at}[0]"), self.x)?;
        check_num(meta, &format!("{at}[1]"), self.y)
    }
    fn get_at(&self, _: &Meta, rest: &[Seg<'_>]) -> Result<f64, String> {
        Ok(self.to_array()[coordinate(rest)?])
    }
    fn set_at(&mut self, _: &Meta, rest: &[Seg<'_>], v: f64) -> Result<(), String> {
        match coordinate(rest)? {
            0 => self.x = v,
            _ => self.y = v,
        }
        Ok(())
    }
    fn info(meta: &Meta, rest: &[Seg<'_>]) -> Result<Info, String> {
        coordinate(rest)?;
        Ok(Info { meta: *meta })
    }
    fn paths(prefix: &str, out: &mut Vec<String>) {
        out.push(format!("{prefix}[0]"));
        out.push(format!("{prefix}[1]"));
    }
    fn kind() -> String {
        "`[x, y]`".to_owned()
    }
}

/// A whole number (seeds, counts).
impl Value for u64 {
    type File = i64;
    fn from_file(v: i64, _: &Meta, at: &str) -> Result<Self, Invalid> {
        u64::try_from(v).map_err(|_| Invalid::new(at, v.to_string(), "must be a whole number ≥ 0"))
    }
    fn from_default(d: Default) -> Option<Self> {
        match d {
            Default::Whole(v) => Some(v),
            _ => None,
        }
    }
    fn write(&self, _: &Meta) -> Option<i64> {
        i64::try_from(*self).ok()
    }
    fn check(&self, meta: &Meta, at: &str) -> Result<(), Invalid> {
        // A whole number without a rule of its own may take any value a
        // TOML integer can (seeds).
        let rule = match meta.rule {
            Rule::Finite => Rule::Whole(0.0, i64::MAX as f64),
            r => r,
        };
        rule.check(*self as f64)
            .map_err(|reason| Invalid::new(at, self.to_string(), reason))
    }
    fn get_at(&self, _: &Meta, rest: &[Seg<'_>]) -> Result<f64, String> {
        leaf(rest)?;
        Ok(*self as f64)
    }
    fn set_at(&mut self, _: &Meta, rest: &[Seg<'_>], v: f64) -> Result<(), String> {
        leaf(rest)?;
        if !(v.fract() == 0.0 && (0.0..9.0e15).contains(&v)) {
            return Err(format!("{}: must be a whole number ≥ 0", fmt_num(v)));
        }
        *self = v as u64;
        Ok(())
    }
    fn info(meta: &Meta, rest: &[Seg<'_>]) -> Result<Info, String> {
        leaf(rest)?;
        Ok(Info { meta: *meta })
    }
    fn paths(prefix: &str, out: &mut Vec<String>) {
        out.push(prefix.to_owned());
    }
    fn kind() -> String {
        "whole number".to_owned()
    }
}

/// Text (left out of the file when empty).
impl Value for String {
    type File = String;
    fn from_file(v: String, _: &Meta, _: &str) -> Result<Self, Invalid> {
        Ok(v)
    }
    fn from_default(d: Default) -> Option<Self> {
        match d {
            Default::Name(n) => Some(n.to_owned()),
            Default::Derived(_) => Some(String::new()),
            _ => None,
        }
    }
    fn write(&self, _: &Meta) -> Option<String> {
        (!self.is_empty()).then(|| self.clone())
    }
    fn kind() -> String {
        "text".to_owned()
    }
}

/// A choice, by name.
impl<C: Choice + Serialize + DeserializeOwned> Value for C {
    type File = C;
    fn from_file(v: C, _: &Meta, _: &str) -> Result<Self, Invalid> {
        Ok(v)
    }
    fn from_default(d: Default) -> Option<Self> {
        match d {
            Default::Name(n) => C::from_name(n),
            _ => None,
        }
    }
    fn write(&self, _: &Meta) -> Option<C> {
        Some(*self)
    }
    fn choice_at(&self, rest: &[Seg<'_>]) -> Result<(&'static str, Vec<&'static str>), String> {
        leaf(rest)?;
        Ok((self.name(), C::ALL.iter().map(|c| c.name()).collect()))
    }
    fn set_choice_at(&mut self, rest: &[Seg<'_>], name: &str) -> Result<(), String> {
        leaf(rest)?;
        *self = C::from_name(name)
            .ok_or_else(|| format!("\"{name}\": expected one of {}", C::names()))?;
        Ok(())
    }
    fn choice_paths(prefix: &str, out: &mut Vec<String>) {
        out.push(prefix.to_owned());
    }
    fn kind() -> String {
        C::ALL
            .iter()
            .map(|c| format!("`{}`", c.name()))
            .collect::<Vec<_>>()
            .join(" or ")
    }
}

/// A list of sections (`[[target.legs]]`, `[[obstacles]]`); left out of the
/// file when empty.
impl<S: Section> Value for Vec<S> {
    type File = Vec<S::File>;
    fn from_file(items: Vec<S::File>, _: &Meta, at: &str) -> Result<Self, Invalid> {
        items
            .into_iter()
            .enumerate()
            .map(|(i, f)| S::from_file(f, &At(format!("{at}[{i}]"))))
            .collect()
    }
    fn from_default(d: Default) -> Option<Self> {
        matches!(d, Default::Derived(_)).then(Vec::new)
    }
    fn write(&self, _: &Meta) -> Option<Self::File> {
        (!self.is_empty()).then(|| self.iter().map(Section::to_file).collect())
    }
    fn check(&self, _: &Meta, at: &str) -> Result<(), Invalid> {
        self.iter()
            .enumerate()
            .try_for_each(|(i, s)| s.check(&At(format!("{at}[{i}]"))))
    }
    fn get_at(&self, _: &Meta, rest: &[Seg<'_>]) -> Result<f64, String> {
        match rest {
            [Seg::Index(i), more @ ..] => self
                .get(*i)
                .ok_or_else(|| list_len_error(*i, self.len()))?
                .get_path(more),
            _ => Err("is a list: address an item as [i]".to_owned()),
        }
    }
    fn set_at(&mut self, _: &Meta, rest: &[Seg<'_>], v: f64) -> Result<(), String> {
        let len = self.len();
        match rest {
            [Seg::Index(i), more @ ..] => self
                .get_mut(*i)
                .ok_or_else(|| list_len_error(*i, len))?
                .set_path(more, v),
            _ => Err("is a list: address an item as [i]".to_owned()),
        }
    }
    fn info(_: &Meta, rest: &[Seg<'_>]) -> Result<Info, String> {
        match rest {
            [Seg::Index(_), more @ ..] => S::info_path(more),
            _ => Err("is a list: address an item as [i]".to_owned()),
        }
    }
    fn paths(prefix: &str, out: &mut Vec<String>) {
        S::all_paths(&format!("{prefix}[i]"), out);
    }
    fn choice_at(&self, rest: &[Seg<'_>]) -> Result<(&'static str, Vec<&'static str>), String> {
        match rest {
            [Seg::Index(i), more @ ..] => self
                .get(*i)
                .ok_or_else(|| list_len_error(*i, self.len()))?
                .choice_path(more),
            _ => Err("is a list: address an item as [i]".to_owned()),
        }
    }
    fn set_choice_at(&mut self, rest: &[Seg<'_>], name: &str) -> Result<(), String> {
        let len = self.len();
        match rest {
            [Seg::Index(i), more @ ..] => self
                .get_mut(*i)
                .ok_or_else(|| list_len_error(*i, len))?
                .set_choice_path(more, name),
            _ => Err("is a list: address an item as [i]".to_owned()),
        }
    }
    fn choice_paths(prefix: &str, out: &mut Vec<String>) {
        S::all_choice_paths(&format!("{prefix}[i]"), out);
    }
    fn rows(section: &str, key: &str, _: &Meta, out: &mut Vec<Row>) {
        let name = if section.is_empty() {
            key.to_owned()
        } else {
            format!("{}.{key}", section.trim_matches(['[', ']']))
        };
        S::section_rows(&format!("[[{name}]]"), out);
    }
    fn kind() -> String {
        "list of tables".to_owned()
    }
}

/// The marker a list's index error carries, so that the field can name the
/// list (`… has 0 obstacles`).
const LIST_LEN: &str = "\u{0}list:";

fn list_len_error(i: usize, len: usize) -> String {
    format!("{LIST_LEN}{i}:{len}")
}

/// A list's index error with the list's name, or the error as it is.
fn name_list(key: &str, e: String) -> String {
    match e.strip_prefix(LIST_LEN).and_then(|r| r.split_once(':')) {
        Some((i, len)) => format!("asks for item {i}, but there are {len} {key}"),
        None => e,
    }
}

/// A table that may be left out entirely (`[estimate]`).
impl<S: Section> Value for Option<S> {
    type File = S::File;
    fn from_file(f: S::File, _: &Meta, at: &str) -> Result<Self, Invalid> {
        S::from_file(f, &At(at.to_owned())).map(Some)
    }
    fn from_default(d: Default) -> Option<Self> {
        matches!(d, Default::Derived(_)).then_some(None)
    }
    fn write(&self, _: &Meta) -> Option<Self::File> {
        self.as_ref().map(Section::to_file)
    }
    fn check(&self, _: &Meta, at: &str) -> Result<(), Invalid> {
        self.as_ref()
            .map_or(Ok(()), |s| s.check(&At(at.to_owned())))
    }
    fn get_at(&self, meta: &Meta, rest: &[Seg<'_>]) -> Result<f64, String> {
        self.as_ref()
            .ok_or_else(|| format!("is absent ({})", meta.doc))?
            .get_path(rest)
    }
    fn set_at(&mut self, meta: &Meta, rest: &[Seg<'_>], v: f64) -> Result<(), String> {
        self.as_mut()
            .ok_or_else(|| format!("is absent ({})", meta.doc))?
            .set_path(rest, v)
    }
    fn info(_: &Meta, rest: &[Seg<'_>]) -> Result<Info, String> {
        S::info_path(rest)
    }
    fn paths(prefix: &str, out: &mut Vec<String>) {
        S::all_paths(prefix, out);
    }
    fn choice_at(&self, rest: &[Seg<'_>]) -> Result<(&'static str, Vec<&'static str>), String> {
        self.as_ref().ok_or("is absent")?.choice_path(rest)
    }
    fn set_choice_at(&mut self, rest: &[Seg<'_>], name: &str) -> Result<(), String> {
        self.as_mut()
            .ok_or("is absent")?
            .set_choice_path(rest, name)
    }
    fn choice_paths(prefix: &str, out: &mut Vec<String>) {
        S::all_choice_paths(prefix, out);
    }
    fn rows(section: &str, key: &str, _: &Meta, out: &mut Vec<Row>) {
        S::section_rows(&section_header(section, key), out);
    }
    fn kind() -> String {
        "table".to_owned()
    }
}

/// The header of section `key` inside `section` (`[target]`, `[formation.radio]`).
pub fn section_header(section: &str, key: &str) -> String {
    let parent = section.trim_matches(['[', ']']);
    if parent.is_empty() {
        format!("[{key}]")
    } else {
        format!("[{parent}.{key}]")
    }
}

/// One declared field of a section `S`, type-erased so that a section's
/// fields of different types sit in one table.
pub trait Entry<S>: Sync {
    /// The key in the file.
    fn key(&self) -> &'static str;
    /// What is declared about it.
    fn meta(&self) -> &Meta;
    /// Checks the field's rule in `s`; `at` is the field's key path.
    fn check(&self, s: &S, at: &str) -> Result<(), Invalid>;
    /// The number at `rest` inside the field of `s`.
    fn get_at(&self, s: &S, rest: &[Seg<'_>]) -> Result<f64, String>;
    /// Sets the number at `rest` inside the field of `s`.
    fn set_at(&self, s: &mut S, rest: &[Seg<'_>], v: f64) -> Result<(), String>;
    /// What is declared about the number at `rest` inside the field.
    fn info(&self, rest: &[Seg<'_>]) -> Result<Info, String>;
    /// Every number path inside the field, below `prefix`.
    fn paths(&self, prefix: &str, out: &mut Vec<String>);
    /// The choice at `rest` inside the field of `s`.
    fn choice_at(
        &self,
        s: &S,
        rest: &[Seg<'_>],
    ) -> Result<(&'static str, Vec<&'static str>), String>;
    /// Sets the choice at `rest` inside the field of `s`.
    fn set_choice_at(&self, s: &mut S, rest: &[Seg<'_>], name: &str) -> Result<(), String>;
    /// Every choice path inside the field, below `prefix`.
    fn choice_paths(&self, prefix: &str, out: &mut Vec<String>);
    /// The field's README rows.
    fn rows(&self, section: &str, out: &mut Vec<Row>);
}

/// A field of type `T` in section `S`: its declaration and how to reach it.
pub struct Field<S, T> {
    /// The key in the file.
    pub key: &'static str,
    /// What is declared about it.
    pub meta: Meta,
    /// The field in a section.
    pub get: fn(&S) -> &T,
    /// The field in a section, to change it.
    pub get_mut: fn(&mut S) -> &mut T,
}

impl<S, T: Value> Entry<S> for Field<S, T> {
    fn key(&self) -> &'static str {
        self.key
    }
    fn meta(&self) -> &Meta {
        &self.meta
    }
    fn check(&self, s: &S, at: &str) -> Result<(), Invalid> {
        (self.get)(s).check(&self.meta, at)
    }
    fn get_at(&self, s: &S, rest: &[Seg<'_>]) -> Result<f64, String> {
        (self.get)(s)
            .get_at(&self.meta, rest)
            .map_err(|e| name_list(self.key, e))
    }
    fn set_at(&self, s: &mut S, rest: &[Seg<'_>], v: f64) -> Result<(), String> {
        (self.get_mut)(s)
            .set_at(&self.meta, rest, v)
            .map_err(|e| name_list(self.key, e))
    }
    fn info(&self, rest: &[Seg<'_>]) -> Result<Info, String> {
        T::info(&self.meta, rest)
    }
    fn paths(&self, prefix: &str, out: &mut Vec<String>) {
        T::paths(prefix, out);
    }
    fn choice_at(
        &self,
        s: &S,
        rest: &[Seg<'_>],
    ) -> Result<(&'static str, Vec<&'static str>), String> {
        (self.get)(s)
            .choice_at(rest)
            .map_err(|e| name_list(self.key, e))
    }
    fn set_choice_at(&self, s: &mut S, rest: &[Seg<'_>], name: &str) -> Result<(), String> {
        (self.get_mut)(s)
            .set_choice_at(rest, name)
            .map_err(|e| name_list(self.key, e))
    }
    fn choice_paths(&self, prefix: &str, out: &mut Vec<String>) {
        T::choice_paths(prefix, out);
    }
    fn rows(&self, section: &str, out: &mut Vec<Row>) {
        T::rows(section, self.key, &self.meta, out);
    }
}

/// What [`section!`] makes of a section's declaration.
pub trait SectionFields: Sized + Clone + 'static {
    /// The file form: every key optional, unknown keys refused.
    type File: Serialize + DeserializeOwned + Clone + std::default::Default;
    /// The declared fields, in file order.
    fn entries() -> &'static [&'static dyn Entry<Self>];
    /// Every field from the file form (defaults applied, required keys
    /// checked); `at` is the section's key path.
    fn read_fields(file: Self::File, at: &At) -> Result<Self, Invalid>;
    /// Every field in the file form.
    fn write_fields(&self) -> Self::File;
}

/// A declared section: its fields (from [`section!`]) and the rules that
/// tie several fields together (written by hand beside it).
pub trait Section: SectionFields {
    /// From the file form; `at` is the section's key path.
    fn from_file(file: Self::File, at: &At) -> Result<Self, Invalid> {
        Self::read_fields(file, at)
    }
    /// The file form of this section.
    fn to_file(&self) -> Self::File {
        self.write_fields()
    }
    /// The variant this section is, for keys that belong to some variants
    /// only (`None`: a section without variants).
    fn variant(&self) -> Option<&'static str> {
        None
    }
    /// Rules between fields (beyond each field's own rule).
    fn check_more(&self, _at: &At) -> Result<(), Invalid> {
        Ok(())
    }
    /// Every field's rule, then [`Section::check_more`].
    fn check(&self, at: &At) -> Result<(), Invalid> {
        for e in Self::entries() {
            if self.has(*e) {
                e.check(self, &at.key(e.key()))?;
            }
        }
        self.check_more(at)
    }
    /// Whether entry `e` belongs to this section's variant.
    fn has(&self, e: &dyn Entry<Self>) -> bool {
        let only = e.meta().only_for;
        only.is_empty() || self.variant().is_some_and(|v| only.contains(&v))
    }
    /// The entry for `key`.
    fn entry(key: &str) -> Option<&'static dyn Entry<Self>> {
        Self::entries().iter().copied().find(|e| e.key() == key)
    }
    /// The number at `path` (segments below this section), file units.
    fn get_path(&self, path: &[Seg<'_>]) -> Result<f64, String> {
        let (e, rest) = self.lookup(path)?;
        e.get_at(self, rest)
    }
    /// Sets the number at `path` (file units).
    fn set_path(&mut self, path: &[Seg<'_>], v: f64) -> Result<(), String> {
        let (e, rest) = self.lookup(path)?;
        e.set_at(self, rest, v)
    }
    /// The choice at `path`: its current name and every name it can take.
    fn choice_path(&self, path: &[Seg<'_>]) -> Result<(&'static str, Vec<&'static str>), String> {
        let (e, rest) = self.lookup(path)?;
        e.choice_at(self, rest)
    }
    /// Sets the choice at `path` by name.
    fn set_choice_path(&mut self, path: &[Seg<'_>], name: &str) -> Result<(), String> {
        let (e, rest) = self.lookup(path)?;
        e.set_choice_at(self, rest, name)
    }
    /// Every choice path in this section, below `prefix`.
    fn all_choice_paths(prefix: &str, out: &mut Vec<String>) {
        for e in Self::entries() {
            let p = if prefix.is_empty() {
                e.key().to_owned()
            } else {
                format!("{prefix}.{}", e.key())
            };
            e.choice_paths(&p, out);
        }
    }
    /// The entry a path starts with, checked against the variant.
    fn lookup<'p>(
        &self,
        path: &'p [Seg<'p>],
    ) -> Result<(&'static dyn Entry<Self>, &'p [Seg<'p>]), String> {
        let (e, rest) = Self::lookup_type(path)?;
        if !self.has(e) {
            return Err(format!(
                "`{}` belongs to {} only, not to `{}`",
                e.key(),
                e.meta().only_for.join(", "),
                self.variant().unwrap_or_default()
            ));
        }
        Ok((e, rest))
    }
    /// The entry a path starts with (on the type alone).
    fn lookup_type<'p>(
        path: &'p [Seg<'p>],
    ) -> Result<(&'static dyn Entry<Self>, &'p [Seg<'p>]), String> {
        match path {
            [Seg::Key(k), rest @ ..] => Self::entry(k)
                .map(|e| (e, rest))
                .ok_or_else(|| format!("has no key `{k}`")),
            _ => Err("expected a key".to_owned()),
        }
    }
    /// What is declared about the number at `path`.
    fn info_path(path: &[Seg<'_>]) -> Result<Info, String> {
        let (e, rest) = Self::lookup_type(path)?;
        e.info(rest)
    }
    /// Every number path in this section, below `prefix`.
    fn all_paths(prefix: &str, out: &mut Vec<String>) {
        for e in Self::entries() {
            let p = if prefix.is_empty() {
                e.key().to_owned()
            } else {
                format!("{prefix}.{}", e.key())
            };
            e.paths(&p, out);
        }
    }
    /// The README rows of this section, whose header is `section`
    /// (`[guidance]`; empty for the top level).
    fn section_rows(section: &str, out: &mut Vec<Row>) {
        for e in Self::entries() {
            e.rows(section, out);
        }
    }
}

/// Declares a scenario section once (see the module docs): the type, its
/// file form and its table of entries.
///
/// ```ignore
/// section! {
///     /// The wind.
///     #[derive(Clone, Copy, Debug, PartialEq)]
///     pub struct Wind, file WindFile {
///         /// Wind speed.
///         speed "speed": f64 = Meta::new("wind speed").unit("length/s").or(0.0).rule(Rule::NonNegative),
///     }
/// }
/// ```
#[macro_export]
macro_rules! section {
    (
        $(#[$attr:meta])*
        pub struct $name:ident, file $file:ident {
            $(
                $(#[doc = $doc:literal])*
                $field:ident $key:literal : $ty:ty = $meta:expr
            ),* $(,)?
        }
    ) => {
        $(#[$attr])*
        pub struct $name {
            $(
                $(#[doc = $doc])*
                pub $field: $ty,
            )*
        }

        #[doc = concat!("The file form of [`", stringify!($name), "`]: every key optional, unknown keys refused.")]
        #[derive(Clone, Debug, Default, serde::Serialize, serde::Deserialize)]
        #[serde(deny_unknown_fields)]
        pub struct $file {
            $(
                #[doc = concat!("`", $key, "`")]
                #[serde(rename = $key, default, skip_serializing_if = "Option::is_none")]
                pub $field: Option<<$ty as $crate::decl::Value>::File>,
            )*
        }

        impl $name {
            const ENTRIES: &'static [&'static dyn $crate::decl::Entry<$name>] = &[
                $(
                    &$crate::decl::Field::<$name, $ty> {
                        key: $key,
                        meta: ($meta).with_doc(concat!($($doc),*)),
                        get: |s| &s.$field,
                        get_mut: |s| &mut s.$field,
                    },
                )*
            ];
        }

        impl $crate::decl::Value for $name {
            type File = $file;
            fn from_file(f: $file, _: &$crate::decl::Meta, at: &str) -> Result<Self, $crate::decl::Invalid> {
                <Self as $crate::decl::Section>::from_file(f, &$crate::decl::At(at.to_owned()))
            }
            fn from_default(d: $crate::decl::Default) -> Option<Self> {
                match d {
                    $crate::decl::Default::Derived(_) => {
                        <Self as $crate::decl::Section>::from_file($file::default(), &$crate::decl::At::default()).ok()
                    }
                    _ => None,
                }
            }
            fn write(&self, _: &$crate::decl::Meta) -> Option<$file> {
                Some($crate::decl::Section::to_file(self))
            }
            fn check(&self, _: &$crate::decl::Meta, at: &str) -> Result<(), $crate::decl::Invalid> {
                $crate::decl::Section::check(self, &$crate::decl::At(at.to_owned()))
            }
            fn get_at(&self, _: &$crate::decl::Meta, rest: &[$crate::decl::Seg<'_>]) -> Result<f64, String> {
                $crate::decl::Section::get_path(self, rest)
            }
            fn set_at(&mut self, _: &$crate::decl::Meta, rest: &[$crate::decl::Seg<'_>], v: f64) -> Result<(), String> {
                $crate::decl::Section::set_path(self, rest, v)
            }
            fn info(_: &$crate::decl::Meta, rest: &[$crate::decl::Seg<'_>]) -> Result<$crate::decl::Info, String> {
                <Self as $crate::decl::Section>::info_path(rest)
            }
            fn paths(prefix: &str, out: &mut Vec<String>) {
                <Self as $crate::decl::Section>::all_paths(prefix, out);
            }
            fn choice_at(&self, rest: &[$crate::decl::Seg<'_>]) -> Result<(&'static str, Vec<&'static str>), String> {
                $crate::decl::Section::choice_path(self, rest)
            }
            fn set_choice_at(&mut self, rest: &[$crate::decl::Seg<'_>], name: &str) -> Result<(), String> {
                $crate::decl::Section::set_choice_path(self, rest, name)
            }
            fn choice_paths(prefix: &str, out: &mut Vec<String>) {
                <Self as $crate::decl::Section>::all_choice_paths(prefix, out);
            }
            fn rows(section: &str, key: &str, _: &$crate::decl::Meta, out: &mut Vec<$crate::decl::Row>) {
                <Self as $crate::decl::Section>::section_rows(&$crate::decl::section_header(section, key), out);
            }
            fn kind() -> String {
                "table".to_owned()
            }
        }

        impl $crate::decl::SectionFields for $name {
            type File = $file;

            fn entries() -> &'static [&'static dyn $crate::decl::Entry<Self>] {
                Self::ENTRIES
            }

            fn read_fields(file: $file, at: &$crate::decl::At) -> Result<Self, $crate::decl::Invalid> {
                Ok(Self {
                    $(
                        $field: <$ty as $crate::decl::Value>::read(file.$field, &($meta).with_doc(concat!($($doc),*)), &at.key($key))?,
                    )*
                })
            }

            fn write_fields(&self) -> $file {
                $file {
                    $(
                        $field: <$ty as $crate::decl::Value>::write(&self.$field, &($meta).with_doc(concat!($($doc),*))),
                    )*
                }
            }
        }
    };
}

pub use crate::section;

/// Why a file could not be read into a section.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ReadError {
    /// Not TOML: the parser's message, with line and column.
    Syntax(String),
    /// A field is missing, unknown, of the wrong type or out of range.
    Invalid(Invalid),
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

/// The most characters of a text value an error message echoes.
pub const MAX_ECHO: usize = 80;

/// Text as an error message echoes it: quoted, and cut to [`MAX_ECHO`]
/// characters with its length said when longer (a 100 kB `phi` is refused
/// in one line, not echoed whole).
pub fn quoted(text: &str) -> String {
    let n = text.chars().count();
    if n <= MAX_ECHO {
        format!("\"{text}\"")
    } else {
        let head: String = text.chars().take(MAX_ECHO).collect();
        format!("\"{head}…\" ({n} characters)")
    }
}

/// The value at a key path in a parsed file, if there is one.
fn lookup<'a>(table: &'a toml::Table, path: &str) -> Option<&'a toml::Value> {
    let segs = parse_path(path)?;
    let mut here: Option<&toml::Value> = None;
    for seg in segs {
        here = match (seg, here) {
            (Seg::Key(k), None) => table.get(k),
            (Seg::Key(k), Some(toml::Value::Table(t))) => t.get(k),
            (Seg::Index(i), Some(toml::Value::Array(a))) => a.get(i),
            _ => None,
        };
        here?;
    }
    here
}

/// Line and column (from 1) of byte `at` in `text`.
fn line_col(text: &str, at: usize) -> (usize, usize) {
    let before = &text[..at.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let col = before
        .rfind('\n')
        .map_or(before.len(), |i| before.len() - i - 1)
        + 1;
    (line, col)
}

/// Reads TOML text into a section: the file form by serde (unknown keys
/// refused, every error with its key path, the value found and its line),
/// then defaults, required keys and units from the declarations. The
/// section's rules are not checked here ([`Section::check`]).
pub fn read_toml<S: Section>(text: &str) -> Result<S, ReadError> {
    let syntax = |e: toml::de::Error| ReadError::Syntax(e.to_string().trim_end().to_owned());
    let table: toml::Table = text.parse().map_err(syntax)?;
    let de = toml::de::Deserializer::parse(text).map_err(syntax)?;
    let file: S::File = serde_path_to_error::deserialize(de).map_err(|e| {
        let path = e.path().to_string();
        let inner = e.into_inner();
        let value = lookup(&table, &path).map_or_else(|| "(missing)".to_owned(), describe);
        // serde's "invalid type: <the value in full>, expected …": the
        // value is shown already (readably), so keep what was expected.
        let message = inner.message().trim_end();
        let mut reason = match message.split_once(", expected ") {
            // Whole-number keys are read as i64: say what the file needs.
            Some((found, "i64" | "u64")) if found.starts_with("invalid type") => {
                "expected a whole number".to_owned()
            }
            Some((found, want)) if found.starts_with("invalid type") => format!("expected {want}"),
            _ => message.to_owned(),
        };
        if let Some(span) = inner.span() {
            let (line, col) = line_col(text, span.start);
            reason.push_str(&format!(" (line {line}, column {col})"));
        }
        ReadError::Invalid(Invalid::new(path, value, reason))
    })?;
    S::from_file(file, &At::default()).map_err(ReadError::Invalid)
}

/// A section as TOML text, in the file's form (degrees at the edge): reading
/// it back gives the same values, bit for bit.
pub fn write_toml<S: Section>(s: &S) -> String {
    toml::to_string(&s.to_file()).unwrap_or_default()
}

/// Every row of the README's table for section `S` (the top level).
pub fn table_rows<S: Section>() -> Vec<Row> {
    let mut out = Vec::new();
    S::section_rows("", &mut out);
    out
}

/// The README's table for section `S`, as Markdown.
pub fn markdown_table<S: Section>() -> String {
    let mut out = String::from("| field | required | default | meaning |\n|---|---|---|---|\n");
    for r in table_rows::<S>() {
        out.push_str(&format!(
            "| {} | {} | {} | {} |\n",
            r.field,
            if r.required { "yes" } else { "" },
            r.default,
            r.meaning
        ));
    }
    out
}

/// One declared metric: everything the faces need to show it.
pub struct Metric<M> {
    /// The key in JSON and CSV (`steady_rms_error`).
    pub key: &'static str,
    /// The label in tables and plots (`steady rms error`).
    pub label: &'static str,
    /// Its unit (`s`, `length`, `1/s`; `1` for a pure number).
    pub unit: &'static str,
    /// Decimals shown in tables.
    pub precision: usize,
    /// When it is null (`the vehicle never entered the band`; empty: never).
    pub null_when: &'static str,
    /// One line on what it measures.
    pub doc: &'static str,
    /// Whether sweeps list it (a column of their CSV, a metric to rank by).
    pub in_sweeps: bool,
    /// Whether a larger value is better (a sweep's "best" point): `coverage`;
    /// for errors, times and chattering a smaller one is.
    pub higher_is_better: bool,
    /// Its value in a report (`None`: null).
    pub get: fn(&M) -> Option<f64>,
}

/// Reads a metric's optional `best: highest` (`best: lowest`, or nothing, is
/// the default).
#[doc(hidden)]
pub const fn higher_is_better(best: &[&str]) -> bool {
    match best {
        [] => false,
        [b] => match b.as_bytes() {
            b"highest" => true,
            b"lowest" => false,
            _ => panic!("`best:` is `highest` or `lowest`"),
        },
        _ => panic!("one `best:` per metric"),
    }
}

impl<M> Metric<M> {
    /// The value as tables show it: fixed decimals, "—" for null.
    pub fn show(&self, m: &M) -> String {
        (self.get)(m).map_or_else(
            || "—".to_owned(),
            |v| format!("{v:.p$}", p = self.precision),
        )
    }
}

/// A report type whose numbers are declared metrics.
pub trait Metrics: Sized + 'static {
    /// The declared metrics, in the order every face shows them.
    const METRICS: &'static [Metric<Self>];
    /// The metric named `key`.
    fn metric(key: &str) -> Option<&'static Metric<Self>> {
        Self::METRICS.iter().find(|m| m.key == key)
    }
}

/// Declares a report's metrics once: the struct (fields before and after the
/// metrics pass through as written), its [`Metrics`] table, and its JSON
/// form (fields and metrics in declaration order, null as `null`).
///
/// Each metric is written
/// `key: "label", "unit", precision, "null when", sweeps: bool` (and
/// `; best: highest` where a larger value is better) after its doc comment.
#[macro_export]
macro_rules! metrics {
    (
        $(#[$attr:meta])*
        pub struct $name:ident {
            $(
                $(#[doc = $hdoc:literal])*
                $head:ident : $hty:ty,
            )*
            ---
            $(
                $(#[doc = $doc:literal])*
                $key:ident : $label:literal, $unit:literal, $prec:literal, $null:literal, sweeps: $sweeps:literal
                $(; best: $best:ident)?
            ),+ $(,)?
            ---
            $(
                $(#[doc = $tdoc:literal])*
                $tail:ident : $tty:ty,
            )*
        }
    ) => {
        $(#[$attr])*
        pub struct $name {
            $(
                $(#[doc = $hdoc])*
                pub $head: $hty,
            )*
            $(
                $(#[doc = $doc])*
                pub $key: Option<f64>,
            )+
            $(
                $(#[doc = $tdoc])*
                pub $tail: $tty,
            )*
        }

        impl $crate::decl::Metrics for $name {
            const METRICS: &'static [$crate::decl::Metric<Self>] = &[
                $(
                    $crate::decl::Metric {
                        key: stringify!($key),
                        label: $label,
                        unit: $unit,
                        precision: $prec,
                        null_when: $null,
                        doc: concat!($($doc),*).trim_ascii(),
                        in_sweeps: $sweeps,
                        higher_is_better: $crate::decl::higher_is_better(&[$(stringify!($best)),*]),
                        get: |m| m.$key,
                    },
                )+
            ];
        }

        impl serde::Serialize for $name {
            fn serialize<Ser: serde::Serializer>(&self, ser: Ser) -> Result<Ser::Ok, Ser::Error> {
                use serde::ser::SerializeMap as _;
                let mut map = ser.serialize_map(None)?;
                $( map.serialize_entry(stringify!($head), &self.$head)?; )*
                $( map.serialize_entry(stringify!($key), &self.$key)?; )+
                $( map.serialize_entry(stringify!($tail), &self.$tail)?; )*
                map.end()
            }
        }
    };
}

pub use crate::metrics;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_split_into_keys_and_indices() {
        use Seg::{Index, Key};
        assert_eq!(parse_path("dt_s"), Some(vec![Key("dt_s")]));
        assert_eq!(
            parse_path("obstacles[1].center[0]"),
            Some(vec![Key("obstacles"), Index(1), Key("center"), Index(0)])
        );
        assert_eq!(
            parse_path("a[2][3].b"),
            Some(vec![Key("a"), Index(2), Index(3), Key("b")])
        );
        for bad in ["", ".a", "a.", "a[", "a[x]", "a[1", "[1]", "a]1["] {
            assert_eq!(parse_path(bad), None, "{bad:?}");
        }
    }

    #[test]
    fn rules_say_what_they_want() {
        assert!(Rule::Positive.check(1e-9).is_ok());
        assert!(Rule::Positive.check(1e-10).is_err());
        assert!(Rule::Finite.check(-1e9).is_ok());
        assert!(Rule::Finite.check(1.000_000_1e9).is_err());
        assert!(Rule::Positive.check(0.0).is_err());
        assert!(Rule::NonNegative.check(-0.0).is_ok());
        assert!(Rule::Finite.check(f64::NAN).is_err());
        assert!(Rule::Within(0.0, 1.0).check(1.0).is_ok());
        assert!(Rule::Between(-360.0, 360.0).check(360.0).is_err());
        assert!(Rule::Whole(1.0, 64.0).check(2.5).is_err());
        assert!(Rule::Whole(1.0, 64.0).check(64.0).is_ok());
    }

    #[test]
    fn line_and_column_count_from_one() {
        assert_eq!(line_col("ab\ncd", 0), (1, 1));
        assert_eq!(line_col("ab\ncd", 4), (2, 2));
    }
}
