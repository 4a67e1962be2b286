//! Shared by the picture tests (the golden scene, the window snapshot and
//! the tests that remove one part and watch the comparison fail): one
//! comparison of a rendered image with its reference, and one rule for
//! when a reference may be rewritten.
//!
//! The comparison bounds the whole image (mean channel difference, share
//! of pixels off by more than [`CHANNEL`]) and every square window of
//! [`Limits::window`] pixels (how many pixels in it are off by more than
//! [`CHANNEL`]). The whole-image bounds absorb rasterisation differences
//! spread thinly over many edges; the window bound catches a part that is
//! small but missing as a whole (a vehicle marker is about 100 pixels in a
//! 480×480 figure: 0.04% of it, far under any whole-image bound).
#![allow(dead_code)]

use std::path::Path;

use image::{Rgba, RgbaImage};

/// A pixel is "off" when one of its channels differs by more than this.
pub const CHANNEL: u8 = 48;

/// How far an image may be from its reference.
#[derive(Clone, Copy, Debug)]
pub struct Limits {
    /// The largest mean (over pixels) of the largest channel difference.
    pub mean: f64,
    /// The largest share of off pixels in the whole image.
    pub off_fraction: f64,
    /// The side of the square windows, in pixels.
    pub window: u32,
    /// The most off pixels any one window may hold.
    pub off_in_window: u32,
}

/// The limits both reference pictures are held to.
pub const LIMITS: Limits = Limits {
    mean: 1.0,
    off_fraction: 0.002,
    window: 16,
    off_in_window: 16,
};

/// How an image differs from its reference.
#[derive(Clone, Copy, Debug)]
pub struct Difference {
    /// Mean of the largest channel difference.
    pub mean: f64,
    /// Share of off pixels.
    pub off_fraction: f64,
    /// Off pixels in the worst window.
    pub worst_window: u32,
    /// The worst window's top-left corner.
    pub worst_at: (u32, u32),
}

impl std::fmt::Display for Difference {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "mean channel difference {:.3}, {:.3}% of pixels off by more than {CHANNEL}, \
             worst window {} off pixels at {:?}",
            self.mean,
            self.off_fraction * 100.0,
            self.worst_window,
            self.worst_at
        )
    }
}

fn channel_diff(a: &Rgba<u8>, b: &Rgba<u8>) -> u8 {
    (0..4).map(|k| a.0[k].abs_diff(b.0[k])).max().unwrap_or(0)
}

/// Measures how `got` differs from `want` (same size).
pub fn measure(got: &RgbaImage, want: &RgbaImage, window: u32) -> Difference {
    let (w, h) = got.dimensions();
    let (wu, hu) = (w as usize, h as usize);
    // A summed-area table of the off pixels: any window's count in O(1).
    let mut sat = vec![0u32; (wu + 1) * (hu + 1)];
    let mut sum = 0u64;
    let mut off = 0u64;
    for y in 0..hu {
        let mut row = 0u32;
        for x in 0..wu {
            let d = channel_diff(
                got.get_pixel(x as u32, y as u32),
                want.get_pixel(x as u32, y as u32),
            );
            sum += u64::from(d);
            let o = u32::from(d > CHANNEL);
            off += u64::from(o);
            row += o;
            sat[(y + 1) * (wu + 1) + x + 1] = sat[y * (wu + 1) + x + 1] + row;
        }
    }
    let s = window.min(w).min(h) as usize;
    let at = |x: usize, y: usize| sat[y * (wu + 1) + x];
    let mut worst = (0u32, (0u32, 0u32));
    for y in 0..=hu - s {
        for x in 0..=wu - s {
            let n = at(x + s, y + s) + at(x, y) - at(x + s, y) - at(x, y + s);
            if n > worst.0 {
                worst = (n, (x as u32, y as u32));
            }
        }
    }
    let n = (wu * hu) as f64;
    Difference {
        mean: sum as f64 / n,
        off_fraction: off as f64 / n,
        worst_window: worst.0,
        worst_at: worst.1,
    }
}

/// Compares `got` with `want` within `limits`: the difference, or why it
/// is too large.
pub fn compare(got: &RgbaImage, want: &RgbaImage, limits: &Limits) -> Result<Difference, String> {
    if got.dimensions() != want.dimensions() {
        return Err(format!(
            "size {:?}, the reference is {:?}",
            got.dimensions(),
            want.dimensions()
        ));
    }
    let d = measure(got, want, limits.window);
    let mut why = Vec::new();
    if d.mean > limits.mean {
        why.push(format!("mean difference over {}", limits.mean));
    }
    if d.off_fraction > limits.off_fraction {
        why.push(format!(
            "more than {}% of pixels off",
            limits.off_fraction * 100.0
        ));
    }
    if d.worst_window > limits.off_in_window {
        why.push(format!(
            "more than {} off pixels in a {}×{} window",
            limits.off_in_window, limits.window, limits.window
        ));
    }
    if why.is_empty() {
        Ok(d)
    } else {
        Err(format!("{} ({d})", why.join("; ")))
    }
}

/// What to do about a reference picture.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Update {
    /// Compare with it.
    Compare,
    /// Rewrite it with the new image.
    Rewrite,
    /// A rewrite was asked for, but `CI` is set: compare instead.
    RefusedUnderCi,
}

/// Whether an environment value switches something on (set, and not empty,
/// `0`, `false`, `no` or `off`).
fn on(v: Option<&str>) -> bool {
    v.is_some_and(|v| !matches!(v.trim(), "" | "0" | "false" | "no" | "off"))
}

/// The decision for the values of the update variable and of `CI`: a
/// reference is rewritten only when asked and never under CI.
pub fn update_decision(update: Option<&str>, ci: Option<&str>) -> Update {
    match (on(update), on(ci)) {
        (false, _) => Update::Compare,
        (true, false) => Update::Rewrite,
        (true, true) => Update::RefusedUnderCi,
    }
}

/// Checks `got` against the reference at `path`; with `var` (e.g.
/// `UPDATE_GOLDEN`) switched on and `CI` not set it rewrites the reference
/// instead. On a mismatch the image and a difference map are saved in the
/// temporary folder (never beside the reference) and the test fails.
pub fn check_against(path: &Path, got: &RgbaImage, var: &str) {
    let decision = update_decision(
        std::env::var(var).ok().as_deref(),
        std::env::var("CI").ok().as_deref(),
    );
    match decision {
        Update::Rewrite => {
            got.save(path)
                .unwrap_or_else(|e| panic!("writing {}: {e}", path.display()));
            eprintln!("{var}: rewrote {}", path.display());
            return;
        }
        Update::RefusedUnderCi => eprintln!(
            "{var} is ignored because CI is set: {} is compared, not rewritten",
            path.display()
        ),
        Update::Compare => {}
    }
    let want = image::open(path)
        .unwrap_or_else(|e| {
            panic!(
                "reference {} missing or unreadable ({e}); {var}=1 writes it (not under CI)",
                path.display()
            )
        })
        .to_rgba8();
    if let Err(why) = compare(got, &want, &LIMITS) {
        let stem = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        let dir = std::env::temp_dir().join("circumnav-picture-tests");
        let _ = std::fs::create_dir_all(&dir);
        let actual = dir.join(format!("{stem}.actual.png"));
        let diff = dir.join(format!("{stem}.diff.png"));
        let _ = got.save(&actual);
        if got.dimensions() == want.dimensions() {
            let _ = difference_map(got, &want).save(&diff);
        }
        panic!(
            "differs from {}: {why}; actual saved to {}, difference to {}",
            path.display(),
            actual.display(),
            diff.display()
        );
    }
}

/// The off pixels in red over a faded copy of `want`.
pub fn difference_map(got: &RgbaImage, want: &RgbaImage) -> RgbaImage {
    RgbaImage::from_fn(got.width(), got.height(), |x, y| {
        let (a, b) = (got.get_pixel(x, y), want.get_pixel(x, y));
        if channel_diff(a, b) > CHANNEL {
            Rgba([255, 0, 0, 255])
        } else {
            let g = |c: u8| 200 + c / 5;
            Rgba([g(b.0[0]), g(b.0[1]), g(b.0[2]), 255])
        }
    })
}
