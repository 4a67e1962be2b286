//! Writing an RGBA8 picture as a PNG, atomically (a temporary file moved
//! into place: never a half-written picture at the destination).

use std::io::Write as _;
use std::path::Path;

use image::ImageEncoder as _;

use crate::output::AtomicFile;

/// Encodes `image` as PNG into `file` and moves it into place.
pub fn write_png(image: &image::RgbaImage, mut file: AtomicFile) -> std::io::Result<()> {
    {
        let enc = image::codecs::png::PngEncoder::new(&mut file);
        enc.write_image(
            image.as_raw(),
            image.width(),
            image.height(),
            image::ExtendedColorType::Rgba8,
        )
        .map_err(std::io::Error::other)?;
    }
    file.flush()?;
    file.commit()
}

/// Encodes `image` as PNG at `path` (atomically).
pub fn save_png(image: &image::RgbaImage, path: &Path) -> std::io::Result<()> {
    write_png(image, AtomicFile::create(path)?)
}
