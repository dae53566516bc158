//! Figures for slides and handouts: a pixel's ray tree (like the paper's Figure 7) and
//! its ray diagram (like Figures 4 and 6) as SVG text.

use crate::diagram::labels::{self, LabelRequest};
use crate::diagram::{self, Figure, Section, View};
use crate::printable;
use crate::scene::Scene;
use crate::trace::RayKind;
use crate::tree::{Outcome, RayNode, RayTree, node_summary, vector};
use glam::DVec2;
use std::fmt::Write;

const FONT: &str = "font-family=\"DejaVu Sans Mono, monospace\"";

fn kind_color(kind: RayKind, blocked: bool) -> &'static str {
    match kind {
        RayKind::Primary => "#222222",
        RayKind::Reflected => "#1f5fbf",
        RayKind::Refracted => "#1d8a3a",
        RayKind::Shadow if blocked => "#c0392b",
        RayKind::Shadow => "#888888",
    }
}

/// Escape text for an SVG text node or attribute. Control characters, which XML does not
/// allow even as references, are shown as escapes.
fn escape(text: &str) -> String {
    printable::line(text)
        .replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Where each node goes: leaves side by side in trace order, parents centred above.
fn place(
    node: &RayNode,
    level: usize,
    next_leaf: &mut f64,
    out: &mut Vec<(usize, f64, usize)>,
) -> f64 {
    let children: Vec<f64> = node
        .children()
        .map(|c| place(c, level + 1, next_leaf, out))
        .collect();
    let x = if children.is_empty() {
        *next_leaf += 1.0;
        *next_leaf - 1.0
    } else {
        children.iter().sum::<f64>() / children.len() as f64
    };
    out.push((node.id, x, level));
    x
}

/// The tree as boxes (rays that hit or miss) and ellipses (shadow rays), joined by edges
/// labelled S (shadow), R (reflected) and T (transmitted).
pub fn tree_svg(tree: &RayTree) -> String {
    const COLUMN: f64 = 250.0;
    const ROW: f64 = 90.0;
    let mut places = Vec::new();
    let mut leaves = 0.0;
    place(&tree.root, 0, &mut leaves, &mut places);
    let depth = places.iter().map(|p| p.2).max().unwrap_or(0);
    let at = |id: usize| {
        let (_, x, level) = places
            .iter()
            .find(|p| p.0 == id)
            .copied()
            .unwrap_or((0, 0.0, 0));
        (40.0 + x * COLUMN + COLUMN / 2.0, 70.0 + level as f64 * ROW)
    };
    let width = 80.0 + leaves.max(1.0) * COLUMN;
    let height = 110.0 + depth as f64 * ROW;
    let mut svg = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width:.0}\" height=\"{height:.0}\" viewBox=\"0 0 {width:.0} {height:.0}\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<text x=\"20\" y=\"24\" {FONT} font-size=\"14\">pixel {},{}: colour {}</text>\n",
        tree.pixel[0],
        tree.pixel[1],
        vector(tree.root.color)
    );
    for node in tree.nodes() {
        let (x, y) = at(node.id);
        for child in node.children() {
            let (cx, cy) = at(child.id);
            let (label, dash) = match child.kind {
                RayKind::Shadow => ("S", " stroke-dasharray=\"5,4\""),
                RayKind::Reflected => ("R", ""),
                _ => ("T", ""),
            };
            let color = kind_color(child.kind, false);
            let _ = writeln!(
                svg,
                "<line x1=\"{x:.1}\" y1=\"{:.1}\" x2=\"{cx:.1}\" y2=\"{:.1}\" stroke=\"{color}\" stroke-width=\"1.5\"{dash}/>\n<text x=\"{:.1}\" y=\"{:.1}\" {FONT} font-size=\"12\" fill=\"{color}\">{label}</text>",
                y + 18.0,
                cy - 18.0,
                (x + cx) / 2.0 + 6.0,
                (y + cy) / 2.0
            );
        }
    }
    for node in tree.nodes() {
        let (x, y) = at(node.id);
        let blocked = matches!(node.outcome, Outcome::Blocked | Outcome::Attenuated);
        let color = kind_color(node.kind, blocked);
        let shape = if node.kind == RayKind::Shadow {
            format!(
                "<ellipse cx=\"{x:.1}\" cy=\"{y:.1}\" rx=\"115\" ry=\"18\" fill=\"white\" stroke=\"{color}\"/>"
            )
        } else {
            format!(
                "<rect x=\"{:.1}\" y=\"{:.1}\" width=\"230\" height=\"36\" rx=\"4\" fill=\"white\" stroke=\"{color}\"/>",
                x - 115.0,
                y - 18.0
            )
        };
        let summary = node_summary(tree, node);
        let (first, rest) = summary.split_once(": ").unwrap_or((&summary, ""));
        let _ = writeln!(
            svg,
            "{shape}\n<text x=\"{x:.1}\" y=\"{:.1}\" {FONT} font-size=\"12\" text-anchor=\"middle\" fill=\"{color}\">[{}] {}</text>\n<text x=\"{x:.1}\" y=\"{:.1}\" {FONT} font-size=\"11\" text-anchor=\"middle\">{}</text>",
            y - 3.0,
            node.id,
            escape(first),
            y + 12.0,
            escape(rest)
        );
    }
    svg.push_str("</svg>\n");
    svg
}

/// The ray diagram: the section through the pixel's primary ray, fitted to the rays.
/// Everything drawn lies inside the viewBox: segments are clipped to it, a light or the
/// eye beyond it is marked on its edge (where a shadow ray to the light leaves it, or
/// toward it from the centre), and labels are placed so that none
/// covers another (those without room are left out).
pub fn diagram_svg(scene: &Scene, tree: &RayTree, view: View) -> String {
    const WIDTH: f64 = 900.0;
    // A label's character cell at font-size 12 in a monospaced font.
    const CELL: DVec2 = DVec2::new(7.5, 15.0);
    let section = Section::through(scene, tree, view);
    let figures = diagram::figures(scene, tree, &section);
    let (lo, hi) = diagram::ray_bounds(&figures);
    let scale = WIDTH / (hi.x - lo.x);
    let height = ((hi.y - lo.y) * scale).clamp(300.0, 1400.0);
    let size = DVec2::new(WIDTH, height);
    // Scene units to SVG pixels; y grows downwards in SVG.
    let map = |p: DVec2| DVec2::new((p.x - lo.x) * scale, height - (p.y - lo.y) * scale);
    let unmap = |p: DVec2| DVec2::new(p.x / scale + lo.x, (height - p.y) / scale + lo.y);
    let view_name = match view {
        View::Side => "side view: the plane of the primary ray and the camera's up",
        View::Top => "top view: the plane of the primary ray and the camera's right",
    };
    let mut svg = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{WIDTH:.0}\" height=\"{:.0}\" viewBox=\"0 0 {WIDTH:.0} {:.0}\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<clipPath id=\"view\"><rect width=\"{WIDTH:.0}\" height=\"{height:.0}\"/></clipPath>\n<text x=\"12\" y=\"{:.0}\" {FONT} font-size=\"12\">pixel {},{}, {view_name}; dashed: projected from off the plane</text>\n<g clip-path=\"url(#view)\">\n",
        height + 30.0,
        height + 30.0,
        height + 20.0,
        tree.pixel[0],
        tree.pixel[1]
    );
    let line = |svg: &mut String, a: DVec2, b: DVec2, color: &str, extra: &str| {
        if let Some((a, b)) = clip(map(a), map(b), size) {
            let _ = writeln!(
                svg,
                "<line x1=\"{:.1}\" y1=\"{:.1}\" x2=\"{:.1}\" y2=\"{:.1}\" stroke=\"{color}\"{extra}/>",
                a.x, a.y, b.x, b.y
            );
        }
    };
    // Labels, the most important first: (text, the point it names, colour).
    let mut labels: Vec<(u8, String, DVec2, &str)> = Vec::new();
    for figure in &figures {
        match figure {
            Figure::Circle {
                name,
                center,
                radius,
                cut,
            } => {
                let c = map(*center);
                let r = radius * scale;
                // A circle wholly outside the view is not drawn at all.
                if c.x + r < 0.0 || c.y + r < 0.0 || c.x - r > WIDTH || c.y - r > height {
                    continue;
                }
                let dash = if *cut {
                    ""
                } else {
                    " stroke-dasharray=\"4,4\""
                };
                let _ = writeln!(
                    svg,
                    "<circle cx=\"{:.1}\" cy=\"{:.1}\" r=\"{r:.1}\" fill=\"none\" stroke=\"#555\"{dash}/>",
                    c.x, c.y
                );
                labels.push((3, name.clone(), *center + DVec2::new(0.0, *radius), "#555"));
            }
            Figure::Segment { name, from, to, .. } => {
                line(&mut svg, *from, *to, "#555", " stroke-width=\"2\"");
                if !name.is_empty() {
                    labels.push((3, name.clone(), (*from + *to) / 2.0, "#555"));
                }
            }
            Figure::ImagePlane { from, to } => {
                line(&mut svg, *from, *to, "#aaa", " stroke-dasharray=\"2,3\"")
            }
            _ => {}
        }
    }
    for figure in &figures {
        if let Figure::Ray(ray) = figure {
            let color = kind_color(ray.kind, ray.blocked);
            let dash = if ray.projected {
                " stroke-dasharray=\"6,4\""
            } else {
                ""
            };
            line(
                &mut svg,
                ray.from,
                ray.to,
                color,
                &format!(" stroke-width=\"1.5\"{dash}"),
            );
            // Short rays go unlabelled: many leave each hit point; so do a distributed
            // light's rays after its first. A label goes by the middle of the part in
            // view (a ray to a light far off leaves the view).
            let shown =
                clip(map(ray.from), map(ray.to), size).filter(|(a, b)| a.distance(*b) >= 60.0);
            if let Some((a, b)) = shown.filter(|_| !ray.grouped) {
                let mark = if ray.projected { " ⊥" } else { "" };
                let text = format!("[{}] {}{mark}", ray.node, ray.kind.name());
                labels.push((4, text, unmap(a.lerp(b, 0.5)), color));
            }
        }
    }
    for figure in &figures {
        let (name, at, fill, ink, priority, off_plane) = match figure {
            Figure::Light {
                name,
                at,
                off_plane,
                outline,
            } => {
                if !outline.is_empty() {
                    let points: Vec<String> = outline
                        .iter()
                        .map(|&p| {
                            let p = map(p);
                            format!("{:.1},{:.1}", p.x, p.y)
                        })
                        .collect();
                    let _ = writeln!(
                        svg,
                        "<polygon points=\"{}\" fill=\"#fff3b0\" stroke=\"#e6b800\"/>",
                        points.join(" ")
                    );
                }
                (name.clone(), *at, "#e6b800", "#8a6d00", 2, *off_plane)
            }
            Figure::Eye { at } => ("eye".to_string(), *at, "#222", "#222", 1, false),
            _ => continue,
        };
        // Beyond the view: marked on its edge where a shadow ray to it leaves the view,
        // so that the ray points at its mark; without one, on the way to it from the
        // view's centre.
        let reaching = figures.iter().find_map(|f| match f {
            Figure::Ray(ray) if ray.to.distance(at) <= 1e-9 * (1.0 + at.length()) => {
                Some(map(ray.from))
            }
            _ => None,
        });
        let (p, beyond) = onto_view(map(at), size, reaching);
        let _ = writeln!(
            svg,
            "<circle cx=\"{:.1}\" cy=\"{:.1}\" r=\"5\" fill=\"{fill}\"/>",
            p.x, p.y
        );
        let text = match (off_plane, beyond) {
            (false, false) => name,
            (true, false) => format!("{name} (off the plane)"),
            (false, true) => format!("{name} (beyond the view)"),
            (true, true) => format!("{name} (off the plane, beyond the view)"),
        };
        // The label goes by the mark, wherever that is.
        labels.push((priority, text, unmap(p), ink));
    }
    labels.sort_by_key(|(priority, ..)| *priority);
    let grid = (size / CELL).floor();
    let requests: Vec<LabelRequest> = labels
        .iter()
        .map(|(_, text, at, _)| {
            let cell = ((map(*at) + DVec2::new(6.0, -6.0)) / CELL).floor();
            LabelRequest {
                width: text.chars().count() as i32,
                anchor: (cell.x as i32, cell.y as i32),
            }
        })
        .collect();
    // An SVG's lines are not drawn in cells: its labels are kept apart from each other only.
    let places = labels::place(&requests, grid.x as i32, grid.y as i32, |_, _| false);
    for ((_, text, _, color), spot) in labels.iter().zip(places) {
        if let Some((x, y)) = spot {
            // SVG text sits on its baseline: the cell's bottom, less the descent.
            let _ = writeln!(
                svg,
                "<text x=\"{:.1}\" y=\"{:.1}\" {FONT} font-size=\"12\" fill=\"{color}\">{}</text>",
                f64::from(x) * CELL.x,
                f64::from(y + 1) * CELL.y - 3.0,
                escape(text)
            );
        }
    }
    svg.push_str("</g>\n</svg>\n");
    svg
}

/// The part of segment a–b inside the rectangle from the origin to `size`
/// (Liang–Barsky), or None when none of it is.
fn clip(a: DVec2, b: DVec2, size: DVec2) -> Option<(DVec2, DVec2)> {
    let d = b - a;
    let (mut t0, mut t1) = (0.0_f64, 1.0_f64);
    for (p, q) in [
        (-d.x, a.x),
        (d.x, size.x - a.x),
        (-d.y, a.y),
        (d.y, size.y - a.y),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let r = q / p;
            if p < 0.0 {
                t0 = t0.max(r);
            } else {
                t1 = t1.min(r);
            }
        }
    }
    (t0 <= t1).then(|| (a + t0 * d, a + t1 * d))
}

/// `p` if it lies in the view (the rectangle from the origin to `size`, less a margin for
/// a mark); else the point of the view's edge on the way to `p` from `from` (a ray's
/// start in the view, so that the mark is on the ray) or from the centre, and true.
fn onto_view(p: DVec2, size: DVec2, from: Option<DVec2>) -> (DVec2, bool) {
    const MARGIN: f64 = 6.0;
    let lo = DVec2::splat(MARGIN);
    let hi = size - MARGIN;
    let inside = |q: DVec2| q.cmpge(lo).all() && q.cmple(hi).all();
    if inside(p) {
        return (p, false);
    }
    let from = from.filter(|&q| inside(q)).unwrap_or(size / 2.0);
    let d = p - from;
    // The largest share of d that stays inside, along each axis.
    let share = [(d.x, from.x, lo.x, hi.x), (d.y, from.y, lo.y, hi.y)]
        .into_iter()
        .filter(|(v, ..)| *v != 0.0)
        .map(|(v, at, lo, hi)| {
            if v > 0.0 {
                (hi - at) / v
            } else {
                (lo - at) / v
            }
        })
        .fold(1.0_f64, f64::min);
    (from + d * share, true)
}

#[cfg(test)]
mod tests {
    use super::{clip, onto_view};
    use glam::DVec2;

    #[test]
    fn segments_are_clipped_to_the_view() {
        let size = DVec2::new(100.0, 50.0);
        let inside = (DVec2::new(10.0, 10.0), DVec2::new(20.0, 30.0));
        assert_eq!(clip(inside.0, inside.1, size), Some(inside));
        let across = clip(DVec2::new(-50.0, 25.0), DVec2::new(150.0, 25.0), size);
        assert_eq!(
            across,
            Some((DVec2::new(0.0, 25.0), DVec2::new(100.0, 25.0)))
        );
        assert_eq!(
            clip(DVec2::new(-5.0, -5.0), DVec2::new(-1.0, 60.0), size),
            None
        );
    }

    #[test]
    fn a_point_beyond_the_view_is_marked_on_its_edge() {
        let size = DVec2::new(100.0, 50.0);
        assert_eq!(
            onto_view(DVec2::new(30.0, 20.0), size, None),
            (DVec2::new(30.0, 20.0), false)
        );
        let (p, beyond) = onto_view(DVec2::new(-6413.0, 25.0), size, None);
        assert!(beyond);
        assert!((p - DVec2::new(6.0, 25.0)).length() < 1e-9, "{p}");
        let (p, _) = onto_view(DVec2::new(50.0, -374.0), size, None);
        assert!((p - DVec2::new(50.0, 6.0)).length() < 1e-9, "{p}");
        // On the way from a ray's start inside the view: (20, 30) to (80, -30) leaves
        // the inset view at y = 6, x = 44.
        let (p, _) = onto_view(DVec2::new(80.0, -30.0), size, Some(DVec2::new(20.0, 30.0)));
        assert!((p - DVec2::new(44.0, 6.0)).length() < 1e-9, "{p}");
        // A start outside the view is no way: from the centre.
        let (p, _) = onto_view(DVec2::new(50.0, -374.0), size, Some(DVec2::new(-5.0, 0.0)));
        assert!((p - DVec2::new(50.0, 6.0)).length() < 1e-9, "{p}");
    }
}
