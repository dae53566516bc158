//! The inspector's state and how events change it. Nothing here draws or computes optics:
//! trees come from the tracer's recorder and pixels from the preview tracer.

use super::diagram_panel::DiagramView;
use super::tree_view::TreeView;
use crate::lesson::SceneSource;
use crate::preview::{self, ColorMode, Pixels};
use crate::raytree::{Recording, diff_recordings};
use crate::render;
use crate::scene::Scene;
use ratatui::layout::Rect;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU32, Ordering};
use std::thread::JoinHandle;
use std::time::SystemTime;

/// The panel that takes the keys.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Focus {
    Preview,
    Tree,
    Steps,
    Details,
}

impl Focus {
    pub(super) fn next(self) -> Focus {
        match self {
            Focus::Preview => Focus::Tree,
            Focus::Tree => Focus::Steps,
            Focus::Steps => Focus::Details,
            Focus::Details => Focus::Preview,
        }
    }

    pub(super) fn previous(self) -> Focus {
        match self {
            Focus::Preview => Focus::Details,
            Focus::Tree => Focus::Preview,
            Focus::Steps => Focus::Tree,
            Focus::Details => Focus::Steps,
        }
    }
}

/// What the bottom-left panel shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Notes {
    /// Every number of the ray selected in the tree.
    Details,
    /// The lesson's text, probe pixels and exercises.
    Lesson,
    /// The pinned tree against the current one.
    Comparison,
}

/// A full-resolution render running on its own thread.
pub struct RenderJob {
    pub rows_done: Arc<AtomicU32>,
    /// Set to abandon the render (the inspector is quitting).
    stop: Arc<AtomicBool>,
    pub rows: u32,
    pub output: PathBuf,
    handle: JoinHandle<Result<(), String>>,
}

impl RenderJob {
    pub fn fraction(&self) -> f64 {
        f64::from(self.rows_done.load(Ordering::Relaxed)) / f64::from(self.rows.max(1))
    }
}

/// Identifies a version of the scene file on disk.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Stamp {
    modified: Option<SystemTime>,
    len: u64,
}

fn stamp(path: &Path) -> Option<Stamp> {
    let meta = std::fs::metadata(path).ok()?;
    Some(Stamp {
        modified: meta.modified().ok(),
        len: meta.len(),
    })
}

pub struct App {
    /// Where the scene came from; lessons can be left for the next or previous one.
    pub source: SceneSource,
    /// The scene file, watched for changes.
    pub path: PathBuf,
    stamp: Option<Stamp>,
    pub scene: Scene,
    /// The picked pixel, in full-resolution image coordinates.
    pub cursor: (u32, u32),
    pub recording: Recording,
    pub tree_view: TreeView,
    /// Index into `recording.steps`.
    pub step: usize,
    pub focus: Focus,
    pub help: bool,
    pub details_scroll: u16,
    /// The preview traced for the current panel size.
    pub preview: Option<Pixels>,
    pub color_mode: ColorMode,
    /// The last reload's error; the last good scene stays on screen meanwhile.
    pub reload_error: Option<String>,
    /// A line for the status bar: a saved render, a finished job.
    pub message: Option<String>,
    pub render_job: Option<RenderJob>,
    pub quit: bool,
    /// What the bottom-left panel shows.
    pub notes: Notes,
    /// A tree kept for comparison: after a reload it is compared with the new tree.
    pub pinned: Option<Recording>,
    /// The comparison of the pinned tree with the current one, made when either changes.
    pub comparison: Option<String>,
    /// Whether the top-left panel shows the ray diagram instead of the preview.
    pub show_diagram: bool,
    pub diagram: DiagramView,
    /// The probe pixel jumped to last.
    pub probe: Option<usize>,
    /// The preview cell clicked last: a second click on it picks its other half.
    pub(super) last_click: Option<(u16, u16)>,
}

impl App {
    pub fn new(source: SceneSource, scene: Scene, color_mode: ColorMode) -> App {
        let path = source.path();
        let cursor = (scene.camera.width / 2, scene.camera.height / 2);
        let recording = Recording::of_pixel(&scene, cursor.0, cursor.1);
        let notes = if scene.lesson.is_some() {
            Notes::Lesson
        } else {
            Notes::Details
        };
        App {
            notes,
            show_diagram: false,
            pinned: None,
            comparison: None,
            diagram: DiagramView::default(),
            probe: None,
            stamp: stamp(&path),
            source,
            path,
            scene,
            cursor,
            recording,
            tree_view: TreeView::default(),
            step: 0,
            focus: Focus::Preview,
            help: false,
            details_scroll: 0,
            preview: None,
            color_mode,
            reload_error: None,
            message: None,
            render_job: None,
            quit: false,
            last_click: None,
        }
    }

    /// Pick a full-resolution pixel and trace its tree.
    pub fn pick(&mut self, x: u32, y: u32) {
        self.cursor = (x, y);
        self.trace_cursor();
        self.tree_view = TreeView::default();
        self.step = 0;
        self.details_scroll = 0;
    }

    /// Keep the cursor inside the image (which a reload may have shrunk) and trace its tree.
    pub(super) fn trace_cursor(&mut self) {
        let cam = &self.scene.camera;
        let (x, y) = (
            self.cursor.0.min(cam.width - 1),
            self.cursor.1.min(cam.height - 1),
        );
        self.cursor = (x, y);
        self.recording = Recording::of_pixel(&self.scene, x, y);
    }

    /// Re-trace the tree after the scene changed, keeping what the student was looking at.
    pub(super) fn retrace(&mut self) {
        self.trace_cursor();
        self.tree_view.retain(&self.recording.tree);
        self.step = self.step.min(self.recording.steps.len() - 1);
        self.preview = None;
    }

    /// Leave this lesson for the one `step` away (-1: previous, 1: next).
    pub(super) fn change_lesson(&mut self, step: i64) {
        let Some(source) = self.source.neighbour(step) else {
            self.message = Some(match self.source {
                SceneSource::Lesson(_) => "no more lessons that way".to_string(),
                SceneSource::File(_) => {
                    "[ and ] move between lessons: open one with `raytree lesson N`".to_string()
                }
            });
            return;
        };
        match source.load() {
            Ok(scene) => {
                let fresh = App::new(source, scene, self.color_mode);
                // The running render and the panel focus belong to the session, not the scene.
                let render_job = self.render_job.take();
                let focus = self.focus;
                *self = App {
                    render_job,
                    focus,
                    ..fresh
                };
            }
            Err(e) => self.message = Some(e.to_string()),
        }
    }

    /// Compare the pinned tree with the current one and show the comparison.
    pub(super) fn compare_with_pinned(&mut self) {
        if let Some(pinned) = &self.pinned {
            let diff = diff_recordings(pinned, "the pinned tree", &self.recording, "the tree now");
            self.comparison = Some(diff.text);
            self.notes = Notes::Comparison;
        }
    }

    /// Pin the current tree for comparison, or let go of the pinned one.
    pub(super) fn toggle_pin(&mut self) {
        if self.pinned.take().is_some() {
            self.comparison = None;
            self.notes = Notes::Details;
            self.message = Some("unpinned".to_string());
        } else {
            let (x, y) = self.cursor;
            self.pinned = Some(self.recording.clone());
            self.compare_with_pinned();
            self.message = Some(format!(
                "pinned the tree of pixel {x},{y}: edit and save the scene to compare"
            ));
        }
        self.details_scroll = 0;
    }

    /// Jump to the lesson's next probe pixel and show its note.
    pub(super) fn next_probe(&mut self) {
        let Some(lesson) = &self.scene.lesson else {
            self.message = Some("this scene is not a lesson: it has no probe pixels".to_string());
            return;
        };
        if lesson.probes.is_empty() {
            self.message = Some("this lesson has no probe pixels".to_string());
            return;
        }
        let index = self.probe.map_or(0, |i| (i + 1) % lesson.probes.len());
        let count = lesson.probes.len();
        let probe = lesson.probes[index].clone();
        self.pick(probe.pixel.0, probe.pixel.1);
        self.probe = Some(index);
        self.message = Some(format!("probe {}/{count}: {}", index + 1, probe.note));
    }

    /// Trace the preview again if the panel's pixel size changed.
    pub fn ensure_preview(&mut self, inner: Rect) {
        let (w, h) = preview::fit(&self.scene, u32::from(inner.width), u32::from(inner.height));
        let fresh = self
            .preview
            .as_ref()
            .is_some_and(|p| (p.width, p.height) == (w, h));
        if !fresh {
            self.preview = Some(preview::trace_small(&self.scene, w, h));
        }
    }

    /// The preview pixel that shows the picked full-resolution pixel.
    pub fn cursor_in_preview(&self, pixels: &Pixels) -> (u32, u32) {
        let cam = &self.scene.camera;
        (
            scale(self.cursor.0, cam.width, pixels.width),
            scale(self.cursor.1, cam.height, pixels.height),
        )
    }

    /// The full-resolution pixel at the centre of preview pixel (px, py).
    pub fn full_res_of(&self, pixels: &Pixels, px: u32, py: u32) -> (u32, u32) {
        let cam = &self.scene.camera;
        (
            centre(px, pixels.width, cam.width),
            centre(py, pixels.height, cam.height),
        )
    }

    /// Check the scene file on disk and reload it if it changed.
    pub fn poll_file(&mut self) {
        let now = stamp(&self.path);
        if now == self.stamp {
            return;
        }
        self.stamp = now;
        match self.source.load() {
            Ok(scene) => {
                self.scene = scene;
                self.reload_error = None;
                self.message = Some(format!("reloaded {}", self.path.display()));
                self.retrace();
                // With a pinned tree, show what the edit changed.
                self.compare_with_pinned();
            }
            Err(e) => self.reload_error = Some(e.to_string()),
        }
    }

    /// Look at a running render; report it when it is done.
    pub fn poll_render(&mut self) {
        if !self
            .render_job
            .as_ref()
            .is_some_and(|j| j.handle.is_finished())
        {
            return;
        }
        if let Some(job) = self.render_job.take() {
            self.message = Some(match job.handle.join() {
                Ok(Ok(())) => format!("saved {}", job.output.display()),
                Ok(Err(e)) => format!("render failed: {e}"),
                Err(_) => "render failed: the render thread stopped".to_string(),
            });
        }
    }

    /// Abandon a running render and wait for its thread, so that no temporary file is
    /// left behind when the inspector quits.
    pub fn stop_render(&mut self) {
        if let Some(job) = self.render_job.take() {
            job.stop.store(true, Ordering::Relaxed);
            let _ = job.handle.join();
        }
    }

    /// Start the full-resolution render in the background, to `<scene name>.png` in the
    /// current folder (replaced atomically if it exists); the status line shows the path.
    pub(super) fn start_render(&mut self) {
        if self.render_job.is_some() {
            return;
        }
        let stem = self
            .path
            .file_stem()
            .map_or("render".into(), |s| s.to_string_lossy().into_owned());
        let output = std::env::current_dir()
            .unwrap_or_default()
            .join(format!("{stem}.png"));
        let scene = self.scene.clone();
        let rows_done = Arc::new(AtomicU32::new(0));
        let counter = Arc::clone(&rows_done);
        let target = output.clone();
        let stop = Arc::new(AtomicBool::new(false));
        let stopped = Arc::clone(&stop);
        let handle = std::thread::spawn(move || {
            let count_row = || {
                counter.fetch_add(1, Ordering::Relaxed);
            };
            render::render_to_png(&scene, &target, &count_row, &stopped)
                .map(|_| ())
                .map_err(|e| e.to_string())
        });
        self.message = None;
        self.render_job = Some(RenderJob {
            rows_done,
            stop,
            rows: self.scene.camera.height,
            output,
            handle,
        });
    }

    pub(super) fn move_cursor(&mut self, dx: i64, dy: i64) {
        let cam = &self.scene.camera;
        let x = (i64::from(self.cursor.0) + dx).clamp(0, i64::from(cam.width) - 1);
        let y = (i64::from(self.cursor.1) + dy).clamp(0, i64::from(cam.height) - 1);
        self.pick(x as u32, y as u32);
    }

    /// Go to step `index` and show its ray.
    pub fn go_to_step(&mut self, index: usize) {
        let last = self.recording.steps.len().saturating_sub(1);
        self.step = index.min(last);
        if let Some(step) = self.recording.steps.get(self.step) {
            let node = step.node;
            self.tree_view.reveal(&self.recording.tree, node);
            self.details_scroll = 0;
        }
    }
}

/// The preview coordinate showing full-resolution coordinate `v` of `full`.
fn scale(v: u32, full: u32, small: u32) -> u32 {
    // The preview pixel holding the centre of pixel v: floor((v + 1/2) small / full).
    (((2 * u64::from(v) + 1) * u64::from(small) / (2 * u64::from(full))) as u32).min(small - 1)
}

/// The full-resolution coordinate at the centre of preview coordinate `v` of `small`.
fn centre(v: u32, small: u32, full: u32) -> u32 {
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
                    scale(centre(v, small, full), full, small),
                    v,
                    "{small} of {full}"
                );
            }
        }
        assert_eq!(centre(0, 40, 400), 5);
        assert_eq!(scale(399, 400, 40), 39);
        // Every full-resolution pixel is marked in the preview pixel that holds its centre.
        for (full, small) in [(400, 51), (300, 38), (7, 3)] {
            for v in 0..full {
                let at = scale(v, full, small);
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
