//! Magnitude → colour: the viridis colormap (perceptually uniform; the
//! control points are matplotlib's `viridis` sampled at 33 evenly spaced
//! points, a CC0 table) on a linear or log10 scale.
//!
//! The shader interpolates the same table the same way as [`viridis`], so a
//! test can predict an arrow's pixel colour.

use serde::{Deserialize, Serialize};

/// How magnitudes map onto the colormap.
#[derive(
    Clone,
    Copy,
    Debug,
    PartialEq,
    Eq,
    Default,
    Serialize,
    Deserialize,
    strum::VariantArray,
    strum::IntoStaticStr,
    strum::EnumString,
    strum::Display,
)]
#[serde(rename_all = "kebab-case")]
#[strum(serialize_all = "kebab-case")]
pub enum ColorScale {
    /// `t = (m − lo) / (hi − lo)`.
    Linear,
    /// `t = (log10 m − log10 lo) / (log10 hi − log10 lo)` (the default: the
    /// GVF parts span decades).
    #[default]
    Log,
}

impl ColorScale {
    /// The position in `[0, 1]` of magnitude `m` on a colormap spanning
    /// `range` (what the shader computes; f32 like it).
    pub fn normalize(self, m: f32, range: [f32; 2]) -> f32 {
        let (lo, hi) = (range[0], range[1]);
        let t = match self {
            Self::Linear => (m - lo) / (hi - lo),
            Self::Log => {
                let m = m.max(lo);
                (m.log10() - lo.log10()) / (hi.log10() - lo.log10())
            }
        };
        if t.is_finite() {
            t.clamp(0.0, 1.0)
        } else {
            0.0
        }
    }
}

impl crate::choice::Choice for ColorScale {}

/// Number of control points of the colour map table (the GPU's `Globals::lut` too).
pub const LUT_LEN: usize = 33;

/// viridis at 33 evenly spaced points, sRGB.
pub const VIRIDIS: [[f32; 3]; LUT_LEN] = [
    [0.2670, 0.0049, 0.3294],
    [0.2770, 0.0503, 0.3757],
    [0.2823, 0.0950, 0.4173],
    [0.2829, 0.1359, 0.4534],
    [0.2788, 0.1755, 0.4834],
    [0.2706, 0.2141, 0.5071],
    [0.2590, 0.2515, 0.5247],
    [0.2450, 0.2877, 0.5373],
    [0.2297, 0.3224, 0.5457],
    [0.2143, 0.3556, 0.5512],
    [0.1994, 0.3876, 0.5546],
    [0.1856, 0.4186, 0.5568],
    [0.1727, 0.4488, 0.5579],
    [0.1607, 0.4785, 0.5581],
    [0.1490, 0.5081, 0.5573],
    [0.1378, 0.5375, 0.5549],
    [0.1276, 0.5669, 0.5506],
    [0.1206, 0.5964, 0.5436],
    [0.1206, 0.6258, 0.5335],
    [0.1323, 0.6550, 0.5197],
    [0.1579, 0.6838, 0.5017],
    [0.1966, 0.7118, 0.4792],
    [0.2461, 0.7389, 0.4520],
    [0.3041, 0.7647, 0.4199],
    [0.3692, 0.7889, 0.3829],
    [0.4401, 0.8111, 0.3410],
    [0.5160, 0.8312, 0.2943],
    [0.5958, 0.8487, 0.2433],
    [0.6785, 0.8637, 0.1895],
    [0.7624, 0.8764, 0.1371],
    [0.8456, 0.8873, 0.0997],
    [0.9261, 0.8973, 0.1041],
    [0.9932, 0.9062, 0.1439],
];

/// viridis at `t ∈ [0, 1]` (clamped), sRGB, linearly interpolated between
/// the control points exactly as `quiver.wgsl` does.
pub fn viridis(t: f32) -> [f32; 3] {
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let x = t * (LUT_LEN - 1) as f32;
    let i = (x.floor() as usize).min(LUT_LEN - 2);
    let f = x - i as f32;
    let (a, b) = (VIRIDIS[i], VIRIDIS[i + 1]);
    [
        a[0] + (b[0] - a[0]) * f,
        a[1] + (b[1] - a[1]) * f,
        a[2] + (b[2] - a[2]) * f,
    ]
}

/// The table as the uniform holds it (alpha 1).
pub fn lut() -> [[f32; 4]; LUT_LEN] {
    VIRIDIS.map(|[r, g, b]| [r, g, b, 1.0])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ends_and_midpoints() {
        assert_eq!(viridis(0.0), VIRIDIS[0]);
        assert_eq!(viridis(1.0), VIRIDIS[LUT_LEN - 1]);
        assert_eq!(viridis(0.5), VIRIDIS[16]);
        assert_eq!(ColorScale::Log.normalize(10.0, [1.0, 100.0]), 0.5);
        assert_eq!(ColorScale::Linear.normalize(50.5, [1.0, 100.0]), 0.5);
        assert_eq!(ColorScale::Log.normalize(0.0, [1.0, 100.0]), 0.0);
    }
}
