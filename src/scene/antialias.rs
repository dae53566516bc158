//! `[render.antialias]`: how many primary rays make a pixel.

use super::spec::{AntialiasMode, AntialiasSpec};
use toml::Spanned;

/// How many primary rays make a pixel, and where they go (`[render.antialias]`).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum Antialias {
    /// One ray, through the pixel's centre: the paper's loop.
    #[default]
    Single,
    /// N × N rays through the centres of an N × N grid of sub-pixels; the pixel is
    /// their mean.
    Grid {
        /// N.
        samples: u32,
    },
    /// Whitted's 1980 adaptive subdivision: rays through the pixel's four corners
    /// (shared with its neighbours); a square whose corners differ by more than
    /// `threshold` in a channel is cut into four, down to `max_level` cuts; a square
    /// left whole counts as the mean of its corners, weighted by its area.
    Adaptive {
        /// The largest difference of a channel between a square's corners that leaves
        /// it whole.
        threshold: f64,
        /// The most times a pixel's square is cut in four.
        max_level: u32,
    },
}

impl Antialias {
    /// The most primary rays a pixel can take: 1, N × N, or the (2^max_level + 1)²
    /// points of a pixel cut to the last level.
    pub fn most_rays(&self) -> u64 {
        match *self {
            Antialias::Single => 1,
            Antialias::Grid { samples } => u64::from(samples * samples),
            Antialias::Adaptive { max_level, .. } => u64::from((1u32 << max_level) + 1).pow(2),
        }
    }
}

/// `[render.antialias]`: the mode, with its own keys.
pub(super) fn antialias(spec: &Spanned<AntialiasSpec>) -> Antialias {
    // Each mode reads its own keys; the others may stay in the table, so that switching
    // modes (`--set render.antialias.mode=...`) is one change.
    let a = spec.get_ref();
    match a.mode {
        AntialiasMode::None => Antialias::Single,
        AntialiasMode::Grid => Antialias::Grid {
            samples: a.samples.map_or(2, |n| n.0),
        },
        AntialiasMode::Adaptive => Antialias::Adaptive {
            threshold: a.threshold.map_or(0.1, |t| t.0),
            max_level: a.max_level.map_or(2, |l| l.0),
        },
    }
}
