//! The CSV of every flight: a provenance comment, a header, one row per
//! evaluation in the order flown.

use std::fmt::Write as _;

use crate::choice::Choice as _;

use super::{Goal, Outcome, Tune};

fn cell(v: Option<f64>) -> String {
    v.map_or(String::new(), |x| format!("{x:?}"))
}

/// The CSV text: `evaluation,round,particle`, each parameter, then
/// `objective` (or the front's `on_front`, 1 or 0), every sweep metric and
/// `error` (why a point's scenario was refused; empty when it flew).
pub fn to_csv(tune: &Tune, outcome: &Outcome) -> String {
    let mut out = String::new();
    let goal = match &tune.goal {
        Goal::Minimize(o) => format!("objective {:?}", o.text()),
        Goal::Pareto([a, b]) => format!("front {a},{b}"),
    };
    let _ = writeln!(
        out,
        "# circumnav {} commit {} tune {} law {} {goal} evaluations {} particles {} seed {}{}",
        env!("CARGO_PKG_VERSION"),
        env!("CIRCUMNAV_COMMIT"),
        tune.base.name,
        tune.law.name(),
        tune.evaluations,
        tune.particles,
        tune.seed,
        if outcome.interrupted {
            " interrupted"
        } else {
            ""
        }
    );
    let mut h = String::from("evaluation,round,particle");
    for p in &tune.params {
        let _ = write!(h, ",{}", p.param);
    }
    h.push_str(match tune.goal {
        Goal::Minimize(_) => ",objective",
        Goal::Pareto(_) => ",on_front",
    });
    for m in crate::sweep::metrics() {
        let _ = write!(h, ",{}", m.key);
    }
    h.push_str(",error");
    let _ = writeln!(out, "{h}");
    let front: Vec<usize> = outcome.front().iter().map(|e| e.index).collect();
    for e in &outcome.evaluations {
        let _ = write!(out, "{},{},{}", e.index, e.round, e.particle);
        for v in &e.values {
            let _ = write!(out, ",{v:?}");
        }
        match tune.goal {
            Goal::Minimize(_) => {
                let _ = write!(out, ",{}", cell(e.objective));
            }
            Goal::Pareto(_) => {
                let _ = write!(out, ",{}", u8::from(front.contains(&e.index)));
            }
        }
        for m in crate::sweep::metrics() {
            let v = e.report.as_ref().ok().and_then(|r| (m.get)(&r.metrics));
            let _ = write!(out, ",{}", cell(v));
        }
        let error = e.report.as_ref().err().map_or(String::new(), |why| {
            format!("\"{}\"", why.replace('"', "\"\""))
        });
        let _ = writeln!(out, ",{error}");
    }
    out
}
