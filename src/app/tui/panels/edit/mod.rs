//! The edit panel: the values of what the picked pixel shows (the object its primary ray
//! hit and that object's material), of each light, of the render settings and of the
//! camera. A value steps with `+` and `-` (`>` and `<` by ten steps), or is typed on the
//! command line; the preview and the tree follow every change.

mod fields;
mod value;

pub use value::number_text;

use crate::app::tui::component::{Action, Component, Context, Handled, Hint, panel};
use crate::app::tui::fit;
use crate::app::tui::state::State;
use crate::app::tui::theme;
use fields::{exists, fields, met_kept, targets};
use ratatui::buffer::Buffer;
use ratatui::crossterm::event::{KeyCode, KeyEvent};
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::text::Line;
use ratatui::widgets::{Paragraph, Widget, Wrap};
use value::{shown, stepped, typed};

/// The panel's view state: what is edited (by its key in the scene file) and the row.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct EditPanel {
    /// The key of what is edited: `spheres.0`, `materials.glass`, `lights.1`, `render`,
    /// `camera`; None: the object the picked pixel shows.
    pub target: Option<String>,
    /// The selected row.
    pub row: usize,
    /// The picked pixel when the target was chosen or last stepped: an object stays the
    /// target while its values are stepped, even once it no longer covers the pixel,
    /// until another pixel is picked.
    pub pixel: Option<(u32, u32)>,
}

impl EditPanel {
    /// What is edited now: the chosen target, else the first there is.
    fn current(&self, state: &State) -> Option<String> {
        let all = targets(state);
        // A target chosen at this pixel stays, but not one a waiting question keeps (the
        // object the primary ray met, chosen before the question was asked).
        let held = self.pixel == Some(state.cursor) && !met_kept(state);
        let kept = |t: &String| all.contains(t) || (held && exists(state, t));
        self.target
            .clone()
            .filter(kept)
            .or_else(|| all.into_iter().next())
    }

    /// Hold on to `target` while the pixel stays picked.
    fn keep(&mut self, target: &str, state: &State) {
        self.target = Some(target.to_string());
        self.pixel = Some(state.cursor);
    }
}

/// The panel's keys.
const HINTS: &[Hint] = &[
    Hint::new("↑↓", "value", "choose a value"),
    Hint::new(
        "+ - > <",
        "step, ten",
        "step the value up / down (> < by ten steps)",
    ),
    Hint::new("⏎", "type", "type a new value on the command line"),
    Hint::new(
        "← →",
        "what",
        "the object hit, its material, each light, the render settings, the camera",
    ),
];

impl Component for EditPanel {
    fn draw(&self, ctx: &Context, area: Rect, buf: &mut Buffer) {
        let state = ctx.state;
        let Some(doc) = state.editor.as_ref().map(|e| e.document()) else {
            let block = panel(" Edit ", ctx, area);
            let inside = block.inner(area);
            block.render(area, buf);
            Paragraph::new(
                "e edits what the picked pixel shows; : types a command (:help lists them)",
            )
            .wrap(Wrap { trim: false })
            .render(inside, buf);
            return;
        };
        let Some(target) = self.current(state) else {
            return;
        };
        let (what, rows) = fields(state, doc, &target);
        let title = format!(" Edit {what} ({target}) ← → ");
        let block = panel(&title, ctx, area);
        let inside = block.inner(area);
        block.render(area, buf);
        let row = self.row.min(rows.len().saturating_sub(1));
        let said: Vec<Line> = if met_kept(state) {
            let text = "the object the primary ray met: kept until you predict";
            (fit::hang(text, usize::from(inside.width)).into_iter())
                .map(|l| Line::styled(l, theme::TITLE))
                .collect()
        } else {
            Vec::new()
        };
        let height = inside.height.saturating_sub(said.len() as u16);
        let first = row.saturating_sub(usize::from(height.saturating_sub(2)));
        let mut lines: Vec<Line> = rows
            .iter()
            .enumerate()
            .skip(first)
            .map(|(i, field)| {
                // A waiting question's answer may be a value of the scene.
                let value = state.hidden(&shown(&field.value)).into_owned();
                let text = format!("{:<14} {value}", field.label);
                let style = if i == row {
                    theme::SELECTED
                } else {
                    Style::new()
                };
                Line::styled(text, style)
            })
            .collect();
        if let Some(field) = rows.get(row) {
            let room = usize::from(height.saturating_sub(1));
            lines.truncate(room);
            // Rows out of sight are counted, so that none is missed on a small panel.
            let below = rows.len().saturating_sub(first + room);
            let more = match (first, below) {
                (0, 0) => String::new(),
                (above, 0) => format!("  (↑ {above} more)"),
                (0, below) => format!("  (↓ {below} more)"),
                (above, below) => format!("  (↑ {above}, ↓ {below} more)"),
            };
            lines.push(Line::styled(
                format!("key {}{more}", field.key),
                theme::CODE,
            ));
        }
        lines.splice(0..0, said);
        Paragraph::new(lines).render(inside, buf);
    }

    fn hints(&self) -> &'static [Hint] {
        HINTS
    }

    fn on_key(&mut self, key: KeyEvent, ctx: &Context) -> Handled {
        let state = ctx.state;
        let Some(doc) = state.editor.as_ref().map(|e| e.document()) else {
            return Handled::No;
        };
        let Some(target) = self.current(state) else {
            return Handled::No;
        };
        let (_, rows) = fields(state, doc, &target);
        let row = self.row.min(rows.len().saturating_sub(1));
        let mut step = |steps| {
            let Some(edit) = rows.get(row).and_then(|f| stepped(f, steps)) else {
                return Handled::Yes;
            };
            self.keep(&target, state);
            self.row = row;
            Handled::Do(Action::Edit(edit))
        };
        match key.code {
            KeyCode::Up | KeyCode::Char('k') => self.row = row.saturating_sub(1),
            KeyCode::Down | KeyCode::Char('j') => {
                self.row = (row + 1).min(rows.len().saturating_sub(1))
            }
            KeyCode::Left | KeyCode::Right | KeyCode::Char('h') | KeyCode::Char('l') => {
                let all = targets(state);
                let at = all.iter().position(|t| *t == target).unwrap_or(0);
                let by = if matches!(key.code, KeyCode::Left | KeyCode::Char('h')) {
                    -1
                } else {
                    1
                };
                let next = (at as isize + by).rem_euclid(all.len() as isize) as usize;
                self.keep(&all[next], state);
                self.row = 0;
            }
            KeyCode::Char('+') | KeyCode::Char('=') => return step(1),
            KeyCode::Char('-') => return step(-1),
            KeyCode::Char('>') => return step(10),
            KeyCode::Char('<') => return step(-10),
            KeyCode::Enter => {
                if let Some(field) = rows.get(row) {
                    let line = format!("set {} {}", field.key, typed(&field.value));
                    return Handled::Do(Action::Prompt(line));
                }
            }
            _ => return Handled::No,
        }
        Handled::Yes
    }
}
