//! The comparison panel: the pinned tree against the current one.

use super::scroll::{self, Scroll};
use crate::app::tui::component::{Component, Context, Handled, Hint, panel};
use ratatui::buffer::Buffer;
use ratatui::crossterm::event::KeyEvent;
use ratatui::layout::Rect;
use ratatui::text::Line;
use ratatui::widgets::{Paragraph, Widget, Wrap};

/// The comparison panel's view state.
#[derive(Clone, Debug, Default)]
pub struct ComparePanel {
    /// How far the comparison is scrolled.
    pub scroll: Scroll,
}

impl Component for ComparePanel {
    fn draw(&self, ctx: &Context, area: Rect, buf: &mut Buffer) {
        let Some(text) = &ctx.state.comparison else {
            return;
        };
        let lines: Vec<Line> = text.lines().map(Line::raw).collect();
        Paragraph::new(lines)
            .block(panel(
                " Pinned tree against now (P: unpin, t: back) ",
                ctx.focused,
            ))
            .wrap(Wrap { trim: false })
            .scroll((self.scroll.0, 0))
            .render(area, buf);
    }

    fn hints(&self) -> &'static [Hint] {
        scroll::HINTS
    }

    fn on_key(&mut self, key: KeyEvent, _ctx: &Context) -> Handled {
        self.scroll.on_key(key)
    }
}
