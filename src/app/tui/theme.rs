//! Every style of the inspector, in one place: bold, high-contrast choices that survive
//! a classroom projector.

use crate::app::palette::palette_index;
use crate::app::preview::ColorMode;
use ratatui::style::{Color, Modifier, Style};

pub const BORDER: Style = Style::new().fg(Color::Gray);
pub const FOCUSED_BORDER: Style = Style::new().fg(Color::Yellow).add_modifier(Modifier::BOLD);
pub const TITLE: Style = Style::new().add_modifier(Modifier::BOLD);
pub const FOCUSED_TITLE: Style = Style::new()
    .fg(Color::Yellow)
    .add_modifier(Modifier::BOLD.union(Modifier::REVERSED));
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
pub const PROBE: Style = Style::new()
    .fg(Color::LightCyan)
    .add_modifier(Modifier::BOLD);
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
    Style::new().fg(ray_color(kind, false))
}

/// The colour of a ray of `kind`, in the tree and in the diagram; a shadow ray that was
/// blocked (wholly or partly) is red.
pub fn ray_color(kind: crate::trace::RayKind, blocked: bool) -> Color {
    use crate::trace::RayKind;
    match kind {
        RayKind::Primary => Color::White,
        RayKind::Reflected => Color::LightBlue,
        RayKind::Refracted => Color::LightGreen,
        RayKind::Shadow if blocked => Color::LightRed,
        RayKind::Shadow => Color::Gray,
    }
}

/// Scene objects, labels and projected rays in the diagram.
pub const DIAGRAM_SCENE: Color = Color::Gray;
pub const DIAGRAM_DIM: Color = Color::DarkGray;
pub const DIAGRAM_LIGHT: Color = Color::LightYellow;
pub const DIAGRAM_SELECTED: Color = Color::Yellow;

/// A traced colour as the terminal can show it: itself in 24-bit colour, else the nearest
/// palette entry (without colour, the screen drops it and shows brightness instead).
pub fn rgb(mode: ColorMode, [r, g, b]: [u8; 3]) -> Color {
    match mode {
        ColorMode::TrueColor => Color::Rgb(r, g, b),
        ColorMode::Palette | ColorMode::Plain => Color::Indexed(palette_index([r, g, b])),
    }
}
