//! What a lesson's question keeps out of sight while it waits for the student's
//! prediction: its answer wherever it shows, and in the tree of its pixel everything the
//! tracer computed from the answer's step on, which would give the answer away.

use super::quiz::QuizRun;
use super::state::State;
use crate::scene::Probe;
use crate::tree::{StepEvent, step_text};
use std::borrow::Cow;

/// What stands for what is kept, where a ray's numbers would be.
pub const KEPT: &str = "▒▒▒ (until you predict)";

/// How much of a ray's computation a question waiting for its prediction keeps out of
/// sight: what the tracer computed from the answer's step on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kept {
    /// Nothing: the ray was done before it.
    Nothing,
    /// The ray the question asks about: its steps from the keeping's cut on.
    Asked,
    /// A ray above it in the tree: its steps from the cut on (its colour among them).
    From,
    /// All of it: the ray was traced after the answer.
    All,
}

/// What a waiting question keeps of the tree shown: everything from step `cut` on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Keeping {
    /// The first step kept (0-based).
    pub cut: usize,
    /// The ray the question asks about.
    pub asked: usize,
    /// The answer is an outcome's word.
    pub word: bool,
}

impl Kept {
    /// Whether the ray's line in the tree keeps its words too: it tells what was met,
    /// and the t there.
    pub fn row(self) -> bool {
        matches!(self, Kept::Asked | Kept::All)
    }

    /// Whether the colour the ray returns is kept: it is computed last.
    pub fn color(self) -> bool {
        self != Kept::Nothing
    }
}

impl State {
    /// A lesson's text as the panels show it ([`crate::quiz::plain`]): while a quiz
    /// runs, every number it quotes from the tree of a pixel of a question still to be
    /// answered (`QuizRun::pixels_to_come`) is blanked out. Its prose is the course's,
    /// which the question asks the student to use, so the answer's number or word in it
    /// stays. `own` is a probe's pixel, for its note.
    pub fn lesson_text<'t>(&self, text: &'t str, own: Option<(u32, u32)>) -> Cow<'t, str> {
        match self.quiz.as_ref().map(QuizRun::pixels_to_come) {
            Some(pixels) if !pixels.is_empty() => crate::quiz::plain_keeping(text, own, &pixels),
            _ => crate::quiz::plain(text),
        }
    }

    /// A lesson probe's note as the panels show it: kept while a question to come is
    /// of its pixel (the note is about that pixel's numbers), else as
    /// [`State::lesson_text`] shows it.
    pub fn probe_note(&self, probe: &Probe) -> String {
        let to_come = self.quiz.as_ref().map(QuizRun::pixels_to_come);
        if to_come.is_some_and(|pixels| pixels.contains(&probe.pixel)) {
            KEPT.to_string()
        } else {
            self.lesson_text(&probe.note, Some(probe.pixel))
                .into_owned()
        }
    }

    /// The pixel of a question waiting for its prediction, whose tree it keeps (not one
    /// with --set, whose tree is not shown).
    pub fn waiting_pixel(&self) -> Option<(u32, u32)> {
        self.quiz.as_ref()?.kept_back().map(|k| k.pixel)
    }

    /// What a question waiting for its prediction keeps of the tree shown, when that
    /// tree is of its pixel (of its first primary ray under anti-aliasing, as answered;
    /// another ray's is kept whole). The keeping starts at the answer's step, or at the
    /// object test of its ray that shows the answer already (a sphere's t0, which the
    /// nearest hit's t is; a triangle's t); for an outcome, at the ray's first step after
    /// it begins, as its tests decide the outcome. A tree whose step there is not the
    /// answer's (an edit before the question, a reload while it waits) is kept whole.
    pub fn keeping(&self) -> Option<Keeping> {
        let kept = self.quiz.as_ref()?.kept_back()?;
        let recording = self.recording.as_ref()?;
        let [x, y] = recording.tree.pixel;
        if (x, y) != kept.pixel {
            return None;
        }
        let (tree, steps) = (&recording.tree, &recording.steps);
        let whole = Keeping {
            cut: 0,
            asked: 0,
            word: kept.word,
        };
        // Another primary ray of the pixel is a fraction of a pixel from the answer's.
        let first_ray = tree.sample.is_none_or(|s| s.index == 0);
        let Some(step) = steps.get(kept.step).filter(|_| first_ray) else {
            return Some(whole);
        };
        if step_text(tree, step) != kept.text {
            return Some(whole);
        }
        let asked = step.node;
        let mut own = (0..kept.step).filter(|&i| steps[i].node == asked);
        let earlier = if kept.word {
            own.find(|&i| steps[i].event == StepEvent::Begin)
                .map(|begun| begun + 1)
        } else {
            own.find(|&i| {
                matches!(steps[i].event, StepEvent::Test(_))
                    && self.asked_hidden(&step_text(tree, &steps[i])).contains('▒')
            })
        };
        Some(Keeping {
            cut: earlier.unwrap_or(kept.step).min(kept.step),
            asked,
            word: kept.word,
        })
    }

    /// How much of ray `node` of the tree shown a waiting question keeps out of sight.
    pub fn kept(&self, node: usize) -> Kept {
        let (Some(keeping), Some(recording)) = (self.keeping(), &self.recording) else {
            return Kept::Nothing;
        };
        let cut = keeping.cut;
        if node == keeping.asked {
            return Kept::Asked;
        }
        let mut own = recording
            .steps
            .iter()
            .enumerate()
            .filter(|(_, s)| s.node == node);
        match own.next() {
            Some((first, _)) if first >= cut => Kept::All,
            Some(_) if own.any(|(i, _)| i >= cut) => Kept::From,
            _ => Kept::Nothing,
        }
    }

    /// The steps of ray `node` as far as they may be seen, for a ray the quiz keeps
    /// some of (None: it keeps nothing): the steps before the answer's, the answer's own
    /// up to its blank and `…`, then `KEPT`.
    pub fn kept_steps(&self, node: usize) -> Option<Vec<String>> {
        match self.kept(node) {
            Kept::Nothing => return None,
            Kept::All => return Some(vec![KEPT.to_string()]),
            Kept::Asked | Kept::From => {}
        }
        let (cut, recording) = (self.keeping()?.cut, self.recording.as_ref()?);
        let mut lines: Vec<String> = Vec::new();
        let own = recording.steps[..=cut].iter().enumerate();
        for (i, step) in own.filter(|(_, step)| step.node == node) {
            let text = self.step_shown(i, &step_text(&recording.tree, step));
            // A step that says again what the one before it said, and more (a light's
            // N·L, then its terms), takes that one's place.
            if lines
                .last()
                .is_some_and(|last| text.starts_with(last.as_str()))
            {
                lines.pop();
            }
            lines.push(text);
        }
        if lines.last().is_none_or(|last| last != KEPT) {
            lines.push(KEPT.to_string());
        }
        Some(lines)
    }

    /// `text` with only the asked question's answer blanked ([`QuizRun::hide`]): where
    /// the keeping starts is that answer's blank, not a later question's.
    fn asked_hidden<'t>(&self, text: &'t str) -> Cow<'t, str> {
        self.quiz
            .as_ref()
            .map_or(Cow::Borrowed(text), |quiz| quiz.hide(text))
    }

    /// Step `index` of the tree shown as the step-through may show it: `text`, or while
    /// a question waits, the answer's step up to its blank and `…`, and `KEPT` for the
    /// steps after it.
    pub fn step_shown(&self, index: usize, text: &str) -> String {
        // Cut at the blank of the answer asked, not at a later question's.
        let asked = self.asked_hidden(text);
        let shown = match self.keeping() {
            // An outcome's first test says it before its blank (`< 0 → miss`).
            Some(k) if index == k.cut => match up_to_blank(&asked).filter(|_| !k.word) {
                Some(shown) => format!("{shown} …"),
                None => return KEPT.to_string(),
            },
            Some(k) if index > k.cut => return KEPT.to_string(),
            _ => asked.into_owned(),
        };
        self.hidden(&shown).into_owned()
    }
}

/// `text` up to the end of its first blank (the answer's place), None without one: what
/// follows it on the line was computed from it.
fn up_to_blank(text: &str) -> Option<&str> {
    let start = text.find('▒')?;
    let rest = &text[start..];
    let run = rest.len() - rest.trim_start_matches('▒').len();
    Some(&text[..start + run])
}

#[cfg(test)]
mod tests {
    use super::up_to_blank;

    #[test]
    fn a_line_is_cut_after_the_answers_blank() {
        assert_eq!(
            up_to_blank("two roots: t0 = ▒▒▒▒▒, t1 = 7.394"),
            Some("two roots: t0 = ▒▒▒▒▒")
        );
        assert_eq!(up_to_blank("▒▒ then ▒▒▒"), Some("▒▒"));
        assert_eq!(up_to_blank("t1 = 7.394"), None);
    }
}
