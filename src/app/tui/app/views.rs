//! What the preview shows: the image, its debug views, or how it differs from a
//! reference image; and the jump to the pixel that differs most.

use super::App;
use super::work::job_id;
use crate::app::reference::{Difference, ReferenceImage};
use crate::app::tui::jobs::DifferenceJob;
use crate::app::tui::message::Effect;
use crate::app::tui::picture::{self, Picture, Shows};
use crate::app::view::View;
use std::sync::Arc;

impl App {
    /// Compare raytree's image with `reference` from now on (`inspect --reference`): the
    /// preview shows where they differ, and `w` goes to the pixel that differs most.
    pub fn compare_with(&mut self, reference: ReferenceImage) {
        self.state.reference = Some(Arc::new(reference));
        self.state.shows = Shows::Reference;
        self.compare();
    }

    /// Ask for the comparison of the scene's image with the reference, if there is one.
    pub(super) fn compare(&mut self) {
        let Some(reference) = &self.state.reference else {
            return;
        };
        let id = job_id();
        self.state.difference_job = Some(id);
        self.effects.push(Effect::Compare(DifferenceJob {
            id,
            scene: Arc::clone(&self.state.scene),
            reference: Arc::clone(reference),
        }));
    }

    /// A comparison arrived (if it is the one asked for last).
    pub(super) fn take_difference(&mut self, id: u64, result: Result<Difference, String>) {
        if self.state.difference_job != Some(id) {
            return;
        }
        self.state.difference_job = None;
        let failed = result.as_ref().err().cloned();
        self.state.difference = Some(result);
        self.repaint();
        // What it found, in the status line: why not, or the legend with its counts,
        // unless that says something else (an edit's or a reload's answer, which the
        // comparison made again follows): the preview's border has the legend too.
        // At the start the comparison may come before the preview it is painted on:
        // the legend is then the difference's own.
        if let Some(why) = failed {
            self.state.say(why);
        } else if self.state.shows == Shows::Reference
            && self.state.message.is_none()
            && let Some(legend) =
                (self.state.picture.as_ref().map(|p| p.legend.clone())).or_else(|| {
                    match &self.state.difference {
                        Some(Ok(difference)) => Some(picture::in_mode(
                            difference.legend(),
                            Shows::Reference,
                            self.state.color_mode,
                        )),
                        _ => None,
                    }
                })
        {
            self.state.say(legend);
        }
    }

    /// The preview's next view: shaded, normals, depth, rays, shadows, and with a
    /// reference image, the difference from it. The message line gives its legend.
    pub(super) fn next_view(&mut self) {
        if self.question_waits(false, "the debug views show") {
            return;
        }
        let mut all: Vec<Shows> = View::ALL.map(Shows::View).to_vec();
        if self.state.reference.is_some() {
            all.push(Shows::Reference);
        }
        let at = all.iter().position(|&s| s == self.state.shows).unwrap_or(0);
        self.state.shows = all[(at + 1) % all.len()];
        self.repaint();
        self.state.say(match &self.state.picture {
            Some(picture) => picture.legend.clone(),
            None => format!("{}: the preview is being traced", self.state.shows.name()),
        });
        // The view is the preview's: show it in the diagram's place.
        if self.diagram {
            self.diagram = false;
            self.trace_preview(false);
        }
    }

    /// Paint the preview as it shows now.
    pub(super) fn repaint(&mut self) {
        let state = &self.state;
        self.state.picture = state.preview.as_ref().map(|pixels| {
            Picture::paint(
                pixels,
                state.shows,
                state.scene.lights.len(),
                state.difference.as_ref(),
                state.color_mode,
            )
        });
    }

    /// Pick the pixel that differs most from the reference image.
    pub(super) fn go_to_worst(&mut self) {
        let (message, worst) = match &self.state.difference {
            Some(Ok(difference)) => match difference.worst {
                Some(worst) => {
                    let (x, y) = worst.at;
                    let [r, g, b] = worst.ours;
                    let [tr, tg, tb] = worst.theirs;
                    (
                        format!(
                            "pixel {x},{y} differs most from {}: by {} of 255 (raytree rgb {r},{g},{b}; {} rgb {tr},{tg},{tb})",
                            difference.name, worst.by, difference.name
                        ),
                        Some(worst.at),
                    )
                }
                None => (format!("the image is the same as {}", difference.name), None),
            },
            Some(Err(why)) => (why.clone(), None),
            None if self.state.reference.is_some() => {
                ("still comparing the image with the reference…".to_string(), None)
            }
            None => (
                "w goes to the pixel that differs most from a reference image: raytree inspect SCENE --reference THEIRS.png".to_string(),
                None,
            ),
        };
        if let Some((x, y)) = worst {
            self.pick(x, y);
        }
        self.state.say(message);
    }
}
