//! The paper's measurements (maths §7), accumulated online, one sample per
//! step, so a run of any length needs constant memory.
//!
//! Samples are `e_k = |p_k − c_k| − r` and `θ̇_k = Δθ_k/dt` for `k = 1..N`,
//! stamped `t_k = k·dt`; the initial state is not a sample.

use glam::DVec2;

/// One step's sample, as the world hands it over.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepSample {
    /// Signed radial error `e_k`.
    pub error: f64,
    /// Turn rate `θ̇_k = Δθ_k / dt`.
    pub turn_rate: f64,
    /// Whether the turn-rate limit was applied this step.
    pub saturated: bool,
    /// Vehicle position `p_k`.
    pub position: DVec2,
    /// Ground distance flown this step.
    pub step_length: f64,
    /// Lyapunov `exact` fell back to `add` this step.
    pub exact_fallback: bool,
    /// Where the sample projects on the path (closed paths; `None`
    /// elsewhere), for the coverage metric.
    pub on_path: Option<OnPath>,
}

/// A sample's place on a closed path, for the coverage metric.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OnPath {
    /// Arclength of the sample's projection on the path.
    pub arclength: f64,
    /// The vehicle's position relative to the target (the path's frame
    /// origin), `p_k − c_k`.
    pub relative: DVec2,
}

/// What the accumulator needs to know about the run.
#[derive(Clone, Debug, PartialEq)]
pub struct MetricsSetup {
    /// Time step.
    pub dt_s: f64,
    /// Tracking band `ε`.
    pub epsilon: f64,
    /// `m = ceil(2π r / (v dt))`, one orbit period in steps.
    pub orbit_steps: u64,
    /// First sample index of the steady window.
    pub steady_start_k: u64,
    /// `peak_abs_error` counts samples with `t_k ≥` this.
    pub peak_after_s: f64,
    /// `(centre, radius)` of each obstacle.
    pub obstacles: Vec<(DVec2, f64)>,
    /// Whether `exact_fallback_fraction` is reported (Lyapunov `exact`).
    pub reports_fallback: bool,
    /// The path's length (closed paths; `None`: no coverage, a line).
    pub path_length: Option<f64>,
}

impl MetricsSetup {
    /// The steady window's first index for `n` steps (maths §7.3): from the
    /// first `t_k` at or after the target stopped, else the last quarter of the run.
    pub fn steady_start(n: u64, dt_s: f64, stop_time: Option<f64>) -> u64 {
        let last_quarter = n - n / 4 + 1;
        let Some(ts) = stop_time else {
            return last_quarter;
        };
        // A stop after the run (or one too far for the step count to reach)
        // has no k ≤ n; answering now also keeps the search below from
        // counting towards a k that overflows.
        if ts.is_nan() || ts > n as f64 * dt_s {
            return last_quarter;
        }
        let mut k = (ts / dt_s).ceil().max(1.0) as u64;
        while k > 1 && (k - 1) as f64 * dt_s >= ts {
            k -= 1;
        }
        while (k as f64) * dt_s < ts {
            k += 1;
        }
        if k <= n { k } else { last_quarter }
    }
}

#[derive(Clone, Copy, Debug, Default)]
struct ErrorStats {
    count: u64,
    sum_sq: f64,
    max_abs: f64,
}

impl ErrorStats {
    fn push(&mut self, e: f64) {
        self.count += 1;
        self.sum_sq += e * e;
        self.max_abs = self.max_abs.max(e.abs());
    }

    fn rms(&self) -> Option<f64> {
        (self.count > 0).then(|| (self.sum_sq / self.count as f64).sqrt())
    }

    fn max(&self) -> Option<f64> {
        (self.count > 0).then_some(self.max_abs)
    }
}

#[derive(Clone, Copy, Debug, Default)]
struct Chatter {
    prev_rate: Option<f64>,
    total_variation: f64,
    sign_flips: u64,
    saturated: u64,
    count: u64,
}

impl Chatter {
    fn push(&mut self, rate: f64, saturated: bool) {
        if let Some(prev) = self.prev_rate {
            self.total_variation += (rate - prev).abs();
            if rate * prev < 0.0 {
                self.sign_flips += 1;
            }
        }
        self.prev_rate = Some(rate);
        self.saturated += u64::from(saturated);
        self.count += 1;
    }

    fn per_s(&self, x: f64, dt: f64) -> f64 {
        if self.count == 0 {
            0.0
        } else {
            x / (self.count as f64 * dt)
        }
    }
}

/// Closest approach to one obstacle (maths §7.6).
#[derive(Clone, Debug, PartialEq, serde::Serialize, crate::decl::Metrics)]
pub struct ObstacleClearance {
    /// The obstacle's index in the scenario.
    pub index: usize,
    /// The least distance ρ_o from a sample to the obstacle's centre.
    #[metric(label("min distance"), unit("length"), precision(3), sweeps)]
    pub min_distance: Option<f64>,
    /// The least distance as a fraction of the keep-out radius R.
    #[metric(label("min distance / R"), unit("1"), precision(3), sweeps)]
    pub min_distance_over_radius: Option<f64>,
    /// The time spent with ρ_o < R.
    #[metric(label("time inside (s)"), unit("s"), precision(1), sweeps)]
    pub time_inside_s: Option<f64>,
}

/// The metrics of maths §7 for one flight (the JSON shape of `circumnav run`).
#[derive(Clone, Debug, PartialEq, serde::Serialize, crate::decl::Metrics)]
pub struct LawMetrics {
    /// The law's name.
    pub law: String,
    /// Number of samples N.
    pub samples: u64,
    /// The least t_k with |e_k| ≤ ε.
    #[metric(
        label("first entry (s)"),
        unit("s"),
        precision(1),
        null_when("the vehicle never entered the band"),
        sweeps
    )]
    pub first_entry_time_s: Option<f64>,
    /// Settled convergence: t_j for the least j with |e_i| ≤ ε for one orbit from j.
    #[metric(
        label("convergence (s)"),
        unit("s"),
        precision(1),
        null_when("it never stayed in the band for one orbit"),
        sweeps
    )]
    pub convergence_time_s: Option<f64>,
    /// RMS of e_k from the convergence on.
    #[metric(
        label("rms error after conv."),
        unit("length"),
        precision(4),
        null_when("it never converged"),
        sweeps
    )]
    pub rms_error_after_convergence: Option<f64>,
    /// The largest |e_k| from the convergence on.
    #[metric(
        label("max error after conv."),
        unit("length"),
        precision(4),
        null_when("it never converged"),
        sweeps
    )]
    pub max_error_after_convergence: Option<f64>,
    /// The first time of the steady window (the target's stop, else the last quarter).
    #[metric(label("steady window from (s)"), unit("s"), precision(1))]
    pub steady_window_start_s: Option<f64>,
    /// RMS of e_k over the steady window.
    #[metric(
        label("steady rms error"),
        unit("length"),
        precision(4),
        null_when("the steady window has not started"),
        sweeps
    )]
    pub steady_rms_error: Option<f64>,
    /// The largest |e_k| over the steady window.
    #[metric(
        label("steady max error"),
        unit("length"),
        precision(4),
        null_when("the steady window has not started"),
        sweeps
    )]
    pub steady_max_error: Option<f64>,
    /// Total variation of the turn rate per second: Σ|θ̇_k − θ̇_{k−1}| / T.
    #[metric(label("turn-rate TV (rad/s²)"), unit("rad/s²"), precision(4), sweeps)]
    pub turn_rate_total_variation_per_s: Option<f64>,
    /// Sign changes of the turn rate per second.
    #[metric(label("sign flips (1/s)"), unit("1/s"), precision(3), sweeps)]
    pub turn_rate_sign_flips_per_s: Option<f64>,
    /// The share of steps at the turn-rate limit.
    #[metric(label("saturated fraction"), unit("1"), precision(3), sweeps)]
    pub saturated_fraction: Option<f64>,
    /// Sign flips per second over the steady window.
    #[metric(
        label("steady sign flips (1/s)"),
        unit("1/s"),
        precision(3),
        null_when("the steady window has not started"),
        sweeps
    )]
    pub steady_turn_rate_sign_flips_per_s: Option<f64>,
    /// Total variation per second over the steady window.
    #[metric(
        label("steady TV (rad/s²)"),
        unit("rad/s²"),
        precision(4),
        null_when("the steady window has not started"),
        sweeps
    )]
    pub steady_turn_rate_total_variation_per_s: Option<f64>,
    /// The saturated share over the steady window.
    #[metric(
        label("steady saturated frac."),
        unit("1"),
        precision(3),
        null_when("the steady window has not started"),
        sweeps
    )]
    pub steady_saturated_fraction: Option<f64>,
    /// The largest |e_k| over t_k ≥ `peak_after_s`.
    #[metric(label("peak |error|"), unit("length"), precision(4), sweeps)]
    pub peak_abs_error: Option<f64>,
    /// Ground distance flown (not the path's length).
    #[metric(label("distance flown"), unit("length"), precision(2), sweeps)]
    pub distance_flown: Option<f64>,
    /// Lyapunov `exact` mode: the share of steps that fell back to `add`.
    #[metric(
        label("exact fallback frac."),
        unit("1"),
        precision(3),
        null_when("the law is not Lyapunov in `exact` mode"),
        sweeps
    )]
    pub exact_fallback_fraction: Option<f64>,
    /// The share of the path (360 bins of equal arclength) passed within ε during the steady window (maths §10.8).
    #[metric(
        label("coverage"),
        unit("1"),
        precision(3),
        null_when("the path is a line, or the steady window has not started"),
        sweeps,
        higher_is_better
    )]
    pub coverage: Option<f64>,
    /// Clearance of each obstacle.
    pub obstacles: Vec<ObstacleClearance>,
}

/// The online accumulator for one vehicle.
#[derive(Clone, Debug)]
pub struct MetricsAccumulator {
    setup: MetricsSetup,
    k: u64,
    first_entry_k: Option<u64>,
    /// The current run of in-band samples, not yet one orbit long.
    candidate: Option<(u64, ErrorStats)>,
    /// From the settled index on.
    converged: Option<(u64, ErrorStats)>,
    steady_errors: ErrorStats,
    all: Chatter,
    steady: Chatter,
    peak_abs_error: f64,
    min_distance: Vec<f64>,
    inside_steps: Vec<u64>,
    distance_flown: f64,
    fallbacks: u64,
    coverage: Coverage,
}

/// The path cut into [`COVERAGE_BINS`] bins of equal arclength, and which
/// of them the vehicle passed within ε in the steady window (maths §10.8).
#[derive(Clone, Debug)]
struct Coverage {
    covered: Vec<bool>,
    /// The previous sample, if it was in the steady window and within ε.
    last: Option<OnPath>,
}

/// How many bins the coverage metric cuts a path into.
pub const COVERAGE_BINS: usize = 360;

impl Coverage {
    fn new() -> Self {
        Self {
            covered: vec![false; COVERAGE_BINS],
            last: None,
        }
    }

    /// A sample (`None`: not within ε, or outside the window) on a path of
    /// length `length` with band `epsilon`. Two consecutive samples cover
    /// the shorter arc between their projections, unless that arc is longer
    /// than the vehicle could have moved along the path (its motion relative
    /// to the path plus 2ε): then the projection jumped from one branch to
    /// another (at a figure-8's crossing), and the pair covers nothing.
    fn push(&mut self, s: Option<OnPath>, length: f64, epsilon: f64) {
        if let (Some(a), Some(b)) = (self.last, s) {
            let mut delta = (b.arclength - a.arclength).rem_euclid(length);
            if delta > 0.5 * length {
                delta -= length;
            }
            let reach = (b.relative - a.relative).length() + 2.0 * epsilon;
            if delta.abs() <= reach {
                let (lo, hi) = if delta >= 0.0 {
                    (a.arclength, a.arclength + delta)
                } else {
                    (a.arclength + delta, a.arclength)
                };
                let bin = |x: f64| (x / length * COVERAGE_BINS as f64).floor() as i64;
                for i in bin(lo)..=bin(hi) {
                    self.covered[i.rem_euclid(COVERAGE_BINS as i64) as usize] = true;
                }
            }
        }
        self.last = s.filter(|x| x.arclength.is_finite());
    }

    fn share(&self) -> f64 {
        self.covered.iter().filter(|&&c| c).count() as f64 / COVERAGE_BINS as f64
    }
}

impl MetricsAccumulator {
    /// An empty accumulator.
    pub fn new(setup: MetricsSetup) -> Self {
        let n = setup.obstacles.len();
        Self {
            setup,
            k: 0,
            first_entry_k: None,
            candidate: None,
            converged: None,
            steady_errors: ErrorStats::default(),
            all: Chatter::default(),
            steady: Chatter::default(),
            peak_abs_error: 0.0,
            min_distance: vec![f64::INFINITY; n],
            inside_steps: vec![0; n],
            distance_flown: 0.0,
            fallbacks: 0,
            coverage: Coverage::new(),
        }
    }

    /// The setup it was made with.
    pub fn setup(&self) -> &MetricsSetup {
        &self.setup
    }

    /// Adds sample `k` (the next one).
    pub fn push(&mut self, s: &StepSample) {
        self.k += 1;
        let k = self.k;
        let dt = self.setup.dt_s;
        let t = k as f64 * dt;
        let in_band = s.error.abs() <= self.setup.epsilon;
        if in_band && self.first_entry_k.is_none() {
            self.first_entry_k = Some(k);
        }
        if let Some((_, stats)) = &mut self.converged {
            stats.push(s.error);
        } else if in_band {
            let (start, stats) = self.candidate.get_or_insert((k, ErrorStats::default()));
            stats.push(s.error);
            if stats.count > self.setup.orbit_steps {
                self.converged = Some((*start, *stats));
                self.candidate = None;
            }
        } else {
            self.candidate = None;
        }

        self.all.push(s.turn_rate, s.saturated);
        if k >= self.setup.steady_start_k {
            self.steady.push(s.turn_rate, s.saturated);
            self.steady_errors.push(s.error);
            if let Some(length) = self.setup.path_length {
                self.coverage
                    .push(s.on_path.filter(|_| in_band), length, self.setup.epsilon);
            }
        }
        if t >= self.setup.peak_after_s {
            self.peak_abs_error = self.peak_abs_error.max(s.error.abs());
        }
        for (i, &(c, r)) in self.setup.obstacles.iter().enumerate() {
            let d = (s.position - c).length();
            self.min_distance[i] = self.min_distance[i].min(d);
            if d < r {
                self.inside_steps[i] += 1;
            }
        }
        self.distance_flown += s.step_length;
        self.fallbacks += u64::from(s.exact_fallback);
    }

    /// Whether the next sample's [`StepSample::on_path`] can count (the
    /// coverage metric, in the steady window on a closed path); where it
    /// cannot, a caller may leave it `None` and save a projection.
    pub fn next_uses_on_path(&self) -> bool {
        self.setup.path_length.is_some() && self.k + 1 >= self.setup.steady_start_k
    }

    /// Whether an error of `error` is within the tracking band (a sample
    /// outside it does not count its [`StepSample::on_path`] either).
    pub fn in_band(&self, error: f64) -> bool {
        error.abs() <= self.setup.epsilon
    }

    /// Number of samples so far.
    pub fn samples(&self) -> u64 {
        self.k
    }

    /// The metrics over the samples so far.
    pub fn report(&self, law: &str) -> LawMetrics {
        let dt = self.setup.dt_s;
        let t_of = |k: u64| k as f64 * dt;
        let conv = self.converged.as_ref();
        let n = self.k.max(1) as f64;
        let steady = self.steady.count > 0;
        let per_s = |c: &Chatter, x: f64| Some(c.per_s(x, dt));
        LawMetrics {
            law: law.to_owned(),
            samples: self.k,
            first_entry_time_s: self.first_entry_k.map(t_of),
            convergence_time_s: conv.map(|&(j, _)| t_of(j)),
            rms_error_after_convergence: conv.and_then(|(_, s)| s.rms()),
            max_error_after_convergence: conv.and_then(|(_, s)| s.max()),
            steady_window_start_s: Some(t_of(self.setup.steady_start_k)),
            steady_rms_error: self.steady_errors.rms(),
            steady_max_error: self.steady_errors.max(),
            turn_rate_total_variation_per_s: per_s(&self.all, self.all.total_variation),
            turn_rate_sign_flips_per_s: per_s(&self.all, self.all.sign_flips as f64),
            saturated_fraction: Some(self.all.saturated as f64 / n),
            steady_turn_rate_sign_flips_per_s: steady
                .then(|| self.steady.per_s(self.steady.sign_flips as f64, dt)),
            steady_turn_rate_total_variation_per_s: steady
                .then(|| self.steady.per_s(self.steady.total_variation, dt)),
            steady_saturated_fraction: steady
                .then(|| self.steady.saturated as f64 / self.steady.count as f64),
            peak_abs_error: Some(self.peak_abs_error),
            distance_flown: Some(self.distance_flown),
            exact_fallback_fraction: self
                .setup
                .reports_fallback
                .then(|| self.fallbacks as f64 / n),
            coverage: self
                .setup
                .path_length
                .filter(|_| steady)
                .map(|_| self.coverage.share()),
            obstacles: self
                .setup
                .obstacles
                .iter()
                .enumerate()
                .map(|(i, &(_, r))| ObstacleClearance {
                    index: i,
                    min_distance: Some(self.min_distance[i]),
                    min_distance_over_radius: Some(self.min_distance[i] / r),
                    time_inside_s: Some(self.inside_steps[i] as f64 * dt),
                })
                .collect(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn setup(m: u64) -> MetricsSetup {
        MetricsSetup {
            dt_s: 0.5,
            epsilon: 0.1,
            orbit_steps: m,
            steady_start_k: 5,
            peak_after_s: 1.0,
            obstacles: vec![],
            reports_fallback: false,
            path_length: None,
        }
    }

    fn feed(acc: &mut MetricsAccumulator, errors: &[f64], rates: &[f64]) {
        for (&e, &r) in errors.iter().zip(rates) {
            acc.push(&StepSample {
                error: e,
                turn_rate: r,
                saturated: r.abs() >= 1.0,
                position: DVec2::ZERO,
                step_length: 1.0,
                exact_fallback: false,
                on_path: None,
            });
        }
    }

    #[test]
    fn convergence_needs_one_orbit_in_band() {
        // m = 2: three consecutive in-band samples settle.
        let mut acc = MetricsAccumulator::new(setup(2));
        let e = [1.0, 0.05, 0.05, 0.5, 0.05, 0.0, -0.1, 0.2, 0.0];
        let r = [1.0, -1.0, 1.0, 1.0, 0.5, 0.5, -0.5, 0.0, 0.0];
        feed(&mut acc, &e, &r);
        let m = acc.report("x");
        assert_eq!(m.first_entry_time_s, Some(1.0)); // k = 2
        assert_eq!(m.convergence_time_s, Some(2.5)); // j = 5
        assert_eq!(m.max_error_after_convergence, Some(0.2));
        let rms = ((0.05f64 * 0.05 + 0.01 + 0.04) / 5.0).sqrt();
        assert!((m.rms_error_after_convergence.unwrap_or(0.0) - rms).abs() < 1e-15);
        // Sign flips: (1,-1), (-1,1), (0.5,-0.5): 3 over T = 4.5 s.
        let close = |v: Option<f64>, want: f64| v.is_some_and(|v| (v - want).abs() < 1e-15);
        assert!(close(m.turn_rate_sign_flips_per_s, 3.0 / 4.5));
        // Total variation: 2 + 2 + 0 + 0.5 + 0 + 1 + 0.5 + 0 = 6.
        assert!(close(m.turn_rate_total_variation_per_s, 6.0 / 4.5));
        assert!(close(m.saturated_fraction, 4.0 / 9.0));
        // Steady window k ≥ 5: rates 0.5, 0.5, -0.5, 0, 0 → one flip in 2.5 s.
        assert!(close(m.steady_turn_rate_sign_flips_per_s, 1.0 / 2.5));
        assert_eq!(m.steady_max_error, Some(0.2));
        // Peak counts t_k ≥ 1.0, i.e. k ≥ 2.
        assert_eq!(m.peak_abs_error, Some(0.5));
        assert_eq!(m.distance_flown, Some(9.0));
    }

    #[test]
    fn steady_figures_are_null_before_the_window_starts() {
        let mut acc = MetricsAccumulator::new(setup(2));
        feed(&mut acc, &[0.0; 4], &[0.0; 4]);
        let m = acc.report("x");
        assert_eq!(m.steady_rms_error, None);
        assert_eq!(m.steady_turn_rate_sign_flips_per_s, None);
        feed(&mut acc, &[0.3], &[0.0]);
        assert_eq!(acc.report("x").steady_max_error, Some(0.3));
    }

    #[test]
    fn no_convergence_without_a_full_orbit() {
        let mut acc = MetricsAccumulator::new(setup(3));
        feed(&mut acc, &[0.0, 0.0, 0.0, 1.0, 0.0, 0.0], &[0.0; 6]);
        let m = acc.report("x");
        assert_eq!(m.first_entry_time_s, Some(0.5));
        assert_eq!(m.convergence_time_s, None);
        assert_eq!(m.rms_error_after_convergence, None);
    }

    #[test]
    fn steady_start_follows_the_stop_time() {
        assert_eq!(MetricsSetup::steady_start(3000, 0.1, Some(200.0)), 2000);
        assert_eq!(MetricsSetup::steady_start(3000, 0.1, None), 2251);
        assert_eq!(MetricsSetup::steady_start(3000, 0.1, Some(400.0)), 2251);
        assert_eq!(MetricsSetup::steady_start(8, 1.0, None), 7);
    }

    /// Coverage by hand: a path of length 36 (bins of 0.1), samples 0.1
    /// apart along it from arclength 1.05 to 2.05 cover bins 10..=20 (11);
    /// a jump from 2.05 to 20.05 between samples 0.1 apart in space (a
    /// figure-8's crossing, where the projection changes branch) covers
    /// nothing more; the step after it (to 20.15) covers bins 200 and 201.
    #[test]
    fn coverage_follows_the_vehicle_not_a_jumping_projection() {
        let mut c = Coverage::new();
        let at = |s: f64, x: f64| {
            Some(OnPath {
                arclength: s,
                relative: DVec2::new(x, 0.0),
            })
        };
        for i in 0..=10 {
            let s = 1.05 + 0.1 * i as f64;
            c.push(at(s, s), 36.0, 0.01);
        }
        let covered = |c: &Coverage| c.covered.iter().filter(|&&b| b).count();
        assert_eq!(covered(&c), 11);
        c.push(at(20.05, 2.15), 36.0, 0.01);
        assert_eq!(covered(&c), 11, "a jump across branches covers nothing");
        c.push(at(20.15, 2.25), 36.0, 0.01);
        assert_eq!(covered(&c), 13);
    }

    /// Across the path's origin, both ways, by hand: length 36, bins of
    /// 0.1. Forwards from 35.75 in steps of 0.1 (35.75, 35.85, 35.95,
    /// 0.05, 0.15): the arcs are [35.75, 35.85], …, [35.95, 36.05] (bins
    /// 357, 358, 359 and 360 ≡ 0), [0.05, 0.15] (0, 1): bins 357..=359 and
    /// 0..=1, five, not the 355 between 0.15 and 35.75 the long way round.
    /// Clockwise (the arclength falling) from 0.25 to 35.95: bins 2, 1, 0,
    /// 359 — four.
    #[test]
    fn coverage_wraps_across_the_origin_both_ways() {
        let at = |s: f64, x: f64| {
            Some(OnPath {
                arclength: s,
                relative: DVec2::new(x, 0.0),
            })
        };
        let covered =
            |c: &Coverage| -> Vec<usize> { (0..COVERAGE_BINS).filter(|&i| c.covered[i]).collect() };
        let mut c = Coverage::new();
        for (i, s) in [35.75, 35.85, 35.95, 0.05, 0.15].into_iter().enumerate() {
            c.push(at(s, 0.1 * i as f64), 36.0, 0.01);
        }
        assert_eq!(covered(&c), [0, 1, 357, 358, 359]);
        let mut c = Coverage::new();
        for (i, s) in [0.25, 0.15, 0.05, 35.95].into_iter().enumerate() {
            c.push(at(s, -0.1 * i as f64), 36.0, 0.01);
        }
        assert_eq!(covered(&c), [0, 1, 2, 359]);
        assert!((c.share() - 4.0 / 360.0).abs() < 1e-15);
    }
}
