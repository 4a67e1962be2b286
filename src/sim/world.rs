//! The world: one vehicle per law, all flying the same scenario side by side,
//! stepped in the order of maths §5.2.

use glam::DVec2;

use crate::field::{BuiltinLaw, FieldConfig, GuidanceLaw, TargetState};

use super::estimate::Estimator;
use super::metrics::{LawMetrics, MetricsAccumulator, MetricsSetup, StepSample};
use super::scenario::Scenario;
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
            .enumerate()
            .map(|(i, law)| {
                let mut s = setup.clone();
                s.reports_fallback = law.reports_exact_fallback(&config);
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
        let cap = (self.n - self.k.min(self.n)) as usize;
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

    /// One step of `dt` for every vehicle (maths §5.2). Can step past the
    /// scenario's duration (the app's "continue").
    pub fn step(&mut self) {
        let dt = self.scenario.dt_s;
        let v = self.scenario.vehicle;
        // What the guidance sees: the truth, or the sensor's estimate of it.
        let target_before = match &mut self.estimator {
            Some(e) => e.estimate(&self.track, self.k as f64 * dt),
            None => self.target,
        };
        self.k += 1;
        let t = self.k as f64 * dt;
        self.target = self.track.state_at(t);
        let r = self.scenario.guidance.standoff_radius;
        for f in &mut self.flights {
            // 1. The command from the field at p, target at t_{k−1}.
            let p0 = f.vehicle.position;
            let (total, law_sample) = self.config.total(f.law.as_ref(), &target_before, p0);
            let command = (total != DVec2::ZERO).then(|| total.y.atan2(total.x));
            // 2–3. Turn, then move.
            let turn = f.vehicle.step(
                command,
                v.heading_mode,
                v.speed,
                v.turn_rate_max_rad_s,
                self.wind,
                dt,
            );
            // 4. The target is at t_k: sample.
            let p = f.vehicle.position;
            let sample = Sample {
                t,
                position: p,
                heading: f.vehicle.heading,
                turn_rate: turn.increment / dt,
                commanded_heading: command,
                target: self.target.position,
                radial_error: (p - self.target.position).length() - r,
                saturated: turn.saturated,
            };
            f.metrics.push(&StepSample {
                error: sample.radial_error,
                turn_rate: sample.turn_rate,
                saturated: turn.saturated,
                position: p,
                step_length: (p - p0).length(),
                exact_fallback: law_sample.exact_fallback,
            });
            if let Some(series) = &mut f.series {
                series.push(sample);
            }
            f.last = Some(sample);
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
