//! The status line (the picked pixel, its colour, the last message or error, a render's
//! progress), the key bar, and the reload error shown over the panels.

use crate::app::tui::command_line::CommandLine;
use crate::app::tui::component::Hint;
use crate::app::tui::fit;
use crate::app::tui::state::State;
use crate::app::tui::theme;
use crate::printable;
use crate::tree::{number, vector};
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, Gauge, Paragraph, Widget, Wrap};

/// What the status line says: the pixel and its colour, the last message or error, and
/// the note of the probe pixel the cursor is on.
fn status_line(state: &State) -> Line<'static> {
    let (width, height) = (state.scene.camera.width, state.scene.camera.height);
    let pixel = match &state.recording {
        Some(recording) => {
            let tree = &recording.tree;
            let [x, y] = tree.pixel;
            let color = tree.sample.map_or(tree.root.color, |s| s.pixel_color);
            // The pixel's colour is the last the tracer computes: kept with the rest.
            let shown = match state.keeping() {
                Some(_) => "▒▒▒".to_string(),
                None => state.hidden(&vector(color)).into_owned(),
            };
            // The bytes would give a colour's answer away (13 is 0.05 of 255), which the
            // blanking of the answer's roundings does not see: none show when the colour
            // does not.
            let rgb = match state.scene.settings.tone.to_rgb8(color) {
                _ if shown != vector(color) => "▒▒▒".to_string(),
                [r, g, b] => format!("{r},{g},{b}"),
            };
            let mut text =
                format!(" pixel {x},{y} of {width}x{height}  colour {shown} = rgb {rgb} ");
            // Which of the pixel's rays, and its weight, would count them for a waiting
            // question (1 / 0.25: four rays).
            if tree.sample.is_some() && state.keeping().is_some() {
                text += "· ray ▒▒▒ ";
            } else if let Some(s) = tree.sample {
                let [u, v] = s.place.position;
                let ray = format!(
                    "· ray {} of {} at ({}, {}), weight {} (, . for the others) ",
                    s.index + 1,
                    s.count,
                    number(u),
                    number(v),
                    number(s.place.weight)
                );
                text += &state.hidden(&ray);
            }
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
    if state.rereading {
        spans.push(Span::raw("│ changed on disk: reading it again… "));
    }
    if let Some(error) = &state.reload_error {
        let first = error.lines().next().unwrap_or_default();
        spans.push(Span::styled(
            format!(
                "│ reload failed: {first} {}",
                if state.reload_error_hidden {
                    ""
                } else {
                    "(Esc hides the box) "
                }
            ),
            theme::ERROR,
        ));
    }
    // A question waiting while the student looks around (its prompt closed) is not
    // forgotten under the messages of stepping and picking.
    if let Some(quiz) = state
        .quiz
        .as_ref()
        .filter(|q| q.hiding() && state.command.is_none())
    {
        spans.push(Span::styled(
            format!("│ question {} waits: Q ", quiz.at + 1),
            theme::PROBE,
        ));
    }
    // Said after the reload failed (that clears the message before it): an edit refused
    // meanwhile must not look applied.
    if let Some(message) = &state.message {
        // Escaped here whatever said it: a message may quote what was typed or pasted.
        spans.push(Span::raw(format!("│ {} ", printable::line(message))));
    }
    // A probe's note, while the cursor is on its pixel; not while a question waits for
    // a prediction, which is then what the student is to read whole.
    if let Some((index, count, probe)) = state.probe_here().filter(|_| !state.hiding()) {
        spans.push(Span::styled(
            format!(
                "│ probe {}/{count}: {} ",
                index + 1,
                state.probe_note(probe)
            ),
            theme::PROBE,
        ));
        if let Some(stale) = stale_note(state, &probe.note) {
            spans.push(Span::styled(stale, theme::ERROR));
        }
    }
    Line::from(spans)
}

/// What the probe's `note` says that the tree on screen does not, once the scene was
/// changed (a live edit, a reload): the first of its numbers that no longer holds.
/// Only the tree the note is of is looked at: the pixel's first ray, traced in full and
/// all of it listed.
fn stale_note(state: &State, note: &str) -> Option<String> {
    let recording = state.recording.as_ref()?;
    let (x, y) = state.cursor;
    let tree = &recording.tree;
    if tree.pixel != [x, y] || tree.unfinished || tree.truncated || state.sample != 0 {
        return None;
    }
    let stale = crate::quiz::stale_in(note, recording);
    let first = stale.first()?;
    // The tree shows what happens instead when the quantity is not in it.
    let now = first.tracer.map_or_else(
        || "not in this tree".to_string(),
        |x| format!("{} here", number(x)),
    );
    Some(format!(
        "(written for the lesson as it was: {} is {now}) ",
        printable::line(&first.mark)
    ))
}

/// The rows the status line needs at `width` columns, wrapped by words as it is drawn: a
/// long message wraps rather than being cut (up to the layout's limit).
pub fn rows(state: &State, width: u16) -> u16 {
    let wrapped = Paragraph::new(status_line(state)).wrap(Wrap { trim: false });
    wrapped
        .line_count(width.max(1))
        .clamp(1, usize::from(u16::MAX)) as u16
}

/// The status line, wrapped to its area (its rows above the last over the panels).
pub fn draw_status(state: &State, area: Rect, buf: &mut Buffer) {
    // Over the panels' bottom rows, when it wraps.
    Clear.render(area, buf);
    Paragraph::new(status_line(state))
        .style(theme::STATUS)
        .wrap(Wrap { trim: false })
        .render(area, buf);
    // More than the rows it may take: the last one ends in an ellipsis, not mid-word.
    if rows(state, area.width) > area.height && !area.is_empty() {
        buf[(area.right() - 1, area.bottom() - 1)].set_symbol("…");
    }
    if let Some(fraction) = state.render_progress {
        let width = area.width.min(30);
        let gauge_area = Rect {
            x: area.right() - width,
            y: area.bottom().saturating_sub(1),
            width,
            height: 1,
        };
        Gauge::default()
            .gauge_style(theme::GAUGE)
            .ratio(fraction.clamp(0.0, 1.0))
            .label(format!("render {:.0}%", fraction * 100.0))
            .render(gauge_area, buf);
    }
}

/// The key bar: the keys of the focused panel, then the ones that work everywhere. What
/// does not fit is left out from the end, but `?` (all the keys), `q` and `z` always
/// show: a narrow terminal cuts the panels' lines, which the zoom shows whole.
pub fn draw_keys(hints: &[Hint], area: Rect, buf: &mut Buffer) {
    let spans = |hints: &[&Hint]| -> Vec<Span<'static>> {
        hints
            .iter()
            .flat_map(|hint| {
                [
                    Span::styled(format!(" {} ", hint.keys), theme::KEY),
                    Span::styled(format!(" {} ", hint.short), theme::KEY_LABEL),
                ]
            })
            .collect()
    };
    let essential = |hint: &Hint| matches!(hint.keys, "?" | "q" | "z");
    let mut shown: Vec<&Hint> = hints.iter().collect();
    while Line::from(spans(&shown)).width() > usize::from(area.width) {
        let Some(last) = shown.iter().rposition(|h| !essential(h)) else {
            break;
        };
        shown.remove(last);
    }
    Paragraph::new(Line::from(spans(&shown))).render(area, buf);
}

/// The command line in `area`: `:`, the text with its cursor, and the completions Tab
/// offers, on the row above.
pub fn draw_command(line: &CommandLine, area: Rect, buf: &mut Buffer) {
    Clear.render(area, buf);
    let before: String = line.text.chars().take(line.cursor).collect();
    let at: String = line.text.chars().skip(line.cursor).take(1).collect();
    let after: String = line.text.chars().skip(line.cursor + 1).collect();
    let cursor = if at.is_empty() { " ".to_string() } else { at };
    Line::from(vec![
        Span::styled(line.prompt.unwrap_or(":"), theme::TITLE),
        Span::raw(printable::line(&before).into_owned()),
        Span::styled(cursor, theme::SELECTED),
        Span::raw(printable::line(&after).into_owned()),
    ])
    .render(area, buf);
    if line.completions.len() > 1 && area.y > 0 {
        let above = Rect {
            y: area.y - 1,
            ..area
        };
        Clear.render(above, buf);
        let shown = line.completions.join("  ");
        Line::styled(
            fit::clip(&shown, usize::from(area.width)).into_owned(),
            theme::STATUS,
        )
        .render(above, buf);
    }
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
        "The scene's files on disk do not load; showing the last good scene:",
        theme::ERROR,
    )];
    lines.extend(error.lines().map(|l| Line::raw(l.to_string())));
    Paragraph::new(lines)
        .block(
            Block::bordered()
                .title(" Reload failed (Esc hides this) ")
                .border_style(theme::ERROR),
        )
        .wrap(Wrap { trim: false })
        .render(popup, buf);
}
