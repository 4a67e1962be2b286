//! Metrics declared once: what every face needs to show a report's numbers.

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
