//! `raytree inspect`, `raytree lesson N` and plain `raytree`: the inspector.

use super::{CommandError, SceneArgs, SettingsArgs, check_pixel, parse_pixel};
use crate::app::preview::ColorMode;
use crate::app::reference::ReferenceImage;
use crate::app::source::SceneSource;
use crate::app::tui;
use crate::lesson;
use crate::printable;
use crate::scene::Override;
use std::path::PathBuf;
use std::sync::mpsc::{self, RecvTimeoutError};
use std::time::Duration;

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
    /// Start on this pixel, in full-resolution image coordinates (default: the centre).
    #[arg(long, value_name = "X,Y", value_parser = parse_pixel, allow_hyphen_values = true)]
    pixel: Option<(u32, u32)>,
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
        inspect(
            SceneSource::Lesson(self.number),
            self.pixel,
            None,
            Vec::new(),
        )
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
    // The settings are checked, as by every command, before the terminal is taken; the
    // inspector starts from the file and makes the settings as its first edits.
    let (edited, file) = announced(
        || {
            let path = source.path();
            eprintln!(
                "reading {}: a large scene, the inspector opens when it is read",
                printable::line(&path.display().to_string())
            );
        },
        NOTICE_AFTER,
        || -> Result<_, CommandError> {
            let edited = source.load_with(&settings)?;
            let file = (!settings.is_empty()).then(|| source.load()).transpose()?;
            Ok((edited, file))
        },
    )?;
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
    // The settings are made after the scene opens: one that resizes the image starts on
    // the centre of the image they make, not the file's.
    let size = |scene: &crate::scene::Scene| (scene.camera.width, scene.camera.height);
    let resized = file
        .as_ref()
        .is_some_and(|file| size(file) != size(&edited));
    let pixel = pixel.or_else(|| resized.then(|| (size(&edited).0 / 2, size(&edited).1 / 2)));
    let start = tui::Start {
        pixel,
        color_mode: ColorMode::from_env(),
        reference,
        settings,
    };
    let scene = file.unwrap_or(edited);
    match tui::run(source, scene, start)? {
        None => Ok(()),
        Some(signal) => Err(CommandError::Stopped { signal }),
    }
}

/// How long the terminal may stay blank before the inspector says what it is reading (a
/// million-triangle mesh takes about a second).
const NOTICE_AFTER: Duration = Duration::from_millis(300);

/// Run `work`, and `notice` as well once it has taken `after`.
fn announced<T>(notice: impl FnOnce() + Send, after: Duration, work: impl FnOnce() -> T) -> T {
    let (done, finished) = mpsc::channel::<()>();
    std::thread::scope(|scope| {
        scope.spawn(move || {
            if finished.recv_timeout(after) == Err(RecvTimeoutError::Timeout) {
                notice();
            }
        });
        let out = work();
        // Dropping the sender wakes the waiting thread at once.
        drop(done);
        out
    })
}

#[cfg(test)]
mod tests {
    use super::announced;
    use std::sync::atomic::{AtomicBool, Ordering};
    use std::time::Duration;

    #[test]
    fn only_slow_work_is_announced() {
        for (work, announce) in [(0, false), (1000, true)] {
            let told = AtomicBool::new(false);
            let out = announced(
                || told.store(true, Ordering::SeqCst),
                Duration::from_millis(if announce { 20 } else { 5_000 }),
                || {
                    std::thread::sleep(Duration::from_millis(work));
                    work
                },
            );
            assert_eq!(out, work);
            assert_eq!(told.load(Ordering::SeqCst), announce, "work of {work} ms");
        }
    }
}
