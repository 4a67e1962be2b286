//! Batch flights (maths §11.1): many independent vehicles of one law in one
//! scenario, stepped together by §5's rules with the same field code.
//!
//! Vehicles are held as a structure of arrays, a chunk of
//! [`CHUNK_LANES`] of them at a time; chunks fly in parallel (rayon) and
//! each vehicle's numbers depend on nothing but its own start, so a batch
//! gives the same numbers to the bit whatever the thread count.
//!
//! Two precisions:
//! - [`Precision::F64`] performs, for each vehicle, the very operations
//!   [`crate::sim::World`] performs for its one vehicle of the law (the law's
//!   vector through [`GuidanceLaw`], Eq. 22 through
//!   [`FieldConfig::total_of`], the turn and the move through
//!   [`Vehicle::step`], the error through [`PathGeometry::distance`]), so its
//!   flights equal the world's bit for bit.
//! - [`Precision::F32`] is the fast path: the law through the same generic
//!   field code, the heading held as a unit vector and turned by a fixed
//!   rotation of `±ω_max dt` (no trigonometry), branch-free so that the
//!   compiler vectorizes it. On the circle it runs in `f32`; on other
//!   implicit paths the same kernel runs in `f64` (in `f32`, the figure-8's
//!   crossing amplified rounding into 3.5 % of the verdicts). Laws that
//!   carry a virtual coordinate (gvf-parametric) have a fast path of their
//!   own in `f64`, vehicle by vehicle (`χ` once a step, the same heading
//!   rotation). It reorders the arithmetic and is judged by the verdicts it
//!   reaches (maths §11.2). Off the circle the verdicts need the distance
//!   to the path, an exact projection; the fast path takes it only where
//!   bounds from the last one cannot tell the band's side
//!   ([`DistanceBounds`]), which gives the same verdicts.

use crate::choice::Choice as _;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

use glam::DVec2;
use rayon::prelude::*;

use crate::field::law::Prepared;
use crate::field::path::{GvfMode, ImplicitField, PathGeometry};
use crate::field::{FieldConfig, GuidanceLaw, LawKind, Obstacle, Real, TargetState, V2};

use super::estimate::Estimator;
use super::scenario::{Scenario, VehicleConfig};
use super::target::TargetTrack;
use super::vehicle::{HeadingMode, Vehicle};

/// Vehicles in one chunk: the unit of parallel work and of the structure of
/// arrays (small enough to stay in the L1 cache in `f32`).
pub const CHUNK_LANES: usize = 256;

/// The most steps a batch flies (its target schedule is precomputed, 64
/// bytes a step): longer scenarios are refused with [`BatchError::TooLong`].
pub const MAX_BATCH_STEPS: u64 = 1 << 22;

/// The arithmetic a batch flies in.
#[derive(
    Default,
    Clone,
    Copy,
    Debug,
    PartialEq,
    Eq,
    Hash,
    serde::Serialize,
    serde::Deserialize,
    strum::VariantArray,
    strum::IntoStaticStr,
    strum::EnumString,
    strum::Display,
)]
#[serde(rename_all = "kebab-case")]
#[strum(serialize_all = "kebab-case")]
pub enum Precision {
    /// The fast path: `f32`, rotation of the heading vector, vectorized.
    #[default]
    F32,
    /// The world's own arithmetic, bit for bit.
    F64,
}

impl crate::choice::Choice for Precision {}

/// What became of one start (maths §11.2).
#[derive(
    Clone,
    Copy,
    Debug,
    PartialEq,
    Eq,
    Hash,
    serde::Serialize,
    serde::Deserialize,
    strum::VariantArray,
    strum::IntoStaticStr,
    strum::EnumString,
    strum::Display,
)]
#[serde(rename_all = "kebab-case")]
#[strum(serialize_all = "kebab-case")]
pub enum Verdict {
    /// Settled on the path (§7's convergence time exists) and never
    /// entered an obstacle.
    Converged,
    /// Entered an obstacle's keep-out radius `R` at some step.
    Collided,
    /// Neither.
    NotConverged,
}

impl crate::choice::Choice for Verdict {}

/// One vehicle's start.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Start {
    /// Start position.
    pub position: DVec2,
    /// Start heading (radians, counter-clockwise from +x).
    pub heading_rad: f64,
}

/// What one flight of a batch came to.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlightOutcome {
    /// The verdict.
    pub verdict: Verdict,
    /// §7's settled convergence time `t_j` of a converged flight (`None`
    /// for the other verdicts: a collided flight may have settled first).
    pub convergence_time_s: Option<f64>,
    /// The closest approach to any obstacle's keep-out circle, `ρ_o − R`
    /// (negative inside), over the samples flown; `None` without obstacles.
    pub min_obstacle_distance: Option<f64>,
    /// The vehicle where it stopped.
    pub position: DVec2,
    /// Its heading there (radians, wrapped to [−π, π)).
    pub heading: f64,
    /// Steps flown (fewer than asked when the flight stopped at a final
    /// verdict).
    pub steps: u64,
}

/// Why a batch did not fly.
#[derive(Debug, thiserror::Error)]
pub enum BatchError {
    /// The law does not fly the scenario's path.
    #[error("law `{law}` does not fly the scenario's path (a {shape})")]
    LawDoesNotFly {
        /// The law.
        law: LawKind,
        /// The path's shape name.
        shape: &'static str,
    },
    /// More steps than [`MAX_BATCH_STEPS`].
    #[error("the scenario has {steps} steps; a batch flies at most {max}", max = MAX_BATCH_STEPS)]
    TooLong {
        /// The scenario's steps.
        steps: u64,
    },
    /// The interrupt flag was set; nothing is returned.
    #[error("interrupted")]
    Interrupted,
}

/// How a batch flies.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlyOptions {
    /// Steps to fly (`None`: the scenario's `N`; at most `N`).
    pub steps: Option<u64>,
    /// Whether a flight may stop once its verdict is final (collided; or
    /// converged in a scenario without obstacles; or too late to converge
    /// in one without obstacles).
    pub stop_when_final: bool,
    /// The arithmetic.
    pub precision: Precision,
}

impl Default for FlyOptions {
    fn default() -> Self {
        Self {
            steps: None,
            stop_when_final: true,
            precision: Precision::F32,
        }
    }
}

/// One law in one scenario, ready to fly any number of starts: the field's
/// constants, the path's geometry and the target as the guidance sees it
/// and as it is, at every step.
pub struct BatchSetup {
    law: LawKind,
    /// A researcher's own law (no built-in): flown point by point through
    /// [`GuidanceLaw`] in f64 whatever the precision asked; `law` is then
    /// only a placeholder.
    custom: Option<Arc<dyn GuidanceLaw>>,
    config: FieldConfig,
    geometry: Arc<PathGeometry>,
    vehicle: VehicleConfig,
    wind: DVec2,
    dt_s: f64,
    steps: u64,
    epsilon: f64,
    orbit_steps: u64,
    obstacles: Vec<(DVec2, f64)>,
    /// What step `k + 1` commands from: the target (or its estimate) at
    /// `t_k`.
    before: Vec<TargetState>,
    /// The true target at `t_{k+1}`, where step `k + 1` is sampled.
    now: Vec<TargetState>,
    /// How far the true target has moved from `now[0]` to `now[k]`, summed
    /// step by step (a bound on how far the path moved).
    travel: Vec<f64>,
    target0: TargetState,
    eta0: Option<f64>,
    /// Whether the fast path projects at every sample (no bounds).
    exact_every_sample: bool,
    /// Fly the fast path's plain loop even where the CPU has AVX2 (see
    /// [`Self::force_plain_loop`]).
    plain_loop: bool,
}

impl BatchSetup {
    /// The setup of `law` in `scenario` (a validated one).
    pub fn new(scenario: &Scenario, law: LawKind) -> Result<Self, BatchError> {
        let shape = scenario.path.kind();
        if !law.flies(shape) {
            return Err(BatchError::LawDoesNotFly {
                law,
                shape: shape.name(),
            });
        }
        Self::build(scenario, law, None)
    }

    /// The setup of any law: a built-in one as [`Self::new`]; a
    /// researcher's own (no [`GuidanceLaw::builtin`]) flown through its
    /// [`GuidanceLaw::law_vector`], vehicle by vehicle in f64 (the world's
    /// arithmetic) whatever [`FlyOptions::precision`] asks.
    pub fn for_law(scenario: &Scenario, law: Arc<dyn GuidanceLaw>) -> Result<Self, BatchError> {
        match law.builtin() {
            Some(kind) => Self::new(scenario, kind),
            None => Self::build(scenario, LawKind::GvfNormalized, Some(law)),
        }
    }

    fn build(
        scenario: &Scenario,
        law: LawKind,
        custom: Option<Arc<dyn GuidanceLaw>>,
    ) -> Result<Self, BatchError> {
        let steps = scenario.steps();
        if steps > MAX_BATCH_STEPS {
            return Err(BatchError::TooLong { steps });
        }
        let config = scenario.field_config();
        let geometry = config
            .geometry
            .clone()
            .unwrap_or_else(|| scenario.geometry());
        let v = scenario.vehicle;
        // One traversal, as the world's metrics count it (maths §7.2, §10.8).
        let traversal = match (geometry.path().circle_radius(), geometry.length()) {
            (Some(r), _) => 2.0 * std::f64::consts::PI * r,
            (None, Some(length)) => length,
            (None, None) => 2.0 * std::f64::consts::PI * v.min_turn_radius(),
        };
        let dt = scenario.dt_s;
        let track = TargetTrack::new(&scenario.target);
        let mut estimator = scenario.estimate.map(Estimator::new);
        let mut before = Vec::with_capacity(steps as usize);
        let mut now = Vec::with_capacity(steps as usize);
        let mut truth = track.state_at(0.0);
        for k in 0..steps {
            before.push(match &mut estimator {
                Some(e) => e.estimate(&track, k as f64 * dt),
                None => truth,
            });
            truth = track.state_at((k + 1) as f64 * dt);
            now.push(truth);
        }
        Ok(Self {
            law,
            custom,
            epsilon: scenario.epsilon_on(&geometry),
            orbit_steps: (traversal / (v.speed * dt)).ceil() as u64,
            obstacles: scenario
                .obstacles
                .iter()
                .map(|o| (o.center, o.radius))
                .collect(),
            target0: track.state_at(0.0),
            eta0: scenario.path.eta0,
            exact_every_sample: false,
            plain_loop: false,
            config,
            geometry,
            vehicle: v,
            wind: scenario.wind.vector(),
            dt_s: dt,
            steps,
            before,
            travel: now
                .iter()
                .scan((0.0, None), |(sum, last): &mut (f64, Option<DVec2>), t| {
                    *sum += last.map_or(0.0, |l| t.position.distance(l));
                    *last = Some(t.position);
                    Some(*sum)
                })
                .collect(),
            now,
        })
    }

    /// The law flown (a placeholder where [`Self::custom_law`] is set).
    pub fn law(&self) -> LawKind {
        self.law
    }

    /// The researcher's own law flown, if it is one.
    pub fn custom_law(&self) -> Option<&dyn GuidanceLaw> {
        self.custom.as_deref()
    }

    /// Steps in the scenario, `N`.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// The tracking band `ε`.
    pub fn epsilon(&self) -> f64 {
        self.epsilon
    }

    /// One traversal of the path in steps, `m` (maths §7.2).
    pub fn orbit_steps(&self) -> u64 {
        self.orbit_steps
    }

    /// The time step.
    pub fn dt_s(&self) -> f64 {
        self.dt_s
    }

    /// The field's constants.
    pub fn field_config(&self) -> &FieldConfig {
        &self.config
    }

    /// The path's geometry.
    pub fn geometry(&self) -> &PathGeometry {
        &self.geometry
    }

    /// The target's true state at `t_0`.
    pub fn target0(&self) -> TargetState {
        self.target0
    }

    /// Makes the fast path fly its plain loop even where the CPU has AVX2,
    /// so that a test can compare the two loops on any machine (the AVX2
    /// loop is the same IEEE operations in the same order: the same bits).
    pub fn force_plain_loop(&mut self, plain: bool) {
        self.plain_loop = plain;
    }

    /// Whether the fast path flies its AVX2 loop here: the CPU has AVX2 and
    /// [`Self::force_plain_loop`] was not asked for.
    pub fn uses_avx2_loop(&self) -> bool {
        #[cfg(target_arch = "x86_64")]
        let avx2 = std::arch::is_x86_feature_detected!("avx2");
        #[cfg(not(target_arch = "x86_64"))]
        let avx2 = false;
        avx2 && !self.plain_loop
    }

    /// Makes the fast path take the exact projection at every sample, as it
    /// did before [`DistanceBounds`] (for comparing the two: their verdicts
    /// and times are the same).
    pub fn set_exact_every_sample(&mut self, on: bool) {
        self.exact_every_sample = on;
    }

    /// Whether the fast path has code for this law and heading mode (every
    /// built-in law has: gvf-parametric's is in f64); where it has not,
    /// [`Precision::F32`] flies the f64 path. The deadband's hold is a
    /// comparison of angles that the rotation of the heading vector does
    /// not make.
    pub fn has_f32_path(&self) -> bool {
        self.custom.is_none()
            && self.vehicle.heading_mode != HeadingMode::BangBangDeadband
            && self.law != LawKind::GvfBlend
            && !(self.law.is_gvf() && self.config.guidance.is_scheduled())
    }

    /// Flies every start (in parallel chunks) and returns one outcome per
    /// start, in order. `progress`, when given, is raised by the number of
    /// starts of each chunk as it ends; `interrupt` is looked at between
    /// chunks and ends the batch with [`BatchError::Interrupted`].
    pub fn fly(
        &self,
        starts: &[Start],
        options: &FlyOptions,
        progress: Option<&AtomicU64>,
        interrupt: Option<&AtomicBool>,
    ) -> Result<Vec<FlightOutcome>, BatchError> {
        let steps = options.steps.unwrap_or(self.steps).min(self.steps);
        let f32_path = options.precision == Precision::F32 && self.has_f32_path();
        let chunks: Vec<Option<Vec<FlightOutcome>>> = starts
            .par_chunks(CHUNK_LANES)
            .map(|chunk| {
                if interrupt.is_some_and(|i| i.load(Ordering::Relaxed)) {
                    return None;
                }
                let out = if f32_path {
                    self.fly_chunk_f32(chunk, steps, options.stop_when_final)
                } else {
                    self.fly_chunk_f64(chunk, steps, options.stop_when_final)
                };
                if let Some(p) = progress {
                    p.fetch_add(chunk.len() as u64, Ordering::Relaxed);
                }
                Some(out)
            })
            .collect();
        let mut all = Vec::with_capacity(starts.len());
        for c in chunks {
            all.extend(c.ok_or(BatchError::Interrupted)?);
        }
        Ok(all)
    }

    /// A flight can stop: its verdict cannot change any more.
    fn is_final(&self, collided: bool, converged: bool, k: u64, streak: u64, steps: u64) -> bool {
        if collided {
            return true;
        }
        if !self.obstacles.is_empty() {
            return false;
        }
        // Without obstacles: settled, or too few steps left to settle.
        converged || k + (self.orbit_steps + 1 - streak.min(self.orbit_steps + 1)) > steps
    }

    /// The world's step, vehicle by vehicle (maths §5.2), in f64.
    fn fly_chunk_f64(&self, starts: &[Start], steps: u64, stop: bool) -> Vec<FlightOutcome> {
        let law: &dyn GuidanceLaw = self.custom.as_deref().unwrap_or_else(|| self.law.law());
        let v = self.vehicle;
        let dt = self.dt_s;
        let cfg = &self.config;
        let n = starts.len();
        let mut x: Vec<f64> = starts.iter().map(|s| s.position.x).collect();
        let mut y: Vec<f64> = starts.iter().map(|s| s.position.y).collect();
        let mut heading: Vec<f64> = starts
            .iter()
            .map(|s| crate::field::wrap_angle(s.heading_rad))
            .collect();
        let mut eta: Vec<Option<f64>> = starts
            .iter()
            .map(|s| {
                law.start_eta(cfg, &self.target0, s.position)
                    .map(|e| self.eta0.unwrap_or(e))
            })
            .collect();
        let mut track = vec![Tracker::default(); n];
        let mut flown = vec![0u64; n];
        let mut done = vec![false; n];
        let mut active = n;
        for k in 0..steps {
            if active == 0 {
                break;
            }
            let (tb, tn) = (&self.before[k as usize], &self.now[k as usize]);
            for i in 0..n {
                if done[i] {
                    continue;
                }
                let p0 = DVec2::new(x[i], y[i]);
                let sample = match eta[i] {
                    None => law.law_vector(cfg, tb, p0),
                    Some(e) => {
                        let ground = v.speed * DVec2::from_angle(heading[i]) + self.wind;
                        let u = (ground - tb.velocity).length();
                        let (s, rate) = law.law_vector_with_eta(cfg, tb, p0, e, u);
                        eta[i] = Some(e + rate * dt);
                        s
                    }
                };
                let (total, _) = cfg.total_of(sample, p0);
                let command = (total != DVec2::ZERO).then(|| total.y.atan2(total.x));
                let mut veh = Vehicle {
                    position: p0,
                    heading: heading[i],
                };
                veh.step(
                    command,
                    v.heading_mode,
                    v.heading_deadband_rad,
                    v.speed,
                    v.turn_rate_max_rad_s,
                    self.wind,
                    dt,
                );
                (x[i], y[i], heading[i]) = (veh.position.x, veh.position.y, veh.heading);
                let p = veh.position;
                let error = self.geometry.distance(p - tn.position).unwrap_or(f64::NAN);
                let t = &mut track[i];
                t.push(k + 1, error, self.epsilon, self.orbit_steps);
                for &(c, r) in &self.obstacles {
                    let d = (p - c).length();
                    t.min_obstacle = t.min_obstacle.min(d - r);
                    t.collided |= d < r;
                }
                flown[i] = k + 1;
                if stop && self.is_final(t.collided, t.converged.is_some(), k + 1, t.streak, steps)
                {
                    done[i] = true;
                    active -= 1;
                }
            }
        }
        (0..n)
            .map(|i| self.outcome(&track[i], DVec2::new(x[i], y[i]), heading[i], flown[i]))
            .collect()
    }

    fn outcome(&self, t: &Tracker, position: DVec2, heading: f64, steps: u64) -> FlightOutcome {
        let verdict = if t.collided {
            Verdict::Collided
        } else if t.converged.is_some() {
            Verdict::Converged
        } else {
            Verdict::NotConverged
        };
        FlightOutcome {
            verdict,
            convergence_time_s: t
                .converged
                .filter(|_| verdict == Verdict::Converged)
                .map(|j| j as f64 * self.dt_s),
            min_obstacle_distance: (!self.obstacles.is_empty()).then_some(t.min_obstacle),
            position,
            heading,
            steps,
        }
    }

    /// The fast path: the circle's laws in f32, other implicit paths in
    /// f64.
    fn fly_chunk_f32(&self, starts: &[Start], steps: u64, stop: bool) -> Vec<FlightOutcome> {
        let cfg = &self.config;
        let path = cfg.path();
        let circle = cfg.circle_radius().is_some();
        let obstacles = !cfg.obstacles.is_empty();
        let run = |s: &Self| -> Vec<FlightOutcome> {
            match (self.law, self.law.gvf_mode(), circle) {
                (LawKind::GvfParametric, _, _) => s.fly_chunk_parametric(starts, steps, stop),
                (kind, _, true) => {
                    let make = |tb: &TargetState| Prepared::<f32>::new(cfg, tb);
                    match (kind, obstacles) {
                        (LawKind::GvfSum, false) => {
                            s.kernel::<_, _, _, false>(starts, steps, stop, make, |f, p| {
                                f.law_unscheduled(LawKind::GvfSum, p).0
                            })
                        }
                        (LawKind::GvfSum, true) => {
                            s.kernel::<_, _, _, true>(starts, steps, stop, make, |f, p| {
                                f.law_unscheduled(LawKind::GvfSum, p).0
                            })
                        }
                        (LawKind::GvfNormalized, false) => {
                            s.kernel::<_, _, _, false>(starts, steps, stop, make, |f, p| {
                                f.law_unscheduled(LawKind::GvfNormalized, p).0
                            })
                        }
                        (LawKind::GvfNormalized, true) => {
                            s.kernel::<_, _, _, true>(starts, steps, stop, make, |f, p| {
                                f.law_unscheduled(LawKind::GvfNormalized, p).0
                            })
                        }
                        (_, false) => {
                            s.kernel::<_, _, _, false>(starts, steps, stop, make, |f, p| {
                                f.law_unscheduled(LawKind::Lyapunov, p).0
                            })
                        }
                        (_, true) => {
                            s.kernel::<_, _, _, true>(starts, steps, stop, make, |f, p| {
                                f.law_unscheduled(LawKind::Lyapunov, p).0
                            })
                        }
                    }
                }
                (_, mode, false) => {
                    let mode = mode.unwrap_or(GvfMode::Normalized);
                    let make = |tb: &TargetState| ImplicitField::<f64>::new(&path, cfg, tb);
                    let law = move |f: &Option<ImplicitField<'_, f64>>, p: V2<f64>| match f {
                        Some(f) => f.law_at(mode, p, f.phi_at(p)).0,
                        None => V2::ZERO,
                    };
                    if obstacles {
                        s.kernel::<_, _, _, true>(starts, steps, stop, make, law)
                    } else {
                        s.kernel::<_, _, _, false>(starts, steps, stop, make, law)
                    }
                }
            }
        };
        run(self)
    }

    /// The fast path of gvf-parametric (maths §10.6), in f64, vehicle by
    /// vehicle: `χ` once per step for both the law's vector and `η̇` (the
    /// world evaluates it twice), the heading held as a unit vector and
    /// turned by the fixed rotation, and the verdicts from
    /// [`DistanceBounds`].
    fn fly_chunk_parametric(&self, starts: &[Start], steps: u64, stop: bool) -> Vec<FlightOutcome> {
        let law: &dyn GuidanceLaw = self.law.law();
        let cfg = &self.config;
        let path = cfg.path();
        let gains = cfg.guidance.parametric_gains();
        let v = self.vehicle;
        let dt = self.dt_s;
        let max_step = v.turn_rate_max_rad_s * dt;
        let k = StepConstants {
            sin_a: max_step.sin(),
            cos_a: max_step.cos(),
            speed_dt: v.speed * dt,
            wx: self.wind.x * dt,
            wy: self.wind.y * dt,
        };
        let rate_limited = v.heading_mode == HeadingMode::RateLimited;
        let m1 = (self.orbit_steps + 1).min(u64::from(u32::MAX - 1)) as u32;
        let fields: Vec<Option<crate::field::path::ParametricField<'_>>> = self
            .before
            .iter()
            .take(steps as usize)
            .map(|tb| crate::field::path::ParametricField::new(&path, cfg, gains, tb))
            .collect();
        let mut bounds = DistanceBounds::new(self, 1, v.speed * dt);
        starts
            .iter()
            .map(|st| {
                bounds.known[0] = (f64::NAN, 0);
                let mut p = st.position;
                let (mut hx, mut hy) = (st.heading_rad.cos(), st.heading_rad.sin());
                let mut eta = law
                    .start_eta(cfg, &self.target0, st.position)
                    .map_or(0.0, |e| self.eta0.unwrap_or(e));
                let mut t = Tracker::default();
                let mut streak = 0u32;
                let mut conv = 0u32;
                let mut flown = 0;
                for step in 0..steps {
                    let (tb, tn) = (&self.before[step as usize], &self.now[step as usize]);
                    let vector = match &fields[step as usize] {
                        Some(field) => {
                            let chi = field.chi(p, eta);
                            let ground = DVec2::new(v.speed * hx, v.speed * hy) + self.wind;
                            let u = (ground - tb.velocity).length();
                            let den = chi.h.length().max(1e-3 * chi.norm());
                            let rate = u * chi.z / den;
                            eta += if rate.is_finite() { rate } else { 0.0 } * dt;
                            let l = chi.h.normalize_or_zero() * cfg.vehicle_speed
                                + (tb.velocity - cfg.wind);
                            if l.is_finite() { l } else { DVec2::ZERO }
                        }
                        None => DVec2::ZERO,
                    };
                    let total = if cfg.obstacles.is_empty() {
                        vector
                    } else {
                        let t = vector.normalize_or_zero() + cfg.repulsion(p);
                        if t.is_finite() { t } else { DVec2::ZERO }
                    };
                    let tv = V2::new(total.x, total.y);
                    (hx, hy) = if rate_limited {
                        turn_rate_limited(hx, hy, tv, &k)
                    } else {
                        turn_bang_bang(hx, hy, tv, &k)
                    };
                    p += DVec2::new(k.speed_dt * hx + k.wx, k.speed_dt * hy + k.wy);
                    let e = bounds.error(0, step, steps, streak, conv, m1, || {
                        self.geometry.distance(p - tn.position).unwrap_or(f64::NAN)
                    });
                    let sample = (step + 1) as u32;
                    streak = if e.abs() <= self.epsilon {
                        streak + 1
                    } else {
                        0
                    };
                    if conv == 0 && streak == m1 {
                        conv = sample + 1 - m1;
                    }
                    for &(c, r) in &self.obstacles {
                        let d = (p - c).length();
                        t.min_obstacle = t.min_obstacle.min(d - r);
                        t.collided |= d < r;
                    }
                    flown = step + 1;
                    if stop
                        && self.is_final(t.collided, conv != 0, step + 1, u64::from(streak), steps)
                    {
                        break;
                    }
                }
                t.streak = u64::from(streak);
                t.converged = (conv != 0).then_some(u64::from(conv));
                let heading = crate::field::wrap_angle(hy.atan2(hx));
                self.outcome(&t, p, heading, flown)
            })
            .collect()
    }

    /// The fast step over one chunk, in `T`: `make` builds the field's constants for
    /// a step's target, `law` evaluates the law's vector at a point.
    #[inline(always)]
    fn kernel<T: Real, F, L, const OBSTACLES: bool>(
        &self,
        starts: &[Start],
        steps: u64,
        stop: bool,
        make: impl Fn(&TargetState) -> F,
        law: L,
    ) -> Vec<FlightOutcome>
    where
        L: Fn(&F, V2<T>) -> V2<T>,
    {
        let n = starts.len().min(CHUNK_LANES);
        let v = self.vehicle;
        let dt = self.dt_s;
        let max_step = v.turn_rate_max_rad_s * dt;
        let k = StepConstants {
            sin_a: T::from_f64(max_step.sin()),
            cos_a: T::from_f64(max_step.cos()),
            speed_dt: T::from_f64(v.speed * dt),
            wx: T::from_f64(self.wind.x * dt),
            wy: T::from_f64(self.wind.y * dt),
        };
        let rate_limited = v.heading_mode == HeadingMode::RateLimited;
        let eps = T::from_f64(self.epsilon);
        let m1 = (self.orbit_steps + 1).min(u64::from(u32::MAX - 1)) as u32;
        let circle_r = self.config.circle_radius().map(T::from_f64);
        let f = T::from_f64;
        let obs: Vec<(T, T, T)> = self
            .obstacles
            .iter()
            .map(|&(c, r)| (f(c.x), f(c.y), f(r)))
            .collect();
        // Lanes past the chunk's starts fly copies of its last one and are
        // not reported.
        let mut lanes = Box::new(Lanes::<T>::default());
        for i in 0..CHUNK_LANES {
            let st = starts[i.min(n.saturating_sub(1))];
            lanes.x[i] = f(st.position.x);
            lanes.y[i] = f(st.position.y);
            lanes.hx[i] = f(st.heading_rad.cos());
            lanes.hy[i] = f(st.heading_rad.sin());
        }
        let avx2 = self.uses_avx2_loop();
        let mut bounds = DistanceBounds::new(self, n, v.speed * dt);
        let mut flown = steps;
        for step in 0..steps {
            let field = make(&self.before[step as usize]);
            let c = self.now[step as usize].position;
            let sample = (step + 1) as u32;
            let l = &mut *lanes;
            // The command, the turn and the move (and the circle's error),
            // vectorized: 8 lanes at a time where the CPU has AVX2.
            let circle = circle_r.map(|r| (f(c.x), f(c.y), r));
            let obstacles = &self.config.obstacles;
            match (rate_limited, avx2) {
                (false, false) => {
                    lanes_step::<T, F, L, OBSTACLES, false>(l, &field, &law, obstacles, &k, circle)
                }
                (true, false) => {
                    lanes_step::<T, F, L, OBSTACLES, true>(l, &field, &law, obstacles, &k, circle)
                }
                #[cfg(target_arch = "x86_64")]
                // SAFETY: `avx2` is true only where the CPU has AVX2.
                (false, true) => unsafe {
                    lanes_step_avx2::<T, F, L, OBSTACLES, false>(
                        l, &field, &law, obstacles, &k, circle,
                    )
                },
                #[cfg(target_arch = "x86_64")]
                // SAFETY: as above.
                (true, true) => unsafe {
                    lanes_step_avx2::<T, F, L, OBSTACLES, true>(
                        l, &field, &law, obstacles, &k, circle,
                    )
                },
                #[cfg(not(target_arch = "x86_64"))]
                _ => {
                    lanes_step::<T, F, L, OBSTACLES, false>(l, &field, &law, obstacles, &k, circle)
                }
            }
            if circle_r.is_none() {
                for i in 0..n {
                    let p = DVec2::new(l.x[i].to_f64(), l.y[i].to_f64());
                    let e = bounds.error(i, step, steps, l.streak[i], l.conv[i], m1, || {
                        self.geometry.distance(p - c).unwrap_or(f64::NAN)
                    });
                    l.err[i] = f(e);
                }
            }
            for i in 0..CHUNK_LANES {
                let inb = (l.err[i] <= eps) & (-l.err[i] <= eps);
                let st = if inb { l.streak[i] + 1 } else { 0 };
                l.streak[i] = st;
                let settles = (l.conv[i] == 0) & (st == m1);
                l.conv[i] = if settles { sample + 1 - m1 } else { l.conv[i] };
            }
            if OBSTACLES {
                for i in 0..CHUNK_LANES {
                    for &(ox, oy, r) in &obs {
                        let (dx, dy) = (l.x[i] - ox, l.y[i] - oy);
                        let d = (dx * dx + dy * dy).sqrt();
                        let gap = d - r;
                        l.min_obs[i] = if gap < l.min_obs[i] {
                            gap
                        } else {
                            l.min_obs[i]
                        };
                        l.collided[i] |= d < r;
                    }
                }
            }
            if stop && (step + 1) % 64 == 0 {
                let all_final = (0..n).all(|i| {
                    self.is_final(
                        l.collided[i],
                        l.conv[i] != 0,
                        step + 1,
                        u64::from(l.streak[i]),
                        steps,
                    )
                });
                if all_final {
                    flown = step + 1;
                    break;
                }
            }
        }
        let l = &*lanes;
        (0..n)
            .map(|i| {
                let t = Tracker {
                    streak: u64::from(l.streak[i]),
                    converged: (l.conv[i] != 0).then_some(u64::from(l.conv[i])),
                    collided: l.collided[i],
                    min_obstacle: l.min_obs[i].to_f64(),
                };
                let heading = crate::field::wrap_angle(l.hy[i].to_f64().atan2(l.hx[i].to_f64()));
                self.outcome(
                    &t,
                    DVec2::new(l.x[i].to_f64(), l.y[i].to_f64()),
                    heading,
                    flown,
                )
            })
            .collect()
    }
}

/// One step's vectorizable work over a chunk: the command (the law's
/// vector, with Eq. 22 when there are obstacles), the turn, the move, and
/// the error on a circle (`circle`: its centre at `t_k` and radius). Each
/// part is a loop of its own, so that the compiler vectorizes each.
#[inline(always)]
fn lanes_body<T: Real, F, L, const OBSTACLES: bool, const RATE_LIMITED: bool>(
    l: &mut Lanes<T>,
    field: &F,
    law: &L,
    obstacles: &[Obstacle],
    k: &StepConstants<T>,
    circle: Option<(T, T, T)>,
) where
    L: Fn(&F, V2<T>) -> V2<T>,
{
    if OBSTACLES {
        for i in 0..CHUNK_LANES {
            let p = V2::new(l.x[i], l.y[i]);
            let t = law(field, p)
                .normalize_or_zero()
                .add(crate::field::law::repulsion_sum(obstacles, p))
                .finite_or_zero();
            l.tx[i] = t.x;
            l.ty[i] = t.y;
        }
    } else {
        for i in 0..CHUNK_LANES {
            let t = law(field, V2::new(l.x[i], l.y[i]));
            l.tx[i] = t.x;
            l.ty[i] = t.y;
        }
    }
    for i in 0..CHUNK_LANES {
        let t = V2::new(l.tx[i], l.ty[i]);
        let (nx, ny) = if RATE_LIMITED {
            turn_rate_limited(l.hx[i], l.hy[i], t, k)
        } else {
            turn_bang_bang(l.hx[i], l.hy[i], t, k)
        };
        l.hx[i] = nx;
        l.hy[i] = ny;
        l.x[i] = l.x[i] + (k.speed_dt * nx + k.wx);
        l.y[i] = l.y[i] + (k.speed_dt * ny + k.wy);
    }
    if let Some((cx, cy, r)) = circle {
        for i in 0..CHUNK_LANES {
            let (dx, dy) = (l.x[i] - cx, l.y[i] - cy);
            l.err[i] = (dx * dx + dy * dy).sqrt() - r;
        }
    }
}

/// [`lanes_body`] for any x86-64 (SSE2: 4 lanes at a time).
#[inline(never)]
fn lanes_step<T: Real, F, L, const OBSTACLES: bool, const RATE_LIMITED: bool>(
    l: &mut Lanes<T>,
    field: &F,
    law: &L,
    obstacles: &[Obstacle],
    k: &StepConstants<T>,
    circle: Option<(T, T, T)>,
) where
    L: Fn(&F, V2<T>) -> V2<T>,
{
    lanes_body::<T, F, L, OBSTACLES, RATE_LIMITED>(l, field, law, obstacles, k, circle);
}

/// [`lanes_body`] compiled for AVX2 (8 lanes at a time). The same IEEE
/// operations in the same order as [`lanes_step`] (Rust never fuses a
/// multiply and an add on its own), so the numbers are the same.
///
/// # Safety
/// The CPU must have AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline(never)]
unsafe fn lanes_step_avx2<T: Real, F, L, const OBSTACLES: bool, const RATE_LIMITED: bool>(
    l: &mut Lanes<T>,
    field: &F,
    law: &L,
    obstacles: &[Obstacle],
    k: &StepConstants<T>,
    circle: Option<(T, T, T)>,
) where
    L: Fn(&F, V2<T>) -> V2<T>,
{
    lanes_body::<T, F, L, OBSTACLES, RATE_LIMITED>(l, field, law, obstacles, k, circle);
}

/// One chunk of fast-path flights, as a structure of arrays.
struct Lanes<T> {
    x: [T; CHUNK_LANES],
    y: [T; CHUNK_LANES],
    hx: [T; CHUNK_LANES],
    hy: [T; CHUNK_LANES],
    /// The command vector of the step being taken.
    tx: [T; CHUNK_LANES],
    ty: [T; CHUNK_LANES],
    err: [T; CHUNK_LANES],
    streak: [u32; CHUNK_LANES],
    /// The settled sample index `j` (0: none yet; `j ≥ 1` always).
    conv: [u32; CHUNK_LANES],
    collided: [bool; CHUNK_LANES],
    min_obs: [T; CHUNK_LANES],
}

impl<T: Real> Default for Lanes<T> {
    fn default() -> Self {
        Self {
            x: [T::ZERO; CHUNK_LANES],
            y: [T::ZERO; CHUNK_LANES],
            hx: [T::ONE; CHUNK_LANES],
            hy: [T::ZERO; CHUNK_LANES],
            tx: [T::ZERO; CHUNK_LANES],
            ty: [T::ZERO; CHUNK_LANES],
            err: [T::ZERO; CHUNK_LANES],
            streak: [0; CHUNK_LANES],
            conv: [0; CHUNK_LANES],
            collided: [false; CHUNK_LANES],
            min_obs: [T::from_f64(f64::INFINITY); CHUNK_LANES],
        }
    }
}

/// The fast step's constants: the fixed rotation by `ω_max dt` and the move.
pub(crate) struct StepConstants<T> {
    pub(crate) sin_a: T,
    pub(crate) cos_a: T,
    pub(crate) speed_dt: T,
    pub(crate) wx: T,
    pub(crate) wy: T,
}

/// Bang-bang on the heading vector `h`: rotate by `±ω_max dt` towards the
/// command `t` (the sign of `wrap(θ_c − θ) ∈ [−π, π)`: exactly opposite
/// turns clockwise), hold where `t` is zero or aligned. One Newton step
/// keeps `|h|` at 1 against rounding drift.
#[inline(always)]
pub(crate) fn turn_bang_bang<T: Real>(hx: T, hy: T, t: V2<T>, k: &StepConstants<T>) -> (T, T) {
    let cross = hx * t.y - hy * t.x;
    let dot = hx * t.x + hy * t.y;
    let zero = T::ZERO;
    let pos = cross > zero;
    let neg = (cross < zero) | ((cross == zero) & (dot < zero));
    let sn = if pos {
        k.sin_a
    } else if neg {
        -k.sin_a
    } else {
        zero
    };
    let cs = if pos | neg { k.cos_a } else { T::ONE };
    let (nx, ny) = (hx * cs - hy * sn, hx * sn + hy * cs);
    let half = T::from_f64(0.5);
    let q = T::from_f64(1.5) - half * (nx * nx + ny * ny);
    (nx * q, ny * q)
}

/// Rate-limited on the heading vector: the command's direction where it is
/// within `ω_max dt` of the heading, else the bang-bang rotation.
#[inline(always)]
pub(crate) fn turn_rate_limited<T: Real>(hx: T, hy: T, t: V2<T>, k: &StepConstants<T>) -> (T, T) {
    let (bx, by) = turn_bang_bang(hx, hy, t, k);
    let tl = t.length_squared().sqrt();
    let dot = hx * t.x + hy * t.y;
    if (tl > T::ZERO) & (dot >= tl * k.cos_a) {
        (t.x / tl, t.y / tl)
    } else {
        (bx, by)
    }
}

/// The fast path's distance to the path off the circle, for the verdicts
/// (maths §11.2): an exact projection costs hundreds of nanoseconds, and a
/// verdict needs only whether `|e| ≤ ε` at each sample, until it is
/// final. The distance to the path is 1-Lipschitz in `p − c`, and `p − c`
/// moves by at most `(v + |w|) dt` plus the target's step each step, so
/// from the last exact distance `D` at step `k0` the distance at step `k`
/// lies in `D ± slack(k0, k)`: where that interval is wholly inside or
/// wholly outside the band (with a margin for the projection's own
/// rounding), the sample's side is known without projecting; only where
/// it straddles the band's edge is the exact projection taken again. A
/// flight that has settled, or can no longer settle before the end, needs
/// no distance at all. The verdicts and convergence times are those of an
/// exact projection at every sample.
struct DistanceBounds<'a> {
    /// Per lane: the last exact `|e|` (NaN: none yet) and its step.
    known: Vec<(f64, u64)>,
    /// A bound on how far a vehicle moves in one step.
    vehicle_step: f64,
    /// [`BatchSetup::travel`].
    travel: &'a [f64],
    epsilon: f64,
    /// The margin for the projection's rounding.
    tolerance: f64,
    /// [`BatchSetup::set_exact_every_sample`].
    exact_every_sample: bool,
}

impl<'a> DistanceBounds<'a> {
    fn new(setup: &'a BatchSetup, lanes: usize, speed_dt: f64) -> Self {
        // The heading vector is unit to rounding; the margin covers it.
        let vehicle_step = (speed_dt + setup.wind.length() * setup.dt_s) * (1.0 + 1e-9);
        Self {
            known: vec![(f64::NAN, 0); lanes],
            vehicle_step,
            travel: &setup.travel,
            epsilon: setup.epsilon,
            tolerance: 1e-9 * setup.epsilon.max(f64::MIN_POSITIVE),
            exact_every_sample: setup.exact_every_sample,
        }
    }

    /// The error to use for lane `i` at `step` (sample `step + 1`):
    /// `exact()` where the bounds do not decide; a value on the right side
    /// of the band where they do (and where the verdict is final, any).
    #[allow(clippy::too_many_arguments)]
    #[inline]
    fn error(
        &mut self,
        i: usize,
        step: u64,
        steps: u64,
        streak: u32,
        conv: u32,
        m1: u32,
        exact: impl FnOnce() -> f64,
    ) -> f64 {
        // Settled, or too few samples left to settle: the error no longer
        // changes the verdict.
        let sample = step + 1;
        if !self.exact_every_sample {
            if conv != 0 || sample + u64::from(m1.saturating_sub(streak + 1)) > steps {
                return f64::INFINITY;
            }
            let (d, at) = self.known[i];
            let moved = (step - at) as f64 * self.vehicle_step
                + (self.travel[step as usize] - self.travel[at as usize]) * (1.0 + 1e-9);
            if d - moved > self.epsilon + self.tolerance {
                return d - moved;
            }
            if d + moved + self.tolerance < self.epsilon {
                return d + moved;
            }
        }
        let e = exact();
        self.known[i] = (e.abs(), step);
        e
    }
}

/// One flight's verdict so far (maths §7.2's settled convergence, online).
#[derive(Clone, Copy, Debug)]
struct Tracker {
    /// Consecutive samples within ε up to now.
    streak: u64,
    /// The settled index `j`, once found.
    converged: Option<u64>,
    collided: bool,
    min_obstacle: f64,
}

impl Default for Tracker {
    fn default() -> Self {
        Self {
            streak: 0,
            converged: None,
            collided: false,
            min_obstacle: f64::INFINITY,
        }
    }
}

impl Tracker {
    /// Sample `k` with error `e`: settled at `j` once samples `j..=j+m` are
    /// all within ε (the same rule as the world's metrics).
    fn push(&mut self, k: u64, e: f64, epsilon: f64, m: u64) {
        if e.abs() <= epsilon {
            self.streak += 1;
            if self.converged.is_none() && self.streak == m + 1 {
                self.converged = Some(k - m);
            }
        } else {
            self.streak = 0;
        }
    }
}
