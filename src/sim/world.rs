//! The world: one vehicle per law, all flying the same scenario side by side,
//! stepped in the order of maths §5.2: all together one step at a time
//! ([`World::step`]), or each vehicle on a thread of its own
//! ([`World::run_parallel`]), with the same numbers to the bit.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};

use glam::DVec2;

use crate::field::path::PathGeometry;
use crate::field::{BuiltinLaw, FieldConfig, GuidanceLaw, TargetState};

use super::estimate::Estimator;
use super::metrics::{LawMetrics, MetricsAccumulator, MetricsSetup, OnPath, StepSample};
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

/// Which flight: the law's place among the scenario's laws, and the
/// vehicle's place among that law's vehicles (0 while each law flies one).
/// Colours, trails and entity paths follow it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
pub struct FlightId {
    /// Index of the law in the world's laws.
    pub law: usize,
    /// Index of the vehicle among the law's vehicles.
    pub vehicle: usize,
}

/// One vehicle flying one law.
pub struct Flight {
    /// Which flight this is.
    pub id: FlightId,
    law: Box<dyn GuidanceLaw>,
    /// The vehicle's state now.
    pub vehicle: Vehicle,
    /// The latest sample (`None` before the first step).
    pub last: Option<Sample>,
    metrics: MetricsAccumulator,
    series: Option<Vec<Sample>>,
    /// The law's virtual coordinate along the path (gvf-parametric's η,
    /// maths §10.6); `None` for a law without one.
    pub eta: Option<f64>,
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

    /// One step of maths §5.2 for this vehicle: the command from the field at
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
        // 1. The command from the field at p, target at t_{k−1} (a law that
        // carries η reads it there and moves it on, maths §10.6).
        let p0 = self.vehicle.position;
        let law_sample = match self.eta {
            None => self.law.law_vector(setup.config, target_before, p0),
            Some(eta) => {
                let ground = v.speed * DVec2::from_angle(self.vehicle.heading) + setup.wind;
                let u = (ground - target_before.velocity).length();
                let (sample, rate) =
                    self.law
                        .law_vector_with_eta(setup.config, target_before, p0, eta, u);
                self.eta = Some(eta + rate * dt);
                sample
            }
        };
        let (total, law_sample) = setup.config.total_of(law_sample, p0);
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
            radial_error: setup
                .geometry
                .distance(p - target_now.position)
                .unwrap_or(f64::NAN),
            saturated: turn.saturated,
        };
        self.metrics.push(&StepSample {
            error: sample.radial_error,
            turn_rate: sample.turn_rate,
            saturated: turn.saturated,
            position: p,
            step_length: (p - p0).length(),
            exact_fallback: law_sample.exact_fallback,
            on_path: setup
                .tracks_coverage
                .then(|| {
                    let relative = p - target_now.position;
                    setup.geometry.arclength(relative).map(|arclength| OnPath {
                        arclength,
                        relative,
                    })
                })
                .flatten(),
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
    geometry: &'a PathGeometry,
    vehicle: VehicleConfig,
    wind: DVec2,
    dt_s: f64,
    /// Whether samples need their arclength along the path (the coverage
    /// metric: closed paths only).
    tracks_coverage: bool,
}

impl<'a> StepSetup<'a> {
    fn new(
        config: &'a FieldConfig,
        geometry: &'a PathGeometry,
        scenario: &Scenario,
        wind: DVec2,
    ) -> Self {
        Self {
            config,
            geometry,
            vehicle: scenario.vehicle,
            wind,
            dt_s: scenario.dt_s,
            tracks_coverage: geometry.length().is_some(),
        }
    }
}

/// Steps of one vehicle a thread of [`World::run_parallel`] flies before it
/// looks at the interrupt flag and picks a vehicle again: about 3 ms on the
/// development machine.
pub const PARALLEL_CHUNK: u64 = 1 << 15;

/// One vehicle of a parallel run.
struct Lane<'a> {
    /// The vehicle and its estimator, when no thread is flying it.
    idle: Option<(&'a mut Flight, Option<Estimator>)>,
    /// The step it will be at when the chunk being flown ends.
    committed: u64,
    /// The step it is at.
    done: u64,
}

/// Every vehicle of a parallel run, and where they stop.
struct Lanes<'a> {
    lanes: Vec<Lane<'a>>,
    /// Every vehicle flies to this step: the scenario's end, or after an
    /// interrupt the furthest one's committed step.
    stop_at: u64,
    /// Whether the interrupt has been seen.
    stopped: bool,
}

/// What the threads of a parallel run share.
struct Pool<'a> {
    setup: StepSetup<'a>,
    track: &'a TargetTrack,
    lanes: Mutex<Lanes<'a>>,
    interrupt: &'a AtomicBool,
    chunk_steps: u64,
}

impl Pool<'_> {
    /// One thread's share: chunks of the vehicle furthest behind, until no
    /// idle vehicle is short of the stop; `progress` (the calling thread's
    /// only) hears the steps every vehicle has done.
    fn work(&self, mut progress: Option<&mut dyn FnMut(u64, f64)>) {
        let lock = || {
            self.lanes
                .lock()
                .unwrap_or_else(std::sync::PoisonError::into_inner)
        };
        loop {
            let job = {
                let mut plan = lock();
                if !plan.stopped && self.interrupt.load(Ordering::Relaxed) {
                    plan.stopped = true;
                    let furthest = plan.lanes.iter().map(|l| l.committed).max();
                    plan.stop_at = furthest.unwrap_or(plan.stop_at);
                }
                let stop_at = plan.stop_at;
                plan.lanes
                    .iter_mut()
                    .enumerate()
                    .filter(|(_, l)| l.idle.is_some() && l.committed < stop_at)
                    .min_by_key(|(_, l)| l.committed)
                    .and_then(|(i, lane)| {
                        let (flight, estimator) = lane.idle.take()?;
                        let from = lane.committed;
                        lane.committed = stop_at.min(from.saturating_add(self.chunk_steps));
                        Some((i, flight, estimator, from, lane.committed))
                    })
            };
            let Some((i, flight, mut estimator, from, to)) = job else {
                return;
            };
            self.fly(flight, &mut estimator, from, to);
            let all_done = {
                let mut plan = lock();
                let lane = &mut plan.lanes[i];
                lane.done = to;
                lane.idle = Some((flight, estimator));
                plan.lanes.iter().map(|l| l.done).min().unwrap_or(to)
            };
            if let Some(p) = progress.as_mut() {
                p(all_done, all_done as f64 * self.setup.dt_s);
            }
        }
    }

    /// One vehicle from step `from` to step `to`: the same operations, in
    /// the same order, as [`World::step`] does for it.
    fn fly(&self, f: &mut Flight, estimator: &mut Option<Estimator>, from: u64, to: u64) {
        let dt = self.setup.dt_s;
        // The world's target at t_from (`World::target` is this same call).
        let mut before_truth = self.track.state_at(from as f64 * dt);
        for k in from..to {
            let target_before = match estimator {
                Some(e) => e.estimate(self.track, k as f64 * dt),
                None => before_truth,
            };
            let t = (k + 1) as f64 * dt;
            let now = self.track.state_at(t);
            f.step(&self.setup, &target_before, &now, t);
            before_truth = now;
        }
    }
}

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
    geometry: Arc<PathGeometry>,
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
        let config = scenario.field_config();
        let geometry = config
            .geometry
            .clone()
            .unwrap_or_else(|| scenario.geometry());
        // One traversal of the path (maths §7.2, §10.8): 2πr on a circle,
        // the path's length on another closed path, 2π R_min on a line.
        let traversal = match (geometry.path().circle_radius(), geometry.length()) {
            (Some(r), _) => 2.0 * std::f64::consts::PI * r,
            (None, Some(length)) => length,
            (None, None) => 2.0 * std::f64::consts::PI * v.min_turn_radius(),
        };
        let setup = MetricsSetup {
            dt_s: scenario.dt_s,
            epsilon: scenario.epsilon_on(&geometry),
            orbit_steps: (traversal / (v.speed * scenario.dt_s)).ceil() as u64,
            path_length: geometry.length(),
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
        let target0 = TargetTrack::new(&scenario.target).state_at(0.0);
        let flights = laws
            .into_iter()
            .enumerate()
            .map(|(i, law)| {
                let mut s = setup.clone();
                s.reports_fallback = law.reports_exact_fallback(&config);
                let eta = law
                    .start_eta(&config, &target0, v.start)
                    .map(|eta| scenario.path.eta0.unwrap_or(eta));
                Flight {
                    id: FlightId { law: i, vehicle: 0 },
                    law,
                    vehicle: Vehicle {
                        position: v.start,
                        heading: crate::field::wrap_angle(v.start_heading_rad),
                    },
                    last: None,
                    metrics: MetricsAccumulator::new(s),
                    series: None,
                    eta,
                }
            })
            .collect();
        let track = TargetTrack::new(&scenario.target);
        Self {
            config,
            geometry,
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

    /// The path's geometry (projections, length, outline).
    pub fn geometry(&self) -> &PathGeometry {
        &self.geometry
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

    /// One step of `dt` for every vehicle (maths §5.2). Can step past the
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
        let setup = StepSetup::new(&self.config, &self.geometry, &self.scenario, self.wind);
        for f in &mut self.flights {
            f.step(&setup, &target_before, &self.target, t);
        }
    }

    /// Flies the rest of the scenario with the vehicles on up to `threads`
    /// threads (0 counts as 1), a chunk of [`PARALLEL_CHUNK`] steps of one
    /// vehicle at a time: each thread takes the vehicle furthest behind
    /// that no other thread is flying, so no thread waits while there is
    /// work and the vehicles stay within a chunk or two of each other. The
    /// calling thread is one of them; it calls `progress` with the steps
    /// every vehicle has done and `t_k`.
    ///
    /// When `interrupt` is set, no vehicle goes past the furthest one's
    /// current chunk: those behind catch up, and every vehicle stops at the
    /// same step `k` ([`World::step_index`]). Every number is then
    /// bit-identical to `k` calls of [`World::step`], whatever `threads` is.
    /// Each vehicle has its own copy of the target estimator, which draws
    /// what the shared one draws in [`World::step`].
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
    /// sooner, larger ones take the lock less often. The numbers do not
    /// depend on it.
    pub fn run_parallel_chunked(
        &mut self,
        threads: usize,
        chunk_steps: u64,
        interrupt: &AtomicBool,
        progress: &mut dyn FnMut(u64, f64),
    ) -> RunEnd {
        let chunk_steps = chunk_steps.max(1);
        let workers = threads.clamp(1, self.flights.len().max(1));
        if self.flights.is_empty() || workers == 1 {
            // One thread: the step loop itself, the interrupt seen between
            // chunks.
            while !self.is_finished() {
                if interrupt.load(Ordering::Relaxed) {
                    return RunEnd::Interrupted;
                }
                let to = self.n.min(self.k.saturating_add(chunk_steps));
                while self.k < to {
                    self.step();
                }
                progress(self.k, self.time());
            }
            return RunEnd::Finished;
        }
        let (k, estimator, stopped) = {
            let lanes = Mutex::new(Lanes {
                lanes: self
                    .flights
                    .iter_mut()
                    .map(|f| Lane {
                        idle: Some((f, self.estimator.clone())),
                        committed: self.k,
                        done: self.k,
                    })
                    .collect(),
                stop_at: self.n,
                stopped: false,
            });
            let pool = Pool {
                setup: StepSetup::new(&self.config, &self.geometry, &self.scenario, self.wind),
                track: &self.track,
                lanes,
                interrupt,
                chunk_steps,
            };
            std::thread::scope(|s| {
                let pool = &pool;
                let helpers: Vec<_> = (1..workers)
                    .map(|_| s.spawn(move || pool.work(None)))
                    .collect();
                pool.work(Some(progress));
                for h in helpers {
                    if let Err(panic) = h.join() {
                        std::panic::resume_unwind(panic);
                    }
                }
            });
            let plan = pool
                .lanes
                .into_inner()
                .unwrap_or_else(std::sync::PoisonError::into_inner);
            // Every lane is at `stop_at`, its estimator with it; each copy
            // drew the same numbers, keep the first as the world's.
            let estimator = plan
                .lanes
                .into_iter()
                .next()
                .and_then(|l| l.idle)
                .and_then(|(_, e)| e);
            (plan.stop_at, estimator, plan.stopped)
        };
        self.estimator = estimator;
        self.k = k;
        self.target = self.track.state_at(k as f64 * self.scenario.dt_s);
        progress(self.k, self.time());
        if stopped && !self.is_finished() {
            RunEnd::Interrupted
        } else {
            RunEnd::Finished
        }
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
