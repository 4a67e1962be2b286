//! The scene's colours (sRGB, straight alpha), chosen to stand apart from
//! viridis: the laws in warm hues and black, the target in blue-free greys.

use crate::field::LawKind;

/// The figure's background.
pub const BACKGROUND: [f32; 4] = [1.0, 1.0, 1.0, 1.0];
/// Grid lines.
pub const GRID: [f32; 4] = [0.0, 0.0, 0.0, 0.10];
/// The standoff circle.
pub const STANDOFF: [f32; 4] = [0.0, 0.0, 0.0, 0.85];
/// The target marker.
pub const TARGET: [f32; 4] = [0.05, 0.05, 0.05, 1.0];
/// The target's trail.
pub const TARGET_TRAIL: [f32; 4] = [0.35, 0.35, 0.35, 0.9];
/// An obstacle's keep-out circle.
pub const OBSTACLE: [f32; 4] = [0.55, 0.10, 0.10, 0.95];
/// An obstacle's keep-out fill.
pub const OBSTACLE_FILL: [f32; 4] = [0.55, 0.10, 0.10, 0.10];
/// The faint ring where an obstacle's activation is one half.
pub const OBSTACLE_HALF: [f32; 4] = [0.55, 0.10, 0.10, 0.40];
/// Text and axes.
pub const TEXT: [f32; 4] = [0.1, 0.1, 0.1, 1.0];

/// A law's vehicle and trail colour (distinct for the three laws).
pub fn law_color(law: LawKind) -> [f32; 4] {
    match law {
        LawKind::GvfSum => [0.89, 0.10, 0.11, 1.0],
        LawKind::GvfNormalized => [0.90, 0.45, 0.00, 1.0],
        LawKind::Lyapunov => [0.80, 0.15, 0.75, 1.0],
        LawKind::GvfParametric => [0.10, 0.55, 0.30, 1.0],
    }
}

/// The colour for the `i`-th flown law by name (a built-in law's colour,
/// else one of a few extra hues).
pub fn law_color_by_name(name: &str, i: usize) -> [f32; 4] {
    if let Some(k) = LawKind::from_name(name) {
        return law_color(k);
    }
    const EXTRA: [[f32; 4]; 3] = [
        [0.0, 0.0, 0.0, 1.0],
        [0.45, 0.25, 0.10, 1.0],
        [0.95, 0.35, 0.55, 1.0],
    ];
    EXTRA[i % EXTRA.len()]
}

/// An sRGB `[0, 1]` colour with alpha as egui's `Color32`.
pub fn to_color32(c: [f32; 4]) -> eframe::egui::Color32 {
    let q = |v: f32| (v.clamp(0.0, 1.0) * 255.0).round() as u8;
    eframe::egui::Color32::from_rgba_unmultiplied(q(c[0]), q(c[1]), q(c[2]), q(c[3]))
}
