use std::ops::{Add, Div, Mul, Neg, Sub};

/// The floating-point type the field maths is written over: `f64` for the
/// simulation, `f32` (or `f64`) for the batch evaluator.
pub trait Real:
    Copy
    + PartialOrd
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + Send
    + Sync
    + 'static
{
    /// 0.
    const ZERO: Self;
    /// 1.
    const ONE: Self;
    /// 2.
    const TWO: Self;
    /// π.
    const PI: Self;
    /// The smallest positive normal number.
    const MIN_POSITIVE: Self;
    /// Converts (rounding) from f64.
    fn from_f64(v: f64) -> Self;
    /// Widens to f64.
    fn to_f64(self) -> f64;
    /// Square root.
    fn sqrt(self) -> Self;
    /// `e^self`.
    fn exp(self) -> Self;
    /// Neither NaN nor infinite.
    fn is_finite(self) -> bool;
    /// The larger of the two (the other one if either is NaN).
    fn max(self, other: Self) -> Self;
}

macro_rules! impl_real {
    ($t:ty, $pi:expr) => {
        impl Real for $t {
            const ZERO: Self = 0.0;
            const ONE: Self = 1.0;
            const TWO: Self = 2.0;
            const PI: Self = $pi;
            const MIN_POSITIVE: Self = <$t>::MIN_POSITIVE;
            #[inline(always)]
            fn from_f64(v: f64) -> Self {
                v as $t
            }
            #[inline(always)]
            fn to_f64(self) -> f64 {
                self as f64
            }
            #[inline(always)]
            fn sqrt(self) -> Self {
                <$t>::sqrt(self)
            }
            #[inline(always)]
            fn exp(self) -> Self {
                <$t>::exp(self)
            }
            #[inline(always)]
            fn is_finite(self) -> bool {
                <$t>::is_finite(self)
            }
            #[inline(always)]
            fn max(self, other: Self) -> Self {
                <$t>::max(self, other)
            }
        }
    };
}

impl_real!(f32, std::f32::consts::PI);
impl_real!(f64, std::f64::consts::PI);

/// A horizontal vector over [`Real`]; the public API speaks `glam::DVec2`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct V2<T> {
    pub x: T,
    pub y: T,
}

impl<T: Real> V2<T> {
    pub const ZERO: Self = Self {
        x: T::ZERO,
        y: T::ZERO,
    };

    #[inline(always)]
    pub fn new(x: T, y: T) -> Self {
        Self { x, y }
    }

    #[inline(always)]
    pub fn dot(self, o: Self) -> T {
        self.x * o.x + self.y * o.y
    }

    #[inline(always)]
    pub fn length_squared(self) -> T {
        self.dot(self)
    }

    #[inline(always)]
    pub fn scale(self, s: T) -> Self {
        Self::new(self.x * s, self.y * s)
    }

    #[inline(always)]
    pub fn add(self, o: Self) -> Self {
        Self::new(self.x + o.x, self.y + o.y)
    }

    #[inline(always)]
    pub fn sub(self, o: Self) -> Self {
        Self::new(self.x - o.x, self.y - o.y)
    }

    /// `û(v)`, with `û(0) = 0`.
    #[inline(always)]
    pub fn normalize_or_zero(self) -> Self {
        let l2 = self.length_squared();
        let ok = (l2 > T::ZERO) & l2.is_finite();
        self.scale(T::ONE / l2.sqrt()).keep_if(ok)
    }

    /// The vector itself when both components are finite, else zero.
    #[inline(always)]
    pub fn finite_or_zero(self) -> Self {
        // `0·x` is 0 for a finite x and NaN otherwise: one compare for both.
        self.keep_if(T::ZERO * self.x + T::ZERO * self.y == T::ZERO)
    }

    /// `self` if `keep`, else zero. Everything here is written as such
    /// selects of values computed unconditionally (no early returns, no
    /// short-circuit `&&`), so the batch loops vectorise.
    #[inline(always)]
    pub fn keep_if(self, keep: bool) -> Self {
        Self::new(
            if keep { self.x } else { T::ZERO },
            if keep { self.y } else { T::ZERO },
        )
    }
}

impl V2<f64> {
    #[inline(always)]
    pub fn from_glam(v: glam::DVec2) -> Self {
        Self::new(v.x, v.y)
    }

    #[inline(always)]
    pub fn to_glam(self) -> glam::DVec2 {
        glam::DVec2::new(self.x, self.y)
    }
}
