//! The ray tree as text a person reads: what `raytree tree` prints and the snapshot tests
//! keep, and the one-line summary of a ray that every view of the tree shows.

use super::details::node_details;
use super::format::{number, vector};
use super::shadow::reaching;
use super::{MAX_NODES, MAX_TESTS, Outcome, RayNode, RayTree};
use crate::geometry::ShapeTest;
use crate::trace::RayKind;
use std::fmt::Write;

/// One line for a ray: its kind, depth, and what became of it, with its key numbers: the
/// hit's t (and a sphere's discriminant Δ), a shadow ray's visibility, the indices of
/// refraction at a transparent hit (and total internal reflection).
pub fn node_summary(tree: &RayTree, node: &RayNode) -> String {
    summary_of(tree, node, true)
}

/// [`node_summary`] without the depth (`primary: hit …`), for a row whose indent shows
/// it in a panel short of room.
pub fn node_summary_without_depth(tree: &RayTree, node: &RayNode) -> String {
    summary_of(tree, node, false)
}

/// What a ray is, as its summary begins: its kind, depth, weight and light
/// (`reflected d2 w0.8000`, `shadow d1 → lamp`), without what it met.
pub fn ray_label(tree: &RayTree, node: &RayNode) -> String {
    label_of(tree, node, true)
}

fn label_of(tree: &RayTree, node: &RayNode, depth: bool) -> String {
    let mut line = node.kind.name().to_string();
    if depth {
        let _ = write!(line, " d{}", node.depth);
    }
    if matches!(node.kind, RayKind::Reflected | RayKind::Refracted) {
        let _ = write!(line, " w{}", number(node.weight));
    }
    if let Some(light) = node.light {
        let _ = write!(line, " → {}", tree.light_name(light));
        if let Some(sample) = node.sample {
            let _ = write!(line, " #{sample}");
        }
    }
    line
}

fn summary_of(tree: &RayTree, node: &RayNode, depth: bool) -> String {
    let mut line = label_of(tree, node, depth);
    let _ = write!(line, ": {}", node.outcome.describe());
    if node.outcome == Outcome::Pruned {
        let _ = write!(
            line,
            " ({} < {})",
            number(node.path_weight),
            number(tree.min_weight)
        );
    }
    match node.outcome {
        Outcome::Hit => {
            if let Some(hit) = &node.hit {
                let _ = write!(
                    line,
                    " {} t={}",
                    tree.part_name(hit.object, hit.triangle),
                    number(hit.t)
                );
                let sphere = node.tests.iter().rev().find_map(|t| match t.test {
                    ShapeTest::Sphere(s) if t.object == hit.object => Some(s),
                    _ => None,
                });
                if let Some(sphere) = sphere {
                    let _ = write!(line, " Δ={}", number(sphere.discriminant));
                }
            }
        }
        _ if !node.blockers.is_empty() => {
            let names: Vec<String> = node
                .blockers
                .iter()
                .map(|b| {
                    let again = if b.repeats.is_some() {
                        " (same crossing)"
                    } else {
                        ""
                    };
                    let name = tree.part_name(b.object, b.triangle);
                    format!("{name} t={}{again}", number(b.t))
                })
                .collect();
            // A clear ray with blockers passed through objects that let all light through.
            let how = if node.outcome == Outcome::Clear {
                "through"
            } else {
                "by"
            };
            let _ = write!(line, " {how} {}", names.join(", "));
        }
        _ => {}
    }
    if node.kind == RayKind::Shadow && node.outcome != Outcome::Cut {
        let _ = write!(line, " vis={}", number(node.visibility()));
    }
    if let Some(refraction) = node.refraction {
        let _ = write!(
            line,
            " n={}→{}",
            number(refraction.n1),
            number(refraction.n2)
        );
        if refraction.total_internal_reflection {
            line.push_str(" [TIR]");
        }
    }
    line
}

/// One line for all the shadow rays from `node`'s hit to a distributed `light`:
/// `shadow d1 → tube: 9 of 16 reach → visibility 0.5625`.
pub fn light_group_summary(tree: &RayTree, node: &RayNode, light: usize) -> String {
    let Some(term) = node.lighting.iter().find(|t| t.light == light) else {
        return String::new();
    };
    format!(
        "shadow d{} → {}: {} of {} reach → visibility {}",
        node.depth,
        tree.light_name(light),
        reaching(node, light),
        term.samples,
        number(term.visibility)
    )
}

/// What the tree's colour is of: the pixel, or (with anti-aliasing) one of its primary
/// rays, whose colours the pixel's is the weighted sum of.
pub(super) fn colour_of(tree: &RayTree) -> &'static str {
    match tree.sample {
        Some(_) => "this ray's colour",
        None => "colour",
    }
}

/// The whole tree, indented by depth in the tree: what `raytree tree` prints.
pub fn to_text(tree: &RayTree) -> String {
    let mut out = format!(
        "pixel {},{} of {}x{} (max depth {}): {} {}\n",
        tree.pixel[0],
        tree.pixel[1],
        tree.image[0],
        tree.image[1],
        tree.max_depth,
        colour_of(tree),
        vector(tree.root.color)
    );
    if let Some(s) = &tree.sample {
        let [u, v] = s.place.position;
        let _ = writeln!(
            out,
            "(primary ray {} of the pixel's {}, through ({}, {}) of the pixel, weight {}: the pixel's colour is {})",
            s.index + 1,
            s.count,
            number(u),
            number(v),
            number(s.place.weight),
            vector(s.pixel_color)
        );
    }
    if tree.unfinished {
        out.push_str(
            "(unfinished: the tracer stopped at its work budget; later rays were not traced and the colour is not the image's)\n",
        );
    }
    if tree.truncated {
        let _ = writeln!(
            out,
            "(truncated: a tree keeps at most {} rays and {} object tests)",
            MAX_NODES, MAX_TESTS
        );
    }
    write_node(&mut out, tree, &tree.root, 0);
    out
}

fn write_node(out: &mut String, tree: &RayTree, node: &RayNode, level: usize) {
    let pad = "    ".repeat(level);
    let _ = writeln!(out, "{pad}[{}] {}", node.id, node_summary(tree, node));
    for line in node_details(tree, node) {
        let _ = writeln!(out, "{pad}  | {line}");
    }
    for child in node.children() {
        write_node(out, tree, child, level + 1);
    }
}
