//! A sweep as a recording: each point's metrics as series over the sweep
//! (timeline `point`, the grid index; the swept values are logged beside them
//! as series of their own, so the viewer can show metric against value).

use rerun::RecordingStreamBuilder;

use crate::output::AtomicFile;
use crate::sweep::{PointResult, Sweep, basin_metrics, formation_metrics, metric_value, metrics};

/// Logs `results` to a recording written to `file` (moved into place only
/// when complete).
pub fn log_sweep(sweep: &Sweep, results: &[PointResult], file: AtomicFile) -> anyhow::Result<()> {
    let rec = RecordingStreamBuilder::new("circumnav-sweep")
        .enabled(true)
        .recording_name(sweep.name.as_str())
        .save(file.temp_path())?;
    // Only the sweep's own index as a time line: the wall clock says nothing.
    rec.set_log_time_enabled(false);
    rec.set_log_tick_enabled(false);
    rec.log_static(
        "sweep/description",
        &rerun::TextDocument::new(format!(
            "{}\n\n{}\naxes: {}",
            sweep.name,
            sweep.description,
            sweep
                .axes
                .iter()
                .map(|a| a.param.to_string())
                .collect::<Vec<_>>()
                .join(" × ")
        )),
    )?;
    // Every metric the CSV has: the maths §7 ones, a formation's, a basin's.
    let keys: Vec<&str> = metrics()
        .map(|d| d.key)
        .chain(formation_metrics().map(|d| d.key))
        .chain(basin_metrics().map(|d| d.key))
        .collect();
    for r in results {
        rec.set_time_sequence("point", r.index as i64);
        for (a, v) in sweep.axes.iter().zip(&r.values) {
            rec.log(
                format!("sweep/axes/{}", a.param),
                &rerun::Scalars::single(*v),
            )?;
        }
        for m in &r.laws {
            for key in &keys {
                if let Some(v) = metric_value(m, key) {
                    rec.log(
                        format!("sweep/metrics/{key}/{}", m.law),
                        &rerun::Scalars::single(v),
                    )?;
                }
            }
        }
        if !r.warnings.is_empty() {
            rec.log(
                "sweep/warnings",
                &rerun::TextLog::new(format!("point {}: {}", r.index, r.warnings.join(", ")))
                    .with_level(rerun::TextLogLevel::WARN),
            )?;
        }
    }
    rec.flush_blocking()?;
    // The footer is written when the stream is dropped.
    drop(rec);
    file.commit()?;
    Ok(())
}
