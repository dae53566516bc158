//! Drawing the inspector: the layout and one function per panel.

use super::app::{App, Focus, Notes};
use super::help;
use super::theme;
use crate::preview::{ColorMode, palette_index};
use crate::raytree::{PSEUDO_CODE, node_details, node_summary, step_text, vector};
use crate::render::to_rgb8;
use ratatui::buffer::Buffer;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Color, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, Gauge, Paragraph, Widget, Wrap};

/// The smallest terminal the layout fits in.
pub const MIN_WIDTH: u16 = 60;
pub const MIN_HEIGHT: u16 = 16;

/// Where each panel goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Panels {
    pub preview: Rect,
    pub tree: Rect,
    pub details: Rect,
    pub steps: Rect,
    pub status: Rect,
    pub keys: Rect,
}

impl Panels {
    /// None when the terminal is too small for a usable layout.
    pub fn of(area: Rect) -> Option<Panels> {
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
        let [preview, details] =
            Layout::vertical([Constraint::Percentage(55), Constraint::Percentage(45)]).areas(left);
        let [tree, steps] =
            Layout::vertical([Constraint::Percentage(55), Constraint::Percentage(45)]).areas(right);
        Some(Panels {
            preview,
            tree,
            details,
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

pub(super) fn panel<'a>(title: impl Into<Line<'a>>, focused: bool) -> Block<'a> {
    Block::bordered()
        .title(title.into().style(theme::TITLE))
        .border_style(if focused {
            theme::FOCUSED_BORDER
        } else {
            theme::BORDER
        })
}

impl App {
    /// Draw a frame: trace the preview for the panel's size if needed, then paint.
    pub fn draw(&mut self, frame: &mut ratatui::Frame) {
        let area = frame.area();
        if let Some(panels) = Panels::of(area)
            && !self.show_diagram
        {
            self.ensure_preview(inner(panels.preview));
        }
        frame.render_widget(&*self, area);
    }
}

impl Widget for &App {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let Some(panels) = Panels::of(area) else {
            too_small(area, buf);
            return;
        };
        self.render_preview(panels.preview, buf);
        self.render_tree(panels.tree, buf);
        match self.notes {
            Notes::Comparison => self.render_comparison(panels.details, buf),
            Notes::Lesson => self.render_lesson(panels.details, buf),
            Notes::Details => self.render_details(panels.details, buf),
        }
        self.render_steps(panels.steps, buf);
        self.render_status(panels.status, buf);
        help::render_keys(panels.keys, buf);
        if let Some(error) = &self.reload_error {
            render_reload_error(error, panels.details.union(panels.steps), buf);
        }
        if self.help {
            help::render_help(area, buf);
        }
    }
}

fn too_small(area: Rect, buf: &mut Buffer) {
    let text = format!(
        "The inspector needs at least {MIN_WIDTH}×{MIN_HEIGHT} cells; this terminal has {}×{}.\nMake the window larger or the font smaller. (q quits)",
        area.width, area.height
    );
    Paragraph::new(text)
        .wrap(Wrap { trim: true })
        .style(theme::ERROR)
        .render(area, buf);
}

impl App {
    fn render_preview(&self, area: Rect, buf: &mut Buffer) {
        if self.show_diagram {
            let view = match self.diagram.view {
                crate::diagram::View::Side => "side",
                crate::diagram::View::Top => "top",
            };
            let title = format!(
                " Ray diagram, {view} view of pixel {},{} (d: preview, v: view, +/-: zoom) ",
                self.cursor.0, self.cursor.1
            );
            self.render_diagram(area, panel(title, self.focus == Focus::Preview), buf);
            return;
        }
        let title = format!(" Preview: {} ", self.path.display());
        let block = panel(title, self.focus == Focus::Preview);
        let inside = block.inner(area);
        block.render(area, buf);
        let Some(pixels) = &self.preview else { return };
        let (cx, cy) = self.cursor_in_preview(pixels);
        let color = |rgb: [u8; 3]| match self.color_mode {
            ColorMode::TrueColor => Color::Rgb(rgb[0], rgb[1], rgb[2]),
            _ => Color::Indexed(palette_index(rgb)),
        };
        // The picked pixel is painted in the colour opposite its own, so it shows on any
        // background.
        let shown = |x: u32, y: u32| {
            let rgb = pixels.get(x, y);
            if (x, y) == (cx, cy) {
                rgb.map(|c| if c > 127 { 0 } else { 255 })
            } else {
                rgb
            }
        };
        for row in 0..pixels.height.div_ceil(2) {
            for x in 0..pixels.width {
                let (col, line) = (inside.x + x as u16, inside.y + row as u16);
                if col >= inside.right() || line >= inside.bottom() {
                    continue;
                }
                let top = shown(x, row * 2);
                let bottom = (row * 2 + 1 < pixels.height).then(|| shown(x, row * 2 + 1));
                let cell = &mut buf[(col, line)];
                if self.color_mode == ColorMode::Plain {
                    let picked = x == cx && cy / 2 == row;
                    cell.set_char(if picked { 'X' } else { '·' });
                } else {
                    cell.set_char('▀').set_fg(color(top));
                    if let Some(bottom) = bottom {
                        cell.set_bg(color(bottom));
                    }
                }
            }
        }
        // Ticks on the border point at the picked pixel's column and row (not on the top
        // border, which holds the title).
        let (tick_x, tick_y) = (inside.x + cx as u16, inside.y + (cy / 2) as u16);
        if tick_x < inside.right() {
            buf[(tick_x, area.bottom() - 1)]
                .set_char('▲')
                .set_style(theme::CURSOR_MARK);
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

    fn render_tree(&self, area: Rect, buf: &mut Buffer) {
        let tree = &self.recording.tree;
        let title = format!(" Ray tree of pixel {},{} ", self.cursor.0, self.cursor.1);
        let block = panel(title, self.focus == Focus::Tree);
        let inside = block.inner(area);
        block.render(area, buf);
        let rows = self.tree_view.rows(tree);
        let selected = rows
            .iter()
            .position(|r| r.id == self.tree_view.selected)
            .unwrap_or(0);
        // Scroll so the selected row stays in view.
        let height = usize::from(inside.height);
        let first = selected.saturating_sub(height.saturating_sub(1));
        let lines: Vec<Line> = rows
            .iter()
            .skip(first)
            .take(height)
            .filter_map(|row| {
                let node = tree.node(row.id)?;
                let marker = match (row.has_children, row.expanded) {
                    (false, _) => "  ",
                    (true, true) => "▾ ",
                    (true, false) => "▸ ",
                };
                let text = format!(
                    "{}{marker}[{}] {}",
                    "  ".repeat(row.level),
                    node.id,
                    node_summary(tree, node)
                );
                let style = if row.id == self.tree_view.selected {
                    theme::SELECTED
                } else {
                    theme::ray_kind(node.kind)
                };
                Some(Line::styled(text, style))
            })
            .collect();
        Paragraph::new(lines).render(inside, buf);
    }

    fn render_details(&self, area: Rect, buf: &mut Buffer) {
        let tree = &self.recording.tree;
        let Some(node) = tree.node(self.tree_view.selected) else {
            return;
        };
        let title = format!(" Details of [{}] {} ray ", node.id, node.kind.name());
        let block = panel(title, self.focus == Focus::Details);
        let lines: Vec<Line> = node_details(tree, node)
            .into_iter()
            .map(Line::from)
            .collect();
        Paragraph::new(lines)
            .block(block)
            .wrap(Wrap { trim: false })
            .scroll((self.details_scroll, 0))
            .render(area, buf);
    }

    fn render_comparison(&self, area: Rect, buf: &mut Buffer) {
        let Some(text) = &self.comparison else { return };
        let lines: Vec<Line> = text.lines().map(Line::raw).collect();
        Paragraph::new(lines)
            .block(panel(
                " Pinned tree against now (P: unpin, t: back) ",
                self.focus == Focus::Details,
            ))
            .wrap(Wrap { trim: false })
            .scroll((self.details_scroll, 0))
            .render(area, buf);
    }

    fn render_lesson(&self, area: Rect, buf: &mut Buffer) {
        let Some(lesson) = &self.scene.lesson else {
            return;
        };
        let title = format!(" Lesson {}: {} (t: details) ", lesson.number, lesson.title);
        let mut lines: Vec<Line> = reflow(&lesson.text).into_iter().map(Line::raw).collect();
        if !lesson.probes.is_empty() {
            lines.push(Line::raw(""));
            lines.push(Line::styled(
                "Probe pixels (g jumps to the next):",
                theme::TITLE,
            ));
            for (i, probe) in lesson.probes.iter().enumerate() {
                let style = if self.probe == Some(i) {
                    theme::SELECTED
                } else {
                    Style::new()
                };
                let (x, y) = probe.pixel;
                lines.push(Line::styled(
                    format!("{}. {x},{y}: {}", i + 1, probe.note),
                    style,
                ));
            }
        }
        if !lesson.exercises.is_empty() {
            lines.push(Line::raw(""));
            lines.push(Line::styled("Exercises:", theme::TITLE));
            for (i, exercise) in lesson.exercises.iter().enumerate() {
                lines.push(Line::raw(format!("{}. {exercise}", i + 1)));
            }
        }
        Paragraph::new(lines)
            .block(panel(title, self.focus == Focus::Details))
            .wrap(Wrap { trim: false })
            .scroll((self.details_scroll, 0))
            .render(area, buf);
    }

    fn render_steps(&self, area: Rect, buf: &mut Buffer) {
        let steps = &self.recording.steps;
        let title = format!(" Step {} of {} (n/p) ", self.step + 1, steps.len());
        let block = panel(title, self.focus == Focus::Steps);
        let inside = block.inner(area);
        block.render(area, buf);
        let Some(step) = steps.get(self.step) else {
            return;
        };
        let text = step_text(&self.recording.tree, step);
        // The step's own text takes the bottom lines; the code scrolls above it.
        let width = usize::from(inside.width.max(1));
        let text_lines = (text.chars().count().div_ceil(width))
            .clamp(1, usize::from(inside.height / 2).max(1)) as u16;
        let [code_area, text_area] =
            Layout::vertical([Constraint::Fill(1), Constraint::Length(text_lines)]).areas(inside);
        let height = usize::from(code_area.height);
        let first = step
            .line
            .saturating_sub(height / 2)
            .min(PSEUDO_CODE.len().saturating_sub(height));
        let lines: Vec<Line> = PSEUDO_CODE
            .iter()
            .enumerate()
            .skip(first)
            .take(height)
            .map(|(i, code)| {
                let style = if i == step.line {
                    theme::CODE_CURRENT
                } else {
                    theme::CODE
                };
                // An arrow as well as the colour: the current line must show in monochrome too.
                let mark = if i == step.line { "▶" } else { " " };
                Line::styled(format!("{mark}{:>2} {code}", i + 1), style)
            })
            .collect();
        Paragraph::new(lines).render(code_area, buf);
        Paragraph::new(text)
            .style(theme::STEP_TEXT)
            .wrap(Wrap { trim: false })
            .render(text_area, buf);
    }

    fn render_status(&self, area: Rect, buf: &mut Buffer) {
        let (x, y) = self.cursor;
        let color = self.recording.tree.root.color;
        let [r, g, b] = to_rgb8(color);
        let mut spans = vec![Span::raw(format!(
            " pixel {x},{y} of {}x{}  colour {} = rgb {r},{g},{b} ",
            self.scene.camera.width,
            self.scene.camera.height,
            vector(color)
        ))];
        if let Some(error) = &self.reload_error {
            let first = error.lines().next().unwrap_or_default();
            spans.push(Span::styled(
                format!(" reload failed: {first} "),
                theme::ERROR,
            ));
        } else if let Some(message) = &self.message {
            spans.push(Span::raw(format!("│ {message} ")));
        }
        Paragraph::new(Line::from(spans))
            .style(theme::STATUS)
            .render(area, buf);
        if let Some(job) = &self.render_job {
            let width = area.width.min(30);
            let gauge_area = Rect {
                x: area.right() - width,
                width,
                ..area
            };
            Gauge::default()
                .gauge_style(theme::GAUGE)
                .ratio(job.fraction().clamp(0.0, 1.0))
                .label(format!("render {:.0}%", job.fraction() * 100.0))
                .render(gauge_area, buf);
        }
    }
}

/// The file wraps its paragraphs for an editor; join them again so the panel can wrap
/// them to its own width. Indented lines (formulas) are kept as they are.
fn reflow(text: &str) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    let mut joining = false;
    for line in text.trim().lines() {
        if line.trim().is_empty() {
            out.push(String::new());
            joining = false;
        } else if line.starts_with(char::is_whitespace) {
            out.push(line.to_string());
            joining = false;
        } else if joining && let Some(last) = out.last_mut() {
            last.push(' ');
            last.push_str(line.trim());
        } else {
            out.push(line.trim().to_string());
            joining = true;
        }
    }
    out
}

fn render_reload_error(error: &str, area: Rect, buf: &mut Buffer) {
    let height = (error.lines().count() as u16 + 3).min(area.height);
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
        .render(popup, buf);
}

#[cfg(test)]
mod tests {
    use super::reflow;

    #[test]
    fn reflow_joins_paragraph_lines_and_keeps_formulas() {
        let text = "One two\nthree.\n\n    a = d·d\nFour\nfive.\n";
        assert_eq!(
            reflow(text),
            ["One two three.", "", "    a = d·d", "Four five."]
        );
    }
}
