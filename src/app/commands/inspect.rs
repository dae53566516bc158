//! `raytree inspect`, `raytree lesson N` and plain `raytree`: the inspector.

use super::{CommandError, SceneArgs, SettingsArgs, check_pixel, parse_pixel};
use crate::app::preview::ColorMode;
use crate::app::reference::ReferenceImage;
use crate::app::source::SceneSource;
use crate::app::tui;
use crate::lesson;
use crate::scene::Override;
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
    /// Start with these changes made: edits not yet saved (`:write` saves them).
    #[command(flatten)]
    settings: SettingsArgs,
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
        let settings = self.settings.settings().to_vec();
        inspect(self.scene.source(), self.pixel, reference, settings)
    }
}

impl LessonCommand {
    /// Run the command.
    pub fn run(self) -> Result<(), CommandError> {
        inspect(SceneSource::Lesson(self.number), None, None, Vec::new())
    }
}

/// `raytree` with no command: the inspector on the first lesson.
pub fn default_job() -> Result<(), CommandError> {
    let first = lesson::all().first().map_or(1, |l| l.number);
    inspect(SceneSource::Lesson(first), None, None, Vec::new())
}

fn inspect(
    source: SceneSource,
    pixel: Option<(u32, u32)>,
    reference: Option<ReferenceImage>,
    settings: Vec<Override>,
) -> Result<(), CommandError> {
    // The settings are checked, as by every command, before the terminal is taken.
    let edited = source.load_with(&settings)?;
    if let Some(why) = reference
        .as_ref()
        .and_then(|r| r.mismatch(edited.camera.width, edited.camera.height))
    {
        return Err(CommandError::Usage(why));
    }
    if let Some(pixel) = pixel {
        // The same check as `tree`: a pixel outside the image is a usage error.
        check_pixel(&edited, pixel)?;
    }
    let start = tui::Start {
        pixel,
        color_mode: ColorMode::from_env(),
        reference,
        settings,
    };
    // The inspector starts from the file and makes the settings as its first edits.
    let scene = if start.settings.is_empty() {
        edited
    } else {
        source.load()?
    };
    match tui::run(source, scene, start)? {
        None => Ok(()),
        Some(signal) => Err(CommandError::Stopped { signal }),
    }
}
