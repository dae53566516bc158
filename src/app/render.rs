//! Whole images: every pixel through the same tracer, rows in parallel, PNG out.

use super::output::{OutputError, OutputPath};
use crate::scene::Scene;
use crate::trace::{RayCounter, to_rgb8, trace_pixel};
use rayon::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};

/// A traced image, 8-bit RGB, rows top to bottom.
pub struct Rendered {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Three bytes a pixel, row after row.
    pub rgb: Vec<u8>,
    /// The rays traced, by kind.
    pub rays: RayCounter,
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
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// The rays traced, by kind.
    pub rays: RayCounter,
    /// The time spent tracing, PNG encoding left out.
    pub traced: std::time::Duration,
}

/// Render the scene and write it to `path` as a PNG, atomically, giving up (nothing
/// written, an existing file kept) once `stop` is set. `row_done` counts rows.
pub fn render_to_png(
    scene: &Scene,
    path: &OutputPath,
    row_done: &(dyn Fn() + Sync),
    stop: &AtomicBool,
) -> Result<Rendering, OutputError> {
    let start = std::time::Instant::now();
    let image = render_until(scene, row_done, stop)
        .ok_or_else(|| OutputError::Interrupted(path.path().to_path_buf()))?;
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
pub fn write_png(image: &Rendered, path: &OutputPath) -> Result<(), OutputError> {
    write_png_unless(image, path, &AtomicBool::new(false))
}

/// [`write_png`], abandoned (temporary file removed) if `stop` is set before the rename.
fn write_png_unless(
    image: &Rendered,
    path: &OutputPath,
    stop: &AtomicBool,
) -> Result<(), OutputError> {
    use image::codecs::png::{CompressionType, FilterType, PngEncoder};
    use image::{ExtendedColorType, ImageEncoder};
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
        .map_err(|e| OutputError::Encode(path.path().to_path_buf(), e.to_string()))?;
    path.write(&bytes, stop)
}
