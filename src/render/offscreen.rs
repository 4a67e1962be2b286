//! Offscreen rendering and PNG export.
