//! Scrolling a panel of text: the lesson, the details and the comparison.

use crate::app::tui::component::{Handled, Hint};
use ratatui::crossterm::event::{KeyCode, KeyEvent};

/// How far a panel of text is scrolled, in lines.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Scroll(pub u16);

/// The keys of a scrolled panel.
pub const HINTS: &[Hint] = &[
    Hint::new("↑↓", "scroll", "scroll a line (also j k)"),
    Hint::new("PgUp PgDn", "page", "scroll a page"),
];

impl Scroll {
    /// Up and down by a line, PgUp and PgDn by a page of `page` lines (one line of the
    /// last page stays in view).
    pub fn on_key(&mut self, key: KeyEvent, page: u16) -> Handled {
        let page = i32::from(page.saturating_sub(1).max(1));
        let by: i32 = match key.code {
            KeyCode::Up | KeyCode::Char('k') => -1,
            KeyCode::Down | KeyCode::Char('j') => 1,
            KeyCode::PageUp => -page,
            KeyCode::PageDown => page,
            _ => return Handled::No,
        };
        self.0 = (i32::from(self.0) + by).clamp(0, i32::from(u16::MAX)) as u16;
        Handled::Yes
    }
}
