//! Every style of the inspector, in one place: bold, high-contrast choices that survive
//! a classroom projector.

use ratatui::style::{Color, Modifier, Style};

pub const BORDER: Style = Style::new().fg(Color::Gray);
pub const FOCUSED_BORDER: Style = Style::new().fg(Color::Yellow).add_modifier(Modifier::BOLD);
pub const TITLE: Style = Style::new().add_modifier(Modifier::BOLD);
pub const SELECTED: Style = Style::new()
    .fg(Color::Black)
    .bg(Color::Yellow)
    .add_modifier(Modifier::BOLD);
pub const CODE: Style = Style::new().fg(Color::Gray);
pub const CODE_CURRENT: Style = Style::new()
    .fg(Color::Black)
    .bg(Color::Cyan)
    .add_modifier(Modifier::BOLD);
pub const STEP_TEXT: Style = Style::new().fg(Color::Cyan);
pub const STATUS: Style = Style::new().fg(Color::White).bg(Color::DarkGray);
pub const KEY: Style = Style::new().fg(Color::Black).bg(Color::Gray);
pub const KEY_LABEL: Style = Style::new().fg(Color::Gray);
pub const ERROR: Style = Style::new()
    .fg(Color::LightRed)
    .add_modifier(Modifier::BOLD);
pub const GAUGE: Style = Style::new().fg(Color::Green).bg(Color::DarkGray);
pub const CURSOR_MARK: Style = Style::new()
    .fg(Color::LightMagenta)
    .add_modifier(Modifier::BOLD);

/// The colour of each kind of ray in the tree.
pub fn ray_kind(kind: crate::trace::RayKind) -> Style {
    use crate::trace::RayKind;
    match kind {
        RayKind::Primary => Style::new().fg(Color::White),
        RayKind::Shadow => Style::new().fg(Color::Gray),
        RayKind::Reflected => Style::new().fg(Color::LightBlue),
        RayKind::Refracted => Style::new().fg(Color::LightGreen),
    }
}
