//! Shared by the fuzz tests: a small mutator over TOML texts (numbers and
//! values swapped for hostile ones, lines dropped, duplicated, moved and cut,
//! bytes garbled, keys misspelt, sections injected) and the checks every
//! rejection of the scenario and sweep readers must pass.
#![allow(dead_code)]

use circumnav::sim::{Scenario, ScenarioError};
use circumnav::sweep::{Sweep, SweepError};

/// The library's seeded generator: the same seed, the same cases, on every
/// machine.
pub use circumnav::sim::SplitMix64 as Rng;

/// The largest size of a number in a scenario (the README's scenario
/// format: larger ones overflowed the metrics).
pub const MAX_MAGNITUDE: f64 = 1e9;
/// The smallest value of a number that must be positive (the README).
pub const MIN_POSITIVE: f64 = 1e-9;
/// The most grid points of a sweep (the README's sweeps).
pub const MAX_POINTS: f64 = 1e6;

/// Numbers a file may hold that a reader must survive: zeros of both signs,
/// the ends of the f64 range, NaN and infinities (TOML spells both), the
/// subnormals, integers at and past the i64 range (past it is a TOML
/// error), other radixes and a few ordinary values (so that other fields'
/// checks are reached too).
pub const NUMBERS: &[&str] = &[
    "0",
    "-0",
    "+0",
    "0.0",
    "-0.0",
    "1e308",
    "-1e308",
    "1.7976931348623157e308",
    "-1.7976931348623157e308",
    "nan",
    "+nan",
    "-nan",
    "inf",
    "+inf",
    "-inf",
    "5e-324",
    "-5e-324",
    "2.2250738585072009e-308",
    "1e-310",
    "9223372036854775807",
    "-9223372036854775808",
    "9223372036854775808",
    "18446744073709551616",
    "99999999999999999999999999",
    "9007199254740993",
    "4294967296",
    "1000000",
    "1000001",
    "1001",
    "1e15",
    "0x7fffffff",
    "0o777",
    "0b1",
    "1_000",
    "1",
    "-1",
    "2",
    "0.5",
    "100",
    "1e-9",
];

/// Values of other types (and odd numbers in odd places).
pub const VALUES: &[&str] = &[
    "\"\"",
    "\"x\"",
    "\"nan\"",
    "\"1.0\"",
    "'inf'",
    "\"seed-pulse\"",
    "\"gvf-sum\"",
    "\"\"\"two\nlines\"\"\"",
    "true",
    "false",
    "[]",
    "[1.0]",
    "[1.0, 2.0, 3.0]",
    "[nan, inf]",
    "[\"a\", 1]",
    "[[1.0, 2.0]]",
    "[{ x = 1.0 }]",
    "{}",
    "{ x = 1.0 }",
    "{ start = 1.0, stop = 2.0, count = 3 }",
    "1979-05-27T07:32:00Z",
    "1979-05-27",
    "07:32:00",
];

/// Keys (top level and in the sections) for injected lines.
pub const KEYS: &[&str] = &[
    "dt_s",
    "duration_s",
    "laws",
    "epsilon",
    "peak_after_s",
    "name",
    "description",
    "base",
    "metric",
    "standoff_radius",
    "g",
    "h",
    "l",
    "plane_offset",
    "orbit",
    "lyapunov_mode",
    "speed",
    "turn_rate_max_deg_s",
    "start",
    "heading_deg",
    "heading_mode",
    "direction_deg",
    "after_last_leg",
    "legs",
    "center",
    "radius",
    "weight",
    "inner_radius",
    "activation",
    "position_noise",
    "velocity_noise",
    "delay_s",
    "seed",
    "param",
    "values",
    "from",
    "scale",
    "offset",
    "count",
];

/// Section headers for injected lines.
pub const HEADERS: &[&str] = &[
    "[guidance]",
    "[vehicle]",
    "[wind]",
    "[target]",
    "[[target.legs]]",
    "[[obstacles]]",
    "[estimate]",
    "[base]",
    "[base.guidance]",
    "[base.vehicle]",
    "[[base.target.legs]]",
    "[[axes]]",
    "[[links]]",
    "[random_target]",
    "[obstacles]",
    "[[guidance]]",
    "[target.legs]",
];

/// Characters a garbled byte becomes.
const GARBLE: &[char] = &[
    '0', '1', '9', '.', '-', '+', 'e', 'x', '_', ' ', '\t', '\n', '\r', '=', '[', ']', '{', '}',
    ',', '"', '\'', '#', '\\', '\0', '\u{7f}', 'é', '\u{feff}', '\u{202e}', 'ß', '∞',
];

/// One mutation's kind (kept in the case's log).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A number swapped for one of [`NUMBERS`] or [`VALUES`].
    SwapNumber,
    /// A whole `key = value` right-hand side swapped.
    SwapValue,
    /// A line dropped.
    DropLine,
    /// A line duplicated.
    DuplicateLine,
    /// A line moved elsewhere (into another table).
    MoveLine,
    /// A line cut short.
    CutLine,
    /// One to three characters replaced.
    Garble,
    /// A key misspelt.
    RenameKey,
    /// A `key = value` line or a section header inserted.
    Inject,
}

const KINDS: [Kind; 9] = [
    Kind::SwapNumber,
    Kind::SwapValue,
    Kind::DropLine,
    Kind::DuplicateLine,
    Kind::MoveLine,
    Kind::CutLine,
    Kind::Garble,
    Kind::RenameKey,
    Kind::Inject,
];

/// A mutator: a seeded generator and the mutations above.
pub struct Mutator {
    rng: Rng,
}

/// Where a number stands in the text: `start..end` bytes.
fn number_spans(text: &str) -> Vec<(usize, usize)> {
    let b = text.as_bytes();
    let mut spans = Vec::new();
    let mut i = 0;
    let mut in_str: Option<u8> = None;
    let mut in_comment = false;
    let mut after_eq = false;
    while i < b.len() {
        let c = b[i];
        if c == b'\n' {
            in_comment = false;
            in_str = None;
            after_eq = false;
            i += 1;
            continue;
        }
        if in_comment {
            i += 1;
            continue;
        }
        if let Some(q) = in_str {
            if c == b'\\' && q == b'"' {
                i += 2;
                continue;
            }
            if c == q {
                in_str = None;
            }
            i += 1;
            continue;
        }
        match c {
            b'#' => in_comment = true,
            b'"' | b'\'' => in_str = Some(c),
            b'=' => after_eq = true,
            _ => {}
        }
        let prev_ident = i > 0 && (b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'_');
        let starts = after_eq
            && !prev_ident
            && (c.is_ascii_digit()
                || ((c == b'-' || c == b'+') && b.get(i + 1).is_some_and(u8::is_ascii_digit)));
        if starts {
            let s = i;
            i += 1;
            while i < b.len()
                && (b[i].is_ascii_alphanumeric() || matches!(b[i], b'.' | b'_' | b'+' | b'-'))
            {
                i += 1;
            }
            spans.push((s, i));
            continue;
        }
        i += 1;
    }
    spans
}

/// A char boundary at or after `i`.
fn boundary(text: &str, mut i: usize) -> usize {
    while i < text.len() && !text.is_char_boundary(i) {
        i += 1;
    }
    i.min(text.len())
}

impl Mutator {
    /// A mutator seeded with `seed`.
    pub fn new(seed: u64) -> Self {
        Self {
            rng: Rng::new(seed),
        }
    }

    /// A number in `0..n` (`n > 0`).
    pub fn below(&mut self, n: usize) -> usize {
        (self.rng.next_u64() % n as u64) as usize
    }

    /// One of `items`.
    pub fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[self.below(items.len())]
    }

    fn hostile_value(&mut self) -> &'static str {
        if self.below(4) == 0 {
            self.pick(VALUES)
        } else {
            self.pick(NUMBERS)
        }
    }

    /// `text` with one to `max` mutations; also the kinds applied.
    pub fn mutate(&mut self, text: &str, max: usize) -> (String, Vec<Kind>) {
        let n = 1 + self.below(max.max(1));
        let mut out = text.to_owned();
        let mut kinds = Vec::with_capacity(n);
        for _ in 0..n {
            let kind = self.pick(&KINDS);
            out = self.apply(&out, kind);
            kinds.push(kind);
        }
        (out, kinds)
    }

    /// `text` with one to `max` numbers swapped (mutants of this kind are
    /// accepted more often, so they reach the runs).
    pub fn mutate_numbers(&mut self, text: &str, max: usize) -> (String, Vec<Kind>) {
        let n = 1 + self.below(max.max(1));
        let mut out = text.to_owned();
        for _ in 0..n {
            out = self.apply(&out, Kind::SwapNumber);
        }
        (out, vec![Kind::SwapNumber; n])
    }

    /// `text` with a mutation of `kind` (unchanged when it has nothing to
    /// act on).
    pub fn apply(&mut self, text: &str, kind: Kind) -> String {
        let lines: Vec<&str> = text.split_inclusive('\n').collect();
        if lines.is_empty() {
            return text.to_owned();
        }
        match kind {
            Kind::SwapNumber => {
                let spans = number_spans(text);
                if spans.is_empty() {
                    return self.apply(text, Kind::SwapValue);
                }
                let (s, e) = self.pick(&spans);
                format!("{}{}{}", &text[..s], self.hostile_value(), &text[e..])
            }
            Kind::SwapValue => {
                let with_eq: Vec<usize> = (0..lines.len())
                    .filter(|&i| {
                        let l = lines[i].trim_start();
                        !l.starts_with('#') && l.contains('=')
                    })
                    .collect();
                if with_eq.is_empty() {
                    return text.to_owned();
                }
                let i = self.pick(&with_eq);
                let (key, _) = lines[i].split_once('=').unwrap_or((lines[i], ""));
                let line = format!("{key}= {}\n", self.hostile_value());
                replace_line(&lines, i, &line)
            }
            Kind::DropLine => {
                let i = self.below(lines.len());
                replace_line(&lines, i, "")
            }
            Kind::DuplicateLine => {
                let i = self.below(lines.len());
                let line = ensure_newline(lines[i]);
                replace_line(&lines, i, &format!("{line}{line}"))
            }
            Kind::MoveLine => {
                let i = self.below(lines.len());
                let moved = ensure_newline(lines[i]);
                let mut rest: Vec<String> = lines.iter().map(|l| ensure_newline(l)).collect();
                rest.remove(i);
                let j = self.below(rest.len() + 1);
                rest.insert(j, moved);
                rest.concat()
            }
            Kind::CutLine => {
                let i = self.below(lines.len());
                let l = lines[i].trim_end_matches('\n');
                let at = boundary(l, self.below(l.len().max(1)));
                replace_line(&lines, i, &format!("{}\n", &l[..at]))
            }
            Kind::Garble => {
                let mut out = text.to_owned();
                for _ in 0..1 + self.below(3) {
                    if out.is_empty() {
                        break;
                    }
                    let at = boundary(&out, self.below(out.len()));
                    let end = boundary(&out, at + 1);
                    let c = self.pick(GARBLE);
                    out.replace_range(at..end, c.encode_utf8(&mut [0; 4]));
                }
                out
            }
            Kind::RenameKey => {
                let keyed: Vec<usize> = (0..lines.len())
                    .filter(|&i| {
                        let l = lines[i].trim_start();
                        l.contains('=') && l.chars().next().is_some_and(|c| c.is_ascii_alphabetic())
                    })
                    .collect();
                if keyed.is_empty() {
                    return text.to_owned();
                }
                let i = self.pick(&keyed);
                let (key, value) = lines[i].split_once('=').unwrap_or((lines[i], ""));
                let key = key.trim_end();
                let renamed = match self.below(3) {
                    0 => format!("{key}x"),
                    1 => key.chars().skip(1).collect(),
                    _ => key.to_uppercase(),
                };
                let renamed = if renamed.is_empty() {
                    "_".into()
                } else {
                    renamed
                };
                replace_line(&lines, i, &format!("{renamed} ={value}"))
            }
            Kind::Inject => {
                let line = if self.below(3) == 0 {
                    format!("{}\n", self.pick(HEADERS))
                } else {
                    format!("{} = {}\n", self.pick(KEYS), self.hostile_value())
                };
                let j = self.below(lines.len() + 1);
                let mut all: Vec<String> = lines.iter().map(|l| ensure_newline(l)).collect();
                all.insert(j, line);
                all.concat()
            }
        }
    }
}

fn ensure_newline(l: &str) -> String {
    if l.ends_with('\n') {
        l.to_owned()
    } else {
        format!("{l}\n")
    }
}

fn replace_line(lines: &[&str], i: usize, with: &str) -> String {
    let mut out = String::new();
    for (k, l) in lines.iter().enumerate() {
        if k == i {
            out.push_str(with);
        } else {
            out.push_str(l);
        }
    }
    out
}

/// The most digits a number in a message may run to (1e308 written out in
/// full is 309 digits: unreadable).
pub const MAX_DIGITS: usize = 24;

/// Checks that a message writes no number with more than [`MAX_DIGITS`]
/// digits in a row; the message's own input line (a syntax error quotes
/// it) is left out, as the file wrote it.
pub fn readable_numbers(msg: &str, text: &str) -> Result<(), String> {
    let mut run = 0;
    let mut start = 0;
    for (i, c) in msg.char_indices() {
        if c.is_ascii_digit() {
            if run == 0 {
                start = i;
            }
            run += 1;
            if run > MAX_DIGITS {
                let digits: String = msg[start..]
                    .chars()
                    .take_while(char::is_ascii_digit)
                    .collect();
                if !text.contains(&digits) {
                    return Err(format!(
                        "a number of {} digits in the message: {msg}",
                        digits.len()
                    ));
                }
            }
        } else {
            run = 0;
        }
    }
    Ok(())
}

/// Whether `msg` gives a TOML line number ("line 12").
pub fn names_a_line(msg: &str) -> bool {
    msg.match_indices("line ").any(|(i, m)| {
        msg[i + m.len()..]
            .chars()
            .next()
            .is_some_and(|c| c.is_ascii_digit())
    })
}

/// The last name in a key path: `obstacles[1].center[0]` → `center`.
pub fn last_key(path: &str) -> &str {
    let last = path.rsplit('.').next().unwrap_or(path);
    last.split('[').next().unwrap_or(last)
}

/// A key path with its indices dropped: `obstacles[1].center[0]` →
/// `obstacles[].center[]`.
pub fn schema_path(path: &str) -> String {
    let mut out = String::with_capacity(path.len());
    let mut in_index = false;
    for c in path.chars() {
        match c {
            '[' => {
                in_index = true;
                out.push('[');
            }
            ']' => {
                in_index = false;
                out.push(']');
            }
            _ if in_index => {}
            _ => out.push(c),
        }
    }
    out
}

/// Every key path of the scenario format (indices dropped).
pub const SCENARIO_PATHS: &[&str] = &[
    "name",
    "description",
    "dt_s",
    "duration_s",
    "laws",
    "laws[]",
    "epsilon",
    "peak_after_s",
    "guidance",
    "guidance.standoff_radius",
    "guidance.g",
    "guidance.h",
    "guidance.l",
    "guidance.plane_offset",
    "guidance.orbit",
    "guidance.lyapunov_mode",
    "guidance.k1",
    "guidance.k2",
    "guidance.beta",
    "path",
    "path.shape",
    "path.orientation_deg",
    "path.a",
    "path.b",
    "path.n",
    "path.offset",
    "path.ax",
    "path.ay",
    "path.fx",
    "path.fy",
    "path.phase_deg",
    "path.big_r",
    "path.small_r",
    "path.w1",
    "path.w2",
    "path.phi",
    "path.eta0",
    "vehicle",
    "vehicle.speed",
    "vehicle.turn_rate_max_deg_s",
    "vehicle.start",
    "vehicle.start[]",
    "vehicle.heading_deg",
    "vehicle.heading_mode",
    "wind",
    "wind.speed",
    "wind.direction_deg",
    "target",
    "target.start",
    "target.start[]",
    "target.after_last_leg",
    "target.legs",
    "target.legs[]",
    "target.legs[].heading_deg",
    "target.legs[].speed",
    "target.legs[].duration_s",
    "obstacles",
    "obstacles[]",
    "obstacles[].center",
    "obstacles[].center[]",
    "obstacles[].radius",
    "obstacles[].weight",
    "obstacles[].inner_radius",
    "obstacles[].activation",
    "estimate",
    "estimate.position_noise",
    "estimate.velocity_noise",
    "estimate.delay_s",
    "estimate.seed",
    "guidance.k1",
    "guidance.k2",
    "guidance.beta",
    "path",
    "path.shape",
    "path.orientation_deg",
    "path.a",
    "path.b",
    "path.n",
    "path.offset",
    "path.ax",
    "path.ay",
    "path.fx",
    "path.fy",
    "path.phase_deg",
    "path.big_r",
    "path.small_r",
    "path.w1",
    "path.w2",
    "path.phi",
    "path.eta0",
    "formation",
    "formation.vehicles",
    "formation.graph",
    "formation.edges",
    "formation.edges[]",
    "formation.edges[].from",
    "formation.edges[].to",
    "formation.edges[].lead_deg",
    "formation.method",
    "formation.gain",
    "formation.speed_gain",
    "formation.radius_limits",
    "formation.radius_limits[]",
    "formation.speed_limits",
    "formation.speed_limits[]",
    "formation.extrapolate",
    "formation.phase_tolerance_deg",
    "formation.starts",
    "formation.starts[]",
    "formation.starts[][]",
    "formation.radio",
    "formation.radio.period_s",
    "formation.radio.loss",
    "formation.radio.delay_s",
    "formation.radio.timeout_s",
    "formation.radio.seed",
];

/// Every key path of the sweep format outside the base scenario.
pub const SWEEP_PATHS: &[&str] = &[
    "name",
    "description",
    "base",
    "laws",
    "laws[]",
    "metric",
    "axes",
    "axes[]",
    "axes[].param",
    "axes[].values",
    "axes[].values[]",
    "axes[].values.start",
    "axes[].values.stop",
    "axes[].values.count",
    "axes[].values.scale",
    "links",
    "links[]",
    "links[].param",
    "links[].from",
    "links[].scale",
    "links[].offset",
    "random_target",
    "random_target.legs",
    "random_target.speed",
    "random_target.heading_deg",
    "random_target.duration_s",
    "random_target.after_last_leg",
    "basin",
    "basin.grid",
    "basin.headings",
    "basin.law",
];

/// Whether `field` names a field: one of the format's `paths`, or (for an
/// unknown field) a key that is in the text.
fn names_a_field(field: &str, unknown: bool, paths: &[&str], text: &str) -> bool {
    if field.is_empty() {
        return false;
    }
    if unknown {
        text.contains(last_key(field))
    } else {
        paths.contains(&schema_path(field).as_str())
    }
}

/// Checks a scenario rejection of `text` read as `file`: the message names
/// the file and either the TOML line or a field of the format (an unknown
/// field by a key that is in the text).
pub fn check_scenario_error(e: &ScenarioError, file: &str, text: &str) -> Result<(), String> {
    let msg = e.to_string();
    if !msg.contains(file) {
        return Err(format!(
            "the message does not name the file {file:?}: {msg}"
        ));
    }
    readable_numbers(&msg, text)?;
    match e {
        ScenarioError::Syntax { .. } => {
            if names_a_line(&msg) {
                Ok(())
            } else {
                Err(format!("a syntax error without a line number: {msg}"))
            }
        }
        ScenarioError::Invalid { field, reason, .. } => {
            if !msg.contains(&format!("`{field}`")) {
                return Err(format!("the message does not show `{field}`: {msg}"));
            }
            let unknown = reason.starts_with("unknown field");
            if names_a_field(field, unknown, SCENARIO_PATHS, text) {
                Ok(())
            } else {
                Err(format!("`{field}` is not a field of the file: {msg}"))
            }
        }
        ScenarioError::Io { .. } | ScenarioError::NotFound { .. } => {
            Err(format!("a file-system error from a text: {msg}"))
        }
    }
}

/// Checks a sweep rejection of `text` read as `file` (as
/// [`check_scenario_error`]; a base scenario named by preset or path may
/// also be reported as not found or unreadable, naming it).
pub fn check_sweep_error(e: &SweepError, file: &str, text: &str) -> Result<(), String> {
    let msg = e.to_string();
    if !msg.contains(file) {
        return Err(format!(
            "the message does not name the file {file:?}: {msg}"
        ));
    }
    readable_numbers(&msg, text)?;
    match e {
        SweepError::Invalid { field, message, .. } => {
            if field == "(file)" {
                return if names_a_line(message) {
                    Ok(())
                } else {
                    Err(format!("a syntax error without a line number: {msg}"))
                };
            }
            let unknown = message.starts_with("unknown field");
            if names_a_field(field, unknown, SWEEP_PATHS, text) {
                Ok(())
            } else {
                Err(format!("`{field}` is not a field of the file: {msg}"))
            }
        }
        SweepError::Base { source, .. } => match source.as_ref() {
            // The field is `base`; its value is shown as read (escapes
            // decoded), so it need not be in the text as written.
            ScenarioError::NotFound { name, .. } | ScenarioError::Io { file: name, .. } => {
                if msg.contains("base scenario") && msg.contains(name.as_str()) {
                    Ok(())
                } else {
                    Err(format!("a base scenario not named as such: {msg}"))
                }
            }
            inner => {
                let inner_file = match inner {
                    ScenarioError::Syntax { file, .. } | ScenarioError::Invalid { file, .. } => {
                        file.clone()
                    }
                    _ => file.to_owned(),
                };
                if !inner_file.contains(file) {
                    return Err(format!("the base's error does not name {file:?}: {msg}"));
                }
                check_scenario_error(inner, &inner_file, text)
                    .map_err(|m| format!("base: {m} (in: {msg})"))
            }
        },
        SweepError::Point { param, source, .. } => {
            let param_known = circumnav::sweep::Swept::parse(param).is_ok();
            if !param_known {
                return Err(format!("a grid point names no parameter: {msg}"));
            }
            match source.as_ref() {
                ScenarioError::Invalid { field, .. }
                    if names_a_field(field, false, SCENARIO_PATHS, text) =>
                {
                    Ok(())
                }
                other => Err(format!("a grid point rejected without a field: {other}")),
            }
        }
        SweepError::Io { .. } | SweepError::Merge(_) => {
            Err(format!("a file-system or merge error from a text: {msg}"))
        }
    }
}

/// Every number in an accepted scenario, by field path.
pub fn numbers(s: &Scenario) -> Vec<(String, f64)> {
    let mut v = vec![
        ("dt_s".to_owned(), s.dt_s),
        ("duration_s".to_owned(), s.duration_s),
        ("peak_after_s".to_owned(), s.peak_after_s),
        (
            "guidance.standoff_radius".to_owned(),
            s.guidance.standoff_radius.unwrap_or(1.0),
        ),
        ("guidance.g".to_owned(), s.guidance.g),
        ("guidance.h".to_owned(), s.guidance.h),
        ("guidance.l".to_owned(), s.guidance.l),
        ("guidance.plane_offset".to_owned(), s.guidance.plane_offset),
        ("vehicle.speed".to_owned(), s.vehicle.speed),
        (
            "vehicle.turn_rate_max_rad_s".to_owned(),
            s.vehicle.turn_rate_max_rad_s,
        ),
        ("vehicle.start[0]".to_owned(), s.vehicle.start.x),
        ("vehicle.start[1]".to_owned(), s.vehicle.start.y),
        (
            "vehicle.start_heading_rad".to_owned(),
            s.vehicle.start_heading_rad,
        ),
        ("wind.speed".to_owned(), s.wind.speed),
        ("wind.direction_rad".to_owned(), s.wind.direction_rad),
        ("target.start[0]".to_owned(), s.target.start.x),
        ("target.start[1]".to_owned(), s.target.start.y),
    ];
    if let Some(e) = s.epsilon {
        v.push(("epsilon".to_owned(), e));
    }
    for (i, l) in s.target.legs.iter().enumerate() {
        v.push((format!("target.legs[{i}].heading_rad"), l.heading_rad));
        v.push((format!("target.legs[{i}].speed"), l.speed));
        v.push((format!("target.legs[{i}].duration_s"), l.duration_s));
    }
    for (i, o) in s.obstacles.iter().enumerate() {
        v.push((format!("obstacles[{i}].center[0]"), o.center.x));
        v.push((format!("obstacles[{i}].center[1]"), o.center.y));
        v.push((format!("obstacles[{i}].radius"), o.radius));
        v.push((format!("obstacles[{i}].weight"), o.weight));
        v.push((format!("obstacles[{i}].inner_radius"), o.inner_radius));
    }
    if let Some(e) = &s.estimate {
        v.push(("estimate.position_noise".to_owned(), e.position_noise));
        v.push(("estimate.velocity_noise".to_owned(), e.velocity_noise));
        v.push(("estimate.delay_s".to_owned(), e.delay_s));
    }
    v
}

/// Whether the field (as [`numbers`] names it) must be positive.
fn must_be_positive(field: &str) -> bool {
    matches!(
        schema_path(field).as_str(),
        "dt_s"
            | "duration_s"
            | "epsilon"
            | "guidance.standoff_radius"
            | "vehicle.speed"
            | "vehicle.turn_rate_max_rad_s"
            | "target.legs[].duration_s"
            | "obstacles[].radius"
            | "obstacles[].inner_radius"
    )
}

/// Checks an accepted scenario: every number finite and at most
/// `MAX_MAGNITUDE` in size, every positive one at least `MIN_POSITIVE`, at
/// least one step and one law, and written back and read again it is the
/// same scenario.
pub fn check_scenario_accepted(s: &Scenario, file: &str) -> Result<(), String> {
    let max = MAX_MAGNITUDE;
    if let Some((k, v)) = numbers(s)
        .into_iter()
        .find(|(_, v)| v.is_nan() || v.abs() > max)
    {
        return Err(format!(
            "accepted with `{k}` = {v:e} (more than {max:e} or not finite)"
        ));
    }
    let min = MIN_POSITIVE;
    if let Some((k, v)) = numbers(s).into_iter().find(|(k, v)| {
        // Turn rates are kept in radians, bounded in degrees.
        let floor = if k.ends_with("_rad_s") {
            min.to_radians()
        } else {
            min
        };
        must_be_positive(k) && (v.is_nan() || *v < floor)
    }) {
        return Err(format!("accepted with `{k}` = {v:e} (below {min:e})"));
    }
    if s.steps() < 1 || s.laws.is_empty() || s.target.legs.is_empty() {
        return Err(format!(
            "accepted with {} steps, {} laws, {} legs",
            s.steps(),
            s.laws.len(),
            s.target.legs.len()
        ));
    }
    let text = s.to_toml_string();
    match Scenario::from_toml_str(&text, file, &s.name) {
        Ok(back) if back == *s => Ok(()),
        Ok(back) => Err(format!(
            "written and read back it differs:\n{text}\nfirst: {s:?}\nback: {back:?}"
        )),
        Err(e) => Err(format!("written back it is rejected: {e}\n{text}")),
    }
}

/// Whether `back` is `s` read back: every number equal, angles (kept in
/// radians, written in degrees) to 1e-15 relative where no degree value
/// converts back exactly (a random target's drawn headings).
fn same_read_back(s: &Scenario, back: &Scenario) -> Result<(), String> {
    let (a, b) = (numbers(s), numbers(back));
    if a.len() != b.len() {
        return Err(format!(
            "{} numbers written, {} read back",
            a.len(),
            b.len()
        ));
    }
    for ((k, x), (_, y)) in a.iter().zip(&b) {
        let close = k.ends_with("_rad") && (x - y).abs() <= 1e-15 * x.abs().max(1.0);
        if x.to_bits() != y.to_bits() && !(x == y || close) {
            return Err(format!("`{k}` written as {x}, read back as {y}"));
        }
    }
    if (&s.name, &s.laws, s.estimate.map(|e| e.seed))
        != (&back.name, &back.laws, back.estimate.map(|e| e.seed))
    {
        return Err(format!(
            "written and read back it differs:\nfirst: {s:?}\nback: {back:?}"
        ));
    }
    Ok(())
}

/// Checks an accepted sweep: the base and three points' scenarios (the
/// first, a middle one and the last) hold only finite numbers and can be
/// written and read back.
pub fn check_sweep_accepted(s: &Sweep, file: &str) -> Result<(), String> {
    if s.is_empty() || s.axes.is_empty() || s.axes.len() > 2 {
        return Err(format!(
            "accepted with {} points on {} axes",
            s.len(),
            s.axes.len()
        ));
    }
    if s.len() as f64 > MAX_POINTS {
        return Err(format!(
            "accepted with {} points, more than {MAX_POINTS:e}",
            s.len()
        ));
    }
    check_scenario_accepted(&s.base, file).map_err(|m| format!("base: {m}"))?;
    for i in [0, s.len() / 2, s.len() - 1] {
        let p = s
            .scenario(i)
            .map_err(|e| format!("point {i} of an accepted sweep is rejected: {e}"))?;
        let max = MAX_MAGNITUDE;
        if let Some((k, v)) = numbers(&p)
            .into_iter()
            .find(|(_, v)| v.is_nan() || v.abs() > max)
        {
            return Err(format!("point {i} accepted with `{k}` = {v:e}"));
        }
        let text = p.to_toml_string();
        let back = Scenario::from_toml_str(&text, file, &p.name)
            .map_err(|e| format!("point {i} written back is rejected: {e}\n{text}"))?;
        same_read_back(&p, &back).map_err(|m| format!("point {i}: {m}"))?;
    }
    Ok(())
}
