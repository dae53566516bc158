//! Whole images: every pixel through the same tracer, rows in parallel, PNG out.

use crate::scene::Scene;
use crate::trace::{RayCounter, trace_pixel};
use glam::DVec3;
use rayon::prelude::*;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};

/// A traced image, 8-bit RGB, rows top to bottom.
pub struct Rendered {
    pub width: u32,
    pub height: u32,
    pub rgb: Vec<u8>,
    pub rays: RayCounter,
}

/// Quantise a colour for the image: each channel clamped to [0, 1] and rounded.
#[inline]
pub fn to_rgb8(color: DVec3) -> [u8; 3] {
    // Adding 0.5 and truncating rounds the clamped, non-negative value to nearest.
    let c = color.clamp(DVec3::ZERO, DVec3::ONE) * 255.0 + 0.5;
    [c.x as u8, c.y as u8, c.z as u8]
}

/// Trace every pixel with the counting recorder; `row_done` is called once per row
/// from whichever thread traced it.
pub fn render(scene: &Scene, row_done: &(dyn Fn() + Sync)) -> Rendered {
    let never = AtomicBool::new(false);
    render_until(scene, row_done, &never).expect("a render that is never stopped finishes")
}

/// [`render`], giving up (None) once `stop` is set: rows not yet begun are skipped.
pub fn render_until(
    scene: &Scene,
    row_done: &(dyn Fn() + Sync),
    stop: &AtomicBool,
) -> Option<Rendered> {
    let (width, height) = (scene.camera.width, scene.camera.height);
    let mut rgb = vec![0u8; width as usize * height as usize * 3];
    let rays = rgb
        .par_chunks_mut(width as usize * 3)
        .enumerate()
        .map(|(y, row)| {
            let mut counter = RayCounter::default();
            if stop.load(Ordering::Relaxed) {
                return counter;
            }
            for (x, pixel) in row.chunks_exact_mut(3).enumerate() {
                let color = trace_pixel(scene, x as u32, y as u32, &mut counter);
                pixel.copy_from_slice(&to_rgb8(color));
            }
            row_done();
            counter
        })
        .reduce(RayCounter::default, |mut a, b| {
            a.add(&b);
            a
        });
    (!stop.load(Ordering::Relaxed)).then_some(Rendered {
        width,
        height,
        rgb,
        rays,
    })
}

/// Why an image could not be written.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    #[error("{}: expected an output file name ending in .png", .0.display())]
    NotPng(PathBuf),
    #[error("{}: is a directory; expected a .png file name", .0.display())]
    IsDirectory(PathBuf),
    #[error("{}: the folder {} does not exist", .0.display(), .1.display())]
    NoFolder(PathBuf, PathBuf),
    #[error("{}: cannot write: {}", .0.display(), .1)]
    Write(PathBuf, std::io::Error),
    #[error("{}: cannot encode the PNG: {}", .0.display(), .1)]
    Encode(PathBuf, image::ImageError),
    #[error("interrupted: nothing was written, {} is as it was", .0.display())]
    Interrupted(PathBuf),
}

/// Check an output path before any work is done on it.
pub fn check_output(path: &Path) -> Result<(), OutputError> {
    if path.is_dir() {
        return Err(OutputError::IsDirectory(path.to_path_buf()));
    }
    let png = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("png"));
    if !png {
        return Err(OutputError::NotPng(path.to_path_buf()));
    }
    let folder = folder_of(path);
    if !folder.is_dir() {
        return Err(OutputError::NoFolder(
            path.to_path_buf(),
            folder.to_path_buf(),
        ));
    }
    Ok(())
}

fn folder_of(path: &Path) -> &Path {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    }
}

/// Encode the image as PNG and put it at `path` atomically: the bytes go to a
/// temporary file beside it, which is renamed over `path` only once complete. On any
/// error the temporary file is removed and an existing `path` is left as it was.
pub fn write_png(image: &Rendered, path: &Path) -> Result<(), OutputError> {
    write_png_unless(image, path, &AtomicBool::new(false))
}

/// [`write_png`], abandoned (temporary file removed) if `stop` is set before the rename.
pub fn write_png_unless(
    image: &Rendered,
    path: &Path,
    stop: &AtomicBool,
) -> Result<(), OutputError> {
    use image::codecs::png::{CompressionType, FilterType, PngEncoder};
    use image::{ExtendedColorType, ImageEncoder};
    check_output(path)?;
    let mut bytes = Vec::new();
    // Fast compression: a rendered image compresses little better at higher levels,
    // and encoding must not dominate the render time.
    PngEncoder::new_with_quality(&mut bytes, CompressionType::Fast, FilterType::Adaptive)
        .write_image(
            &image.rgb,
            image.width,
            image.height,
            ExtendedColorType::Rgb8,
        )
        .map_err(|e| OutputError::Encode(path.to_path_buf(), e))?;
    let write_error = |e| OutputError::Write(path.to_path_buf(), e);
    let folder = folder_of(path);
    let mut temp = tempfile::Builder::new()
        .prefix(".raytree-")
        .suffix(".png.part")
        .tempfile_in(folder)
        .map_err(write_error)?;
    temp.write_all(&bytes).map_err(write_error)?;
    // A temporary file is private (0600); the image is an ordinary file.
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        let readable = std::fs::Permissions::from_mode(0o644);
        temp.as_file()
            .set_permissions(readable)
            .map_err(write_error)?;
    }
    temp.as_file().sync_all().map_err(write_error)?;
    if stop.load(Ordering::Relaxed) {
        // Dropping `temp` deletes it.
        return Err(OutputError::Interrupted(path.to_path_buf()));
    }
    temp.persist(path).map_err(|e| write_error(e.error))?;
    Ok(())
}
