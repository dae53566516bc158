//! A scrolled text panel: the lesson, the details of the selected ray, or the pinned
//! tree against the current one, each an instance of its own.

use super::scroll::{self, Scroll};
use crate::app::faces::Quote;
use crate::app::tui::component::{Component, Context, Handled, Hint, panel};
use crate::app::tui::fit;
use crate::app::tui::kept::KEPT;
use crate::app::tui::layout::inner;
use crate::app::tui::prose;
use crate::app::tui::theme;
use crate::app::tui::tree_list::LightGroup;
use crate::tree::{
    RayNode, RayTree, SIDE_BY_SIDE, light_group_summary, node_details, node_summary, ray_label,
};
use ratatui::buffer::Buffer;
use ratatui::crossterm::event::{KeyCode, KeyEvent};
use ratatui::layout::Rect;
use ratatui::style::{Modifier, Style};
use ratatui::text::Line;
use ratatui::widgets::{Paragraph, Widget, Wrap};
use std::cell::Cell;

/// What the panel shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Notes {
    /// Every number of the ray selected in the tree.
    Details,
    /// The lesson's text, probe pixels and exercises.
    Lesson,
    /// The pinned tree against the current one.
    Comparison,
}

/// The panel's view state.
#[derive(Clone, Debug)]
pub struct NotesPanel {
    /// What it shows.
    pub shows: Notes,
    /// How far that is scrolled.
    pub scroll: Scroll,
    /// The lines it showed when drawn last: a page, for PgUp and PgDn.
    page: Cell<u16>,
    /// The furthest it scrolls, as drawn last: its last line at the bottom.
    last: Cell<u16>,
}

/// The keys of a text panel: its scrolling, and to its top and end.
const HINTS: &[Hint] = &[
    scroll::HINTS[0],
    scroll::HINTS[1],
    Hint::new(
        "Home End",
        "top/end",
        "scroll to the top or the end of the text",
    ),
];

impl NotesPanel {
    /// The panel showing `shows`, from its top.
    pub fn showing(shows: Notes) -> NotesPanel {
        NotesPanel {
            shows,
            scroll: Scroll::default(),
            page: Cell::new(10),
            last: Cell::new(u16::MAX),
        }
    }
}

impl Component for NotesPanel {
    fn draw(&self, ctx: &Context, area: Rect, buf: &mut Buffer) {
        let room = usize::from(inner(area).width);
        self.page.set(inner(area).height);
        let Some((title, lines)) = (match self.shows {
            Notes::Details => details(ctx, room),
            Notes::Lesson => lesson(ctx, room),
            Notes::Comparison => comparison(ctx, room),
        }) else {
            return;
        };
        let text = Paragraph::new(lines).wrap(Wrap { trim: false });
        let total = u16::try_from(text.line_count(inner(area).width)).unwrap_or(u16::MAX);
        self.last.set(total.saturating_sub(inner(area).height));
        text.block(panel(&title, ctx, area))
            .scroll((self.scroll.0.min(self.last.get()), 0))
            .render(area, buf);
    }

    fn hints(&self) -> &'static [Hint] {
        HINTS
    }

    fn on_key(&mut self, key: KeyEvent, _ctx: &Context) -> Handled {
        let last = self.last.get();
        let handled = match key.code {
            KeyCode::Home => {
                self.scroll.0 = 0;
                Handled::Yes
            }
            KeyCode::End => {
                self.scroll.0 = last;
                Handled::Yes
            }
            _ => self.scroll.on_key(key, self.page.get()),
        };
        // Scrolled past the end, it would take as many keys to come back.
        self.scroll.0 = self.scroll.0.min(last);
        handled
    }
}

/// Every number of the selected ray, under its summary, wrapped to `room` columns between
/// formulas. A distributed light's row stands for all its rays: what they found
/// together, the triangles in their way, and each ray's summary.
fn details<'a>(ctx: &Context, room: usize) -> Option<(String, Vec<Line<'a>>)> {
    let tree = &ctx.state.recording.as_ref()?.tree;
    let node = tree.node(ctx.selected)?;
    let bold = theme::ray_kind(node.kind).add_modifier(Modifier::BOLD);
    let mut lines = Lines {
        ctx,
        room,
        lines: Vec::new(),
    };
    // The mesh triangles the rays met, under the first summary: the line of its file
    // each comes from (a shadow ray's blockers by name, as it may meet several).
    if let Some(group) = LightGroup::at(tree, &ctx.selected_row) {
        let light = tree.light_name(group.light);
        let title = format!(" Details of {} shadow rays to {light} ", group.ids());
        // A waiting question's computation from its answer on: these rays' with it.
        if group.rays.iter().any(|r| ctx.state.kept(r.id).color()) {
            lines.put(&format!("{}: {KEPT}", group.ids()), bold);
            return Some((title, lines.lines));
        }
        lines.put(&light_group_summary(tree, group.parent, group.light), bold);
        let faces = face_lines(ctx, tree, &group.rays);
        if !faces.is_empty() {
            lines.put("in the way of any of them, by triangle:", Style::default());
        }
        lines.faces(&faces);
        lines.put(
            "its rays (each one's numbers on its own row):",
            Style::default(),
        );
        for ray in &group.rays {
            let summary = format!("[{}] {}", ray.id, node_summary(tree, ray));
            lines.put(&summary, Style::default());
        }
        return Some((title, lines.lines));
    }
    let title = format!(" Details of [{}] {} ray ", node.id, node.kind.name());
    // While a question waits: the ray's steps as far as they may be seen.
    if let Some(steps) = ctx.state.kept_steps(node.id) {
        lines.put(&format!("[{}] {}", node.id, ray_label(tree, node)), bold);
        for step in steps {
            lines.put(&step, Style::default());
        }
        return Some((title, lines.lines));
    }
    lines.put(&format!("[{}] {}", node.id, node_summary(tree, node)), bold);
    lines.faces(&face_lines(ctx, tree, &[node]));
    for line in node_details(tree, node) {
        lines.put(&line, Style::default());
    }
    Some((title, lines.lines))
}

/// The details' lines as they are made, each wrapped to the room.
struct Lines<'c, 'a> {
    ctx: &'c Context<'c>,
    room: usize,
    lines: Vec<Line<'a>>,
}

impl Lines<'_, '_> {
    /// A line of the tracer's words and numbers, wrapped between its formulas.
    fn put(&mut self, text: &str, style: Style) {
        let text = self.ctx.state.hidden(text);
        let wrapped = fit::wrap(&text, self.room).into_iter();
        self.lines.extend(wrapped.map(|l| Line::styled(l, style)));
    }

    /// Where each face line is, its words kept together (`line 251:` stays one), and
    /// the line as its file has it: its runs of spaces kept.
    fn faces(&mut self, faces: &[FaceNote]) {
        for FaceNote { place, text } in faces {
            let words: Vec<&str> = place.iter().map(String::as_str).collect();
            self.lines
                .extend(fit::pack(&words, self.room).into_iter().map(Line::raw));
            for quoted in text.iter().flat_map(|t| fit::quote(t, self.room, 2)) {
                self.lines.push(Line::raw(quoted));
            }
        }
    }
}

/// Where a face line is, in words kept whole (`canopy[104]`, `from terrain.obj`,
/// `line 267:`), and the line as its file has it; or why it is not known, and no line.
#[derive(PartialEq)]
struct FaceNote {
    place: Vec<String>,
    text: Option<String>,
}

/// The lines of their files that the mesh triangles `rays` met come from, each once:
/// where it is (`canopy[104]`, `from terrain.obj`, `line 267:`) and what it says, or why
/// that is not known. One ray's in the order it met them, several rays' by triangle.
fn face_lines(ctx: &Context, tree: &RayTree, rays: &[&RayNode]) -> Vec<FaceNote> {
    let mut met: Vec<(&RayNode, (usize, u32))> = rays
        .iter()
        .flat_map(|ray| ray.mesh_triangles().map(move |t| (*ray, t)))
        .collect();
    if rays.len() > 1 {
        met.sort_by_key(|&(_, t)| t);
    }
    let mut faces = Vec::new();
    for (ray, (object, triangle)) in met {
        let mut found = ctx.state.faces.iter();
        let Some(face) = found.find(|f| (f.object, f.triangle) == (object, triangle)) else {
            continue;
        };
        let part = tree.part_name(object, Some(triangle));
        let line = match face.quote() {
            Ok(Quote { file, line, text }) => {
                // A shadow ray may meet several: each is named.
                let named = ray.hit.is_none().then(|| part.into_owned());
                let place = named
                    .into_iter()
                    .chain([format!("from {file}"), format!("line {line}:")]);
                FaceNote {
                    place: place.collect(),
                    text: Some(text),
                }
            }
            Err(why) => FaceNote {
                place: vec![why],
                text: None,
            },
        };
        // Why lines are not looked up is said once, not for each triangle.
        if !faces.contains(&line) {
            faces.push(line);
        }
    }
    faces
}

/// The comparison of the pinned tree with the current one: two trees side by side, each
/// in half of the room, so its lines are cut (with an ellipsis) rather than wrapped
/// under each other; in a narrow panel one under the other, each line wrapped.
fn comparison<'a>(ctx: &Context, room: usize) -> Option<(String, Vec<Line<'a>>)> {
    let diff = ctx.state.comparison.as_ref()?;
    let title = " Pinned tree against now (c: unpin) ".to_string();
    // The tree shown or the one pinned is the question's: all its numbers would show.
    let state = ctx.state;
    let pinned = state.pinned.as_ref().map(|r| r.tree.pixel);
    let pinned_kept = state
        .waiting_pixel()
        .is_some_and(|(x, y)| pinned == Some([x, y]));
    if state.keeping().is_some() || pinned_kept {
        return Some((title, vec![Line::raw(KEPT)]));
    }
    let text = state.hidden(&diff.text_within(room)).into_owned();
    let lines = text
        .lines()
        .flat_map(|l| {
            if room < SIDE_BY_SIDE {
                fit::hang(l, room)
            } else {
                vec![fit::clip(l, room).into_owned()]
            }
        })
        .map(Line::raw)
        .collect();
    Some((title, lines))
}

/// The lesson's text, its probe pixels and its exercises.
fn lesson<'a>(ctx: &Context, room: usize) -> Option<(String, Vec<Line<'a>>)> {
    let lesson = ctx.state.scene.lesson.as_ref()?;
    let title = format!(" Lesson {}: {} ", lesson.number, lesson.title);
    // Quoted numbers show as numbers, without the marks that name their quantity.
    let shown = |text: &str| ctx.state.lesson_text(text, None).into_owned();
    let mut lines: Vec<Line> = reflow(&lesson.text)
        .into_iter()
        .flat_map(|l| {
            let l = shown(&l);
            // An indented line (a formula, a line of pseudo-code), its runs of spaces
            // kept, goes on two columns under its own indent on a narrow panel, not at
            // the panel's edge.
            if l.starts_with(char::is_whitespace) {
                fit::hang(&l, room)
            } else {
                prose::wrap(&l, room)
            }
        })
        .map(Line::raw)
        .collect();
    if !lesson.probes.is_empty() {
        lines.push(Line::raw(""));
        lines.push(Line::styled(
            "Probe pixels (g jumps to the next):",
            theme::TITLE,
        ));
        for (i, probe) in lesson.probes.iter().enumerate() {
            let here = ctx.state.probe_here().map(|(index, _, _)| index);
            let style = if here == Some(i) {
                theme::SELECTED
            } else {
                Style::new()
            };
            let (x, y) = probe.pixel;
            let note = format!("{}. {x},{y}: {}", i + 1, ctx.state.probe_note(probe));
            lines.extend(
                prose::wrap(&note, room)
                    .into_iter()
                    .map(|l| Line::styled(l, style)),
            );
        }
    }
    if !lesson.exercises.is_empty() {
        lines.push(Line::raw(""));
        lines.push(Line::styled("Exercises:", theme::TITLE));
        for (i, exercise) in lesson.exercises.iter().enumerate() {
            let exercise = format!("{}. {}", i + 1, shown(exercise));
            lines.extend(prose::wrap(&exercise, room).into_iter().map(Line::raw));
        }
    }
    Some((title, lines))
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
