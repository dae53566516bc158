//! The status line (the picked pixel, its colour, the last message or error, a render's
//! progress), the key bar, and the reload error shown over the lower panels.

use crate::app::tui::component::Hint;
use crate::app::tui::state::State;
use crate::app::tui::theme;
use crate::trace::to_rgb8;
use crate::tree::vector;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, Gauge, Paragraph, Widget, Wrap};

/// The status line.
pub fn draw_status(state: &State, area: Rect, buf: &mut Buffer) {
    let (width, height) = (state.scene.camera.width, state.scene.camera.height);
    let pixel = match &state.recording {
        Some(recording) => {
            let tree = &recording.tree;
            let [x, y] = tree.pixel;
            let color = tree.root.color;
            let [r, g, b] = to_rgb8(color);
            let mut text = format!(
                " pixel {x},{y} of {width}x{height}  colour {} = rgb {r},{g},{b} ",
                vector(color)
            );
            if tree.unfinished {
                text += "(stopped at the work budget, not the image's) ";
            }
            text
        }
        None => {
            let (x, y) = state.cursor;
            format!(" pixel {x},{y} of {width}x{height}  tracing… ")
        }
    };
    let mut spans = vec![Span::raw(pixel)];
    if let Some(error) = &state.reload_error {
        let first = error.lines().next().unwrap_or_default();
        spans.push(Span::styled(
            format!(" reload failed: {first} "),
            theme::ERROR,
        ));
    } else if let Some(message) = &state.message {
        spans.push(Span::raw(format!("│ {message} ")));
    }
    Paragraph::new(Line::from(spans))
        .style(theme::STATUS)
        .render(area, buf);
    if let Some(fraction) = state.render_progress {
        let width = area.width.min(30);
        let gauge_area = Rect {
            x: area.right() - width,
            width,
            ..area
        };
        Gauge::default()
            .gauge_style(theme::GAUGE)
            .ratio(fraction.clamp(0.0, 1.0))
            .label(format!("render {:.0}%", fraction * 100.0))
            .render(gauge_area, buf);
    }
}

/// The key bar: the keys of the focused panel, then the ones that work everywhere.
pub fn draw_keys(hints: &[Hint], area: Rect, buf: &mut Buffer) {
    let spans: Vec<Span> = hints
        .iter()
        .flat_map(|hint| {
            [
                Span::styled(format!(" {} ", hint.keys), theme::KEY),
                Span::styled(format!(" {} ", hint.short), theme::KEY_LABEL),
            ]
        })
        .collect();
    Paragraph::new(Line::from(spans)).render(area, buf);
}

/// The reload error, over the bottom of `area`, while the last good scene stays. Long
/// lines wrap: the message must be read whole.
pub fn draw_reload_error(error: &str, area: Rect, buf: &mut Buffer) {
    let width = usize::from(area.width.saturating_sub(2).max(1));
    let rows: usize = error
        .lines()
        .map(|l| l.chars().count().div_ceil(width).max(1))
        .sum();
    let height = (rows as u16 + 3).min(area.height);
    let popup = Rect {
        y: area.bottom() - height,
        height,
        ..area
    };
    Clear.render(popup, buf);
    let mut lines = vec![Line::styled(
        "The edited scene has an error; showing the last good one:",
        theme::ERROR,
    )];
    lines.extend(error.lines().map(|l| Line::raw(l.to_string())));
    Paragraph::new(lines)
        .block(
            Block::bordered()
                .title(" Reload failed ")
                .border_style(theme::ERROR),
        )
        .wrap(Wrap { trim: false })
        .render(popup, buf);
}
