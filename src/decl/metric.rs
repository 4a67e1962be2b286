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

impl<M> Metric<M> {
    /// The metric `key` (its field) with its doc line, read by `get`; the
    /// rest is set by the builder calls `#[metric(...)]` lists.
    pub const fn new(key: &'static str, doc: &'static str, get: fn(&M) -> Option<f64>) -> Self {
        Self {
            key,
            label: key,
            unit: "1",
            precision: 3,
            null_when: "",
            doc,
            in_sweeps: false,
            higher_is_better: false,
            get,
        }
    }
    /// Labelled so in tables and plots.
    pub const fn label(mut self, label: &'static str) -> Self {
        self.label = label;
        self
    }
    /// In this unit.
    pub const fn unit(mut self, unit: &'static str) -> Self {
        self.unit = unit;
        self
    }
    /// Shown with this many decimals.
    pub const fn precision(mut self, decimals: usize) -> Self {
        self.precision = decimals;
        self
    }
    /// Null when this happens.
    pub const fn null_when(mut self, when: &'static str) -> Self {
        self.null_when = when;
        self
    }
    /// Listed by sweeps.
    pub const fn sweeps(mut self) -> Self {
        self.in_sweeps = true;
        self
    }
    /// A larger value is better.
    pub const fn higher_is_better(mut self) -> Self {
        self.higher_is_better = true;
        self
    }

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
