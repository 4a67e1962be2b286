//! The app's state, in two kinds: what is saved between runs
//! ([`Settings`], serde) and what lives only while the app runs
//! ([`Flying`]: the world, trails and plot history, all bounded).

use crate::choice::Choice as _;
use std::collections::VecDeque;
use std::sync::Arc;

use glam::DVec2;
use serde::{Deserialize, Serialize};

use crate::field::{BuiltinLaw, FieldConfig, GuidanceLaw, LawKind, LawSample, Part, TargetState};
use crate::sim::{Scenario, Warning, World, feasibility_warnings};

pub use crate::picture::ColorScale;

/// View settings, saved between runs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ViewSettings {
    /// World point at the view's centre (relative to the target when
    /// following it).
    pub center: [f64; 2],
    /// Zoom, screen points per world unit.
    pub points_per_unit: f64,
    /// Keep the target at the same place on screen.
    pub follow_target: bool,
    /// Which law the quiver shows, by name: a flown law (a researcher's own
    /// too) or a built-in one ([`quiver_law`]).
    pub quiver_law: String,
    /// Which part of it.
    pub quiver_part: Part,
    /// Unit-length arrows (direction only) or arrows scaled by magnitude.
    pub unit_arrows: bool,
    /// Arrows per side of the quiver grid.
    pub grid_density: u32,
    /// Colour scale of the quiver.
    pub color_scale: ColorScale,
    /// Simulation speed, × real time.
    pub sim_speed: f64,
    /// The basin overlay's settings.
    pub basin: super::basin_overlay::BasinSettings,
    /// Mark the singular points of the quiver's field.
    pub singular: bool,
    /// The ghost flights' settings.
    pub ghosts: super::ghost_overlay::GhostSettings,
}

impl Default for ViewSettings {
    fn default() -> Self {
        Self {
            center: [0.0, 0.0],
            points_per_unit: 12.0,
            follow_target: false,
            quiver_law: LawKind::GvfNormalized.name().to_owned(),
            quiver_part: Part::Total,
            unit_arrows: true,
            grid_density: 40,
            color_scale: ColorScale::Log,
            sim_speed: 1.0,
            basin: Default::default(),
            singular: false,
            ghosts: Default::default(),
        }
    }
}

/// Arrows per side of the quiver: the slider's range.
pub const GRID_DENSITY_RANGE: std::ops::RangeInclusive<u32> = 8..=128;
/// Simulation speed: the slider's range (× real time).
pub const SIM_SPEED_RANGE: std::ops::RangeInclusive<f64> = 0.1..=100.0;
/// Zoom limits, screen points per world unit.
pub const ZOOM_RANGE: std::ops::RangeInclusive<f64> = 0.05..=2000.0;

/// Everything saved between runs.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Settings {
    /// Where the last scenario came from (a path or a preset name).
    pub last_source: Option<String>,
    /// The last scenario as edited, in the file format.
    pub last_scenario_toml: Option<String>,
    /// The view.
    pub view: ViewSettings,
}

/// Running, paused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RunMode {
    /// Steps as real time passes, × the simulation speed.
    Running,
    /// No steps unless asked for one.
    Paused,
}

/// A bounded ring buffer of points.
#[derive(Clone, Debug)]
pub struct Trail {
    points: VecDeque<DVec2>,
    cap: usize,
}

impl Trail {
    /// An empty trail holding at most `cap` points.
    pub fn new(cap: usize) -> Self {
        Self {
            points: VecDeque::with_capacity(cap),
            cap,
        }
    }

    /// Appends, dropping the oldest when full.
    pub fn push(&mut self, p: DVec2) {
        if self.points.len() == self.cap {
            self.points.pop_front();
        }
        self.points.push_back(p);
    }

    /// The points, oldest first.
    pub fn points(&self) -> &VecDeque<DVec2> {
        &self.points
    }

    /// The most points kept.
    pub fn capacity(&self) -> usize {
        self.cap
    }
}

/// A bounded time series for the plot: when full it halves its resolution
/// (keeps every other point and then records every other step), so it always
/// covers the whole flight in at most `cap` points.
#[derive(Clone, Debug)]
pub struct History {
    points: Vec<[f64; 2]>,
    stride: u64,
    seen: u64,
    cap: usize,
}

impl History {
    /// An empty series of at most `cap` points (`cap ≥ 2`).
    pub fn new(cap: usize) -> Self {
        Self {
            points: Vec::with_capacity(cap),
            stride: 1,
            seen: 0,
            cap: cap.max(2),
        }
    }

    /// Offers one sample; it is kept if it falls on the current stride.
    pub fn push(&mut self, t: f64, y: f64) {
        let keep = self.seen.is_multiple_of(self.stride);
        self.seen += 1;
        if !keep {
            return;
        }
        if self.points.len() == self.cap {
            let mut i = 0;
            self.points.retain(|_| {
                i += 1;
                i % 2 == 1
            });
            self.stride *= 2;
            if !(self.seen - 1).is_multiple_of(self.stride) {
                return;
            }
        }
        self.points.push([t, y]);
    }

    /// The kept points, in time order.
    pub fn points(&self) -> &[[f64; 2]] {
        &self.points
    }

    /// The most points kept.
    pub fn capacity(&self) -> usize {
        self.cap
    }
}

/// Laws of one's own the app flies beside the scenario's built-in ones
/// (a researcher's [`GuidanceLaw`], as `examples/custom_law.rs` writes
/// one), shared by every rebuilt world.
#[derive(Clone, Default)]
pub struct CustomLaws(pub Vec<Arc<dyn GuidanceLaw>>);

impl std::fmt::Debug for CustomLaws {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_list()
            .entries(self.0.iter().map(|l| l.name()))
            .finish()
    }
}

/// One of the [`CustomLaws`] as a world's own law.
struct Shared(Arc<dyn GuidanceLaw>);

impl GuidanceLaw for Shared {
    fn name(&self) -> &str {
        self.0.name()
    }
    fn law_vector(&self, config: &FieldConfig, target: &TargetState, p: DVec2) -> LawSample {
        self.0.law_vector(config, target, p)
    }
    fn reports_exact_fallback(&self, config: &FieldConfig) -> bool {
        self.0.reports_exact_fallback(config)
    }
    fn builtin(&self) -> Option<LawKind> {
        self.0.builtin()
    }
    fn has_part(&self, part: Part) -> bool {
        self.0.has_part(part)
    }
}

/// The law a quiver named `name` shows: the flown law of that name (a
/// researcher's own too), else the built-in law of that name, else
/// gvf-normalized.
pub fn quiver_law<'a>(world: &'a World, name: &str) -> &'a dyn GuidanceLaw {
    world
        .flights()
        .iter()
        .map(|f| f.law())
        .find(|l| l.name() == name)
        .or_else(|| LawKind::from_name(name).map(LawKind::law))
        .unwrap_or_else(|| LawKind::GvfNormalized.law())
}

/// The part a quiver shows of `law`: `part` where the law has it, else
/// the total field.
pub fn quiver_part(law: &dyn GuidanceLaw, part: Part) -> Part {
    if law.has_part(part) {
        part
    } else {
        Part::Total
    }
}

/// What the quiver's law picker offers: the flown laws in the world's
/// order, then the built-in laws that are not flown.
pub fn quiver_law_names(world: &World) -> Vec<String> {
    let mut names: Vec<String> = Vec::new();
    let flown = world.flights().iter().map(|f| f.name().to_owned());
    let builtin = LawKind::ALL.iter().map(|l| l.name().to_owned());
    for n in flown.chain(builtin) {
        if !names.contains(&n) {
            names.push(n);
        }
    }
    names
}

/// Points kept per trail.
pub const TRAIL_CAP: usize = 4000;
/// Points kept per plotted series.
pub const HISTORY_CAP: usize = 4096;
/// A parameter change re-flies the edited scenario up to the current step,
/// but never more than this many steps (beyond it the flight restarts).
pub const REPLAY_MAX_STEPS: u64 = 20_000;

/// The most edges of one law whose phase errors are plotted one by one;
/// a larger formation plots its law's largest `|e_ij|` instead.
pub const PHASE_PLOT_EDGES: usize = 16;

/// One law's phase errors as plotted, degrees: each edge's
/// ([`PhaseSeries::Edges`], [`crate::sim::World::formation_edges`] order),
/// or the largest `|e_ij|` of many edges.
#[derive(Clone, Debug)]
pub enum PhaseSeries {
    /// One history per edge.
    Edges(Vec<History>),
    /// The largest `|e_ij|` over the law's edges.
    Largest(History),
}

impl PhaseSeries {
    fn new(edges: usize) -> Self {
        if edges <= PHASE_PLOT_EDGES {
            Self::Edges((0..edges).map(|_| History::new(HISTORY_CAP)).collect())
        } else {
            Self::Largest(History::new(HISTORY_CAP))
        }
    }

    fn push(&mut self, t: f64, errors_rad: &[f64]) {
        match self {
            Self::Edges(h) => {
                for (h, e) in h.iter_mut().zip(errors_rad) {
                    h.push(t, e.to_degrees());
                }
            }
            Self::Largest(h) => {
                let m = errors_rad.iter().fold(0.0f64, |m, e| m.max(e.abs()));
                h.push(t, m.to_degrees());
            }
        }
    }
}

/// The flight in progress and what is drawn of its past.
pub struct Flying {
    /// The world.
    pub world: World,
    /// One trail per flight, in the world's order.
    pub trails: Vec<Trail>,
    /// The target's trail.
    pub target_trail: Trail,
    /// One error history per flight, in the world's order.
    pub history: Vec<History>,
    /// In a formation, each law's phase errors (empty without one).
    pub phase_history: Vec<PhaseSeries>,
    /// The scenario's feasibility warnings.
    pub warnings: Vec<Warning>,
}

impl Flying {
    /// A fresh flight of `scenario`'s laws and then the `custom` ones,
    /// re-flown up to `replay_to` steps (capped at [`REPLAY_MAX_STEPS`]) so
    /// that a parameter change keeps the clock.
    pub fn new(scenario: &Scenario, custom: &CustomLaws, replay_to: u64) -> Self {
        let laws = scenario
            .laws
            .iter()
            .map(|&k| Box::new(BuiltinLaw(k)) as Box<dyn GuidanceLaw>)
            .chain(
                custom
                    .0
                    .iter()
                    .map(|l| Box::new(Shared(Arc::clone(l))) as Box<dyn GuidanceLaw>),
            )
            .collect();
        let world = World::with_laws(scenario, laws);
        let n = world.flights().len();
        let mut target_trail = Trail::new(TRAIL_CAP);
        target_trail.push(world.target().position);
        let mut trails: Vec<Trail> = (0..n).map(|_| Trail::new(TRAIL_CAP)).collect();
        for (t, f) in trails.iter_mut().zip(world.flights()) {
            t.push(f.vehicle.position);
        }
        let phase_history = if world.vehicles_per_law() > 1 {
            let edges = world.formation_edges().len();
            (0..world.law_count())
                .map(|_| PhaseSeries::new(edges))
                .collect()
        } else {
            Vec::new()
        };
        let mut me = Self {
            phase_history,
            world,
            trails,
            target_trail,
            history: (0..n).map(|_| History::new(HISTORY_CAP)).collect(),
            warnings: feasibility_warnings(scenario),
        };
        let replay = if replay_to > REPLAY_MAX_STEPS {
            0
        } else {
            replay_to
        };
        for _ in 0..replay {
            me.step();
        }
        me
    }

    /// One fixed step, recorded in the trails and the history.
    pub fn step(&mut self) {
        self.world.step();
        self.target_trail.push(self.world.target().position);
        for ((f, trail), hist) in self
            .world
            .flights()
            .iter()
            .zip(&mut self.trails)
            .zip(&mut self.history)
        {
            trail.push(f.vehicle.position);
            if let Some(s) = f.last {
                hist.push(s.t, s.radial_error);
            }
        }
        let t = self.world.time();
        for (law, series) in self.phase_history.iter_mut().enumerate() {
            if let Some(e) = self.world.formation_phase_errors(law) {
                series.push(t, &e);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn history_stays_bounded_and_ordered() {
        let mut h = History::new(16);
        for k in 0..1000 {
            h.push(k as f64, 0.0);
        }
        assert!(h.points().len() <= 16);
        assert!(h.points().windows(2).all(|w| w[0][0] < w[1][0]));
        assert_eq!(h.points()[0][0], 0.0);
        assert!(h.points().last().map_or(0.0, |p| p[0]) > 900.0);
    }

    #[test]
    fn trail_drops_oldest() {
        let mut t = Trail::new(3);
        for k in 0..5 {
            t.push(DVec2::splat(k as f64));
        }
        assert_eq!(t.points().len(), 3);
        assert_eq!(t.points()[0], DVec2::splat(2.0));
    }
}
