//! `raytree inspect`, `raytree lesson N` and plain `raytree`: the inspector.

use super::{CommandError, SceneArgs, check_pixel, parse_pixel};
use crate::app::preview::ColorMode;
use crate::app::reference::ReferenceImage;
use crate::app::source::SceneSource;
use crate::app::tui;
use crate::lesson;
use std::path::PathBuf;

/// Open the inspector: pick a pixel and step through its ray tree.
#[derive(clap::Args, Debug)]
pub struct Inspect {
    #[command(flatten)]
    scene: SceneArgs,
    /// Start on this pixel, in full-resolution image coordinates (default: the centre).
    #[arg(long, value_name = "X,Y", value_parser = parse_pixel, allow_hyphen_values = true)]
    pixel: Option<(u32, u32)>,
    /// Another renderer's image of the scene (PNG, the scene's size): the preview shows
    /// where raytree's differs from it, and `w` picks the pixel that differs most.
    #[arg(long, value_name = "THEIRS.png")]
    reference: Option<PathBuf>,
}

/// Open lesson N in the inspector.
#[derive(clap::Args, Debug)]
pub struct LessonCommand {
    /// The lesson's number (see `raytree lessons`).
    number: u32,
}

impl Inspect {
    /// Run the command.
    pub fn run(self) -> Result<(), CommandError> {
        let reference = self
            .reference
            .as_deref()
            .map(ReferenceImage::load)
            .transpose()?;
        inspect(self.scene.source(), self.pixel, reference)
    }
}

impl LessonCommand {
    /// Run the command.
    pub fn run(self) -> Result<(), CommandError> {
        inspect(SceneSource::Lesson(self.number), None, None)
    }
}

/// `raytree` with no command: the inspector on the first lesson.
pub fn default_job() -> Result<(), CommandError> {
    let first = lesson::all().first().map_or(1, |l| l.number);
    inspect(SceneSource::Lesson(first), None, None)
}

fn inspect(
    source: SceneSource,
    pixel: Option<(u32, u32)>,
    reference: Option<ReferenceImage>,
) -> Result<(), CommandError> {
    let scene = source.load()?;
    if let Some(why) = reference
        .as_ref()
        .and_then(|r| r.mismatch(scene.camera.width, scene.camera.height))
    {
        return Err(CommandError::Usage(why));
    }
    if let Some(pixel) = pixel {
        // The same check as `tree`: a pixel outside the image is a usage error.
        check_pixel(&scene, pixel)?;
    }
    match tui::run(source, scene, pixel, ColorMode::from_env(), reference)? {
        None => Ok(()),
        Some(signal) => Err(CommandError::Stopped { signal }),
    }
}
