//! A pixel made of several primary rays (anti-aliasing): a tree for each ray, and what
//! each counts for in the pixel's colour.

use super::step::line;
use super::{Recording, TreeRecorder, Work};
use crate::scene::Scene;
use crate::trace::{SubPixel, sample_pixel, trace_ray};
use glam::DVec3;
use serde::{Deserialize, Serialize};

/// Where a tree's primary ray sits among its pixel's rays.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PixelSample {
    /// Its place in the order the pixel's rays were traced (0 first).
    pub index: usize,
    /// How many rays the pixel has.
    pub count: usize,
    /// Where it crosses the pixel and its share of the pixel's colour.
    #[serde(flatten)]
    pub place: SubPixel,
    /// The pixel's colour: the weighted sum of its rays' colours.
    pub pixel_color: DVec3,
}

/// Every primary ray of a pixel, each with its tree.
#[derive(Clone, Debug, PartialEq)]
pub struct PixelRecording {
    /// The pixel's colour, as the image has it.
    pub color: DVec3,
    /// A recording for each primary ray, in the order traced; each tree's `sample` says
    /// where the ray sits.
    pub samples: Vec<Recording>,
}

impl PixelRecording {
    /// Trace pixel (x, y) with the scene's anti-aliasing, each primary ray with its own
    /// tree recorder (each within the limits of `work`).
    pub fn of_pixel(scene: &Scene, x: u32, y: u32, work: Work) -> PixelRecording {
        let mut places = Vec::new();
        let mut samples = Vec::new();
        let color = sample_pixel(scene, (x, y), None, Some(&mut places), |ray| {
            let mut recorder = TreeRecorder::within(scene, work);
            let color = trace_ray(scene, ray, &mut recorder);
            samples.push(recorder.finish([x, y]));
            color
        });
        let count = samples.len();
        // One ray through the centre is the paper's pixel: its tree says nothing more.
        if count > 1 {
            for (index, (recording, place)) in samples.iter_mut().zip(places).enumerate() {
                recording.tree.sample = Some(PixelSample {
                    index,
                    count,
                    place,
                    pixel_color: color,
                });
                // The last step adds the ray's share to the pixel.
                if let Some(last) = recording.steps.last_mut() {
                    last.line = line::SAMPLES;
                }
            }
        }
        PixelRecording { color, samples }
    }
}
