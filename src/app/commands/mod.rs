//! The commands of the `raytree` binary, one file each. Each file holds the command's
//! arguments (as clap reads them) and the function that runs it, so that the binary
//! only wires them up and tests can run a command without a process.

mod check;
mod diagram;
mod diff;
mod inspect;
mod lessons;
mod preview;
mod quiz;
mod render;
mod tree;

pub use check::Check;
pub use diagram::Diagram;
pub use diff::Diff;
pub use inspect::{Inspect, LessonCommand, default_job};
pub use lessons::Lessons;
pub use preview::Preview;
pub use quiz::Quiz;
pub use render::Render;
pub use tree::{Tree, TreeFormat, to_json};

use super::output::OutputError;
use super::source::{LoadError, SceneSource, SceneText};
use super::tui::InspectError;
use crate::printable;
use crate::scene::{MAX_PIXELS, MAX_SIDE, Override, Scene};
use crate::tree::{PixelRecording, Work};
use std::io::Write;
use std::path::PathBuf;

/// Why a command failed; `main` prints it and exits with [`CommandError::exit_code`].
#[derive(Debug, thiserror::Error)]
pub enum CommandError {
    /// The scene could not be read or is not valid.
    #[error("{0}")]
    Load(#[from] LoadError),
    /// The command line asks for something the scene cannot give (a pixel outside the
    /// image, an image size past the limits, nothing to compare).
    #[error("{0}")]
    Usage(String),
    /// An output file could not be written.
    #[error("{0}")]
    Output(#[from] OutputError),
    /// A signal stopped the work before anything was written.
    #[error("interrupted by {}: nothing was written, {} is as it was", signal_name(*.signal), .output.display())]
    Interrupted {
        /// The output that was being made.
        output: PathBuf,
        /// The signal's number.
        signal: i32,
    },
    /// A signal ended the inspector (the terminal was given back first).
    #[error("stopped by {}", signal_name(*.signal))]
    Stopped {
        /// The signal's number.
        signal: i32,
    },
    /// Standard output could not be written.
    #[error("cannot write the output: {0}")]
    Stdout(#[from] std::io::Error),
    /// A quiz's answers could not be read.
    #[error("cannot read the answers: {0}")]
    Answers(String),
    /// The tree could not be serialised.
    #[error("cannot write the tree as JSON: {0}")]
    Json(#[from] serde_json::Error),
    /// The inspector could not run.
    #[error("{0}")]
    Inspect(#[from] InspectError),
    /// A lesson has questions its quiz cannot answer (`check`).
    #[error(
        "{count} of the lesson's {of} questions cannot be answered by the tracer, so its quiz will not start"
    )]
    Unanswered {
        /// The questions that cannot be answered.
        count: usize,
        /// The lesson's questions.
        of: usize,
    },
    /// A quiz had answers that were not right.
    #[error("{right} of {asked} answers right")]
    Quiz {
        /// Answers within their tolerance.
        right: usize,
        /// Questions asked.
        asked: usize,
    },
}

impl CommandError {
    /// The process exit code: 2 for a usage error (as for clap's own), 128 + the signal
    /// for work stopped by a signal (as shells report it: 130 for Ctrl-C, 143 for
    /// SIGTERM), 1 for every other failure.
    pub fn exit_code(&self) -> u8 {
        match self {
            CommandError::Usage(_) => 2,
            CommandError::Interrupted { signal, .. } | CommandError::Stopped { signal } => {
                u8::try_from(128 + signal).unwrap_or(1)
            }
            _ => 1,
        }
    }
}

fn signal_name(signal: i32) -> String {
    use signal_hook::consts::{SIGHUP, SIGINT, SIGQUIT, SIGTERM};
    match signal {
        SIGINT => "SIGINT".into(),
        SIGTERM => "SIGTERM".into(),
        SIGHUP => "SIGHUP".into(),
        SIGQUIT => "SIGQUIT".into(),
        other => format!("signal {other}"),
    }
}

/// The scene argument every command takes: a file, or `--lesson N`.
#[derive(clap::Args, Clone, Debug)]
#[group(required = true, multiple = false)]
pub struct SceneArgs {
    /// The scene file (TOML).
    #[arg(value_name = "SCENE")]
    path: Option<PathBuf>,
    /// Use lesson N instead of a scene file (see `raytree lessons`).
    #[arg(long, value_name = "N")]
    lesson: Option<u32>,
}

impl SceneArgs {
    /// Where the scene comes from.
    pub fn source(&self) -> SceneSource {
        match (&self.path, self.lesson) {
            (Some(path), _) => SceneSource::File(path.clone()),
            // clap requires one of the two.
            (None, lesson) => SceneSource::Lesson(lesson.unwrap_or(1)),
        }
    }
}

/// `--set KEY=VALUE`, repeatable: values of the scene changed as it is read, each
/// checked as the file itself is.
#[derive(clap::Args, Clone, Debug, Default)]
pub struct SettingsArgs {
    /// Change a value of the scene as it is read, e.g. render.max_depth=1,
    /// render.shadows=opaque or spheres.0.radius=2 (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    settings: Vec<Override>,
}

impl SettingsArgs {
    /// The settings, in the order given.
    pub fn settings(&self) -> &[Override] {
        &self.settings
    }
}

/// `--width` / `--height`: another image size than the scene's.
#[derive(clap::Args, Clone, Copy, Debug, Default)]
pub struct SizeArgs {
    /// Image width in pixels, instead of the scene's.
    #[arg(long)]
    width: Option<u32>,
    /// Image height in pixels, instead of the scene's.
    #[arg(long)]
    height: Option<u32>,
}

impl SizeArgs {
    /// The scene at the requested size, checked against the same limits as a scene file.
    pub fn apply(self, scene: Scene) -> Result<Scene, CommandError> {
        if self.width.is_none() && self.height.is_none() {
            return Ok(scene);
        }
        let width = self.width.unwrap_or(scene.camera.width);
        let height = self.height.unwrap_or(scene.camera.height);
        let side_ok = |n: u32| (1..=MAX_SIDE).contains(&n);
        if !side_ok(width) || !side_ok(height) {
            return Err(CommandError::Usage(format!(
                "--width and --height must be from 1 to {MAX_SIDE}, found {width}x{height}"
            )));
        }
        if u64::from(width) * u64::from(height) > MAX_PIXELS {
            return Err(CommandError::Usage(format!(
                "the image {width}x{height} has more than {MAX_PIXELS} pixels"
            )));
        }
        Ok(scene.resized(width, height))
    }

    /// The scene of `source`, with `settings` applied, at the requested size; what its
    /// mesh files hold that is probably not meant (no triangles at all, say) is said on
    /// stderr, as a blank image would not say why.
    pub fn load(self, source: &SceneSource, settings: &[Override]) -> Result<Scene, CommandError> {
        let scene = self.apply(source.load_with(settings)?)?;
        warn_about_meshes(&scene, &[], None);
        Ok(scene)
    }
}

/// Say on stderr what `scene`'s mesh files hold that is probably not meant, but for the
/// warnings `known` (said already, of another scene); `of` names the scene, when a
/// command reads two.
pub fn warn_about_meshes(scene: &Scene, known: &[String], of: Option<&str>) {
    let of = of.map_or_else(String::new, |name| format!("{}: ", printable::line(name)));
    for warning in scene.mesh_warnings() {
        if !known.contains(&warning) {
            eprintln!("warning: {of}{}", printable::line(&warning));
        }
    }
}

/// `--pixel X,Y`: a pixel in full-resolution image coordinates (0,0 is the top left).
pub fn parse_pixel(text: &str) -> Result<(u32, u32), String> {
    let expected = || {
        format!(
            "expected X,Y: two whole numbers from 0 (0,0 is the top left pixel), found \"{text}\""
        )
    };
    let (x, y) = text.split_once(',').ok_or_else(expected)?;
    let number = |s: &str| s.trim().parse::<u32>().map_err(|_| expected());
    Ok((number(x)?, number(y)?))
}

/// The trees of every primary ray of one pixel, after checking that it is in the image.
pub fn pixel_samples(scene: &Scene, (x, y): (u32, u32)) -> Result<PixelRecording, CommandError> {
    check_pixel(scene, (x, y))?;
    Ok(PixelRecording::of_pixel(scene, x, y, Work::default()))
}

/// A lesson is read from this folder's copy when there is one (`raytree lessons
/// --export`, or the inspector's `:write`): its file's name when that is not the
/// built-in lesson, whose numbers and answers it may not give.
fn lesson_copy<'t>(source: &SceneSource, text: &'t SceneText) -> Option<&'t str> {
    let SceneSource::Lesson(n) = source else {
        return None;
    };
    crate::lesson::find(*n)
        .is_ok_and(|l| l.text != text.text)
        .then_some(text.name.as_str())
}

/// Say on stderr that the lesson is this folder's copy, when it is and that is not the
/// built-in lesson ([`lesson_copy`]).
fn note_lesson_copy(source: &SceneSource, text: &SceneText) {
    if let (SceneSource::Lesson(n), Some(copy)) = (source, lesson_copy(source, text)) {
        eprintln!(
            "note: lesson {n} is read from {}, this folder's copy, which is not the built-in lesson",
            printable::line(copy)
        );
    }
}

/// `--sample K` checked against the `count` primary rays of pixel (x, y): K (from 0)
/// when the pixel has it, else a usage error.
fn checked_sample(count: usize, k: usize, (x, y): (u32, u32)) -> Result<usize, CommandError> {
    if k < count {
        return Ok(k);
    }
    Err(CommandError::Usage(format!(
        "--sample {k}: pixel {x},{y} has {count} primary ray{} (0 to {})",
        if count == 1 { "" } else { "s" },
        count.saturating_sub(1)
    )))
}

/// A pixel outside the image is a usage error.
pub(crate) fn check_pixel(scene: &Scene, (x, y): (u32, u32)) -> Result<(), CommandError> {
    let (w, h) = (scene.camera.width, scene.camera.height);
    if x >= w || y >= h {
        return Err(CommandError::Usage(format!(
            "pixel {x},{y} is outside the {w}x{h} image: x must be below {w} and y below {h}"
        )));
    }
    Ok(())
}

/// Print to stdout; a closed pipe (`| head`) ends quietly.
fn print(text: &str) -> Result<(), CommandError> {
    let mut out = Stdout::default();
    out.write_all(text.as_bytes())?;
    Ok(out.flush()?)
}

/// Standard output, which once its reader is gone (a closed pipe: `| head`) takes the
/// rest without a word: what is left to say has no reader, and the work it reports on
/// (a quiz's grading) goes on. Other faults (a full disk) are errors.
#[derive(Default)]
struct Stdout {
    gone: bool,
}

impl Stdout {
    /// `result` of a write, with a closed pipe taken as the reader gone.
    fn unless_gone<T>(&mut self, result: std::io::Result<T>, all: T) -> std::io::Result<T> {
        match result {
            Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => {
                self.gone = true;
                Ok(all)
            }
            other => other,
        }
    }
}

impl Write for Stdout {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        if self.gone {
            return Ok(buf.len());
        }
        let written = std::io::stdout().lock().write(buf);
        self.unless_gone(written, buf.len())
    }

    fn flush(&mut self) -> std::io::Result<()> {
        if self.gone {
            return Ok(());
        }
        let flushed = std::io::stdout().lock().flush();
        self.unless_gone(flushed, ())
    }
}
