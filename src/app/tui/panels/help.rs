//! The help: every key the inspector takes, panel by panel, from the same hints the key
//! bar shows.

use crate::app::tui::component::Hint;
use crate::app::tui::fit;
use crate::app::tui::theme;
use ratatui::text::{Line, Span};

/// The help's lines at `width` columns: a section for each group of keys, each key's
/// description wrapped under itself.
pub fn lines<'a>(sections: &[(&str, &'a [Hint])], width: u16) -> Vec<Line<'a>> {
    const KEYS: usize = 12;
    let room = usize::from(width).saturating_sub(KEYS + 2).max(10);
    let mut lines: Vec<Line> = Vec::new();
    for (title, hints) in sections {
        lines.push(Line::styled(format!("{title}:"), theme::TITLE));
        for hint in hints.iter() {
            for (i, part) in fit::wrap(hint.long, room).into_iter().enumerate() {
                let keys = if i == 0 { hint.keys } else { "" };
                lines.push(Line::from(vec![
                    Span::styled(format!("{keys:>KEYS$}  "), theme::TITLE),
                    Span::raw(part.trim_start().to_string()),
                ]));
            }
        }
    }
    lines.push(Line::raw(""));
    lines.push(Line::raw(
        "The scene file is reloaded when it changes on disk.",
    ));
    lines
}
