//! What the metrics and the feasibility checks need of a path (maths
//! §10.7): the distance from a point by projection, the arclength position
//! of the projection, the length, the smallest radius of curvature and the
//! size.
//!
//! - The circle and the line in closed form (`|d| − r` to the bit).
//! - Parametric shapes (ellipse, gerono, lissajous, trefoil): a polyline of
//!   `f(w)` at uniform `w` gives the starting guess, refined on `f` itself
//!   (golden section on the squared distance, then Newton on
//!   `(f − q)·f′ = 0`); arclength by five-point Gauss–Legendre on each
//!   interval.
//! - Implicit-only shapes (superellipse, cassini, expression): the zero set
//!   is traced ([`super::trace`]), and a projection is refined by Newton's
//!   method on the exact conditions `φ(q) = 0`, `(q − p) × ∇φ(q) = 0` (with
//!   the exact Hessian); arclength sums chords lengthened by the curvature
//!   (`c (1 + κ²c²/24)`).

use glam::DVec2;

use super::index::{SegmentIndex, segment_foot};
use super::shapes::{Implicit, Param, hessian};
use super::trace::{self, Chain, newton_onto};
use super::{Path, Shape, ratio};

/// Why a path's geometry could not be built.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum GeometryError {
    /// A typed φ whose zero set was not found near the target.
    #[error(
        "φ = 0 was not found within 2^20 of the target (the expression's zero set is empty there)"
    )]
    NoZeroSet,
}

/// The projection of a point on the path.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Projection {
    /// The closest path point, relative to the target, world axes.
    pub foot: DVec2,
    /// The distance to it: signed by φ (positive outside) for the shapes
    /// with an implicit form, unsigned for lissajous and trefoil; for the
    /// circle exactly `|d| − r`.
    pub distance: f64,
    /// Arclength from the path's origin to the foot, in `[0, length)`;
    /// `None` for open paths.
    pub arclength: Option<f64>,
    /// The parameter `w` of `f(w)` at the foot, in `[0, period)`, for the
    /// shapes with a parametric form (the circle's is its angle).
    pub param: Option<f64>,
}

/// Gauss–Legendre, five points on [−1, 1].
const GL_X: [f64; 5] = [
    -0.906_179_845_938_664,
    -0.538_469_310_105_683_1,
    0.0,
    0.538_469_310_105_683_1,
    0.906_179_845_938_664,
];
const GL_W: [f64; 5] = [
    0.236_926_885_056_189_1,
    0.478_628_670_499_366_5,
    0.568_888_888_888_888_9,
    0.478_628_670_499_366_5,
    0.236_926_885_056_189_1,
];

/// Cells along the longer side of the box an implicit-only shape is traced
/// in.
const TRACE_RES: usize = 1024;

#[derive(Clone, Debug)]
struct Curve {
    chains: Vec<Vec<DVec2>>,
    /// Arclength at each vertex, from the path's origin (chains follow one
    /// another).
    s: Vec<Vec<f64>>,
    closed: Vec<bool>,
    index: SegmentIndex,
}

impl Curve {
    fn new(chains: Vec<Vec<DVec2>>, s: Vec<Vec<f64>>, closed: Vec<bool>) -> Self {
        let refs: Vec<&[DVec2]> = chains.iter().map(|c| c.as_slice()).collect();
        let index = SegmentIndex::new(&refs);
        Self {
            chains,
            s,
            closed,
            index,
        }
    }

    /// The nearest segment to `q`. The search starts from this thread's
    /// last answer (projections come in runs of nearby points: a flight's
    /// steps, a picture's pixels), which only bounds it sooner: the answer
    /// does not depend on it ([`SegmentIndex::nearest_from`]).
    fn nearest(&self, q: DVec2) -> Option<super::index::Nearest> {
        use std::cell::Cell;
        thread_local! {
            static LAST: Cell<Option<super::index::SegId>> = const { Cell::new(None) };
        }
        let refs: Vec<&[DVec2]> = self.chains.iter().map(|c| c.as_slice()).collect();
        let near = self.index.nearest_from(&refs, q, LAST.with(Cell::get));
        if let Some(n) = &near {
            LAST.with(|l| l.set(Some(n.id)));
        }
        near
    }

    fn bbox_side(&self) -> f64 {
        let mut lo = DVec2::splat(f64::INFINITY);
        let mut hi = DVec2::splat(f64::NEG_INFINITY);
        for p in self.chains.iter().flatten() {
            lo = lo.min(*p);
            hi = hi.max(*p);
        }
        (hi - lo).max_element()
    }
}

#[derive(Clone, Debug)]
enum Kind {
    Circle {
        r: f64,
    },
    Line {
        offset: f64,
    },
    Param {
        param: Param,
        /// Samples per period (the polyline has `n + 1` vertices).
        n: usize,
        curve: Curve,
    },
    Traced {
        curve: Curve,
        /// The typical vertex spacing.
        h: f64,
        /// `|κ|` at each vertex (0 near singular points of φ).
        kappa: Vec<Vec<f64>>,
        /// The largest Menger curvature of three consecutive vertices.
        turning: f64,
    },
}

/// A path's geometry, built once per path (tracing an implicit-only shape
/// costs a few milliseconds).
#[derive(Clone, Debug)]
pub struct PathGeometry {
    path: Path,
    kind: Kind,
    length: Option<f64>,
    size: Option<f64>,
    min_radius: Option<f64>,
}

/// `∫ |f′|` over `[w0, w1]` by five-point Gauss–Legendre.
fn gl_length(param: &Param, w0: f64, w1: f64) -> f64 {
    let (m, hw) = (0.5 * (w0 + w1), 0.5 * (w1 - w0));
    let mut acc = 0.0;
    for k in 0..5 {
        acc += GL_W[k] * param.eval(m + hw * GL_X[k]).1.length();
    }
    acc * hw
}

/// `|f′ × f″| / |f′|³`.
fn param_curvature(param: &Param, w: f64) -> f64 {
    let (_, d1, d2) = param.eval(w);
    let l = d1.length();
    (d1.perp_dot(d2)).abs() / (l * l * l)
}

/// The signed curvature of `φ = 0` at a point, from `∇φ` and the Hessian:
/// `(φy² φxx − 2 φx φy φxy + φx² φyy) / |∇φ|³`.
fn implicit_curvature(g: DVec2, h: [f64; 3]) -> f64 {
    let l = g.length();
    (g.y * g.y * h[0] - 2.0 * g.x * g.y * h[1] + g.x * g.x * h[2]) / (l * l * l)
}

/// The point of `φ = 0` near `q0` where x' (`axis = 0`) or y' (`axis = 1`)
/// is extreme: Newton's method on `φ = 0` and `∂φ/∂y' = 0` (resp.
/// `∂φ/∂x' = 0`); `None` when it does not converge within a few cells.
fn refine_extreme(shape: &Shape, q0: DVec2, axis: usize, h: f64) -> Option<DVec2> {
    let mut q = q0;
    for _ in 0..32 {
        let (phi, g, hs) = hessian(shape, q.x, q.y)?;
        let (f2, j21, j22) = if axis == 0 {
            (g.y, hs[1], hs[2])
        } else {
            (g.x, hs[0], hs[1])
        };
        let det = g.x * j22 - g.y * j21;
        if !(det.is_finite() && det != 0.0) {
            return None;
        }
        let step = DVec2::new(
            -(j22 * phi - g.y * f2) / det,
            -(-j21 * phi + g.x * f2) / det,
        );
        if !step.is_finite() || step.length() > 4.0 * h {
            return None;
        }
        q += step;
        if step.length() <= 1e-15 * (1.0 + q.length()) {
            return ((q - q0).length() <= 4.0 * h).then_some(q);
        }
    }
    None
}

/// Newton's method on `φ(f) = 0`, `(f − q) × ∇φ(f) = 0` (the closest point
/// conditions) from `f0`, steps at most `step_max` long, with the exact
/// Hessian; returns the point and whether the last step was within `tol`.
fn lagrange_newton(shape: &Shape, q: DVec2, f0: DVec2, step_max: f64, tol: f64) -> (DVec2, bool) {
    let mut f = f0;
    for _ in 0..24 {
        let Some((phi, g, hs)) = hessian(shape, f.x, f.y) else {
            break;
        };
        let r = f - q;
        let f2 = r.x * g.y - r.y * g.x;
        // Jacobian rows: ∇φ, and ∂/∂f of (f − q) × ∇φ.
        let (j11, j12) = (g.x, g.y);
        let j21 = g.y + r.x * hs[1] - r.y * hs[0];
        let j22 = -g.x + r.x * hs[2] - r.y * hs[1];
        let det = j11 * j22 - j12 * j21;
        if !(det.is_finite() && det != 0.0) {
            break;
        }
        let mut step = DVec2::new(
            -(j22 * phi - j12 * f2) / det,
            -(-j21 * phi + j11 * f2) / det,
        );
        if !step.is_finite() {
            break;
        }
        let len = step.length();
        if len > step_max {
            step *= step_max / len;
        }
        f += step;
        if len <= tol {
            return (f, true);
        }
    }
    (f, false)
}

/// Golden-section search for the maximum (`sign = −1`) or minimum
/// (`sign = +1`) of `f` on `[a, b]`.
fn golden(mut a: f64, mut b: f64, iters: usize, sign: f64, f: impl Fn(f64) -> f64) -> f64 {
    let r = 0.5 * (5f64.sqrt() - 1.0);
    let mut c = b - r * (b - a);
    let mut d = a + r * (b - a);
    let (mut fc, mut fd) = (sign * f(c), sign * f(d));
    for _ in 0..iters {
        if fc <= fd {
            b = d;
            d = c;
            fd = fc;
            c = b - r * (b - a);
            fc = sign * f(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + r * (b - a);
            fd = sign * f(d);
        }
    }
    0.5 * (a + b)
}

impl PathGeometry {
    /// Builds the geometry of `path`.
    pub fn new(path: &Path) -> Result<Self, GeometryError> {
        let shape = path.shape();
        let kind = match *shape {
            Shape::Circle { r } => Kind::Circle { r },
            Shape::Line { offset } => Kind::Line { offset },
            _ => match Param::new(shape) {
                Some(param) => Self::param_kind(shape, param),
                None => Self::traced_kind(shape)?,
            },
        };
        let mut g = Self {
            path: path.clone(),
            kind,
            length: None,
            size: None,
            min_radius: None,
        };
        g.measure();
        Ok(g)
    }

    fn param_kind(shape: &Shape, param: Param) -> Kind {
        let lobes = match *shape {
            Shape::Lissajous { fx, fy, .. } => ratio(fx, fy).map_or(1, |(p, q)| p + q as u64),
            Shape::Trefoil { w1, w2, .. } => ratio(w2, w1).map_or(1, |(p, q)| p + q as u64),
            _ => 2,
        };
        let n = (2048 * lobes as usize).clamp(4096, 1 << 20);
        let period = param.period();
        let dw = period / n as f64;
        let pts: Vec<DVec2> = (0..=n)
            .map(|i| param.eval(if i == n { 0.0 } else { i as f64 * dw }).0)
            .collect();
        let mut s = Vec::with_capacity(n + 1);
        let mut acc = 0.0;
        s.push(0.0);
        for i in 0..n {
            acc += gl_length(&param, i as f64 * dw, (i + 1) as f64 * dw);
            s.push(acc);
        }
        Kind::Param {
            param,
            n,
            curve: Curve::new(vec![pts], vec![s], vec![true]),
        }
    }

    /// The box an implicit-only shape is traced in.
    fn trace_box(shape: &Shape) -> Result<(DVec2, DVec2, bool), GeometryError> {
        match *shape {
            Shape::Superellipse { a, b, .. } => {
                let m = DVec2::new(a, b) * 1.02;
                Ok((-m, m, true))
            }
            Shape::Cassini { a, b } => {
                // The curve's farthest points from the target are (±√(a² + b²), 0).
                let x = (a * a + b * b).sqrt() * 1.02;
                Ok((DVec2::splat(-x), DVec2::splat(x), true))
            }
            _ => Self::search_box(shape),
        }
    }

    /// For a typed φ: the smallest square `[−H, H]²`, `H = 2^k` (`k ≥ −10`),
    /// on whose boundary the finite values of φ have one sign after a smaller
    /// square's had both (the zero set near the target lies inside), or have
    /// the sign opposite to the target's (a curve lies between). If every
    /// square up to `2^20` is crossed the curve is open, and is traced out to
    /// `64 max(1, 2^k)` for the first `k` that crossed.
    fn search_box(shape: &Shape) -> Result<(DVec2, DVec2, bool), GeometryError> {
        let m = 256;
        // (some value > 0, some value ≤ 0) among the finite ones.
        let signs = |hw: f64| -> (bool, bool) {
            let (mut pos, mut neg) = (false, false);
            let ts: Vec<f64> = (0..=m)
                .map(|i| -hw + 2.0 * hw * i as f64 / m as f64)
                .collect();
            let mut row = vec![0.0; m + 1];
            let mut see = |v: f64| {
                if v.is_finite() {
                    pos |= v > 0.0;
                    neg |= v <= 0.0;
                }
            };
            for y in [-hw, hw] {
                trace::phi_row(shape, &ts, y, &mut row);
                row.iter().for_each(|v| see(*v));
            }
            for x in [-hw, hw] {
                for &y in &ts {
                    let mut v = [0.0];
                    trace::phi_row(shape, &[x], y, &mut v);
                    see(v[0]);
                }
            }
            (pos, neg)
        };
        let mut at0 = [0.0];
        trace::phi_row(shape, &[0.0], 0.0, &mut at0);
        let mut first_cross: Option<i32> = None;
        for k in -10..=20 {
            let hw = 2f64.powi(k);
            let (pos, neg) = signs(hw);
            if pos && neg {
                first_cross.get_or_insert(k);
                continue;
            }
            if !pos && !neg {
                // Nothing finite on this boundary: no information.
                if first_cross.is_some() {
                    let b = DVec2::splat(hw * 1.02);
                    return Ok((-b, b, true));
                }
                continue;
            }
            let inside_differs = at0[0].is_finite() && ((at0[0] > 0.0) != pos);
            if first_cross.is_some() || inside_differs {
                let b = DVec2::splat(hw * 1.02);
                return Ok((-b, b, true));
            }
        }
        match first_cross {
            Some(k) => {
                let b = DVec2::splat(2f64.powi(k.max(0) + 6));
                Ok((-b, b, false))
            }
            None => Err(GeometryError::NoZeroSet),
        }
    }

    fn traced_kind(shape: &Shape) -> Result<Kind, GeometryError> {
        let (lo, hi, _) = Self::trace_box(shape)?;
        let mut chains = trace::trace(shape, lo, hi, TRACE_RES);
        if chains.is_empty() {
            return Err(GeometryError::NoZeroSet);
        }
        let h = (hi - lo).max_element() / TRACE_RES as f64;
        // Orient every chain along (−∂yφ, ∂xφ) (counter-clockwise around
        // where φ < 0), start each closed one at its largest x' (then
        // smallest y'), and order the chains by that start.
        for c in &mut chains {
            let mut vote = 0.0;
            for w in c.pts.windows(2) {
                let mid = 0.5 * (w[0] + w[1]);
                if let Some((_, g, _)) = hessian(shape, mid.x, mid.y) {
                    let t = w[1] - w[0];
                    vote += t.dot(DVec2::new(-g.y, g.x)).signum();
                }
            }
            if vote < 0.0 {
                c.pts.reverse();
            }
            if c.closed {
                c.pts.pop();
                let start = (0..c.pts.len())
                    .max_by(|&i, &j| {
                        let (p, q) = (c.pts[i], c.pts[j]);
                        p.x.total_cmp(&q.x)
                            .then(q.y.total_cmp(&p.y))
                            .then(j.cmp(&i))
                    })
                    .unwrap_or(0);
                // The origin is the curve's own point of largest x' near
                // that vertex, not the vertex (which depends on the grid).
                if let Some(e) = refine_extreme(shape, c.pts[start], 0, h) {
                    c.pts[start] = e;
                }
                c.pts.rotate_left(start);
                let f = c.pts[0];
                c.pts.push(f);
            }
        }
        let key = |c: &Chain| c.pts.iter().map(|p| p.x).fold(f64::NEG_INFINITY, f64::max);
        chains.sort_by(|a, b| key(b).total_cmp(&key(a)));
        // Arclength: chords lengthened by the curvature at their ends.
        let regular = Self::regular_threshold(shape, chains.iter().flat_map(|c| c.pts.iter()));
        let mut s_all = Vec::new();
        let mut kap_all = Vec::new();
        let mut turning: f64 = 0.0;
        let mut offset = 0.0;
        for c in &chains {
            let kap: Vec<f64> = c
                .pts
                .iter()
                .map(|p| match hessian(shape, p.x, p.y) {
                    Some((_, g, hs)) if g.length() >= regular => implicit_curvature(g, hs).abs(),
                    _ => 0.0,
                })
                .collect();
            let mut s = Vec::with_capacity(c.pts.len());
            s.push(offset);
            for i in 0..c.pts.len() - 1 {
                let ch = (c.pts[i + 1] - c.pts[i]).length();
                let k = 0.5 * (kap[i] + kap[i + 1]);
                offset += ch * (1.0 + k * k * ch * ch / 24.0);
                s.push(offset);
            }
            // The turning of the chain itself (Menger curvature of each
            // three consecutive vertices), away from singular points: it
            // sees corners of a φ that is not smooth (`max(|x| − a, |y| − b)`),
            // where the formula in ∇φ and the Hessian sees straight lines.
            let n = c.pts.len();
            for i in 0..n {
                let (prev, next) = match (i, c.closed) {
                    (0, true) => (n - 2, 1),
                    (_, true) if i == n - 1 => continue,
                    (0, false) => continue,
                    (_, false) if i == n - 1 => continue,
                    _ => (i - 1, i + 1),
                };
                let (a, b, m) = (c.pts[prev], c.pts[next], c.pts[i]);
                let regular_here =
                    hessian(shape, m.x, m.y).is_some_and(|(_, g, _)| g.length() >= regular);
                if regular_here {
                    let area2 = (m - a).perp_dot(b - a).abs();
                    let k = 2.0 * area2 / ((m - a).length() * (b - m).length() * (b - a).length());
                    if k.is_finite() {
                        turning = turning.max(k);
                    }
                }
            }
            s_all.push(s);
            kap_all.push(kap);
        }
        let closed = chains.iter().map(|c| c.closed).collect();
        let pts = chains.into_iter().map(|c| c.pts).collect();
        Ok(Kind::Traced {
            curve: Curve::new(pts, s_all, closed),
            h,
            kappa: kap_all,
            turning,
        })
    }

    /// `|∇φ|` below which a vertex is near a singular point of φ (1e-3 of
    /// the median over the curve): no curvature is read there.
    fn regular_threshold<'a>(shape: &Shape, pts: impl Iterator<Item = &'a DVec2>) -> f64 {
        let mut gs: Vec<f64> = pts
            .filter_map(|p| hessian(shape, p.x, p.y).map(|(_, g, _)| g.length()))
            .filter(|g| g.is_finite())
            .collect();
        if gs.is_empty() {
            return f64::INFINITY;
        }
        gs.sort_by(f64::total_cmp);
        1e-3 * gs[gs.len() / 2]
    }

    fn measure(&mut self) {
        match &self.kind {
            Kind::Circle { r } => {
                self.length = Some(std::f64::consts::TAU * r);
                self.size = Some(2.0 * r);
                self.min_radius = Some(*r);
            }
            Kind::Line { .. } => {}
            Kind::Param { param, n, curve } => {
                let s = &curve.s[0];
                self.length = s.last().copied();
                self.size = Some(curve.bbox_side());
                let dw = param.period() / *n as f64;
                let (mut best, mut bi) = (f64::NEG_INFINITY, 0);
                for i in 0..*n {
                    let k = param_curvature(param, i as f64 * dw);
                    // NaN or ∞ (a stationary point of f) wins: radius 0.
                    if k > best || k.is_nan() {
                        best = k;
                        bi = i;
                    }
                }
                let kmax = if best.is_finite() {
                    let w = golden(
                        (bi as f64 - 1.0) * dw,
                        (bi as f64 + 1.0) * dw,
                        60,
                        -1.0,
                        |w| param_curvature(param, w),
                    );
                    param_curvature(param, w).max(best)
                } else {
                    f64::INFINITY
                };
                self.min_radius = Some(1.0 / kmax);
            }
            Kind::Traced {
                curve,
                kappa,
                h,
                turning,
            } => {
                let all_closed = curve.closed.iter().all(|c| *c);
                self.length = if all_closed {
                    curve.s.last().and_then(|s| s.last().copied())
                } else {
                    None
                };
                self.size = all_closed.then(|| Self::traced_size(self.path.shape(), curve, *h));
                let mut kmax: f64 = 0.0;
                for (kap, s) in kappa.iter().zip(&curve.s) {
                    for i in 1..kap.len().saturating_sub(1) {
                        let (k0, k1, k2) = (kap[i - 1], kap[i], kap[i + 1]);
                        if k1 >= k0 && k1 >= k2 && k0 > 0.0 && k2 > 0.0 {
                            // The peak of the parabola through the three (s, κ).
                            let (a, b) = (s[i - 1] - s[i], s[i + 1] - s[i]);
                            let (da, db) = (k0 - k1, k2 - k1);
                            let den = a * b * (a - b);
                            if den != 0.0 {
                                let c2 = (da * b - db * a) / den;
                                let c1 = (db * a * a - da * b * b) / den;
                                if c2 < 0.0 {
                                    kmax = kmax.max(k1 - c1 * c1 / (4.0 * c2));
                                }
                            }
                        }
                    }
                    kmax = kmax.max(kap.iter().copied().fold(0.0, f64::max));
                }
                // A chain turning much faster than the smooth formula says
                // has a corner: its radius is the grid's, about h/2 (a
                // smooth curve's chain turns like its κ, to O(h²)).
                if *turning > 1.5 * kmax {
                    kmax = *turning;
                }
                self.min_radius = (kmax > 0.0).then(|| 1.0 / kmax);
            }
        }
    }

    /// The bounding box's larger side, its extremes refined onto the curve.
    fn traced_size(shape: &Shape, curve: &Curve, h: f64) -> f64 {
        let mut lo = DVec2::splat(f64::INFINITY);
        let mut hi = DVec2::splat(f64::NEG_INFINITY);
        for c in &curve.chains {
            for p in c {
                lo = lo.min(*p);
                hi = hi.max(*p);
            }
            for (axis, pick) in [(0, 0usize), (0, 1), (1, 0), (1, 1)] {
                let key = |p: &DVec2| if axis == 0 { p.x } else { p.y };
                let v = c.iter().copied().max_by(|a, b| {
                    let o = key(a).total_cmp(&key(b));
                    if pick == 0 { o } else { o.reverse() }
                });
                if let Some(e) = v.and_then(|v| refine_extreme(shape, v, axis, h)) {
                    lo = lo.min(e);
                    hi = hi.max(e);
                }
            }
        }
        (hi - lo).max_element()
    }

    /// The path.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The length of one traversal (closed paths; `None` for a line or an
    /// open typed curve). For two-loop shapes (Cassini with `b < a`), both
    /// loops.
    pub fn length(&self) -> Option<f64> {
        self.length
    }

    /// The larger side of the path's bounding box in its own frame (`None`
    /// for open paths).
    pub fn size(&self) -> Option<f64> {
        self.size
    }

    /// The smallest radius of curvature (the circle's `r`); `None` for a
    /// straight line. Points within a thousandth of the median `|∇φ|` of a
    /// singular point of φ are skipped.
    pub fn min_radius_of_curvature(&self) -> Option<f64> {
        self.min_radius
    }

    /// The projection of `d = p − c` on the path; `None` when `d` is not
    /// finite.
    pub fn project(&self, d: DVec2) -> Option<Projection> {
        self.project_with(d, true)
    }

    /// [`PathGeometry::project`], with the arclength only when `arclength`
    /// is asked for (`None` otherwise): the foot and the distance are the
    /// same numbers either way.
    fn project_with(&self, d: DVec2, arclength: bool) -> Option<Projection> {
        if !d.is_finite() {
            return None;
        }
        match &self.kind {
            Kind::Circle { r } => {
                let rho = d.length();
                let q = self.path.to_path_frame(d);
                let mut theta = q.y.atan2(q.x);
                if theta < 0.0 {
                    theta += std::f64::consts::TAU;
                }
                if theta >= std::f64::consts::TAU {
                    theta = 0.0;
                }
                let foot = if rho > 0.0 {
                    d * (r / rho)
                } else {
                    self.path.from_path_frame(DVec2::new(*r, 0.0))
                };
                Some(Projection {
                    foot,
                    distance: rho - r,
                    arclength: Some(r * theta),
                    param: Some(theta),
                })
            }
            Kind::Line { offset } => {
                let q = self.path.to_path_frame(d);
                Some(Projection {
                    foot: self.path.from_path_frame(DVec2::new(q.x, *offset)),
                    distance: q.y - offset,
                    arclength: None,
                    param: None,
                })
            }
            Kind::Param { param, n, curve } => {
                let q = self.path.to_path_frame(d);
                let w = Self::param_foot(param, *n, curve, q)?;
                let period = param.period();
                let dw = period / *n as f64;
                let foot = param.eval(w).0;
                let mut dist = (q - foot).length();
                if let Some(imp) = Implicit::<f64>::new(self.path.shape())
                    && imp.phi_grad(q.x, q.y).0 < 0.0
                {
                    dist = -dist;
                }
                let s = arclength.then(|| {
                    let i = ((w / dw) as usize).min(*n - 1);
                    let s0 = curve.s[0][i];
                    let mut s = s0 + gl_length(param, i as f64 * dw, w);
                    let total = curve.s[0][*n];
                    if s >= total {
                        s -= total;
                    }
                    s.max(0.0)
                });
                Some(Projection {
                    foot: self.path.from_path_frame(foot),
                    distance: dist,
                    arclength: s,
                    param: Some(w),
                })
            }
            Kind::Traced {
                curve, h, kappa, ..
            } => {
                let q = self.path.to_path_frame(d);
                let near = curve.nearest(q)?;
                let shape = self.path.shape();
                let size = curve.bbox_side();
                let pts = &curve.chains[near.id.chain as usize];
                let i = near.id.seg as usize;
                let mut foot =
                    Self::refine_foot(shape, q, near.point, [pts[i], pts[i + 1]], *h, size);
                if curve.closed.iter().any(|c| !c)
                    && let Some(b) = Self::local_foot(shape, q, size)
                    && (b - q).length() < (foot - q).length()
                {
                    foot = b;
                }
                let phi = hessian(shape, q.x, q.y).map_or(0.0, |(p, _, _)| p);
                let dist = (q - foot).length();
                let dist = if phi < 0.0 { -dist } else { dist };
                let arclength = if arclength {
                    self.traced_arclength(curve, kappa, near.id, foot)
                } else {
                    None
                };
                Some(Projection {
                    foot: self.path.from_path_frame(foot),
                    distance: dist,
                    arclength,
                    param: None,
                })
            }
        }
    }

    /// The parameter `w ∈ [0, period)` of the point of `f` closest to `q`
    /// (path frame).
    fn param_foot(param: &Param, n: usize, curve: &Curve, q: DVec2) -> Option<f64> {
        let near = curve.nearest(q)?;
        let period = param.period();
        let dw = period / n as f64;
        let w0 = (near.id.seg as f64 + near.t) * dw;
        let dist2 = |w: f64| (param.eval(w).0 - q).length_squared();
        // Newton on g(w) = (f − q)·f′ = 0 from the polyline's
        // foot, inside the neighbouring intervals; where it fails
        // (g′ ≤ 0, it leaves them, or ends farther than it started),
        // golden section on |f − q|², then the same Newton polish
        // (the squared distance is too flat near its minimum to
        // place w to better than ~1e-8 of a period; g is not).
        let gof = |w: f64| {
            let (f, f1, f2) = param.eval(w);
            let rr = f - q;
            (rr.dot(f1), f1.length_squared() + rr.dot(f2))
        };
        let (lo, hi) = (w0 - 1.5 * dw, w0 + 1.5 * dw);
        let polish = |mut w: f64, steps: usize| -> Option<f64> {
            let (mut g, mut gp) = gof(w);
            for _ in 0..steps {
                if gp.is_nan() || gp <= 0.0 {
                    return None;
                }
                if g == 0.0 {
                    return Some(w);
                }
                let next = w - g / gp;
                if !(lo..=hi).contains(&next) {
                    return None;
                }
                let (g2, gp2) = gof(next);
                if g2.is_nan() || g2.abs() >= g.abs() {
                    // Converged to rounding.
                    return Some(w);
                }
                (w, g, gp) = (next, g2, gp2);
            }
            Some(w)
        };
        let d0 = dist2(w0);
        let w = match polish(w0, 12) {
            Some(w) if dist2(w) <= d0 * (1.0 + 1e-12) => w,
            _ => {
                let w = golden(lo, hi, 48, 1.0, dist2);
                polish(w, 6).unwrap_or(w)
            }
        };
        let w = w.rem_euclid(period);
        let w = if w >= period { 0.0 } else { w };
        Some(w)
    }

    /// Newton's method on `φ(f) = 0`, `(f − q) × ∇φ(f) = 0` from the
    /// polyline's foot `f0` on the segment `ends` (whose vertices lie on the
    /// curve). The result is accepted when it converged close by and is no
    /// farther from `q` than those vertices; otherwise (near singular points
    /// of φ) the polyline foot moved onto `φ = 0` along the gradient, or the
    /// nearer vertex.
    fn refine_foot(
        shape: &Shape,
        q: DVec2,
        f0: DVec2,
        ends: [DVec2; 2],
        h: f64,
        size: f64,
    ) -> DVec2 {
        let tol = 1e-15 * size.max(f64::MIN_POSITIVE);
        let (f, converged) = lagrange_newton(shape, q, f0, 2.0 * h, tol);
        let vertex = if (ends[0] - q).length() <= (ends[1] - q).length() {
            ends[0]
        } else {
            ends[1]
        };
        let bound = (vertex - q).length() + 1e-12 * size;
        if converged && (f - f0).length() <= 8.0 * h && (f - q).length() <= bound {
            return f;
        }
        let (g, ok) = newton_onto(shape, f0, 2.0 * h, tol);
        if ok && (g - q).length() <= bound {
            g
        } else {
            vertex
        }
    }

    /// For open curves, which may run on beyond the traced part: the
    /// closest point of `φ = 0` near `q` itself. Newton along `∇φ` from `q`
    /// reaches the curve; then the point slides along it (a step along the
    /// tangent towards `q`'s foot, back onto `φ = 0`, halved until it brings
    /// the point nearer), and the exact conditions polish it where they
    /// converge close by. `None` if the curve is not reached.
    fn local_foot(shape: &Shape, q: DVec2, size: f64) -> Option<DVec2> {
        let tol = 1e-15 * (size + q.length());
        let (mut f, ok) = newton_onto(shape, q, f64::INFINITY, tol);
        if !ok {
            return None;
        }
        for _ in 0..200 {
            let Some((_, g, _)) = hessian(shape, f.x, f.y) else {
                break;
            };
            let t = DVec2::new(-g.y, g.x).normalize_or_zero();
            let mut step = t * (q - f).dot(t);
            let mut moved = false;
            for _ in 0..30 {
                if step.length() <= tol {
                    break;
                }
                let (next, ok) = newton_onto(shape, f + step, step.length(), tol);
                if ok && (next - q).length() < (f - q).length() {
                    f = next;
                    moved = true;
                    break;
                }
                step *= 0.5;
            }
            if !moved {
                break;
            }
        }
        let d = (f - q).length();
        let (p, converged) = lagrange_newton(shape, q, f, 1e-3 * d.max(tol), tol);
        let polished = converged && (p - f).length() <= 1e-3 * d.max(tol) && (p - q).length() <= d;
        Some(if polished { p } else { f })
    }

    /// The arclength at `foot` (on the curve): the vertex before it plus
    /// the chord to it, lengthened by the curvature like every chord.
    fn traced_arclength(
        &self,
        curve: &Curve,
        kappa: &[Vec<f64>],
        id: super::index::SegId,
        foot: DVec2,
    ) -> Option<f64> {
        let c = id.chain as usize;
        if !curve.closed[c] || self.length.is_none() {
            return None;
        }
        let pts = &curve.chains[c];
        let s = &curve.s[c];
        let kap = &kappa[c];
        let nseg = pts.len() - 1;
        let mut best = (f64::INFINITY, 0usize);
        for k in -3i64..=3 {
            let i = (id.seg as i64 + k).rem_euclid(nseg as i64) as usize;
            let (_, _, d2) = segment_foot(pts[i], pts[i + 1], foot);
            if d2 < best.0 {
                best = (d2, i);
            }
        }
        let i = best.1;
        let along = foot - pts[i];
        let ch = along.length() * (along.dot(pts[i + 1] - pts[i])).signum();
        let k = 0.5 * (kap[i] + kap[i + 1]);
        let total = self.length?;
        let mut v = s[i] + ch * (1.0 + k * k * ch * ch / 24.0);
        if v >= total {
            v -= total;
        }
        if v < 0.0 {
            v += total;
        }
        // Never panic in `clamp` (a NaN bound): no arclength instead.
        if !(v.is_finite() && total.is_finite() && total > 0.0) {
            return None;
        }
        Some(v.clamp(0.0, total * (1.0 - f64::EPSILON)))
    }

    /// The distance from `d = p − c` to the path (see
    /// [`Projection::distance`]); for the circle exactly `|d| − r`.
    pub fn distance(&self, d: DVec2) -> Option<f64> {
        if let Kind::Circle { r } = self.kind {
            return d.is_finite().then(|| d.length() - r);
        }
        self.project_with(d, false).map(|p| p.distance)
    }

    /// The arclength position of the closest path point, in `[0, length)`
    /// from the path's fixed origin, counter-clockwise (increasing `w` for
    /// parametric shapes; along `(−∂yφ, ∂xφ)` for traced ones).
    pub fn arclength(&self, d: DVec2) -> Option<f64> {
        self.project(d).and_then(|p| p.arclength)
    }

    /// `2π ×` the arclength fraction of the closest path point.
    pub fn phase(&self, d: DVec2) -> Option<f64> {
        let s = self.arclength(d)?;
        Some(std::f64::consts::TAU * s / self.length?)
    }

    /// The path as polylines, relative to the target in world axes, each of
    /// at most `max_points` points (closed ones repeat their first point);
    /// a line as one segment `half_length` either side of its foot from
    /// the target.
    pub fn outline(&self, max_points: usize, half_length: f64) -> Vec<Vec<DVec2>> {
        let max_points = max_points.max(4);
        let world = |v: DVec2| self.path.from_path_frame(v);
        match &self.kind {
            Kind::Circle { r } => {
                let n = max_points - 1;
                vec![
                    (0..=n)
                        .map(|i| {
                            let a = std::f64::consts::TAU * (i % n) as f64 / n as f64;
                            world(DVec2::new(r * a.cos(), r * a.sin()))
                        })
                        .collect(),
                ]
            }
            Kind::Line { offset } => vec![vec![
                world(DVec2::new(-half_length, *offset)),
                world(DVec2::new(half_length, *offset)),
            ]],
            Kind::Param { curve, .. } | Kind::Traced { curve, .. } => curve
                .chains
                .iter()
                .map(|c| {
                    let step = c.len().div_ceil(max_points - 1).max(1);
                    let mut v: Vec<DVec2> = c.iter().step_by(step).map(|p| world(*p)).collect();
                    if let Some(l) = c.last()
                        && v.last() != Some(&world(*l))
                    {
                        v.push(world(*l));
                    }
                    v
                })
                .collect(),
        }
    }

    /// The parameter `w` of the closest path point (see
    /// [`Projection::param`]); `None` for shapes with no parametric form.
    pub fn closest_param(&self, d: DVec2) -> Option<f64> {
        match &self.kind {
            Kind::Param { param, n, curve } if d.is_finite() => {
                Self::param_foot(param, *n, curve, self.path.to_path_frame(d))
            }
            _ => self.project(d).and_then(|p| p.param),
        }
    }
}
