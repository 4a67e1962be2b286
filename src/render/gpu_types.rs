//! The structs the GPU reads, laid out exactly as the WGSL declares them:
//! `#[repr(C)]`, `bytemuck::Pod`, every padding byte an explicit field, and
//! sizes checked at compile time.

use bytemuck::{Pod, Zeroable};

pub use crate::picture::colormap::LUT_LEN;
pub use crate::picture::quiver::ArrowInstance;

/// One straight line segment, width in pixels (WGSL `LineInstance`, 48 bytes).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct LineInstance {
    /// Start, world coordinates.
    pub a: [f32; 2],
    /// End, world coordinates.
    pub b: [f32; 2],
    /// sRGB colour, straight alpha.
    pub color: [f32; 4],
    /// Width in physical pixels.
    pub width_px: f32,
    /// Padding to 16-byte multiples.
    pub _pad: [f32; 3],
}

/// One vertex of a filled marker triangle (WGSL `MarkerVertex`, 32 bytes):
/// the screen position is the world `anchor` plus a pixel `offset_px` (y up),
/// so markers keep their size when zooming; world-sized fills use a zero
/// offset.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct MarkerVertex {
    /// Anchor, world coordinates.
    pub anchor: [f32; 2],
    /// Offset from the anchor in physical pixels, y up.
    pub offset_px: [f32; 2],
    /// sRGB colour, straight alpha.
    pub color: [f32; 4],
}

/// The per-frame uniform shared by both shaders (WGSL `Globals`).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct Globals {
    /// World coordinates at the viewport's bottom-left corner.
    pub world_min: [f32; 2],
    /// World width and height of the viewport.
    pub world_size: [f32; 2],
    /// Viewport size in physical pixels.
    pub viewport_px: [f32; 2],
    /// Full arrow length in world units (along x).
    pub arrow_length: f32,
    /// 0: unit arrows; 1: scaled by magnitude (clamped).
    pub arrow_mode: u32,
    /// Scaled mode: the magnitude drawn at full length.
    pub scale_ref: f32,
    /// Scaled mode: the shortest arrow, as a fraction of full length.
    pub min_length_fraction: f32,
    /// 0: linear colour scale; 1: log10.
    pub color_scale: u32,
    /// Level of detail: 0 full arrows (9 vertices), 1 needles (one
    /// triangle), 2 pixel fills (see [`super::quiver::lod_for_length`]).
    pub arrow_lod: u32,
    /// The magnitudes at the two ends of the colormap.
    pub color_range: [f32; 2],
    /// Shaft half-width as a fraction of the arrow's length.
    pub shaft_half_width: f32,
    /// The thinnest shaft half-width in pixels.
    pub min_half_width_px: f32,
    /// Head length as a fraction of the arrow's length.
    pub head_length: f32,
    /// Head half-width as a fraction of the arrow's length.
    pub head_half_width: f32,
    /// 1 when the target format is `*Srgb` (colours are then linearised).
    pub srgb_target: u32,
    /// Arrows in the frame.
    pub arrow_count: u32,
    /// The quiver grid's lower-left corner (world), for pixel fills.
    pub grid_origin: [f32; 2],
    /// The quiver grid's cell size (world).
    pub grid_cell: [f32; 2],
    /// Grid points along x and y.
    pub grid_n: [u32; 2],
    /// Padding to 16 bytes before the table.
    pub _pad2: [u32; 2],
    /// The colormap's control points, sRGB, alpha 1.
    pub lut: [[f32; 4]; LUT_LEN],
}

const _: () = assert!(std::mem::size_of::<ArrowInstance>() == 24);
const _: () = assert!(std::mem::size_of::<LineInstance>() == 48);
const _: () = assert!(std::mem::size_of::<MarkerVertex>() == 32);
const _: () = assert!(std::mem::size_of::<Globals>() == 112 + 16 * LUT_LEN);
