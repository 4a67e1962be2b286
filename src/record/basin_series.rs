//! A basin as a recording (`circumnav basin … --rrd FILE`): per law its
//! converged-share map as an image (one pixel per cell, the app overlay's
//! colours, [`crate::picture::basin_map::share_image`]) with the verdicts'
//! shares beside it, and the singular points of its total field at `t = 0`
//! over the same extent as labelled points (kind and Poincaré index) on
//! the path's outline; a blueprint with one view per law's map and one per
//! law's singular points.

use glam::DVec2;
use rerun::RecordingStreamBuilder;

use crate::choice::Choice as _;
use crate::field::singular::SingularPoint;
use crate::output::AtomicFile;
use crate::picture::basin_map::share_image;
use crate::picture::palette;
use crate::sim::Scenario;
use crate::sim::basin::Basin;
use crate::sim::batch::Verdict;

use super::archetypes::color;

/// The entity of a law's basin map.
pub fn map_entity(law: &str) -> String {
    format!("/basin/{law}/converged_share")
}

/// The entity of a law's verdict shares (a text document).
pub fn summary_entity(law: &str) -> String {
    format!("/basin/{law}/summary")
}

/// The entity of a law's singular points.
pub fn singular_entity(law: &str) -> String {
    format!("/singular/{law}/points")
}

/// The entity of the path's outline beside a law's singular points.
pub fn path_entity(law: &str) -> String {
    format!("/singular/{law}/path")
}

/// Every verdict's share of `b`'s starts, as the summary's text.
pub fn verdict_shares(b: &Basin) -> String {
    let n = b.outcomes.len().max(1) as f64;
    let mut out = format!(
        "{}: {} starts ({}² cells × {} headings)\n",
        b.law,
        b.outcomes.len(),
        b.grid.grid,
        b.grid.headings
    );
    for &v in Verdict::ALL {
        let k = b.outcomes.iter().filter(|o| o.verdict == v).count();
        out.push_str(&format!("{:14} {:6.2} %\n", v.name(), 100.0 * k as f64 / n));
    }
    out
}

/// Logs `basins` and each law's singular points (`singular`, in the same
/// order) to a recording written to `file` (moved into place only when
/// complete).
pub fn log_basin(
    scenario: &Scenario,
    basins: &[Basin],
    singular: &[Vec<SingularPoint>],
    file: AtomicFile,
) -> anyhow::Result<()> {
    let rec = RecordingStreamBuilder::new("circumnav-basin")
        .enabled(true)
        .recording_name(scenario.name.as_str())
        .save(file.temp_path())?;
    rec.set_log_time_enabled(false);
    rec.set_log_tick_enabled(false);
    let outline: Vec<Vec<[f32; 2]>> = scenario
        .geometry()
        .outline(1024, 1e3)
        .into_iter()
        .map(|line| {
            line.into_iter()
                .map(|p| {
                    let q: DVec2 = p + scenario.target.start;
                    [q.x as f32, q.y as f32]
                })
                .collect()
        })
        .collect();
    let mut views = Vec::new();
    for (b, points) in basins.iter().zip(singular) {
        let law = b.law.name();
        let n = b.grid.grid;
        rec.log_static(
            map_entity(law),
            &rerun::Image::from_rgba32(share_image(b), [n, n]),
        )?;
        rec.log_static(
            summary_entity(law),
            &rerun::TextDocument::new(verdict_shares(b)),
        )?;
        let pos: Vec<[f32; 2]> = points
            .iter()
            .map(|p| [p.position.x as f32, p.position.y as f32])
            .collect();
        let labels: Vec<String> = points
            .iter()
            .map(|p| format!("{} ({:+})", p.kind, p.index))
            .collect();
        let colors: Vec<rerun::Color> = points
            .iter()
            .map(|p| color(palette::singular_color(p.kind)))
            .collect();
        rec.log_static(
            singular_entity(law),
            &rerun::Points2D::new(pos)
                .with_labels(labels)
                .with_colors(colors)
                .with_radii([rerun::Radius::new_ui_points(5.0)]),
        )?;
        rec.log_static(
            path_entity(law),
            &rerun::LineStrips2D::new(outline.clone()).with_colors([color(palette::PATH)]),
        )?;
        views.push((
            "2D",
            format!("{law}: converged share"),
            vec![format!("+ /basin/{law}/converged_share")],
        ));
        views.push((
            "2D",
            format!("{law}: singular points (total field, t = 0)"),
            vec![format!("+ /singular/{law}/**")],
        ));
    }
    super::blueprint::send_grid(&rec, views)?;
    rec.flush_blocking()?;
    // The footer is written when the stream is dropped.
    drop(rec);
    file.commit()?;
    Ok(())
}
