//! Named choices (`cw`/`ccw`, the laws, the shapes, …): plain enums whose
//! names come from one derive, strum's `kebab-case` (serde's `rename_all`
//! gives the same names in files; a test holds the two together). The
//! command line, scenario files, the app's pickers, help texts and error
//! messages all list [`Choice::ALL`] by [`Choice::name`]: nowhere is a list
//! of names written by hand.

/// A named choice: derive `strum::VariantArray`, `strum::IntoStaticStr`,
/// `strum::EnumString` (and `strum::Display`) with
/// `#[strum(serialize_all = "kebab-case")]`, then `impl Choice for … {}`.
pub trait Choice:
    Copy + PartialEq + strum::VariantArray + Into<&'static str> + std::str::FromStr + 'static
{
    /// Every value, in the order messages and pickers list them.
    const ALL: &'static [Self] = Self::VARIANTS;

    /// The name in files and on the command line.
    fn name(self) -> &'static str {
        self.into()
    }

    /// The value named `s`.
    fn from_name(s: &str) -> Option<Self> {
        s.parse().ok()
    }

    /// Every name, as a list in words (`gvf-sum, gvf-normalized, lyapunov
    /// or gvf-parametric`).
    fn names() -> String {
        let names: Vec<&str> = Self::ALL.iter().map(|c| c.name()).collect();
        match names.split_last() {
            Some((last, rest)) if !rest.is_empty() => format!("{} or {last}", rest.join(", ")),
            _ => names.concat(),
        }
    }

    /// The value named `s`, or an error that names `what` and every name.
    fn parse_named(what: &'static str, s: &str) -> Result<Self, UnknownName> {
        Self::from_name(s).ok_or_else(|| UnknownName {
            what,
            given: s.to_owned(),
            names: Self::names(),
        })
    }
}

/// A name that is none of a choice's.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("unknown {what} {given:?}: expected one of {names}")]
pub struct UnknownName {
    /// What the choice is (`law`, `part`).
    pub what: &'static str,
    /// The name given.
    pub given: String,
    /// Every name, comma-separated.
    pub names: String,
}
