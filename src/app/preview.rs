//! The low-resolution preview: the scene traced small and drawn with half-block
//! characters, two pixels to a terminal cell (top pixel as foreground of '▀', bottom
//! pixel as background).

use crate::geometry::Ray;
use crate::scene::Scene;
use crate::trace::{RayKind, Recorder, to_rgb8, trace_pixel};
use rayon::prelude::*;
use std::fmt::Write;
use std::sync::atomic::{AtomicBool, AtomicU32, Ordering};

/// How colours reach the terminal.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColorMode {
    /// 24-bit colour escapes.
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
    /// The most rays one pixel may trace; None: no limit.
    pub rays_per_pixel: Option<u64>,
    /// Set from outside to stop: the pixels left are not traced.
    pub cancel: Option<&'a AtomicBool>,
    /// Rows finished so far.
    pub rows_done: Option<&'a AtomicU32>,
}

/// [`trace_small`] within `limits`: rows in parallel, each pixel through the tracer with a
/// recorder that stops it at the budget (a scene whose pixel would take minutes still
/// previews in a moment; [`Pixels::unfinished`] counts the pixels it stopped).
pub fn trace_small_within(scene: &Scene, width: u32, height: u32, limits: &Limits) -> Pixels {
    let small = scene.resized(width, height);
    let rows: Vec<(Vec<[u8; 3]>, usize)> = (0..height)
        .into_par_iter()
        .map(|y| {
            let mut unfinished = 0;
            let row = (0..width)
                .map(|x| {
                    let mut budget = Budget {
                        rays: 0,
                        limits,
                        stopped: false,
                    };
                    let color = trace_pixel(&small, x, y, &mut budget);
                    unfinished += usize::from(budget.stopped);
                    to_rgb8(color)
                })
                .collect();
            if let Some(done) = limits.rows_done {
                done.fetch_add(1, Ordering::Relaxed);
            }
            (row, unfinished)
        })
        .collect();
    Pixels {
        width,
        height,
        unfinished: rows.iter().map(|(_, n)| n).sum(),
        rgb: rows.into_iter().flat_map(|(row, _)| row).collect(),
    }
}

/// Counts a pixel's rays and stops the tracer at the budget or when called off.
struct Budget<'a> {
    rays: u64,
    limits: &'a Limits<'a>,
    stopped: bool,
}

impl Recorder for Budget<'_> {
    #[inline]
    fn begin_ray(&mut self, _: RayKind, _: u32, _: &Ray, _: f64) {
        self.rays += 1;
    }

    #[inline]
    fn keep_going(&mut self) -> bool {
        if !self.stopped {
            let spent = self.limits.rays_per_pixel.is_some_and(|b| self.rays >= b);
            let called_off = self
                .limits
                .cancel
                .is_some_and(|c| c.load(Ordering::Relaxed));
            self.stopped = spent || called_off;
        }
        !self.stopped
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
                    let _ = write!(out, "\x1b[38;{}", escape(top, mode));
                    match bottom {
                        Some(b) => {
                            let _ = write!(out, ";48;{}m▀", escape(b, mode));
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

fn escape([r, g, b]: [u8; 3], mode: ColorMode) -> String {
    match mode {
        ColorMode::TrueColor => format!("2;{r};{g};{b}"),
        _ => format!("5;{}", palette_index([r, g, b])),
    }
}

/// A character whose ink matches the cell's brightness.
fn ramp(top: [u8; 3], bottom: [u8; 3]) -> char {
    const RAMP: &[u8] = b" .:-=+*#%@";
    let luma =
        |[r, g, b]: [u8; 3]| 0.2126 * f64::from(r) + 0.7152 * f64::from(g) + 0.0722 * f64::from(b);
    let level = (luma(top) + luma(bottom)) / 2.0 / 255.0;
    RAMP[((level * (RAMP.len() - 1) as f64).round() as usize).min(RAMP.len() - 1)] as char
}

/// The nearest entry of the xterm palette: the 6×6×6 cube (16–231) or the grey ramp (232–255).
pub fn palette_index(rgb: [u8; 3]) -> u8 {
    const LEVELS: [i32; 6] = [0, 95, 135, 175, 215, 255];
    let nearest_level = |c: u8| {
        (0..6)
            .min_by_key(|&i| (LEVELS[i] - i32::from(c)).abs())
            .unwrap_or(0)
    };
    let [r, g, b] = rgb.map(nearest_level);
    let cube = [LEVELS[r], LEVELS[g], LEVELS[b]];
    let distance = |c: [i32; 3]| {
        c.iter()
            .zip(rgb)
            .map(|(a, b)| (a - i32::from(b)).pow(2))
            .sum::<i32>()
    };
    let mean = rgb.iter().map(|&c| i32::from(c)).sum::<i32>() / 3;
    let grey_step = ((mean - 8).max(0) / 10).min(23);
    let grey = 8 + 10 * grey_step;
    if distance([grey; 3]) < distance(cube) {
        232 + grey_step as u8
    } else {
        16 + (36 * r + 6 * g + b) as u8
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn palette_picks_cube_corners_and_greys() {
        assert_eq!(palette_index([255, 0, 0]), 196);
        assert_eq!(palette_index([0, 0, 0]), 16);
        assert_eq!(palette_index([255, 255, 255]), 231);
        assert_eq!(palette_index([128, 128, 128]), 244);
    }

    #[test]
    fn half_blocks_carry_two_pixels_per_cell() {
        let pixels = Pixels {
            width: 1,
            height: 3,
            rgb: vec![[255, 0, 0], [0, 0, 255], [0, 255, 0]],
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
            unfinished: 0,
        };
        assert_eq!(to_ansi(&pixels, ColorMode::Plain), " @\n");
    }
}
