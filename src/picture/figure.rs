//! What a picture shows, as plain data: a [`WorldFrame`] (the view, the
//! quiver, the scene) and, for a PNG, the [`Figure`] around it (title,
//! axes, colour legend). Built without a GPU; the offscreen renderer draws
//! a figure, the app draws a frame.

use crate::choice::Choice as _;
use std::sync::Arc;

use super::colormap::ColorScale;
use super::palette::{self, Rgba};
use super::quiver::Quiver;
use super::scene::Scene;
use super::view::{WorldView, nice_ticks};

/// One frame's data for the world view: what to show and where. Plain data,
/// built on the CPU each frame (or kept while nothing changes).
#[derive(Clone, Debug)]
pub struct WorldFrame {
    /// Which world rectangle fills the picture.
    pub view: WorldView,
    /// The arrows (drawn under the scene), if any.
    pub quiver: Option<Quiver>,
    /// What the world looks like (drawn over the arrows).
    pub scene: Scene,
}

/// What the colour legend shows.
#[derive(Clone, Debug, PartialEq)]
pub struct ColorLegend {
    /// Linear or log.
    pub scale: ColorScale,
    /// The magnitudes at the colormap's ends.
    pub range: [f32; 2],
    /// A caption, e.g. `|V| (log)`.
    pub label: String,
}

impl ColorLegend {
    /// The legend of a quiver.
    pub fn of(quiver: &Quiver) -> Self {
        Self {
            scale: quiver.style.color_scale,
            range: quiver.color_range,
            label: format!("|V| ({})", quiver.style.color_scale.name()),
        }
    }

    /// Tick values to label on the bar.
    pub fn ticks(&self) -> Vec<f32> {
        let [lo, hi] = self.range;
        match self.scale {
            ColorScale::Linear => nice_ticks(f64::from(lo), f64::from(hi), 5)
                .into_iter()
                .map(|v| v as f32)
                .collect(),
            ColorScale::Log => {
                let (a, b) = (f64::from(lo).log10(), f64::from(hi).log10());
                let decades: Vec<f32> = (a.ceil() as i32..=b.floor() as i32)
                    .map(|k| 10f32.powi(k))
                    .collect();
                if decades.len() >= 2 {
                    let keep = decades.len().div_ceil(6);
                    decades.into_iter().step_by(keep).collect()
                } else {
                    (0..5)
                        .map(|i| 10f64.powf(a + (b - a) * f64::from(i) / 4.0) as f32)
                        .collect()
                }
            }
        }
    }
}

/// What an offscreen picture shows: the world frame, and around it the
/// title, axes and colour legend. The scene's own legend and labels are
/// drawn over the plot.
#[derive(Clone, Debug)]
pub struct Figure {
    /// The world view's data; its view should fill [`Figure::plot_area`]
    /// (use [`WorldView::fit_extent`] with [`Figure::plot_size`]).
    pub frame: Arc<WorldFrame>,
    /// The title above the plot (empty: none).
    pub title: String,
    /// The colour legend right of the plot.
    pub legend: Option<ColorLegend>,
    /// Axes, title and legends around the plot; `false`: the world view
    /// fills the whole image (for pixel-exact tests).
    pub decorated: bool,
    /// Axis names.
    pub axis_labels: [String; 2],
    /// The background colour.
    pub background: Rgba,
}

/// The axis names of a world: `x (east)`, `y (north)`.
pub fn world_axis_labels() -> [String; 2] {
    ["x (east)".to_owned(), "y (north)".to_owned()]
}

impl Figure {
    /// A decorated figure of `frame` with this title and no colour legend.
    pub fn new(frame: impl Into<Arc<WorldFrame>>, title: impl Into<String>) -> Self {
        Self {
            frame: frame.into(),
            title: title.into(),
            legend: None,
            decorated: true,
            axis_labels: world_axis_labels(),
            background: palette::BACKGROUND,
        }
    }

    /// Where the world view lands in an image of `size` pixels: `[left,
    /// top, right, bottom]`, pixels from the top-left corner.
    pub fn plot_area(size: [u32; 2], decorated: bool, with_legend: bool) -> [f32; 4] {
        let (w, h) = (size[0] as f32, size[1] as f32);
        if !decorated {
            return [0.0, 0.0, w, h];
        }
        let (left, right, top, bottom) = (64.0, if with_legend { 104.0 } else { 24.0 }, 48.0, 52.0);
        [
            left,
            top,
            (w - right).max(left + 1.0),
            (h - bottom).max(top + 1.0),
        ]
    }

    /// The plot's width and height in an image of `size` pixels.
    pub fn plot_size(size: [u32; 2], decorated: bool, with_legend: bool) -> [f32; 2] {
        let [l, t, r, b] = Self::plot_area(size, decorated, with_legend);
        [r - l, b - t]
    }
}
