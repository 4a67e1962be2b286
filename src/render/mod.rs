//! The GPU renderer (wgpu, the version eframe re-exports): the quiver of a
//! guidance field as arrows — one instance record per grid point (position,
//! vector, magnitude), the arrow's shape made in the vertex shader — the
//! scene around it (standoff circle,
//! target, vehicles, obstacles, grid), and the text around that (axes, colour
//! legend, title) through egui's painter. It draws inside the app through an
//! egui-wgpu paint callback, and offscreen to a PNG (`circumnav field`).
//!
//! # How the parts fit
//! - Long-lived: [`WorldRenderer`] holds the pipelines and the GPU buffers
//!   (grown by capacity, never shrunk, never recreated per frame). Build it
//!   once per device.
//! - Per frame: a [`WorldFrame`] — the [`WorldView`] (which world rectangle
//!   fills the paint rectangle), an optional [`Quiver`] (the arrows, computed
//!   on the CPU by [`crate::field::batch`] in f32, so they are exactly the
//!   field `src/field` computes) and a [`Scene`] (lines and markers in world
//!   coordinates). Data only; no GPU handles.
//! - [`WorldRenderer::prepare`] uploads a frame, [`WorldRenderer::paint`]
//!   draws it into a render pass whose viewport is the paint rectangle.
//! - Arrows pick a level of detail from their length in pixels
//!   ([`renderer::lod_for_length`]): full arrows (shaft and head) from 6 px,
//!   one-triangle needles from 3 px, and below that one quad whose every
//!   pixel shows the colour of the arrow whose grid cell holds it (the
//!   magnitude, as a colour field). This keeps a 1024² grid within ~3× the
//!   cost of a 64² one on lavapipe, whose cost is per primitive.
//! - Arrow and line records live in storage buffers read by the vertex
//!   shaders; [`app::supports`] tells whether a device can do that (not a
//!   WebGL2-level GL device).
//!
//! # Using it from an eframe app
//! ```ignore
//! // Once, in the app's constructor:
//! let rs = cc.wgpu_render_state.as_ref().expect("wgpu backend");
//! circumnav::render::app::install(rs);
//! // Each frame, in the world view's `ui`:
//! let (rect, _response) = ui.allocate_exact_size(ui.available_size(), egui::Sense::drag());
//! let view = WorldView::fit(center, half_width, rect.size());   // or your own pan/zoom
//! let quiver = Quiver::compute(&BatchSpec { config, target, law, part },
//!                              &QuiverGrid::covering(&view, 64), &QuiverStyle::default())?;
//! let mut scene = Scene::default();
//! scene.grid(&view, palette::GRID);
//! scene.standoff(target.position, r);
//! scene.obstacle(&obstacle);
//! scene.target(target.position, &target_trail);
//! scene.vehicle(p, heading, &trail, palette::law_color(law));
//! let frame = WorldFrame { view, quiver: Some(quiver), scene };
//! ui.painter().add(WorldCallback::new(rect, frame).into_paint_callback());
//! // Axes labels and the colour legend, drawn with egui over the view:
//! overlay::axes(ui.painter(), rect, &view, &overlay::AxesStyle::default());
//! overlay::color_legend(ui.painter(), legend_rect, &frame_quiver_legend);
//! ```
//! [`WorldView::to_screen`] / [`WorldView::to_world`] convert between world
//! coordinates and egui points for hovering, panning and dragging.
//!
//! Only one [`WorldCallback`] is drawn per egui frame (the renderer has one
//! set of per-frame buffers); a second one in the same frame draws the
//! second one's data twice.
//!
//! # Offscreen
//! [`offscreen::Gpu::fallback`] opens a software (or any) adapter;
//! [`offscreen::OffscreenRenderer`] renders a [`offscreen::Figure`] (a frame
//! plus title, axes and legend) through egui-wgpu into a texture and reads
//! it back as RGBA8 (sRGB-encoded, what a PNG holds).
//!
//! # Colours
//! Colours are `[f32; 4]` sRGB-encoded with straight alpha, as a PNG or
//! egui's `Color32` would hold them; the shaders convert when the target
//! format is an `*Srgb` one.

pub mod app;
pub mod basin;
pub mod cli;
pub mod colormap;
pub mod gpu_types;
pub mod offscreen;
pub mod overlay;
pub mod palette;
pub mod quiver;
pub mod renderer;
pub mod scene;

use eframe::egui;
use glam::DVec2;

pub use app::WorldCallback;
pub use colormap::ColorScale;
pub use quiver::{ArrowMode, Quiver, QuiverGrid, QuiverStyle};
pub use renderer::WorldRenderer;
pub use scene::Scene;

/// The WGSL sources, as compiled into the binary (the naga test validates
/// every one).
pub const SHADERS: [(&str, &str); 2] = [
    ("quiver.wgsl", include_str!("shaders/quiver.wgsl")),
    ("scene.wgsl", include_str!("shaders/scene.wgsl")),
];

/// Which world rectangle fills the paint rectangle: `x` and `y` are the
/// world coordinates at the rectangle's left/right and bottom/top edges (y
/// up on screen). The mapping is affine per axis; use [`WorldView::fit`] for
/// equal scales on both axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WorldView {
    /// World x at the left and right edges.
    pub x: [f64; 2],
    /// World y at the bottom and top edges.
    pub y: [f64; 2],
}

impl WorldView {
    /// A view of exactly this extent.
    pub fn from_extent(x0: f64, x1: f64, y0: f64, y1: f64) -> Self {
        Self {
            x: [x0, x1],
            y: [y0, y1],
        }
    }

    /// A view centred on `center`, `half_width` world units either side
    /// horizontally, the height following `size`'s aspect (equal scales).
    pub fn fit(center: DVec2, half_width: f64, size: egui::Vec2) -> Self {
        let aspect = if size.x > 0.0 {
            f64::from(size.y / size.x)
        } else {
            1.0
        };
        let hh = half_width * aspect;
        Self::from_extent(
            center.x - half_width,
            center.x + half_width,
            center.y - hh,
            center.y + hh,
        )
    }

    /// The smallest view with equal scales that holds `[x0, x1] × [y0, y1]`
    /// in a rectangle of `size`, centred on it.
    pub fn fit_extent(x0: f64, x1: f64, y0: f64, y1: f64, size: egui::Vec2) -> Self {
        let c = DVec2::new((x0 + x1) / 2.0, (y0 + y1) / 2.0);
        let (w, h) = ((x1 - x0).abs() / 2.0, (y1 - y0).abs() / 2.0);
        let aspect = if size.x > 0.0 {
            f64::from(size.y / size.x)
        } else {
            1.0
        };
        let hw = w.max(h / aspect.max(1e-9));
        Self::fit(c, hw, size)
    }

    /// The view's centre in world coordinates.
    pub fn center(&self) -> DVec2 {
        DVec2::new((self.x[0] + self.x[1]) / 2.0, (self.y[0] + self.y[1]) / 2.0)
    }

    /// Width and height in world units.
    pub fn size(&self) -> DVec2 {
        DVec2::new(self.x[1] - self.x[0], self.y[1] - self.y[0])
    }

    /// A world point to a screen point in `rect` (egui points, y down).
    pub fn to_screen(&self, rect: egui::Rect, p: DVec2) -> egui::Pos2 {
        let s = self.size();
        let u = (p.x - self.x[0]) / s.x;
        let v = (p.y - self.y[0]) / s.y;
        egui::pos2(
            rect.left() + (u as f32) * rect.width(),
            rect.bottom() - (v as f32) * rect.height(),
        )
    }

    /// A screen point in `rect` to world coordinates.
    pub fn to_world(&self, rect: egui::Rect, pos: egui::Pos2) -> DVec2 {
        let s = self.size();
        let u = f64::from((pos.x - rect.left()) / rect.width());
        let v = f64::from((rect.bottom() - pos.y) / rect.height());
        DVec2::new(self.x[0] + u * s.x, self.y[0] + v * s.y)
    }

    /// World units per screen point along x (for zooming, hit radii).
    pub fn world_per_point(&self, rect: egui::Rect) -> f64 {
        self.size().x / f64::from(rect.width().max(1e-6))
    }

    /// Zooms by `factor` (> 1 zooms in) keeping the world point under
    /// `anchor` (a screen point in `rect`) fixed.
    pub fn zoom_about(&self, rect: egui::Rect, anchor: egui::Pos2, factor: f64) -> Self {
        let a = self.to_world(rect, anchor);
        let f = if factor > 0.0 { 1.0 / factor } else { 1.0 };
        Self::from_extent(
            a.x + (self.x[0] - a.x) * f,
            a.x + (self.x[1] - a.x) * f,
            a.y + (self.y[0] - a.y) * f,
            a.y + (self.y[1] - a.y) * f,
        )
    }

    /// Moves the view by a screen drag of `delta` points (the world follows
    /// the pointer).
    pub fn pan_by(&self, rect: egui::Rect, delta: egui::Vec2) -> Self {
        let s = self.size();
        let dx = -f64::from(delta.x / rect.width()) * s.x;
        let dy = f64::from(delta.y / rect.height()) * s.y;
        Self::from_extent(
            self.x[0] + dx,
            self.x[1] + dx,
            self.y[0] + dy,
            self.y[1] + dy,
        )
    }

    /// The same view moved so that its centre is `center`.
    pub fn centered_on(&self, center: DVec2) -> Self {
        let d = center - self.center();
        Self::from_extent(
            self.x[0] + d.x,
            self.x[1] + d.x,
            self.y[0] + d.y,
            self.y[1] + d.y,
        )
    }
}

/// One frame's data for the world view: what to show and where. Plain data,
/// built on the CPU each frame (or kept while nothing changes).
#[derive(Clone, Debug)]
pub struct WorldFrame {
    /// Which world rectangle fills the paint rectangle.
    pub view: WorldView,
    /// The arrows (drawn under the scene), if any.
    pub quiver: Option<Quiver>,
    /// Lines and markers (drawn over the arrows).
    pub scene: Scene,
}

/// Why rendering failed.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// No wgpu adapter at all.
    #[error(
        "no GPU adapter found (not even a software one): install Mesa's software Vulkan driver \
         lavapipe, e.g. `apt-get install mesa-vulkan-drivers libvulkan1` ({0})"
    )]
    NoAdapter(String),
    /// The adapter would not give a device.
    #[error("the GPU adapter refused to open a device: {0}")]
    Device(String),
    /// A picture larger than the adapter allows, or empty.
    #[error(
        "image size {width}x{height} is not allowed: each side must be 1 to {max} pixels on this adapter"
    )]
    BadSize {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
        /// The adapter's `max_texture_dimension_2d`.
        max: u32,
    },
    /// A quiver grid of 0 or above [`quiver::MAX_GRID`] points a side.
    #[error("grid {0} is not allowed: it must be 1 to {max} arrows a side", max = quiver::MAX_GRID)]
    BadGrid(u32),
    /// The part does not exist for the law, or the slices mismatch.
    #[error(transparent)]
    Batch(#[from] crate::field::batch::BatchError),
    /// Reading the picture back failed.
    #[error("reading the picture back from the GPU failed: {0}")]
    Readback(String),
}
