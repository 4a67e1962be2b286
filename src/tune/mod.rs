//! Tuning: named scenario parameters (the paths sweeps use, e.g.
//! `guidance.g`) searched by a particle swarm ([`swarm`]) for one law's
//! flight, against an objective over metric names ([`objective`]) or for
//! the non-dominated set of two metrics ([`pareto`]).
//!
//! Each round flies every particle's scenario in parallel on rayon's pool;
//! the results are gathered in particle order and every random number is
//! drawn in one place, so the evaluations, and everything written from
//! them, are the same whatever the number of threads. An interrupt flag
//! stops the run between flights, keeping every finished flight (and so
//! the best so far).

pub mod csv;
pub mod objective;
pub mod pareto;
#[cfg(feature = "app")]
pub mod plot;
pub mod swarm;

use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

use rayon::prelude::*;

use crate::choice::Choice as _;
use crate::decl::{Metrics as _, Rule, fmt_num};
use crate::field::LawKind;
use crate::report::LawReport;
use crate::sim::metrics::LawMetrics;
use crate::sim::params::Param;
use crate::sim::{Scenario, World};

pub use objective::{Objective, ObjectiveError};

/// A tuning that cannot start, naming the value at fault.
#[derive(Debug, thiserror::Error)]
pub enum TuneError {
    /// A parameter that is not one, or not in this scenario.
    #[error("parameter {spec:?}: {message}")]
    Param {
        /// The parameter as given (`path` or `path=lo:hi`).
        spec: String,
        /// What is wrong.
        message: String,
    },
    /// A range that cannot be searched.
    #[error("parameter `{param}`: range {range:?}: {message}")]
    Range {
        /// The parameter.
        param: String,
        /// The range as given.
        range: String,
        /// What is wrong.
        message: String,
    },
    /// A parameter given twice.
    #[error("parameter `{0}` is given twice")]
    Repeated(String),
    /// The objective does not parse.
    #[error(transparent)]
    Objective(#[from] ObjectiveError),
    /// A front's metric that is not a metric.
    #[error("front metric {name:?}: not a metric (metrics: {metrics})")]
    Metric {
        /// The name given.
        name: String,
        /// Every metric name.
        metrics: String,
    },
    /// A front of one metric against itself.
    #[error("front metrics {0:?} and {0:?}: a front needs two different metrics")]
    SameMetric(String),
    /// The law does not fly the scenario's path.
    #[error("law {law}: does not fly this scenario's {shape} path")]
    Law {
        /// The law.
        law: String,
        /// The path's shape.
        shape: String,
    },
    /// A budget of nothing.
    #[error("{what} {value}: need at least one")]
    Budget {
        /// `evaluations` or `particles`.
        what: &'static str,
        /// The value given.
        value: usize,
    },
}

/// One searched parameter and its range, in the file's units.
#[derive(Clone, Debug, PartialEq)]
pub struct TuneParam {
    /// The parameter.
    pub param: Param,
    /// `[lo, hi]`.
    pub range: [f64; 2],
    /// Whether its values are whole numbers (rounded before a flight).
    pub whole: bool,
}

impl TuneParam {
    /// `path` (the range its declaration gives: the app's slider, else the
    /// rule's bounds) or `path=lo:hi`.
    pub fn parse(spec: &str) -> Result<Self, TuneError> {
        let (path, range) = match spec.split_once('=') {
            Some((p, r)) => (p.trim(), Some(r.trim())),
            None => (spec.trim(), None),
        };
        let param = Param::parse(path).map_err(|message| TuneError::Param {
            spec: spec.to_owned(),
            message,
        })?;
        let meta = param.info().meta;
        let whole = matches!(meta.rule, Rule::Whole(..));
        let range = match range {
            Some(text) => {
                let bad = |message: String| TuneError::Range {
                    param: path.to_owned(),
                    range: text.to_owned(),
                    message,
                };
                let (lo, hi) = text
                    .split_once(':')
                    .ok_or_else(|| bad("expected lo:hi, e.g. 0.1:5".to_owned()))?;
                let num = |s: &str| {
                    s.trim()
                        .parse::<f64>()
                        .ok()
                        .filter(|v| v.is_finite())
                        .ok_or_else(|| bad(format!("{:?} is not a number", s.trim())))
                };
                let (lo, hi) = (num(lo)?, num(hi)?);
                if lo >= hi {
                    return Err(bad(format!(
                        "the low end {} must be below the high end {}",
                        fmt_num(lo),
                        fmt_num(hi)
                    )));
                }
                for v in [lo, hi] {
                    meta.rule
                        .check(v)
                        .map_err(|why| bad(format!("{}: {why}", fmt_num(v))))?;
                }
                [lo, hi]
            }
            None => match (meta.slider, meta.rule) {
                (Some(s), _) => [s.lo, s.hi],
                (None, Rule::Within(lo, hi) | Rule::Whole(lo, hi)) => [lo, hi],
                _ => {
                    return Err(TuneError::Param {
                        spec: spec.to_owned(),
                        message: format!(
                            "declares no range (no slider, no bounded rule): give one as {path}=lo:hi"
                        ),
                    });
                }
            },
        };
        Ok(Self {
            param,
            range,
            whole,
        })
    }
}

/// What the tuning looks for.
#[derive(Clone, Debug)]
pub enum Goal {
    /// The lowest value of an objective (a flight where it is null scores
    /// worst).
    Minimize(Objective),
    /// The non-dominated set of two metrics, each lower-is-better unless
    /// its declaration says higher is (as `coverage`).
    Pareto([String; 2]),
}

impl Goal {
    /// A front of the metrics `a` and `b`.
    pub fn pareto(a: &str, b: &str) -> Result<Self, TuneError> {
        for m in [a, b] {
            if !crate::sweep::is_metric(m) {
                return Err(TuneError::Metric {
                    name: m.to_owned(),
                    metrics: crate::sweep::metric_names(),
                });
            }
        }
        if a == b {
            return Err(TuneError::SameMetric(a.to_owned()));
        }
        Ok(Self::Pareto([a.to_owned(), b.to_owned()]))
    }
}

/// A checked tuning, ready to run.
#[derive(Clone, Debug)]
pub struct Tune {
    /// The scenario every flight starts from, flying the tuned law alone.
    pub base: Scenario,
    /// The tuned law.
    pub law: LawKind,
    /// The parameters searched, in the order given.
    pub params: Vec<TuneParam>,
    /// What is looked for.
    pub goal: Goal,
    /// Flights in all.
    pub evaluations: usize,
    /// Particles in the swarm (flights per round).
    pub particles: usize,
    /// The swarm's seed.
    pub seed: u64,
}

/// A particle's cost of a flight: `cost(particle, flight)`, lower better.
type Cost<'a> = Box<dyn Fn(usize, &Evaluation) -> f64 + 'a>;

/// One flight of the tuning.
#[derive(Clone, Debug)]
pub struct Evaluation {
    /// Its number, from 0, in the order flown (round by round, particle by
    /// particle).
    pub index: usize,
    /// The swarm's round.
    pub round: usize,
    /// The particle.
    pub particle: usize,
    /// Each parameter's value, as set (whole numbers rounded).
    pub values: Vec<f64>,
    /// The flight's metrics, or why the point's scenario was refused.
    pub report: Result<LawReport, String>,
    /// The objective's value (minimizing; `None`: null, or refused).
    pub objective: Option<f64>,
    /// The two metrics of a front, each signed so that lower is better
    /// (`None`: either null, or refused).
    pub pair: Option<[f64; 2]>,
}

/// What a tuning found.
#[derive(Clone, Debug)]
pub struct Outcome {
    /// Every flight, in order.
    pub evaluations: Vec<Evaluation>,
    /// Whether the interrupt flag stopped it early.
    pub interrupted: bool,
}

impl Outcome {
    /// The flight with the lowest objective (the first of equals).
    pub fn best(&self) -> Option<&Evaluation> {
        self.evaluations
            .iter()
            .filter_map(|e| e.objective.map(|o| (o, e)))
            .min_by(|a, b| a.0.total_cmp(&b.0))
            .map(|(_, e)| e)
    }

    /// The front: the flights whose pair no other flight dominates, in
    /// increasing first metric.
    pub fn front(&self) -> Vec<&Evaluation> {
        let pairs: Vec<(usize, [f64; 2])> = self
            .evaluations
            .iter()
            .filter_map(|e| e.pair.map(|p| (e.index, p)))
            .collect();
        pareto::front(&pairs)
            .into_iter()
            .map(|i| &self.evaluations[i])
            .collect()
    }
}

/// The metric's value signed so that lower is better.
fn lower_is_better(report: &LawReport, name: &str) -> Option<f64> {
    let v = crate::sweep::metric_value(report, name)?;
    let higher = LawMetrics::metric(name).is_some_and(|m| m.higher_is_better)
        || crate::sim::formation::FormationMetrics::metric(name)
            .is_some_and(|m| m.higher_is_better);
    v.is_finite().then_some(if higher { -v } else { v })
}

impl Tune {
    /// A tuning of `law` in `base` (flown alone), checked: the law flies
    /// the path, every parameter is in the scenario and given once, the
    /// budget is at least one flight and one particle.
    pub fn new(
        base: &Scenario,
        law: LawKind,
        params: Vec<TuneParam>,
        goal: Goal,
        evaluations: usize,
        particles: usize,
        seed: u64,
    ) -> Result<Self, TuneError> {
        let shape = base.path.kind();
        if !law.flies(shape) {
            return Err(TuneError::Law {
                law: law.name().to_owned(),
                shape: shape.name().to_owned(),
            });
        }
        for (i, p) in params.iter().enumerate() {
            if params[..i].iter().any(|q| q.param == p.param) {
                return Err(TuneError::Repeated(p.param.to_string()));
            }
            p.param.check(base).map_err(|message| TuneError::Param {
                spec: p.param.to_string(),
                message,
            })?;
        }
        for (what, value) in [("evaluations", evaluations), ("particles", particles)] {
            if value == 0 {
                return Err(TuneError::Budget { what, value });
            }
        }
        let mut base = base.clone();
        base.laws = vec![law];
        Ok(Self {
            base,
            law,
            params,
            goal,
            evaluations,
            particles: particles.min(evaluations),
            seed,
        })
    }

    /// The scenario at `values` (one per parameter, in order; whole numbers
    /// rounded), validated; `Err`: why it is refused.
    pub fn scenario(&self, values: &[f64]) -> Result<Scenario, String> {
        let mut s = self.base.clone();
        // Plain parameters first, derived ones (which read others) after.
        for derived in [false, true] {
            for (p, &v) in self.params.iter().zip(values) {
                if p.param.is_derived() == derived {
                    p.param.set(&mut s, v)?;
                }
            }
        }
        s.validate("tune").map_err(|e| e.to_string())?;
        Ok(s)
    }

    fn rounded(&self, x: &[f64]) -> Vec<f64> {
        self.params
            .iter()
            .zip(x)
            .map(|(p, &v)| if p.whole { v.round() } else { v })
            .collect()
    }

    /// Flies the scenario at `values` and scores it.
    fn evaluate(&self, index: usize, values: Vec<f64>) -> Evaluation {
        let report = self.scenario(&values).and_then(|s| {
            let mut w = World::new(&s);
            w.run_to_end();
            crate::report::law_reports(&w)
                .into_iter()
                .next()
                .ok_or_else(|| "no law flew".to_owned())
        });
        let (objective, pair) = match (&report, &self.goal) {
            (Ok(r), Goal::Minimize(o)) => (o.eval(r), None),
            (Ok(r), Goal::Pareto([a, b])) => (
                None,
                lower_is_better(r, a)
                    .zip(lower_is_better(r, b))
                    .map(|(a, b)| [a, b]),
            ),
            (Err(_), _) => (None, None),
        };
        Evaluation {
            index,
            round: index / self.particles,
            particle: index % self.particles,
            values,
            report,
            objective,
            pair,
        }
    }

    /// The number of rounds the budget buys (the last may fly only some
    /// particles).
    pub fn rounds(&self) -> usize {
        self.evaluations.div_ceil(self.particles)
    }

    /// Runs the tuning on rayon's pool; `interrupt` (when set) stops it
    /// between flights, `done` (when given) counts the flights finished.
    pub fn run(&self, interrupt: Option<&AtomicBool>, done: Option<&AtomicU64>) -> Outcome {
        let bounds: Vec<[f64; 2]> = self.params.iter().map(|p| p.range).collect();
        let mut swarm = swarm::Swarm::new(&bounds, self.particles, self.seed);
        // Not sized by the budget: an interrupted run of 10⁹ flights is fine.
        let mut evaluations: Vec<Evaluation> = Vec::new();
        let stopped = || interrupt.is_some_and(|f| f.load(Ordering::Relaxed));
        let mut interrupted = false;
        for round in 0..self.rounds() {
            let first = round * self.particles;
            let n = self.particles.min(self.evaluations - first);
            let batch: Vec<Option<Evaluation>> = swarm.positions()[..n]
                .par_iter()
                .enumerate()
                .map(|(k, x)| {
                    if stopped() {
                        return None;
                    }
                    let e = self.evaluate(first + k, self.rounded(x));
                    if let Some(d) = done {
                        d.fetch_add(1, Ordering::Relaxed);
                    }
                    Some(e)
                })
                .collect();
            let complete = batch.iter().all(Option::is_some);
            // Numbered in order: an interrupted round keeps its finished
            // flights, renumbered after the earlier rounds'.
            for e in batch.into_iter().flatten() {
                let mut e = e;
                e.index = evaluations.len();
                evaluations.push(e);
            }
            if !complete || stopped() {
                interrupted = true;
                break;
            }
            if round + 1 == self.rounds() {
                break;
            }
            let (own, guide) = self.guides(&evaluations, swarm.positions());
            let own: Vec<&[f64]> = own.iter().map(Vec::as_slice).collect();
            let guide: Vec<&[f64]> = guide.iter().map(Vec::as_slice).collect();
            swarm.step(&own, &guide);
        }
        Outcome {
            evaluations,
            interrupted,
        }
    }

    /// Each particle's own best point and its guide, from every flight so
    /// far. One objective: the lowest value (a particle with no scored
    /// flight yet keeps its place as its own best); a front: each particle
    /// weighs the two metrics by its own share (Chebyshev, on the ranges
    /// seen so far), so the swarm spreads along the front.
    fn guides(&self, evals: &[Evaluation], now: &[Vec<f64>]) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
        let p = self.particles;
        let cost: Cost<'_> = match self.goal {
            Goal::Minimize(_) => Box::new(|_, e| e.objective.unwrap_or(f64::INFINITY)),
            Goal::Pareto(_) => {
                let mut lo = [f64::INFINITY; 2];
                let mut hi = [f64::NEG_INFINITY; 2];
                for pair in evals.iter().filter_map(|e| e.pair) {
                    for j in 0..2 {
                        lo[j] = lo[j].min(pair[j]);
                        hi[j] = hi[j].max(pair[j]);
                    }
                }
                let span = [0, 1].map(|j| (hi[j] - lo[j]).max(1e-300));
                Box::new(move |k, e| match e.pair {
                    Some([a, b]) => {
                        let w = if p > 1 {
                            k as f64 / (p - 1) as f64
                        } else {
                            0.5
                        };
                        let (a, b) = ((a - lo[0]) / span[0], (b - lo[1]) / span[1]);
                        // Augmented: a small sum breaks ties towards the
                        // points no other dominates.
                        (w * a).max((1.0 - w) * b) + 1e-4 * (a + b)
                    }
                    None => f64::INFINITY,
                })
            }
        };
        let argmin = |k: usize, it: &mut dyn Iterator<Item = &Evaluation>| {
            let mut best: Option<(f64, &Evaluation)> = None;
            for e in it {
                let c = cost(k, e);
                if c.is_finite() && best.is_none_or(|(b, _)| c < b) {
                    best = Some((c, e));
                }
            }
            best.map(|(_, e)| e.values.clone())
        };
        let mut own = Vec::with_capacity(p);
        let mut guide = Vec::with_capacity(p);
        for (k, here) in now.iter().enumerate() {
            let mine = argmin(k, &mut evals.iter().filter(|e| e.particle == k));
            let all = argmin(k, &mut evals.iter());
            own.push(mine.clone().unwrap_or_else(|| here.clone()));
            guide.push(all.or(mine).unwrap_or_else(|| here.clone()));
        }
        (own, guide)
    }
}
