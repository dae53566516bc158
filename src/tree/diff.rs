//! Two trees of the same pixel side by side, with the first difference marked: what an
//! edit of the scene changed in the computation.

use super::{PSEUDO_CODE, RayNode, RayTree, Recording, node_details, node_summary, step_text};
use std::fmt::Write;

/// The comparison of two trees, as text.
pub struct TreeDiff {
    /// The comparison, as `raytree diff` prints it.
    pub text: String,
    /// The first step of the computation that differs, and the ray it concerns (in A, or
    /// in B where A has no such step).
    pub first: Option<(usize, usize)>,
}

/// A ray's summary line and details, the unit compared.
fn lines(tree: &RayTree, node: &RayNode) -> Vec<String> {
    let mut out = vec![node_summary(tree, node)];
    out.extend(node_details(tree, node));
    out
}

/// Compare two recordings of a pixel: both trees' rays side by side (paired by id, the
/// order the tracer began them), `≠` beside every ray that differs; then the first step
/// of the computation, in the order the tracer did it, where the two part ways.
pub fn diff_recordings(a: &Recording, a_label: &str, b: &Recording, b_label: &str) -> TreeDiff {
    let (ta, tb) = (&a.tree, &b.tree);
    let (nodes_a, nodes_b) = (ta.nodes(), tb.nodes());
    let count = nodes_a.len().max(nodes_b.len());
    let summary = |tree: &RayTree, nodes: &[&RayNode], i: usize| {
        nodes
            .get(i)
            .map(|n| {
                format!(
                    "{}[{}] {}",
                    "  ".repeat(n.depth as usize - 1),
                    n.id,
                    node_summary(tree, n)
                )
            })
            .unwrap_or_default()
    };
    let differs = |i: usize| match (nodes_a.get(i), nodes_b.get(i)) {
        (Some(x), Some(y)) => lines(ta, x) != lines(tb, y),
        _ => true,
    };
    // The first step whose line, ray or values differ.
    let step = |r: &Recording, k: usize| {
        r.steps
            .get(k)
            .map(|s| (s.line, s.node, step_text(&r.tree, s)))
    };
    let first = (0..a.steps.len().max(b.steps.len()))
        .find(|&k| step(a, k) != step(b, k))
        .map(|k| {
            let node = a.steps.get(k).or(b.steps.get(k)).map_or(0, |s| s.node);
            (k, node)
        });

    let mut text = format!("A: {a_label}\nB: {b_label}\n");
    let _ = writeln!(
        text,
        "pixel {},{}: A colour {}, B colour {}",
        ta.pixel[0],
        ta.pixel[1],
        super::vector(ta.root.color),
        super::vector(tb.root.color)
    );
    let Some((k, node)) = first else {
        text += "the trees are the same\n";
        return TreeDiff { text, first };
    };
    let left: Vec<String> = (0..count).map(|i| summary(ta, &nodes_a, i)).collect();
    let width = left
        .iter()
        .map(|l| l.chars().count())
        .max()
        .unwrap_or(0)
        .min(72);
    let _ = writeln!(text, "\n  {:width$}     B", "A");
    for (i, left) in left.iter().enumerate() {
        let mark = if i == node { "▶" } else { " " };
        let sign = if differs(i) { "≠" } else { "│" };
        let padded: String = left.chars().take(width).collect();
        let _ = writeln!(
            text,
            "{mark} {padded:width$}  {sign}  {}",
            summary(tb, &nodes_b, i)
        );
    }
    let _ = writeln!(
        text,
        "\nfirst difference: step {} of the computation, in ray [{node}]",
        k + 1
    );
    for (label, r) in [("A", a), ("B", b)] {
        match step(r, k) {
            Some((line, _, what)) => {
                let code = PSEUDO_CODE.get(line).map_or("", |c| c.trim());
                let _ = writeln!(
                    text,
                    "  {label} | line {}: {code}\n  {label} |   {what}",
                    line + 1
                );
            }
            None => {
                let _ = writeln!(text, "  {label} | (the computation has already ended)");
            }
        }
    }
    TreeDiff { text, first }
}
