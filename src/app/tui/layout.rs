//! Where each panel of the inspector goes on the screen.

use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::widgets::Block;

/// The smallest terminal the layout fits in.
pub const MIN_WIDTH: u16 = 60;
/// The smallest terminal the layout fits in.
pub const MIN_HEIGHT: u16 = 16;

/// The panels' areas, in reading order: preview (or diagram) and tree on top, notes and
/// steps below, then the status line and the key bar.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Areas {
    /// The preview or the ray diagram, top left.
    pub preview: Rect,
    /// The ray tree, top right.
    pub tree: Rect,
    /// The lesson, the details of the selected ray or the comparison, bottom left.
    pub notes: Rect,
    /// The step-through, bottom right.
    pub steps: Rect,
    /// The status line.
    pub status: Rect,
    /// The key bar.
    pub keys: Rect,
}

impl Areas {
    /// None when the terminal is too small for a usable layout.
    pub fn of(area: Rect) -> Option<Areas> {
        if area.width < MIN_WIDTH || area.height < MIN_HEIGHT {
            return None;
        }
        let [body, status, keys] = Layout::vertical([
            Constraint::Fill(1),
            Constraint::Length(1),
            Constraint::Length(1),
        ])
        .areas(area);
        let [left, right] =
            Layout::horizontal([Constraint::Percentage(50), Constraint::Percentage(50)])
                .areas(body);
        let [preview, notes] =
            Layout::vertical([Constraint::Percentage(55), Constraint::Percentage(45)]).areas(left);
        let [tree, steps] =
            Layout::vertical([Constraint::Percentage(55), Constraint::Percentage(45)]).areas(right);
        Some(Areas {
            preview,
            tree,
            notes,
            steps,
            status,
            keys,
        })
    }
}

/// The inside of a bordered panel.
pub fn inner(area: Rect) -> Rect {
    Block::bordered().inner(area)
}
