//! The ray tree panel: the picked pixel's rays, one line each, expanded and collapsed.

use crate::app::palette::{brightness, ramp};
use crate::app::preview::ColorMode;
use crate::app::tui::component::{Action, Component, Context, Handled, Hint, panel};
use crate::app::tui::fit;
use crate::app::tui::kept::{KEPT, Kept};
use crate::app::tui::layout::inner;
use crate::app::tui::state::State;
use crate::app::tui::theme;
use crate::app::tui::tree_list::{LightGroup, Row, TreeView};
use crate::tree::{
    MAX_NODES, MAX_TESTS, RayPath, RayTree, light_group_summary, node_summary,
    node_summary_without_depth, ray_label,
};
use glam::DVec3;
use ratatui::buffer::Buffer;
use ratatui::crossterm::event::{KeyCode, KeyEvent};
use ratatui::layout::{Constraint, Layout, Position, Rect};
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Widget, Wrap};

/// The tree panel's view state: which rays are expanded and which is selected.
#[derive(Clone, Debug, Default)]
pub struct TreePanel {
    /// The expansion and selection.
    pub view: TreeView,
}

impl TreePanel {
    /// The rows the panel fills: its rays', its border's and room for what it says
    /// beside them (a waiting question's lines, a notice of a tree cut short, and a row
    /// for the one said while a tree is traced anew, so that picking a pixel moves no
    /// panel); all it may have until a tree is traced.
    pub fn rows_wanted(&self, state: &State) -> u16 {
        let Some(tree) = state.recording.as_ref().map(|r| &r.tree) else {
            return u16::MAX;
        };
        let question = if state.keeping().is_some() { 3 } else { 0 };
        let cut = if tree.unfinished || tree.truncated {
            2
        } else {
            0
        };
        let beside = 2 + 1 + question + cut;
        u16::try_from(self.view.rows(tree).len() + beside).unwrap_or(u16::MAX)
    }
}

/// The rows that fit in `height` lines, scrolled so that the selected one shows, with
/// how many rows are above and below them.
fn visible(view: &TreeView, tree: &RayTree, height: u16) -> (Vec<Row>, usize, usize) {
    let rows = view.rows(tree);
    let chosen = view.selected_path(tree);
    let selected = rows.iter().position(|r| r.path == chosen).unwrap_or(0);
    let height = usize::from(height);
    let first = selected.saturating_sub(height.saturating_sub(1));
    let below = rows.len().saturating_sub(first + height);
    let shown = rows.into_iter().skip(first).take(height).collect();
    (shown, first, below)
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
        "open, then go to the first child; close, or go to the parent (also l h)",
    ),
    Hint::new(
        "* -",
        "all/none",
        "expand every ray / collapse to the primary ray",
    ),
];

/// The row of a distributed light's rays: their ids and what they found together,
/// what they bring to the pixel together, and the colour they return on average (the
/// light's times their visibility).
fn light_row(tree: &RayTree, row: &Row, shares: Option<&[DVec3]>) -> (String, DVec3, DVec3) {
    let Some(group) = LightGroup::at(tree, &row.path) else {
        return (String::new(), DVec3::ZERO, DVec3::ZERO);
    };
    let share = group.rays.iter().filter_map(|s| shares?.get(s.id)).sum();
    let color = group.rays.iter().map(|r| r.color).sum::<DVec3>() / group.rays.len() as f64;
    let summary = light_group_summary(tree, group.parent, group.light);
    (format!("{} {summary}", group.ids()), share, color)
}

impl Component for TreePanel {
    fn draw(&self, ctx: &Context, area: Rect, buf: &mut Buffer) {
        let state = ctx.state;
        let Some(tree) = state.recording.as_ref().map(|r| &r.tree) else {
            let (x, y) = state.cursor;
            let block = panel(&format!(" Ray tree of pixel {x},{y} "), ctx, area);
            let inside = block.inner(area);
            block.render(area, buf);
            Paragraph::new(tracing(state)).render(inside, buf);
            return;
        };
        let [x, y] = tree.pixel;
        let block = panel(&format!(" Ray tree of pixel {x},{y} "), ctx, area);
        let inside = block.inner(area);
        block.render(area, buf);
        let (notice, inside) = split_notice(state, inside);
        if let Some((text, row)) = notice {
            Paragraph::new(text)
                .style(theme::ERROR)
                .wrap(Wrap { trim: false })
                .render(row, buf);
        }
        let shares = &state.recording.as_ref().map(|r| &r.shares);
        let pixel = tree.root.color.element_sum();
        // While a question waits: the rays traced after its answer, when some are left
        // out, and what the blanked columns are, so that they do not read as a fault;
        // wrapped under the rows rather than cut at a narrow panel's edge, their rows
        // taken from the tree's.
        let narrow = inside.width < NARROW;
        let keeping = state.keeping().is_some();
        let said = |text: String| -> Vec<Line> {
            let room = usize::from(inside.width).saturating_sub(3);
            (fit::hang(&text, room).into_iter())
                .map(|l| Line::styled(format!("   {l}"), theme::TITLE))
                .collect()
        };
        let columns = if narrow {
            "▒▒ colours"
        } else {
            "▒▒ colours, ▒▒▒▒ shares"
        };
        let (after_it, columns) = if keeping {
            (
                said(format!("{KEPT}: rays traced after it")),
                said(format!("{columns}: kept until you predict")),
            )
        } else {
            (Vec::new(), Vec::new())
        };
        let taken = (after_it.len() + columns.len()) as u16;
        let (rows, above, below) = visible(&self.view, tree, inside.height.saturating_sub(taken));
        // Rows out of sight are counted on the bottom border.
        let mut out_of_sight = Vec::new();
        if above > 0 {
            out_of_sight.push(format!("↑ {above} above"));
        }
        if below > 0 {
            out_of_sight.push(format!("↓ {below} below"));
        }
        if !out_of_sight.is_empty() {
            let text = format!(" {} ", out_of_sight.join(" · "));
            let width = fit::width(&text) as u16;
            if width + 4 <= area.width {
                Line::styled(text, theme::TITLE).render(
                    Rect::new(area.right() - width - 2, area.bottom() - 1, width, 1),
                    buf,
                );
            }
        }
        // While a question waits, the rays traced after its answer are left out (that
        // its ray has children would say it hit), a line in their place.
        let mut left_out = false;
        let mut lines: Vec<Line> = rows
            .iter()
            .filter_map(|row| {
                let node = tree.node(row.id)?;
                let group = LightGroup::at(tree, &row.path).filter(|_| row.group);
                // A distributed light's row is kept as much as any of its rays.
                let kept: Vec<Kept> = match &group {
                    Some(group) => group.rays.iter().map(|r| state.kept(r.id)).collect(),
                    None => vec![state.kept(row.id)],
                };
                if kept.iter().all(|k| *k == Kept::All) {
                    left_out = true;
                    return None;
                }
                let marker = match (row.has_children, row.expanded) {
                    (false, _) => "  ",
                    (true, true) => "▾ ",
                    (true, false) => "▸ ",
                };
                let share = shares
                    .and_then(|s| s.get(row.id))
                    .copied()
                    .unwrap_or_default();
                let (summary, share, color) = if kept.iter().any(|k| k.row()) {
                    // The ray's kind, depth and light, not what it met.
                    let label = match &group {
                        Some(g) => format!(
                            "{} shadow d{} → {}",
                            g.ids(),
                            node.depth,
                            tree.light_name(g.light)
                        ),
                        None => format!("[{}] {}", node.id, ray_label(tree, node)),
                    };
                    (format!("{label}: ▒▒▒"), DVec3::ZERO, DVec3::ZERO)
                } else if row.group {
                    light_row(tree, row, shares.map(Vec::as_slice))
                } else {
                    // A narrow panel leaves out the depth, which the row's indent shows.
                    let summary = if narrow {
                        node_summary_without_depth(tree, node)
                    } else {
                        node_summary(tree, node)
                    };
                    (format!("[{}] {summary}", node.id), share, node.color)
                };
                // A narrow panel (80 columns and fewer) keeps its room for what the ray
                // met, and leaves the share to the wider screen (and the colour's swatch).
                let color_kept = kept.iter().any(|k| k.color());
                let share = if narrow {
                    String::new()
                } else if state.keeping().is_some() {
                    // A share is of the pixel's colour, which is computed last.
                    "▒▒▒▒ ".to_string()
                } else {
                    format!("{} ", percent(share.element_sum(), pixel))
                };
                let text = format!(" {share}{}{marker}{summary}", "  ".repeat(row.level));
                let style = if row.path == ctx.selected_row {
                    theme::SELECTED
                } else {
                    theme::ray_kind(node.kind)
                };
                // The colour the ray returns; without colour, its brightness.
                let rgb = state.scene.settings.tone.to_rgb8(color);
                let swatch = if color_kept {
                    Span::raw("▒▒")
                } else if state.color_mode == ColorMode::Plain {
                    Span::raw(ramp(brightness(rgb)).to_string().repeat(2))
                } else {
                    Span::styled("██", Style::new().fg(theme::rgb(state.color_mode, rgb)))
                };
                let room = usize::from(inside.width).saturating_sub(2);
                let text = state.hidden(&text);
                Some(Line::from(vec![
                    swatch,
                    Span::styled(fit::clip(&text, room).into_owned(), style),
                ]))
            })
            .collect();
        if left_out {
            lines.extend(after_it);
        }
        lines.extend(columns);
        Paragraph::new(lines).render(inside, buf);
    }

    fn hints(&self) -> &'static [Hint] {
        HINTS
    }

    fn on_key(&mut self, key: KeyEvent, ctx: &Context) -> Handled {
        let Some(tree) = ctx.state.recording.as_ref().map(|r| &r.tree) else {
            return Handled::No;
        };
        let selected = &ctx.selected_row;
        // Moving the selection is the app's to do: the steps follow the ray.
        let select = |path| Handled::Do(Action::SelectRow(path));
        match key.code {
            KeyCode::Up | KeyCode::Char('k') => return select(self.view.moved_by(tree, -1)),
            KeyCode::Down | KeyCode::Char('j') => return select(self.view.moved_by(tree, 1)),
            KeyCode::Enter | KeyCode::Char(' ') => self.view.toggle(selected),
            // Right opens a row; on an open one it goes to its first child.
            KeyCode::Right | KeyCode::Char('l') => {
                if self.view.is_expanded(selected)
                    && let Some(child) = self.view.first_shown_child(tree, selected)
                {
                    return select(child);
                }
                self.view.expand(selected);
            }
            KeyCode::Left | KeyCode::Char('h') => {
                if self.view.is_expanded(selected) {
                    self.view.collapse(selected);
                } else if let Some(parent) = self.view.parent_row(tree, selected) {
                    return select(parent);
                }
            }
            KeyCode::Char('*') => self.view.expand_all(tree),
            KeyCode::Char('-') => {
                self.view.collapse_all();
                return select(RayPath::default());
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
        let (_, inside) = split_notice(ctx.state, inside);
        if !inside.contains(at) {
            return Handled::No;
        }
        let (rows, _, _) = visible(&self.view, &recording.tree, inside.height);
        let Some(row) = rows.get(usize::from(at.y - inside.y)) else {
            return Handled::No;
        };
        if row.path == ctx.selected_row {
            self.view.toggle(&row.path);
            Handled::Yes
        } else {
            Handled::Do(Action::SelectRow(row.path.clone()))
        }
    }
}

/// What the panel says above the rows, while a tree is traced anew, when the budget cut
/// it or when it lists only its first rays, and where: the rows below it.
fn split_notice(state: &State, inside: Rect) -> (Option<(String, Rect)>, Rect) {
    let tree = state.recording.as_ref().map(|r| &r.tree);
    let text = if state.tree_job.is_some() {
        tracing(state)
    } else if tree.is_some_and(|t| t.unfinished) {
        "cut by the work budget: F traces all of it".to_string()
    } else if tree.is_some_and(|t| t.truncated) {
        format!(
            "only the first {MAX_NODES} rays (and {MAX_TESTS} object tests) are listed: the rest were traced, and are in the colour"
        )
    } else {
        return (None, inside);
    };
    let rows =
        (fit::width(&text).div_ceil(usize::from(inside.width.max(1))) as u16).min(inside.height);
    let [notice, rest] =
        Layout::vertical([Constraint::Length(rows), Constraint::Fill(1)]).areas(inside);
    (Some((text, notice)), rest)
}

/// The tree panel's inside width below which its rows leave out the share.
const NARROW: u16 = 40;

/// A ray's share of the pixel, as the tree shows it: `100%`, ` 42%`, ` <1%`, or blank
/// for a black pixel (whose every share is nothing).
fn percent(share: f64, pixel: f64) -> String {
    if pixel <= 0.0 {
        return "    ".to_string();
    }
    let percent = share / pixel * 100.0;
    if share > 0.0 && percent < 0.5 {
        " <1%".to_string()
    } else {
        format!("{percent:>3.0}%")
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
