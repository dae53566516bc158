//! Whole images: every pixel through the same tracer, rows in parallel, PNG out.

use crate::output::{OutputError, check_output, write_atomic};
use crate::scene::Scene;
use crate::trace::{RayCounter, trace_pixel};
use glam::DVec3;
use rayon::prelude::*;
use std::path::Path;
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

/// What a finished render to a file traced.
pub struct Rendering {
    pub width: u32,
    pub height: u32,
    pub rays: RayCounter,
    /// The time spent tracing, PNG encoding left out.
    pub traced: std::time::Duration,
}

/// Render the scene and write it to `path` as a PNG, atomically, giving up (nothing
/// written, an existing file kept) once `stop` is set. `row_done` counts rows.
pub fn render_to_png(
    scene: &Scene,
    path: &Path,
    row_done: &(dyn Fn() + Sync),
    stop: &AtomicBool,
) -> Result<Rendering, OutputError> {
    let start = std::time::Instant::now();
    let image = render_until(scene, row_done, stop)
        .ok_or_else(|| OutputError::Interrupted(path.to_path_buf()))?;
    let traced = start.elapsed();
    write_png_unless(&image, path, stop)?;
    Ok(Rendering {
        width: image.width,
        height: image.height,
        rays: image.rays,
        traced,
    })
}

/// Encode the image as PNG and put it at `path` atomically: the bytes go to a
/// temporary file beside it, which is renamed over `path` only once complete. On any
/// error the temporary file is removed and an existing `path` is left as it was.
pub fn write_png(image: &Rendered, path: &Path) -> Result<(), OutputError> {
    write_png_unless(image, path, &AtomicBool::new(false))
}

/// [`write_png`], abandoned (temporary file removed) if `stop` is set before the rename.
fn write_png_unless(image: &Rendered, path: &Path, stop: &AtomicBool) -> Result<(), OutputError> {
    use image::codecs::png::{CompressionType, FilterType, PngEncoder};
    use image::{ExtendedColorType, ImageEncoder};
    check_output(path, "png")?;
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
        .map_err(|e| OutputError::Encode(path.to_path_buf(), e.to_string()))?;
    write_atomic(path, "png", &bytes, stop)
}
