//! How keys and the mouse change the inspector's state (help lists the same keys).

use super::app::{App, Focus, Notes};
use super::diagram_panel::DiagramView;
use super::tree_view::TreeView;
use crate::diagram::View;
use ratatui::crossterm::event::{
    KeyCode, KeyEvent, KeyEventKind, KeyModifiers, MouseButton, MouseEvent, MouseEventKind,
};
use ratatui::layout::Rect;

/// How far Shift moves the cursor.
const BIG_STEP: u32 = 10;

impl App {
    pub fn on_key(&mut self, key: KeyEvent) {
        if key.kind == KeyEventKind::Release {
            return;
        }
        let shift = key.modifiers.contains(KeyModifiers::SHIFT);
        if self.help {
            // Any key closes help; q still quits.
            self.help = false;
            if key.code == KeyCode::Char('q') {
                self.quit = true;
            }
            return;
        }
        match key.code {
            KeyCode::Char('q') | KeyCode::Esc => self.quit = true,
            KeyCode::Char('c') if key.modifiers.contains(KeyModifiers::CONTROL) => self.quit = true,
            KeyCode::Char('?') => self.help = true,
            KeyCode::Tab => self.focus = self.focus.next(),
            KeyCode::BackTab => self.focus = self.focus.previous(),
            KeyCode::Char('n') => self.go_to_step(self.step + 1),
            KeyCode::Char('p') => self.go_to_step(self.step.saturating_sub(1)),
            KeyCode::Home => self.go_to_step(0),
            KeyCode::End => self.go_to_step(usize::MAX),
            KeyCode::Char('r') => self.start_render(),
            KeyCode::Char('[') => self.change_lesson(-1),
            KeyCode::Char(']') => self.change_lesson(1),
            KeyCode::Char('g') => self.next_probe(),
            KeyCode::Char('d') => self.show_diagram = !self.show_diagram,
            KeyCode::Char('P') => self.toggle_pin(),
            KeyCode::Char('t') => {
                self.notes = match self.notes {
                    Notes::Details if self.scene.lesson.is_some() => Notes::Lesson,
                    _ => Notes::Details,
                };
                self.details_scroll = 0;
            }
            _ => match self.focus {
                Focus::Preview if self.show_diagram => self.diagram_key(key.code),
                Focus::Preview => self.preview_key(key.code, shift),
                Focus::Tree => self.tree_key(key.code),
                Focus::Steps => self.steps_key(key.code),
                Focus::Details => self.details_key(key.code),
            },
        }
    }

    fn preview_key(&mut self, code: KeyCode, shift: bool) {
        let step = |big: bool| if big || shift { i64::from(BIG_STEP) } else { 1 };
        match code {
            KeyCode::Left | KeyCode::Char('h') => self.move_cursor(-step(false), 0),
            KeyCode::Right | KeyCode::Char('l') => self.move_cursor(step(false), 0),
            KeyCode::Up | KeyCode::Char('k') => self.move_cursor(0, -step(false)),
            KeyCode::Down | KeyCode::Char('j') => self.move_cursor(0, step(false)),
            KeyCode::Char('H') => self.move_cursor(-step(true), 0),
            KeyCode::Char('L') => self.move_cursor(step(true), 0),
            KeyCode::Char('K') => self.move_cursor(0, -step(true)),
            KeyCode::Char('J') => self.move_cursor(0, step(true)),
            _ => {}
        }
    }

    fn diagram_key(&mut self, code: KeyCode) {
        let d = &mut self.diagram;
        let step = 0.1 / d.zoom;
        match code {
            KeyCode::Left | KeyCode::Char('h') => d.pan.x -= step,
            KeyCode::Right | KeyCode::Char('l') => d.pan.x += step,
            KeyCode::Up | KeyCode::Char('k') => d.pan.y += step,
            KeyCode::Down | KeyCode::Char('j') => d.pan.y -= step,
            KeyCode::Char('+') | KeyCode::Char('=') => d.zoom *= 1.25,
            KeyCode::Char('-') => d.zoom = (d.zoom / 1.25).max(0.05),
            KeyCode::Char('0') => {
                *d = DiagramView {
                    view: d.view,
                    ..DiagramView::default()
                }
            }
            KeyCode::Char('v') => {
                d.view = match d.view {
                    View::Side => View::Top,
                    View::Top => View::Side,
                }
            }
            _ => {}
        }
    }

    fn tree_key(&mut self, code: KeyCode) {
        let tree = &self.recording.tree;
        let selected = self.tree_view.selected;
        match code {
            KeyCode::Up | KeyCode::Char('k') => self.tree_view.move_by(tree, -1),
            KeyCode::Down | KeyCode::Char('j') => self.tree_view.move_by(tree, 1),
            KeyCode::Enter | KeyCode::Char(' ') => self.tree_view.toggle(selected),
            KeyCode::Right | KeyCode::Char('l') => self.tree_view.expand(selected),
            KeyCode::Left | KeyCode::Char('h') => {
                if self.tree_view.is_expanded(selected) {
                    self.tree_view.collapse(selected);
                } else if let Some(parent) = TreeView::parent_of(tree, selected) {
                    self.tree_view.selected = parent;
                }
            }
            _ => return,
        }
        self.details_scroll = 0;
    }

    fn steps_key(&mut self, code: KeyCode) {
        match code {
            KeyCode::Right | KeyCode::Char('l') | KeyCode::Down | KeyCode::Char('j') => {
                self.go_to_step(self.step + 1)
            }
            KeyCode::Left | KeyCode::Char('h') | KeyCode::Up | KeyCode::Char('k') => {
                self.go_to_step(self.step.saturating_sub(1))
            }
            _ => {}
        }
    }

    fn details_key(&mut self, code: KeyCode) {
        match code {
            KeyCode::Up | KeyCode::Char('k') => {
                self.details_scroll = self.details_scroll.saturating_sub(1)
            }
            KeyCode::Down | KeyCode::Char('j') => {
                self.details_scroll = self.details_scroll.saturating_add(1)
            }
            KeyCode::PageUp => self.details_scroll = self.details_scroll.saturating_sub(10),
            KeyCode::PageDown => self.details_scroll = self.details_scroll.saturating_add(10),
            _ => {}
        }
    }

    /// A click on the preview picks the pixel under it; clicking the same cell again
    /// picks its other half (a cell holds two pixels, top and bottom).
    pub fn on_mouse(&mut self, mouse: MouseEvent, preview_inner: Rect) {
        if mouse.kind != MouseEventKind::Down(MouseButton::Left) {
            return;
        }
        if self.show_diagram {
            // In the diagram a click selects the ray under it.
            if let Some(node) = self.ray_at(preview_inner, mouse.column, mouse.row) {
                self.tree_view.reveal(&self.recording.tree, node);
                self.focus = Focus::Preview;
                self.details_scroll = 0;
            }
            return;
        }
        let Some(pixels) = self.preview.as_ref() else {
            return;
        };
        let (col, row) = (mouse.column, mouse.row);
        if col < preview_inner.x || row < preview_inner.y {
            return;
        }
        let (px, cell_y) = (
            u32::from(col - preview_inner.x),
            u32::from(row - preview_inner.y),
        );
        if px >= pixels.width || cell_y * 2 >= pixels.height {
            return;
        }
        let (_, current) = self.cursor_in_preview(pixels);
        let half = if self.last_click == Some((col, row)) && current == cell_y * 2 {
            1
        } else {
            0
        };
        let py = (cell_y * 2 + half).min(pixels.height - 1);
        let (x, y) = self.full_res_of(pixels, px, py);
        self.focus = Focus::Preview;
        self.last_click = Some((col, row));
        self.pick(x, y);
    }
}
