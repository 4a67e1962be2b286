//! The world: one vehicle per law (or a formation of N per law, maths §12),
//! all flying the same scenario side by side, stepped in the order of maths
//! §5.2: all together one step at a time ([`World::step`]), or each vehicle
//! (in a formation, each law's N vehicles together) on a thread of its own
//! ([`World::run_parallel`]), with the same numbers to the bit.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};

use glam::DVec2;

use crate::field::path::PathGeometry;
use crate::field::{BuiltinLaw, FieldConfig, GuidanceLaw, TargetState};

use super::estimate::Estimator;
use super::formation::{Coordinator, Correction, FormationAccumulator, FormationMetrics, Plan};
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
    /// gvf-blend's weight `w` of gvf-sum at the command's point (maths
    /// §13.1); `None` for every other law.
    pub blend_weight: Option<f64>,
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
    law: Arc<dyn GuidanceLaw>,
    /// The vehicle's state now.
    pub vehicle: Vehicle,
    /// The latest sample (`None` before the first step).
    pub last: Option<Sample>,
    metrics: MetricsAccumulator,
    series: Option<Vec<Sample>>,
    /// The law's virtual coordinate along the path (gvf-parametric's η,
    /// maths §10.6); `None` for a law without one.
    pub eta: Option<f64>,
    /// In a formation: the field's constants and airspeed this vehicle
    /// flies now (its radius or speed corrected, maths §12).
    own: Option<Box<OwnConstants>>,
}

/// A formation vehicle's own constants, rewritten each step.
struct OwnConstants {
    config: FieldConfig,
    speed: f64,
    command: Correction,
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

    /// In a formation, what the vehicle flew in its last step: its
    /// correction and the radius or speed that follows (`None`: no
    /// formation).
    pub fn formation_command(&self) -> Option<Correction> {
        self.own.as_ref().map(|o| o.command)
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
        // A formation vehicle flies its own radius or speed (maths §12).
        let (config, speed) = match &self.own {
            Some(own) => (&own.config, own.speed),
            None => (setup.config, v.speed),
        };
        // 1. The command from the field at p, target at t_{k−1} (a law that
        // carries η reads it there and moves it on, maths §10.6).
        let p0 = self.vehicle.position;
        let law_sample = match self.eta {
            None => self.law.law_vector(config, target_before, p0),
            Some(eta) => {
                let ground = speed * DVec2::from_angle(self.vehicle.heading) + setup.wind;
                let u = (ground - target_before.velocity).length();
                let (sample, rate) =
                    self.law
                        .law_vector_with_eta(config, target_before, p0, eta, u);
                self.eta = Some(eta + rate * dt);
                sample
            }
        };
        let (total, law_sample) = config.total_of(law_sample, p0);
        let blend_weight = self.law.blend_weight(config, target_before, p0);
        let command = (total != DVec2::ZERO).then(|| total.y.atan2(total.x));
        // 2–3. Turn, then move.
        let turn = self.vehicle.step(
            command,
            v.heading_mode,
            v.heading_deadband_rad,
            speed,
            v.turn_rate_max_rad_s,
            setup.wind,
            dt,
        );
        // 4. The target is at t_k: sample. The coverage metric needs the
        // arclength only in the steady window and within the band: the
        // circle's distance is cheap and its arclength an arctangent, taken
        // then; elsewhere one projection gives both, when they can count.
        let p = self.vehicle.position;
        let relative = p - target_now.position;
        let geometry = setup.geometry;
        let distance = || geometry.distance(relative).unwrap_or(f64::NAN);
        let (radial_error, arclength) =
            if !setup.tracks_coverage || !self.metrics.next_uses_on_path() {
                (distance(), None)
            } else if setup.circle {
                let e = distance();
                let s = if self.metrics.in_band(e) {
                    geometry.arclength(relative)
                } else {
                    None
                };
                (e, s)
            } else {
                geometry
                    .project(relative)
                    .map_or((f64::NAN, None), |pr| (pr.distance, pr.arclength))
            };
        let sample = Sample {
            t,
            position: p,
            heading: self.vehicle.heading,
            turn_rate: turn.increment / dt,
            commanded_heading: command,
            target: target_now.position,
            radial_error,
            saturated: turn.saturated,
            blend_weight,
        };
        self.metrics.push(&StepSample {
            error: sample.radial_error,
            turn_rate: sample.turn_rate,
            saturated: turn.saturated,
            position: p,
            step_length: (p - p0).length(),
            exact_fallback: law_sample.exact_fallback,
            on_path: arclength.map(|arclength| OnPath {
                arclength,
                relative,
            }),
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
    /// Whether the path is a circle.
    circle: bool,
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
            circle: geometry.path().circle_radius().is_some(),
        }
    }
}

/// Vehicle-steps a thread of [`World::run_parallel`] flies before it looks
/// at the interrupt flag and picks a lane again (one vehicle's steps, or a
/// formation's N vehicles' steps divided by N): about 3 ms on the
/// development machine.
pub const PARALLEL_CHUNK: u64 = 1 << 15;

/// What one lane of a parallel run flies: one vehicle, or one law's whole
/// formation (its vehicles hear each other every step, so they fly
/// together), with its copy of the target estimator.
struct Crew<'a> {
    flights: &'a mut [Flight],
    formation: Option<&'a mut LawFormation>,
    estimator: Option<Estimator>,
}

/// One lane of a parallel run.
struct Lane<'a> {
    /// The lane's vehicles, when no thread is flying them.
    idle: Option<Crew<'a>>,
    /// Steps of one chunk of this lane.
    chunk_steps: u64,
    /// The step it will be at when the chunk being flown ends.
    committed: u64,
    /// The step it is at.
    done: u64,
}

/// Every lane of a parallel run, and where they stop.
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
    /// The formation's plan (`None`: no formation).
    plan: Option<&'a Plan>,
    track: &'a TargetTrack,
    lanes: Mutex<Lanes<'a>>,
    interrupt: &'a AtomicBool,
}

impl Pool<'_> {
    /// One thread's share: chunks of the lane furthest behind, until no
    /// idle lane is short of the stop; `progress` (the calling thread's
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
                        let crew = lane.idle.take()?;
                        let from = lane.committed;
                        lane.committed = stop_at.min(from.saturating_add(lane.chunk_steps));
                        Some((i, crew, from, lane.committed))
                    })
            };
            let Some((i, mut crew, from, to)) = job else {
                return;
            };
            self.fly(&mut crew, from, to);
            let all_done = {
                let mut plan = lock();
                let lane = &mut plan.lanes[i];
                lane.done = to;
                lane.idle = Some(crew);
                plan.lanes.iter().map(|l| l.done).min().unwrap_or(to)
            };
            if let Some(p) = progress.as_mut() {
                p(all_done, all_done as f64 * self.setup.dt_s);
            }
        }
    }

    /// One lane from step `from` to step `to`: the same operations, in
    /// the same order, as [`World::step`] does for its vehicles.
    fn fly(&self, crew: &mut Crew<'_>, from: u64, to: u64) {
        let dt = self.setup.dt_s;
        let estimated = crew.estimator.is_some();
        // The world's target at t_from (`World::target` is this same call).
        let mut before_truth = self.track.state_at(from as f64 * dt);
        for k in from..to {
            let target_before = match &mut crew.estimator {
                Some(e) => e.estimate(self.track, k as f64 * dt),
                None => before_truth,
            };
            let now = self.track.state_at((k + 1) as f64 * dt);
            let formation = self.plan.zip(crew.formation.as_deref_mut());
            step_group(
                crew.flights,
                formation,
                &self.setup,
                k,
                &target_before,
                estimated,
                &now,
            );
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

/// The formations of a world (one per law) and their measurements.
struct Formations {
    plan: Plan,
    /// One per law, in the scenario's order.
    laws: Vec<LawFormation>,
}

/// One law's formation in flight and its measurements: with its vehicles,
/// all a thread needs to fly it (the laws' formations share nothing but
/// the plan, and the radio's losses are a function of the plan's seed).
struct LawFormation {
    coordinator: Coordinator,
    accumulator: FormationAccumulator,
    /// Per step: each vehicle's (phase, correction, radius, speed), then
    /// each edge's true e_ij (when recording).
    series: Option<Vec<f64>>,
    /// Each vehicle's phase, and the step whose true target they were
    /// measured against (`None`: not measured yet).
    phases: Vec<f64>,
    phases_at: Option<u64>,
    positions: Vec<DVec2>,
}

/// Numbers per law per step in [`LawFormation::series`].
fn stride(plan: &Plan) -> usize {
    4 * plan.vehicles + plan.edges.len()
}

/// One law's formation as recorded: what each step's row holds.
#[derive(Clone, Copy, Debug)]
pub struct FormationRow<'a> {
    /// Each vehicle's (true phase λ_i, correction Σ e_ij, radius, speed)
    /// after the step, radians and file units.
    pub vehicles: &'a [f64],
    /// Each edge's true phase error e_ij (radians), in
    /// [`World::formation_edges`] order.
    pub edges: &'a [f64],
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
    formations: Option<Formations>,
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

    /// A world flying the given laws (built-in or a researcher's own), each
    /// by a formation of the scenario's N vehicles (one without `[formation]`).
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
        let plan = Plan::of(scenario, &geometry);
        // A formation's starts; one vehicle flies from the scenario's start
        // unless `[formation] starts` gives its own.
        let starts = match (&plan, &scenario.formation) {
            (Some(_), Some(spec)) => spec.starts_in(scenario, target0.position),
            (None, Some(spec)) if !spec.starts.is_empty() => spec.starts.clone(),
            _ => vec![super::formation::Pose {
                position: v.start,
                heading_rad: v.start_heading_rad,
            }],
        };
        let n_laws = laws.len();
        let mut flights = Vec::with_capacity(n_laws * starts.len());
        for (i, law) in laws.into_iter().enumerate() {
            let law: Arc<dyn GuidanceLaw> = Arc::from(law);
            let mut s = setup.clone();
            s.reports_fallback = law.reports_exact_fallback(&config);
            for (j, start) in starts.iter().enumerate() {
                // The scenario's own start keeps its η (`path.eta0`); the
                // others start from their closest path point.
                let eta = law
                    .start_eta(&config, &target0, start.position)
                    .map(|eta| scenario.path.eta0.filter(|_| j == 0).unwrap_or(eta));
                flights.push(Flight {
                    id: FlightId { law: i, vehicle: j },
                    law: Arc::clone(&law),
                    vehicle: Vehicle {
                        position: start.position,
                        heading: crate::field::wrap_angle(start.heading_rad),
                    },
                    last: None,
                    metrics: MetricsAccumulator::new(s.clone()),
                    series: None,
                    eta,
                    own: plan.as_ref().map(|p| {
                        Box::new(OwnConstants {
                            config: config.clone(),
                            speed: v.speed,
                            command: Correction {
                                correction: 0.0,
                                radius: p.radius,
                                speed: p.speed,
                            },
                        })
                    }),
                });
            }
        }
        let formations = plan.map(|plan| Formations {
            laws: (0..n_laws)
                .map(|_| LawFormation {
                    coordinator: Coordinator::new(&plan),
                    accumulator: FormationAccumulator::new(
                        plan.vehicles,
                        setup.orbit_steps,
                        setup.steady_start_k,
                        scenario.dt_s,
                    ),
                    series: None,
                    phases: vec![0.0; plan.vehicles],
                    phases_at: None,
                    positions: vec![DVec2::ZERO; plan.vehicles],
                })
                .collect(),
            plan,
        });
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
            formations,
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
        if let Some(fm) = &mut self.formations {
            let len = cap * stride(&fm.plan);
            for law in &mut fm.laws {
                law.series.get_or_insert_with(|| Vec::with_capacity(len));
            }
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

    /// The vehicles, law-major: law 0's N vehicles, then law 1's, …
    pub fn flights(&self) -> &[Flight] {
        &self.flights
    }

    /// How many vehicles fly each law (1 without a formation).
    pub fn vehicles_per_law(&self) -> usize {
        self.formations.as_ref().map_or(1, |f| f.plan.vehicles)
    }

    /// How many laws fly (each by [`World::vehicles_per_law`] vehicles).
    pub fn law_count(&self) -> usize {
        self.flights.len() / self.vehicles_per_law()
    }

    /// The vehicles of law `law`.
    pub fn law_flights(&self, law: usize) -> &[Flight] {
        let n = self.vehicles_per_law();
        self.flights.get(law * n..(law + 1) * n).unwrap_or(&[])
    }

    /// The formation's plan (links, edges, limits); `None` without one.
    pub fn formation_plan(&self) -> Option<&Plan> {
        self.formations.as_ref().map(|f| &f.plan)
    }

    /// The formation's edges `(i, j, σ_ij)`, each once (empty without one).
    pub fn formation_edges(&self) -> &[super::formation::PhaseLink] {
        self.formations.as_ref().map_or(&[], |f| &f.plan.edges)
    }

    /// The radio of law `law`'s formation (news on each link).
    pub fn formation_radio(&self, law: usize) -> Option<&Coordinator> {
        self.formations
            .as_ref()?
            .laws
            .get(law)
            .map(|l| &l.coordinator)
    }

    /// Law `law`'s true phase error `e_ij` (radians) on each edge, in
    /// [`World::formation_edges`] order, against the true target after the
    /// last step (`None` without a formation or before the first step).
    pub fn formation_phase_errors(&self, law: usize) -> Option<Vec<f64>> {
        let fm = self.formations.as_ref()?;
        let l = fm.laws.get(law).filter(|l| l.phases_at.is_some())?;
        Some(
            fm.plan
                .edges
                .iter()
                .map(|e| super::formation::edge_error(&l.phases, e))
                .collect(),
        )
    }

    /// Law `law`'s formation metrics so far, with each vehicle's (`None`
    /// without a formation).
    pub fn formation_metrics(&self, law: usize) -> Option<FormationMetrics> {
        let fm = self.formations.as_ref()?;
        let vehicles = self.law_flights(law).iter().map(Flight::metrics).collect();
        Some(fm.laws.get(law)?.accumulator.report(&fm.plan, vehicles))
    }

    /// Law `law`'s recorded formation rows, one per step (empty unless
    /// recording was on and the world has a formation).
    pub fn formation_series(&self, law: usize) -> Vec<FormationRow<'_>> {
        let Some(fm) = &self.formations else {
            return Vec::new();
        };
        let stride = stride(&fm.plan);
        let split = 4 * fm.plan.vehicles;
        fm.laws
            .get(law)
            .and_then(|l| l.series.as_ref())
            .map(|s| {
                s.chunks_exact(stride)
                    .map(|row| FormationRow {
                        vehicles: &row[..split],
                        edges: &row[split..],
                    })
                    .collect()
            })
            .unwrap_or_default()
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
        let k = self.k;
        self.k += 1;
        self.target = self.track.state_at(self.k as f64 * dt);
        let setup = StepSetup::new(&self.config, &self.geometry, &self.scenario, self.wind);
        let estimated = self.estimator.is_some();
        // The laws are independent: one after another, each law's vehicles
        // (a formation's all together) take their step.
        match &mut self.formations {
            Some(Formations { plan, laws }) => {
                for (group, law) in self.flights.chunks_exact_mut(plan.vehicles).zip(laws) {
                    let formation = Some((&*plan, law));
                    step_group(
                        group,
                        formation,
                        &setup,
                        k,
                        &target_before,
                        estimated,
                        &self.target,
                    );
                }
            }
            None => {
                for group in self.flights.chunks_mut(1) {
                    step_group(
                        group,
                        None,
                        &setup,
                        k,
                        &target_before,
                        estimated,
                        &self.target,
                    );
                }
            }
        }
    }

    /// Flies the rest of the scenario with its lanes on up to `threads`
    /// threads (0 counts as 1; more than the lanes count as the lanes). A
    /// lane is one vehicle, or in a formation (maths §12) one law's N
    /// vehicles, which hear each other every step and so fly together; the
    /// laws share nothing in flight (every law's radio draws the same
    /// losses from the plan's seed). A thread flies a chunk of
    /// [`PARALLEL_CHUNK`] vehicle-steps of one lane at a time (a formation's
    /// lane a chunk of `PARALLEL_CHUNK / N` steps), taking the lane
    /// furthest behind that no other thread is flying, so no thread waits
    /// while there is work and the lanes stay within a chunk or two of
    /// each other. The calling thread is one of them; it calls `progress`
    /// with the steps every lane has done and `t_k`.
    ///
    /// When `interrupt` is set, no lane goes past the furthest one's
    /// current chunk: those behind catch up, and every vehicle stops at the
    /// same step `k` ([`World::step_index`]). Every number is then
    /// bit-identical to `k` calls of [`World::step`], whatever `threads` is.
    /// Each lane has its own copy of the target estimator, which draws
    /// what the shared one draws in [`World::step`].
    pub fn run_parallel(
        &mut self,
        threads: usize,
        interrupt: &AtomicBool,
        progress: &mut dyn FnMut(u64, f64),
    ) -> RunEnd {
        self.run_parallel_chunked(threads, PARALLEL_CHUNK, interrupt, progress)
    }

    /// [`World::run_parallel`] with chunks of `chunk_steps` vehicle-steps
    /// (a formation lane's chunk is `chunk_steps / N` steps, at least 1):
    /// smaller chunks answer the interrupt and report progress sooner,
    /// larger ones take the lock less often. The numbers do not depend on
    /// it.
    pub fn run_parallel_chunked(
        &mut self,
        threads: usize,
        chunk_steps: u64,
        interrupt: &AtomicBool,
        progress: &mut dyn FnMut(u64, f64),
    ) -> RunEnd {
        let chunk_steps = chunk_steps.max(1);
        let per_lane = self.vehicles_per_law().max(1);
        let workers = threads.clamp(1, (self.flights.len() / per_lane).max(1));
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
            let (plan, mut formations) = match &mut self.formations {
                Some(fm) => (Some(&fm.plan), fm.laws.iter_mut().map(Some).collect()),
                None => (None, Vec::new()),
            };
            formations.resize_with(self.flights.len() / per_lane, || None);
            let lane_chunk = (chunk_steps / per_lane as u64).max(1);
            let lanes = Mutex::new(Lanes {
                lanes: self
                    .flights
                    .chunks_mut(per_lane)
                    .zip(formations)
                    .map(|(flights, formation)| Lane {
                        idle: Some(Crew {
                            flights,
                            formation,
                            estimator: self.estimator.clone(),
                        }),
                        chunk_steps: lane_chunk,
                        committed: self.k,
                        done: self.k,
                    })
                    .collect(),
                stop_at: self.n,
                stopped: false,
            });
            let pool = Pool {
                setup: StepSetup::new(&self.config, &self.geometry, &self.scenario, self.wind),
                plan,
                track: &self.track,
                lanes,
                interrupt,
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
                .and_then(|c| c.estimator);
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

    /// Each law's metrics so far, in the scenario's order: its vehicle's,
    /// or in a formation its vehicle 0's (every vehicle's are in
    /// [`World::formation_metrics`]).
    pub fn metrics(&self) -> Vec<LawMetrics> {
        let n = self.vehicles_per_law();
        self.flights
            .iter()
            .step_by(n)
            .map(Flight::metrics)
            .collect()
    }
}

/// Step `k` → `k + 1` of one law's vehicles (maths §5.2): with a
/// formation, its radio heard at `t_k` with each vehicle's phase as the
/// guidance sees the target (`target_before`; `estimated`: the estimator's,
/// not the truth), then each vehicle's step, then the true phases against
/// the true target at `t_{k+1}` (`target_now`) into its metrics (and
/// series). [`World::step`] and the threads of [`World::run_parallel`] both
/// fly through here, so their numbers are the same by construction.
fn step_group(
    group: &mut [Flight],
    formation: Option<(&Plan, &mut LawFormation)>,
    setup: &StepSetup<'_>,
    k: u64,
    target_before: &TargetState,
    estimated: bool,
    target_now: &TargetState,
) {
    let t = (k + 1) as f64 * setup.dt_s;
    match formation {
        None => {
            for f in group {
                f.step(setup, target_before, target_now, t);
            }
        }
        Some((plan, law)) => {
            // Without an estimator the guidance's target is the true one
            // the last step measured the phases against: the same numbers.
            let measured = !estimated && law.phases_at == Some(k);
            coordinate(
                plan,
                law,
                group,
                setup.geometry,
                (!measured).then_some(target_before),
                k as f64 * setup.dt_s,
            );
            for f in group.iter_mut() {
                f.step(setup, target_before, target_now, t);
            }
            measure(plan, law, group, setup.geometry, target_now);
            law.phases_at = Some(k + 1);
        }
    }
}

/// Before a step: one law's formation hears its radio at `t`, with each
/// vehicle's phase as the guidance sees the target (`target`; `None`: the
/// phases at hand are those), and sets what each vehicle flies (maths §12).
fn coordinate(
    plan: &Plan,
    law: &mut LawFormation,
    group: &mut [Flight],
    geometry: &PathGeometry,
    target: Option<&TargetState>,
    t: f64,
) {
    if let Some(target) = target {
        for (phase, f) in law.phases.iter_mut().zip(group.iter()) {
            *phase = plan.phase(geometry, f.vehicle.position - target.position);
        }
    }
    law.coordinator.update(plan, t, &law.phases);
    for (f, c) in group.iter_mut().zip(law.coordinator.commands()) {
        if let Some(own) = &mut f.own {
            own.command = *c;
            own.speed = c.speed;
            own.config.vehicle_speed = c.speed;
            if plan.method == super::formation::Method::Radius {
                own.config.guidance.standoff_radius = Some(c.radius);
            }
        }
    }
}

/// After a step: one law's formation's true phases against the true
/// target, into its metrics (and series).
fn measure(
    plan: &Plan,
    law: &mut LawFormation,
    group: &[Flight],
    geometry: &PathGeometry,
    target: &TargetState,
) {
    for ((phase, pos), f) in law.phases.iter_mut().zip(&mut law.positions).zip(group) {
        *pos = f.vehicle.position;
        *phase = plan.phase(geometry, f.vehicle.position - target.position);
    }
    law.accumulator.push(plan, &law.phases, &law.positions);
    if let Some(rows) = &mut law.series {
        for (f, &phase) in group.iter().zip(law.phases.iter()) {
            let c = f.formation_command().unwrap_or(Correction {
                correction: 0.0,
                radius: plan.radius,
                speed: plan.speed,
            });
            rows.extend_from_slice(&[phase, c.correction, c.radius, c.speed]);
        }
        rows.extend(
            plan.edges
                .iter()
                .map(|e| super::formation::edge_error(&law.phases, e)),
        );
    }
}
