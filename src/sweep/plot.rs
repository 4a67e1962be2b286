//! Sweep plots, drawn by the GPU renderer offscreen (the same machinery as
//! `circumnav field`): one axis gives a line per law of the metric against
//! the swept value; two axes give a heatmap per law, side by side, with a
//! colour bar. Points with feasibility warnings are shaded (grey bands on a
//! line plot, a white veil and a dot on a heatmap cell); null metrics are
//! drawn as gaps (line) or grey cells (heatmap).

use crate::choice::Choice as _;
use glam::DVec2;

use crate::picture::colormap::{ColorScale, viridis};
use crate::picture::scene::Marker;
use crate::picture::{ColorLegend, Figure, Role, Scene, WorldFrame, WorldView, palette};
use crate::render::RenderError;
use crate::render::offscreen::{Gpu, OffscreenRenderer};

use super::{PointResult, Sweep, metric_value};

/// Whether values are log-spaced (all positive, constant ratio, spanning at
/// least a factor 10): such an axis is drawn in log10.
fn is_log_spaced(v: &[f64]) -> bool {
    if v.len() < 3 || v.iter().any(|&x| x <= 0.0) {
        return false;
    }
    let r = v[1] / v[0];
    v.windows(2).all(|w| ((w[1] / w[0]) / r - 1.0).abs() < 1e-9) && v[v.len() - 1] / v[0] >= 10.0
}

fn axis_coord(log: bool, v: f64) -> f64 {
    if log { v.log10() } else { v }
}

fn axis_label(name: &str, log: bool) -> String {
    if log {
        format!("log10 {name}")
    } else {
        name.to_owned()
    }
}

/// Renders the sweep's plot of `metric` as an RGBA image.
pub fn render(
    sweep: &Sweep,
    results: &[PointResult],
    metric: &str,
) -> Result<image::RgbaImage, RenderError> {
    let gpu = Gpu::fallback().or_else(|_| Gpu::any())?;
    if sweep.axes.len() == 1 {
        let size = [960, 640];
        let fig = line_figure(sweep, results, metric);
        OffscreenRenderer::new(gpu, size[0], size[1])?.render(&fig)
    } else {
        let panel = [560, 520];
        let laws = sweep.base.laws.len().max(1) as u32;
        let mut out = image::RgbaImage::from_pixel(
            panel[0] * laws,
            panel[1],
            image::Rgba([255, 255, 255, 255]),
        );
        let mut r = OffscreenRenderer::new(gpu, panel[0], panel[1])?;
        for li in 0..sweep.base.laws.len() {
            let fig = heatmap_figure(sweep, results, metric, li);
            let img = r.render(&fig)?;
            image::imageops::overlay(&mut out, &img, i64::from(panel[0] * li as u32), 0);
        }
        Ok(out)
    }
}

fn line_figure(sweep: &Sweep, results: &[PointResult], metric: &str) -> Figure {
    let axis = &sweep.axes[0];
    let log = is_log_spaced(&axis.values);
    let xs: Vec<f64> = results
        .iter()
        .map(|r| axis_coord(log, r.values[0]))
        .collect();
    let mut scene = Scene::default();
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for r in results {
        for m in &r.laws {
            if let Some(v) = metric_value(m, metric) {
                lo = lo.min(v);
                hi = hi.max(v);
            }
        }
    }
    if !lo.is_finite() {
        (lo, hi) = (0.0, 1.0);
    }
    let pad = ((hi - lo) * 0.08).max(1e-9 * hi.abs().max(1.0));
    let (y0, y1) = (lo - pad, hi + pad);
    let (x0, x1) = match (xs.first(), xs.last()) {
        (Some(&a), Some(&b)) if b > a => (a, b),
        (Some(&a), _) => (a - 0.5, a + 0.5),
        _ => (0.0, 1.0),
    };
    let xpad = (x1 - x0) * 0.03;
    let view = WorldView::from_extent(x0 - xpad, x1 + xpad, y0, y1);
    // Infeasible points: a band half-way to each neighbour.
    for (i, r) in results.iter().enumerate() {
        if r.warnings.is_empty() {
            continue;
        }
        let left = if i > 0 {
            0.5 * (xs[i - 1] + xs[i])
        } else {
            x0 - xpad
        };
        let right = if i + 1 < xs.len() {
            0.5 * (xs[i] + xs[i + 1])
        } else {
            x1 + xpad
        };
        let (a, b) = (DVec2::new(left, y0), DVec2::new(right, y1));
        scene.rect(Role::Plot, a, b, palette::SHADE);
    }
    for (li, law) in sweep.base.laws.iter().enumerate() {
        let color = palette::law_color(*law);
        // Gaps where the metric is null.
        let mut run: Vec<DVec2> = Vec::new();
        for (i, r) in results.iter().enumerate() {
            match r.laws.get(li).and_then(|m| metric_value(m, metric)) {
                Some(v) => run.push(DVec2::new(xs[i], v)),
                None => {
                    scene.polyline(Role::Plot, &run, color, 2.5);
                    run.clear();
                }
            }
        }
        scene.polyline(Role::Plot, &run, color, 2.5);
        for (i, r) in results.iter().enumerate() {
            if let Some(v) = r.laws.get(li).and_then(|m| metric_value(m, metric)) {
                let at = DVec2::new(xs[i], v);
                scene.marker(Role::Plot, at, Marker::Dot, 4.0, color);
            }
        }
        scene.legend.push((law.name().to_owned(), color));
    }
    scene.grid(&view);
    if results.iter().any(|r| !r.warnings.is_empty()) {
        scene.legend.push((
            "grey: feasibility warnings".to_owned(),
            palette::SHADE_LEGEND,
        ));
    }
    let mut fig = Figure::new(
        WorldFrame {
            view,
            quiver: None,
            scene,
        },
        format!("{}: {metric} against {}", sweep.name, axis.param),
    );
    fig.axis_labels = [axis_label(&axis.param.to_string(), log), metric.to_owned()];
    fig
}

fn heatmap_figure(sweep: &Sweep, results: &[PointResult], metric: &str, li: usize) -> Figure {
    let (ax, ay) = (&sweep.axes[0], &sweep.axes[1]);
    let (logx, logy) = (is_log_spaced(&ax.values), is_log_spaced(&ay.values));
    let cx: Vec<f64> = ax.values.iter().map(|&v| axis_coord(logx, v)).collect();
    let cy: Vec<f64> = ay.values.iter().map(|&v| axis_coord(logy, v)).collect();
    let edges = |c: &[f64]| -> Vec<f64> {
        let n = c.len();
        if n == 1 {
            return vec![c[0] - 0.5, c[0] + 0.5];
        }
        let mut e = vec![c[0] - 0.5 * (c[1] - c[0])];
        e.extend(c.windows(2).map(|w| 0.5 * (w[0] + w[1])));
        e.push(c[n - 1] + 0.5 * (c[n - 1] - c[n - 2]));
        e
    };
    let (ex, ey) = (edges(&cx), edges(&cy));
    let view = WorldView::from_extent(ex[0], ex[ex.len() - 1], ey[0], ey[ey.len() - 1]);
    // The colour range over every law, so the panels compare.
    let all: Vec<f64> = results
        .iter()
        .flat_map(|r| r.laws.iter().filter_map(|m| metric_value(m, metric)))
        .filter(|v| v.is_finite())
        .collect();
    let lo = all.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = all.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let (lo, hi) = if lo.is_finite() {
        (lo, if hi > lo { hi } else { lo + 1.0 })
    } else {
        (0.0, 1.0)
    };
    let scale = if lo > 0.0 && hi / lo > 30.0 {
        ColorScale::Log
    } else {
        ColorScale::Linear
    };
    let range = [lo as f32, hi as f32];
    let mut scene = Scene::default();
    let nx = ax.values.len();
    for r in results {
        let (i, j) = (r.index / ay.values.len(), r.index % ay.values.len());
        if i >= nx {
            continue;
        }
        let (a, b) = (DVec2::new(ex[i], ey[j]), DVec2::new(ex[i + 1], ey[j + 1]));
        let color = match r.laws.get(li).and_then(|m| metric_value(m, metric)) {
            Some(v) => {
                let c = viridis(scale.normalize(v as f32, range));
                [c[0], c[1], c[2], 1.0]
            }
            None => palette::NULL_CELL,
        };
        scene.rect(Role::Plot, a, b, color);
        if !r.warnings.is_empty() {
            scene.rect(Role::Plot, a, b, palette::VEIL);
            let mid = 0.5 * (a + b);
            scene.marker(Role::Plot, mid, Marker::Dot, 3.0, palette::VEIL_DOT);
        }
    }
    let law = sweep.base.laws[li];
    if results.iter().any(|r| !r.warnings.is_empty()) {
        scene.legend = vec![(
            "veiled, dotted: feasibility warnings".to_owned(),
            palette::VEIL_LEGEND,
        )];
    }
    let mut fig = Figure::new(
        WorldFrame {
            view,
            quiver: None,
            scene,
        },
        format!("{}: {metric}", law.name()),
    );
    fig.legend = Some(ColorLegend {
        scale,
        range,
        label: format!("{metric} ({})", scale.name()),
    });
    fig.axis_labels = [
        axis_label(&ax.param.to_string(), logx),
        axis_label(&ay.param.to_string(), logy),
    ];
    fig
}
