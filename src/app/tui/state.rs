//! The inspector's shared state: the scene, the picked pixel and its recording, the
//! preview, the pinned tree. The app owns it; components read it.

use super::message::Effect;
use crate::app::output::OutputPath;
use crate::app::preview::{self, ColorMode, Pixels};
use crate::app::source::SceneSource;
use crate::printable;
use crate::scene::Scene;
use crate::tree::{Recording, diff_recordings};
use std::path::PathBuf;

/// What every panel may read.
pub struct State {
    /// Where the scene came from; lessons can be left for the next or previous one.
    pub source: SceneSource,
    /// The scene file, as the titles name it.
    pub path: PathBuf,
    /// The scene on screen: the last one that loaded.
    pub scene: Scene,
    /// The picked pixel, in full-resolution image coordinates.
    pub cursor: (u32, u32),
    /// The picked pixel's tree and steps.
    pub recording: Recording,
    /// The preview, traced for the preview panel's size.
    pub preview: Option<Pixels>,
    /// How colours reach the terminal.
    pub color_mode: ColorMode,
    /// A tree kept for comparison: after a reload it is compared with the new tree.
    pub pinned: Option<Recording>,
    /// The comparison of the pinned tree with the current one.
    pub comparison: Option<String>,
    /// The probe pixel jumped to last.
    pub probe: Option<usize>,
    /// A line for the status bar: a saved render, a reload.
    pub message: Option<String>,
    /// The last reload's error; the last good scene stays on screen meanwhile.
    pub reload_error: Option<String>,
    /// A background render's progress, 0 to 1, while it runs.
    pub render_progress: Option<f64>,
}

impl State {
    /// The state of a freshly opened scene, on `pixel` (default: the image's centre).
    pub fn new(
        source: SceneSource,
        scene: Scene,
        pixel: Option<(u32, u32)>,
        color_mode: ColorMode,
    ) -> State {
        let cursor = pixel.unwrap_or((scene.camera.width / 2, scene.camera.height / 2));
        let recording = Recording::of_pixel(&scene, cursor.0, cursor.1);
        State {
            path: source.path(),
            source,
            scene,
            cursor,
            recording,
            preview: None,
            color_mode,
            pinned: None,
            comparison: None,
            probe: None,
            message: None,
            reload_error: None,
            render_progress: None,
        }
    }

    /// The scene file's path as titles show it.
    pub fn path_shown(&self) -> String {
        printable::line(&self.path.to_string_lossy()).into_owned()
    }

    /// Pick a full-resolution pixel (kept inside the image) and trace its tree.
    pub fn pick(&mut self, x: u32, y: u32) {
        let cam = &self.scene.camera;
        self.cursor = (x.min(cam.width - 1), y.min(cam.height - 1));
        self.recording = Recording::of_pixel(&self.scene, self.cursor.0, self.cursor.1);
    }

    /// Take a newly loaded scene: the same pixel (inside the new image) is traced again,
    /// and a pinned tree is compared with the new one.
    pub fn replace_scene(&mut self, scene: Scene) {
        self.scene = scene;
        self.reload_error = None;
        self.preview = None;
        self.pick(self.cursor.0, self.cursor.1);
        self.compare_with_pinned();
    }

    /// Trace the preview at `width` × `height` pixels, unless it is that size already.
    pub fn trace_preview(&mut self, width: u32, height: u32) {
        let fresh = self
            .preview
            .as_ref()
            .is_some_and(|p| (p.width, p.height) == (width, height));
        if !fresh {
            self.preview = Some(preview::trace_small(&self.scene, width, height));
        }
    }

    /// Compare the pinned tree, if any, with the current one.
    pub fn compare_with_pinned(&mut self) {
        self.comparison = self.pinned.as_ref().map(|pinned| {
            diff_recordings(pinned, "the pinned tree", &self.recording, "the tree now").text
        });
    }

    /// Pin the current tree for comparison, or let go of the pinned one; true when a tree
    /// is pinned now.
    pub fn toggle_pin(&mut self) -> bool {
        if self.pinned.take().is_some() {
            self.comparison = None;
            self.message = Some("unpinned".to_string());
            return false;
        }
        let (x, y) = self.cursor;
        self.pinned = Some(self.recording.clone());
        self.compare_with_pinned();
        self.message = Some(format!(
            "pinned the tree of pixel {x},{y}: edit and save the scene to compare"
        ));
        true
    }

    /// The lesson's next probe pixel (its index and pixel), with its note in the status
    /// line; None, with a message, when there is none.
    pub fn next_probe(&mut self) -> Option<(usize, (u32, u32))> {
        let Some(lesson) = &self.scene.lesson else {
            self.message = Some("this scene is not a lesson: it has no probe pixels".to_string());
            return None;
        };
        if lesson.probes.is_empty() {
            self.message = Some("this lesson has no probe pixels".to_string());
            return None;
        }
        let count = lesson.probes.len();
        let index = self.probe.map_or(0, |i| (i + 1) % count);
        let probe = &lesson.probes[index];
        self.message = Some(format!("probe {}/{count}: {}", index + 1, probe.note));
        Some((index, probe.pixel))
    }

    /// The full-resolution render of the scene on screen, to `<scene name>.png` in the
    /// current folder (replaced atomically if it exists; the status line shows the path).
    /// None while one runs, or with a message when the file cannot be written.
    pub fn render_request(&mut self) -> Option<Effect> {
        if self.render_progress.is_some() {
            return None;
        }
        let stem = self
            .path
            .file_stem()
            .map_or("render".into(), |s| s.to_string_lossy().into_owned());
        let path = std::env::current_dir()
            .unwrap_or_default()
            .join(format!("{stem}.png"));
        match OutputPath::new(&path, "png") {
            Ok(output) => {
                self.render_progress = Some(0.0);
                self.message = None;
                Some(Effect::Render {
                    scene: Box::new(self.scene.clone()),
                    output,
                })
            }
            Err(e) => {
                self.message = Some(format!("cannot render: {e}"));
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
