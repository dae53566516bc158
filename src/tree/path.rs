//! Where a ray sits in its tree: the branches from the primary ray down to it. Two trees
//! of one pixel (before and after an edit) pair their rays by path, not by the order
//! they were traced in, so that one ray more or less does not shift every later one.

use super::{RayNode, RayTree};
use crate::trace::RayKind;

/// A branch from a ray to one of its children.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Branch {
    /// The shadow ray to this light (an index into the tree's lights), and for a
    /// distributed light which of its rays.
    Shadow(usize, Option<u32>),
    /// The reflected ray.
    Reflected,
    /// The refracted ray.
    Refracted,
}

/// The branches from the primary ray to a ray; empty for the primary ray itself.
#[derive(Clone, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct RayPath(pub Vec<Branch>);

impl RayNode {
    /// The branch that leads from this ray's parent to it; None for the primary ray.
    pub fn branch(&self) -> Option<Branch> {
        match self.kind {
            RayKind::Primary => None,
            RayKind::Shadow => Some(Branch::Shadow(
                self.light.unwrap_or(usize::MAX),
                self.sample,
            )),
            RayKind::Reflected => Some(Branch::Reflected),
            RayKind::Refracted => Some(Branch::Refracted),
        }
    }

    /// The child along `branch`.
    pub fn child(&self, branch: Branch) -> Option<&RayNode> {
        self.children().find(|c| c.branch() == Some(branch))
    }
}

impl RayTree {
    /// The path from the primary ray to the ray with this id.
    pub fn path_of(&self, id: usize) -> Option<RayPath> {
        fn down(node: &RayNode, id: usize, path: &mut Vec<Branch>) -> bool {
            if node.id == id {
                return true;
            }
            for child in node.children() {
                path.extend(child.branch());
                if down(child, id, path) {
                    return true;
                }
                path.pop();
            }
            false
        }
        let mut path = Vec::new();
        down(&self.root, id, &mut path).then_some(RayPath(path))
    }

    /// The ray at the end of `path`, if this tree has one there.
    pub fn at_path(&self, path: &RayPath) -> Option<&RayNode> {
        path.0
            .iter()
            .try_fold(&self.root, |node, &branch| node.child(branch))
    }
}

impl RayPath {
    /// The path in words, with the tree's light names: `primary → refracted → shadow to sun`.
    pub fn describe(&self, tree: &RayTree) -> String {
        let mut words = vec!["primary".to_string()];
        words.extend(self.0.iter().map(|b| match b {
            Branch::Shadow(light, None) => format!("shadow to {}", tree.light_name(*light)),
            Branch::Shadow(light, Some(sample)) => {
                format!("shadow to {} #{sample}", tree.light_name(*light))
            }
            Branch::Reflected => "reflected".to_string(),
            Branch::Refracted => "refracted".to_string(),
        }));
        words.join(" → ")
    }
}
