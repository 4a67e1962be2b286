//! The tuning's pictures, drawn by the GPU renderer offscreen (the sweep
//! plots' machinery): the objective of every flight against its number with
//! the best so far as a line, or the front of two metrics over every
//! flight's point. [`fronts`] draws several fronts in one figure (the
//! comparison of laws and heading modes).

use crate::choice::Choice as _;
use glam::DVec2;

use crate::picture::palette::{self, Rgba};
use crate::picture::scene::Marker;
use crate::picture::{Figure, Role, Scene, WorldFrame, WorldView};
use crate::render::RenderError;
use crate::render::offscreen::{Gpu, OffscreenRenderer};

use super::{Goal, Outcome, Tune};

/// The picture's size in pixels.
const SIZE: [u32; 2] = [960, 640];

/// A set of points to draw, and how.
#[derive(Clone, Debug)]
pub struct Series {
    /// The legend's text (empty: not in the legend).
    pub label: String,
    /// Its colour.
    pub color: Rgba,
    /// The points.
    pub points: Vec<[f64; 2]>,
    /// Joined by a line (in the order given).
    pub line: bool,
    /// The line's width in pixels.
    pub width_px: f32,
    /// The dots' size in pixels (0: none).
    pub dot_px: f32,
}

/// A view around every finite point, padded.
fn view_of(series: &[Series]) -> WorldView {
    let mut lo = [f64::INFINITY; 2];
    let mut hi = [f64::NEG_INFINITY; 2];
    for p in series.iter().flat_map(|s| &s.points) {
        if p[0].is_finite() && p[1].is_finite() {
            for j in 0..2 {
                lo[j] = lo[j].min(p[j]);
                hi[j] = hi[j].max(p[j]);
            }
        }
    }
    if !lo[0].is_finite() {
        (lo, hi) = ([0.0; 2], [1.0; 2]);
    }
    let pad = |j: usize| ((hi[j] - lo[j]) * 0.06).max(1e-9 * hi[j].abs().max(1.0));
    let (px, py) = (pad(0), pad(1));
    WorldView::from_extent(lo[0] - px, hi[0] + px, lo[1] - py, hi[1] + py)
}

/// A figure of `series` (drawn in order, the last on top).
pub fn figure(title: &str, axes: [&str; 2], series: &[Series]) -> Figure {
    let view = view_of(series);
    let mut scene = Scene::default();
    for s in series {
        let points: Vec<DVec2> = s
            .points
            .iter()
            .filter(|p| p[0].is_finite() && p[1].is_finite())
            .map(|p| DVec2::new(p[0], p[1]))
            .collect();
        if s.line {
            scene.polyline(Role::Plot, &points, s.color, s.width_px);
        }
        if s.dot_px > 0.0 {
            for &at in &points {
                scene.marker(Role::Plot, at, Marker::Dot, s.dot_px, s.color);
            }
        }
        if !s.label.is_empty() {
            scene.legend.push((s.label.clone(), s.color));
        }
    }
    scene.grid(&view);
    let mut fig = Figure::new(
        WorldFrame {
            view,
            quiver: None,
            scene,
        },
        title.to_owned(),
    );
    fig.axis_labels = [axes[0].to_owned(), axes[1].to_owned()];
    fig
}

/// Renders `series` as an RGBA image.
pub fn fronts(
    title: &str,
    axes: [&str; 2],
    series: &[Series],
) -> Result<image::RgbaImage, RenderError> {
    let gpu = Gpu::fallback().or_else(|_| Gpu::any())?;
    OffscreenRenderer::new(gpu, SIZE[0], SIZE[1])?.render(&figure(title, axes, series))
}

/// The front's points as a staircase (each point's region of dominance
/// outlined), for a line that shows what is dominated.
pub fn staircase(front: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let mut out = Vec::with_capacity(2 * front.len());
    for (i, p) in front.iter().enumerate() {
        if i > 0 {
            out.push([p[0], front[i - 1][1]]);
        }
        out.push(*p);
    }
    out
}

/// Whether a point lies within the front's box widened by half its size
/// on each side.
fn near_box(front: &[[f64; 2]]) -> impl Fn(&[f64; 2]) -> bool + use<> {
    let mut lo = [f64::INFINITY; 2];
    let mut hi = [f64::NEG_INFINITY; 2];
    for p in front {
        for j in 0..2 {
            lo[j] = lo[j].min(p[j]);
            hi[j] = hi[j].max(p[j]);
        }
    }
    let m = [0, 1].map(|j| 0.5 * (hi[j] - lo[j]).max(1e-9 * hi[j].abs().max(1.0)));
    move |p| (0..2).all(|j| p[j] >= lo[j] - m[j] && p[j] <= hi[j] + m[j])
}

/// The tuning's picture: the objective against the flight's number with
/// the best so far, or the front over every flight's point. A front's
/// metrics are drawn as the metrics read (a higher-is-better one is not
/// negated).
pub fn render(tune: &Tune, outcome: &Outcome) -> Result<image::RgbaImage, RenderError> {
    let color = palette::law_color(tune.law);
    let law = tune.law.name();
    match &tune.goal {
        Goal::Minimize(o) => {
            let dots: Vec<[f64; 2]> = outcome
                .evaluations
                .iter()
                .filter_map(|e| e.objective.map(|v| [e.index as f64, v]))
                .collect();
            let mut best: Vec<[f64; 2]> = Vec::new();
            let mut so_far = f64::INFINITY;
            for &[i, v] in &dots {
                if v < so_far {
                    if let Some(&[_, prev]) = best.last() {
                        best.push([i, prev]);
                    }
                    so_far = v;
                    best.push([i, v]);
                }
            }
            if let (Some(&[_, v]), Some(e)) = (best.last(), outcome.evaluations.last()) {
                best.push([e.index as f64, v]);
            }
            let series = [
                Series {
                    label: format!("{law}: each flight"),
                    color,
                    points: dots,
                    line: false,
                    width_px: 0.0,
                    dot_px: 3.5,
                },
                Series {
                    label: "best so far".to_owned(),
                    color: palette::TEXT,
                    points: best,
                    line: true,
                    width_px: 2.0,
                    dot_px: 0.0,
                },
            ];
            fronts(
                &format!("{}: tuning {law}", tune.base.name),
                ["evaluation", o.text()],
                &series,
            )
        }
        Goal::Pareto([a, b]) => {
            let value = |e: &super::Evaluation, m: &str| {
                e.report
                    .as_ref()
                    .ok()
                    .and_then(|r| crate::sweep::metric_value(r, m))
            };
            let point = |e: &super::Evaluation| value(e, a).zip(value(e, b)).map(|(x, y)| [x, y]);
            let mut front: Vec<[f64; 2]> = outcome.front().into_iter().filter_map(point).collect();
            front.sort_by(|p, q| p[0].total_cmp(&q[0]));
            // The other flights near the front only: a flight far off (a
            // gain that never converges) would squash the front to a dot.
            let near = near_box(&front);
            let all: Vec<[f64; 2]> = outcome
                .evaluations
                .iter()
                .filter_map(point)
                .filter(|p| near(p))
                .collect();
            let series = [
                Series {
                    label: "other flights (near the front)".to_owned(),
                    color: palette::SHADE_LEGEND,
                    points: all,
                    line: false,
                    width_px: 0.0,
                    dot_px: 3.0,
                },
                Series {
                    label: format!("{law}: front"),
                    color,
                    points: staircase(&front),
                    line: true,
                    width_px: 2.0,
                    dot_px: 0.0,
                },
                Series {
                    label: String::new(),
                    color,
                    points: front,
                    line: false,
                    width_px: 0.0,
                    dot_px: 5.0,
                },
            ];
            fronts(
                &format!("{}: front of {law}", tune.base.name),
                [a, b],
                &series,
            )
        }
    }
}
