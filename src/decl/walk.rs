//! The walk over a section's fields, and what is built on it: range checks,
//! parameter paths, choices and the README's rows.

use glam::DVec2;

use super::{At, Choice, Decl, Invalid, Meta, Rule, fmt_num};

/// A section: its fields in file order (implemented by `#[derive(Fields)]`).
pub trait Fields {
    /// Each field with its declaration, to change it.
    fn fields(&mut self, f: &mut dyn FnMut(&Decl, &mut dyn Node));
    /// Each field with its declaration.
    fn fields_ref(&self, f: &mut dyn FnMut(&Decl, &dyn Node));
    /// The rules that tie several fields together (beyond each field's own).
    fn rules(&self, _at: &At) -> Result<(), Invalid> {
        Ok(())
    }
}

/// How the walk reaches inside a field's value.
pub enum Slot<'a> {
    /// A number.
    Num(&'a mut f64),
    /// A number that may be absent.
    MaybeNum(&'a mut Option<f64>),
    /// A point, addressed `[0]` and `[1]`.
    Point(&'a mut DVec2),
    /// A whole number.
    Whole(&'a mut u64),
    /// Knots `[[distance, value], …]` (a gain schedule), addressed
    /// `[i][0]` and `[i][1]`, at most `max` of them; each number ≥ 0.
    Knots(&'a mut [[f64; 2]], usize),
    /// A named choice.
    Choice(&'a mut dyn AnyChoice),
    /// A section.
    Table(&'a mut dyn Fields),
    /// A section that may be absent, or a list of sections.
    Tables(&'a mut dyn Tables),
    /// A tagged union whose variant's keys sit beside the tag in the
    /// section (`[path]`: `shape` and the shape's own keys).
    Tagged(&'a mut dyn Tagged),
    /// Nothing to address inside (text, flags, lists of numbers).
    Opaque,
}

/// A field's value as the walk sees it.
pub trait Node {
    /// Its inside.
    fn slot(&mut self) -> Slot<'_> {
        Slot::Opaque
    }
    /// Checks the field's rule; `at` is its key path.
    fn check(&self, _d: &Decl, _at: &str) -> Result<(), Invalid> {
        Ok(())
    }
    /// The value as the README shows a default.
    fn show(&self, _d: &Decl) -> String {
        String::new()
    }
    /// What kind of value it is, for the README (`number`, `` `cw` or `ccw` ``).
    fn kind(&self) -> String;
}

/// A choice, type-erased.
pub trait AnyChoice {
    /// Its name now.
    fn name(&self) -> &'static str;
    /// Every name it can take.
    fn names(&self) -> Vec<&'static str>;
    /// Sets it by name.
    fn set(&mut self, name: &str) -> Result<(), String>;
}

impl<C: Choice> AnyChoice for C {
    fn name(&self) -> &'static str {
        Choice::name(*self)
    }
    fn names(&self) -> Vec<&'static str> {
        C::ALL.iter().map(|c| Choice::name(*c)).collect()
    }
    fn set(&mut self, name: &str) -> Result<(), String> {
        *self = C::from_name(name)
            .ok_or_else(|| format!("\"{name}\": expected one of {}", C::names()))?;
        Ok(())
    }
}

/// A tagged union of sections, one per variant.
pub trait Tagged {
    /// The tag.
    fn tag(&mut self) -> &mut dyn AnyChoice;
    /// The variant's own keys.
    fn variant(&mut self) -> &mut dyn Fields;
    /// Each variant by name, with default values (for the schema).
    fn variants(&self) -> Vec<(&'static str, Box<dyn Fields>)>;
}

/// Whether section `s` has a field `key`.
fn has_key(s: &dyn Fields, key: &str) -> bool {
    let mut found = false;
    s.fields_ref(&mut |d, _| found |= d.key == key);
    found
}

/// The variants of `t` that have a key `key`.
fn variants_with(t: &dyn Tagged, key: &str) -> Vec<&'static str> {
    t.variants()
        .into_iter()
        .filter(|(_, v)| has_key(v.as_ref(), key))
        .map(|(name, _)| name)
        .collect()
}

/// An optional section (`[estimate]`) or a list of them (`[[obstacles]]`).
pub trait Tables {
    /// Whether it is a list (items addressed `[i]`).
    fn is_list(&self) -> bool;
    /// How many there are.
    fn count(&self) -> usize;
    /// Item `i`.
    fn item(&mut self, i: usize) -> Option<&mut dyn Fields>;
    /// A default item, for the schema.
    fn template(&self) -> Box<dyn Fields>;
}

impl<S: Fields + Default + 'static> Tables for Vec<S> {
    fn is_list(&self) -> bool {
        true
    }
    fn count(&self) -> usize {
        self.len()
    }
    fn item(&mut self, i: usize) -> Option<&mut dyn Fields> {
        self.get_mut(i).map(|s| s as &mut dyn Fields)
    }
    fn template(&self) -> Box<dyn Fields> {
        Box::new(S::default())
    }
}

impl<S: Fields + Default + 'static> Tables for Option<S> {
    fn is_list(&self) -> bool {
        false
    }
    fn count(&self) -> usize {
        usize::from(self.is_some())
    }
    fn item(&mut self, _: usize) -> Option<&mut dyn Fields> {
        self.as_mut().map(|s| s as &mut dyn Fields)
    }
    fn template(&self) -> Box<dyn Fields> {
        Box::new(S::default())
    }
}

fn to_file(d: &Decl, v: f64) -> f64 {
    if d.meta.degrees {
        super::degrees_for_file(v)
    } else {
        v
    }
}

fn from_file(d: &Decl, v: f64) -> f64 {
    if d.meta.degrees { v.to_radians() } else { v }
}

/// Checks a number in memory units against the rule (bounds converted
/// likewise); the message shows the file's value.
fn check_num(d: &Decl, at: &str, v: f64) -> Result<(), Invalid> {
    let checked = if d.meta.degrees {
        d.meta.rule.check_in(v, f64::to_radians)
    } else {
        d.meta.rule.check(v)
    };
    checked.map_err(|reason| Invalid::new(at, fmt_num(to_file(d, v)), reason))
}

impl Node for f64 {
    fn slot(&mut self) -> Slot<'_> {
        Slot::Num(self)
    }
    fn check(&self, d: &Decl, at: &str) -> Result<(), Invalid> {
        check_num(d, at, *self)
    }
    fn show(&self, d: &Decl) -> String {
        fmt_num(to_file(d, *self))
    }
    fn kind(&self) -> String {
        "number".to_owned()
    }
}

impl Node for Option<f64> {
    fn slot(&mut self) -> Slot<'_> {
        Slot::MaybeNum(self)
    }
    fn check(&self, d: &Decl, at: &str) -> Result<(), Invalid> {
        self.map_or(Ok(()), |v| check_num(d, at, v))
    }
    fn kind(&self) -> String {
        "number".to_owned()
    }
}

impl Node for DVec2 {
    fn slot(&mut self) -> Slot<'_> {
        Slot::Point(self)
    }
    fn check(&self, d: &Decl, at: &str) -> Result<(), Invalid> {
        check_num(d, &format!("{at}[0]"), self.x)?;
        check_num(d, &format!("{at}[1]"), self.y)
    }
    fn show(&self, _: &Decl) -> String {
        format!("`[{}, {}]`", fmt_num(self.x), fmt_num(self.y))
    }
    fn kind(&self) -> String {
        "`[x, y]`".to_owned()
    }
}

/// An optional pair `[lo, hi]`.
impl Node for Option<DVec2> {
    fn check(&self, d: &Decl, at: &str) -> Result<(), Invalid> {
        self.map_or(Ok(()), |p| p.check(d, at))
    }
    fn kind(&self) -> String {
        "`[lo, hi]`".to_owned()
    }
}

impl Node for u64 {
    fn slot(&mut self) -> Slot<'_> {
        Slot::Whole(self)
    }
    fn check(&self, d: &Decl, at: &str) -> Result<(), Invalid> {
        // A whole number without a rule of its own may take any value a
        // TOML integer can (seeds).
        let rule = match d.meta.rule {
            Rule::Finite => Rule::Whole(0.0, i64::MAX as f64),
            r => r,
        };
        rule.check(*self as f64)
            .map_err(|reason| Invalid::new(at, self.to_string(), reason))
    }
    fn show(&self, _: &Decl) -> String {
        self.to_string()
    }
    fn kind(&self) -> String {
        "whole number".to_owned()
    }
}

impl Node for String {
    fn show(&self, _: &Decl) -> String {
        if self.is_empty() {
            "\"\"".to_owned()
        } else {
            format!("`{self}`")
        }
    }
    fn kind(&self) -> String {
        "text".to_owned()
    }
}

impl Node for bool {
    fn show(&self, _: &Decl) -> String {
        format!("`{self}`")
    }
    fn kind(&self) -> String {
        "`true` or `false`".to_owned()
    }
}

/// The kind of a choice: its names, `` `a` or `b` ``.
pub fn choice_kind<C: Choice>() -> String {
    C::ALL
        .iter()
        .map(|c| format!("`{}`", c.name()))
        .collect::<Vec<_>>()
        .join(" or ")
}

impl<C: Choice> Node for C {
    fn slot(&mut self) -> Slot<'_> {
        Slot::Choice(self)
    }
    fn show(&self, _: &Decl) -> String {
        format!("`{}`", self.name())
    }
    fn kind(&self) -> String {
        choice_kind::<C>()
    }
}

impl<S: Fields + Default + 'static> Node for Vec<S> {
    fn slot(&mut self) -> Slot<'_> {
        Slot::Tables(self)
    }
    fn check(&self, _: &Decl, at: &str) -> Result<(), Invalid> {
        self.iter()
            .enumerate()
            .try_for_each(|(i, s)| check(s, &At(format!("{at}[{i}]"))))
    }
    fn kind(&self) -> String {
        "list of tables".to_owned()
    }
}

impl<S: Fields + Default + 'static> Node for Option<S> {
    fn slot(&mut self) -> Slot<'_> {
        Slot::Tables(self)
    }
    fn check(&self, _: &Decl, at: &str) -> Result<(), Invalid> {
        self.as_ref()
            .map_or(Ok(()), |s| check(s, &At(at.to_owned())))
    }
    fn kind(&self) -> String {
        "table".to_owned()
    }
}

/// Every field's rule in `s`, then the section's own rules; `at` is its path.
pub fn check(s: &dyn Fields, at: &At) -> Result<(), Invalid> {
    let mut out = Ok(());
    s.fields_ref(&mut |d, n| {
        if out.is_ok() {
            out = n.check(d, &at.key(d.key));
        }
    });
    out?;
    s.rules(at)
}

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

/// Why a parameter path does not lead to a number or a choice.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum PathError {
    /// The section has no such key.
    #[error("has no key `{0}`")]
    NoKey(String),
    /// A key of other shapes than the path's.
    #[error("`{key}` belongs to {shapes} only, not to `{shape}`")]
    OtherShape {
        /// The key.
        key: String,
        /// The shapes it belongs to.
        shapes: String,
        /// The path's shape.
        shape: String,
    },
    /// A key was expected.
    #[error("expected a key")]
    NotKey,
    /// Something is inside a number.
    #[error("is a number: nothing is inside it")]
    InsideNumber,
    /// A point's coordinate was expected.
    #[error("is a point: address its coordinates as [0] and [1]")]
    Point,
    /// A knot's distance or value was expected.
    #[error("is a schedule: address knot i's distance as [i][0] and its value as [i][1]")]
    Knot,
    /// A list's item was expected.
    #[error("is a list: address an item as [i]")]
    List,
    /// A list's item beyond its end.
    #[error("asks for item {index}, but there are {len} {key}")]
    Beyond {
        /// The list.
        key: String,
        /// The item asked for.
        index: usize,
        /// How many there are.
        len: usize,
    },
    /// An optional table that is absent.
    #[error("is absent ({0})")]
    Absent(&'static str),
    /// An optional number that is absent.
    #[error("is not set (derived: {0})")]
    Unset(String),
    /// Not a number.
    #[error("is not a number")]
    NotNumber,
    /// Not a choice.
    #[error("is not a choice")]
    NotChoice,
    /// A whole number was expected.
    #[error("{0}: must be a whole number ≥ 0")]
    NotWhole(String),
    /// A name that is not the choice's.
    #[error("{0}")]
    BadName(String),
}

/// What a path leads to, and what to do there.
enum Op<'v> {
    Get(&'v mut f64),
    Set(f64),
    Info(&'v mut Meta),
    Choice(&'v mut Option<(&'static str, Vec<&'static str>)>),
    SetChoice(&'v str),
}

fn walk(
    s: &mut dyn Fields,
    path: &[Seg<'_>],
    op: &mut Op<'_>,
    schema: bool,
) -> Result<(), PathError> {
    let [Seg::Key(key), rest @ ..] = path else {
        return Err(PathError::NotKey);
    };
    let mut result = None;
    s.fields(&mut |d, n| {
        if result.is_some() {
            return;
        }
        if d.key == *key {
            result = Some(reach(d, n, rest, op, schema));
            return;
        }
        let Slot::Tagged(t) = n.slot() else { return };
        if schema {
            let mut variants = t.variants();
            if let Some((_, v)) = variants.iter_mut().find(|(_, v)| has_key(v.as_ref(), key)) {
                result = Some(walk(v.as_mut(), path, op, true));
            }
        } else if has_key(t.variant(), key) {
            result = Some(walk(t.variant(), path, op, false));
        } else {
            let shapes = variants_with(t, key);
            if !shapes.is_empty() {
                result = Some(Err(PathError::OtherShape {
                    key: (*key).to_owned(),
                    shapes: shapes.join(", "),
                    shape: t.tag().name().to_owned(),
                }));
            }
        }
    });
    result.unwrap_or_else(|| Err(PathError::NoKey((*key).to_owned())))
}

fn reach(
    d: &Decl,
    n: &mut dyn Node,
    rest: &[Seg<'_>],
    op: &mut Op<'_>,
    schema: bool,
) -> Result<(), PathError> {
    let number = |v: &mut f64, op: &mut Op<'_>| match op {
        Op::Get(out) => {
            **out = to_file(d, *v);
            Ok(())
        }
        Op::Set(x) => {
            *v = from_file(d, *x);
            Ok(())
        }
        Op::Info(m) => {
            **m = d.meta;
            Ok(())
        }
        Op::Choice(_) | Op::SetChoice(_) => Err(PathError::NotChoice),
    };
    let leaf = |rest: &[Seg<'_>]| {
        if rest.is_empty() {
            Ok(())
        } else {
            Err(PathError::InsideNumber)
        }
    };
    match n.slot() {
        Slot::Num(v) => {
            leaf(rest)?;
            number(v, op)
        }
        Slot::MaybeNum(v) => {
            leaf(rest)?;
            match (op, v.as_mut()) {
                (Op::Set(x), _) => {
                    *v = Some(from_file(d, *x));
                    Ok(())
                }
                (op @ Op::Info(_), _) => number(&mut 0.0, op),
                (op, Some(x)) => number(x, op),
                (Op::Get(_), None) => Err(PathError::Unset(d.meta.absent.unwrap_or("").to_owned())),
                _ => Err(PathError::NotChoice),
            }
        }
        Slot::Point(p) => match rest {
            [Seg::Index(i)] if *i < 2 => match op {
                Op::Get(out) => {
                    **out = p.to_array()[*i];
                    Ok(())
                }
                Op::Set(x) => {
                    p[*i] = *x;
                    Ok(())
                }
                _ => number(&mut 0.0, op),
            },
            _ => Err(PathError::Point),
        },
        Slot::Knots(knots, max) => match rest {
            [Seg::Index(i), Seg::Index(j)] if *j < 2 => {
                let len = knots.len();
                let beyond = PathError::Beyond {
                    key: d.key.to_owned(),
                    index: *i,
                    len,
                };
                match op {
                    Op::Info(m) if *i < max => {
                        **m = d.meta;
                        m.rule = Rule::NonNegative;
                        Ok(())
                    }
                    Op::Info(_) => Err(beyond),
                    Op::Get(out) => {
                        **out = knots.get(*i).ok_or(beyond)?[*j];
                        Ok(())
                    }
                    Op::Set(x) => {
                        knots.get_mut(*i).ok_or(beyond)?[*j] = *x;
                        Ok(())
                    }
                    Op::Choice(_) | Op::SetChoice(_) => Err(PathError::NotChoice),
                }
            }
            _ => Err(PathError::Knot),
        },
        Slot::Whole(w) => {
            leaf(rest)?;
            match op {
                Op::Get(out) => {
                    **out = *w as f64;
                    Ok(())
                }
                Op::Set(x) => {
                    if !(x.fract() == 0.0 && (0.0..9.0e15).contains(x)) {
                        return Err(PathError::NotWhole(fmt_num(*x)));
                    }
                    *w = *x as u64;
                    Ok(())
                }
                _ => number(&mut 0.0, op),
            }
        }
        Slot::Choice(c) => {
            leaf(rest)?;
            match op {
                Op::Choice(out) => {
                    **out = Some((c.name(), c.names()));
                    Ok(())
                }
                Op::SetChoice(name) => c.set(name).map_err(PathError::BadName),
                _ => Err(PathError::NotNumber),
            }
        }
        Slot::Table(t) => walk(t, rest, op, schema),
        Slot::Tables(t) => {
            let list = t.is_list();
            let (index, rest) = match (list, rest) {
                (false, rest) => (0, rest),
                (true, [Seg::Index(i), more @ ..]) => (*i, more),
                (true, _) => return Err(PathError::List),
            };
            if schema {
                return walk(t.template().as_mut(), rest, op, true);
            }
            let len = t.count();
            match t.item(index) {
                Some(s) => walk(s, rest, op, false),
                None if list => Err(PathError::Beyond {
                    key: d.key.to_owned(),
                    index,
                    len,
                }),
                None => Err(PathError::Absent(d.meta.doc)),
            }
        }
        Slot::Tagged(t) => {
            leaf(rest)?;
            let c = t.tag();
            match op {
                Op::Choice(out) => {
                    **out = Some((c.name(), c.names()));
                    Ok(())
                }
                Op::SetChoice(name) => c.set(name).map_err(PathError::BadName),
                _ => Err(PathError::NotNumber),
            }
        }
        Slot::Opaque => Err(PathError::NotNumber),
    }
}

/// The number at `path` in `s`, in the file's units.
pub fn get_path<S: Fields + Clone>(s: &S, path: &[Seg<'_>]) -> Result<f64, PathError> {
    let mut v = 0.0;
    walk(&mut s.clone(), path, &mut Op::Get(&mut v), false)?;
    Ok(v)
}

/// Sets the number at `path` in `s` (file units; nothing validated).
pub fn set_path(s: &mut dyn Fields, path: &[Seg<'_>], v: f64) -> Result<(), PathError> {
    walk(s, path, &mut Op::Set(v), false)
}

/// What is declared about the number at `path` in a section of type `S`
/// (on the type alone, so a path is checked before any scenario exists).
pub fn info_path<S: Fields + Default>(path: &[Seg<'_>]) -> Result<Meta, PathError> {
    let mut m = Meta::new();
    walk(&mut S::default(), path, &mut Op::Info(&mut m), true)?;
    Ok(m)
}

/// The choice at `path` in `s`: its name now and every name it can take.
pub fn choice_path<S: Fields + Clone>(
    s: &S,
    path: &[Seg<'_>],
) -> Result<(&'static str, Vec<&'static str>), PathError> {
    let mut out = None;
    walk(&mut s.clone(), path, &mut Op::Choice(&mut out), false)?;
    out.ok_or(PathError::NotChoice)
}

/// Sets the choice at `path` in `s` by name (nothing validated).
pub fn set_choice_path(s: &mut dyn Fields, path: &[Seg<'_>], name: &str) -> Result<(), PathError> {
    walk(s, path, &mut Op::SetChoice(name), false)
}

/// Every number path (`with_numbers`) or choice path in a section of type
/// `S`, lists as `[i]`.
pub fn all_paths<S: Fields + Default>(with_numbers: bool) -> Vec<String> {
    fn go(s: &mut dyn Fields, prefix: &str, numbers: bool, out: &mut Vec<String>) {
        s.fields(&mut |d, n| {
            let p = At(prefix.to_owned()).key(d.key);
            if out.contains(&p) {
                return;
            }
            match n.slot() {
                Slot::Num(_) | Slot::MaybeNum(_) | Slot::Whole(_) if numbers => out.push(p),
                Slot::Point(_) if numbers => {
                    out.push(format!("{p}[0]"));
                    out.push(format!("{p}[1]"));
                }
                Slot::Knots(..) if numbers => {
                    out.push(format!("{p}[i][0]"));
                    out.push(format!("{p}[i][1]"));
                }
                Slot::Choice(_) if !numbers => out.push(p),
                Slot::Table(t) => go(t, &p, numbers, out),
                Slot::Tagged(t) => {
                    if !numbers {
                        out.push(p);
                    }
                    for (_, mut v) in t.variants() {
                        go(v.as_mut(), prefix, numbers, out);
                    }
                }
                Slot::Tables(t) => {
                    let p = if t.is_list() { format!("{p}[i]") } else { p };
                    go(t.template().as_mut(), &p, numbers, out);
                }
                _ => {}
            }
        });
    }
    let mut out = Vec::new();
    go(&mut S::default(), "", with_numbers, &mut out);
    out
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

fn meaning(meta: &Meta, kind: &str, shapes: &[&str]) -> String {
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
    if !shapes.is_empty() {
        extra.push(format!("shapes: {}", shapes.join(", ")));
    }
    if extra.is_empty() {
        meta.doc.to_owned()
    } else {
        format!("{} ({})", meta.doc, extra.join("; "))
    }
}

/// Every row of the README's table for a section of type `S` (the top level).
pub fn table_rows<S: Fields + Default>() -> Vec<Row> {
    fn go(
        s: &mut dyn Fields,
        section: &str,
        shapes: &dyn Fn(&str) -> Vec<&'static str>,
        out: &mut Vec<Row>,
    ) {
        s.fields(&mut |d, n| {
            let field = if section.is_empty() {
                format!("`{}`", d.key)
            } else {
                format!("{section} `{}`", d.key)
            };
            if out.iter().any(|r| r.field == field) {
                return;
            }
            let parent = section.trim_matches(['[', ']']);
            let inner = if parent.is_empty() {
                d.key.to_owned()
            } else {
                format!("{parent}.{}", d.key)
            };
            let kind = n.kind();
            let mut variants = Vec::new();
            match n.slot() {
                Slot::Table(t) => return go(t, &format!("[{inner}]"), &|_| Vec::new(), out),
                Slot::Tables(t) => {
                    let header = if t.is_list() {
                        format!("[[{inner}]]")
                    } else {
                        format!("[{inner}]")
                    };
                    return go(t.template().as_mut(), &header, &|_| Vec::new(), out);
                }
                Slot::Tagged(t) => variants = t.variants(),
                _ => {}
            }
            let shapes = shapes(d.key);
            out.push(Row {
                field,
                // A variant's key is required by that variant only.
                required: d.default.is_none() && d.meta.absent.is_none() && shapes.is_empty(),
                default: match (d.default, d.meta.absent) {
                    (_, Some(how)) => how.to_owned(),
                    (Some(show), None) => show(d),
                    (None, None) if !shapes.is_empty() => "required".to_owned(),
                    (None, None) => String::new(),
                },
                meaning: meaning(&d.meta, &kind, &shapes),
            });
            // A tagged union's keys follow its tag, each with the variants
            // it belongs to.
            let names: Vec<(&'static str, Vec<&'static str>)> = variants
                .iter()
                .map(|(name, v)| {
                    let mut keys = Vec::new();
                    v.fields_ref(&mut |d, _| keys.push(d.key));
                    (*name, keys)
                })
                .collect();
            let of = move |key: &str| {
                names
                    .iter()
                    .filter(|(_, keys)| keys.contains(&key))
                    .map(|(name, _)| *name)
                    .collect()
            };
            for (_, mut v) in variants {
                go(v.as_mut(), section, &of, out);
            }
        });
    }
    let mut out = Vec::new();
    go(&mut S::default(), "", &|_| Vec::new(), &mut out);
    out
}

/// The README's table for a section of type `S`, as Markdown.
pub fn markdown_table<S: Fields + Default>() -> String {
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
}
