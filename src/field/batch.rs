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
//! not near zero (tested in `tests/batch_matches_scalar.rs`).
//!
//! Each point is independent, so the parallel variants give bit-identical
//! results for any thread count.

use rayon::prelude::*;

use super::law::{FieldConfig, LawKind, Part, Prepared, TargetState};
use super::obstacle::Obstacle;
use super::real::{Real, V2};

/// Why a batch could not be evaluated.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum BatchError {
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
        law: &'static str,
        /// The part's name.
        part: &'static str,
    },
}

/// Points per parallel task: large enough to amortise scheduling, small
/// enough to balance two cores.
const CHUNK: usize = 1 << 14;

/// What to evaluate: a built-in law's part with the field's constants at one
/// instant.
#[derive(Clone, Copy, Debug)]
pub struct BatchSpec<'a> {
    /// Parameters and obstacles.
    pub config: &'a FieldConfig,
    /// The target's state.
    pub target: TargetState,
    /// Which law.
    pub law: LawKind,
    /// Which part.
    pub part: Part,
}

impl BatchSpec<'_> {
    fn check<T>(&self, xs: &[T], ys: &[T], ox: &[T], oy: &[T]) -> Result<(), BatchError> {
        if !self.part.applies_to(self.law) {
            return Err(BatchError::PartNotForLaw {
                law: self.law.name(),
                part: self.part.name(),
            });
        }
        let n = xs.len();
        if ys.len() != n || ox.len() != n || oy.len() != n {
            return Err(BatchError::LengthMismatch {
                xs: n,
                ys: ys.len(),
                out_x: ox.len(),
                out_y: oy.len(),
            });
        }
        Ok(())
    }

    /// Evaluates on one thread.
    pub fn eval<T: Real>(
        &self,
        xs: &[T],
        ys: &[T],
        out_x: &mut [T],
        out_y: &mut [T],
    ) -> Result<(), BatchError> {
        self.check(xs, ys, out_x, out_y)?;
        let prep = Prepared::<T>::new(self.config, &self.target);
        dispatch(
            &prep,
            self.law,
            self.part,
            &self.config.obstacles,
            xs,
            ys,
            out_x,
            out_y,
        );
        Ok(())
    }

    /// Evaluates on rayon's thread pool (identical results to [`Self::eval`]).
    pub fn eval_par<T: Real>(
        &self,
        xs: &[T],
        ys: &[T],
        out_x: &mut [T],
        out_y: &mut [T],
    ) -> Result<(), BatchError> {
        self.check(xs, ys, out_x, out_y)?;
        let prep = Prepared::<T>::new(self.config, &self.target);
        let obstacles = &self.config.obstacles[..];
        let (law, part) = (self.law, self.part);
        xs.par_chunks(CHUNK)
            .zip(ys.par_chunks(CHUNK))
            .zip(out_x.par_chunks_mut(CHUNK))
            .zip(out_y.par_chunks_mut(CHUNK))
            .for_each(|(((x, y), ox), oy)| dispatch(&prep, law, part, obstacles, x, y, ox, oy));
        Ok(())
    }
}

/// The bandwidth bound for [`BatchSpec::eval_par`]: copies `xs → out_x` and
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

#[allow(clippy::too_many_arguments)]
fn dispatch<T: Real>(
    prep: &Prepared<T>,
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
            // SAFETY: the CPU supports AVX2, checked just above.
            unsafe { dispatch_avx2(prep, law, part, obstacles, xs, ys, ox, oy) };
            return;
        }
    }
    dispatch_inline(prep, law, part, obstacles, xs, ys, ox, oy);
}

/// # Safety
/// The CPU must support AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[allow(clippy::too_many_arguments)]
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
#[allow(clippy::too_many_arguments)]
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
                        let v = prep.eval(LawKind::$l, Part::$p, $obs, V2::new(xs[i], ys[i]));
                        ox[i] = v.x;
                        oy[i] = v.y;
                    }
                })*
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
