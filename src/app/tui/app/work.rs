//! The work the app asks of the background: the picked pixel's tree and the preview, and
//! what it does with the answers.

use super::App;
use crate::app::faces::FaceHit;
use crate::app::preview::{self, Pixels};
use crate::app::tui::focus::Tab;
use crate::app::tui::jobs::{PreviewJob, Progress, TREE_BUDGET, TreeJob};
use crate::app::tui::layout::inner;
use crate::app::tui::message::{Effect, Msg};
use crate::tree::{PixelRecording, Recording};
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};

impl App {
    /// Do the tree and preview jobs asked for on this thread, as the background's
    /// workers would, until none is left; return the other effects. For tests and
    /// benchmarks that drive the app without its threads.
    pub fn work_here(&mut self) -> Vec<Effect> {
        let mut others = Vec::new();
        loop {
            let effects = self.take_effects();
            if effects.is_empty() {
                return others;
            }
            for effect in effects {
                match effect {
                    Effect::Tree(job) => {
                        let recording = job.run(&Progress::default());
                        self.handle(Msg::tree(&job, recording));
                    }
                    Effect::Preview(job) => {
                        let pixels = job.run(&Progress::default());
                        self.handle(Msg::preview(&job, pixels));
                    }
                    Effect::Compare(job) => {
                        if let Some(result) = job.run(&Progress::default()) {
                            self.handle(Msg::Compared {
                                id: job.id,
                                result: Box::new(result),
                            });
                        }
                    }
                    Effect::Open(source) => {
                        let result = source.load().map(Box::new);
                        self.handle(Msg::Opened { source, result });
                    }
                    other => others.push(other),
                }
            }
        }
    }

    /// Pick a full-resolution pixel (kept inside the image) and ask for its tree.
    pub(super) fn pick(&mut self, x: u32, y: u32) {
        let at = self.state.clamp(x, y);
        // A waiting question's pixel stays (while it is in the image: a reload may have
        // made the image smaller).
        let stays =
            (self.state.waiting_pixel()).filter(|&(qx, qy)| self.state.clamp(qx, qy) == (qx, qy));
        if stays.is_some_and(|p| p != at) && self.question_waits(false, "other pixels show") {
            return;
        }
        self.state.cursor = at;
        self.trace_tree(Some(TREE_BUDGET));
    }

    /// Ask for the picked pixel's tree, within `budget` rays (None: all of it).
    pub(super) fn trace_tree(&mut self, budget: Option<u64>) {
        let id = job_id();
        self.state.tree_job = Some((id, 0));
        self.state.tracing_all = false;
        self.effects.push(Effect::Tree(TreeJob {
            id,
            scene: Arc::clone(&self.state.scene),
            pixel: self.state.cursor,
            budget,
            folder: self.state.source.folder(),
        }));
    }

    /// The answer of tree job `id`, taken if it is the one asked for last; the end of
    /// `F`'s whole computation is said.
    pub(super) fn tree_traced(&mut self, id: u64, recording: PixelRecording, faces: Vec<FaceHit>) {
        if self.state.tree_job.is_none_or(|(job, _)| job != id) {
            return;
        }
        self.state.tree_job = None;
        let rays: usize = recording.samples.iter().map(|s| s.tree.nodes().len()).sum();
        let [x, y] = recording.samples[0].tree.pixel;
        self.take_trees(recording, faces);
        if std::mem::take(&mut self.state.tracing_all) {
            self.state
                .say(format!("traced all of pixel {x},{y}: {rays} rays"));
        }
    }

    /// A tree arrived. What is open and selected stays so, by path, wherever the new
    /// tree has those rays: on the next pixel the same rays are in view. Another pixel's
    /// steps start at the selected ray's first step; the same pixel's after an edit stay
    /// where they were, and a pinned tree is compared with it.
    pub(super) fn take_trees(&mut self, pixel: PixelRecording, faces: Vec<FaceHit>) {
        self.state.faces = faces;
        let mut samples = pixel.samples;
        let same_pixel = self
            .state
            .recording
            .as_ref()
            .is_some_and(|old| old.tree.pixel == samples[0].tree.pixel);
        // The same primary ray of the pixel stays shown, while the pixel has it.
        let sample = if same_pixel && self.state.sample < samples.len() {
            self.state.sample
        } else {
            0
        };
        let recording = samples[sample].clone();
        if samples.len() == 1 {
            samples.clear();
        }
        self.state.samples = samples;
        self.state.sample = sample;
        self.take_tree(recording, same_pixel);
        // After an edit or a reload the comparison shows in the steps' place; the lesson
        // read on a projector, the edit panel in use or the details stay (`6` shows it).
        if same_pixel && self.state.pinned.is_some() && self.tab == Tab::Steps {
            self.show_tab(Tab::Compare);
        }
    }

    /// Show the pixel's next (or, `by` < 0, previous) primary ray.
    pub(super) fn next_sample(&mut self, by: isize) {
        if self.question_waits(false, "the pixel's other rays show") {
            return;
        }
        let count = self.state.samples.len();
        if count == 0 {
            self.state
                .say("this pixel has one primary ray: [render.antialias] gives it more");
            return;
        }
        let sample = (self.state.sample as isize + by).rem_euclid(count as isize) as usize;
        self.state.sample = sample;
        let recording = self.state.samples[sample].clone();
        self.take_tree(recording, true);
    }

    /// Show `recording`, of the same pixel as the one shown or not.
    fn take_tree(&mut self, recording: Recording, same_pixel: bool) {
        if std::mem::take(&mut self.open_everything) {
            self.panels.tree.view.expand_all(&recording.tree);
        }
        self.select_asked_ray(&recording.tree);
        let selected = self.panels.tree.view.selected(&recording.tree);
        self.panels.steps.step = if same_pixel {
            self.panels
                .steps
                .step
                .min(recording.steps.len().saturating_sub(1))
        } else {
            self.scroll_details_up();
            recording
                .steps
                .iter()
                .position(|s| s.node == selected)
                .unwrap_or(0)
        };
        self.state.recording = Some(recording);
        self.state.compare_with_pinned();
        // A new comparison is read from its top.
        self.panels.compare.scroll = Default::default();
    }

    /// Ask for the preview at its panel's size, when it shows and is not that already
    /// (or, `anew`, whatever it is).
    pub(super) fn trace_preview(&mut self, anew: bool) {
        let Some(areas) = self.areas().filter(|_| !self.diagram) else {
            return;
        };
        let inside = inner(areas.preview);
        let (width, height) = preview::fit(
            &self.state.scene,
            u32::from(inside.width),
            u32::from(inside.height),
        );
        let fits = |p: &Pixels| (p.width, p.height) == (width, height);
        if !anew
            && self.state.preview.as_ref().is_some_and(fits)
            && self.state.preview_job.is_none()
        {
            return;
        }
        let id = job_id();
        self.state.preview_job = Some((id, 0.0));
        self.effects.push(Effect::Preview(PreviewJob {
            id,
            scene: Arc::clone(&self.state.scene),
            width,
            height,
        }));
    }
}

/// A new job's id: unique in the process, so that the answer to a job of a scene left
/// since is never taken for the answer to a job of the scene now.
pub(super) fn job_id() -> u64 {
    static NEXT: AtomicU64 = AtomicU64::new(1);
    NEXT.fetch_add(1, Ordering::Relaxed)
}
