//! The world: one vehicle per law, all flying the same scenario side by side,
//! stepped in the order of SPEC §5: all together one step at a time
//! ([`World::step`]), or each vehicle on a thread of its own in lockstep
//! chunks ([`World::run_parallel`]), with the same numbers to the bit.

use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, Ordering};

use glam::DVec2;

use crate::field::{BuiltinLaw, FieldConfig, GuidanceLaw, TargetState};

use super::estimate::Estimator;
use super::metrics::{LawMetrics, MetricsAccumulator, MetricsSetup, StepSample};
use super::scenario::{Scenario, VehicleConfig};
use super::target::TargetTrack;
use super::vehicle::Vehicle;

/// One time-series row: a vehicle after step `k`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// `t_k = k·dt`.
    pub t: f64,
    /// Vehicle position `p_k`.
    pub position: DVec2,
    /// Heading after the step.
    pub heading: f64,
    /// `θ̇_k`.
    pub turn_rate: f64,
    /// The heading the field commanded this step (`None`: zero field, hold).
    pub commanded_heading: Option<f64>,
    /// Target position `c_k`.
    pub target: DVec2,
    /// `e_k = |p_k − c_k| − r`.
    pub radial_error: f64,
    /// Whether the turn-rate limit was applied.
    pub saturated: bool,
}

/// One vehicle flying one law.
pub struct Flight {
    law: Box<dyn GuidanceLaw>,
    /// The vehicle's state now.
    pub vehicle: Vehicle,
    /// The latest sample (`None` before the first step).
    pub last: Option<Sample>,
    metrics: MetricsAccumulator,
    series: Option<Vec<Sample>>,
}

impl Flight {
    /// The law's name.
    pub fn name(&self) -> &str {
        self.law.name()
    }

    /// The law.
    pub fn law(&self) -> &dyn GuidanceLaw {
        self.law.as_ref()
    }

    /// Metrics over the samples so far.
    pub fn metrics(&self) -> LawMetrics {
        self.metrics.report(self.law.name())
    }

    /// The recorded time series (empty unless recording was on).
    pub fn series(&self) -> &[Sample] {
        self.series.as_deref().unwrap_or(&[])
    }

    /// One step of SPEC §5 for this vehicle: the command from the field at
    /// its position with the target as the guidance sees it at `t_{k−1}`
    /// (`target_before`), the turn and the move, then the sample against
    /// the true target at `t_k = t` (`target_now`).
    fn step(
        &mut self,
        setup: &StepSetup<'_>,
        target_before: &TargetState,
        target_now: &TargetState,
        t: f64,
    ) {
        let (v, dt) = (setup.vehicle, setup.dt_s);
        // 1. The command from the field at p, target at t_{k−1}.
        let p0 = self.vehicle.position;
        let (total, law_sample) = setup.config.total(self.law.as_ref(), target_before, p0);
        let command = (total != DVec2::ZERO).then(|| total.y.atan2(total.x));
        // 2–3. Turn, then move.
        let turn = self.vehicle.step(
            command,
            v.heading_mode,
            v.speed,
            v.turn_rate_max_rad_s,
            setup.wind,
            dt,
        );
        // 4. The target is at t_k: sample.
        let p = self.vehicle.position;
        let sample = Sample {
            t,
            position: p,
            heading: self.vehicle.heading,
            turn_rate: turn.increment / dt,
            commanded_heading: command,
            target: target_now.position,
            radial_error: (p - target_now.position).length() - setup.standoff_radius,
            saturated: turn.saturated,
        };
        self.metrics.push(&StepSample {
            error: sample.radial_error,
            turn_rate: sample.turn_rate,
            saturated: turn.saturated,
            position: p,
            step_length: (p - p0).length(),
            exact_fallback: law_sample.exact_fallback,
        });
        if let Some(series) = &mut self.series {
            series.push(sample);
        }
        self.last = Some(sample);
    }
}

/// What one vehicle's step reads from the world.
struct StepSetup<'a> {
    config: &'a FieldConfig,
    vehicle: VehicleConfig,
    wind: DVec2,
    dt_s: f64,
    standoff_radius: f64,
}

impl<'a> StepSetup<'a> {
    fn new(config: &'a FieldConfig, scenario: &Scenario, wind: DVec2) -> Self {
        Self {
            config,
            vehicle: scenario.vehicle,
            wind,
            dt_s: scenario.dt_s,
            standoff_radius: scenario.guidance.standoff_radius,
        }
    }
}

/// Steps per lockstep chunk of [`World::run_parallel`]: between chunks it
/// reports progress and looks at the interrupt flag. About 25 ms of one
/// vehicle's flying on the development machine: long enough that three
/// threads on two cores share them fairly (shorter chunks left one thread
/// waiting for a core at every meeting), short enough for Ctrl-C.
pub const PARALLEL_CHUNK: u64 = 1 << 18;

/// How [`World::run_parallel`] ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RunEnd {
    /// The scenario's duration was flown.
    Finished,
    /// The interrupt flag stopped it; every vehicle is at the same step
    /// ([`World::step_index`]).
    Interrupted,
}

/// All vehicles, the target and the clock.
pub struct World {
    scenario: Scenario,
    config: FieldConfig,
    track: TargetTrack,
    target: TargetState,
    wind: DVec2,
    flights: Vec<Flight>,
    estimator: Option<Estimator>,
    k: u64,
    n: u64,
}

impl World {
    /// A world flying the scenario's built-in laws.
    pub fn new(scenario: &Scenario) -> Self {
        let laws = scenario
            .laws
            .iter()
            .map(|&k| Box::new(BuiltinLaw(k)) as Box<dyn GuidanceLaw>)
            .collect();
        Self::with_laws(scenario, laws)
    }

    /// A world flying the given laws (built-in or a researcher's own).
    pub fn with_laws(scenario: &Scenario, laws: Vec<Box<dyn GuidanceLaw>>) -> Self {
        let n = scenario.steps();
        let v = &scenario.vehicle;
        let setup = MetricsSetup {
            dt_s: scenario.dt_s,
            epsilon: scenario.epsilon(),
            orbit_steps: (2.0 * std::f64::consts::PI * scenario.guidance.standoff_radius
                / (v.speed * scenario.dt_s))
                .ceil() as u64,
            steady_start_k: MetricsSetup::steady_start(
                n,
                scenario.dt_s,
                scenario.target.stop_time(),
            ),
            peak_after_s: scenario.peak_after_s,
            obstacles: scenario
                .obstacles
                .iter()
                .map(|o| (o.center, o.radius))
                .collect(),
            reports_fallback: false,
        };
        let config = scenario.field_config();
        let flights = laws
            .into_iter()
            .map(|law| {
                let mut s = setup.clone();
                s.reports_fallback = law.reports_exact_fallback(&config);
                Flight {
                    law,
                    vehicle: Vehicle {
                        position: v.start,
                        heading: crate::field::wrap_angle(v.start_heading_rad),
                    },
                    last: None,
                    metrics: MetricsAccumulator::new(s),
                    series: None,
                }
            })
            .collect();
        let track = TargetTrack::new(&scenario.target);
        Self {
            config,
            target: track.state_at(0.0),
            track,
            wind: scenario.wind.vector(),
            scenario: scenario.clone(),
            flights,
            estimator: scenario.estimate.map(Estimator::new),
            k: 0,
            n,
        }
    }

    /// Keeps every sample in memory from now on (for CSV and plots).
    pub fn record_series(&mut self) {
        // Reserve the rest of the scenario, up to a bound: a very long run
        // that is interrupted early must not have claimed all of it.
        const RESERVE_MAX: u64 = 1 << 20;
        let cap = (self.n - self.k.min(self.n)).min(RESERVE_MAX) as usize;
        for f in &mut self.flights {
            f.series.get_or_insert_with(|| Vec::with_capacity(cap));
        }
    }

    /// The scenario being flown.
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// The field's constants.
    pub fn field_config(&self) -> &FieldConfig {
        &self.config
    }

    /// Steps taken so far, `k`.
    pub fn step_index(&self) -> u64 {
        self.k
    }

    /// Steps in the scenario, `N = round(T/dt)`.
    pub fn total_steps(&self) -> u64 {
        self.n
    }

    /// `t_k = k·dt` (a product, never accumulated).
    pub fn time(&self) -> f64 {
        self.k as f64 * self.scenario.dt_s
    }

    /// Whether the scenario's duration has been flown.
    pub fn is_finished(&self) -> bool {
        self.k >= self.n
    }

    /// The target's state at the current time.
    pub fn target(&self) -> TargetState {
        self.target
    }

    /// The vehicles.
    pub fn flights(&self) -> &[Flight] {
        &self.flights
    }

    /// One step of `dt` for every vehicle (SPEC §5). Can step past the
    /// scenario's duration (the app's "continue").
    pub fn step(&mut self) {
        let dt = self.scenario.dt_s;
        // What the guidance sees: the truth, or the sensor's estimate of it
        // (one draw per step, shared by every vehicle).
        let target_before = match &mut self.estimator {
            Some(e) => e.estimate(&self.track, self.k as f64 * dt),
            None => self.target,
        };
        self.k += 1;
        let t = self.k as f64 * dt;
        self.target = self.track.state_at(t);
        let setup = StepSetup::new(&self.config, &self.scenario, self.wind);
        for f in &mut self.flights {
            f.step(&setup, &target_before, &self.target, t);
        }
    }

    /// Flies the rest of the scenario with the vehicles on up to `threads`
    /// threads (0 counts as 1), in lockstep chunks of [`PARALLEL_CHUNK`]
    /// steps: between chunks it calls `progress` with the steps done and
    /// `t_k`, and stops if `interrupt` is set. Every vehicle is then at the
    /// same step `k`, and every number is bit-identical to `k` calls of
    /// [`World::step`], whatever `threads` is.
    ///
    /// Each vehicle's thread draws its own copy of the target estimator
    /// (same state, so the same draws as the shared one in [`World::step`]).
    pub fn run_parallel(
        &mut self,
        threads: usize,
        interrupt: &AtomicBool,
        progress: &mut dyn FnMut(u64, f64),
    ) -> RunEnd {
        self.run_parallel_chunked(threads, PARALLEL_CHUNK, interrupt, progress)
    }

    /// [`World::run_parallel`] with chunks of `chunk_steps` steps (0 counts
    /// as 1): smaller chunks answer the interrupt and report progress
    /// sooner, larger ones leave the threads more time between meetings.
    /// The numbers do not depend on it.
    pub fn run_parallel_chunked(
        &mut self,
        threads: usize,
        chunk_steps: u64,
        interrupt: &AtomicBool,
        progress: &mut dyn FnMut(u64, f64),
    ) -> RunEnd {
        let chunk_steps = chunk_steps.max(1);
        let workers = threads.clamp(1, self.flights.len().max(1));
        while !self.is_finished() {
            if interrupt.load(Ordering::Relaxed) {
                return RunEnd::Interrupted;
            }
            let to = self.n.min(self.k.saturating_add(chunk_steps));
            if self.flights.is_empty() || workers == 1 {
                while self.k < to {
                    self.step();
                }
            } else {
                self.fly_chunk(to, workers);
            }
            progress(self.k, self.time());
        }
        RunEnd::Finished
    }

    /// Every vehicle from step `self.k` to step `to`, on `workers` threads
    /// (the caller's among them), each vehicle taken whole by one thread.
    fn fly_chunk(&mut self, to: u64, workers: usize) {
        let from = self.k;
        let setup = StepSetup::new(&self.config, &self.scenario, self.wind);
        let (track, start_target, estimator) = (&self.track, self.target, &self.estimator);
        // Threads take vehicles in turn until none is left; which thread
        // flies which vehicle does not change any number.
        let queue = Mutex::new(self.flights.iter_mut());
        let work = || {
            let mut last_estimator = None;
            loop {
                let next = queue
                    .lock()
                    .unwrap_or_else(std::sync::PoisonError::into_inner)
                    .next();
                let Some(f) = next else {
                    break;
                };
                // The same sequence of operations as `step`, for one vehicle.
                let mut estimator = estimator.clone();
                let mut before_truth = start_target;
                for k in from..to {
                    let target_before = match &mut estimator {
                        Some(e) => e.estimate(track, k as f64 * setup.dt_s),
                        None => before_truth,
                    };
                    let t = (k + 1) as f64 * setup.dt_s;
                    let now = track.state_at(t);
                    f.step(&setup, &target_before, &now, t);
                    before_truth = now;
                }
                last_estimator = Some(estimator);
            }
            last_estimator
        };
        let estimators: Vec<_> = std::thread::scope(|s| {
            let helpers: Vec<_> = (1..workers).map(|_| s.spawn(work)).collect();
            let mut all = vec![work()];
            for h in helpers {
                match h.join() {
                    Ok(e) => all.push(e),
                    Err(panic) => std::panic::resume_unwind(panic),
                }
            }
            all
        });
        // Every copy drew the same numbers; keep one as the world's.
        if let Some(e) = estimators.into_iter().flatten().next() {
            self.estimator = e;
        }
        self.k = to;
        self.target = self.track.state_at(to as f64 * self.scenario.dt_s);
    }

    /// Steps until the scenario's duration is flown.
    pub fn run_to_end(&mut self) {
        while !self.is_finished() {
            self.step();
        }
    }

    /// Every vehicle's metrics so far.
    pub fn metrics(&self) -> Vec<LawMetrics> {
        self.flights.iter().map(Flight::metrics).collect()
    }
}
