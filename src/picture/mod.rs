//! What a picture of a world holds, as plain data (glam and colours; no
//! GPU, egui or rerun): built on the CPU under no feature, so the app's GPU
//! and painter paths ([`crate::render`]), the PNGs, the basin map and the
//! recorder (`crate::record`) all draw the same description.
//!
//! - [`scene`]: the [`Scene`] — the path and its ±ε band, the obstacles
//!   with their half-activation ring, the target and its trail, each
//!   flight's vehicle and trail, labels and the legend — built from a
//!   [`crate::sim::World`] by [`Scene::world`]; every item says what it is
//!   ([`Role`]).
//! - [`quiver`]: the arrows of a guidance field on a grid ([`Quiver`]),
//!   computed on the CPU by [`crate::field::bulk`] in f32 (exactly the
//!   field `src/field` computes), for any [`crate::field::GuidanceLaw`];
//!   how every output sizes, colours and shapes an arrow
//!   ([`quiver::ARROW`], [`quiver::lod_for_length`]).
//! - [`palette`]: every colour, a law's by the law
//!   ([`palette::law_color`]); [`colormap`]: viridis for the magnitudes.
//! - [`view`]: the one view transform ([`WorldView`]: which world
//!   rectangle fills the picture); [`figure`]: a [`WorldFrame`] (view,
//!   quiver, scene) and the [`Figure`] a PNG puts around it.
//! - [`basin_map`]: the basin's picture, rasterized on the CPU;
//!   [`png`]: writing an RGBA8 picture as a PNG, atomically.
//!
//! Colours are sRGB-encoded with straight alpha, as a PNG or egui's
//! `Color32` hold them.

pub mod basin_map;
pub mod colormap;
pub mod figure;
pub mod palette;
pub mod png;
pub mod quiver;
pub mod scene;
pub mod view;

pub use colormap::ColorScale;
pub use figure::{ColorLegend, Figure, WorldFrame};
pub use quiver::{ArrowMode, Quiver, QuiverError, QuiverGrid, QuiverStyle};
pub use scene::{Role, Scene};
pub use view::WorldView;
