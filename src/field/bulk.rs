//! Any law or part on many points at once: a grid for the quiver, a million
//! points for the benchmark.
//!
//! Points and results are structures of arrays (`xs`, `ys` in; `out_x`,
//! `out_y` out). The per-point maths is the same generic code the simulation
//! runs ([`super::law`]), specialised per (law, part) outside the loop so the
//! compiler vectorises it; on x86-64 an AVX2 copy is chosen at run time.
//!
//! Precision: the f32 path evaluates the same formulas in f32. Its arrows
//! point within 1e-3 rad of the f64 field's wherever the horizontal vector is
//! not near zero (tested in `tests/core/batch_matches_scalar.rs`).
//!
//! Two f32 code paths exist for gvf-sum's `law` and obstacle-free `total`: a
//! hand-written AVX2+FMA kernel, taken where the CPU has both (see
//! [`hand_kernel_available`]), and the generic per-point code every other
//! case runs. [`Kernel::Generic`] forces the generic one, so that both can be
//! checked on a machine that has the kernel
//! (`tests/core/batch_f32_both_gvf_sum_kernels_match_f64.rs`).
//!
//! Each point is independent, so the parallel variants give bit-identical
//! results for any thread count.

use crate::choice::Choice as _;
use rayon::prelude::*;

use super::law::{FieldConfig, GuidanceLaw, LawKind, Part, Prepared, TargetState};
use super::obstacle::Obstacle;
use super::path::{PathBulkError, PathBulkSpec, PathFloat, PathLaw};
use super::real::{Real, V2};

/// Why a batch could not be evaluated.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum BulkError {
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
    #[error("part `{part}` does not exist for law `{law}` (only the GVF laws have parts)")]
    PartNotForLaw {
        /// The law's name.
        law: String,
        /// The part's name.
        part: &'static str,
    },
    /// The path's batch evaluator refused (a law that does not fly the
    /// shape, gvf-parametric without the path's geometry).
    #[error("{0}")]
    Path(String),
}

impl From<PathBulkError> for BulkError {
    fn from(e: PathBulkError) -> Self {
        match e {
            PathBulkError::Circle(e) => e,
            other => Self::Path(other.to_string()),
        }
    }
}

/// What a batch met: the points where a typed φ was not finite (the field
/// is zero there; always 0 on a circle).
pub use super::path::PathBulkStats as BulkStats;

/// Which code evaluates a batch.
///
/// Only gvf-sum's `law`, and its `total` without obstacles, in f32 have a
/// choice; every other case runs the generic code whatever is asked, so the
/// two choices give bit-identical results there.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Kernel {
    /// The fastest code the CPU supports: the hand-written AVX2+FMA kernel
    /// where it applies and [`hand_kernel_available`], else the generic code
    /// (compiled for AVX2 when the CPU has it). What [`BulkSpec::eval`] and
    /// [`BulkSpec::eval_par`] use.
    #[default]
    Auto,
    /// Always the generic per-point code (the maths the simulation runs),
    /// never the hand-written kernel.
    Generic,
}

/// Whether [`Kernel::Auto`] runs gvf-sum in f32 through the hand-written
/// AVX2+FMA kernel on this CPU (x86-64 with both features); when `false`
/// only the generic code exists here.
pub fn hand_kernel_available() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// Points per parallel task: large enough to amortise scheduling, small
/// enough to balance two cores.
const CHUNK: usize = 1 << 14;

/// What to evaluate: a law's part with the field's constants at one
/// instant. Any [`GuidanceLaw`] works; the built-in ones
/// ([`LawKind::law`]) take their vectorised paths, any other is evaluated
/// point by point in f64 through [`FieldConfig::part`].
#[derive(Clone, Copy)]
pub struct BulkSpec<'a> {
    /// Parameters and obstacles.
    pub config: &'a FieldConfig,
    /// The target's state.
    pub target: TargetState,
    /// Which law.
    pub law: &'a dyn GuidanceLaw,
    /// Which part.
    pub part: Part,
}

impl BulkSpec<'_> {
    fn check<T>(&self, xs: &[T], ys: &[T], ox: &[T], oy: &[T]) -> Result<(), BulkError> {
        if !self.law.has_part(self.part) {
            return Err(BulkError::PartNotForLaw {
                law: self.law.name().to_owned(),
                part: self.part.name(),
            });
        }
        let n = xs.len();
        if ys.len() != n || ox.len() != n || oy.len() != n {
            return Err(BulkError::LengthMismatch {
                xs: n,
                ys: ys.len(),
                out_x: ox.len(),
                out_y: oy.len(),
            });
        }
        Ok(())
    }

    /// Evaluates on one thread ([`Kernel::Auto`]).
    pub fn eval<T: PathFloat>(
        &self,
        xs: &[T],
        ys: &[T],
        out_x: &mut [T],
        out_y: &mut [T],
    ) -> Result<BulkStats, BulkError> {
        self.eval_with(Kernel::Auto, xs, ys, out_x, out_y)
    }

    /// Evaluates on one thread with the chosen code path.
    pub fn eval_with<T: PathFloat>(
        &self,
        kernel: Kernel,
        xs: &[T],
        ys: &[T],
        out_x: &mut [T],
        out_y: &mut [T],
    ) -> Result<BulkStats, BulkError> {
        self.check(xs, ys, out_x, out_y)?;
        // gvf-blend, and scheduled gains of the GVF laws, have no vectorised
        // path: point by point.
        let Some(kind) = self.law.builtin().filter(|&k| {
            k != LawKind::GvfBlend && !(k.is_gvf() && self.config.guidance.is_scheduled())
        }) else {
            self.point_by_point(xs, ys, out_x, out_y);
            return Ok(BulkStats::default());
        };
        if let Some(law) = self.path_law(kind) {
            return self.on_path(law, false, xs, ys, out_x, out_y);
        }
        let prep = Prepared::<T>::new(self.config, &self.target);
        dispatch(
            &prep,
            kernel,
            kind,
            self.part,
            &self.config.obstacles,
            xs,
            ys,
            out_x,
            out_y,
        );
        Ok(BulkStats::default())
    }

    /// Evaluates on rayon's thread pool ([`Kernel::Auto`]; identical results
    /// to [`Self::eval`]).
    pub fn eval_par<T: PathFloat>(
        &self,
        xs: &[T],
        ys: &[T],
        out_x: &mut [T],
        out_y: &mut [T],
    ) -> Result<BulkStats, BulkError> {
        self.eval_par_with(Kernel::Auto, xs, ys, out_x, out_y)
    }

    /// Evaluates on rayon's thread pool with the chosen code path (identical
    /// results to [`Self::eval_with`] with the same `kernel`).
    pub fn eval_par_with<T: PathFloat>(
        &self,
        kernel: Kernel,
        xs: &[T],
        ys: &[T],
        out_x: &mut [T],
        out_y: &mut [T],
    ) -> Result<BulkStats, BulkError> {
        self.check(xs, ys, out_x, out_y)?;
        let chunks = xs
            .par_chunks(CHUNK)
            .zip(ys.par_chunks(CHUNK))
            .zip(out_x.par_chunks_mut(CHUNK))
            .zip(out_y.par_chunks_mut(CHUNK));
        // gvf-blend, and scheduled gains of the GVF laws, have no vectorised
        // path: point by point.
        let Some(kind) = self.law.builtin().filter(|&k| {
            k != LawKind::GvfBlend && !(k.is_gvf() && self.config.guidance.is_scheduled())
        }) else {
            chunks.for_each(|(((x, y), ox), oy)| self.point_by_point(x, y, ox, oy));
            return Ok(BulkStats::default());
        };
        if let Some(law) = self.path_law(kind) {
            return self.on_path(law, true, xs, ys, out_x, out_y);
        }
        let prep = Prepared::<T>::new(self.config, &self.target);
        let obstacles = &self.config.obstacles[..];
        let part = self.part;
        chunks.for_each(|(((x, y), ox), oy)| {
            dispatch(&prep, kernel, kind, part, obstacles, x, y, ox, oy)
        });
        Ok(BulkStats::default())
    }

    /// A built-in law on a path other than a circle, or gvf-parametric on
    /// any path: the law for the path's batch evaluator. `None`: the circle
    /// code.
    fn path_law(&self, kind: LawKind) -> Option<PathLaw> {
        match kind {
            LawKind::GvfParametric => Some(PathLaw::GvfParametric(
                self.config.guidance.parametric_gains(),
            )),
            _ if self.config.circle_radius().is_some() => None,
            LawKind::GvfSum => Some(PathLaw::GvfSum),
            LawKind::GvfNormalized => Some(PathLaw::GvfNormalized),
            // Lyapunov flies circles only; refused by the scenario.
            // gvf-blend never comes here (point by point).
            LawKind::Lyapunov | LawKind::GvfBlend => None,
        }
    }

    /// Evaluates `law` with the path's batch evaluator.
    fn on_path<T: PathFloat>(
        &self,
        law: PathLaw,
        parallel: bool,
        xs: &[T],
        ys: &[T],
        out_x: &mut [T],
        out_y: &mut [T],
    ) -> Result<BulkStats, BulkError> {
        let path = self.config.path();
        // gvf-parametric pictures need each point's closest η.
        let geometry = match law {
            PathLaw::GvfParametric(_) => Some(
                self.config
                    .geometry_or_build()
                    .map_err(|e| BulkError::Path(e.to_string()))?,
            ),
            _ => None,
        };
        let spec = PathBulkSpec {
            config: self.config,
            target: self.target,
            path: &path,
            geometry: geometry.as_deref().or(self.config.geometry.as_deref()),
            law,
            part: self.part,
        };
        let stats = if parallel {
            spec.eval_par(xs, ys, out_x, out_y)
        } else {
            spec.eval(xs, ys, out_x, out_y)
        };
        stats.map_err(BulkError::from)
    }

    /// Any law, one point at a time, in f64 (a law of one's own).
    fn point_by_point<T: Real>(&self, xs: &[T], ys: &[T], ox: &mut [T], oy: &mut [T]) {
        for (((x, y), ox), oy) in xs.iter().zip(ys).zip(ox).zip(oy) {
            let p = glam::DVec2::new(x.to_f64(), y.to_f64());
            let v = self
                .config
                .part(self.law, self.part, &self.target, p)
                .unwrap_or_default();
            *ox = T::from_f64(v.x);
            *oy = T::from_f64(v.y);
        }
    }
}

/// The bandwidth bound for [`BulkSpec::eval_par`]: copies `xs → out_x` and
/// `ys → out_y` (the same bytes read and written) in the same chunks on the
/// same threads.
pub fn copy_par<T: Copy + Send + Sync>(xs: &[T], ys: &[T], out_x: &mut [T], out_y: &mut [T]) {
    xs.par_chunks(CHUNK)
        .zip(ys.par_chunks(CHUNK))
        .zip(out_x.par_chunks_mut(CHUNK))
        .zip(out_y.par_chunks_mut(CHUNK))
        .for_each(|(((x, y), ox), oy)| {
            ox.copy_from_slice(x);
            oy.copy_from_slice(y);
        });
}

#[expect(clippy::too_many_arguments)]
fn dispatch<T: Real>(
    prep: &Prepared<T>,
    kernel: Kernel,
    law: LawKind,
    part: Part,
    obstacles: &[Obstacle],
    xs: &[T],
    ys: &[T],
    ox: &mut [T],
    oy: &mut [T],
) {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx2") {
            use std::any::TypeId;
            let plain_law =
                matches!(part, Part::Law) || (part == Part::Total && obstacles.is_empty());
            if kernel == Kernel::Auto
                && law == LawKind::GvfSum
                && plain_law
                && TypeId::of::<T>() == TypeId::of::<f32>()
                && std::arch::is_x86_feature_detected!("fma")
            {
                // SAFETY: T is f32 (same TypeId), so these are the same types;
                // the CPU supports AVX2 and FMA, checked just above.
                unsafe {
                    let cast =
                        |v: &[T]| std::slice::from_raw_parts(v.as_ptr().cast::<f32>(), v.len());
                    let cast_mut = |v: &mut [T]| {
                        std::slice::from_raw_parts_mut(v.as_mut_ptr().cast::<f32>(), v.len())
                    };
                    let prep = &*(prep as *const Prepared<T>).cast::<Prepared<f32>>();
                    simd::gvf_sum_f32(
                        prep,
                        part == Part::Total,
                        cast(xs),
                        cast(ys),
                        cast_mut(ox),
                        cast_mut(oy),
                    );
                }
                return;
            }
            // SAFETY: the CPU supports AVX2, checked just above.
            unsafe { dispatch_avx2(prep, law, part, obstacles, xs, ys, ox, oy) };
            return;
        }
    }
    // Elsewhere only the generic code exists, whatever was asked.
    #[cfg(not(target_arch = "x86_64"))]
    let _ = kernel;
    dispatch_inline(prep, law, part, obstacles, xs, ys, ox, oy);
}

/// The hot path of the benchmark and the quiver, by hand: gvf-sum in f32,
/// eight points at a time with fused multiply-adds, `1/ρ²` by the
/// reciprocal estimate refined by one Newton step (relative error ~1e-7,
/// well inside the 1e-3 rad bound) instead of a division. The head and tail that
/// do not fill eight lanes go through the same SIMD code on a padded copy, so
/// a point's result never depends on where it falls in the slice.
#[cfg(target_arch = "x86_64")]
mod simd {
    use std::arch::x86_64::*;

    use super::super::law::Prepared;

    struct Consts {
        cx: __m256,
        cy: __m256,
        r2: __m256,
        k_conv: __m256,
        k_circ: __m256,
        lcx: __m256,
        lcy: __m256,
        min_pos: __m256,
        two: __m256,
        zero: __m256,
    }

    #[inline(always)]
    unsafe fn eight(c: &Consts, total: bool, x: __m256, y: __m256) -> (__m256, __m256) {
        // SAFETY (whole body): AVX/FMA arithmetic on registers, no memory access.
        unsafe {
            let dx = _mm256_sub_ps(x, c.cx);
            let dy = _mm256_sub_ps(y, c.cy);
            let rho2 = _mm256_fmadd_ps(dx, dx, _mm256_mul_ps(dy, dy));
            let den = _mm256_max_ps(rho2, c.min_pos);
            // 1/den: the estimate refined by one Newton step, r0 (2 − den r0).
            let r0 = _mm256_rcp_ps(den);
            let inv = _mm256_mul_ps(r0, _mm256_fnmadd_ps(den, r0, c.two));
            let num = _mm256_fmadd_ps(dx, c.lcx, _mm256_mul_ps(dy, c.lcy));
            let radial =
                _mm256_fmadd_ps(_mm256_sub_ps(rho2, c.r2), c.k_conv, _mm256_mul_ps(num, inv));
            let mut vx = _mm256_fmsub_ps(dx, radial, _mm256_mul_ps(c.k_circ, dy));
            let mut vy = _mm256_fmadd_ps(dy, radial, _mm256_mul_ps(c.k_circ, dx));
            // 0·(x + y) is 0 for finite x, y and NaN otherwise (or when the
            // sum overflows, which zeroes a vector of ~1e38: harmless).
            let z = _mm256_mul_ps(c.zero, _mm256_add_ps(vx, vy));
            let ok = _mm256_cmp_ps::<_CMP_EQ_OQ>(z, c.zero);
            vx = _mm256_and_ps(vx, ok);
            vy = _mm256_and_ps(vy, ok);
            if total {
                // û(V): zero stays zero.
                let l2 = _mm256_fmadd_ps(vx, vx, _mm256_mul_ps(vy, vy));
                let good = _mm256_and_ps(
                    _mm256_cmp_ps::<_CMP_GT_OQ>(l2, c.zero),
                    _mm256_cmp_ps::<_CMP_LT_OQ>(l2, _mm256_set1_ps(f32::INFINITY)),
                );
                let inv_len = _mm256_div_ps(_mm256_set1_ps(1.0), _mm256_sqrt_ps(l2));
                vx = _mm256_and_ps(_mm256_mul_ps(vx, inv_len), good);
                vy = _mm256_and_ps(_mm256_mul_ps(vy, inv_len), good);
            }
            (vx, vy)
        }
    }

    /// # Safety
    /// The CPU must support AVX2 and FMA; the four slices have the same length.
    #[target_feature(enable = "avx2,fma")]
    pub(super) unsafe fn gvf_sum_f32(
        p: &Prepared<f32>,
        total: bool,
        xs: &[f32],
        ys: &[f32],
        ox: &mut [f32],
        oy: &mut [f32],
    ) {
        let n = xs.len().min(ys.len()).min(ox.len()).min(oy.len());
        let c = Consts {
            cx: _mm256_set1_ps(p.center.x),
            cy: _mm256_set1_ps(p.center.y),
            r2: _mm256_set1_ps(p.r2),
            k_conv: _mm256_set1_ps(p.k_conv),
            k_circ: _mm256_set1_ps(p.k_circ),
            lcx: _mm256_set1_ps(p.l_cdot.x),
            lcy: _mm256_set1_ps(p.l_cdot.y),
            min_pos: _mm256_set1_ps(f32::MIN_POSITIVE),
            two: _mm256_set1_ps(2.0),
            zero: _mm256_setzero_ps(),
        };
        // Padded lanes for the part that does not fill eight.
        let partial = |range: std::ops::Range<usize>, ox: &mut [f32], oy: &mut [f32]| {
            let (mut bx, mut by) = ([0.0f32; 8], [0.0f32; 8]);
            let len = range.len();
            bx[..len].copy_from_slice(&xs[range.clone()]);
            by[..len].copy_from_slice(&ys[range.clone()]);
            // SAFETY: AVX2 is enabled here; the buffers hold eight floats.
            let (vx, vy) = unsafe {
                eight(
                    &c,
                    total,
                    _mm256_loadu_ps(bx.as_ptr()),
                    _mm256_loadu_ps(by.as_ptr()),
                )
            };
            // SAFETY: as above.
            unsafe {
                _mm256_storeu_ps(bx.as_mut_ptr(), vx);
                _mm256_storeu_ps(by.as_mut_ptr(), vy);
            }
            ox[range.clone()].copy_from_slice(&bx[..len]);
            oy[range].copy_from_slice(&by[..len]);
        };
        // Up to where out_x is 32-byte aligned, so its stores do not split
        // cache lines.
        let head = (ox.as_ptr().align_offset(32)).min(n);
        let mut i = 0;
        while i < head {
            let end = (i + 8).min(head);
            partial(i..end, ox, oy);
            i = end;
        }
        // Two independent groups per turn: the chain through one group is
        // long, so interleaving two keeps the FP units busy.
        while i + 16 <= n {
            // SAFETY: i + 16 ≤ n, and every slice has at least n elements.
            unsafe {
                let (ax, ay) = eight(
                    &c,
                    total,
                    _mm256_loadu_ps(xs.as_ptr().add(i)),
                    _mm256_loadu_ps(ys.as_ptr().add(i)),
                );
                let (bx, by) = eight(
                    &c,
                    total,
                    _mm256_loadu_ps(xs.as_ptr().add(i + 8)),
                    _mm256_loadu_ps(ys.as_ptr().add(i + 8)),
                );
                _mm256_storeu_ps(ox.as_mut_ptr().add(i), ax);
                _mm256_storeu_ps(oy.as_mut_ptr().add(i), ay);
                _mm256_storeu_ps(ox.as_mut_ptr().add(i + 8), bx);
                _mm256_storeu_ps(oy.as_mut_ptr().add(i + 8), by);
            }
            i += 16;
        }
        while i + 8 <= n {
            // SAFETY: i + 8 ≤ n, and every slice has at least n elements.
            unsafe {
                let (vx, vy) = eight(
                    &c,
                    total,
                    _mm256_loadu_ps(xs.as_ptr().add(i)),
                    _mm256_loadu_ps(ys.as_ptr().add(i)),
                );
                _mm256_storeu_ps(ox.as_mut_ptr().add(i), vx);
                _mm256_storeu_ps(oy.as_mut_ptr().add(i), vy);
            }
            i += 8;
        }
        if i < n {
            partial(i..n, ox, oy);
        }
    }
}

/// # Safety
/// The CPU must support AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[expect(clippy::too_many_arguments)]
unsafe fn dispatch_avx2<T: Real>(
    prep: &Prepared<T>,
    law: LawKind,
    part: Part,
    obstacles: &[Obstacle],
    xs: &[T],
    ys: &[T],
    ox: &mut [T],
    oy: &mut [T],
) {
    dispatch_inline(prep, law, part, obstacles, xs, ys, ox, oy);
}

/// Specialises the loop for each (law, part) so that the branch on them is
/// outside it; with no obstacles the repulsion drops out too.
#[inline(always)]
#[expect(clippy::too_many_arguments)]
fn dispatch_inline<T: Real>(
    prep: &Prepared<T>,
    law: LawKind,
    part: Part,
    obstacles: &[Obstacle],
    xs: &[T],
    ys: &[T],
    ox: &mut [T],
    oy: &mut [T],
) {
    let n = xs.len();
    let (ys, ox, oy) = (&ys[..n], &mut ox[..n], &mut oy[..n]);
    // The loop is written out in each arm (no closure in between, which the
    // compiler would not inline into the AVX2 copy).
    macro_rules! arms {
        ($obs:expr; $(($l:ident, $p:ident)),* $(,)?) => {
            match (law, part) {
                $((LawKind::$l, Part::$p) => {
                    for i in 0..n {
                        let v = prep.eval_unscheduled(LawKind::$l, Part::$p, $obs, V2::new(xs[i], ys[i]));
                        ox[i] = v.x;
                        oy[i] = v.y;
                    }
                })*
                // gvf-parametric carries η: the path batch evaluates it;
                // gvf-blend is evaluated point by point.
                (LawKind::GvfParametric | LawKind::GvfBlend, _) => {
                    ox.fill(T::ZERO);
                    oy.fill(T::ZERO);
                }
            }
        };
    }
    macro_rules! all_arms {
        ($obs:expr) => {
            arms!($obs;
                (GvfSum, Total), (GvfSum, Law), (GvfSum, Convergence),
                (GvfSum, Circulation), (GvfSum, TimeVarying), (GvfSum, Repulsion),
                (GvfNormalized, Total), (GvfNormalized, Law), (GvfNormalized, Convergence),
                (GvfNormalized, Circulation), (GvfNormalized, TimeVarying),
                (GvfNormalized, Repulsion),
                (Lyapunov, Total), (Lyapunov, Law), (Lyapunov, Convergence),
                (Lyapunov, Circulation), (Lyapunov, TimeVarying), (Lyapunov, Repulsion),
            )
        };
    }
    if obstacles.is_empty() {
        all_arms!(&[])
    } else {
        all_arms!(obstacles)
    }
}
