//! The ray tree panel: the picked pixel's rays, one line each, expanded and collapsed.

use crate::app::tui::component::{Action, Component, Context, Handled, Hint, panel};
use crate::app::tui::layout::inner;
use crate::app::tui::state::State;
use crate::app::tui::theme;
use crate::app::tui::tree_list::{Row, TreeView};
use crate::tree::{RayTree, node_summary};
use ratatui::buffer::Buffer;
use ratatui::crossterm::event::{KeyCode, KeyEvent};
use ratatui::layout::{Position, Rect};
use ratatui::text::Line;
use ratatui::widgets::{Paragraph, Widget};

/// The tree panel's view state: which rays are expanded and which is selected.
#[derive(Clone, Debug, Default)]
pub struct TreePanel {
    /// The expansion and selection.
    pub view: TreeView,
}

/// The rows that fit in `height` lines, scrolled so that the selected one shows.
fn visible(view: &TreeView, tree: &RayTree, height: u16) -> Vec<Row> {
    let rows = view.rows(tree);
    let chosen = view.selected(tree);
    let selected = rows.iter().position(|r| r.id == chosen).unwrap_or(0);
    let height = usize::from(height);
    let first = selected.saturating_sub(height.saturating_sub(1));
    rows.into_iter().skip(first).take(height).collect()
}

/// The panel's keys.
const HINTS: &[Hint] = &[
    Hint::new(
        "↑↓",
        "select",
        "select a ray (also j k; a click selects too)",
    ),
    Hint::new("⏎", "expand", "expand or collapse the ray (also Space)"),
    Hint::new(
        "→ ←",
        "open/up",
        "expand; collapse, or go to the parent (also l h)",
    ),
    Hint::new(
        "* -",
        "all/none",
        "expand every ray / collapse to the primary ray",
    ),
];

impl Component for TreePanel {
    fn draw(&self, ctx: &Context, area: Rect, buf: &mut Buffer) {
        let state = ctx.state;
        let Some(tree) = state.recording.as_ref().map(|r| &r.tree) else {
            let (x, y) = state.cursor;
            let block = panel(format!(" Ray tree of pixel {x},{y} "), ctx.focused);
            let inside = block.inner(area);
            block.render(area, buf);
            Paragraph::new(tracing(state)).render(inside, buf);
            return;
        };
        let [x, y] = tree.pixel;
        let mut title = format!(" Ray tree of pixel {x},{y} ");
        if state.tree_job.is_some() {
            title += &format!("({}) ", tracing(state));
        } else if tree.unfinished {
            title += "(cut by the work budget; F: all) ";
        }
        let block = panel(title, ctx.focused);
        let inside = block.inner(area);
        block.render(area, buf);
        let lines: Vec<Line> = visible(&self.view, tree, inside.height)
            .iter()
            .filter_map(|row| {
                let node = tree.node(row.id)?;
                let marker = match (row.has_children, row.expanded) {
                    (false, _) => "  ",
                    (true, true) => "▾ ",
                    (true, false) => "▸ ",
                };
                let text = format!(
                    "{}{marker}[{}] {}",
                    "  ".repeat(row.level),
                    node.id,
                    node_summary(tree, node)
                );
                let style = if row.id == ctx.selected {
                    theme::SELECTED
                } else {
                    theme::ray_kind(node.kind)
                };
                Some(Line::styled(text, style))
            })
            .collect();
        Paragraph::new(lines).render(inside, buf);
    }

    fn hints(&self) -> &'static [Hint] {
        HINTS
    }

    fn on_key(&mut self, key: KeyEvent, ctx: &Context) -> Handled {
        let Some(tree) = ctx.state.recording.as_ref().map(|r| &r.tree) else {
            return Handled::No;
        };
        let selected = ctx.selected;
        // Moving the selection is the app's to do: the steps follow the ray.
        let select = |id| Handled::Do(Action::SelectRay(id));
        match key.code {
            KeyCode::Up | KeyCode::Char('k') => return select(self.view.moved_by(tree, -1)),
            KeyCode::Down | KeyCode::Char('j') => return select(self.view.moved_by(tree, 1)),
            KeyCode::Enter | KeyCode::Char(' ') => self.view.toggle(tree, selected),
            KeyCode::Right | KeyCode::Char('l') => self.view.expand(tree, selected),
            KeyCode::Left | KeyCode::Char('h') => {
                if self.view.is_expanded(tree, selected) {
                    self.view.collapse(tree, selected);
                } else if let Some(parent) = TreeView::parent_of(tree, selected) {
                    return select(parent);
                }
            }
            KeyCode::Char('*') => self.view.expand_all(tree),
            KeyCode::Char('-') => {
                self.view.collapse_all();
                return select(tree.root.id);
            }
            _ => return Handled::No,
        }
        Handled::Yes
    }

    /// A click selects the row under it; a click on the selected row expands or
    /// collapses it.
    fn on_click(&mut self, at: Position, area: Rect, ctx: &Context) -> Handled {
        let inside = inner(area);
        if !inside.contains(at) {
            return Handled::No;
        }
        let Some(recording) = &ctx.state.recording else {
            return Handled::No;
        };
        let rows = visible(&self.view, &recording.tree, inside.height);
        let Some(row) = rows.get(usize::from(at.y - inside.y)) else {
            return Handled::No;
        };
        if row.id == ctx.selected {
            self.view.toggle(&recording.tree, row.id);
            Handled::Yes
        } else {
            Handled::Do(Action::SelectRay(row.id))
        }
    }
}

/// What the tree job is doing: "tracing pixel 12,40…", with the rays so far once many.
fn tracing(state: &State) -> String {
    let (x, y) = state.cursor;
    match state.tree_job {
        Some((_, rays)) if rays > 0 => format!("tracing pixel {x},{y}: {rays} rays…"),
        _ => format!("tracing pixel {x},{y}…"),
    }
}
