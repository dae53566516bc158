//! The inspector's shared state: the scene, the picked pixel and its recording, the
//! preview and what it shows, the pinned tree. The app owns it; components read it.

use super::command_line::CommandLine;
use super::message::Effect;
use super::picture::{Picture, Shows};
use super::quiz::QuizRun;
use crate::app::edit::Editor;
use crate::app::faces::FaceHit;
use crate::app::output::{OutputPath, free_name};
use crate::app::preview::{ColorMode, Pixels};
use crate::app::reference::{Difference, ReferenceImage};
use crate::app::source::SceneSource;
use crate::app::view::View;
use crate::printable;
use crate::scene::{Probe, Scene};
use crate::tree::{Recording, TreeDiff, diff_recordings};
use std::borrow::Cow;
use std::collections::VecDeque;
use std::path::PathBuf;
use std::sync::Arc;

/// How many recent messages the log keeps.
const LOG_LENGTH: usize = 100;

/// What every panel may read.
pub struct State {
    /// Where the scene came from; lessons can be left for the next or previous one.
    pub source: SceneSource,
    /// The scene file, as the titles name it.
    pub path: PathBuf,
    /// The scene on screen: the last one that loaded.
    pub scene: Arc<Scene>,
    /// The picked pixel, in full-resolution image coordinates.
    pub cursor: (u32, u32),
    /// The tree and steps of the pixel traced last (the picked one, once its job is
    /// done); None until the first tree arrives.
    pub recording: Option<Recording>,
    /// With anti-aliasing, the recordings of all the pixel's primary rays (`recording`
    /// is the one shown, `samples[sample]`); empty for a pixel of one ray.
    pub samples: Vec<Recording>,
    /// Which of `samples` is shown.
    pub sample: usize,
    /// The OBJ lines of the mesh triangles the pixel's rays met (the details show the
    /// selected ray's).
    pub faces: Vec<FaceHit>,
    /// The preview, traced for the preview panel's size.
    pub preview: Option<Pixels>,
    /// What the preview shows: the image, a debug view, the difference from a reference.
    pub shows: Shows,
    /// The preview as `shows` paints it.
    pub picture: Option<Picture>,
    /// Another renderer's image to compare raytree's with (`inspect --reference`).
    pub reference: Option<Arc<ReferenceImage>>,
    /// Where raytree's image differs from the reference, once compared, or why it
    /// cannot be.
    pub difference: Option<Result<Difference, String>>,
    /// The difference job asked for last, while it runs.
    pub difference_job: Option<u64>,
    /// The tree job asked for last, while it runs, and the rays it has traced so far.
    pub tree_job: Option<(u64, u64)>,
    /// Whether that job is `F`'s, the whole tree without a budget: its end is said.
    pub tracing_all: bool,
    /// The preview job asked for last, while it runs, and its share of rows done.
    pub preview_job: Option<(u64, f64)>,
    /// How colours reach the terminal.
    pub color_mode: ColorMode,
    /// A tree kept for comparison: after a reload it is compared with the new tree.
    pub pinned: Option<Recording>,
    /// The comparison of the pinned tree with the current one.
    pub comparison: Option<TreeDiff>,
    /// The probe pixel jumped to last.
    pub probe: Option<usize>,
    /// A line for the status bar: a saved render, a reload.
    pub message: Option<String>,
    /// The recent messages and reload errors, oldest first (`m` shows them).
    pub log: VecDeque<String>,
    /// The last reload's error; the last good scene stays on screen meanwhile.
    pub reload_error: Option<String>,
    /// Esc put the reload error's box away (the status line still shows the error).
    pub reload_error_hidden: bool,
    /// The watched files changed and the scene is being read again (a large one takes a
    /// second or more).
    pub rereading: bool,
    /// A background render's progress, 0 to 1, while it runs.
    pub render_progress: Option<f64>,
    /// The scene's file and the edits made to it, once the user edits (or opens the
    /// edit panel or the command line).
    pub editor: Option<Editor>,
    /// The command line, while it is open.
    pub command: Option<CommandLine>,
    /// The command lines run, oldest first.
    pub history: Vec<String>,
    /// The lesson's questions, while they are asked (`Q`).
    pub quiz: Option<QuizRun>,
    /// Whether the scene is a lesson built into the program, with no file of its own
    /// here (`:write` offers to make one).
    pub built_in: bool,
    /// The scene file's text as read last (a built-in lesson's own), to say what a
    /// reload changed.
    pub text: Option<String>,
}

impl State {
    /// Whether a quiz keeps an answer out of sight now.
    pub fn hiding(&self) -> bool {
        self.quiz.as_ref().is_some_and(|q| q.hiding())
    }

    /// `text` as the panels show it: while a question waits for the student's
    /// prediction, its answer is blanked out, and in a quiz the answers of the questions
    /// to come about the pixel shown.
    pub fn hidden<'a>(&self, text: &'a str) -> Cow<'a, str> {
        match &self.quiz {
            Some(quiz) => quiz.hide_at(text, self.shown_pixel()),
            None => Cow::Borrowed(text),
        }
    }

    /// The pixel whose tree is shown: that of the last tree traced (the cursor's before
    /// the first), until the tree of a pixel picked since comes.
    pub fn shown_pixel(&self) -> (u32, u32) {
        let traced = self.recording.as_ref().map(|r| r.tree.pixel);
        traced.map_or(self.cursor, |[x, y]| (x, y))
    }

    /// The state of a freshly opened scene, on `pixel` (default: the image's centre),
    /// before anything is traced.
    pub fn new(
        source: SceneSource,
        scene: Scene,
        pixel: Option<(u32, u32)>,
        color_mode: ColorMode,
    ) -> State {
        let cursor = pixel.unwrap_or((scene.camera.width / 2, scene.camera.height / 2));
        let path = source.path();
        let built_in = matches!(source, SceneSource::Lesson(_)) && !path.is_file();
        let text = source.read().ok().map(|read| read.text.into_owned());
        State {
            text,
            path: path.clone(),
            source,
            scene: Arc::new(scene),
            cursor,
            recording: None,
            samples: Vec::new(),
            sample: 0,
            faces: Vec::new(),
            preview: None,
            shows: Shows::View(View::Shaded),
            picture: None,
            reference: None,
            difference: None,
            difference_job: None,
            tree_job: None,
            tracing_all: false,
            preview_job: None,
            color_mode,
            pinned: None,
            comparison: None,
            probe: None,
            message: None,
            log: VecDeque::new(),
            reload_error: None,
            reload_error_hidden: false,
            rereading: false,
            render_progress: None,
            editor: None,
            command: None,
            history: Vec::new(),
            quiz: None,
            built_in,
        }
    }

    /// Say `text` in the status line, and keep it in the log of recent messages.
    pub fn say(&mut self, text: impl Into<String>) {
        let text = text.into();
        self.remember(&text);
        // The status line holds one line: of a located error, the first, which names the
        // file, line, column and fault; the messages (m) keep the quoted line and caret.
        self.message = Some(match text.split_once('\n') {
            Some((first, _)) => format!("{first} (m shows where)"),
            None => text,
        });
    }

    /// Say the first of `texts` (the one that matters most) in the status line, with how
    /// many more there are, and keep all of them in the log.
    pub fn say_first_of(&mut self, texts: &[String]) {
        let Some((first, rest)) = texts.split_first() else {
            return;
        };
        self.say(first.as_str());
        for text in rest {
            self.remember(text);
        }
        if !rest.is_empty() {
            self.message = Some(format!("{first} (and {} more: m lists them)", rest.len()));
        }
    }

    /// A reload failed: its error shows over the panels until the file loads again. The
    /// same error again (the watch looking at a file that stays broken) is not logged
    /// again, nor shown again once hidden.
    pub fn reload_failed(&mut self, error: String) {
        if self.reload_error.as_ref() == Some(&error) {
            return;
        }
        // The error takes the status line; what is said after it shows beside it.
        self.message = None;
        self.remember(&error);
        self.reload_error = Some(error);
        self.reload_error_hidden = false;
    }

    /// Log `text`, unless it was the last said (a question asked again with Q).
    fn remember(&mut self, text: &str) {
        if self.log.back().is_some_and(|last| last == text) {
            return;
        }
        if self.log.len() == LOG_LENGTH {
            self.log.pop_front();
        }
        self.log.push_back(text.to_string());
    }

    /// The lesson's probe pixel the cursor is on, if any: its number (from 0), how many
    /// there are, and its note.
    pub fn probe_here(&self) -> Option<(usize, usize, &Probe)> {
        let probes = &self.scene.lesson.as_ref()?.probes;
        let index = probes.iter().position(|p| p.pixel == self.cursor)?;
        Some((index, probes.len(), &probes[index]))
    }

    /// The scene file's path as titles show it; a lesson built into the program, as
    /// such.
    pub fn path_shown(&self) -> String {
        match &self.source {
            SceneSource::Lesson(n) if self.built_in => format!("lesson {n} (built in)"),
            _ => printable::line(&self.path.to_string_lossy()).into_owned(),
        }
    }

    /// Whether the scene has edits its file does not have.
    pub fn unsaved(&self) -> bool {
        self.editor.as_ref().is_some_and(Editor::unsaved)
    }

    /// The nearest pixel of the image to (x, y).
    pub fn clamp(&self, x: u32, y: u32) -> (u32, u32) {
        let cam = &self.scene.camera;
        (x.min(cam.width - 1), y.min(cam.height - 1))
    }

    /// Compare the pinned tree, if any, with the current one.
    pub fn compare_with_pinned(&mut self) {
        self.comparison = match (&self.pinned, &self.recording) {
            (Some(pinned), Some(now)) => Some(diff_recordings(
                pinned,
                "the pinned tree",
                now,
                "the tree now",
            )),
            _ => None,
        };
    }

    /// Pin the current tree for comparison, or let go of the pinned one; true when a tree
    /// is pinned now.
    pub fn toggle_pin(&mut self) -> bool {
        if self.pinned.take().is_some() {
            self.comparison = None;
            self.say("unpinned the tree compared with (c pins the one shown)");
            return false;
        }
        let Some(recording) = &self.recording else {
            self.say("no tree to pin yet: it is being traced");
            return false;
        };
        let [x, y] = recording.tree.pixel;
        self.pinned = Some(recording.clone());
        self.compare_with_pinned();
        self.say(format!(
            "pinned the tree of pixel {x},{y}: a change of the scene (an edit, or its file saved) is compared with it (6)"
        ));
        true
    }

    /// The lesson's next probe pixel, or the one before when not `forward` (its index
    /// and pixel); None, with a message, when there is none. (Its note shows while the
    /// cursor is on it.)
    pub fn next_probe(&mut self, forward: bool) -> Option<(usize, (u32, u32))> {
        let Some(lesson) = self.scene.lesson.as_ref().filter(|l| !l.probes.is_empty()) else {
            let why = self.scene.no_probes();
            self.say(why);
            return None;
        };
        let count = lesson.probes.len();
        // After the probe the cursor is on (a lesson may open on its first probe's
        // pixel: the first `g` goes on to the second), else the one gone to last.
        let current = self.probe_here().map(|(i, _, _)| i).or(self.probe);
        let index = match current {
            Some(i) if forward => (i + 1) % count,
            Some(i) => (i + count - 1) % count,
            None if forward => 0,
            None => count - 1,
        };
        Some((index, lesson.probes[index].pixel))
    }

    /// The full-resolution render of the scene on screen, to a new file in the current
    /// folder: `<scene name>.png`, or `<scene name>-2.png` and so on if that is taken
    /// (nothing is replaced; the status line shows the path). None while one runs, or
    /// with a message when the file cannot be written.
    pub fn render_request(&mut self) -> Option<Effect> {
        if self.render_progress.is_some() {
            return None;
        }
        // A debug view renders as itself, beside the image: scene-depth.png.
        let view = match self.shows {
            Shows::View(view) => view,
            Shows::Reference => View::Shaded,
        };
        let mut stem = self
            .path
            .file_stem()
            .map_or("render".into(), |s| s.to_string_lossy().into_owned());
        if view != View::Shaded {
            stem = format!("{stem}-{}", view.name());
        }
        let folder = std::env::current_dir().unwrap_or_default();
        let path = free_name(&folder, &stem, "png");
        match OutputPath::new_file(&path, "png") {
            Ok(output) => {
                self.render_progress = Some(0.0);
                self.say(format!("rendering to {}", path.display()));
                Some(Effect::Render {
                    scene: Arc::clone(&self.scene),
                    view,
                    output,
                })
            }
            Err(e) => {
                self.say(format!("cannot render: {e}"));
                None
            }
        }
    }

    /// The preview pixel that shows the picked full-resolution pixel.
    pub fn cursor_in_preview(&self, pixels: &Pixels) -> (u32, u32) {
        let cam = &self.scene.camera;
        (
            to_preview(self.cursor.0, cam.width, pixels.width),
            to_preview(self.cursor.1, cam.height, pixels.height),
        )
    }

    /// The full-resolution pixel at the centre of preview pixel (px, py).
    pub fn full_resolution(&self, pixels: &Pixels, px: u32, py: u32) -> (u32, u32) {
        let cam = &self.scene.camera;
        (
            to_full(px, pixels.width, cam.width),
            to_full(py, pixels.height, cam.height),
        )
    }
}

/// The preview coordinate showing full-resolution coordinate `v` of `full`.
fn to_preview(v: u32, full: u32, small: u32) -> u32 {
    // The preview pixel holding the centre of pixel v: floor((v + 1/2) small / full).
    (((2 * u64::from(v) + 1) * u64::from(small) / (2 * u64::from(full))) as u32).min(small - 1)
}

/// The full-resolution coordinate at the centre of preview coordinate `v` of `small`.
fn to_full(v: u32, small: u32, full: u32) -> u32 {
    let c = ((f64::from(v) + 0.5) * f64::from(full) / f64::from(small)).floor() as u32;
    c.min(full - 1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn preview_and_full_resolution_coordinates_round_trip() {
        // Every preview pixel's centre maps back onto itself.
        for (small, full) in [(38, 400), (60, 400), (400, 400), (3, 7)] {
            for v in 0..small {
                assert_eq!(
                    to_preview(to_full(v, small, full), full, small),
                    v,
                    "{small} of {full}"
                );
            }
        }
        assert_eq!(to_full(0, 40, 400), 5);
        assert_eq!(to_preview(399, 400, 40), 39);
        // Every full-resolution pixel is marked in the preview pixel that holds its centre.
        for (full, small) in [(400, 51), (300, 38), (7, 3)] {
            for v in 0..full {
                let at = to_preview(v, full, small);
                let (lo, hi) = (
                    f64::from(at) * f64::from(full) / f64::from(small),
                    f64::from(at + 1) * f64::from(full) / f64::from(small),
                );
                let mid = f64::from(v) + 0.5;
                assert!(
                    lo <= mid && mid < hi,
                    "pixel {v} of {full} in {at} of {small}"
                );
            }
        }
    }
}
