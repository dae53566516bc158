//! The ray tree as a Graphviz graph, for figures like the paper's Figure 7.

use super::{RayNode, RayTree, node_summary, vector};
use crate::printable;
use crate::trace::RayKind;
use std::fmt::Write;

/// `dot -Tsvg` turns this into the tree: hits as boxes, shadow rays as dashed edges.
pub fn to_dot(tree: &RayTree) -> String {
    let mut out = String::from("digraph raytree {\n  node [fontname=\"monospace\"];\n");
    let _ = writeln!(
        out,
        "  label=\"pixel {},{}: {} {}\";",
        tree.pixel[0],
        tree.pixel[1],
        super::text::colour_of(tree),
        vector(tree.root.color)
    );
    write_node(&mut out, tree, &tree.root);
    out.push_str("}\n");
    out
}

/// A DOT string literal's content: backslashes and quotes escaped, control characters
/// (line breaks included) shown as escapes.
fn escape(text: &str) -> String {
    printable::line(text)
        .replace('\\', "\\\\")
        .replace('"', "\\\"")
}

fn write_node(out: &mut String, tree: &RayTree, node: &RayNode) {
    let shape = if node.kind == RayKind::Shadow {
        "ellipse"
    } else {
        "box"
    };
    let label = escape(&node_summary(tree, node));
    let _ = writeln!(out, "  n{} [shape={shape}, label=\"{label}\"];", node.id);
    for child in node.children() {
        let (style, edge) = match child.kind {
            RayKind::Shadow => ("dashed", "S"),
            RayKind::Reflected => ("solid", "R"),
            _ => ("solid", "T"),
        };
        let _ = writeln!(
            out,
            "  n{} -> n{} [style={style}, label=\"{edge}\"];",
            node.id, child.id
        );
        write_node(out, tree, child);
    }
}
