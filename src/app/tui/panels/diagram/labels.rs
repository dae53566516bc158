//! The diagram's words: the labels of its rays, eye, lights and objects, placed so that
//! none covers another, and the legend under it.

use super::{DiagramLayout, circle_color, ray_color};
use crate::app::tui::fit;
use crate::app::tui::theme;
use crate::diagram::Figure;
use crate::diagram::labels::{LabelRequest, place};
use crate::trace::RayKind;
use glam::DVec2;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Style};
use ratatui::text::{Line, Span};

/// Rays shorter than this many cells are drawn without a label (unless selected): where
/// many rays leave one point their labels would only crowd each other out.
const LABEL_CELLS: f64 = 6.0;

/// The labels of the diagram, placed so that none covers another: the selected ray's
/// first, then the eye, the lights, the objects and the other rays; those that find no
/// room are left out, and so are those of points outside the view. `selected` is the
/// selected ray and, when a distributed light's row is selected (its first ray), the ids
/// that row names.
pub(super) fn draw_labels(
    layout: &DiagramLayout,
    (selected, ids): (usize, Option<&str>),
    area: Rect,
    buf: &mut Buffer,
) {
    let (width, height) = (f64::from(area.width.max(1)), f64::from(area.height.max(1)));
    let cell_of = |p: DVec2| {
        let fx = (p.x - layout.x[0]) / (layout.x[1] - layout.x[0]);
        let fy = (layout.y[1] - p.y) / (layout.y[1] - layout.y[0]);
        ((fx * width).floor(), (fy * height).floor())
    };
    // Scene units per cell, to leave out labels of rays too short to carry one.
    let cell = (layout.x[1] - layout.x[0]) / width;
    let mut labels: Vec<(u8, String, DVec2, Color)> = Vec::new();
    for figure in &layout.figures {
        let label = match figure {
            Figure::Ray(ray) => {
                let mark = if ray.projected { "⊥" } else { "" };
                let chosen = ray.node == selected;
                if !chosen && (ray.grouped || (ray.to - ray.from).length() < LABEL_CELLS * cell) {
                    continue;
                }
                let text = if chosen {
                    let ids = ids.map_or_else(|| format!("[{}]", ray.node), str::to_string);
                    format!("{ids} {}{mark}", ray.kind.name())
                } else {
                    format!("{}{mark}", ray.node)
                };
                let priority = if chosen { 0 } else { 4 };
                (
                    priority,
                    text,
                    ray.from.lerp(ray.to, 0.5),
                    ray_color(ray, chosen),
                )
            }
            Figure::Eye { at } => (
                1,
                "◉ eye".to_string(),
                *at,
                theme::ray_color(RayKind::Primary, false),
            ),
            Figure::Light {
                name,
                at,
                off_plane,
                ..
            } => {
                let off = if *off_plane { " (off plane)" } else { "" };
                (2, format!("✶ {name}{off}"), *at, theme::DIAGRAM_LIGHT)
            }
            Figure::Circle {
                name,
                center,
                radius,
                cut,
            } => (
                3,
                name.clone(),
                *center + DVec2::new(0.0, *radius),
                circle_color(*cut),
            ),
            Figure::Segment { name, .. } if name.is_empty() => continue,
            Figure::Segment { name, from, to, .. } => {
                (3, name.clone(), (*from + *to) / 2.0, theme::DIAGRAM_DIM)
            }
            Figure::ImagePlane { .. } => continue,
        };
        labels.push(label);
    }
    labels.retain(|(_, _, at, _)| {
        let (x, y) = cell_of(*at);
        (0.0..width).contains(&x) && (0.0..height).contains(&y)
    });
    labels.sort_by_key(|(priority, ..)| *priority);
    let requests: Vec<LabelRequest> = labels
        .iter()
        .map(|(_, text, at, _)| {
            let (x, y) = cell_of(*at);
            LabelRequest {
                width: fit::width(text) as i32,
                anchor: (x as i32, y as i32),
            }
        })
        .collect();
    // The curves and rays are drawn already: a label goes where they are not, if it can.
    let inked = |x: i32, y: i32| {
        let cell = (area.x + x as u16, area.y + y as u16);
        buf.cell(cell).is_some_and(|c| c.symbol() != " ")
    };
    let places = place(
        &requests,
        i32::from(area.width),
        i32::from(area.height),
        inked,
    );
    for ((_, text, _, color), spot) in labels.iter().zip(places) {
        if let Some((x, y)) = spot {
            buf.set_string(
                area.x + x as u16,
                area.y + y as u16,
                text,
                Style::new().fg(*color),
            );
        }
    }
}

/// The legend, whole: its entries in as many lines as the width needs.
pub(super) fn legend_lines(width: u16) -> Vec<Line<'static>> {
    let entries = [
        ("━ primary", theme::ray_color(RayKind::Primary, false)),
        ("━ reflected", theme::ray_color(RayKind::Reflected, false)),
        ("━ refracted", theme::ray_color(RayKind::Refracted, false)),
        ("━ shadow", theme::ray_color(RayKind::Shadow, false)),
        ("━ blocked", theme::ray_color(RayKind::Shadow, true)),
        ("╍ ⊥ off the plane", theme::DIAGRAM_DIM),
    ];
    let mut lines: Vec<Line> = vec![Line::default()];
    for (text, color) in entries {
        let line = lines.last_mut().expect("one line at least");
        if line.width() > 0 && line.width() + 1 + fit::width(text) > usize::from(width) {
            lines.push(Line::default());
        }
        let line = lines.last_mut().expect("one line at least");
        if line.width() > 0 {
            line.spans.push(Span::raw(" "));
        }
        line.spans.push(Span::styled(text, color));
    }
    lines
}
