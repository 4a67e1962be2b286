//! The one view transform: which world rectangle fills the picture, in
//! every output (the app's view, the PNG's plot, the GPU's viewport), and
//! the axes' tick positions over it. Plain maths; the screen side (egui
//! points: `to_screen`, `to_world`, zoom and pan about a pointer) is in
//! [`super::painter`], beside the rest of what needs egui.

use glam::DVec2;

/// Which world rectangle fills the picture's rectangle: `x` and `y` are the
/// world coordinates at its left/right and bottom/top edges (y up on
/// screen). The mapping is affine per axis; [`WorldView::fit`] gives equal
/// scales on both axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WorldView {
    /// World x at the left and right edges.
    pub x: [f64; 2],
    /// World y at the bottom and top edges.
    pub y: [f64; 2],
}

/// Height over width of a picture `size` (1 for an empty one).
fn aspect(size: [f32; 2]) -> f64 {
    if size[0] > 0.0 {
        f64::from(size[1] / size[0])
    } else {
        1.0
    }
}

impl WorldView {
    /// A view of exactly this extent.
    pub fn from_extent(x0: f64, x1: f64, y0: f64, y1: f64) -> Self {
        Self {
            x: [x0, x1],
            y: [y0, y1],
        }
    }

    /// A view centred on `center`, `half_width` world units either side
    /// horizontally, the height following the aspect of a picture `size`
    /// (width, height) so both axes have the same scale.
    pub fn fit(center: DVec2, half_width: f64, size: [f32; 2]) -> Self {
        let hh = half_width * aspect(size);
        Self::from_extent(
            center.x - half_width,
            center.x + half_width,
            center.y - hh,
            center.y + hh,
        )
    }

    /// The smallest view with equal scales that holds `[x0, x1] × [y0, y1]`
    /// in a picture of `size`, centred on it.
    pub fn fit_extent(x0: f64, x1: f64, y0: f64, y1: f64, size: [f32; 2]) -> Self {
        let c = DVec2::new((x0 + x1) / 2.0, (y0 + y1) / 2.0);
        let (w, h) = ((x1 - x0).abs() / 2.0, (y1 - y0).abs() / 2.0);
        let hw = w.max(h / aspect(size).max(1e-9));
        Self::fit(c, hw, size)
    }

    /// The view's centre in world coordinates.
    pub fn center(&self) -> DVec2 {
        DVec2::new((self.x[0] + self.x[1]) / 2.0, (self.y[0] + self.y[1]) / 2.0)
    }

    /// Width and height in world units.
    pub fn size(&self) -> DVec2 {
        DVec2::new(self.x[1] - self.x[0], self.y[1] - self.y[0])
    }

    /// Where a world point lands in a picture of `size` pixels (or points):
    /// x from the left, y from the top.
    pub fn to_pixels(&self, size: [f32; 2], p: DVec2) -> [f32; 2] {
        let s = self.size();
        let u = (p.x - self.x[0]) / s.x;
        let v = (p.y - self.y[0]) / s.y;
        let [w, h] = size.map(f64::from);
        [(u * w) as f32, ((1.0 - v) * h) as f32]
    }

    /// The grid and tick positions along x and y: about eight a side, at a
    /// "nice" step ([`nice_ticks`]).
    pub fn ticks(&self) -> [Vec<f64>; 2] {
        [
            nice_ticks(self.x[0], self.x[1], 8),
            nice_ticks(self.y[0], self.y[1], 8),
        ]
    }
}

/// Tick positions in `[lo, hi]` at a "nice" step (1, 2 or 5 × 10ᵏ), about
/// `approx` of them.
pub fn nice_ticks(lo: f64, hi: f64, approx: usize) -> Vec<f64> {
    let (lo, hi) = (lo.min(hi), lo.max(hi));
    let span = hi - lo;
    if !(span.is_finite() && span > 0.0) || approx == 0 {
        return Vec::new();
    }
    let raw = span / approx as f64;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * mag)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * mag);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last)
        .map(|k| {
            let v = k as f64 * step;
            if v.abs() < step * 1e-9 { 0.0 } else { v }
        })
        .collect()
}

/// A tick label with no more digits than the step needs.
pub fn tick_label(v: f64, step: f64) -> String {
    let decimals = if step >= 1.0 {
        0
    } else {
        (-step.log10().floor()) as usize
    };
    format!("{v:.decimals$}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_nice() {
        assert_eq!(
            nice_ticks(-10.0, 10.0, 4),
            vec![-10.0, -5.0, 0.0, 5.0, 10.0]
        );
        assert_eq!(nice_ticks(0.0, 1.0, 5).len(), 6);
        assert!(nice_ticks(1.0, 1.0, 5).is_empty());
    }

    #[test]
    fn fit_keeps_scales_equal_and_pixels_follow() {
        let v = WorldView::fit(DVec2::new(1.0, 2.0), 10.0, [400.0, 200.0]);
        assert_eq!(v.size(), DVec2::new(20.0, 10.0));
        assert_eq!(
            v.to_pixels([400.0, 200.0], DVec2::new(1.0, 2.0)),
            [200.0, 100.0]
        );
        assert_eq!(
            v.to_pixels([400.0, 200.0], DVec2::new(-9.0, 7.0)),
            [0.0, 0.0]
        );
    }
}
