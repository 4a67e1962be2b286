//! The tuner's objective: an expression over metric names
//! (`steady_rms_error + 0.01 * steady_turn_rate_sign_flips_per_s`).
//!
//! The text goes through the typed paths' own front
//! ([`crate::field::path::expr`]'s column-aware check, with metric names as
//! its variables instead of `x` and `y`), so it has their grammar, their
//! functions and their errors by column; exmex then parses the checked
//! text over `f64` and evaluates it. The paths compile exmex's tree to a
//! tape with derivatives because the field is evaluated millions of times
//! and needs a gradient; an objective is evaluated once per flight and
//! needs neither, so exmex's own evaluation is used as it is.

use exmex::{Express as _, FlatEx};

use crate::field::path::{ExprError, ExprErrorKind};
use crate::report::LawReport;

/// An objective that cannot be used, with what is wrong and where.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum ObjectiveError {
    /// A name that is no metric.
    #[error("objective {text:?}: column {column}: unknown metric `{name}` (metrics: {metrics})")]
    UnknownMetric {
        /// The objective as given.
        text: String,
        /// 1-based column of the name.
        column: usize,
        /// The name.
        name: String,
        /// Every metric name, comma-separated.
        metrics: String,
    },
    /// The text does not parse.
    #[error("objective {text:?}: column {column}: {message}")]
    Syntax {
        /// The objective as given.
        text: String,
        /// 1-based column of the problem.
        column: usize,
        /// What is wrong.
        message: String,
    },
    /// No metric in it: every flight would score the same.
    #[error("objective {text:?}: names no metric, so every flight scores the same")]
    Constant {
        /// The objective as given.
        text: String,
    },
}

/// A parsed objective over metric names; lower is better.
#[derive(Clone, Debug)]
pub struct Objective {
    text: String,
    /// Boxed: exmex's flat expression is about 19 KB inline.
    flat: Box<FlatEx<f64>>,
    /// The metric names exmex's variables stand for, in its order.
    metrics: Vec<String>,
}

impl Objective {
    /// Parses `text`, whose variables are the names [`crate::sweep::is_metric`]
    /// accepts (the columns of a sweep's CSV).
    pub fn parse(text: &str) -> Result<Self, ObjectiveError> {
        let syntax = |e: ExprError| {
            let message = match &e.kind {
                ExprErrorKind::ExpectedOperand => {
                    "expected a number, a metric, a function or `(`".to_owned()
                }
                ExprErrorKind::NotDifferentiable { name } => {
                    format!("unknown function `{name}`")
                }
                k => k.to_string(),
            };
            ObjectiveError::Syntax {
                text: text.to_owned(),
                column: e.column,
                message,
            }
        };
        let checked = crate::field::path::expr::check_over(text, &crate::sweep::is_metric)
            .map_err(|e| match e.kind {
                ExprErrorKind::UnknownVariable { name } => ObjectiveError::UnknownMetric {
                    text: text.to_owned(),
                    column: e.column,
                    name,
                    metrics: crate::sweep::metric_names(),
                },
                _ => syntax(e),
            })?;
        let flat = FlatEx::<f64>::parse(&checked.text).map_err(|e| ObjectiveError::Syntax {
            text: text.to_owned(),
            column: 1,
            message: e.msg().to_owned(),
        })?;
        let metrics: Vec<String> = flat.var_names().to_vec();
        if metrics.is_empty() {
            return Err(ObjectiveError::Constant {
                text: text.to_owned(),
            });
        }
        Ok(Self {
            text: text.to_owned(),
            flat: Box::new(flat),
            metrics,
        })
    }

    /// The text as given.
    pub fn text(&self) -> &str {
        &self.text
    }

    /// The metrics it reads, sorted by name.
    pub fn metrics(&self) -> &[String] {
        &self.metrics
    }

    /// Its value for a flight's metrics (`None`: a metric it reads is null
    /// there, or the value is not finite).
    pub fn eval(&self, report: &LawReport) -> Option<f64> {
        let values: Option<Vec<f64>> = self
            .metrics
            .iter()
            .map(|m| crate::sweep::metric_value(report, m))
            .collect();
        self.eval_values(&values?)
    }

    /// Its value with the metrics [`Objective::metrics`] at `values`, in
    /// that order (`None`: not finite).
    pub fn eval_values(&self, values: &[f64]) -> Option<f64> {
        self.flat.eval(values).ok().filter(|v| v.is_finite())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn weights_metrics_as_written() {
        let o = Objective::parse("steady_rms_error + 0.01 * steady_turn_rate_sign_flips_per_s")
            .expect("parses");
        assert_eq!(
            o.metrics(),
            ["steady_rms_error", "steady_turn_rate_sign_flips_per_s"]
        );
        assert_eq!(o.eval_values(&[0.5, 100.0]), Some(1.5));
        // exmex orders its variables by name.
        let o = Objective::parse("max(peak_abs_error, 2) - distance_flown^2").expect("parses");
        assert_eq!(o.eval_values(&[1.0, 3.0]), Some(2.0));
    }

    #[test]
    fn errors_name_the_value_and_column() {
        let e = Objective::parse("steady_rms_error + 0.01 * flips").expect_err("no metric");
        let ObjectiveError::UnknownMetric { column, name, .. } = &e else {
            panic!("{e}")
        };
        assert_eq!((*column, name.as_str()), (27, "flips"));
        assert!(
            e.to_string().contains("steady_turn_rate_sign_flips_per_s"),
            "{e}"
        );
        let e = Objective::parse("steady_rms_error +").expect_err("open");
        assert!(
            e.to_string()
                .contains("column 19: expected a number, a metric"),
            "{e}"
        );
        assert!(matches!(
            Objective::parse("1 + 2"),
            Err(ObjectiveError::Constant { .. })
        ));
    }
}
