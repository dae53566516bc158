//! The details panel: every number of the selected ray, with its formula.

use super::scroll::{self, Scroll};
use crate::app::tui::component::{Component, Context, Handled, Hint, panel};
use crate::tree::node_details;
use ratatui::buffer::Buffer;
use ratatui::crossterm::event::KeyEvent;
use ratatui::layout::Rect;
use ratatui::text::Line;
use ratatui::widgets::{Paragraph, Widget, Wrap};

/// The details panel's view state.
#[derive(Clone, Debug, Default)]
pub struct DetailsPanel {
    /// How far the details are scrolled.
    pub scroll: Scroll,
}

impl Component for DetailsPanel {
    fn draw(&self, ctx: &Context, area: Rect, buf: &mut Buffer) {
        let tree = &ctx.state.recording.tree;
        let Some(node) = tree.node(ctx.selected) else {
            return;
        };
        let title = format!(" Details of [{}] {} ray ", node.id, node.kind.name());
        let lines: Vec<Line> = node_details(tree, node)
            .into_iter()
            .map(Line::from)
            .collect();
        Paragraph::new(lines)
            .block(panel(title, ctx.focused))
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
