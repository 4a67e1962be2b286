//! `circumnav basin` and `circumnav singular` (maths §11): the argument
//! structs (plain data, no clap), the commands, and the basin's picture.
//!
//! The basin's PNG is rasterized on the CPU (a cell is a block of pixels,
//! which needs no GPU): one row per law, two maps per row — the share of
//! headings that converge in each cell (viridis, 0 to 1) and the median
//! convergence time of those that do (viridis, 0 to the longest median
//! time of the picture; grey where none converges) — with the path at the target's
//! start, the target's start (a cross) and the obstacles' keep-out circles
//! drawn over both. It uses the render module's colour map
//! ([`super::colormap::viridis`]), palette and atomic PNG writer
//! ([`super::offscreen::write_png`]); nothing of the GPU scene.

use crate::choice::Choice as _;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

use glam::DVec2;

use crate::field::singular::{self, SearchGrid, SingularPoint};
use crate::field::{LawKind, Part, TargetState};
use crate::output::AtomicFile;
use crate::presets;
use crate::sim::Scenario;
use crate::sim::basin::{self, Basin, BasinError, BasinGrid};
use crate::sim::batch::Precision;

use super::colormap::viridis;
use super::offscreen::write_png;
use super::palette;

/// Pixels a side of one map in the basin's PNG.
pub const MAP_PX: u32 = 360;
/// Pixels between and around the maps.
const GAP_PX: u32 = 12;

/// `circumnav basin` arguments.
#[derive(Clone, Debug, Default)]
pub struct BasinArgs {
    /// A scenario file or a preset name.
    pub scenario: String,
    /// Laws (empty: the scenario's).
    pub laws: Vec<LawKind>,
    /// Cells a side, `N` (1 to 1024).
    pub grid: u32,
    /// Headings per cell, `K` (1 to 360).
    pub headings: u32,
    /// `x0,x1,y0,y1` (default: maths §11.2's square).
    pub extent: Option<String>,
    /// Override of the scenario's duration, seconds.
    pub duration_s: Option<f64>,
    /// `f32` (default) or `f64`.
    pub precision: Precision,
    /// The picture to write.
    pub png: Option<PathBuf>,
    /// The CSV to write.
    pub csv: Option<PathBuf>,
    /// Draw a progress bar on stderr when it is a terminal.
    pub progress: bool,
}

/// `circumnav singular` arguments.
#[derive(Clone, Debug)]
pub struct SingularArgs {
    /// A scenario file or a preset name.
    pub scenario: String,
    /// The law.
    pub law: LawKind,
    /// `law` or `total`.
    pub part: Part,
    /// `x0,x1,y0,y1` (default: the basin's square).
    pub extent: Option<String>,
    /// Search cells a side.
    pub cells: u32,
}

/// Why a command failed.
#[derive(Debug, thiserror::Error)]
pub enum CommandError {
    /// Bad input: exit code 2.
    #[error("{0}")]
    Input(String),
    /// Ctrl-C: nothing was written, exit code 130.
    #[error("interrupted by Ctrl-C: nothing was written (exit code 130)")]
    Interrupted,
    /// Writing an output failed: exit code 1.
    #[error("writing {path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The cause.
        source: std::io::Error,
    },
}

impl CommandError {
    /// 2 for bad input, 130 for Ctrl-C, 1 otherwise.
    pub fn exit_code(&self) -> u8 {
        match self {
            Self::Input(_) => 2,
            Self::Interrupted => 130,
            Self::Io { .. } => 1,
        }
    }
}

impl From<BasinError> for CommandError {
    fn from(e: BasinError) -> Self {
        match e {
            BasinError::Batch(crate::sim::batch::BatchError::Interrupted) => Self::Interrupted,
            e => Self::Input(e.to_string()),
        }
    }
}

/// Parses `x0,x1,y0,y1` (finite, `x0 < x1`, `y0 < y1`).
pub fn parse_extent(s: &str) -> Result<[f64; 4], CommandError> {
    let bad = |why: &str| CommandError::Input(format!("--extent {s:?}: {why}"));
    let v: Vec<f64> = s
        .split(',')
        .map(|p| p.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|_| bad("expected four numbers x0,x1,y0,y1"))?;
    let [x0, x1, y0, y1] = v[..] else {
        return Err(bad("expected four numbers x0,x1,y0,y1"));
    };
    if !v.iter().all(|x| x.is_finite()) {
        return Err(bad("every number must be finite"));
    }
    if x0 >= x1 || y0 >= y1 {
        return Err(bad("needs x0 < x1 and y0 < y1"));
    }
    Ok([x0, x1, y0, y1])
}

fn load(name: &str, duration_s: Option<f64>) -> Result<Scenario, CommandError> {
    let mut s = presets::load_scenario(name)
        .map_err(|e| CommandError::Input(e.to_string()))?
        .scenario;
    if let Some(d) = duration_s {
        s.duration_s = d;
        s.validate(name)
            .map_err(|e| CommandError::Input(format!("--duration {d}: {e}")))?;
    }
    Ok(s)
}

/// What `circumnav basin` computed.
#[derive(Clone, Debug)]
pub struct BasinSummary {
    /// One basin per law.
    pub basins: Vec<Basin>,
    /// The scenario flown (with `--duration` applied).
    pub scenario: Scenario,
}

/// `circumnav basin`: checks everything up front (limits, laws, extent,
/// outputs' estimate), flies the basins, then writes the CSV and the PNG
/// (each atomically: an interrupted or failed run leaves neither behind).
pub fn run_basin(args: &BasinArgs, interrupt: &AtomicBool) -> Result<BasinSummary, CommandError> {
    let s = load(&args.scenario, args.duration_s)?;
    let laws = if args.laws.is_empty() {
        s.laws.clone()
    } else {
        args.laws.clone()
    };
    for &law in &laws {
        if !law.flies(s.path.shape) {
            return Err(CommandError::Input(format!(
                "--law {law}: does not fly the scenario's path (a {})",
                s.path.shape.name()
            )));
        }
    }
    let extent = match &args.extent {
        Some(e) => parse_extent(e)?,
        None => BasinGrid::default_extent(&s),
    };
    let grid = BasinGrid::new(extent, args.grid, args.headings)?;
    grid.check_size(laws.len(), s.steps(), args.csv.is_some())?;
    let total = grid.starts_len() * laws.len() as u64;
    let done = AtomicU64::new(0);
    let finished = AtomicBool::new(false);
    let basins = std::thread::scope(|scope| {
        if args.progress {
            scope.spawn(|| {
                let mut bar = crate::progress::Progress::new(total);
                while !finished.load(Ordering::Relaxed) {
                    bar.update(done.load(Ordering::Relaxed), 0.0);
                    std::thread::sleep(std::time::Duration::from_millis(100));
                }
                bar.finish();
            });
        }
        let r = basin::compute(
            &s,
            &laws,
            &grid,
            args.precision,
            Some(&done),
            Some(interrupt),
        );
        finished.store(true, Ordering::Relaxed);
        r
    })?;
    if interrupt.load(Ordering::Relaxed) {
        return Err(CommandError::Interrupted);
    }
    // Both outputs are written to temporary files and moved into place
    // only when both are complete.
    let io = |path: &std::path::Path| {
        let path = path.display().to_string();
        move |source| CommandError::Io { path, source }
    };
    let csv = match &args.csv {
        Some(path) => {
            let mut f = AtomicFile::create(path).map_err(io(path))?;
            {
                let mut w = std::io::BufWriter::new(&mut f);
                basin::write_csv(&basins, &mut w).map_err(io(path))?;
                std::io::Write::flush(&mut w).map_err(io(path))?;
            }
            Some((f, path))
        }
        None => None,
    };
    if let Some(path) = &args.png {
        let image = basin_image(&s, &basins);
        let f = AtomicFile::create(path).map_err(io(path))?;
        write_png(&image, f).map_err(io(path))?;
    }
    if let Some((f, path)) = csv {
        f.commit().map_err(io(path))?;
    }
    Ok(BasinSummary {
        basins,
        scenario: s,
    })
}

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

/// `circumnav singular`: the singular points of one law's field in the
/// extent, at the target's state at t = 0.
pub fn run_singular(args: &SingularArgs) -> Result<Vec<SingularPoint>, CommandError> {
    let s = load(&args.scenario, None)?;
    if !args.law.flies(s.path.shape) {
        return Err(CommandError::Input(format!(
            "--law {}: does not fly the scenario's path (a {})",
            args.law,
            s.path.shape.name()
        )));
    }
    if !matches!(args.part, Part::Law | Part::Total) {
        return Err(CommandError::Input(format!(
            "--part {}: must be law or total",
            args.part
        )));
    }
    if !(1..=1024).contains(&args.cells) {
        return Err(CommandError::Input(format!(
            "--cells {}: must be 1 to 1024",
            args.cells
        )));
    }
    let extent = match &args.extent {
        Some(e) => parse_extent(e)?,
        None => BasinGrid::default_extent(&s),
    };
    let config = s.field_config();
    let target: TargetState = crate::sim::TargetTrack::new(&s.target).state_at(0.0);
    Ok(singular::find_in(
        &config,
        args.law.law(),
        args.part,
        &target,
        &SearchGrid {
            extent,
            cells: args.cells,
        },
    ))
}

/// The table `circumnav singular` prints without `--json`.
pub fn singular_table(points: &[SingularPoint]) -> String {
    let mut out = format!("{:>12} {:>12} {:>6}  kind\n", "x", "y", "index");
    for p in points {
        out.push_str(&format!(
            "{:>12.6} {:>12.6} {:>6}  {}\n",
            p.position.x, p.position.y, p.index, p.kind
        ));
    }
    if points.is_empty() {
        out.push_str("(no singular points in the extent)\n");
    }
    out
}
