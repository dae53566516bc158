//! The whole screen, drawn from the app's state as it is: the panels in their areas, the
//! status line, the key bar (the focused panel's keys first, so it is always true) and
//! the overlays.

use super::component::{Component, Context, Hint};
use super::focus::{Focus, Tab};
use super::layout::{Areas, Arrangement, MIN_HEIGHT, MIN_WIDTH};
use super::panels::overlay::{self, Overlay};
use super::panels::scroll::Scroll;
use super::panels::{Panels, preview, status};
use super::state::State;
use super::theme;
use crate::app::edit::COMMANDS;
use crate::app::preview::ColorMode;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Widget, Wrap};

/// The keys that work whatever has the focus.
const GLOBAL: &[Hint] = &[
    Hint::new("Tab", "panel", "next panel (Shift+Tab: previous)"),
    Hint::new("n p", "step", "step forward / back through the computation"),
    Hint::new(
        "N P",
        "ray",
        "the next ray begun after the step shown / the previous ray",
    ),
    Hint::new("Home End", "first/last", "the first / last step"),
    Hint::new(
        "1-7",
        "panel",
        "preview, tree, details, steps, lesson, comparison, edit",
    ),
    Hint::new(
        "t",
        "tab",
        "the next tab: steps, lesson, details, comparison, edit",
    ),
    Hint::new(
        "z",
        "enlarge",
        "the focused panel on the whole screen, and back (also Esc)",
    ),
    Hint::new(
        "g G",
        "probe",
        "jump to the lesson's next / previous probe pixel",
    ),
    Hint::new(
        "Q",
        "quiz",
        "the lesson's questions: type a prediction of the hidden number and Enter, or ? and Enter for the answer; Q again: the next",
    ),
    Hint::new(
        ", .",
        "sample",
        "the pixel's previous / next primary ray, with anti-aliasing",
    ),
    Hint::new("[ ]", "lesson", "previous / next lesson"),
    Hint::new("d", "diagram", "ray diagram / preview"),
    Hint::new(
        "v",
        "view",
        "the preview's view: shaded, normals, depth, rays, shadows (and reference)",
    ),
    Hint::new(
        "w",
        "worst",
        "pick the pixel that differs most from the reference image",
    ),
    Hint::new(
        "c",
        "compare",
        "pin this tree: after an edit of the scene, compare (again: unpin)",
    ),
    Hint::new(
        "F",
        "full tree",
        "trace the pixel's whole tree, past the work budget",
    ),
    Hint::new(
        "r",
        "render",
        "render the full image to PNG in the background",
    ),
    Hint::new(
        ":",
        "command",
        "the command line: set, add, remove, undo, redo, write, reset (below)",
    ),
    Hint::new(
        "e",
        "edit",
        "edit what the picked pixel shows (the object, its material), a light, the settings",
    ),
    Hint::new(
        "a",
        "add",
        "put a sphere on the surface the picked pixel shows",
    ),
    Hint::new("u Ctrl-R", "undo/redo", "undo / redo the last edit"),
    Hint::new("?", "help", "this help"),
    Hint::new("m", "messages", "the recent messages and reload errors"),
    Hint::new(
        "Esc",
        "close",
        "close the zoom, or put a reload error's box away (Esc never quits)",
    ),
    Hint::new("q", "quit", "quit (also Ctrl-C)"),
];

/// The global keys the key bar has room for, after the focused panel's.
const GLOBAL_BAR: [&str; 5] = ["Tab", "n p", "z", "?", "q"];

/// What a frame shows: the app's state and panels, seen from `&App`.
pub struct Screen<'a> {
    /// The shared state.
    pub state: &'a State,
    /// The panels with their view state.
    pub panels: &'a Panels,
    /// The panel that has the keys.
    pub focus: Focus,
    /// What the tabbed panel shows.
    pub tab: Tab,
    /// The tabs there are.
    pub tabs: Vec<Tab>,
    /// What the layout depends on.
    pub arrangement: Arrangement,
    /// Whether the diagram takes the preview's place.
    pub diagram: bool,
    /// The overlay open, and how far it is scrolled.
    pub overlay: Option<(Overlay, Scroll)>,
}

impl Screen<'_> {
    /// The panel `focus` names, the tabbed one as its shown tab.
    fn component(&self, focus: Focus) -> &dyn Component {
        let panels = self.panels;
        match (focus, self.tab) {
            (Focus::Preview, _) if self.diagram => &panels.diagram,
            (Focus::Preview, _) => &panels.preview,
            (Focus::Tree, _) => &panels.tree,
            (Focus::Details, _) | (Focus::Tabs, Tab::Details) => &panels.details,
            (Focus::Tabs, Tab::Steps) => &panels.steps,
            (Focus::Tabs, Tab::Lesson) => &panels.lesson,
            (Focus::Tabs, Tab::Compare) => &panels.compare,
            (Focus::Tabs, Tab::Edit) => &panels.edit,
        }
    }
}

impl Widget for Screen<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let Some(areas) = Areas::of(area, self.arrangement) else {
            too_small(area, buf);
            return;
        };
        let at = |focus: Focus| Context {
            state: self.state,
            selected: self.panels.selected(self.state),
            selected_row: self.panels.selected_row(self.state),
            focused: self.focus == focus,
            number: match focus {
                Focus::Preview => Some('1'),
                Focus::Tree => Some('2'),
                Focus::Details => Some('3'),
                Focus::Tabs => None,
            },
        };
        for (focus, panel) in [
            (Focus::Preview, areas.preview),
            (Focus::Tree, areas.tree),
            (Focus::Details, areas.details),
            (Focus::Tabs, areas.tabs),
        ] {
            if !panel.is_empty() {
                self.component(focus).draw(&at(focus), panel, buf);
            }
        }
        if !areas.tabs.is_empty() {
            draw_tab_bar(&self.tabs, self.tab, areas.tabs, buf);
        }
        status::draw_status(self.state, areas.status, buf);
        // A status line of several rows covers the preview's bottom border: the picked
        // column's tick goes on the picture's last row in sight instead.
        let (preview, status_y) = (areas.preview, areas.status.y);
        if !self.diagram
            && status_y < preview.bottom()
            && status_y > preview.y + 1
            && let Some(x) = preview::column_tick(self.state, preview)
        {
            preview::mark_column(buf, x, status_y - 1);
        }
        // The command line, while open, takes the key bar's row.
        if let Some(line) = &self.state.command {
            status::draw_command(line, areas.keys, buf);
        } else {
            let mut bar: Vec<Hint> = self.component(self.focus).hints().to_vec();
            bar.extend(GLOBAL.iter().filter(|h| GLOBAL_BAR.contains(&h.keys)));
            status::draw_keys(&bar, areas.keys, buf);
        }
        if let Some(error) = self
            .state
            .reload_error
            .as_ref()
            .filter(|_| !self.state.reload_error_hidden)
        {
            // Across the whole width, over the bottom of the panels: it must be read whole.
            let panels = Rect {
                height: areas.status.y - area.y,
                ..area
            };
            status::draw_reload_error(error, panels, buf);
        }
        let panels = self.panels;
        if let Some((overlay, scroll)) = self.overlay {
            let commands = COMMANDS.map(|(name, long)| Hint::new(name, "", long));
            let sections: [(&str, &[Hint]); 8] = [
                ("Everywhere", GLOBAL),
                ("Preview (1)", panels.preview.hints()),
                ("Ray tree (2)", panels.tree.hints()),
                (
                    "Details, lesson, comparison (3, 5, 6)",
                    panels.details.hints(),
                ),
                ("Steps (4)", panels.steps.hints()),
                ("Ray diagram (d)", panels.diagram.hints()),
                ("Edit (e, 7)", panels.edit.hints()),
                ("Command line (:, Tab completes, ↑↓ recalls)", &commands),
            ];
            overlay::draw(overlay, scroll, &sections, self.state, area, buf);
        }
        // Without colour, what colour would mark (the selection, the current line, a
        // key) shows in reverse video, and every colour goes.
        if self.state.color_mode == ColorMode::Plain {
            for cell in buf.content.iter_mut() {
                if cell.bg != Color::Reset {
                    cell.modifier |= Modifier::REVERSED;
                }
                cell.fg = Color::Reset;
                cell.bg = Color::Reset;
            }
        }
    }
}

/// The tabs, on the right of the tabbed panel's bottom border (its top holds the shown
/// tab's title): `4 steps │ 5 lesson`, the shown one marked.
fn draw_tab_bar(tabs: &[Tab], shown: Tab, area: Rect, buf: &mut Buffer) {
    let number = |tab: Tab| match tab {
        Tab::Details => 3,
        Tab::Steps => 4,
        Tab::Lesson => 5,
        Tab::Compare => 6,
        Tab::Edit => 7,
    };
    // Named, or where the names do not fit, the others by their numbers only: each tab
    // stays on the border, and its key with it.
    let bar = |named: fn(Tab, Tab) -> bool| {
        let mut spans = Vec::new();
        for (i, &tab) in tabs.iter().enumerate() {
            if i > 0 {
                spans.push(Span::styled("│", theme::BORDER));
            }
            let text = if named(tab, shown) {
                format!(" {} {} ", number(tab), tab.name())
            } else {
                format!(" {} ", number(tab))
            };
            spans.push(if tab == shown {
                Span::styled(text, theme::SELECTED)
            } else {
                Span::styled(text, theme::BORDER)
            });
        }
        Line::from(spans)
    };
    let line = bar(|_, _| true);
    let line = if line.width() + 4 <= usize::from(area.width) {
        line
    } else {
        bar(|tab, shown| tab == shown)
    };
    let width = (line.width() as u16).min(area.width.saturating_sub(4));
    let bar = Rect {
        x: area.right().saturating_sub(width + 2),
        y: area.bottom().saturating_sub(1),
        width,
        height: 1,
    };
    line.render(bar, buf);
}

fn too_small(area: Rect, buf: &mut Buffer) {
    let text = format!(
        "The inspector needs at least {MIN_WIDTH}×{MIN_HEIGHT} cells; this terminal has {}×{}.\nMake the window larger or the font smaller. (q quits)",
        area.width, area.height
    );
    Paragraph::new(text)
        .wrap(Wrap { trim: true })
        .style(theme::ERROR)
        .render(area, buf);
}
