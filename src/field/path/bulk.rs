//! Any path law or part on many points at once (the quiver, the CSV of
//! `circumnav field`, the benchmark), like [`crate::field::bulk`].
//!
//! - The circle is handed to [`BulkSpec`] itself: the same bits as before
//!   paths existed, f32 kernel included.
//! - Built-in implicit shapes: one loop per (shape, law, part), the
//!   closed-form φ inlined, vectorised by the compiler (an AVX2 copy is
//!   chosen at run time on x86-64).
//! - Typed expressions: blocks of [`LANES`] points; the tape runs one
//!   instruction at a time over the block, then the same per-point
//!   combination as the built-ins.
//! - `gvf-parametric`: each point with the `η` of its closest path point
//!   (f64, cast to the output type).
//!
//! Each point is independent, so the parallel variant gives the same bits
//! for any thread count.

use crate::choice::Choice as _;
use rayon::prelude::*;

use super::expr::tape::{Block, LANES, Tape};
use super::float::PathFloat;
use super::implicit::ImplicitField;
use super::parametric::{ParametricField, ParametricGains};
use super::shapes::{Grad, Implicit};
use super::{Path, PathGeometry, Shape, ShapeKind};
use crate::field::bulk::{BulkError, BulkSpec};
use crate::field::gvf::GvfMode;
use crate::field::law::{FieldConfig, LawKind, Part, TargetState};
use crate::field::obstacle::Obstacle;
use crate::field::real::V2;

/// The laws a path flies.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PathLaw {
    /// `gvf-sum` on an implicit path.
    GvfSum,
    /// `gvf-normalized` on an implicit path.
    GvfNormalized,
    /// `gvf-parametric` on a parametric path, with its gains.
    GvfParametric(ParametricGains),
}

impl PathLaw {
    /// The law's name.
    pub fn name(&self) -> &'static str {
        match self {
            Self::GvfSum => "gvf-sum",
            Self::GvfNormalized => "gvf-normalized",
            Self::GvfParametric(_) => "gvf-parametric",
        }
    }
}

/// Why a path batch could not be evaluated.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum PathBulkError {
    /// The circle code refused (lengths, part).
    #[error(transparent)]
    Circle(#[from] BulkError),
    /// The four slices differ in length.
    #[error("batch slices differ in length: xs {xs}, ys {ys}, out_x {out_x}, out_y {out_y}")]
    LengthMismatch {
        /// `xs.len()`
        xs: usize,
        /// `ys.len()`
        ys: usize,
        /// `out_x.len()`
        out_x: usize,
        /// `out_y.len()`
        out_y: usize,
    },
    /// The part does not exist for the law.
    #[error("part `{part}` does not exist for law `{law}`")]
    PartNotForLaw {
        /// The law's name.
        law: &'static str,
        /// The part's name.
        part: &'static str,
    },
    /// The law does not fly the shape.
    #[error("law `{law}` does not fly a `{shape}` path")]
    LawNotForShape {
        /// The law's name.
        law: &'static str,
        /// The shape's name.
        shape: &'static str,
    },
    /// `gvf-parametric` needs the path's geometry (for each point's `η`).
    #[error("gvf-parametric pictures need the path's geometry")]
    NoGeometry,
}

/// What a batch met.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PathBulkStats {
    /// Points where φ or ∇φ was NaN or infinite (the field is zero there);
    /// always 0 for the circle, which keeps the circle code.
    pub non_finite: usize,
}

/// What to evaluate: a path law's part at one instant.
#[derive(Clone, Copy, Debug)]
pub struct PathBulkSpec<'a> {
    /// Gains (`G, H, L`, `Δz`, orbit), airspeed, wind and obstacles.
    pub config: &'a FieldConfig,
    /// The target's state.
    pub target: TargetState,
    /// The path.
    pub path: &'a Path,
    /// The path's geometry (needed for `gvf-parametric` only).
    pub geometry: Option<&'a PathGeometry>,
    /// Which law.
    pub law: PathLaw,
    /// Which part.
    pub part: Part,
}

/// Points per parallel task (as the circle code's batches).
const CHUNK: usize = 1 << 14;

impl PathBulkSpec<'_> {
    fn check<T>(&self, xs: &[T], ys: &[T], ox: &[T], oy: &[T]) -> Result<(), PathBulkError> {
        let kind = self.path.kind();
        let fits = match self.law {
            PathLaw::GvfSum | PathLaw::GvfNormalized => kind.has_implicit(),
            PathLaw::GvfParametric(_) => kind.has_parametric(),
        };
        if !fits {
            return Err(PathBulkError::LawNotForShape {
                law: self.law.name(),
                shape: kind.name(),
            });
        }
        let gvf_part = matches!(
            self.part,
            Part::Convergence | Part::Circulation | Part::TimeVarying
        );
        if gvf_part && matches!(self.law, PathLaw::GvfParametric(_)) {
            return Err(PathBulkError::PartNotForLaw {
                law: self.law.name(),
                part: self.part.name(),
            });
        }
        if matches!(self.law, PathLaw::GvfParametric(_)) && self.geometry.is_none() {
            return Err(PathBulkError::NoGeometry);
        }
        let n = xs.len();
        if ys.len() != n || ox.len() != n || oy.len() != n {
            return Err(PathBulkError::LengthMismatch {
                xs: n,
                ys: ys.len(),
                out_x: ox.len(),
                out_y: oy.len(),
            });
        }
        Ok(())
    }

    /// The circle as the circle code's batch.
    fn circle_spec(&self) -> Option<(FieldConfig, LawKind)> {
        let Shape::Circle { r } = *self.path.shape() else {
            return None;
        };
        let law = match self.law {
            PathLaw::GvfSum => LawKind::GvfSum,
            PathLaw::GvfNormalized => LawKind::GvfNormalized,
            PathLaw::GvfParametric(_) => return None,
        };
        let mut config = self.config.clone();
        config.path = None;
        config.guidance.standoff_radius = Some(r);
        Some((config, law))
    }

    /// Evaluates on one thread.
    pub fn eval<T: PathFloat>(
        &self,
        xs: &[T],
        ys: &[T],
        out_x: &mut [T],
        out_y: &mut [T],
    ) -> Result<PathBulkStats, PathBulkError> {
        self.check(xs, ys, out_x, out_y)?;
        if let Some((config, law)) = self.circle_spec() {
            let spec = BulkSpec {
                config: &config,
                target: self.target,
                law: law.law(),
                part: self.part,
            };
            spec.eval(xs, ys, out_x, out_y)?;
            return Ok(PathBulkStats::default());
        }
        Ok(PathBulkStats {
            non_finite: self.run(xs, ys, out_x, out_y),
        })
    }

    /// Evaluates on rayon's thread pool (identical results to [`Self::eval`]).
    pub fn eval_par<T: PathFloat>(
        &self,
        xs: &[T],
        ys: &[T],
        out_x: &mut [T],
        out_y: &mut [T],
    ) -> Result<PathBulkStats, PathBulkError> {
        self.check(xs, ys, out_x, out_y)?;
        if let Some((config, law)) = self.circle_spec() {
            let spec = BulkSpec {
                config: &config,
                target: self.target,
                law: law.law(),
                part: self.part,
            };
            spec.eval_par(xs, ys, out_x, out_y)?;
            return Ok(PathBulkStats::default());
        }
        let non_finite = xs
            .par_chunks(CHUNK)
            .zip(ys.par_chunks(CHUNK))
            .zip(out_x.par_chunks_mut(CHUNK))
            .zip(out_y.par_chunks_mut(CHUNK))
            .map(|(((x, y), ox), oy)| self.run(x, y, ox, oy))
            .sum();
        Ok(PathBulkStats { non_finite })
    }

    /// One chunk; returns the count of non-finite φ.
    fn run<T: PathFloat>(&self, xs: &[T], ys: &[T], ox: &mut [T], oy: &mut [T]) -> usize {
        match self.law {
            PathLaw::GvfParametric(gains) => self.run_parametric(gains, xs, ys, ox, oy),
            PathLaw::GvfSum | PathLaw::GvfNormalized => {
                let mode = if self.law == PathLaw::GvfSum {
                    GvfMode::Sum
                } else {
                    GvfMode::Normalized
                };
                match ImplicitField::<T>::new(self.path, self.config, &self.target) {
                    Some(field) => dispatch(&field, mode, self.part, xs, ys, ox, oy),
                    None => 0,
                }
            }
        }
    }

    fn run_parametric<T: PathFloat>(
        &self,
        gains: ParametricGains,
        xs: &[T],
        ys: &[T],
        ox: &mut [T],
        oy: &mut [T],
    ) -> usize {
        let (Some(geo), Some(field)) = (
            self.geometry,
            ParametricField::new(self.path, self.config, gains, &self.target),
        ) else {
            return 0;
        };
        let mut bad = 0;
        for i in 0..xs.len() {
            let p = glam::DVec2::new(xs[i].to_f64(), ys[i].to_f64());
            let v = geo
                .closest_param(p - self.target.position)
                .and_then(|w| field.part(self.part, p, field.eta_of_w(w)));
            let v = v.unwrap_or_else(|| {
                bad += 1;
                glam::DVec2::ZERO
            });
            ox[i] = T::from_f64(v.x);
            oy[i] = T::from_f64(v.y);
        }
        bad
    }
}

fn dispatch<T: PathFloat>(
    field: &ImplicitField<'_, T>,
    mode: GvfMode,
    part: Part,
    xs: &[T],
    ys: &[T],
    ox: &mut [T],
    oy: &mut [T],
) -> usize {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2, checked just above.
            return unsafe { dispatch_avx2(field, mode, part, xs, ys, ox, oy) };
        }
    }
    dispatch_inline(field, mode, part, xs, ys, ox, oy)
}

/// # Safety
/// The CPU must support AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn dispatch_avx2<T: PathFloat>(
    field: &ImplicitField<'_, T>,
    mode: GvfMode,
    part: Part,
    xs: &[T],
    ys: &[T],
    ox: &mut [T],
    oy: &mut [T],
) -> usize {
    dispatch_inline(field, mode, part, xs, ys, ox, oy)
}

/// With no obstacles the repulsion drops out at compile time.
#[inline(always)]
fn dispatch_inline<T: PathFloat>(
    field: &ImplicitField<'_, T>,
    mode: GvfMode,
    part: Part,
    xs: &[T],
    ys: &[T],
    ox: &mut [T],
    oy: &mut [T],
) -> usize {
    if field.obstacles.is_empty() {
        dispatch_shapes(field, mode, part, &[], xs, ys, ox, oy)
    } else {
        dispatch_shapes(field, mode, part, field.obstacles, xs, ys, ox, oy)
    }
}

/// One loop per (shape, mode, part): every branch on them is outside the
/// loop.
#[inline(always)]
#[expect(clippy::too_many_arguments)]
fn dispatch_shapes<T: PathFloat>(
    field: &ImplicitField<'_, T>,
    mode: GvfMode,
    part: Part,
    obstacles: &[Obstacle],
    xs: &[T],
    ys: &[T],
    ox: &mut [T],
    oy: &mut [T],
) -> usize {
    macro_rules! per_part {
        ($phi:expr) => {
            match (mode, part) {
                (GvfMode::Sum, Part::Law) => points(
                    field,
                    GvfMode::Sum,
                    Part::Law,
                    obstacles,
                    $phi,
                    xs,
                    ys,
                    ox,
                    oy,
                ),
                (GvfMode::Sum, Part::Total) => points(
                    field,
                    GvfMode::Sum,
                    Part::Total,
                    obstacles,
                    $phi,
                    xs,
                    ys,
                    ox,
                    oy,
                ),
                (GvfMode::Normalized, Part::Law) => points(
                    field,
                    GvfMode::Normalized,
                    Part::Law,
                    obstacles,
                    $phi,
                    xs,
                    ys,
                    ox,
                    oy,
                ),
                (GvfMode::Normalized, Part::Total) => points(
                    field,
                    GvfMode::Normalized,
                    Part::Total,
                    obstacles,
                    $phi,
                    xs,
                    ys,
                    ox,
                    oy,
                ),
                (m, p) => points(field, m, p, obstacles, $phi, xs, ys, ox, oy),
            }
        };
    }
    match field.shape {
        Implicit::Expr(tape) => match (mode, part) {
            (GvfMode::Sum, Part::Law) => blocks(
                field,
                tape,
                GvfMode::Sum,
                Part::Law,
                obstacles,
                xs,
                ys,
                ox,
                oy,
            ),
            (GvfMode::Sum, Part::Total) => blocks(
                field,
                tape,
                GvfMode::Sum,
                Part::Total,
                obstacles,
                xs,
                ys,
                ox,
                oy,
            ),
            (GvfMode::Normalized, Part::Law) => blocks(
                field,
                tape,
                GvfMode::Normalized,
                Part::Law,
                obstacles,
                xs,
                ys,
                ox,
                oy,
            ),
            (GvfMode::Normalized, Part::Total) => blocks(
                field,
                tape,
                GvfMode::Normalized,
                Part::Total,
                obstacles,
                xs,
                ys,
                ox,
                oy,
            ),
            (m, p) => blocks(field, tape, m, p, obstacles, xs, ys, ox, oy),
        },
        // Each arm rebuilds its own variant inside the closure, so the
        // formula is known at compile time in its loop.
        Implicit::Circle { r2 } => {
            per_part!(move |x: T, y: T| imp::<T>(Implicit::Circle { r2 }).phi_grad(x, y))
        }
        Implicit::Ellipse { ka, kb, ab } => {
            per_part!(move |x: T, y: T| imp::<T>(Implicit::Ellipse { ka, kb, ab }).phi_grad(x, y))
        }
        Implicit::Superellipse {
            ia,
            ib,
            ab,
            bn,
            an,
            nm2,
        } => per_part!(move |x: T, y: T| imp::<T>(Implicit::Superellipse {
            ia,
            ib,
            ab,
            bn,
            an,
            nm2
        })
        .phi_grad(x, y)),
        Implicit::Cassini { a, b4, inv_b2 } => {
            per_part!(
                move |x: T, y: T| imp::<T>(Implicit::Cassini { a, b4, inv_b2 }).phi_grad(x, y)
            )
        }
        Implicit::Gerono { inv_a2 } => {
            per_part!(move |x: T, y: T| imp::<T>(Implicit::Gerono { inv_a2 }).phi_grad(x, y))
        }
        Implicit::Line { offset } => {
            per_part!(move |x: T, y: T| imp::<T>(Implicit::Line { offset }).phi_grad(x, y))
        }
    }
}

#[inline(always)]
fn imp<T>(s: Implicit<'_, T>) -> Implicit<'_, T> {
    s
}

/// The built-in shapes' loop: φ inlined per point.
#[inline(always)]
#[expect(clippy::too_many_arguments)]
fn points<T: PathFloat, F: Fn(T, T) -> Grad<T>>(
    field: &ImplicitField<'_, T>,
    mode: GvfMode,
    part: Part,
    obstacles: &[Obstacle],
    phi: F,
    xs: &[T],
    ys: &[T],
    ox: &mut [T],
    oy: &mut [T],
) -> usize {
    let n = xs.len();
    let (ys, ox, oy) = (&ys[..n], &mut ox[..n], &mut oy[..n]);
    let mut bad = 0usize;
    for i in 0..n {
        let p = V2::new(xs[i], ys[i]);
        let q = field.local(p);
        let (v, ok) = field.eval_at(mode, part, obstacles, p, phi(q.x, q.y));
        ox[i] = v.x;
        oy[i] = v.y;
        bad += usize::from(!ok);
    }
    bad
}

/// A typed φ's loop: the tape over blocks of points, then the same
/// per-point combination.
#[inline(always)]
#[expect(clippy::too_many_arguments)]
fn blocks<T: PathFloat>(
    field: &ImplicitField<'_, T>,
    tape: &Tape,
    mode: GvfMode,
    part: Part,
    obstacles: &[Obstacle],
    xs: &[T],
    ys: &[T],
    ox: &mut [T],
    oy: &mut [T],
) -> usize {
    let mut blk = Block::<T>::new(tape);
    let (mut lx, mut ly) = ([T::ZERO; LANES], [T::ZERO; LANES]);
    let (mut ph, mut gx, mut gy) = ([T::ZERO; LANES], [T::ZERO; LANES], [T::ZERO; LANES]);
    let mut bad = 0usize;
    let n = xs.len().min(ys.len()).min(ox.len()).min(oy.len());
    let mut start = 0;
    while start < n {
        let m = (n - start).min(LANES);
        let (bx, by) = (&xs[start..start + m], &ys[start..start + m]);
        for l in 0..m {
            let q = field.local(V2::new(bx[l], by[l]));
            lx[l] = q.x;
            ly[l] = q.y;
        }
        blk.eval(tape, &lx[..m], &ly[..m], &mut ph, &mut gx, &mut gy);
        let (cx, cy) = (&mut ox[start..start + m], &mut oy[start..start + m]);
        for l in 0..m {
            let p = V2::new(bx[l], by[l]);
            let (v, ok) = field.eval_at(mode, part, obstacles, p, (ph[l], gx[l], gy[l]));
            cx[l] = v.x;
            cy[l] = v.y;
            bad += usize::from(!ok);
        }
        start += m;
    }
    bad
}

impl ShapeKind {
    /// Whether `law` flies this shape: the GVF laws every implicit shape,
    /// `gvf-parametric` every parametric one (Lyapunov flies circles only,
    /// outside this module).
    pub fn flies(self, law: &PathLaw) -> bool {
        match law {
            PathLaw::GvfSum | PathLaw::GvfNormalized => self.has_implicit(),
            PathLaw::GvfParametric(_) => self.has_parametric(),
        }
    }
}
