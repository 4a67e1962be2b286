//! TOML in and out: serde reads a section (unknown keys refused, defaults
//! applied), and every error gets its full key path, the value found and its
//! line in the file.

use serde::de::DeserializeOwned;

use super::{Decl, Fields, Invalid, Node, Seg, describe, parse_path};

/// A TOML document with the places of its keys and values, for messages.
pub struct Source<'t> {
    text: &'t str,
    spans: Option<toml::Spanned<toml::de::DeTable<'t>>>,
}

impl<'t> Source<'t> {
    /// The document `text`.
    pub fn new(text: &'t str) -> Self {
        Self {
            text,
            spans: toml::de::DeTable::parse(text).ok(),
        }
    }

    /// Line and column (from 1) of the value at `path` (or of its table).
    pub fn line_col(&self, path: &str) -> Option<(usize, usize)> {
        use toml::de::DeValue;
        let mut span = None;
        let mut here: Option<&DeValue<'_>> = None;
        let top = self.spans.as_ref()?;
        for seg in parse_path(path)? {
            let found = match (seg, here) {
                (Seg::Key(k), None) => top.get_ref().iter().find(|(key, _)| key.get_ref() == k),
                (Seg::Key(k), Some(DeValue::Table(t))) => {
                    t.iter().find(|(key, _)| key.get_ref() == k)
                }
                (Seg::Index(i), Some(DeValue::Array(a))) => {
                    let v = a.get(i)?;
                    span = Some(v.span());
                    here = Some(v.get_ref());
                    continue;
                }
                _ => None,
            };
            let Some((_, v)) = found else { break };
            span = Some(v.span());
            here = Some(v.get_ref());
        }
        let at = span?.start;
        let before = &self.text[..at.min(self.text.len())];
        let line = before.matches('\n').count() + 1;
        let col = before
            .rfind('\n')
            .map_or(before.len(), |i| before.len() - i - 1)
            + 1;
        Some((line, col))
    }
}

/// The value at a key path in a parsed table, if there is one.
pub fn lookup<'a>(table: &'a toml::Table, path: &str) -> Option<&'a toml::Value> {
    let mut here: Option<&toml::Value> = None;
    for seg in parse_path(path)? {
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

/// The declaration of the field at `path` in a section of type `S`.
fn doc_at<S: Fields + Default>(path: &str) -> String {
    let Some(segs) = parse_path(path) else {
        return String::new();
    };
    super::info_path::<S>(&segs)
        .map(|m| m.doc.to_owned())
        .unwrap_or_else(|_| {
            // A table, not a number: its doc line is its parent's declaration.
            let mut doc = String::new();
            if let [Seg::Key(k)] = segs[..] {
                S::default().fields_ref(&mut |d: &Decl, _: &dyn Node| {
                    if d.key == k {
                        doc = d.meta.doc.to_owned();
                    }
                });
            }
            doc
        })
}

/// Reads `table` into a section of type `S` (`shown` is the table as the
/// file has it, for the values messages echo), whose text is `source` and
/// which sits at `prefix` there (`base` for a sweep's base scenario; empty
/// at the top). `rename` maps serde's path of an error to the file's
/// (a `[path]` table's shape keys are read through a tag).
pub fn read_table<S: DeserializeOwned + Fields + Default>(
    table: toml::Table,
    shown: &toml::Table,
    source: &Source<'_>,
    prefix: &str,
    rename: impl Fn(&str, &str) -> (String, Option<String>),
) -> Result<S, Invalid> {
    serde_path_to_error::deserialize(toml::Value::Table(table))
        .map_err(|e| serde_error(e, shown, source, prefix, rename, doc_at::<S>))
}

/// A serde error as an [`Invalid`]: the key path relative to `prefix` (an
/// unknown or missing key included), the value found in `shown`, what was
/// expected (`doc` gives a missing key's doc line) and the line in `source`.
pub fn serde_error(
    e: serde_path_to_error::Error<toml::de::Error>,
    shown: &toml::Table,
    source: &Source<'_>,
    prefix: &str,
    rename: impl Fn(&str, &str) -> (String, Option<String>),
    doc: impl Fn(&str) -> String,
) -> Invalid {
    let serde_path = e.path().to_string();
    let serde_path = if serde_path == "." {
        String::new()
    } else {
        serde_path
    };
    let message = e.into_inner().message().trim_end().to_owned();
    let message = message.as_str();
    // Keys named in the message: `unknown field `x``, `missing field `x``.
    let named = |what: &str| {
        message
            .strip_prefix(what)
            .and_then(|r| r.strip_prefix('`'))
            .and_then(|r| r.split('`').next())
            .map(str::to_owned)
    };
    let (unknown, missing) = (named("unknown field "), named("missing field "));
    let mut path = serde_path;
    if let Some(k) = unknown.as_ref().or(missing.as_ref())
        && path.rsplit('.').next() != Some(k.as_str())
    {
        path = super::At(path).key(k);
    }
    let (path, renamed_reason) = rename(&path, message);
    let value = lookup(shown, &path).map_or_else(|| "(missing)".to_owned(), describe);
    let mut reason = renamed_reason.unwrap_or_else(|| match message.split_once(", expected ") {
        _ if missing.is_some() => match doc(&path) {
            d if d.is_empty() => "required".to_owned(),
            d => format!("required: {d}"),
        },
        // Whole-number keys: say what the file needs.
        Some((found, "i64" | "u64")) if found.starts_with("invalid type") => {
            "expected a whole number".to_owned()
        }
        Some((found, want)) if found.starts_with("invalid type") => format!("expected {want}"),
        _ => message.to_owned(),
    });
    if let Some((line, col)) = source.line_col(&super::At(prefix.to_owned()).key(&path)) {
        reason.push_str(&format!(" (line {line}, column {col})"));
    }
    Invalid::new(path, value, reason)
}
