//! How the app routes input: a key to the overlay, then the focused panel, then the global
//! keys; a click to the panel under it; and what the panels ask for in return.

use super::{App, context};
use crate::app::tui::component::{Action, Component, Handled};
use crate::app::tui::focus::{Focus, Tab};
use crate::app::tui::panels::overlay::Overlay;
use crate::app::tui::panels::scroll::Scroll;
use crate::app::tui::tree_list::LightGroup;
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyEventKind, KeyModifiers};
use ratatui::layout::Position;

impl App {
    pub(super) fn on_key(&mut self, key: KeyEvent) {
        if key.kind == KeyEventKind::Release {
            return;
        }
        // The command line, while open, takes every key.
        if self.state.command.is_some() {
            return self.command_key(key);
        }
        if let Some((_, scroll)) = &mut self.overlay {
            // An overlay scrolls; any other key, q and Esc too, closes it. (The overlay's
            // height is the drawing's; ten lines make a page here.)
            if scroll.on_key(key, 10) == Handled::No {
                self.overlay = None;
            }
            return;
        }
        let handled = self.focused_key(self.focus, key);
        match handled {
            Handled::No => self.global_key(key),
            Handled::Yes => {}
            Handled::Do(action) => self.act(action),
        }
    }

    /// Hand `key` to the panel `focus` names (the tabbed panel: its shown tab).
    fn focused_key(&mut self, focus: Focus, key: KeyEvent) -> Handled {
        let ctx = context(&self.state, &self.panels, true);
        let panels = &mut self.panels;
        match (focus, self.tab) {
            (Focus::Preview, _) if self.diagram => panels.diagram.on_key(key, &ctx),
            (Focus::Preview, _) => panels.preview.on_key(key, &ctx),
            (Focus::Tree, _) => panels.tree.on_key(key, &ctx),
            (Focus::Details, _) | (Focus::Tabs, Tab::Details) => panels.details.on_key(key, &ctx),
            (Focus::Tabs, Tab::Steps) => panels.steps.on_key(key, &ctx),
            (Focus::Tabs, Tab::Lesson) => panels.lesson.on_key(key, &ctx),
            (Focus::Tabs, Tab::Compare) => panels.compare.on_key(key, &ctx),
            (Focus::Tabs, Tab::Edit) => panels.edit.on_key(key, &ctx),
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
            self.act(action);
            // Stepping with the steps out of sight: say where it is, and how to see it.
            if self.tab != Tab::Steps
                && let Some(recording) = &self.state.recording
            {
                let step = self.panels.steps.step;
                let line = recording.steps.get(step).map_or(0, |s| s.line);
                let code = crate::tree::PSEUDO_CODE.get(line).map_or("", |c| c.trim());
                let count = recording.steps.len();
                self.state.say(format!(
                    "step {}/{count}, line {}: {code} (4 shows the steps)",
                    step + 1,
                    line + 1
                ));
            }
            return;
        }
        match key.code {
            KeyCode::Char('c') if key.modifiers.contains(KeyModifiers::CONTROL) => self.quit(false),
            KeyCode::Char('r') if key.modifiers.contains(KeyModifiers::CONTROL) => self.redo(),
            KeyCode::Char('q') => self.quit(false),
            KeyCode::Char(':') => self.prompt(""),
            KeyCode::Char('u') => self.undo(),
            KeyCode::Char('e') => self.open_edit(None),
            KeyCode::Char('a') => self.add_sphere_here(),
            // Esc closes what is open over the panels (an overlay closes on any key), and
            // never quits.
            KeyCode::Esc if self.zoom => self.zoom_toggle(),
            // Then the reload error's box (the status line keeps the error).
            KeyCode::Esc => self.state.reload_error_hidden = true,
            KeyCode::Char('?') => self.overlay = Some((Overlay::Help, Scroll::default())),
            KeyCode::Char('m') => self.overlay = Some((Overlay::Messages, Scroll::default())),
            KeyCode::Tab | KeyCode::BackTab => {
                let by = if key.code == KeyCode::Tab { 1 } else { -1 };
                let details_apart = self.details_apart();
                self.focus_on(self.focus.next(by, details_apart));
            }
            KeyCode::Char('7') => self.open_edit(self.panels.edit.target.clone()),
            KeyCode::Char(digit @ '1'..='6') => self.jump_to(digit),
            KeyCode::Char('t') => self.next_tab(),
            KeyCode::Char('z') => self.zoom_toggle(),
            KeyCode::Char('r') => self.start_render(),
            KeyCode::Char('Q') => self.quiz_key(),
            KeyCode::Char(',') => self.next_sample(-1),
            KeyCode::Char('.') => self.next_sample(1),
            KeyCode::Char('[') => self.change_lesson(-1),
            KeyCode::Char(']') => self.change_lesson(1),
            KeyCode::Char('g') => self.next_probe(true),
            KeyCode::Char('G') => self.next_probe(false),
            KeyCode::Char('d') => {
                self.diagram = !self.diagram;
                self.trace_preview(false);
            }
            KeyCode::Char('c') => self.toggle_pin(),
            KeyCode::Char('v') => self.next_view(),
            KeyCode::Char('w') => self.go_to_worst(),
            KeyCode::Char('N') => self.select_next_ray(1),
            KeyCode::Char('P') => self.select_next_ray(-1),
            KeyCode::Char('F') => {
                self.trace_tree(None);
                self.state.tracing_all = true;
                let (x, y) = self.state.cursor;
                self.state.say(format!(
                    "tracing all of pixel {x},{y}, without a budget (move the cursor to stop)"
                ));
            }
            _ => {}
        }
    }

    /// The number keys: 1 preview, 2 tree, 3 details, 4 steps, 5 lesson, 6 comparison.
    fn jump_to(&mut self, digit: char) {
        let details_apart = self.details_apart();
        let (focus, tab) = match digit {
            '1' => (Focus::Preview, None),
            '2' => (Focus::Tree, None),
            '3' if details_apart => (Focus::Details, None),
            '3' => (Focus::Tabs, Some(Tab::Details)),
            '4' => (Focus::Tabs, Some(Tab::Steps)),
            '5' => (Focus::Tabs, Some(Tab::Lesson)),
            _ => (Focus::Tabs, Some(Tab::Compare)),
        };
        if let Some(tab) = tab {
            if !self.tabs().contains(&tab) {
                self.state.say(match tab {
                    Tab::Lesson => "this scene is not a lesson: it has no lesson text",
                    _ => "nothing is pinned: c pins the tree to compare it after an edit",
                });
                return;
            }
            self.show_tab(tab);
        }
        self.focus_on(focus);
    }

    /// Give `focus` the keys (zoomed in, the panel then fills the screen).
    fn focus_on(&mut self, focus: Focus) {
        self.focus = focus;
        if self.zoom {
            self.trace_preview(false);
        }
    }

    /// The next of the tabs there are.
    fn next_tab(&mut self) {
        let tabs = self.tabs();
        let at = tabs.iter().position(|&t| t == self.tab);
        let next = at.map_or(0, |i| (i + 1) % tabs.len());
        self.show_tab(tabs[next]);
    }

    /// The focused panel takes the whole screen, or gives it back.
    fn zoom_toggle(&mut self) {
        self.zoom = !self.zoom;
        self.trace_preview(false);
    }

    /// The panel under a point of the screen.
    fn panel_at(&self, at: Position) -> Option<Focus> {
        let areas = self.areas()?;
        [
            (areas.preview, Focus::Preview),
            (areas.tree, Focus::Tree),
            (areas.details, Focus::Details),
            (areas.tabs, Focus::Tabs),
        ]
        .into_iter()
        .find(|(area, _)| area.contains(at))
        .map(|(_, focus)| focus)
    }

    /// A click focuses the panel under it and hands it the click.
    pub(super) fn on_click(&mut self, at: Position) {
        let Some(areas) = self.areas() else { return };
        let Some(focus) = self.panel_at(at) else {
            return;
        };
        self.focus = focus;
        let ctx = context(&self.state, &self.panels, true);
        let handled = match focus {
            Focus::Preview if self.diagram => self.panels.diagram.on_click(at, areas.preview, &ctx),
            Focus::Preview => self.panels.preview.on_click(at, areas.preview, &ctx),
            Focus::Tree => self.panels.tree.on_click(at, areas.tree, &ctx),
            Focus::Details | Focus::Tabs => Handled::No,
        };
        if let Handled::Do(action) = handled {
            self.act(action);
        }
    }

    /// The wheel scrolls what it is over, as its arrow keys would (it zooms the diagram);
    /// the focus stays where it is.
    pub(super) fn on_wheel(&mut self, at: Position, down: bool) {
        let Some(panel) = self.panel_at(at) else {
            return;
        };
        let code = match (panel, self.diagram, down) {
            (Focus::Preview, false, _) => return,
            (Focus::Preview, true, true) => KeyCode::Char('-'),
            (Focus::Preview, true, false) => KeyCode::Char('+'),
            (_, _, true) => KeyCode::Down,
            (_, _, false) => KeyCode::Up,
        };
        let key = KeyEvent::new(code, KeyModifiers::NONE);
        if let Handled::Do(action) = self.focused_key(panel, key) {
            self.act(action);
        }
    }

    /// Do what a panel asks: pick a pixel, select a ray, go to a step.
    pub fn act(&mut self, action: Action) {
        match action {
            // The user moves on: the last message was about the pixel left.
            Action::Pick(x, y) => {
                self.state.message = None;
                self.pick(x, y);
            }
            Action::SelectRay(node) => {
                if let Some(recording) = &self.state.recording {
                    self.panels.tree.view.reveal(&recording.tree, node);
                    self.follow_selection();
                }
            }
            Action::SelectRow(path) => {
                self.panels.tree.view.select(path);
                self.follow_selection();
            }
            // The edit panel's steps of a value.
            Action::Edit(edit) => self.edit(edit, true),
            Action::Prompt(text) => self.prompt(&text),
            Action::Focus(focus) => self.focus_on(focus),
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

    /// A row selected: its ray's steps start, unless the step shown is one of its own;
    /// its details are read from their top.
    fn follow_selection(&mut self) {
        let Some(recording) = &self.state.recording else {
            return;
        };
        let node = self.panels.tree.view.selected(&recording.tree);
        let steps = &recording.steps;
        let shown = steps.get(self.panels.steps.step).map(|s| s.node);
        if shown != Some(node)
            && let Some(first) = steps.iter().position(|s| s.node == node)
        {
            self.panels.steps.step = first;
        }
        self.scroll_details_up();
    }

    /// Select the next ray begun after the step shown (`by` > 0), or the ray before the
    /// selected one.
    fn select_next_ray(&mut self, by: isize) {
        let Some(recording) = &self.state.recording else {
            return;
        };
        let count = recording.tree.nodes().len();
        let at = self.panels.selected(&self.state);
        // A distributed light's row comes before its first ray, the ray its id is.
        let group = LightGroup::at(&recording.tree, &self.panels.selected_row(&self.state));
        let by = if group.is_some() && by > 0 {
            by - 1
        } else {
            by
        };
        // The next ray is the first to begin after the step shown, so that the
        // step-through only goes on: past the steps of a ray's children (its colour
        // returned), the ray after it by number began long before.
        let now = self.panels.steps.step;
        let begins_later = |node: &usize| {
            let first = recording.steps.iter().position(|s| s.node == *node);
            first.is_some_and(|first| first > now)
        };
        let to = match by {
            1.. => (at + 1..count).find(begins_later).unwrap_or(at),
            _ => at.saturating_add_signed(by).min(count.saturating_sub(1)),
        };
        self.act(Action::SelectRay(to));
    }
}
