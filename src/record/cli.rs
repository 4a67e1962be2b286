//! The recording options of `circumnav run` (flattened into its arguments,
//! so the command line and the library agree on names and defaults).

use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;

use crate::field::{LawKind, Part};
use crate::sim::Scenario;

use super::{FieldOptions, RecordError, RecordOptions, Recorder, Sink};

/// `--rrd`, `--connect`, `--spawn` and the quiver's `--field-*` options.
#[derive(clap::Args, Clone, Debug, Default)]
pub struct RecordArgs {
    /// Record the run for the rerun viewer into this .rrd file.
    #[arg(long, value_name = "FILE", conflicts_with_all = ["connect", "spawn"])]
    pub rrd: Option<PathBuf>,
    /// Stream the run to a running rerun viewer (default: its local proxy).
    #[arg(
        long,
        value_name = "URL",
        num_args = 0..=1,
        default_missing_value = rerun::DEFAULT_CONNECT_URL,
        conflicts_with = "spawn"
    )]
    pub connect: Option<String>,
    /// Start a rerun viewer (the `rerun` executable on the PATH) and stream to it.
    #[arg(long)]
    pub spawn: bool,
    /// The law whose field the recording's quiver shows.
    #[arg(long, value_name = "LAW", default_value = "gvf-normalized")]
    pub field_law: String,
    /// The part of the field the quiver shows (total, law, convergence,
    /// circulation, time-varying, repulsion).
    #[arg(long, value_name = "PART", default_value = "total")]
    pub field_part: String,
    /// Arrows per side of the quiver's grid, centred on the target.
    #[arg(long, value_name = "N", default_value_t = 32)]
    pub field_grid: usize,
    /// Simulated seconds between quivers (0: none).
    #[arg(long, value_name = "S", default_value_t = 1.0)]
    pub field_every: f64,
}

impl RecordArgs {
    /// The options, or `None` when no recording was asked for.
    pub fn options(&self) -> Result<Option<RecordOptions>, RecordError> {
        let sink = match (&self.rrd, &self.connect, self.spawn) {
            (Some(path), _, _) => Sink::File(path.clone()),
            (None, Some(url), _) => Sink::Connect(url.clone()),
            (None, None, true) => Sink::Spawn,
            (None, None, false) => return Ok(None),
        };
        let law = LawKind::from_name(&self.field_law).ok_or_else(|| {
            RecordError::Field(format!(
                "--field-law {}: unknown law (gvf-sum, gvf-normalized, lyapunov)",
                self.field_law
            ))
        })?;
        let part = Part::from_name(&self.field_part).ok_or_else(|| {
            RecordError::Field(format!(
                "--field-part {}: unknown part (total, law, convergence, circulation, \
                 time-varying, repulsion)",
                self.field_part
            ))
        })?;
        let field = FieldOptions {
            law,
            part,
            grid: self.field_grid,
            every_s: self.field_every,
        };
        field.validate()?;
        Ok(Some(RecordOptions { sink, field }))
    }

    /// Opens the recording asked for, if any (see [`Recorder::open`]),
    /// stopped by `interrupt`.
    pub fn open(
        &self,
        scenario: &Scenario,
        interrupt: Arc<AtomicBool>,
    ) -> Result<Option<Recorder>, RecordError> {
        self.options()?
            .map(|o| Recorder::open(o, scenario, interrupt))
            .transpose()
    }
}

#[cfg(test)]
mod tests {
    use clap::Parser;

    use super::*;

    #[derive(Parser)]
    struct Cli {
        #[command(flatten)]
        record: RecordArgs,
    }

    fn options(args: &[&str]) -> Result<Option<RecordOptions>, RecordError> {
        let mut all = vec!["test"];
        all.extend_from_slice(args);
        Cli::try_parse_from(all)
            .map_err(|e| RecordError::Field(e.to_string()))?
            .record
            .options()
    }

    #[test]
    fn no_sink_no_recording() {
        assert!(matches!(options(&[]), Ok(None)));
    }

    #[test]
    fn sinks_and_defaults() {
        let o = options(&["--rrd", "x.rrd"]).ok().flatten();
        let o = o.expect("a file recording");
        assert_eq!(o.sink, Sink::File(PathBuf::from("x.rrd")));
        assert_eq!(o.field, FieldOptions::default());
        let c = options(&["--connect"]).ok().flatten().expect("connect");
        assert_eq!(c.sink, Sink::Connect(rerun::DEFAULT_CONNECT_URL.to_owned()));
        let s = options(&["--spawn"]).ok().flatten().expect("spawn");
        assert_eq!(s.sink, Sink::Spawn);
        assert!(options(&["--rrd", "x.rrd", "--spawn"]).is_err(), "one sink");
    }

    #[test]
    fn field_names_are_parsed() {
        let o = options(&[
            "--rrd",
            "x.rrd",
            "--field-law",
            "gvf-sum",
            "--field-part",
            "time-varying",
            "--field-grid",
            "8",
            "--field-every",
            "2.5",
        ])
        .ok()
        .flatten()
        .expect("options");
        assert_eq!(
            o.field,
            FieldOptions {
                law: LawKind::GvfSum,
                part: Part::TimeVarying,
                grid: 8,
                every_s: 2.5,
            }
        );
        assert!(options(&["--rrd", "x.rrd", "--field-part", "nope"]).is_err());
    }
}
