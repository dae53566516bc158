//! The low-resolution preview: the scene traced small and drawn with half-block
//! characters, two pixels to a terminal cell (top pixel as foreground of '▀', bottom
//! pixel as background).

use super::palette::{self, brightness, dithered_index};
use super::view::Facts;
use crate::geometry::Ray;
use crate::scene::Scene;
use crate::trace::{Hit, LightTerm, RayKind, Recorder, Survey, trace_pixel};
use glam::DVec3;
use rayon::prelude::*;
use std::fmt::Write;
use std::sync::atomic::{AtomicBool, AtomicU32, Ordering};

/// How colours reach the terminal.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ColorMode {
    /// 24-bit colour escapes.
    #[default]
    TrueColor,
    /// The nearest colour of the xterm 256-colour palette.
    Palette,
    /// No escapes at all (NO_COLOR): one character of a brightness ramp per cell.
    Plain,
}

impl ColorMode {
    /// What the environment asks for: NO_COLOR wins, then COLORTERM.
    pub fn from_env() -> ColorMode {
        if std::env::var_os("NO_COLOR").is_some_and(|v| !v.is_empty()) {
            return ColorMode::Plain;
        }
        match std::env::var("COLORTERM") {
            Ok(v) if v == "truecolor" || v == "24bit" => ColorMode::TrueColor,
            _ => ColorMode::Palette,
        }
    }
}

/// A small image in 8-bit RGB.
#[derive(Clone, Debug, PartialEq)]
pub struct Pixels {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// The pixels, row after row.
    pub rgb: Vec<[u8; 3]>,
    /// What each pixel's computation met, for the debug views, row after row.
    pub facts: Vec<Facts>,
    /// How many pixels the work budget stopped (their colour is what was traced by then).
    pub unfinished: usize,
}

impl Pixels {
    /// Pixel (x, y).
    pub fn get(&self, x: u32, y: u32) -> [u8; 3] {
        self.rgb[(y * self.width + x) as usize]
    }
}

/// The preview size for a panel `cols` cells wide and at most `rows` cells high, keeping
/// the image's aspect ratio (a cell is two pixels high).
pub fn fit(scene: &Scene, cols: u32, rows: u32) -> (u32, u32) {
    let (w, h) = (
        f64::from(scene.camera.width),
        f64::from(scene.camera.height),
    );
    let max_h = f64::from(rows.max(1) * 2);
    let mut width = f64::from(cols.max(1));
    let mut height = (width * h / w).round().max(1.0);
    if height > max_h {
        height = max_h;
        width = (height * w / h).round().max(1.0);
    }
    (width as u32, height as u32)
}

/// Trace the scene at `width` × `height` pixels, every pixel in full.
pub fn trace_small(scene: &Scene, width: u32, height: u32) -> Pixels {
    trace_small_within(scene, width, height, &Limits::default())
}

/// What a preview may cost, and how to follow and stop it from another thread.
#[derive(Clone, Copy, Debug, Default)]
pub struct Limits<'a> {
    /// The most rays one preview pixel's samples may trace; None: no limit.
    pub rays_per_pixel: Option<u64>,
    /// Set from outside to stop: the pixels left are not traced.
    pub cancel: Option<&'a AtomicBool>,
    /// Rows finished so far.
    pub rows_done: Option<&'a AtomicU32>,
}

/// How many of the image's pixels a preview pixel averages along each side, at most:
/// 3 × 3, so that thin and small objects stay visible in a small preview.
pub const SAMPLES_PER_SIDE: u32 = 3;

/// [`trace_small`] within `limits`: rows in parallel, each preview pixel the mean of up
/// to 3 × 3 of the image's pixels spread over the part of the image it stands for, each
/// traced by the one tracer with a recorder that surveys it for the debug views and
/// stops it at the budget (a scene whose pixel would take minutes still previews in a
/// moment; [`Pixels::unfinished`] counts the preview pixels it stopped).
pub fn trace_small_within(scene: &Scene, width: u32, height: u32, limits: &Limits) -> Pixels {
    let (full_width, full_height) = (scene.camera.width, scene.camera.height);
    type Row = (Vec<[u8; 3]>, Vec<Facts>, usize);
    let rows: Vec<Row> = (0..height)
        .into_par_iter()
        .map(|y| {
            let mut row: Row = (Vec::new(), Vec::new(), 0);
            let ys = samples(y, height, full_height);
            for x in 0..width {
                let xs = samples(x, width, full_width);
                let mut budget = Budget {
                    rays: 0,
                    limits,
                    stopped: false,
                };
                let mut facts = Facts::default();
                let mut sum = DVec3::ZERO;
                for &sy in &ys {
                    for &sx in &xs {
                        let mut sample = Sample {
                            survey: Survey::default(),
                            budget: &mut budget,
                        };
                        // The image clamps each pixel; the preview averages what it shows.
                        sum +=
                            trace_pixel(scene, sx, sy, &mut sample).clamp(DVec3::ZERO, DVec3::ONE);
                        facts.add(&sample.survey);
                    }
                }
                row.0
                    .push(scene.settings.tone.to_rgb8(sum / f64::from(facts.samples)));
                row.1.push(facts);
                row.2 += usize::from(budget.stopped);
            }
            if let Some(done) = limits.rows_done {
                done.fetch_add(1, Ordering::Relaxed);
            }
            row
        })
        .collect();
    let mut pixels = Pixels {
        width,
        height,
        rgb: Vec::with_capacity(width as usize * height as usize),
        facts: Vec::with_capacity(width as usize * height as usize),
        unfinished: 0,
    };
    for (rgb, facts, unfinished) in rows {
        pixels.rgb.extend(rgb);
        pixels.facts.extend(facts);
        pixels.unfinished += unfinished;
    }
    pixels
}

/// The image coordinates (of `full`) that preview coordinate `v` (of `small`) averages:
/// up to [`SAMPLES_PER_SIDE`], spread evenly over the span it stands for; one when the
/// span is a pixel or less.
fn samples(v: u32, small: u32, full: u32) -> Vec<u32> {
    let span = f64::from(full) / f64::from(small);
    let start = f64::from(v) * span;
    let mut out: Vec<u32> = (0..SAMPLES_PER_SIDE)
        .map(|i| {
            let at = start + (f64::from(i) + 0.5) * span / f64::from(SAMPLES_PER_SIDE);
            (at as u32).min(full - 1)
        })
        .collect();
    out.dedup();
    out
}

/// The rays a preview pixel's samples have traced, against the budget.
struct Budget<'a> {
    rays: u64,
    limits: &'a Limits<'a>,
    stopped: bool,
}

/// One sample's recorder: it surveys the sample and spends the preview pixel's budget.
struct Sample<'a, 'b> {
    survey: Survey,
    budget: &'b mut Budget<'a>,
}

impl Recorder for Sample<'_, '_> {
    #[inline]
    fn begin_ray(&mut self, kind: RayKind, depth: u32, ray: &Ray, weight: f64) {
        self.budget.rays += 1;
        self.survey.begin_ray(kind, depth, ray, weight);
    }

    #[inline]
    fn nearest(&mut self, hit: Option<&Hit>) {
        self.survey.nearest(hit);
    }

    #[inline]
    fn light(&mut self, term: &LightTerm) {
        self.survey.light(term);
    }

    #[inline]
    fn keep_going(&mut self) -> bool {
        let budget = &mut *self.budget;
        if !budget.stopped {
            let limits = budget.limits;
            let spent = limits.rays_per_pixel.is_some_and(|b| budget.rays >= b);
            let called_off = limits.cancel.is_some_and(|c| c.load(Ordering::Relaxed));
            budget.stopped = spent || called_off;
        }
        !budget.stopped
    }
}

/// The pixels as lines of half blocks with colour escapes.
pub fn to_ansi(pixels: &Pixels, mode: ColorMode) -> String {
    let mut out = String::new();
    for row in (0..pixels.height).step_by(2) {
        for x in 0..pixels.width {
            let top = pixels.get(x, row);
            let bottom = (row + 1 < pixels.height).then(|| pixels.get(x, row + 1));
            match mode {
                ColorMode::Plain => out.push(ramp(top, bottom.unwrap_or(top))),
                ColorMode::TrueColor | ColorMode::Palette => {
                    let _ = write!(out, "\x1b[38;{}", escape(top, mode, x, row));
                    match bottom {
                        Some(b) => {
                            let _ = write!(out, ";48;{}m▀", escape(b, mode, x, row + 1));
                        }
                        None => out.push_str("m▀\x1b[49m"),
                    }
                }
            }
        }
        if mode != ColorMode::Plain {
            out.push_str("\x1b[0m");
        }
        out.push('\n');
    }
    out
}

/// The colour escape's parameters for pixel (x, y), dithered in the palette.
fn escape([r, g, b]: [u8; 3], mode: ColorMode, x: u32, y: u32) -> String {
    match mode {
        ColorMode::TrueColor => format!("2;{r};{g};{b}"),
        _ => format!("5;{}", dithered_index([r, g, b], x, y)),
    }
}

/// A character whose ink matches the cell's brightness.
fn ramp(top: [u8; 3], bottom: [u8; 3]) -> char {
    palette::ramp((brightness(top) + brightness(bottom)) / 2.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn half_blocks_carry_two_pixels_per_cell() {
        let pixels = Pixels {
            width: 1,
            height: 3,
            rgb: vec![[255, 0, 0], [0, 0, 255], [0, 255, 0]],
            facts: vec![],
            unfinished: 0,
        };
        let text = to_ansi(&pixels, ColorMode::TrueColor);
        assert_eq!(
            text,
            "\x1b[38;2;255;0;0;48;2;0;0;255m▀\x1b[0m\n\x1b[38;2;0;255;0m▀\x1b[49m\x1b[0m\n"
        );
    }

    #[test]
    fn plain_mode_uses_a_brightness_ramp() {
        let pixels = Pixels {
            width: 2,
            height: 2,
            rgb: vec![[0, 0, 0], [255, 255, 255], [0, 0, 0], [255, 255, 255]],
            facts: vec![],
            unfinished: 0,
        };
        assert_eq!(to_ansi(&pixels, ColorMode::Plain), " @\n");
    }

    #[test]
    fn a_preview_pixel_samples_three_by_three_of_the_image_spread_over_its_span() {
        assert_eq!(samples(0, 40, 400), [1, 5, 8]);
        assert_eq!(samples(39, 40, 400), [391, 395, 398]);
        assert_eq!(samples(1, 200, 400), [2, 3]);
        assert_eq!(samples(5, 16, 8), [2], "a preview larger than the image");
    }

    #[test]
    fn a_preview_pixel_is_the_mean_of_the_image_pixels_it_samples() {
        let scene = crate::lesson::find(20).unwrap().scene().unwrap();
        let (width, height) = (40, 30);
        let pixels = trace_small(&scene, width, height);
        let image = crate::app::render::render(&scene, &|| {});
        let at = |x: u32, y: u32| {
            let i = (y * image.width + x) as usize * 3;
            [image.rgb[i], image.rgb[i + 1], image.rgb[i + 2]]
        };
        let mut exact = 0;
        for y in 0..height {
            for x in 0..width {
                let (xs, ys) = (samples(x, width, 400), samples(y, height, 300));
                let mut sum = [0.0; 3];
                for &sy in &ys {
                    for &sx in &xs {
                        for (s, c) in sum.iter_mut().zip(at(sx, sy)) {
                            *s += f64::from(c);
                        }
                    }
                }
                let n = (xs.len() * ys.len()) as f64;
                let mean = sum.map(|s| s / n);
                let got = pixels.get(x, y);
                // The image rounds each pixel to 8 bits, the preview their exact mean:
                // half a step each.
                for (m, g) in mean.iter().zip(got) {
                    assert!((m - f64::from(g)).abs() <= 1.0, "{x},{y}: {mean:?} {got:?}");
                }
                exact += usize::from(pixels.facts[(y * width + x) as usize].samples == 9);
            }
        }
        assert_eq!(exact, 1200, "every preview pixel averages nine");
    }
}
