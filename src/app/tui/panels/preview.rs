//! The preview panel: the scene traced small, two pixels to a cell, with the picked
//! pixel marked; keys and clicks pick a pixel.

use crate::app::palette::{brightness, ramp};
use crate::app::preview::ColorMode;
use crate::app::tui::component::{Action, Component, Context, Handled, Hint, panel};
use crate::app::tui::fit;
use crate::app::tui::focus::Focus;
use crate::app::tui::jobs::preview_budget;
use crate::app::tui::picture::Shows;
use crate::app::tui::state::State;
use crate::app::tui::theme;
use crate::app::view::View;
use ratatui::buffer::Buffer;
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
use ratatui::layout::{Position, Rect};
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::Line;
use ratatui::widgets::Widget;

/// How far Shift moves the cursor.
const BIG_STEP: i64 = 10;

/// The preview's view state.
#[derive(Clone, Debug, Default)]
pub struct PreviewPanel {
    /// The cell clicked last: a second click on it picks its other half.
    last_click: Option<Position>,
}

/// The panel's keys.
const HINTS: &[Hint] = &[
    Hint::new(
        "hjkl",
        "pixel",
        "move the pixel (also the arrows; Shift: by 10)",
    ),
    Hint::new(
        "click",
        "pick",
        "pick a pixel (again: the cell's other half)",
    ),
    Hint::new("⏎", "tree", "go to the picked pixel's ray tree (as 2 does)"),
];

impl Component for PreviewPanel {
    fn draw(&self, ctx: &Context, area: Rect, buf: &mut Buffer) {
        let state = ctx.state;
        // The view and unsaved edits first: a long path is what the border cuts.
        let mut about = vec!["Preview"];
        if state.shows != Shows::View(View::Shaded) {
            about.push(state.shows.name());
        }
        if state.unsaved() {
            about.push("edited");
        }
        let mut title = format!(" {}: {} ", about.join(", "), state.path_shown());
        match (&state.preview_job, &state.preview) {
            (Some((_, done)), _) if *done > 0.0 => {
                title += &format!("(tracing {:.0}%) ", done * 100.0)
            }
            (None, Some(pixels)) if pixels.unfinished > 0 => {
                title += &format!(
                    "({} pixels stopped at {} rays) ",
                    pixels.unfinished,
                    preview_budget(&state.scene)
                );
            }
            _ => {}
        }
        let block = panel(&title, ctx, area);
        let inside = block.inner(area);
        block.render(area, buf);
        let (Some(pixels), Some(picture)) = (&state.preview, &state.picture) else {
            return;
        };
        let (cx, cy) = state.cursor_in_preview(pixels);
        let plain = state.color_mode == ColorMode::Plain;
        // The picked pixel is painted in the colour opposite its own, so it shows on any
        // background (without colour: its cell in reverse video).
        let color = |x: u32, y: u32| {
            let rgb = picture.get(x, y);
            if (x, y) == (cx, cy) {
                let opposite = rgb.map(|c| if c > 127 { 0 } else { 255 });
                theme::rgb(state.color_mode, opposite)
            } else if let Some(entry) = picture.entry(x, y) {
                Color::Indexed(entry)
            } else {
                theme::rgb(state.color_mode, rgb)
            }
        };
        for row in 0..picture.height.div_ceil(2) {
            for x in 0..picture.width {
                let (col, line) = (inside.x + x as u16, inside.y + row as u16);
                if col >= inside.right() || line >= inside.bottom() {
                    continue;
                }
                let (top, bottom) = (row * 2, row * 2 + 1);
                let cell = &mut buf[(col, line)];
                if plain {
                    let below = picture.get(x, bottom.min(picture.height - 1));
                    let shade = (brightness(picture.get(x, top)) + brightness(below)) / 2.0;
                    cell.set_char(ramp(shade));
                    if x == cx && cy / 2 == row {
                        cell.set_style(Style::new().add_modifier(Modifier::REVERSED));
                    }
                } else {
                    cell.set_char('▀').set_fg(color(x, top));
                    if bottom < picture.height {
                        cell.set_bg(color(x, bottom));
                    }
                }
            }
        }
        let tick_x = column_tick(state, area);
        // A debug view's legend on the bottom border, on the side of the column's tick
        // with more room, so that the tick cuts none of its words (whole in the message
        // line when the view is chosen).
        if state.shows != Shows::View(View::Shaded) {
            let (left, right) = (area.x + 2, area.right().saturating_sub(2));
            let (from, to) = match tick_x {
                Some(t) if (left..right).contains(&t) && t - left >= right - t => (left, t),
                Some(t) if (left..right).contains(&t) => (t + 1, right),
                _ => (left, right),
            };
            let width = to.saturating_sub(from);
            let legend = format!(" {} ", picture.legend);
            Line::styled(
                fit::clip(&legend, usize::from(width)).into_owned(),
                theme::TITLE,
            )
            .render(Rect::new(from, area.bottom() - 1, width, 1), buf);
        }
        // Ticks on the border point at the picked pixel's column and row (not on the top
        // border, which holds the title).
        let tick_y = inside.y + (cy / 2) as u16;
        if let Some(tick_x) = tick_x {
            mark_column(buf, tick_x, area.bottom() - 1);
        }
        if tick_y < inside.bottom() {
            buf[(area.x, tick_y)]
                .set_char('▶')
                .set_style(theme::CURSOR_MARK);
            buf[(area.right() - 1, tick_y)]
                .set_char('◀')
                .set_style(theme::CURSOR_MARK);
        }
    }

    fn hints(&self) -> &'static [Hint] {
        HINTS
    }

    fn on_key(&mut self, key: KeyEvent, ctx: &Context) -> Handled {
        let big = key.modifiers.contains(KeyModifiers::SHIFT);
        let step = if big { BIG_STEP } else { 1 };
        let (dx, dy) = match key.code {
            KeyCode::Left | KeyCode::Char('h') => (-step, 0),
            KeyCode::Right | KeyCode::Char('l') => (step, 0),
            KeyCode::Up | KeyCode::Char('k') => (0, -step),
            KeyCode::Down | KeyCode::Char('j') => (0, step),
            KeyCode::Char('H') => (-BIG_STEP, 0),
            KeyCode::Char('L') => (BIG_STEP, 0),
            KeyCode::Char('K') => (0, -BIG_STEP),
            KeyCode::Char('J') => (0, BIG_STEP),
            // The pixel is picked as the cursor moves; Enter is where a student goes next.
            KeyCode::Enter => return Handled::Do(Action::Focus(Focus::Tree)),
            _ => return Handled::No,
        };
        let cam = &ctx.state.scene.camera;
        let (x, y) = ctx.state.cursor;
        let x = (i64::from(x) + dx).clamp(0, i64::from(cam.width) - 1);
        let y = (i64::from(y) + dy).clamp(0, i64::from(cam.height) - 1);
        Handled::Do(Action::Pick(x as u32, y as u32))
    }

    /// A click picks the pixel under it; a second click on the same cell picks its other
    /// half (a cell holds two pixels, top and bottom).
    fn on_click(&mut self, at: Position, area: Rect, ctx: &Context) -> Handled {
        let inside = crate::app::tui::layout::inner(area);
        let Some(pixels) = &ctx.state.preview else {
            return Handled::No;
        };
        if !inside.contains(at) {
            return Handled::No;
        }
        let (px, cell_y) = (u32::from(at.x - inside.x), u32::from(at.y - inside.y));
        if px >= pixels.width || cell_y * 2 >= pixels.height {
            return Handled::No;
        }
        let (_, current) = ctx.state.cursor_in_preview(pixels);
        let half = u32::from(self.last_click == Some(at) && current == cell_y * 2);
        let py = (cell_y * 2 + half).min(pixels.height - 1);
        self.last_click = Some(at);
        let (x, y) = ctx.state.full_resolution(pixels, px, py);
        Handled::Do(Action::Pick(x, y))
    }
}

/// The screen column of the picked pixel in the preview drawn in `area`, when the
/// preview is drawn and the column is inside it.
pub fn column_tick(state: &State, area: Rect) -> Option<u16> {
    let pixels = state.preview.as_ref()?;
    let inside = crate::app::tui::layout::inner(area);
    let x = inside.x + u16::try_from(state.cursor_in_preview(pixels).0).ok()?;
    (x < inside.right()).then_some(x)
}

/// The tick under the picked pixel's column, at row `y`.
pub fn mark_column(buf: &mut Buffer, x: u16, y: u16) {
    buf[(x, y)].set_char('▲').set_style(theme::CURSOR_MARK);
}
