//! Distance-scheduled gains (maths §13.2): a gain of the Gonçalves laws as a
//! piecewise-linear function of the distance `|e|` to the path.
//!
//! A schedule is at most [`MAX_KNOTS`] knots `[distance, value]`, held in a
//! fixed array so that [`crate::field::GuidanceParams`] stays `Copy` and a
//! step's field constants carry it by value. No knots: the constant gain.

use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::decl::{Decl, Invalid, Node, Slot, fmt_num};

/// The most knots a schedule may have.
pub const MAX_KNOTS: usize = 8;

/// A gain as a function of the distance to the path: linear between knots,
/// the first knot's value before it and the last one's after it (`[]`: no
/// schedule, the constant gain).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Schedule {
    knots: [[f64; 2]; MAX_KNOTS],
    len: usize,
}

impl Schedule {
    /// The schedule of `knots` (`[distance, value]`, distances increasing);
    /// `None` when there are more than [`MAX_KNOTS`].
    pub fn new(knots: &[[f64; 2]]) -> Option<Self> {
        if knots.len() > MAX_KNOTS {
            return None;
        }
        let mut s = Self::default();
        s.knots[..knots.len()].copy_from_slice(knots);
        s.len = knots.len();
        Some(s)
    }

    /// Its knots.
    pub fn knots(&self) -> &[[f64; 2]] {
        &self.knots[..self.len]
    }

    /// No knots: the gain is constant.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The gain at distance `d = |e|` (`constant` where there are no
    /// knots; a NaN distance takes the first knot's value).
    ///
    /// ```
    /// use circumnav::field::schedule::Schedule;
    /// let s = Schedule::new(&[[0.5, 4.0], [2.5, 0.0]]).unwrap();
    /// assert_eq!(s.at(0.0, 1.0), 4.0);
    /// assert_eq!(s.at(1.0, 1.0), 3.0);
    /// assert_eq!(s.at(9.0, 1.0), 0.0);
    /// ```
    pub fn at(&self, d: f64, constant: f64) -> f64 {
        let k = self.knots();
        let Some((first, last)) = k.first().zip(k.last()) else {
            return constant;
        };
        if d.is_nan() || d <= first[0] {
            return first[1];
        }
        if d >= last[0] {
            return last[1];
        }
        for w in k.windows(2) {
            let ([d0, v0], [d1, v1]) = (w[0], w[1]);
            if d < d1 {
                return v0 + (v1 - v0) * ((d - d0) / (d1 - d0));
            }
        }
        last[1]
    }
}

impl Serialize for Schedule {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.knots().serialize(s)
    }
}

impl<'de> Deserialize<'de> for Schedule {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let knots = Vec::<[f64; 2]>::deserialize(d)?;
        Self::new(&knots).ok_or_else(|| {
            serde::de::Error::custom(format!(
                "{} knots: a schedule has at most {MAX_KNOTS}",
                knots.len()
            ))
        })
    }
}

impl Node for Schedule {
    fn slot(&mut self) -> Slot<'_> {
        Slot::Knots(&mut self.knots[..self.len], MAX_KNOTS)
    }
    fn check(&self, _: &Decl, at: &str) -> Result<(), Invalid> {
        let bad = |i: usize, why: &str| {
            let [d, v] = self.knots[i];
            Err(Invalid::new(
                format!("{at}[{i}]"),
                format!("[{}, {}]", fmt_num(d), fmt_num(v)),
                why,
            ))
        };
        for (i, &[d, v]) in self.knots().iter().enumerate() {
            let ok = |x: f64| x.is_finite() && (0.0..=crate::decl::MAX_MAGNITUDE).contains(&x);
            if !ok(d) || !ok(v) {
                return bad(
                    i,
                    "a knot is [distance, value], both numbers ≥ 0 and at most 1e9",
                );
            }
            if i > 0 && d <= self.knots[i - 1][0] {
                return bad(i, "the knots' distances must increase");
            }
        }
        Ok(())
    }
    fn show(&self, _: &Decl) -> String {
        if self.is_empty() {
            return String::new();
        }
        let k: Vec<String> = self
            .knots()
            .iter()
            .map(|[d, v]| format!("[{}, {}]", fmt_num(*d), fmt_num(*v)))
            .collect();
        format!("[{}]", k.join(", "))
    }
    fn kind(&self) -> String {
        format!("list of at most {MAX_KNOTS} `[distance, value]`")
    }
}
