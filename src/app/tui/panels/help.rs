//! The help overlay: every key the inspector takes, panel by panel, from the same hints
//! the key bar shows.

use super::scroll::Scroll;
use crate::app::tui::component::{Hint, panel};
use crate::app::tui::theme;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Clear, Paragraph, Widget, Wrap};

/// Draw the help over `area`, scrolled by `scroll`: a section for each group of keys.
pub fn draw(sections: &[(&str, &[Hint])], scroll: Scroll, area: Rect, buf: &mut Buffer) {
    let mut lines: Vec<Line> = Vec::new();
    for (title, hints) in sections {
        lines.push(Line::styled(format!("{title}:"), theme::TITLE));
        for hint in hints.iter() {
            lines.push(Line::from(vec![
                Span::styled(format!("{:>12}  ", hint.keys), theme::TITLE),
                Span::raw(hint.long),
            ]));
        }
    }
    lines.push(Line::raw(""));
    lines.push(Line::raw(
        "The scene file is reloaded when it changes on disk.",
    ));
    let width = area.width.min(72);
    let height = (lines.len() as u16 + 2).min(area.height);
    let popup = Rect {
        x: area.x + (area.width - width) / 2,
        y: area.y + (area.height - height) / 2,
        width,
        height,
    };
    Clear.render(popup, buf);
    // Scrolled no further than the last line at the bottom.
    let last = (lines.len() as u16).saturating_sub(popup.height.saturating_sub(2));
    Paragraph::new(lines)
        .block(panel(
            " Keys (↑↓ PgUp PgDn scroll, any other key closes) ",
            true,
        ))
        .wrap(Wrap { trim: false })
        .scroll((scroll.0.min(last), 0))
        .render(popup, buf);
}
