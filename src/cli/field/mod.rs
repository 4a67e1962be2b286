//! `circumnav field`: the arguments, parsed into the renderer's plain
//! [`FieldArgs`](command::FieldArgs); the command itself is [`command`] (the
//! feature `app`: it draws on the GPU).

#[cfg(feature = "app")]
pub mod command;

use std::path::PathBuf;

use crate::field::{LawKind, Part};

use super::{Failure, choice};

/// `circumnav field` arguments. Only `--png` (or `--csv`) is required: by default the
/// picture is the scenario's first law's total field (as a recording's quiver),
/// 32 arrows a side, 800×800, log colour scale, at T = 0, centred on the
/// target and wide enough for the orbit and the obstacles.
#[derive(Clone, Debug, clap::Args)]
pub(super) struct FieldFlags {
    /// A scenario file (TOML) or a preset name (see `circumnav presets`).
    scenario: String,
    /// Which law (default: the scenario's first).
    #[arg(long, value_name = "LAW", value_parser = choice::<LawKind>("law"))]
    law: Option<LawKind>,
    /// Which part: the total of Eq. 22 (with obstacles), the law's own
    /// vector, one of its three GVF parts (GVF laws only), or the repulsion.
    #[arg(long, value_name = "PART", default_value = super::PICTURE_PART,
          value_parser = choice::<Part>("part"))]
    part: Part,
    /// Draw every arrow the same length (colour still shows the magnitude);
    /// default: length by magnitude, clamped.
    #[arg(long)]
    unit_arrows: bool,
    /// Arrows a side (1 to 2048).
    #[arg(long, value_name = "N", default_value_t = 32)]
    grid: u32,
    /// Image size in pixels, WxH.
    #[arg(long, value_name = "WxH", default_value = "800x800", value_parser = parse_size)]
    size: [u32; 2],
    /// World extent x0,x1,y0,y1 (default: centred on the target at T, wide
    /// enough for the orbit and the obstacles).
    #[arg(long, value_name = "x0,x1,y0,y1", allow_hyphen_values = true,
          value_parser = parse_extent)]
    extent: Option<[f64; 4]>,
    /// Colour scale of the magnitude.
    #[arg(long, value_name = "SCALE", default_value = "log",
          value_parser = choice::<crate::picture::ColorScale>("colour scale"))]
    color_scale: crate::picture::ColorScale,
    /// Fly the scenario to this time (seconds) first; the field is drawn
    /// for the target's state then.
    #[arg(long, value_name = "T", default_value_t = 0.0)]
    time: f64,
    /// Overlay every law's flown path (and the target's) up to T.
    #[arg(long)]
    trajectory: bool,
    /// Draw the obstacle activation curves P(ρ_o/R) of both shapes (the
    /// paper's Fig. 11) instead of a field.
    #[arg(long)]
    activation: bool,
    /// The picture's title (default: scenario, law, part, arrows, time).
    #[arg(long, value_name = "TEXT")]
    title: Option<String>,
    /// The PNG to write.
    #[arg(long, value_name = "FILE", required_unless_present = "csv")]
    png: Option<PathBuf>,
    /// Also (or instead) write the field's vectors as CSV: `run`'s
    /// provenance line, then `x,y,vx,vy` for every grid point, in f64 (with
    /// `--extent`, the `--grid` cell centres of exactly that extent; for
    /// gvf-parametric each point with the η of its closest path point).
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
}

impl FieldFlags {
    /// Draws the picture (or says the build cannot).
    pub(super) fn run(self) -> Result<(), Failure> {
        #[cfg(feature = "app")]
        {
            let args = self.into_args()?;
            let summary = command::run(&args).map_err(failure)?;
            if summary.non_finite > 0 {
                eprintln!(
                    "warning: the path's φ is NaN or infinite at {} of {} grid points; \
                     the field is zero there",
                    summary.non_finite,
                    u64::from(args.grid) * u64::from(args.grid)
                );
            }
            Ok(())
        }
        #[cfg(not(feature = "app"))]
        {
            Err(super::without("app", "`circumnav field` draws on the GPU"))
        }
    }

    /// The renderer's options.
    #[cfg(feature = "app")]
    fn into_args(self) -> Result<command::FieldArgs, Failure> {
        let color_scale = self.color_scale;
        Ok(command::FieldArgs {
            scenario: self.scenario,
            law: self.law,
            part: self.part,
            unit_arrows: self.unit_arrows,
            grid: self.grid,
            size: self.size,
            extent: self.extent,
            color_scale,
            time: self.time,
            trajectory: self.trajectory,
            activation: self.activation,
            title: self.title,
            png: self.png,
            csv: self.csv,
        })
    }
}

/// Bad input (exit code 2), including a size or grid the adapter does not
/// allow; a rendering or writing failure is 1.
#[cfg(feature = "app")]
fn failure(e: command::FieldError) -> Failure {
    use crate::render::RenderError;
    use command::FieldError;
    match e {
        FieldError::Input(_)
        | FieldError::Render(RenderError::BadSize { .. } | RenderError::Quiver(_)) => {
            Failure::input(e)
        }
        FieldError::Render(_) | FieldError::Io { .. } => Failure::from(e),
    }
}

/// Parses `WxH` (two whole numbers; the renderer checks their range).
fn parse_size(s: &str) -> Result<[u32; 2], String> {
    let bad = || format!("expected WxH, two whole numbers of pixels (e.g. 800x800), not {s:?}");
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(bad)?;
    let side = |v: &str| v.trim().parse::<u32>().map_err(|_| bad());
    Ok([side(w)?, side(h)?])
}

/// Parses `x0,x1,y0,y1` (four numbers; the renderer checks that they make
/// a rectangle).
fn parse_extent(s: &str) -> Result<[f64; 4], String> {
    let bad = || format!("expected x0,x1,y0,y1, four numbers (e.g. -20,20,-20,20), not {s:?}");
    let v: Vec<f64> = s
        .split(',')
        .map(|p| p.trim().parse::<f64>().map_err(|_| bad()))
        .collect::<Result<_, _>>()?;
    <[f64; 4]>::try_from(v).map_err(|_| bad())
}

#[cfg(test)]
mod tests {
    use clap::Parser as _;

    use super::super::{Cli, Verb};
    use super::*;

    #[test]
    fn only_the_png_is_required_and_the_picture_is_the_recordings() {
        let cli = Cli::try_parse_from(["circumnav", "field", "seed-pulse", "--png", "f.png"]);
        let Ok(Cli {
            command: Some(Verb::Field(f)),
            ..
        }) = cli
        else {
            panic!("`field seed-pulse --png f.png` does not parse");
        };
        assert_eq!(f.png, Some(PathBuf::from("f.png")));
        assert_eq!(
            (f.law, f.part, f.grid, f.size),
            (None, Part::Total, 32, [800, 800]),
            "the scenario's first law"
        );
        #[cfg(feature = "record")]
        {
            let r = crate::record::FieldOptions::default();
            assert_eq!((f.law, f.part, f.grid as usize), (r.law, r.part, r.grid));
        }
    }

    #[test]
    fn size_is_two_whole_numbers() {
        assert_eq!(parse_size("800x600"), Ok([800, 600]));
        assert_eq!(parse_size(" 16 X 9 "), Ok([16, 9]));
        assert_eq!(
            parse_size("0x100"),
            Ok([0, 100]),
            "the range is the renderer's"
        );
        for bad in ["800", "800x", "x600", "8.5x6", "-1x5", "axb"] {
            let e = parse_size(bad).expect_err(bad);
            assert!(e.contains("WxH") && e.contains(bad), "{e}");
        }
    }

    #[test]
    fn extent_is_four_numbers() {
        assert_eq!(
            parse_extent("-20,20,-1.5,1e1"),
            Ok([-20.0, 20.0, -1.5, 10.0])
        );
        assert_eq!(parse_extent("5,-5,0,1"), Ok([5.0, -5.0, 0.0, 1.0]));
        for bad in ["1,2,3", "1,2,3,4,5", "a,b,c,d", ""] {
            let e = parse_extent(bad).expect_err(bad);
            assert!(e.contains("x0,x1,y0,y1"), "{e}");
        }
    }
}
