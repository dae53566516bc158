//! From a traced colour to the bytes of an image: how colours above 1 are brought into
//! range, and the gamma they are encoded with. The tree's colours stay as traced.

use glam::DVec3;
use serde::{Deserialize, Serialize};

/// How a colour with a channel above 1 is brought into range.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ToneMap {
    /// Each channel is clamped to [0, 1] on its own: a bright colour drifts to white.
    #[default]
    Clamp,
    /// A colour whose largest channel is above 1 is divided by it, which keeps its hue.
    MaxChannel,
}

impl ToneMap {
    /// Every map.
    pub const ALL: [ToneMap; 2] = [ToneMap::Clamp, ToneMap::MaxChannel];
    /// Their names, in the same order.
    pub const NAMES: [&'static str; 2] = ["clamp", "max-channel"];

    /// The map as scene files write it.
    pub fn name(self) -> &'static str {
        Self::NAMES[self as usize]
    }
}

/// The scene's `render.tone` and `render.gamma`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tone {
    /// How colours above 1 come into range.
    pub map: ToneMap,
    /// Each channel c in [0, 1] is written as c^(1/gamma); 1 writes it as traced.
    pub gamma: f64,
}

impl Default for Tone {
    fn default() -> Self {
        Tone {
            map: ToneMap::Clamp,
            gamma: 1.0,
        }
    }
}

impl Tone {
    /// The colour in range and gamma-encoded, each channel in [0, 1].
    #[inline]
    pub fn display(&self, color: DVec3) -> DVec3 {
        let largest = color.max_element();
        let in_range = match self.map {
            ToneMap::MaxChannel if largest > 1.0 => color / largest,
            _ => color,
        }
        .clamp(DVec3::ZERO, DVec3::ONE);
        if self.gamma == 1.0 {
            in_range
        } else {
            in_range.powf(1.0 / self.gamma)
        }
    }

    /// Quantise a traced colour for an 8-bit image; the renderer's PNG holds exactly
    /// these bytes.
    #[inline]
    pub fn to_rgb8(&self, color: DVec3) -> [u8; 3] {
        // Adding 0.5 and truncating rounds the value, in [0, 1], to nearest.
        let c = self.display(color) * 255.0 + 0.5;
        [c.x as u8, c.y as u8, c.z as u8]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clamping_drifts_to_white_and_the_largest_channel_keeps_the_hue() {
        let bright = DVec3::new(2.0, 1.0, 0.5);
        assert_eq!(Tone::default().to_rgb8(bright), [255, 255, 128]);
        let keep = Tone {
            map: ToneMap::MaxChannel,
            gamma: 1.0,
        };
        assert_eq!(keep.to_rgb8(bright), [255, 128, 64]);
        // In range, the two maps agree.
        let dim = DVec3::new(0.5, 0.25, 0.0);
        assert_eq!(keep.to_rgb8(dim), Tone::default().to_rgb8(dim));
    }

    #[test]
    fn gamma_brightens_the_middle_and_keeps_the_ends() {
        let tone = Tone {
            map: ToneMap::Clamp,
            gamma: 2.2,
        };
        let [mid, ..] = tone.to_rgb8(DVec3::splat(0.5));
        assert_eq!(mid, (0.5f64.powf(1.0 / 2.2) * 255.0 + 0.5) as u8);
        assert_eq!(mid, 186);
        assert_eq!(tone.to_rgb8(DVec3::ZERO), [0, 0, 0]);
        assert_eq!(tone.to_rgb8(DVec3::ONE), [255, 255, 255]);
    }
}
