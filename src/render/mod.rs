//! Pictures of a world: one description of what a world looks like, and
//! the outputs that draw it.
//!
//! # The description (plain data, no GPU, egui or rerun)
//! - [`scene`]: the [`Scene`] — the path (standoff circle) and its ±ε band,
//!   the obstacles with their half-activation ring, the target and its
//!   trail, each flight's vehicle and trail, labels and the legend — built
//!   from a [`crate::sim::World`] by [`Scene::world`]; every item says what
//!   it is ([`Role`]).
//! - [`quiver`]: the arrows of a guidance field on a grid ([`Quiver`]),
//!   computed on the CPU by [`crate::field::batch`] in f32 (exactly the
//!   field `src/field` computes), for any [`crate::field::GuidanceLaw`];
//!   how every output sizes, colours and shapes an arrow ([`quiver::ARROW`],
//!   [`quiver::lod_for_length`]).
//! - [`palette`]: every colour, flights by [`crate::sim::FlightId`];
//!   [`colormap`]: viridis for the magnitudes.
//! - [`view`]: the one view transform ([`WorldView`]: which world rectangle
//!   fills the picture); [`figure`]: a [`WorldFrame`] (view, quiver, scene)
//!   and the [`Figure`] a PNG puts around it.
//!
//! # The outputs
//! - The GPU renderer ([`renderer`], [`app`]): [`WorldRenderer`] holds the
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
//! - Offscreen ([`offscreen`]): a [`Figure`] through egui-wgpu into a
//!   texture, read back as RGBA8 (what a PNG holds); [`overlay`] draws the
//!   text around and over the plot (axes, title, colour bar, legend,
//!   labels) for the app and the PNG alike.
//! - The recorder (`crate::record`) turns the scene and the quiver into
//!   rerun archetypes.
//!
//! ```ignore
//! // Once, in the app's constructor:
//! circumnav::render::app::install(cc.wgpu_render_state.as_ref()?);
//! // Each frame:
//! let view = WorldView::fit(center, half_width, rect.size().into());
//! let quiver = Quiver::compute(&BatchSpec { config, target, law, part },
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

// The description of a picture: plain data (glam and colours), built
// without a GPU, egui or rerun; the recorder and the sweeps use it too.
pub mod colormap;
pub mod figure;
pub mod gpu_types;
pub mod palette;
pub mod quiver;
pub mod scene;
pub mod view;

// Drawing it: wgpu (the GPU renderer, offscreen PNGs) and egui (the
// painter, the text around the plot), for the app and `circumnav field`.
pub mod app;
pub mod basin;
pub mod cli;
pub mod offscreen;
pub mod overlay;
pub mod painter;
pub mod renderer;

pub use app::WorldCallback;
pub use colormap::ColorScale;
pub use figure::{ColorLegend, Figure, WorldFrame};
pub use quiver::{ArrowMode, Quiver, QuiverGrid, QuiverStyle};
pub use renderer::WorldRenderer;
pub use scene::{Role, Scene};
pub use view::WorldView;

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
