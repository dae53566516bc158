//! What opens over the panels: the help or the recent messages. It scrolls; any other key
//! closes it.

use super::help;
use super::scroll::Scroll;
use crate::app::tui::component::{Hint, frame};
use crate::app::tui::state::State;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::Line;
use ratatui::widgets::{Clear, Paragraph, Widget, Wrap};

/// An overlay.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Overlay {
    /// Every key, panel by panel.
    Help,
    /// The recent messages and reload errors.
    Messages,
}

/// Draw `overlay` over `area`, scrolled by `scroll`; the help lists `sections`.
pub fn draw(
    overlay: Overlay,
    scroll: Scroll,
    sections: &[(&str, &[Hint])],
    state: &State,
    area: Rect,
    buf: &mut Buffer,
) {
    let width = area.width.min(80);
    let (title, lines) = match overlay {
        Overlay::Help => (
            " Keys (↑↓ PgUp PgDn scroll, any other key closes) ",
            help::lines(sections, width.saturating_sub(2)),
        ),
        Overlay::Messages => {
            let mut lines: Vec<Line> = (state.log.iter())
                .flat_map(|m| m.lines().map(|l| Line::raw(l.to_string())))
                .collect();
            if lines.is_empty() {
                lines.push(Line::raw("No messages yet."));
            }
            (
                " Recent messages, oldest first (↑↓ PgUp PgDn scroll, any other key closes) ",
                lines,
            )
        }
    };
    // Wrapped lines take more rows than there are lines.
    let room = usize::from(width.saturating_sub(2)).max(1);
    let rows: usize = lines.iter().map(|l| l.width().div_ceil(room).max(1)).sum();
    let height = (rows as u16).saturating_add(2).min(area.height);
    let popup = Rect {
        x: area.x + (area.width - width) / 2,
        y: area.y + (area.height - height) / 2,
        width,
        height,
    };
    Clear.render(popup, buf);
    // Scrolled no further than the last line at the bottom; the messages start there.
    let last = (rows as u16).saturating_sub(popup.height.saturating_sub(2));
    let scroll = match overlay {
        Overlay::Help => scroll.0.min(last),
        Overlay::Messages => last.saturating_sub(scroll.0),
    };
    Paragraph::new(lines)
        .block(frame(title, true))
        .wrap(Wrap { trim: false })
        .scroll((scroll, 0))
        .render(popup, buf);
}
