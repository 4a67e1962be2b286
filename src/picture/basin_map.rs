//! The basin's picture (maths §11.2), rasterized on the CPU (a cell is a
//! block of pixels, which needs no GPU): one row per law, two maps per row —
//! the share of headings that converge in each cell (viridis, 0 to 1) and
//! the median convergence time of those that do (viridis, 0 to the longest
//! median time of the picture; grey where none converges) — with the path
//! at the target's start, the target's start (a cross) and the obstacles'
//! keep-out circles drawn over both.

use glam::DVec2;

use crate::sim::Scenario;
use crate::sim::basin::{self, Basin};

use super::colormap::viridis;
use super::palette;

/// Pixels a side of one map in the basin's PNG.
pub const MAP_PX: u32 = 360;
/// Pixels between and around the maps.
const GAP_PX: u32 = 12;

/// The basin's picture (see the module's docs).
pub fn basin_image(s: &Scenario, basins: &[Basin]) -> image::RgbaImage {
    let rows = basins.len().max(1) as u32;
    let w = 2 * MAP_PX + 3 * GAP_PX;
    let h = rows * MAP_PX + (rows + 1) * GAP_PX;
    let bg = rgba(palette::BACKGROUND);
    let mut img = image::RgbaImage::from_pixel(w, h, bg);
    // One time scale for every law: 0 to the longest median time.
    let t_max = basins
        .iter()
        .flat_map(|b| {
            let n = b.grid.grid;
            (0..n * n).filter_map(move |i| b.summary(i % n, i / n).median_convergence_time_s)
        })
        .fold(0.0_f64, f64::max)
        .max(s.dt_s);
    let geometry = s.geometry();
    let outline: Vec<Vec<DVec2>> = geometry
        .outline(2048, 1e3)
        .into_iter()
        .map(|line| line.into_iter().map(|p| p + s.target.start).collect())
        .collect();
    for (row, b) in basins.iter().enumerate() {
        let n = b.grid.grid;
        let cells: Vec<basin::CellSummary> = (0..n * n).map(|i| b.summary(i % n, i / n)).collect();
        let y0 = GAP_PX + row as u32 * (MAP_PX + GAP_PX);
        for col in 0..2u32 {
            let x0 = GAP_PX + col * (MAP_PX + GAP_PX);
            let map = Map {
                origin: [x0, y0],
                extent: b.grid.extent,
            };
            for py in 0..MAP_PX {
                for px in 0..MAP_PX {
                    let ix = (px * n / MAP_PX).min(n - 1);
                    // Pixel rows go down; cell rows go up.
                    let iy = ((MAP_PX - 1 - py) * n / MAP_PX).min(n - 1);
                    let sum = cells[(iy * n + ix) as usize];
                    let c = if col == 0 {
                        let [r, g, bl] = viridis(sum.converged_share as f32);
                        [r, g, bl, 1.0]
                    } else {
                        match sum.median_convergence_time_s {
                            Some(t) => {
                                let [r, g, bl] = viridis((t / t_max).clamp(0.0, 1.0) as f32);
                                [r, g, bl, 1.0]
                            }
                            None => [0.6, 0.6, 0.6, 1.0],
                        }
                    };
                    img.put_pixel(x0 + px, y0 + py, rgba(c));
                }
            }
            for line in &outline {
                map.polyline(&mut img, line, palette::PATH);
            }
            for o in &s.obstacles {
                let circle: Vec<DVec2> = (0..=256)
                    .map(|i| {
                        o.center
                            + o.radius
                                * DVec2::from_angle(std::f64::consts::TAU * f64::from(i) / 256.0)
                    })
                    .collect();
                map.polyline(&mut img, &circle, [0.9, 0.2, 0.2, 1.0]);
            }
            let c = s.target.start;
            let arm = 0.03 * (b.grid.extent[1] - b.grid.extent[0]);
            map.polyline(
                &mut img,
                &[c - DVec2::X * arm, c + DVec2::X * arm],
                palette::TARGET,
            );
            map.polyline(
                &mut img,
                &[c - DVec2::Y * arm, c + DVec2::Y * arm],
                palette::TARGET,
            );
        }
    }
    img
}

fn rgba(c: [f32; 4]) -> image::Rgba<u8> {
    let q = |v: f32| (v.clamp(0.0, 1.0) * 255.0).round() as u8;
    image::Rgba([q(c[0]), q(c[1]), q(c[2]), q(c[3])])
}

/// One map's place in the picture.
struct Map {
    origin: [u32; 2],
    extent: [f64; 4],
}

impl Map {
    fn to_px(&self, p: DVec2) -> DVec2 {
        let [x0, x1, y0, y1] = self.extent;
        let s = f64::from(MAP_PX);
        DVec2::new(
            f64::from(self.origin[0]) + (p.x - x0) / (x1 - x0) * s,
            f64::from(self.origin[1]) + (y1 - p.y) / (y1 - y0) * s,
        )
    }

    /// A 2-pixel line through `points`, clipped to the map.
    fn polyline(&self, img: &mut image::RgbaImage, points: &[DVec2], color: [f32; 4]) {
        let c = rgba(color);
        let (lo, hi) = (
            DVec2::new(f64::from(self.origin[0]), f64::from(self.origin[1])),
            DVec2::new(
                f64::from(self.origin[0] + MAP_PX),
                f64::from(self.origin[1] + MAP_PX),
            ),
        );
        for pair in points.windows(2) {
            let (a, b) = (self.to_px(pair[0]), self.to_px(pair[1]));
            let steps = ((b - a).length().ceil() as usize).clamp(1, 4096);
            for i in 0..=steps {
                let p = a.lerp(b, i as f64 / steps as f64);
                for (dx, dy) in [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (1.0, 1.0)] {
                    let q = p + DVec2::new(dx, dy) - 0.5;
                    if q.x >= lo.x && q.y >= lo.y && q.x < hi.x && q.y < hi.y {
                        img.put_pixel(q.x as u32, q.y as u32, c);
                    }
                }
            }
        }
    }
}

/// A basin cell's colour in the app's overlay and the recording's map: by
/// its converged share ([`palette::basin_share_color`]) where any heading
/// converges; where none does, [`palette::BASIN_COLLIDED`] if some
/// collide, else [`palette::BASIN_UNSETTLED`].
pub fn cell_color(c: &basin::CellSummary) -> palette::Rgba {
    if c.counts[0] > 0 {
        palette::basin_share_color(c.converged_share)
    } else if c.counts[1] > 0 {
        palette::BASIN_COLLIDED
    } else {
        palette::BASIN_UNSETTLED
    }
}

/// The cells of an `n × n` map (row by row from the bottom-left) as an
/// image of one pixel per cell, row 0 at the top, in [`cell_color`]s
/// (8-bit sRGB, straight alpha: `4 n²` bytes).
pub fn share_pixels(cells: &[basin::CellSummary], n: u32) -> Vec<u8> {
    let n = n as usize;
    let mut out = Vec::with_capacity(4 * n * n);
    for row in 0..n {
        let iy = n - 1 - row;
        for ix in 0..n {
            let c = cells
                .get(iy * n + ix)
                .map_or(palette::BASIN_UNSETTLED, cell_color);
            out.extend_from_slice(&palette::to_u8(c));
        }
    }
    out
}

/// [`share_pixels`] of one law's basin.
pub fn share_image(b: &Basin) -> Vec<u8> {
    let n = b.grid.grid;
    let cells: Vec<basin::CellSummary> = (0..n * n).map(|i| b.summary(i % n, i / n)).collect();
    share_pixels(&cells, n)
}
