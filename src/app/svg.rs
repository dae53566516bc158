//! Figures for slides and handouts: a pixel's ray tree (like the paper's Figure 7) and
//! its ray diagram (like Figures 4 and 6) as SVG text.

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
pub fn diagram_svg(scene: &Scene, tree: &RayTree, view: View) -> String {
    const WIDTH: f64 = 900.0;
    let section = Section::through(scene, tree, view);
    let figures = diagram::figures(scene, tree, &section);
    let (lo, hi) = diagram::ray_bounds(&figures);
    let scale = WIDTH / (hi.x - lo.x);
    let height = ((hi.y - lo.y) * scale).clamp(300.0, 1400.0);
    // Scene units to SVG pixels; y grows downwards in SVG.
    let map = |p: DVec2| DVec2::new((p.x - lo.x) * scale, height - (p.y - lo.y) * scale);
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
        let (a, b) = (map(a), map(b));
        let _ = writeln!(
            svg,
            "<line x1=\"{:.1}\" y1=\"{:.1}\" x2=\"{:.1}\" y2=\"{:.1}\" stroke=\"{color}\"{extra}/>",
            a.x, a.y, b.x, b.y
        );
    };
    let label = |svg: &mut String, at: DVec2, text: &str, color: &str| {
        let p = map(at);
        let _ = writeln!(
            svg,
            "<text x=\"{:.1}\" y=\"{:.1}\" {FONT} font-size=\"12\" fill=\"{color}\">{}</text>",
            p.x + 4.0,
            p.y - 4.0,
            escape(text)
        );
    };
    for figure in &figures {
        match figure {
            Figure::Circle {
                name,
                center,
                radius,
                cut,
            } => {
                let c = map(*center);
                let dash = if *cut {
                    ""
                } else {
                    " stroke-dasharray=\"4,4\""
                };
                let _ = writeln!(
                    svg,
                    "<circle cx=\"{:.1}\" cy=\"{:.1}\" r=\"{:.1}\" fill=\"none\" stroke=\"#555\"{dash}/>",
                    c.x,
                    c.y,
                    radius * scale
                );
                label(&mut svg, *center + DVec2::new(0.0, *radius), name, "#555");
            }
            Figure::Segment { name, from, to, .. } => {
                line(&mut svg, *from, *to, "#555", " stroke-width=\"2\"");
                label(&mut svg, (*from + *to) / 2.0, name, "#555");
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
            // Short rays go unlabelled: many leave each hit point.
            if (ray.to - ray.from).length() * scale < 60.0 {
                continue;
            }
            let mark = if ray.projected { " ⊥" } else { "" };
            label(
                &mut svg,
                ray.from.lerp(ray.to, 0.5),
                &format!("[{}] {}{mark}", ray.node, ray.kind.name()),
                color,
            );
        }
    }
    for figure in &figures {
        match figure {
            Figure::Light {
                name,
                at,
                off_plane,
            } => {
                let p = map(*at);
                let _ = writeln!(
                    svg,
                    "<circle cx=\"{:.1}\" cy=\"{:.1}\" r=\"5\" fill=\"#e6b800\"/>",
                    p.x, p.y
                );
                let text = if *off_plane {
                    format!("{name} (off the plane)")
                } else {
                    name.clone()
                };
                label(&mut svg, *at, &text, "#8a6d00");
            }
            Figure::Eye { at } => {
                let p = map(*at);
                let _ = writeln!(
                    svg,
                    "<circle cx=\"{:.1}\" cy=\"{:.1}\" r=\"5\" fill=\"#222\"/>",
                    p.x, p.y
                );
                label(&mut svg, *at, "eye", "#222");
            }
            _ => {}
        }
    }
    svg.push_str("</g>\n</svg>\n");
    svg
}
