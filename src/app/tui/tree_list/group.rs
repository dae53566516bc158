//! A distributed light's shadow rays from one point, which the tree panel shows as one
//! row of their own.

use crate::tree::{Branch, RayNode, RayPath, RayTree};

/// The shadow rays of a distributed light from one point: one row in the tree.
pub struct LightGroup<'t> {
    /// The ray whose hit they start from.
    pub parent: &'t RayNode,
    /// The light.
    pub light: usize,
    /// All of them, in the order they were traced.
    pub rays: Vec<&'t RayNode>,
}

impl<'t> LightGroup<'t> {
    /// The group at `path` (its rays' parent's path and a shadow branch to the light
    /// with no sample number), if the tree has one there.
    pub fn at(tree: &'t RayTree, path: &RayPath) -> Option<LightGroup<'t>> {
        let (&Branch::Shadow(light, None), parent) = path.0.split_last()? else {
            return None;
        };
        let parent = tree.at_path(&RayPath(parent.to_vec()))?;
        shown_children(parent)
            .into_iter()
            .find_map(|shown| match shown {
                Shown::Group(group) if group.light == light => Some(group),
                _ => None,
            })
    }

    /// The ids of its rays as the tree shows them: `[1–9]`.
    pub fn ids(&self) -> String {
        let first = self.rays.first().map_or(0, |r| r.id);
        let last = self.rays.last().map_or(0, |r| r.id);
        format!("[{first}–{last}]")
    }
}

/// A row under a ray's: one of its children, or a distributed light's rays together.
pub(super) enum Shown<'t> {
    Ray(&'t RayNode),
    Group(LightGroup<'t>),
}

/// A ray's children as the panel shows them, in the order they were traced: each ray of
/// its own, a distributed light's rays as one group.
pub(super) fn shown_children(node: &RayNode) -> Vec<Shown<'_>> {
    let mut out = Vec::new();
    for child in node.children() {
        match (child.sample, child.light) {
            (Some(0), Some(light)) => {
                let rays: Vec<&RayNode> = node
                    .shadows
                    .iter()
                    .filter(|s| s.light == Some(light) && s.sample.is_some())
                    .collect();
                out.push(if rays.len() > 1 {
                    Shown::Group(LightGroup {
                        parent: node,
                        light,
                        rays,
                    })
                } else {
                    Shown::Ray(child)
                });
            }
            (Some(_), Some(_)) => {}
            _ => out.push(Shown::Ray(child)),
        }
    }
    out
}

/// The path of a distributed light's group, from its rays' parent's path.
pub(super) fn group_path(parent: &RayPath, light: usize) -> RayPath {
    let mut path = parent.clone();
    path.0.push(Branch::Shadow(light, None));
    path
}
