//! The step-through panel: the paper's pseudo-code with the line of the current step
//! marked, and what that step computed.

use crate::app::tui::component::{Action, Component, Context, Handled, Hint, panel};
use crate::app::tui::fit;
use crate::app::tui::theme;
use crate::tree::{PSEUDO_CODE, step_text};
use ratatui::buffer::Buffer;
use ratatui::crossterm::event::{KeyCode, KeyEvent};
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::Line;
use ratatui::widgets::{Paragraph, Widget};

/// The step-through's view state: which step of the recording is shown.
#[derive(Clone, Debug, Default)]
pub struct StepsPanel {
    /// Index into the recording's steps.
    pub step: usize,
}

impl StepsPanel {
    /// The action that moves `by` steps (negative: back), within the steps there are.
    pub fn go(&self, by: isize, ctx: &Context) -> Action {
        let count = ctx.state.recording.as_ref().map_or(0, |r| r.steps.len());
        let last = count.saturating_sub(1);
        Action::GoToStep(self.step.saturating_add_signed(by).min(last))
    }
}

/// The panel's keys.
const HINTS: &[Hint] = &[
    Hint::new("→ ←", "step", "next / previous step (also ↓ ↑, l h, j k)"),
    Hint::new("Home End", "first/last", "the first / last step"),
];

impl Component for StepsPanel {
    fn draw(&self, ctx: &Context, area: Rect, buf: &mut Buffer) {
        let Some(recording) = &ctx.state.recording else {
            panel(" Steps ", ctx, area).render(area, buf);
            return;
        };
        let steps = &recording.steps;
        let Some(step) = steps.get(self.step) else {
            panel(" Steps ", ctx, area).render(area, buf);
            return;
        };
        // The step names the ray it is in: where the recursion is. A step a waiting
        // question keeps names no ray, nor its line of the code: which line the tracer
        // went to (the normal's or the background's) would say what it found.
        let kept = ctx.state.keeping().is_some_and(|k| self.step > k.cut);
        let ray = match recording.tree.node(step.node) {
            Some(n) if !kept => format!(" · in [{}] {} d{}", n.id, n.kind.name(), n.depth),
            _ => String::new(),
        };
        let current = (!kept).then_some(step.line);
        let title = format!(" Step {}/{}{ray} ", self.step + 1, steps.len());
        let block = panel(&title, ctx, area);
        let inside = block.inner(area);
        block.render(area, buf);
        // The step's own text takes the bottom lines, wrapped between its formulas; the
        // code scrolls above it.
        let width = usize::from(inside.width.max(1));
        let text = step_text(&recording.tree, step);
        let mut text: Vec<String> = ctx
            .state
            .step_shown(self.step, &text)
            .lines()
            .flat_map(|line| fit::wrap(line, width))
            .collect();
        let room = usize::from(inside.height / 2).max(1);
        if text.len() > room {
            // What does not fit ends in an ellipsis; the details hold all of it.
            text.truncate(room);
            let last = text.pop().unwrap_or_default() + " …";
            text.push(fit::clip(&last, width).into_owned());
        }
        let text_lines = text.len().max(1) as u16;
        let text: Vec<Line> = text.into_iter().map(Line::from).collect();
        let [code_area, text_area] =
            Layout::vertical([Constraint::Fill(1), Constraint::Length(text_lines)]).areas(inside);
        let height = usize::from(code_area.height);
        let first = current
            .unwrap_or_default()
            .saturating_sub(height / 2)
            .min(PSEUDO_CODE.len().saturating_sub(height));
        let lines: Vec<Line> = PSEUDO_CODE
            .iter()
            .enumerate()
            .skip(first)
            .take(height)
            .map(|(i, code)| {
                let style = if current == Some(i) {
                    theme::CODE_CURRENT
                } else {
                    theme::CODE
                };
                // An arrow as well as the colour: the current line must show in monochrome too.
                let mark = if current == Some(i) { "▶" } else { " " };
                let line = format!("{mark}{:>2} {code}", i + 1);
                Line::styled(fit::clip(&line, width).into_owned(), style)
            })
            .collect();
        Paragraph::new(lines).render(code_area, buf);
        Paragraph::new(text)
            .style(theme::STEP_TEXT)
            .render(text_area, buf);
    }

    fn hints(&self) -> &'static [Hint] {
        HINTS
    }

    fn on_key(&mut self, key: KeyEvent, ctx: &Context) -> Handled {
        let action = match key.code {
            KeyCode::Right | KeyCode::Char('l') | KeyCode::Down | KeyCode::Char('j') => {
                self.go(1, ctx)
            }
            KeyCode::Left | KeyCode::Char('h') | KeyCode::Up | KeyCode::Char('k') => {
                self.go(-1, ctx)
            }
            KeyCode::Home => Action::GoToStep(0),
            KeyCode::End => self.go(isize::MAX, ctx),
            _ => return Handled::No,
        };
        Handled::Do(action)
    }
}
