//! The work the inspector asks for: a pixel's tree and steps, and the preview. A job
//! runs on a background worker (newest wins: a newer job of its kind calls the older one
//! off), or, in tests, where it is asked for; the same `run` either way.

use crate::app::preview::{Limits, Pixels, trace_small_within};
use crate::app::reference::{Difference, ReferenceImage};
use crate::app::render::render_until;
use crate::scene::Scene;
use crate::tree::{PixelRecording, Work};
use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU32, AtomicU64};

/// The most rays a tree is traced with, shadow rays included, unless the full
/// computation is asked for (`F`). An ordinary pixel needs a few hundred; a pixel of
/// glass inside glass inside a mirror at depth 16, with hundreds of lights, would need
/// billions.
pub const TREE_BUDGET: u64 = 1_000_000;

/// The most rays a preview pixel is traced with, for each primary ray an image pixel may
/// take (see `preview_budget`): the preview shows a scene at once, however costly its
/// pixels; a pixel stopped at the budget keeps what it had.
pub const PREVIEW_BUDGET: u64 = 2_000;

/// The preview's budget of rays a pixel for `scene`: more with anti-aliasing, whose
/// pixels take more primary rays.
pub fn preview_budget(scene: &Scene) -> u64 {
    PREVIEW_BUDGET * scene.settings.antialias.most_rays()
}

/// Which pixel's tree to trace, within what budget.
#[derive(Clone, Debug, PartialEq)]
pub struct TreeJob {
    /// Tells the answer to this job from the answer to an older one.
    pub id: u64,
    /// The scene on screen.
    pub scene: Arc<Scene>,
    /// The pixel, in full-resolution image coordinates.
    pub pixel: (u32, u32),
    /// The most rays to trace; None: the full computation.
    pub budget: Option<u64>,
    /// The folder the scene's mesh files are named from, where the lines of the faces
    /// met are looked up.
    pub folder: PathBuf,
}

/// The preview to trace, at a size that fits its panel.
#[derive(Clone, Debug, PartialEq)]
pub struct PreviewJob {
    /// Tells the answer to this job from the answer to an older one.
    pub id: u64,
    /// The scene on screen.
    pub scene: Arc<Scene>,
    /// Width in preview pixels.
    pub width: u32,
    /// Height in preview pixels.
    pub height: u32,
}

/// raytree's image of the scene to compare with a reference image.
#[derive(Clone, Debug, PartialEq)]
pub struct DifferenceJob {
    /// Tells the answer to this job from the answer to an older one.
    pub id: u64,
    /// The scene on screen.
    pub scene: Arc<Scene>,
    /// The image to compare raytree's with.
    pub reference: Arc<ReferenceImage>,
}

/// Where a running job says how far it is: rays traced for a tree, rows for a preview.
#[derive(Debug, Default)]
pub struct Progress {
    /// Set to call the job off.
    pub cancel: AtomicBool,
    /// Rays a tree job has traced.
    pub rays: AtomicU64,
    /// Rows a preview or difference job has finished.
    pub rows: AtomicU32,
}

impl TreeJob {
    /// Trace the pixel's trees (one per primary ray); `progress` follows the work and
    /// can call it off.
    pub fn run(&self, progress: &Progress) -> PixelRecording {
        let work = Work {
            budget: self.budget,
            cancel: Some(&progress.cancel),
            traced: Some(&progress.rays),
        };
        let (x, y) = self.pixel;
        PixelRecording::of_pixel(&self.scene, x, y, work)
    }
}

impl PreviewJob {
    /// Trace the preview; `progress` follows it and can call it off.
    pub fn run(&self, progress: &Progress) -> Pixels {
        let limits = Limits {
            rays_per_pixel: Some(preview_budget(&self.scene)),
            cancel: Some(&progress.cancel),
            rows_done: Some(&progress.rows),
        };
        trace_small_within(&self.scene, self.width, self.height, &limits)
    }
}

impl DifferenceJob {
    /// Render the scene and compare it with the reference; None if called off.
    pub fn run(&self, progress: &Progress) -> Option<Result<Difference, String>> {
        let row_done = || {
            progress
                .rows
                .fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        };
        let ours = render_until(&self.scene, &row_done, &progress.cancel)?;
        Some(self.reference.compare(&ours))
    }
}
