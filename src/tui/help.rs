//! The key bar and the help popup: every key the inspector takes, in one table.

use super::theme;
use super::view::panel;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Clear, Paragraph, Widget, Wrap};

/// Keys and what they do: the key bar shows the first few, help shows all.
const KEYS: [(&str, &str); 18] = [
    ("←↑↓→ hjkl", "move the pixel (Shift: by 10) / select / step"),
    ("click", "pick a pixel (again: the cell's other half)"),
    ("Tab", "next panel (Shift+Tab: previous)"),
    ("Enter Space", "expand or collapse the ray"),
    ("n p", "step forward / back through the computation"),
    ("Home End", "first / last step"),
    ("r", "render the full image to PNG in the background"),
    ("t", "lesson text / details of the selected ray"),
    ("P", "pin this tree: after an edit of the scene, compare"),
    (
        "d",
        "ray diagram / preview (in the diagram: arrows, + - 0, v)",
    ),
    ("click", "in the diagram: select the ray under the pointer"),
    ("g", "jump to the lesson's next probe pixel"),
    ("[ ]", "previous / next lesson"),
    ("?", "this help"),
    ("q Esc", "quit"),
    ("PgUp PgDn", "scroll the details"),
    ("Tree", "↑↓ select, → expand, ← collapse or go to parent"),
    ("Steps", "← → step back and forward"),
];

pub(super) fn render_keys(area: Rect, buf: &mut Buffer) {
    let short = [
        ("hjkl", "pixel"),
        ("Tab", "panel"),
        ("⏎", "expand"),
        ("n/p", "step"),
        ("t", "lesson"),
        ("r", "render"),
        ("?", "help"),
        ("q", "quit"),
    ];
    let spans: Vec<Span> = short
        .iter()
        .flat_map(|(key, label)| {
            [
                Span::styled(format!(" {key} "), theme::KEY),
                Span::styled(format!("{label} "), theme::KEY_LABEL),
            ]
        })
        .collect();
    Paragraph::new(Line::from(spans)).render(area, buf);
}

pub(super) fn render_help(area: Rect, buf: &mut Buffer) {
    let width = area.width.min(72);
    let height = (KEYS.len() as u16 + 4).min(area.height);
    let popup = Rect {
        x: area.x + (area.width - width) / 2,
        y: area.y + (area.height - height) / 2,
        width,
        height,
    };
    Clear.render(popup, buf);
    let mut lines: Vec<Line> = KEYS
        .iter()
        .map(|(key, what)| {
            Line::from(vec![
                Span::styled(format!("{key:>12}  "), theme::TITLE),
                Span::raw(*what),
            ])
        })
        .collect();
    lines.push(Line::raw(""));
    lines.push(Line::raw(
        "  The scene file is reloaded when it changes on disk. Any key closes.",
    ));
    Paragraph::new(lines)
        .block(panel(" Keys ", true))
        .wrap(Wrap { trim: false })
        .render(popup, buf);
}
