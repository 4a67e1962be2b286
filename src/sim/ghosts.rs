//! Ghost flights: many turn-limited vehicles of one law, seeded at random
//! over a rectangle, flown step by step beside the world on its clock, each
//! keeping a short trail (what the app draws as fading lines).
//!
//! They fly the batch evaluator's step (maths §11.1): the command is the
//! total field of Eq. 22 (the law's vector normalized plus the obstacles'
//! repulsion), the heading a unit vector turned by the fixed rotation of
//! `±ω_max dt` ([`super::batch`]), then the move with the wind. On the
//! circle the built-in laws run in `f32` through the field's generic code;
//! elsewhere (other paths, gvf-parametric with each point's closest-path
//! `η` as its pictures take it, a researcher's own law) the field is taken
//! point by point in `f64` ([`FieldConfig::part`]), the step in `f32`. Ghosts carry no
//! metrics and no verdicts: they show where the field takes vehicles.

use std::sync::Arc;

use glam::DVec2;
use rayon::prelude::*;

use crate::field::{FieldConfig, GuidanceLaw, LawKind, Part, TargetState, V2};

use super::batch::{StepConstants, turn_bang_bang, turn_rate_limited};
use super::estimate::SplitMix64;
use super::scenario::Scenario;
use super::vehicle::HeadingMode;

/// The most ghosts.
pub const MAX_GHOSTS: usize = 10_000;
/// Points kept per trail (its newest first): `TRAIL_POINTS − 1` segments.
pub const TRAIL_POINTS: usize = 9;
/// Simulated seconds between two trail points.
pub const TRAIL_SPACING_S: f64 = 0.1;

/// The law ghosts fly.
#[derive(Clone)]
pub enum GhostLaw {
    /// A built-in law.
    Builtin(LawKind),
    /// A researcher's own.
    Custom(Arc<dyn GuidanceLaw>),
}

impl GhostLaw {
    fn as_dyn(&self) -> &dyn GuidanceLaw {
        match self {
            Self::Builtin(k) => k.law(),
            Self::Custom(l) => l.as_ref(),
        }
    }
}

/// Ghosts per chunk of the structure of arrays (the batch evaluator's
/// chunk: the loops over it vectorize).
const LANES: usize = 256;

/// One chunk of ghosts, as a structure of arrays (lanes past the last
/// ghost fly copies of it and are never read).
#[derive(Clone)]
struct Lanes {
    x: [f32; LANES],
    y: [f32; LANES],
    hx: [f32; LANES],
    hy: [f32; LANES],
    tx: [f32; LANES],
    ty: [f32; LANES],
}

/// One step of a chunk: every lane's command from `law`, then the turn
/// and the move (two passes, each of which vectorizes).
#[inline(always)]
fn lanes_body<L: Fn(V2<f32>) -> V2<f32>, const RATE_LIMITED: bool>(
    l: &mut Lanes,
    law: &L,
    k: &StepConstants<f32>,
) {
    for i in 0..LANES {
        let t = law(V2::new(l.x[i], l.y[i]));
        l.tx[i] = t.x;
        l.ty[i] = t.y;
    }
    for i in 0..LANES {
        let t = V2::new(l.tx[i], l.ty[i]);
        let (nx, ny) = if RATE_LIMITED {
            turn_rate_limited(l.hx[i], l.hy[i], t, k)
        } else {
            turn_bang_bang(l.hx[i], l.hy[i], t, k)
        };
        l.hx[i] = nx;
        l.hy[i] = ny;
        l.x[i] += k.speed_dt * nx + k.wx;
        l.y[i] += k.speed_dt * ny + k.wy;
    }
}

#[inline(never)]
fn lanes_step<L: Fn(V2<f32>) -> V2<f32>, const RATE_LIMITED: bool>(
    l: &mut Lanes,
    law: &L,
    k: &StepConstants<f32>,
) {
    lanes_body::<L, RATE_LIMITED>(l, law, k);
}

/// [`lanes_body`] compiled for AVX2.
///
/// # Safety
/// The CPU must have AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline(never)]
unsafe fn lanes_step_avx2<L: Fn(V2<f32>) -> V2<f32>, const RATE_LIMITED: bool>(
    l: &mut Lanes,
    law: &L,
    k: &StepConstants<f32>,
) {
    lanes_body::<L, RATE_LIMITED>(l, law, k);
}

/// Steps every chunk with `law` (in parallel), through the AVX2 loop
/// where the CPU has it.
fn step_all<L: Fn(V2<f32>) -> V2<f32> + Sync>(
    lanes: &mut [Lanes],
    law: L,
    k: &StepConstants<f32>,
    rate_limited: bool,
) {
    #[cfg(target_arch = "x86_64")]
    let avx2 = std::arch::is_x86_feature_detected!("avx2");
    #[cfg(not(target_arch = "x86_64"))]
    let avx2 = false;
    lanes
        .par_iter_mut()
        .for_each(|l| match (rate_limited, avx2) {
            (false, false) => lanes_step::<L, false>(l, &law, k),
            (true, false) => lanes_step::<L, true>(l, &law, k),
            #[cfg(target_arch = "x86_64")]
            // SAFETY: `avx2` is true only where the CPU has AVX2.
            (false, true) => unsafe { lanes_step_avx2::<L, false>(l, &law, k) },
            #[cfg(target_arch = "x86_64")]
            // SAFETY: as above.
            (true, true) => unsafe { lanes_step_avx2::<L, true>(l, &law, k) },
            #[cfg(not(target_arch = "x86_64"))]
            _ => lanes_step::<L, false>(l, &law, k),
        });
}

/// The ghosts in flight.
pub struct Ghosts {
    law: GhostLaw,
    config: FieldConfig,
    fast: Option<LawKind>,
    k: StepConstants<f32>,
    rate_limited: bool,
    dt_s: f64,
    n: usize,
    lanes: Vec<Lanes>,
    /// `trail[j * n + i]`: ghost `i`'s `j`-th trail point, `j = 0` the
    /// newest (a ring: see `head`).
    trail: Vec<[f32; 2]>,
    /// The ring's slot of the newest point.
    head: usize,
    /// Trail points recorded so far (at most [`TRAIL_POINTS`]).
    filled: usize,
    since_point_s: f64,
    seed: u64,
    steps: u64,
}

impl Ghosts {
    /// `count` ghosts (at most [`MAX_GHOSTS`]) of `law` in `scenario`,
    /// seeded from `seed` uniformly over `extent` (`[x0, x1, y0, y1]`)
    /// with uniform headings.
    pub fn new(
        scenario: &Scenario,
        law: GhostLaw,
        count: usize,
        extent: [f64; 4],
        seed: u64,
    ) -> Self {
        let n = count.min(MAX_GHOSTS);
        let mut rng = SplitMix64::new(seed);
        let [x0, x1, y0, y1] = extent;
        let chunks = n.div_ceil(LANES);
        let mut lanes = vec![
            Lanes {
                x: [0.0; LANES],
                y: [0.0; LANES],
                hx: [1.0; LANES],
                hy: [0.0; LANES],
                tx: [0.0; LANES],
                ty: [0.0; LANES],
            };
            chunks
        ];
        let mut last = (0.0, 0.0, 1.0, 0.0);
        for i in 0..chunks * LANES {
            if i < n {
                let (x, y) = (rng.uniform(x0, x1), rng.uniform(y0, y1));
                let a = rng.uniform(0.0, std::f64::consts::TAU);
                last = (x as f32, y as f32, a.cos() as f32, a.sin() as f32);
            }
            let l = &mut lanes[i / LANES];
            let j = i % LANES;
            (l.x[j], l.y[j], l.hx[j], l.hy[j]) = last;
        }
        let config = scenario.field_config();
        let v = scenario.vehicle;
        let dt = scenario.dt_s;
        let max_step = v.turn_rate_max_rad_s * dt;
        let wind = scenario.wind.vector();
        let k64 = StepConstants {
            sin_a: max_step.sin(),
            cos_a: max_step.cos(),
            speed_dt: v.speed * dt,
            wx: wind.x * dt,
            wy: wind.y * dt,
        };
        let k = StepConstants {
            sin_a: k64.sin_a as f32,
            cos_a: k64.cos_a as f32,
            speed_dt: k64.speed_dt as f32,
            wx: k64.wx as f32,
            wy: k64.wy as f32,
        };
        let fast = match &law {
            GhostLaw::Builtin(kind)
                if *kind != LawKind::GvfParametric && config.circle_radius().is_some() =>
            {
                Some(*kind)
            }
            _ => None,
        };
        let mut me = Self {
            law,
            config,
            fast,
            k,
            rate_limited: v.heading_mode == HeadingMode::RateLimited,
            dt_s: dt,
            trail: vec![[0.0; 2]; n * TRAIL_POINTS],
            n,
            lanes,
            head: 0,
            filled: 0,
            since_point_s: 0.0,
            seed,
            steps: 0,
        };
        me.record();
        me
    }

    /// How many ghosts fly.
    pub fn len(&self) -> usize {
        self.n
    }

    /// Whether none fly.
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// The seed they were scattered from.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// Steps flown.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// Ghost `i`'s position.
    pub fn position(&self, i: usize) -> DVec2 {
        let [x, y] = self.xy(i);
        DVec2::new(f64::from(x), f64::from(y))
    }

    fn xy(&self, i: usize) -> [f32; 2] {
        let l = &self.lanes[i / LANES];
        [l.x[i % LANES], l.y[i % LANES]]
    }

    /// One fixed step, the field taken at the target's state `target` (the
    /// world's, before its own step).
    pub fn step(&mut self, target: &TargetState) {
        let k = &self.k;
        let rl = self.rate_limited;
        let obstacles = &self.config.obstacles;
        match self.fast {
            Some(kind) => {
                let prepared = crate::field::law::Prepared::<f32>::new(&self.config, target);
                let f = &prepared;
                // As the batch evaluator: without obstacles the law's
                // vector itself (only its direction steers).
                match (kind, obstacles.is_empty()) {
                    (LawKind::GvfSum, true) => {
                        step_all(&mut self.lanes, |p| f.law(LawKind::GvfSum, p).0, k, rl)
                    }
                    (LawKind::GvfNormalized, true) => step_all(
                        &mut self.lanes,
                        |p| f.law(LawKind::GvfNormalized, p).0,
                        k,
                        rl,
                    ),
                    (LawKind::Lyapunov, true) => {
                        step_all(&mut self.lanes, |p| f.law(LawKind::Lyapunov, p).0, k, rl)
                    }
                    (kind, _) => step_all(
                        &mut self.lanes,
                        |p| f.eval(kind, Part::Total, obstacles, p),
                        k,
                        rl,
                    ),
                }
            }
            None => {
                let (cfg, law) = (&self.config, self.law.as_dyn());
                let law = |p: V2<f32>| {
                    let q = DVec2::new(f64::from(p.x), f64::from(p.y));
                    let t = cfg
                        .part(law, Part::Total, target, q)
                        .filter(|t| t.is_finite())
                        .unwrap_or(DVec2::ZERO);
                    V2::new(t.x as f32, t.y as f32)
                };
                step_all(&mut self.lanes, law, k, rl);
            }
        }
        self.steps += 1;
        self.since_point_s += self.dt_s;
        if self.since_point_s + 1e-9 >= TRAIL_SPACING_S {
            self.since_point_s = 0.0;
            self.record();
        }
    }

    /// Puts every ghost's position as its newest trail point.
    fn record(&mut self) {
        let n = self.n;
        self.head = (self.head + TRAIL_POINTS - 1) % TRAIL_POINTS;
        let (head, lanes) = (self.head, &self.lanes);
        let slot = &mut self.trail[head * n..(head + 1) * n];
        for (i, s) in slot.iter_mut().enumerate() {
            let l = &lanes[i / LANES];
            *s = [l.x[i % LANES], l.y[i % LANES]];
        }
        self.filled = (self.filled + 1).min(TRAIL_POINTS);
    }

    /// Segments per trail now: one from each ghost's position to its
    /// newest trail point, then one between each two points (at most
    /// [`TRAIL_POINTS`]).
    pub fn segment_count(&self) -> usize {
        self.filled
    }

    /// Trail segment `j` (newest first, `j <` [`Self::segment_count`]) of
    /// each of the first `limit` ghosts into `out`, two world points each:
    /// `j = 0` from the ghost's position to its newest trail point, then
    /// from trail point `j − 1` to `j`. `None` past the last.
    pub fn segments(&self, j: usize, limit: usize, out: &mut Vec<DVec2>) -> Option<()> {
        if j >= self.filled {
            return None;
        }
        let n = self.n;
        let m = limit.min(n);
        let slot = |j: usize| {
            let r = (self.head + j) % TRAIL_POINTS;
            &self.trail[r * n..r * n + m]
        };
        let p = |a: [f32; 2]| DVec2::new(f64::from(a[0]), f64::from(a[1]));
        out.clear();
        out.reserve(2 * m);
        let older = slot(j);
        if j == 0 {
            for (i, b) in older.iter().enumerate() {
                out.push(p(self.xy(i)));
                out.push(p(*b));
            }
        } else {
            for (a, b) in slot(j - 1).iter().zip(older) {
                out.push(p(*a));
                out.push(p(*b));
            }
        }
        Some(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn seed_pulse() -> Scenario {
        let text = include_str!("../../assets/scenarios/seed-pulse.toml");
        Scenario::from_toml_str(text, "seed-pulse", "test").expect("preset")
    }

    #[test]
    fn same_seed_same_ghosts_and_they_move_at_the_vehicle_speed() {
        let s = seed_pulse();
        let law = || GhostLaw::Builtin(LawKind::GvfNormalized);
        let a = Ghosts::new(&s, law(), 100, [-10.0, 10.0, -10.0, 10.0], 7);
        let b = Ghosts::new(&s, law(), 100, [-10.0, 10.0, -10.0, 10.0], 7);
        let c = Ghosts::new(&s, law(), 100, [-10.0, 10.0, -10.0, 10.0], 8);
        assert_eq!(a.position(3), b.position(3));
        assert_ne!(a.position(3), c.position(3));
        let mut a = a;
        let p0 = a.position(5);
        let t = TargetState::default();
        a.step(&t);
        let moved = (a.position(5) - p0).length();
        let want = s.vehicle.speed * s.dt_s;
        assert!(
            (moved - want).abs() < 1e-4 * want.max(1.0),
            "{moved} vs {want}"
        );
    }

    #[test]
    fn trails_fill_up_to_their_length() {
        let s = seed_pulse();
        let mut g = Ghosts::new(
            &s,
            GhostLaw::Builtin(LawKind::GvfSum),
            10,
            [-5.0, 5.0, -5.0, 5.0],
            1,
        );
        let mut out = Vec::new();
        assert_eq!(g.segment_count(), 1);
        assert!(g.segments(1, 10, &mut out).is_none());
        let t = TargetState::default();
        let steps = (TRAIL_SPACING_S / s.dt_s).ceil() as usize * (TRAIL_POINTS + 3);
        for _ in 0..steps {
            g.step(&t);
        }
        let mut n = 0;
        while g.segments(n, 10, &mut out).is_some() {
            assert_eq!(out.len(), 20);
            n += 1;
        }
        assert_eq!(n, TRAIL_POINTS);
        assert_eq!(g.segment_count(), TRAIL_POINTS);
    }
}
