//! Drawing a picture of a world: the plain description in
//! [`crate::picture`] (scene, quiver, palette, view, figure) drawn on the
//! GPU (wgpu) or with egui's painter, in the app and offscreen for PNGs.
//! Everything here needs the feature `app`.
//!
//! # The outputs
//! - The GPU renderer ([`renderer`], [`callback`]): [`WorldRenderer`] holds the
//!   pipelines and buffers (grown by capacity, never recreated per frame);
//!   [`WorldRenderer::prepare`] turns a frame into its vertex records and
//!   uploads them, [`WorldRenderer::paint`] draws. In the app a
//!   [`WorldCallback`] (an egui-wgpu paint callback) does both. Arrows pick
//!   a level of detail from their length in pixels: full arrows from 6 px,
//!   needles from 3 px, below that one quad whose every pixel shows the
//!   colour of the arrow whose grid cell holds it (a 1024² grid costs ~3×
//!   a 64² one on lavapipe, whose cost is per primitive).
//! - egui's painter ([`painter`]), where there is no GPU renderer: the same
//!   triangles on the CPU, in one mesh.
//! - Offscreen ([`offscreen`]): a [`Figure`](crate::picture::Figure) through egui-wgpu into a
//!   texture, read back as RGBA8 (what a PNG holds); [`overlay`] draws the
//!   text around and over the plot (axes, title, colour bar, legend,
//!   labels) for the app and the PNG alike.
//! - The recorder (`crate::record`) turns the scene and the quiver into
//!   rerun archetypes.
//!
//! ```ignore
//! // Once, in the app's constructor:
//! circumnav::render::callback::install(cc.wgpu_render_state.as_ref()?);
//! // Each frame:
//! let view = WorldView::fit(center, half_width, rect.size().into());
//! let quiver = Quiver::compute(&BulkSpec { config, target, law, part },
//!                              &QuiverGrid::covering(&view, 64), &QuiverStyle::default())?;
//! let scene = Scene::world(world, Trails::Given { target, flights }, true);
//! let frame = WorldFrame { view, quiver: Some(quiver), scene };
//! ui.painter().add(WorldCallback::new(rect, frame).into_shape());
//! ```
//!
//! Only one [`WorldCallback`] is drawn per egui frame (the renderer has one
//! set of per-frame buffers); a second one in the same frame draws the
//! second one's data twice.
//!
//! Colours are sRGB-encoded with straight alpha, as a PNG or egui's
//! `Color32` hold them; the shaders convert when the target format is an
//! `*Srgb` one.

// Drawing a picture (the plain data of [`crate::picture`]): wgpu (the GPU
// renderer, offscreen PNGs) and egui (the painter, the text around the
// plot), for the app and `circumnav field`.
pub mod callback;
pub mod gpu_types;
pub mod offscreen;
pub mod overlay;
pub mod painter;
pub mod renderer;

pub use callback::WorldCallback;
pub use renderer::WorldRenderer;

/// The WGSL sources, as compiled into the binary (the naga test validates
/// every one).
pub const SHADERS: [(&str, &str); 2] = [
    ("quiver.wgsl", include_str!("shaders/quiver.wgsl")),
    ("scene.wgsl", include_str!("shaders/scene.wgsl")),
];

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
    /// The quiver could not be computed (a bad grid, a part the law lacks).
    #[error(transparent)]
    Quiver(#[from] crate::picture::quiver::QuiverError),
    /// Reading the picture back failed.
    #[error("reading the picture back from the GPU failed: {0}")]
    Readback(String),
}
