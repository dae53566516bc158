//! What the preview panel paints: the preview in the chosen view, with its legend, made
//! ready to draw when the preview or the view changes (its palette entries are dithered
//! then, not at every frame).

use crate::app::palette::dithered_index;
use crate::app::preview::{ColorMode, Pixels};
use crate::app::reference::Difference;
use crate::app::view::View;

/// What the preview shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shows {
    /// The image or one of its debug views.
    View(View),
    /// How the reference image differs from raytree's.
    Reference,
}

impl Shows {
    /// The name the preview's title and the messages give it.
    pub fn name(self) -> &'static str {
        match self {
            Shows::View(view) => view.name(),
            Shows::Reference => "reference",
        }
    }
}

/// The preview as painted.
#[derive(Clone, Debug, PartialEq)]
pub struct Picture {
    /// Width in preview pixels.
    pub width: u32,
    /// Height in preview pixels.
    pub height: u32,
    /// The colours, row after row.
    pub rgb: Vec<[u8; 3]>,
    /// Each colour's palette entry, dithered (in 256-colour mode only; else empty).
    pub palette: Vec<u8>,
    /// What the colours mean.
    pub legend: String,
}

/// A view's legend as shown in colour `mode`: without colour the picture is a
/// brightness ramp, and the colours the legend names show as how light they are.
pub fn in_mode(legend: String, shows: Shows, mode: ColorMode) -> String {
    if mode == ColorMode::Plain && shows != Shows::View(View::Shaded) {
        format!("{legend} (without colour: as brightness)")
    } else {
        legend
    }
}

impl Picture {
    /// The preview `pixels` as `shows` paints them; the reference view needs the
    /// difference of the image from the reference (until it is known, or when it cannot
    /// be had, the image shows and the legend says why).
    pub fn paint(
        pixels: &Pixels,
        shows: Shows,
        lights: usize,
        difference: Option<&Result<Difference, String>>,
        mode: ColorMode,
    ) -> Picture {
        let (rgb, legend) = match (shows, difference) {
            (Shows::View(view), _) => {
                let readings = pixels.facts.iter().filter_map(|f| view.reading(f));
                let scale = view.scale(readings, lights);
                let rgb = pixels
                    .facts
                    .iter()
                    .zip(&pixels.rgb)
                    .map(|(facts, &shaded)| view.color(facts, shaded, scale))
                    .collect();
                (rgb, view.legend(scale))
            }
            (Shows::Reference, Some(Ok(difference))) => (
                difference.shrunk(pixels.width, pixels.height),
                difference.legend(),
            ),
            (Shows::Reference, Some(Err(why))) => (pixels.rgb.clone(), format!("reference: {why}")),
            (Shows::Reference, None) => (
                pixels.rgb.clone(),
                "reference: comparing the reference image with raytree's…".to_string(),
            ),
        };
        let legend = in_mode(legend, shows, mode);
        let palette = if mode == ColorMode::Palette {
            rgb.iter()
                .enumerate()
                .map(|(i, &c)| {
                    let (x, y) = (i as u32 % pixels.width, i as u32 / pixels.width);
                    dithered_index(c, x, y)
                })
                .collect()
        } else {
            Vec::new()
        };
        Picture {
            width: pixels.width,
            height: pixels.height,
            rgb,
            palette,
            legend,
        }
    }

    /// Pixel (x, y).
    pub fn get(&self, x: u32, y: u32) -> [u8; 3] {
        self.rgb[(y * self.width + x) as usize]
    }

    /// Pixel (x, y)'s palette entry, in 256-colour mode.
    pub fn entry(&self, x: u32, y: u32) -> Option<u8> {
        self.palette.get((y * self.width + x) as usize).copied()
    }
}
