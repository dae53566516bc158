//! The low-resolution preview: the scene traced small and drawn with half-block
//! characters, two pixels to a terminal cell (top pixel as foreground of '▀', bottom
//! pixel as background).

use crate::scene::Scene;
use crate::trace::{NoRecord, to_rgb8, trace_pixel};
use rayon::prelude::*;
use std::fmt::Write;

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
pub struct Pixels {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// The pixels, row after row.
    pub rgb: Vec<[u8; 3]>,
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

/// Trace the scene at `width` × `height` pixels.
pub fn trace_small(scene: &Scene, width: u32, height: u32) -> Pixels {
    let small = scene.resized(width, height);
    let rgb = (0..width * height)
        .into_par_iter()
        .map(|i| to_rgb8(trace_pixel(&small, i % width, i / width, &mut NoRecord)))
        .collect();
    Pixels { width, height, rgb }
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
        };
        assert_eq!(to_ansi(&pixels, ColorMode::Plain), " @\n");
    }
}
