//! The quiver's data: one [`ArrowInstance`] per grid point, the field
//! evaluated on the CPU by [`crate::field::bulk`] in f32 (the very maths the
//! simulation runs), so the arrows show exactly the field `src/field`
//! computes; and how every output draws an arrow: its length
//! ([`Quiver::drawn_fraction`]), colour ([`Quiver::color`]), proportions
//! ([`ARROW`]) and level of detail ([`lod_for_length`]). The GPU shader
//! (`quiver.wgsl`) reads the same proportions from its uniform; egui's
//! painter and the recorder call these functions.

use serde::{Deserialize, Serialize};

use crate::field::bulk::BulkSpec;

use super::WorldView;
use super::colormap::{self, ColorScale};
use super::palette::Rgba;
use crate::field::bulk::BulkError;

/// One arrow of the quiver: an instance (WGSL `ArrowInstance`, 24 bytes).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "app", derive(bytemuck::Pod, bytemuck::Zeroable))]
pub struct ArrowInstance {
    /// The grid point (the arrow's middle), world coordinates.
    pub position: [f32; 2],
    /// The field vector there (its direction is drawn; zero: no arrow).
    pub vector: [f32; 2],
    /// `|vector|`, the horizontal length, for colour and scaled length.
    pub magnitude: f32,
    /// Padding to a multiple of 8 bytes.
    pub _pad: f32,
}

/// Why a quiver could not be computed.
#[derive(Debug, thiserror::Error)]
pub enum QuiverError {
    /// A grid of 0 or above [`MAX_GRID`] points a side.
    #[error("grid {0} is not allowed: it must be 1 to {max} arrows a side", max = MAX_GRID)]
    BadGrid(u32),
    /// The part does not exist for the law, or the slices mismatch.
    #[error(transparent)]
    Bulk(#[from] BulkError),
}

/// The most arrows a side (`--grid`): 2048² ≈ 4.2 M arrows, 100 MB of
/// instances, under wgpu's default 256 MB buffer limit.
pub const MAX_GRID: u32 = 2048;

/// An arrow's proportions, as fractions of its drawn length: one set for
/// every output.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArrowShape {
    /// Half the shaft's width.
    pub shaft_half_width: f32,
    /// The thinnest half-width of a shaft, pixels.
    pub min_half_width_px: f32,
    /// The head's length.
    pub head_length: f32,
    /// Half the head's width (at least twice the shaft's half-width).
    pub head_half_width: f32,
}

/// The arrows' proportions everywhere (the GPU's uniform carries them to
/// `quiver.wgsl`).
pub const ARROW: ArrowShape = ArrowShape {
    shaft_half_width: 0.06,
    min_half_width_px: 0.5,
    head_length: 0.35,
    head_half_width: 0.18,
};

impl ArrowShape {
    /// Shaft and head half-widths and head length, pixels, of an arrow
    /// `len_px` long.
    fn widths(&self, len_px: f32) -> (f32, f32, f32) {
        let shaft = (self.shaft_half_width * len_px).max(self.min_half_width_px);
        let head = (self.head_half_width * len_px).max(2.0 * shaft);
        (shaft, head, self.head_length * len_px)
    }

    /// A full arrow `len_px` long as three triangles (the shaft's two, the
    /// head's), in its own frame in pixels: x along the arrow from the
    /// tail (0) to the tip (`len_px`), y across. `quiver.wgsl` makes the
    /// same nine vertices.
    pub fn full(&self, len_px: f32) -> [[[f32; 2]; 3]; 3] {
        let (w, hw, hl) = self.widths(len_px);
        let sl = len_px - hl;
        [
            [[0.0, -w], [sl, -w], [sl, w]],
            [[0.0, -w], [sl, w], [0.0, w]],
            [[sl, -hw], [len_px, 0.0], [sl, hw]],
        ]
    }

    /// A needle (an arrow too short for a head): one triangle from a tail
    /// as wide as the head to the tip, in the frame of [`Self::full`].
    pub fn needle(&self, len_px: f32) -> [[f32; 2]; 3] {
        let (_, hw, _) = self.widths(len_px);
        [[0.0, -hw], [len_px, 0.0], [0.0, hw]]
    }
}

/// Arrows at least this many pixels long are drawn in full (shaft and
/// head).
pub const FULL_ARROW_MIN_PX: f32 = 6.0;
/// Arrows at least this long (and shorter than [`FULL_ARROW_MIN_PX`]) are
/// drawn as needles (one triangle, tail to tip); shorter ones as pixel
/// fills (each pixel shows the colour of the arrow whose grid cell holds
/// it).
pub const NEEDLE_MIN_PX: f32 = 3.0;

/// How a quiver whose full-length arrows are `len_px` pixels long is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Lod {
    /// Shaft and head.
    Full,
    /// One triangle, tail to tip.
    Needle,
    /// Each pixel in the colour of the arrow whose grid cell holds it.
    Fill,
}

/// The level of detail for arrows `len_px` pixels long at full length: a
/// head a few pixels long cannot be drawn; a 1024² grid in 800 pixels has
/// arrows under one pixel long.
pub fn lod_for_length(len_px: f32) -> Lod {
    if len_px.is_nan() || len_px < NEEDLE_MIN_PX {
        Lod::Fill
    } else if len_px < FULL_ARROW_MIN_PX {
        Lod::Needle
    } else {
        Lod::Full
    }
}

/// Unit-length arrows or arrows scaled by magnitude.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ArrowMode {
    /// Every arrow the same length (the paper's "normalized vectors for
    /// viewing"); the colour carries the magnitude.
    #[default]
    Unit,
    /// Length proportional to magnitude, clamped: at most the full length
    /// (reached at [`Quiver::scale_ref`], the 90th percentile of the
    /// magnitudes), at least [`QuiverStyle::min_length_fraction`] of it, so
    /// every arrow stays readable.
    Scaled,
}

/// How the quiver looks.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct QuiverStyle {
    /// Unit or scaled arrows.
    pub arrows: ArrowMode,
    /// Linear or log colour scale.
    pub color_scale: ColorScale,
    /// The magnitudes at the colormap's ends; `None`: the smallest and
    /// largest non-zero magnitude on the grid.
    pub color_range: Option<[f32; 2]>,
    /// Full arrow length as a fraction of the grid spacing.
    pub length_fraction: f32,
    /// Scaled mode: the shortest arrow as a fraction of the full length.
    pub min_length_fraction: f32,
}

impl Default for QuiverStyle {
    fn default() -> Self {
        Self {
            arrows: ArrowMode::Unit,
            color_scale: ColorScale::Log,
            color_range: None,
            length_fraction: 0.85,
            min_length_fraction: 0.2,
        }
    }
}

/// Where the arrows stand: `nx × ny` points at the centres of equal cells
/// of `[x0, x1] × [y0, y1]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct QuiverGrid {
    /// x range.
    pub x: [f64; 2],
    /// y range.
    pub y: [f64; 2],
    /// Points along x.
    pub nx: u32,
    /// Points along y.
    pub ny: u32,
}

impl QuiverGrid {
    /// `n × n` points over the view.
    pub fn covering(view: &WorldView, n: u32) -> Self {
        Self {
            x: view.x,
            y: view.y,
            nx: n,
            ny: n,
        }
    }

    /// Cell size along x and y.
    pub fn spacing(&self) -> [f64; 2] {
        [
            (self.x[1] - self.x[0]) / f64::from(self.nx.max(1)),
            (self.y[1] - self.y[0]) / f64::from(self.ny.max(1)),
        ]
    }

    /// The `(i, j)` point (column `i` from the left, row `j` from the
    /// bottom), in f64.
    pub fn point(&self, i: u32, j: u32) -> glam::DVec2 {
        let [dx, dy] = self.spacing();
        glam::DVec2::new(
            self.x[0] + (f64::from(i) + 0.5) * dx,
            self.y[0] + (f64::from(j) + 0.5) * dy,
        )
    }

    /// Fails for 0 or more than [`MAX_GRID`] points a side.
    pub fn check(&self) -> Result<(), QuiverError> {
        for n in [self.nx, self.ny] {
            if n == 0 || n > MAX_GRID {
                return Err(QuiverError::BadGrid(n));
            }
        }
        Ok(())
    }

    /// The points as f32 structures of arrays, row by row from the bottom.
    pub fn points_f32(&self) -> (Vec<f32>, Vec<f32>) {
        let n = self.nx as usize * self.ny as usize;
        let (mut xs, mut ys) = (Vec::with_capacity(n), Vec::with_capacity(n));
        for j in 0..self.ny {
            for i in 0..self.nx {
                let p = self.point(i, j);
                xs.push(p.x as f32);
                ys.push(p.y as f32);
            }
        }
        (xs, ys)
    }
}

/// A quiver ready to draw.
#[derive(Clone, Debug)]
pub struct Quiver {
    /// One per grid point, row by row from the bottom (index `j·nx + i`).
    pub arrows: Vec<ArrowInstance>,
    /// The grid.
    pub grid: QuiverGrid,
    /// The style.
    pub style: QuiverStyle,
    /// The resolved colour range (low > 0 for the log scale).
    pub color_range: [f32; 2],
    /// Scaled mode: the magnitude drawn at full length.
    pub scale_ref: f32,
}

impl Quiver {
    /// Evaluates `spec` on the grid (in parallel, f32) and builds the arrows.
    pub fn compute(
        spec: &BulkSpec<'_>,
        grid: &QuiverGrid,
        style: &QuiverStyle,
    ) -> Result<Self, QuiverError> {
        grid.check()?;
        let (xs, ys) = grid.points_f32();
        let mut ux = vec![0.0f32; xs.len()];
        let mut uy = vec![0.0f32; xs.len()];
        spec.eval_par(&xs, &ys, &mut ux, &mut uy)?;
        Ok(Self::from_vectors(grid, &xs, &ys, &ux, &uy, style))
    }

    /// Builds the arrows from vectors already evaluated at the grid's points
    /// (`xs`, `ys` as [`QuiverGrid::points_f32`] gives them).
    pub fn from_vectors(
        grid: &QuiverGrid,
        xs: &[f32],
        ys: &[f32],
        ux: &[f32],
        uy: &[f32],
        style: &QuiverStyle,
    ) -> Self {
        let arrows: Vec<ArrowInstance> = xs
            .iter()
            .zip(ys)
            .zip(ux.iter().zip(uy))
            .map(|((&x, &y), (&vx, &vy))| {
                let (vx, vy) = if vx.is_finite() && vy.is_finite() {
                    (vx, vy)
                } else {
                    (0.0, 0.0)
                };
                ArrowInstance {
                    position: [x, y],
                    vector: [vx, vy],
                    magnitude: vx.hypot(vy),
                    _pad: 0.0,
                }
            })
            .collect();
        let mut mags: Vec<f32> = arrows
            .iter()
            .map(|a| a.magnitude)
            .filter(|m| *m > 0.0 && m.is_finite())
            .collect();
        mags.sort_by(f32::total_cmp);
        let (lo, hi) = match (mags.first(), mags.last()) {
            (Some(&lo), Some(&hi)) => (lo, hi),
            _ => (0.0, 1.0),
        };
        let scale_ref = if mags.is_empty() {
            1.0
        } else {
            mags[((mags.len() - 1) as f64 * 0.9).round() as usize]
        };
        let color_range = resolve_range(style.color_range.unwrap_or([lo, hi]), style.color_scale);
        Self {
            arrows,
            grid: *grid,
            style: *style,
            color_range,
            scale_ref,
        }
    }

    /// Full arrow length in world units (along x).
    pub fn arrow_length(&self) -> f32 {
        let [dx, dy] = self.grid.spacing();
        (dx.abs().min(dy.abs()) as f32) * self.style.length_fraction
    }

    /// The share of the full length an arrow of magnitude `m` is drawn at:
    /// 1 for unit arrows, else `m / scale_ref` clamped to
    /// `[min_length_fraction, 1]`.
    pub fn drawn_fraction(&self, m: f32) -> f32 {
        match self.style.arrows {
            ArrowMode::Unit => 1.0,
            ArrowMode::Scaled => (m / self.scale_ref.max(f32::MIN_POSITIVE))
                .clamp(self.style.min_length_fraction, 1.0),
        }
    }

    /// The colour of an arrow of magnitude `m` (viridis on the quiver's
    /// scale and range; what the shader computes).
    pub fn color(&self, m: f32) -> Rgba {
        let [r, g, b] = colormap::viridis(self.style.color_scale.normalize(m, self.color_range));
        [r, g, b, 1.0]
    }

    /// The level of detail of this quiver drawn `px_per_unit` pixels per
    /// world unit.
    pub fn lod(&self, px_per_unit: f64) -> Lod {
        lod_for_length(self.arrow_length() * px_per_unit as f32)
    }
}

/// Makes a colour range drawable: low < high, and low > 0 for log.
fn resolve_range(r: [f32; 2], scale: ColorScale) -> [f32; 2] {
    let (mut lo, mut hi) = (r[0].min(r[1]), r[0].max(r[1]));
    if !lo.is_finite() || !hi.is_finite() {
        return [1e-3, 1.0];
    }
    // A constant magnitude (e.g. a normalized part) up to f32 rounding:
    // centre it on the colormap instead of spreading rounding noise over it.
    if hi - lo <= 1e-3 * hi.abs() {
        let v = 0.5 * (lo + hi);
        return match scale {
            ColorScale::Log if v > 0.0 => [v / 10.0, v * 10.0],
            ColorScale::Log => [1e-3, 1.0],
            ColorScale::Linear if v != 0.0 => [v - 0.5 * v.abs(), v + 0.5 * v.abs()],
            ColorScale::Linear => [-0.5, 0.5],
        };
    }
    if scale == ColorScale::Log {
        if hi <= 0.0 {
            hi = 1.0;
        }
        if lo <= 0.0 {
            lo = hi * 1e-6;
        }
        if hi <= lo {
            return [lo / 2.0, lo * 2.0];
        }
    } else if hi <= lo {
        return [lo - 0.5, lo + 0.5];
    }
    [lo, hi]
}
