//! A shadow ray's part of the details: what each blocker let through (or that it was a
//! crossing already counted), and how a distributed light's rays fared together.

use super::format::number;
use super::{Outcome, RayNode, RayTree};
use crate::trace::{Blocker, LightTerm};

/// How a distributed light's shadow rays fared: `9 of 16 shadow rays reach, their mean`.
pub(super) fn sampled(node: &RayNode, term: &LightTerm) -> String {
    format!(
        "{} of {} shadow rays reach; the mean of what each lets through",
        reaching(node, term.light),
        term.samples
    )
}

/// How many of the shadow rays from `node`'s hit to `light` let some of it through.
pub(super) fn reaching(node: &RayNode, light: usize) -> usize {
    node.shadows
        .iter()
        .filter(|s| s.light == Some(light) && s.outcome != Outcome::Blocked)
        .count()
}

/// A blocker of shadow ray `node`, in its details (`long`) or as a step: what it lets
/// through, or that it is the same crossing as an earlier one.
pub(super) fn blocker_line(tree: &RayTree, node: &RayNode, b: &Blocker, long: bool) -> String {
    let (name, t) = (tree.part_name(b.object, b.triangle), number(b.t));
    match (b.repeats.and_then(|i| node.blockers.get(i)), long) {
        (Some(first), _) => {
            let first = tree.part_name(first.object, first.triangle);
            let (what, why) = if long {
                (
                    "blocker ",
                    " (at an edge or corner they share, or where two faces of the mesh lie on each other), so its light is taken once",
                )
            } else {
                ("", ", taken once")
            };
            format!("{what}{name} at t = {t}: the same crossing as {first}{why}")
        }
        (None, true) => format!(
            "blocker {name} at t = {t} (0 < t < 1: between point and light) lets through {}",
            number(b.transmission)
        ),
        (None, false) => format!(
            "blocked by {name} at t = {t}, lets through {}",
            number(b.transmission)
        ),
    }
}

/// A shadow ray's blockers, each on a line, and the visibility they leave.
pub(super) fn shadow_lines(tree: &RayTree, node: &RayNode) -> Vec<String> {
    let visibility = node.visibility();
    let mut out: Vec<String> = node
        .blockers
        .iter()
        .map(|b| blocker_line(tree, node, b, true))
        .collect();
    out.push(format!("visibility {}", number(visibility)));
    out
}
