//! How the app routes input: a key to the help, then the focused panel, then the global
//! keys; a click to the panel under it; and what the panels ask for in return.

use super::{App, context};
use crate::app::tui::component::{Action, Component, Handled};
use crate::app::tui::focus::Focus;
use crate::app::tui::message::Effect;
use crate::app::tui::panels::notes::Notes;
use crate::app::tui::panels::scroll::Scroll;
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyEventKind, KeyModifiers};
use ratatui::layout::Position;

impl App {
    pub(super) fn on_key(&mut self, key: KeyEvent) {
        if key.kind == KeyEventKind::Release {
            return;
        }
        if let Some(scroll) = &mut self.help {
            // The help scrolls; any other key closes it, and q still quits.
            if scroll.on_key(key) == Handled::No {
                self.help = None;
                if key.code == KeyCode::Char('q') {
                    self.effects.push(Effect::Quit);
                }
            }
            return;
        }
        let ctx = context(&self.state, &self.panels, true);
        let handled = match self.focus {
            Focus::Preview if self.diagram => self.panels.diagram.on_key(key, &ctx),
            Focus::Preview => self.panels.preview.on_key(key, &ctx),
            Focus::Tree => self.panels.tree.on_key(key, &ctx),
            Focus::Notes => self.panels.notes.on_key(key, &ctx),
            Focus::Steps => self.panels.steps.on_key(key, &ctx),
        };
        match handled {
            Handled::No => self.global_key(key),
            Handled::Yes => {}
            Handled::Do(action) => self.act(action),
        }
    }

    fn global_key(&mut self, key: KeyEvent) {
        let ctx = self.context(false);
        let step = |by| self.panels.steps.go(by, &ctx);
        let action = match key.code {
            KeyCode::Char('n') => Some(step(1)),
            KeyCode::Char('p') => Some(step(-1)),
            KeyCode::Home => Some(Action::GoToStep(0)),
            KeyCode::End => Some(step(isize::MAX)),
            _ => None,
        };
        if let Some(action) = action {
            return self.act(action);
        }
        match key.code {
            KeyCode::Char('q') | KeyCode::Esc => self.effects.push(Effect::Quit),
            KeyCode::Char('c') if key.modifiers.contains(KeyModifiers::CONTROL) => {
                self.effects.push(Effect::Quit)
            }
            KeyCode::Char('?') => self.help = Some(Scroll::default()),
            KeyCode::Tab => self.focus = self.focus.next(1),
            KeyCode::BackTab => self.focus = self.focus.next(-1),
            KeyCode::Char('r') => self.start_render(),
            KeyCode::Char('[') => self.change_lesson(-1),
            KeyCode::Char(']') => self.change_lesson(1),
            KeyCode::Char('g') => self.next_probe(),
            KeyCode::Char('d') => {
                self.diagram = !self.diagram;
                self.trace_preview(false);
            }
            KeyCode::Char('c') => self.toggle_pin(),
            KeyCode::Char('N') => self.select_next_ray(1),
            KeyCode::Char('P') => self.select_next_ray(-1),
            KeyCode::Char('F') => {
                self.trace_tree(None);
                let (x, y) = self.state.cursor;
                self.state.message = Some(format!(
                    "tracing all of pixel {x},{y}, without a budget (move the cursor to stop)"
                ));
            }
            KeyCode::Char('t') => {
                let lesson = self.state.scene.lesson.is_some();
                self.show_notes(match self.notes() {
                    Notes::Details if lesson => Notes::Lesson,
                    _ => Notes::Details,
                });
            }
            _ => {}
        }
    }

    /// A click selects the panel under it and hands it the click.
    pub(super) fn on_click(&mut self, at: Position) {
        let Some(areas) = self.areas else { return };
        let ctx = context(&self.state, &self.panels, true);
        let handled = if areas.preview.contains(at) {
            self.focus = Focus::Preview;
            if self.diagram {
                self.panels.diagram.on_click(at, areas.preview, &ctx)
            } else {
                self.panels.preview.on_click(at, areas.preview, &ctx)
            }
        } else if areas.tree.contains(at) {
            self.focus = Focus::Tree;
            self.panels.tree.on_click(at, areas.tree, &ctx)
        } else {
            Handled::No
        };
        if let Handled::Do(action) = handled {
            self.act(action);
        }
    }

    /// Do what a panel asks: pick a pixel, select a ray, go to a step.
    pub fn act(&mut self, action: Action) {
        match action {
            Action::Pick(x, y) => self.pick(x, y),
            // A ray selected: its steps start, unless the step shown is one of its own.
            Action::SelectRay(node) => {
                let Some(recording) = &self.state.recording else {
                    return;
                };
                self.panels.tree.view.reveal(&recording.tree, node);
                let steps = &recording.steps;
                let shown = steps.get(self.panels.steps.step).map(|s| s.node);
                if shown != Some(node)
                    && let Some(first) = steps.iter().position(|s| s.node == node)
                {
                    self.panels.steps.step = first;
                }
                self.scroll_details_up();
            }
            // A step shown: its ray is selected.
            Action::GoToStep(index) => {
                self.panels.steps.step = index;
                let Some(recording) = &self.state.recording else {
                    return;
                };
                if let Some(step) = recording.steps.get(index) {
                    self.panels.tree.view.reveal(&recording.tree, step.node);
                    self.scroll_details_up();
                }
            }
        }
    }

    /// Select the ray after (or before) the selected one, in the order they were traced.
    fn select_next_ray(&mut self, by: isize) {
        let Some(recording) = &self.state.recording else {
            return;
        };
        let count = recording.tree.nodes().len();
        let at = self.panels.selected(&self.state);
        let to = at.saturating_add_signed(by).min(count.saturating_sub(1));
        self.act(Action::SelectRay(to));
    }
}
