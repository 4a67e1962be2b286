//! `circumnav field`: the field picture of a scenario as a PNG, from plain
//! options ([`FieldArgs`]); the flags that fill them (and their defaults)
//! are in [`super`].

use crate::choice::Choice as _;
use std::path::PathBuf;

use glam::DVec2;

use std::fmt::Write as _;

use crate::field::bulk::{BulkSpec, BulkStats};
use crate::field::{Activation, LawKind, Part};
use crate::output::AtomicFile;
use crate::presets;
use crate::sim::World;

use crate::picture::png::write_png;
use crate::picture::quiver::{ArrowMode, MAX_GRID, Quiver, QuiverGrid, QuiverStyle};
use crate::picture::scene::{Marker, Role, Scene, Trails};
use crate::picture::{ColorLegend, ColorScale, Figure, QuiverError, WorldFrame, WorldView};
use crate::render::RenderError;
use crate::render::offscreen::{Gpu, OffscreenRenderer};

/// The largest image side the command accepts before asking the adapter
/// (which may allow less).
pub const MAX_SIZE: u32 = 65536;

/// What `circumnav field` draws, and where (the command line's
/// `src/cli/field.rs` fills it; every field is checked by [`run`]).
#[derive(Clone, Debug)]
pub struct FieldArgs {
    /// A scenario file (TOML) or a preset name.
    pub scenario: String,
    /// The law whose field is drawn (`None`: the scenario's first).
    pub law: Option<LawKind>,
    /// The part of it (the three GVF parts exist only for the GVF laws).
    pub part: Part,
    /// Every arrow the same length (colour still shows the magnitude);
    /// `false`: length by magnitude, clamped.
    pub unit_arrows: bool,
    /// Arrows a side (1 to [`MAX_GRID`]).
    pub grid: u32,
    /// Image width and height in pixels (1 to [`MAX_SIZE`], and what the
    /// adapter allows).
    pub size: [u32; 2],
    /// World extent `[x0, x1, y0, y1]` (finite, `x0 < x1`, `y0 < y1`);
    /// `None`: [`default_extent`].
    pub extent: Option<[f64; 4]>,
    /// How magnitudes map onto the colours.
    pub color_scale: ColorScale,
    /// The scenario is flown to this time (s, ≥ 0) first; the field is
    /// drawn for the target's state then.
    pub time: f64,
    /// Overlay every law's flown path (and the target's) up to `time`.
    pub trajectory: bool,
    /// Draw the obstacle activation curves (the paper's Fig. 11) instead
    /// of a field.
    pub activation: bool,
    /// The picture's title (`None`: scenario, law, part, arrows, time).
    pub title: Option<String>,
    /// The PNG to write (`None`: no picture, only [`FieldArgs::csv`]).
    pub png: Option<PathBuf>,
    /// The CSV to write: `x,y,vx,vy` for every grid point of the law and
    /// part, in f64 (`None`: none). At least one of `png` and `csv`.
    pub csv: Option<PathBuf>,
}

/// Why `circumnav field` failed.
#[derive(Debug, thiserror::Error)]
pub enum FieldError {
    /// Bad input (the command line exits 2).
    #[error("{0}")]
    Input(String),
    /// Rendering failed.
    #[error(transparent)]
    Render(#[from] RenderError),
    /// Writing the PNG or the CSV failed.
    #[error("writing {path}: {source}")]
    Io {
        /// The file's path.
        path: String,
        /// The cause.
        source: std::io::Error,
    },
}

fn input(msg: impl Into<String>) -> FieldError {
    FieldError::Input(msg.into())
}

/// What was drawn.
#[derive(Clone, Debug)]
pub struct FieldSummary {
    /// Arrows drawn.
    pub arrows: usize,
    /// The world extent.
    pub view: WorldView,
    /// The adapter used (`None`: no picture was drawn).
    pub adapter: Option<String>,
    /// Grid points where a typed φ was NaN or infinite, so that the field
    /// is zero there (maths §10.4).
    pub non_finite: usize,
}

/// The inputs of `circumnav field`, parsed and checked.
struct CheckedField {
    law: Option<LawKind>,
    part: Option<Part>,
    color_scale: ColorScale,
    size: [u32; 2],
    extent: Option<[f64; 4]>,
    scenario: crate::sim::Scenario,
}

/// Checks every input of `args` and loads the scenario.
fn check(args: &FieldArgs) -> Result<CheckedField, FieldError> {
    if args.png.is_none() && args.csv.is_none() {
        return Err(input(
            "nothing to write: give --png FILE, --csv FILE or both",
        ));
    }
    if args.activation && args.csv.is_some() {
        return Err(input(
            "--csv writes a field's vectors; --activation draws curves, not a field",
        ));
    }
    let part_for = |law: LawKind| {
        if args.part.applies_to(law) {
            Ok(args.part)
        } else {
            Err(input(format!(
                "part `{}` does not exist for law `{}`: only the GVF laws have the parts \
                 convergence, circulation and time-varying",
                args.part.name(),
                law.name()
            )))
        }
    };
    if let (false, Some(law)) = (args.activation, args.law) {
        part_for(law)?;
    }
    if args.grid == 0 || args.grid > MAX_GRID {
        return Err(input(format!(
            "--grid {}: must be 1 to {MAX_GRID} arrows a side",
            args.grid
        )));
    }
    let [w, h] = args.size;
    if w == 0 || h == 0 || w > MAX_SIZE || h > MAX_SIZE {
        return Err(input(format!(
            "--size {w}x{h}: each side must be 1 to {MAX_SIZE} pixels"
        )));
    }
    if let Some(e @ [x0, x1, y0, y1]) = args.extent
        && !(e.iter().all(|x| x.is_finite()) && x0 < x1 && y0 < y1)
    {
        return Err(input(format!(
            "--extent {x0},{x1},{y0},{y1}: expected x0 < x1 and y0 < y1, all finite"
        )));
    }
    if !(args.time.is_finite() && args.time >= 0.0) {
        return Err(input(format!(
            "--time {}: must be a finite time ≥ 0 s",
            args.time
        )));
    }
    let loaded = presets::load_scenario(&args.scenario).map_err(|e| input(format!("{e}")))?;
    let (law, part) = if args.activation {
        (None, None)
    } else {
        let law = args
            .law
            .or_else(|| loaded.scenario.laws.first().copied())
            .unwrap_or(LawKind::GvfNormalized);
        (Some(law), Some(part_for(law)?))
    };
    let shape = loaded.scenario.path.kind();
    if let Some(law) = law.filter(|l| !l.flies(shape)) {
        let flies: Vec<&str> = LawKind::ALL
            .iter()
            .copied()
            .filter(|l| l.flies(shape))
            .map(LawKind::name)
            .collect();
        return Err(input(format!(
            "{}: law `{}` does not fly a {} path (maths §10); --law {}",
            args.scenario,
            law.name(),
            shape.name(),
            flies.join(" or ")
        )));
    }
    Ok(CheckedField {
        law,
        part,
        color_scale: args.color_scale,
        size: args.size,
        extent: args.extent,
        scenario: loaded.scenario,
    })
}

/// Runs `circumnav field`: checks every input before any work, proves the
/// output paths writable, evaluates the field in f64 (the CSV, and the
/// count of points where a typed φ is not finite), renders and writes the
/// PNG. Nothing is written on error.
pub fn run(args: &FieldArgs) -> Result<FieldSummary, FieldError> {
    let checked = check(args)?;
    let [w, h] = checked.size;
    let create = |path: &PathBuf, what: &str| {
        AtomicFile::create(path).map_err(|e| {
            input(format!(
                "cannot write the {what} file {}: {e}",
                path.display()
            ))
        })
    };
    let png_file = args.png.as_ref().map(|p| create(p, "PNG")).transpose()?;
    let csv_file = args.csv.as_ref().map(|p| create(p, "CSV")).transpose()?;

    let (figure, arrows, at) = build(args, &checked)?;
    let mut non_finite = 0;
    if let Some((world, law, part)) = &at {
        // `--extent`: exactly that extent, `--grid` cell centres a side, in
        // f64; else the picture's own arrow grid.
        let (xs, ys) = match checked.extent {
            Some(e) => extent_points(e, args.grid),
            None => grid_points(&QuiverGrid::covering(&figure.frame.view, args.grid))?,
        };
        let (text, stats) = points_csv(world, *law, *part, &xs, &ys)?;
        non_finite = stats.non_finite;
        if let (Some(file), Some(path)) = (csv_file, &args.csv) {
            let io = |source| FieldError::Io {
                path: path.display().to_string(),
                source,
            };
            let mut file = file;
            std::io::Write::write_all(&mut file, text.as_bytes()).map_err(io)?;
            file.commit().map_err(io)?;
        }
    }
    let mut adapter = None;
    if let (Some(file), Some(path)) = (png_file, &args.png) {
        let gpu = Gpu::fallback()?;
        adapter = Some(gpu.describe());
        let mut offscreen = OffscreenRenderer::new(gpu, w, h)?;
        let image = offscreen.render(&figure)?;
        let path = path.display().to_string();
        write_png(&image, file).map_err(|source| FieldError::Io { path, source })?;
    }
    Ok(FieldSummary {
        arrows,
        view: figure.frame.view,
        adapter,
        non_finite,
    })
}

/// The cell centres of `extent` (`[x0, x1, y0, y1]`), `n` a side, row by
/// row from the bottom, x fastest, in f64.
pub fn extent_points([x0, x1, y0, y1]: [f64; 4], n: u32) -> (Vec<f64>, Vec<f64>) {
    let n = n as usize;
    let centre = |lo: f64, hi: f64, i: usize| lo + (hi - lo) * (i as f64 + 0.5) / n as f64;
    (0..n * n)
        .map(|k| (centre(x0, x1, k % n), centre(y0, y1, k / n)))
        .unzip()
}

/// The points of the picture's arrow grid, row by row from the bottom.
fn grid_points(grid: &QuiverGrid) -> Result<(Vec<f64>, Vec<f64>), FieldError> {
    grid.check().map_err(RenderError::from)?;
    Ok((0..grid.ny)
        .flat_map(|j| (0..grid.nx).map(move |i| grid.point(i, j)))
        .map(|p| (p.x, p.y))
        .unzip())
}

/// The field of `law` and `part` at the points `(xs, ys)`, evaluated in f64
/// for the world's target now, as CSV: the provenance line of `run`'s CSV,
/// then `x,y,vx,vy`, numbers in shortest round-trip form; for
/// `gvf-parametric` each point takes the η of its closest path point
/// (maths §10.6).
pub fn points_csv(
    world: &World,
    law: LawKind,
    part: Part,
    xs: &[f64],
    ys: &[f64],
) -> Result<(String, BulkStats), FieldError> {
    let n = xs.len();
    let (mut vx, mut vy) = (vec![0.0; n], vec![0.0; n]);
    let spec = BulkSpec {
        config: world.field_config(),
        target: world.target(),
        law: law.law(),
        part,
    };
    let stats = spec
        .eval_par(xs, ys, &mut vx, &mut vy)
        .map_err(|e| FieldError::Render(RenderError::Quiver(QuiverError::Bulk(e))))?;
    let s = world.scenario();
    let mut out = String::with_capacity(n * 64);
    let _ = writeln!(
        out,
        "{}",
        crate::report::Provenance::of(s).comment_line(&s.name)
    );
    out.push_str("x,y,vx,vy\n");
    for k in 0..n {
        let _ = writeln!(out, "{},{},{},{}", xs[k], ys[k], vx[k], vy[k]);
    }
    Ok((out, stats))
}

/// The figure `circumnav field` draws for `args` and its arrow count,
/// without rendering it or writing anything (the picture tests change its
/// scene before rendering).
pub fn figure(args: &FieldArgs) -> Result<(Figure, usize), FieldError> {
    build(args, &check(args)?).map(|(fig, n, _)| (fig, n))
}

/// A field's world at `--time`, its law and its part.
type FieldAt = (World, LawKind, Part);

/// Flies the scenario to `--time` and builds the figure; returns the world
/// it drew (none for the activation curves).
fn build(
    args: &FieldArgs,
    checked: &CheckedField,
) -> Result<(Figure, usize, Option<FieldAt>), FieldError> {
    let scenario = &checked.scenario;
    let [w, h] = checked.size;
    if args.activation {
        return Ok((activation_figure(scenario, args.title.as_deref()), 0, None));
    }
    let (Some(law), Some(part)) = (checked.law, checked.part) else {
        return Err(input("--law and --part are required"));
    };
    let mut world = World::new(scenario);
    if args.trajectory {
        world.record_series();
    }
    let steps = (args.time / scenario.dt_s).round() as u64;
    for _ in 0..steps {
        world.step();
    }
    let target = world.target();
    let style = QuiverStyle {
        arrows: if args.unit_arrows {
            ArrowMode::Unit
        } else {
            ArrowMode::Scaled
        },
        color_scale: checked.color_scale,
        ..QuiverStyle::default()
    };
    // Without the flown paths the vehicles are not part of the picture.
    let mut scene = Scene::world(
        &world,
        if args.trajectory {
            Trails::Series
        } else {
            Trails::None
        },
        args.trajectory,
    );
    let [x0, x1, y0, y1] = match checked.extent {
        Some(e) => e,
        None => default_extent(&world, args.trajectory),
    };
    let plot = Figure::plot_size([w, h], true, true);
    let view = WorldView::fit_extent(x0, x1, y0, y1, plot);
    scene.grid(&view);
    let spec = BulkSpec {
        config: world.field_config(),
        target,
        law: law.law(),
        part,
    };
    let quiver = Quiver::compute(&spec, &QuiverGrid::covering(&view, args.grid), &style)
        .map_err(RenderError::from)?;
    let legend = ColorLegend::of(&quiver);
    let n = quiver.arrows.len();
    let title = args.title.clone().unwrap_or_else(|| {
        format!(
            "{}: {} / {} ({} arrows), t = {} s",
            scenario.name,
            law.name(),
            part.name(),
            if args.unit_arrows { "unit" } else { "scaled" },
            args.time
        )
    });
    let mut fig = Figure::new(
        WorldFrame {
            view,
            quiver: Some(quiver),
            scene,
        },
        title,
    );
    fig.legend = Some(legend);
    Ok((fig, n, Some((world, law, part))))
}

/// The extent centred on the target, wide enough for the orbit, the
/// obstacles and (with `trajectory`) every flown path, with a margin.
pub fn default_extent(world: &World, trajectory: bool) -> [f64; 4] {
    let c = world.target().position;
    let s = world.scenario();
    let mut half = 2.0 * s.path_scale();
    for o in &s.obstacles {
        half = half.max((o.center - c).abs().max_element() + o.radius);
    }
    if trajectory {
        let mut reach = |p: DVec2| half = half.max((p - c).abs().max_element());
        reach(s.vehicle.start);
        reach(s.target.start);
        for f in world.flights() {
            for x in f.series() {
                reach(x.position);
                reach(x.target);
            }
        }
    }
    let half = half * 1.1;
    [c.x - half, c.x + half, c.y - half, c.y + half]
}

/// The paper's Fig. 11: `P(ρ_o/R)` for both activation shapes, the ½
/// points marked.
pub fn activation_figure(scenario: &crate::sim::Scenario, title: Option<&str>) -> Figure {
    let view = WorldView::from_extent(-0.02, 1.52, -0.03, 1.05);
    let mut scene = Scene::default();
    let colors = [[0.13, 0.37, 0.70, 1.0], [0.89, 0.10, 0.11, 1.0]];
    for (shape, color) in Activation::ALL.iter().copied().zip(colors) {
        let pts: Vec<DVec2> = (0..=300)
            .map(|i| {
                let s = 1.5 * f64::from(i) / 300.0;
                DVec2::new(s, shape.eval(s, 1.0))
            })
            .collect();
        scene.polyline(Role::Plot, &pts, color, 2.5);
        let h = shape.half_radius_fraction();
        scene.segment(
            Role::Plot,
            DVec2::new(h, 0.0),
            DVec2::new(h, 0.5),
            [color[0], color[1], color[2], 0.5],
            1.0,
        );
        scene.marker(Role::Plot, DVec2::new(h, 0.5), Marker::Dot, 4.0, color);
        let used = scenario.obstacles.iter().any(|o| o.activation == shape);
        scene.legend.push((
            format!(
                "{}{}: P(R·{h:.3}) = 1/2",
                shape.name(),
                if used { " (this scenario)" } else { "" }
            ),
            color,
        ));
    }
    scene.segment(
        Role::Plot,
        DVec2::new(1.0, 0.0),
        DVec2::new(1.0, 1.0),
        [0.0, 0.0, 0.0, 0.6],
        1.0,
    );
    scene.grid(&view);
    let mut fig = Figure::new(
        WorldFrame {
            view,
            quiver: None,
            scene,
        },
        title.unwrap_or("Obstacle activation P against ρ_o/R (Fig. 11)"),
    );
    fig.axis_labels = ["ρ_o / R".to_owned(), "P".to_owned()];
    fig
}
