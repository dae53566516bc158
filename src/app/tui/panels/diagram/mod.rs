//! The ray diagram panel: the picked pixel's rays in a cross-section of the scene, drawn
//! with Braille dots on ratatui's Canvas. It takes the place of the preview (`d`).

mod labels;

use crate::app::tui::component::{Action, Component, Context, Handled, Hint, panel};
use crate::app::tui::layout::inner;
use crate::app::tui::theme;
use crate::app::tui::tree_list::LightGroup;
use crate::diagram::{self, Figure, RaySegment, Section, View};
use glam::DVec2;
use labels::{draw_labels, legend_lines};
use ratatui::buffer::Buffer;
use ratatui::crossterm::event::{KeyCode, KeyEvent};
use ratatui::layout::{Position, Rect};
use ratatui::style::Color;
use ratatui::symbols::Marker;
use ratatui::widgets::canvas::{Canvas, Circle, Context as Paint, Line};
use ratatui::widgets::{Clear, Widget};

/// Zoom and pan of the diagram, and which section is shown.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DiagramPanel {
    /// Which plane through the primary ray is drawn.
    pub view: View,
    /// 1 fits the rays of the tree; 2 shows half as much.
    pub zoom: f64,
    /// Offset of the view's centre, in fractions of the fitted view's size.
    pub pan: DVec2,
}

impl Default for DiagramPanel {
    fn default() -> Self {
        DiagramPanel {
            view: View::Side,
            zoom: 1.0,
            pan: DVec2::ZERO,
        }
    }
}

/// The diagram's figures and the scene-unit bounds that fill a panel of `inner` cells.
pub struct DiagramLayout {
    /// What is drawn.
    pub figures: Vec<Figure>,
    /// The scene-unit range across the panel.
    pub x: [f64; 2],
    /// The scene-unit range up the panel.
    pub y: [f64; 2],
}

impl DiagramPanel {
    /// Where the figures of the current tree go in a panel whose inside is `inner`.
    pub fn layout(&self, ctx: &Context, inner: Rect) -> DiagramLayout {
        let scene = &ctx.state.scene;
        let figures = match &ctx.state.recording {
            Some(recording) => {
                let section = Section::through(scene, &recording.tree, self.view);
                diagram::figures(scene, &recording.tree, &section)
            }
            None => Vec::new(),
        };
        let (lo, hi) = diagram::ray_bounds(&figures);
        let size = hi - lo;
        let centre = (lo + hi) / 2.0 + self.pan * size;
        let mut half = size / 2.0 / self.zoom;
        // Braille dots are square when a cell is twice as tall as wide: 2×4 dots a cell.
        let dots = DVec2::new(
            f64::from(inner.width.max(1)) * 2.0,
            f64::from(inner.height.max(1)) * 4.0,
        );
        let per_dot = (half.x / dots.x).max(half.y / dots.y);
        half = dots * per_dot;
        DiagramLayout {
            figures,
            x: [centre.x - half.x, centre.x + half.x],
            y: [centre.y - half.y, centre.y + half.y],
        }
    }

    /// The ray nearest a click at `at` in the panel's inside, if it is near.
    fn ray_at(&self, ctx: &Context, inner: Rect, at: Position) -> Option<usize> {
        let layout = self.layout(ctx, inner);
        let fx = (f64::from(at.x.checked_sub(inner.x)?) + 0.5) / f64::from(inner.width);
        let fy = (f64::from(at.y.checked_sub(inner.y)?) + 0.5) / f64::from(inner.height);
        let p = DVec2::new(
            layout.x[0] + fx * (layout.x[1] - layout.x[0]),
            layout.y[1] - fy * (layout.y[1] - layout.y[0]),
        );
        // Within two cells' width of the click.
        let reach = 2.0 * (layout.x[1] - layout.x[0]) / f64::from(inner.width);
        layout
            .figures
            .iter()
            .filter_map(|f| match f {
                Figure::Ray(r) => Some((distance_to_segment(p, r.from, r.to), r.node)),
                _ => None,
            })
            .filter(|(d, _)| *d <= reach)
            .min_by(|a, b| a.0.total_cmp(&b.0))
            .map(|(_, node)| node)
    }
}

/// The panel's keys.
const HINTS: &[Hint] = &[
    Hint::new("hjkl", "pan", "pan the diagram (also the arrows)"),
    Hint::new("+ -", "zoom", "zoom in and out (0: fit the rays again)"),
    Hint::new("s", "side/top", "side view / top view"),
    Hint::new("click", "select", "select the ray under the pointer"),
];

impl Component for DiagramPanel {
    fn draw(&self, ctx: &Context, area: Rect, buf: &mut Buffer) {
        let view = match self.view {
            View::Side => "side",
            View::Top => "top",
        };
        let (x, y) = ctx.state.cursor;
        let block = panel(
            &format!(" Ray diagram of pixel {x},{y}, {view} view "),
            ctx,
            area,
        );
        let inner = block.inner(area);
        let layout = self.layout(ctx, inner);
        let selected = ctx.selected;
        // A distributed light's row selected: all its rays are drawn as chosen, and the
        // label on the first names them all.
        let tree = ctx.state.recording.as_ref().map(|r| &r.tree);
        let group = tree.and_then(|t| LightGroup::at(t, &ctx.selected_row));
        let highlighted: Vec<usize> = match &group {
            Some(group) => group.rays.iter().map(|r| r.id).collect(),
            None => vec![selected],
        };
        let ids = group.map(|g| g.ids());
        Canvas::default()
            .block(block)
            .marker(Marker::Braille)
            .x_bounds(layout.x)
            .y_bounds(layout.y)
            .paint(|paint| {
                for figure in &layout.figures {
                    draw_scene_figure(paint, figure);
                }
                paint.layer();
                // Rays over the scene, the selected ones last so that they show on top.
                let rays = layout.figures.iter().filter_map(|f| match f {
                    Figure::Ray(r) => Some(r),
                    _ => None,
                });
                let (chosen, others): (Vec<&RaySegment>, Vec<&RaySegment>) =
                    rays.partition(|r| highlighted.contains(&r.node));
                for ray in others.iter().chain(&chosen) {
                    draw_ray(paint, ray, highlighted.contains(&ray.node));
                }
            })
            .render(area, buf);
        let legend = legend_lines(inner.width);
        let drawing = Rect {
            height: inner.height.saturating_sub(legend.len() as u16),
            ..inner
        };
        draw_labels(&layout, (selected, ids.as_deref()), drawing, buf);
        for (i, line) in legend.into_iter().enumerate() {
            let row = Rect {
                y: drawing.bottom() + i as u16,
                height: 1,
                ..inner
            };
            // The legend's rows hold the legend only, not rays drawn under it.
            Clear.render(row, buf);
            line.style(theme::KEY_LABEL).render(row, buf);
        }
    }

    fn hints(&self) -> &'static [Hint] {
        HINTS
    }

    fn on_key(&mut self, key: KeyEvent, _ctx: &Context) -> Handled {
        let step = 0.1 / self.zoom;
        match key.code {
            KeyCode::Left | KeyCode::Char('h') => self.pan.x -= step,
            KeyCode::Right | KeyCode::Char('l') => self.pan.x += step,
            KeyCode::Up | KeyCode::Char('k') => self.pan.y += step,
            KeyCode::Down | KeyCode::Char('j') => self.pan.y -= step,
            KeyCode::Char('+') | KeyCode::Char('=') => self.zoom *= 1.25,
            KeyCode::Char('-') => self.zoom = (self.zoom / 1.25).max(0.05),
            KeyCode::Char('0') => {
                *self = DiagramPanel {
                    view: self.view,
                    ..DiagramPanel::default()
                }
            }
            KeyCode::Char('s') => {
                self.view = match self.view {
                    View::Side => View::Top,
                    View::Top => View::Side,
                }
            }
            _ => return Handled::No,
        }
        Handled::Yes
    }

    fn on_click(&mut self, at: Position, area: Rect, ctx: &Context) -> Handled {
        match self.ray_at(ctx, inner(area), at) {
            Some(node) => Handled::Do(Action::SelectRay(node)),
            None => Handled::No,
        }
    }
}

fn distance_to_segment(p: DVec2, a: DVec2, b: DVec2) -> f64 {
    let ab = b - a;
    let t = if ab.length_squared() > 0.0 {
        ((p - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (a + t * ab - p).length()
}

/// A sphere the plane cuts is drawn plain; one it misses, seen along the normal, dim.
fn circle_color(cut: bool) -> Color {
    if cut {
        theme::DIAGRAM_SCENE
    } else {
        theme::DIAGRAM_DIM
    }
}

fn draw_scene_figure(ctx: &mut Paint, figure: &Figure) {
    match figure {
        Figure::Circle {
            center,
            radius,
            cut,
            ..
        } => {
            let color = circle_color(*cut);
            ctx.draw(&Circle {
                x: center.x,
                y: center.y,
                radius: *radius,
                color,
            });
        }
        Figure::Segment { from, to, .. } => line(ctx, *from, *to, theme::DIAGRAM_SCENE),
        Figure::Light { outline, .. } => {
            for (k, &from) in outline.iter().enumerate() {
                line(
                    ctx,
                    from,
                    outline[(k + 1) % outline.len()],
                    theme::DIAGRAM_LIGHT,
                );
            }
        }
        Figure::ImagePlane { from, to } => line(ctx, *from, *to, theme::DIAGRAM_DIM),
        Figure::Eye { .. } | Figure::Ray(_) => {}
    }
}

fn line(ctx: &mut Paint, from: DVec2, to: DVec2, color: Color) {
    ctx.draw(&Line {
        x1: from.x,
        y1: from.y,
        x2: to.x,
        y2: to.y,
        color,
    });
}

fn draw_ray(ctx: &mut Paint, ray: &RaySegment, selected: bool) {
    let color = ray_color(ray, selected);
    // Projections of rays that leave the plane are dashed: the picture must not pass
    // them off as lying in it.
    let pieces = if ray.projected { 12 } else { 1 };
    for i in (0..pieces).step_by(if ray.projected { 2 } else { 1 }) {
        let a = ray.from.lerp(ray.to, i as f64 / pieces as f64);
        let b = ray.from.lerp(ray.to, (i + 1) as f64 / pieces as f64);
        ctx.draw(&Line {
            x1: a.x,
            y1: a.y,
            x2: b.x,
            y2: b.y,
            color,
        });
    }
}

fn ray_color(ray: &RaySegment, selected: bool) -> Color {
    if selected {
        theme::DIAGRAM_SELECTED
    } else {
        theme::ray_color(ray.kind, ray.blocked)
    }
}
