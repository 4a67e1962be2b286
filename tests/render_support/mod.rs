//! Shared by the render tests: a software GPU (the tests fail, never skip,
//! without one), plain figures, pixel probes.
#![allow(dead_code)]

use circumnav::picture::{Figure, WorldFrame, WorldView, palette};
use circumnav::render::offscreen::{Gpu, OffscreenRenderer};
use glam::DVec2;

/// An offscreen renderer on the fallback (software) adapter.
pub fn offscreen(w: u32, h: u32) -> OffscreenRenderer {
    let gpu = Gpu::fallback().expect(
        "no software GPU adapter: install lavapipe (apt-get install mesa-vulkan-drivers libvulkan1)",
    );
    OffscreenRenderer::new(gpu, w, h).expect("offscreen renderer")
}

/// A figure whose world view fills the whole image: no axes, no text,
/// white background (a grid only if the frame's scene has one).
pub fn plain(frame: WorldFrame) -> Figure {
    let mut f = Figure::new(frame, "");
    f.decorated = false;
    f.background = palette::BACKGROUND;
    f
}

/// Screen position (pixels, y down) of a world point in a plain figure.
pub fn to_px(view: &WorldView, size: [u32; 2], p: DVec2) -> (f32, f32) {
    let s = view.size();
    let u = ((p.x - view.x[0]) / s.x) as f32;
    let v = ((p.y - view.y[0]) / s.y) as f32;
    (u * size[0] as f32, (1.0 - v) * size[1] as f32)
}

/// The pixel containing screen point (x, y).
pub fn pixel(img: &image::RgbaImage, x: f32, y: f32) -> [u8; 4] {
    let (i, j) = (x.floor() as u32, y.floor() as u32);
    img.get_pixel(i.min(img.width() - 1), j.min(img.height() - 1))
        .0
}

/// Whether a pixel is the white background (within `tol`).
pub fn is_background(p: [u8; 4], tol: u8) -> bool {
    p[..3].iter().all(|&c| c >= 255 - tol)
}

/// The largest channel difference between a pixel and an sRGB colour.
pub fn color_diff(p: [u8; 4], c: [f32; 3]) -> u8 {
    (0..3)
        .map(|k| (i32::from(p[k]) - (c[k] * 255.0).round() as i32).unsigned_abs() as u8)
        .max()
        .unwrap_or(0)
}

/// Saves an image for a person to look at when a test fails.
pub fn dump(img: &image::RgbaImage, name: &str) {
    let dir = std::env::temp_dir().join("circumnav-render-tests");
    let _ = std::fs::create_dir_all(&dir);
    let path = dir.join(name);
    let _ = img.save(&path);
    eprintln!("picture saved to {}", path.display());
}

/// The golden scene's picture (`tests/golden/seed_obstacles_t60.png`).
pub fn golden_path() -> std::path::PathBuf {
    std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/golden/seed_obstacles_t60.png")
}

/// Seconds the golden scene is flown.
pub const GOLDEN_TIME_S: f64 = 60.0;

/// The `circumnav field` arguments of the golden scene: the obstacle preset
/// flown to 60 s, gvf-normalized's total field, unit arrows, trails.
pub fn golden_args(png: std::path::PathBuf) -> circumnav::cli::field::command::FieldArgs {
    circumnav::cli::field::command::FieldArgs {
        scenario: "seed-obstacles".to_owned(),
        law: Some(circumnav::field::LawKind::GvfNormalized),
        part: circumnav::field::Part::Total,
        unit_arrows: true,
        grid: 24,
        size: [480, 480],
        extent: None,
        color_scale: circumnav::picture::ColorScale::Log,
        time: GOLDEN_TIME_S,
        trajectory: true,
        activation: false,
        title: None,
        png: Some(png),
        csv: None,
    }
}
