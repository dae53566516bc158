//! Whole images: every pixel through the same tracer, rows in parallel, PNG out.

use super::output::{OutputError, OutputPath};
use super::view::{Facts, Scale, View};
use crate::scene::{Antialias, Scene};
use crate::trace::{RayCounter, Survey, trace_corner, trace_pixel, trace_pixel_from_corners};
use glam::DVec3;
use rayon::prelude::*;
use std::ops::Range;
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
    let adaptive = matches!(scene.settings.antialias, Antialias::Adaptive { .. });
    let corners = |rows: Range<u32>, counter: &mut RayCounter| {
        if !adaptive {
            return Corners::default();
        }
        let width = scene.camera.width + 1;
        let colours = (rows.start..=rows.end)
            .flat_map(|cy| (0..width).map(move |cx| (cx, cy)))
            .map(|(cx, cy)| trace_corner(scene, cx, cy, counter))
            .collect();
        Corners {
            first_row: rows.start,
            width,
            colours,
        }
    };
    let (pixels, rays) = per_pixel(scene, row_done, stop, corners, |x, y, corners, counter| {
        let color = if adaptive {
            let at = |cx: u32, cy: u32| {
                corners.colours[((cy - corners.first_row) * corners.width + cx) as usize]
            };
            let around = [at(x, y), at(x + 1, y), at(x, y + 1), at(x + 1, y + 1)];
            trace_pixel_from_corners(scene, (x, y), around, counter)
        } else {
            trace_pixel(scene, x, y, counter)
        };
        scene.settings.tone.to_rgb8(color)
    })?;
    Some(image(scene, pixels, rays))
}

/// The colours at the pixel corners of a band of rows, traced once for the pixels on
/// both sides of each (adaptive anti-aliasing); empty otherwise.
#[derive(Default)]
struct Corners {
    first_row: u32,
    width: u32,
    colours: Vec<DVec3>,
}

/// The image in `view`, with its legend; None once `stop` is set. The image itself
/// takes the renderer's own recorder, which only counts.
pub fn render_in(
    scene: &Scene,
    view: View,
    row_done: &(dyn Fn() + Sync),
    stop: &AtomicBool,
) -> Option<(Rendered, String)> {
    if view == View::Shaded {
        let image = render_until(scene, row_done, stop)?;
        Some((image, view.legend(Scale::default())))
    } else {
        render_view(scene, view, row_done, stop)
    }
}

/// The image in one of the debug views, at full resolution: every pixel traced by the
/// same tracer with its counting recorder, its survey painted as the view paints it, on
/// the scale of the whole image; with the legend that says what the colours mean. None
/// if `stop` was set.
pub fn render_view(
    scene: &Scene,
    view: View,
    row_done: &(dyn Fn() + Sync),
    stop: &AtomicBool,
) -> Option<(Rendered, String)> {
    let survey = |x, y, rays: &mut RayCounter| {
        let mut survey = Survey::default();
        let color = trace_pixel(scene, x, y, &mut survey);
        rays.add(&survey.rays);
        let mut facts = Facts::default();
        facts.add(&survey);
        (scene.settings.tone.to_rgb8(color), facts)
    };
    let unscaled = Scale::default();
    match view {
        View::Shaded | View::Normals => {
            let (pixels, rays) = per_pixel(scene, row_done, stop, no_band, |x, y, _, rays| {
                let (shaded, facts) = survey(x, y, rays);
                view.color(&facts, shaded, unscaled)
            })?;
            Some((image(scene, pixels, rays), view.legend(unscaled)))
        }
        // The scale is the whole image's: keep each pixel's reading, paint at the end.
        _ => {
            let (readings, rays) = per_pixel(scene, row_done, stop, no_band, |x, y, _, rays| {
                view.reading(&survey(x, y, rays).1)
                    .map_or(f32::NAN, |r| r as f32)
            })?;
            let known = readings.iter().filter(|r| !r.is_nan());
            let scale = view.scale(known.map(|&r| f64::from(r)), scene.lights.len());
            let painted = readings
                .into_iter()
                .map(|r| view.scaled_color((!r.is_nan()).then_some(f64::from(r)), scale))
                .collect();
            Some((image(scene, painted, rays), view.legend(scale)))
        }
    }
}

/// Rows in a band of the image. A band is traced by one thread, and what its pixels
/// share is prepared once for it: under adaptive anti-aliasing, the corners of its
/// pixels, so that a pixel costs (BAND + 1) / BAND corner rays before any subdivision.
const BAND: usize = 32;

/// Nothing shared between the pixels of a band.
fn no_band(_: Range<u32>, _: &mut RayCounter) {}

/// What `pixel` gives for every pixel, bands of rows traced in parallel into one
/// buffer, with the ray counts summed; `band` prepares what a band's pixels share,
/// given the band's rows. None once `stop` is set (rows not yet begun are skipped).
fn per_pixel<T: Copy + Default + Send, B>(
    scene: &Scene,
    row_done: &(dyn Fn() + Sync),
    stop: &AtomicBool,
    band: impl Fn(Range<u32>, &mut RayCounter) -> B + Sync,
    pixel: impl Fn(u32, u32, &B, &mut RayCounter) -> T + Sync,
) -> Option<(Vec<T>, RayCounter)> {
    let (width, height) = (scene.camera.width as usize, scene.camera.height as usize);
    let mut pixels = vec![T::default(); width * height];
    let rays = pixels
        .par_chunks_mut(width * BAND)
        .enumerate()
        .map(|(b, chunk)| {
            let mut counter = RayCounter::default();
            let first = (b * BAND) as u32;
            let rows = (chunk.len() / width) as u32;
            if stop.load(Ordering::Relaxed) {
                return counter;
            }
            let shared = band(first..first + rows, &mut counter);
            for (r, row) in chunk.chunks_mut(width).enumerate() {
                if stop.load(Ordering::Relaxed) {
                    return counter;
                }
                let y = first + r as u32;
                for (x, out) in row.iter_mut().enumerate() {
                    *out = pixel(x as u32, y, &shared, &mut counter);
                }
                row_done();
            }
            counter
        })
        .reduce(RayCounter::default, |mut a, b| {
            a.add(&b);
            a
        });
    (!stop.load(Ordering::Relaxed)).then_some((pixels, rays))
}

fn image(scene: &Scene, pixels: Vec<[u8; 3]>, rays: RayCounter) -> Rendered {
    Rendered {
        width: scene.camera.width,
        height: scene.camera.height,
        rgb: pixels.into_flattened(),
        rays,
    }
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
    /// What the colours mean, for a debug view.
    pub legend: String,
}

/// Render the scene in `view` and write it to `path` as a PNG, atomically, giving up
/// (nothing written, an existing file kept) once `stop` is set. `row_done` counts rows.
pub fn render_to_png(
    scene: &Scene,
    view: View,
    path: &OutputPath,
    row_done: &(dyn Fn() + Sync),
    stop: &AtomicBool,
) -> Result<Rendering, OutputError> {
    let start = std::time::Instant::now();
    let (image, legend) = render_in(scene, view, row_done, stop)
        .ok_or_else(|| OutputError::Interrupted(path.path().to_path_buf()))?;
    let traced = start.elapsed();
    write_png_unless(&image, path, stop)?;
    Ok(Rendering {
        width: image.width,
        height: image.height,
        rays: image.rays,
        traced,
        legend,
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
