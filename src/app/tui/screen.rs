//! The whole screen, drawn from the app's state as it is: the panels in their areas, the
//! status line, the key bar (the focused panel's keys first, so it is always true) and
//! the overlays.

use super::component::{Component, Context, Hint};
use super::focus::Focus;
use super::layout::{Areas, MIN_HEIGHT, MIN_WIDTH};
use super::panels::scroll::Scroll;
use super::panels::{Panels, help, status};
use super::state::State;
use super::theme;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::widgets::{Paragraph, Widget, Wrap};

/// The keys that work whatever has the focus.
const GLOBAL: &[Hint] = &[
    Hint::new("Tab", "panel", "next panel (Shift+Tab: previous)"),
    Hint::new("n p", "step", "step forward / back through the computation"),
    Hint::new(
        "N P",
        "ray",
        "select the next / previous ray, in the order traced",
    ),
    Hint::new("Home End", "first/last", "the first / last step"),
    Hint::new("t", "notes", "lesson text / details of the selected ray"),
    Hint::new("g", "probe", "jump to the lesson's next probe pixel"),
    Hint::new("[ ]", "lesson", "previous / next lesson"),
    Hint::new("d", "diagram", "ray diagram / preview"),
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
    Hint::new("?", "help", "this help"),
    Hint::new("q Esc", "quit", "quit"),
];

/// The global keys the key bar has room for, after the focused panel's.
const GLOBAL_BAR: [&str; 4] = ["Tab", "n p", "?", "q Esc"];

/// What a frame shows: the app's state and panels, seen from `&App`.
pub struct Screen<'a> {
    /// The shared state.
    pub state: &'a State,
    /// The panels with their view state.
    pub panels: &'a Panels,
    /// The panel that has the keys.
    pub focus: Focus,
    /// Whether the diagram takes the preview's place.
    pub diagram: bool,
    /// The help, when open, and how far it is scrolled.
    pub help: Option<Scroll>,
}

impl Screen<'_> {
    /// The focused panel's keys.
    fn focused_hints(&self) -> &'static [Hint] {
        let panels = self.panels;
        match self.focus {
            Focus::Preview if self.diagram => panels.diagram.hints(),
            Focus::Preview => panels.preview.hints(),
            Focus::Tree => panels.tree.hints(),
            Focus::Notes => panels.notes.hints(),
            Focus::Steps => panels.steps.hints(),
        }
    }
}

impl Widget for Screen<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let Some(areas) = Areas::of(area) else {
            too_small(area, buf);
            return;
        };
        let at = |focus: Focus| Context {
            state: self.state,
            selected: self.panels.selected(self.state),
            focused: self.focus == focus,
        };
        let panels = self.panels;
        if self.diagram {
            panels.diagram.draw(&at(Focus::Preview), areas.preview, buf);
        } else {
            panels.preview.draw(&at(Focus::Preview), areas.preview, buf);
        }
        panels.tree.draw(&at(Focus::Tree), areas.tree, buf);
        panels.notes.draw(&at(Focus::Notes), areas.notes, buf);
        panels.steps.draw(&at(Focus::Steps), areas.steps, buf);
        status::draw_status(self.state, areas.status, buf);
        let mut bar: Vec<Hint> = self.focused_hints().to_vec();
        bar.extend(GLOBAL.iter().filter(|h| GLOBAL_BAR.contains(&h.keys)));
        status::draw_keys(&bar, areas.keys, buf);
        if let Some(error) = &self.state.reload_error {
            status::draw_reload_error(error, areas.notes.union(areas.steps), buf);
        }
        if let Some(scroll) = self.help {
            let sections: [(&str, &[Hint]); 6] = [
                ("Everywhere", GLOBAL),
                ("Preview", panels.preview.hints()),
                ("Ray tree", panels.tree.hints()),
                ("Lesson, details, comparison", panels.notes.hints()),
                ("Steps", panels.steps.hints()),
                ("Ray diagram (d)", panels.diagram.hints()),
            ];
            help::draw(&sections, scroll, area, buf);
        }
    }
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
