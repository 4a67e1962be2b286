//! `circumnav basin` and `circumnav singular` (maths §11): the argument
//! structs (plain data, no clap) and the commands. The basin's picture is
//! [`crate::picture::basin_map`] (on the CPU: no feature needed).

use std::path::PathBuf;

use crate::choice::Choice as _;
use std::io::Write as _;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

use crate::field::singular::{self, SearchGrid, SingularPoint};
use crate::field::{LawKind, Part, TargetState};
use crate::output::AtomicFile;
use crate::picture::basin_map::basin_image;
use crate::picture::png::write_png;
use crate::presets;
use crate::sim::Scenario;
use crate::sim::basin::{self, Basin, BasinError, BasinGrid};
use crate::sim::batch::Precision;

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
pub enum BasinCommandError {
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

impl BasinCommandError {
    /// 2 for bad input, 130 for Ctrl-C, 1 otherwise.
    pub fn exit_code(&self) -> u8 {
        match self {
            Self::Input(_) => 2,
            Self::Interrupted => 130,
            Self::Io { .. } => 1,
        }
    }
}

impl From<BasinError> for BasinCommandError {
    fn from(e: BasinError) -> Self {
        match e {
            BasinError::Batch(crate::sim::batch::BatchError::Interrupted) => Self::Interrupted,
            // The flags the library's error is about.
            BasinError::Grid(n) => Self::Input(format!("--grid {n}: {e}")),
            BasinError::Headings(k) => Self::Input(format!("--headings {k}: {e}")),
            BasinError::Extent(_) => Self::Input(format!("--extent: {e}")),
            BasinError::TooManySteps { .. } => {
                Self::Input(format!("{e}: lower --grid, --headings or --duration"))
            }
            BasinError::CsvTooBig { .. } => Self::Input(format!(
                "{e}: lower --grid or --headings, or leave out --csv"
            )),
            e => Self::Input(e.to_string()),
        }
    }
}

/// Parses `x0,x1,y0,y1` (finite, `x0 < x1`, `y0 < y1`).
pub fn parse_extent(s: &str) -> Result<[f64; 4], BasinCommandError> {
    let bad = |why: &str| BasinCommandError::Input(format!("--extent {s:?}: {why}"));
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

fn load(name: &str, duration_s: Option<f64>) -> Result<Scenario, BasinCommandError> {
    let mut s = presets::load_scenario(name)
        .map_err(|e| BasinCommandError::Input(e.to_string()))?
        .scenario;
    if let Some(d) = duration_s {
        s.duration_s = d;
        s.validate(name)
            .map_err(|e| BasinCommandError::Input(format!("--duration {d}: {e}")))?;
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
pub fn run_basin(
    args: &BasinArgs,
    interrupt: &AtomicBool,
) -> Result<BasinSummary, BasinCommandError> {
    let s = load(&args.scenario, args.duration_s)?;
    let laws = if args.laws.is_empty() {
        s.laws.clone()
    } else {
        args.laws.clone()
    };
    for (i, &law) in laws.iter().enumerate() {
        if laws[..i].contains(&law) {
            return Err(BasinCommandError::Input(format!(
                "--law {law} is given twice: each law flies once"
            )));
        }
        if !law.flies(s.path.kind()) {
            return Err(BasinCommandError::Input(format!(
                "--law {law}: does not fly the scenario's path (a {})",
                s.path.kind().name()
            )));
        }
    }
    let extent = match &args.extent {
        Some(e) => parse_extent(e)?,
        None => BasinGrid::default_extent(&s),
    };
    let grid = BasinGrid::new(extent, args.grid, args.headings)?;
    grid.check_size(laws.len(), s.steps(), args.csv.is_some())?;
    // Both outputs are opened (as temporary files beside them) before any
    // flight, so a path that cannot be written is refused up front (exit
    // 2), as `run` refuses it, not after the whole grid has flown.
    let open = |path: &std::path::Path, what: &str| {
        AtomicFile::create(path).map_err(|e| {
            BasinCommandError::Input(format!(
                "cannot write the {what} file {}: {e}",
                path.display()
            ))
        })
    };
    let csv_file = args.csv.as_deref().map(|p| open(p, "CSV")).transpose()?;
    let png_file = args.png.as_deref().map(|p| open(p, "PNG")).transpose()?;
    let total = grid.starts_len() * laws.len() as u64;
    let done = AtomicU64::new(0);
    let mut bar = if args.progress {
        crate::progress::Progress::new(total)
    } else {
        crate::progress::Progress::silent(total)
    }
    .counting("starts");
    let basins = crate::progress::while_counting(
        &mut bar,
        &done,
        std::time::Duration::from_millis(50),
        || {
            basin::compute(
                &s,
                &laws,
                &grid,
                args.precision,
                Some(&done),
                Some(interrupt),
            )
        },
    )?;
    if interrupt.load(Ordering::Relaxed) {
        return Err(BasinCommandError::Interrupted);
    }
    // Both outputs are written to temporary files and moved into place
    // only when both are complete.
    let io = |path: &std::path::Path| {
        let path = path.display().to_string();
        move |source| BasinCommandError::Io { path, source }
    };
    let csv = match (&args.csv, csv_file) {
        (Some(path), Some(mut f)) => {
            {
                let mut w = std::io::BufWriter::new(&mut f);
                // The provenance line of `run`'s CSV first.
                let provenance = crate::report::Provenance::of(&s).comment_line(&s.name);
                writeln!(w, "{provenance}").map_err(io(path))?;
                basin::write_csv(&basins, &mut w).map_err(io(path))?;
                std::io::Write::flush(&mut w).map_err(io(path))?;
            }
            Some((f, path))
        }
        _ => None,
    };
    if let (Some(path), Some(f)) = (&args.png, png_file) {
        let image = basin_image(&s, &basins);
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

/// `circumnav singular`: the singular points of one law's field in the
/// extent, at the target's state at t = 0.
/// Returns the scenario searched with its points (its provenance goes
/// into the JSON).
pub fn run_singular(
    args: &SingularArgs,
) -> Result<(Scenario, Vec<SingularPoint>), BasinCommandError> {
    let s = load(&args.scenario, None)?;
    if !args.law.flies(s.path.kind()) {
        return Err(BasinCommandError::Input(format!(
            "--law {}: does not fly the scenario's path (a {})",
            args.law,
            s.path.kind().name()
        )));
    }
    if !matches!(args.part, Part::Law | Part::Total) {
        return Err(BasinCommandError::Input(format!(
            "--part {}: must be law or total",
            args.part
        )));
    }
    if !(1..=1024).contains(&args.cells) {
        return Err(BasinCommandError::Input(format!(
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
    let points = singular::find_in(
        &config,
        args.law.law(),
        args.part,
        &target,
        &SearchGrid {
            extent,
            cells: args.cells,
        },
    );
    Ok((s, points))
}

/// The singular points of `b`'s law's total field at `t = 0` over `b`'s
/// extent, on a 64² search grid (what a basin's recording shows beside
/// its map).
pub fn basin_singular_points(s: &Scenario, b: &Basin) -> Vec<SingularPoint> {
    let config = s.field_config();
    let target: TargetState = crate::sim::TargetTrack::new(&s.target).state_at(0.0);
    singular::find_in(
        &config,
        b.law.law(),
        Part::Total,
        &target,
        &SearchGrid {
            extent: b.grid.extent,
            cells: 64,
        },
    )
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
