//! A bounding volume hierarchy over the bounded objects of a scene, so that a ray tests
//! the few objects near it instead of all of them. Built once per scene load.

mod pairs;
mod split;
mod traverse;

use super::Aabb;
use pairs::{Boxes, Link, Pair};
use split::{Extent, Split, choose_split};

/// A box of the hierarchy.
#[derive(Debug)]
struct Node {
    bounds: Aabb,
    /// Leaf: the first index into `Layout::objects`; inner node: the second child (the first
    /// child follows the node itself).
    start: u32,
    /// Objects in a leaf; 0 for an inner node.
    count: u32,
}

/// Objects at most per leaf.
const LEAF_SIZE: usize = 4;

/// A hierarchy as it is built: its boxes in a binary tree, laid out depth first.
#[derive(Debug)]
struct Layout {
    nodes: Vec<Node>,
    /// Object indices, grouped by leaf.
    objects: Vec<u32>,
}

/// A bounding volume hierarchy, as it is traversed: the root's box, then for each inner
/// node its two children's boxes side by side, depth first.
#[derive(Clone, Debug, PartialEq)]
pub struct Bvh {
    /// The box around everything and what it holds; None for no objects.
    root: Option<(Boxes<1>, Link)>,
    pairs: Vec<Pair>,
    /// Object indices, grouped by leaf.
    objects: Vec<u32>,
}

impl Bvh {
    /// Build over `(object index, box)` pairs, splitting each node where the surface area
    /// heuristic says a ray will do the least work.
    pub fn build(mut items: Vec<(u32, Aabb)>) -> Bvh {
        let extent = Extent::of(&items);
        let top = Top::build(&mut items, 0, &extent);
        let objects = items.len();
        // The boxes are in the tree now: free them before it is paired up.
        drop(items);
        Bvh::from_top(top, objects)
    }

    /// The number of levels from the root to the deepest leaf.
    pub fn depth(&self) -> usize {
        fn down(pairs: &[Pair], link: Link) -> usize {
            if link.count > 0 {
                1
            } else {
                let [a, b] = pairs[link.start as usize].children;
                1 + down(pairs, a).max(down(pairs, b))
            }
        }
        self.root.map_or(0, |(_, link)| down(&self.pairs, link))
    }
}

impl Layout {
    fn split(&mut self, items: &mut [(u32, Aabb)], level: usize, extent: &Extent) {
        let bounds = extent.bounds;
        if items.len() <= LEAF_SIZE {
            self.nodes.push(Node {
                bounds,
                start: self.objects.len() as u32,
                count: items.len() as u32,
            });
            self.objects.extend(items.iter().map(|(i, _)| *i));
            return;
        }
        let Split {
            at: mid,
            left: l,
            right: r,
        } = choose_split(items, level, extent);
        let (left, right) = items.split_at_mut(mid);
        self.inner(
            bounds,
            |layout| layout.split(left, level + 1, &l),
            |layout| layout.split(right, level + 1, &r),
        );
    }

    /// An inner node of `bounds`, then its first child's subtree (laid out by `left`),
    /// then its second's (by `right`), to which the node points.
    fn inner(
        &mut self,
        bounds: Aabb,
        left: impl FnOnce(&mut Layout),
        right: impl FnOnce(&mut Layout),
    ) {
        let at = self.nodes.len();
        self.nodes.push(Node {
            bounds,
            start: 0,
            count: 0,
        });
        left(self);
        self.nodes[at].start = self.nodes.len() as u32;
        right(self);
    }
}

/// The top of a large hierarchy (the halves of its first levels built on threads of
/// their own), each subtree below it built as a layout of its own, and all of them
/// paired up in one array at the end, so that no level copies the nodes below it.
enum Top {
    Node { bounds: Aabb, halves: Box<[Top; 2]> },
    Subtree(Layout),
}

impl Top {
    fn build(items: &mut [(u32, Aabb)], level: usize, extent: &Extent) -> Top {
        /// Below this many objects a subtree is built on one thread.
        const PARALLEL_MIN: usize = 8192;
        /// The levels whose halves are built on threads of their own.
        const PARALLEL_LEVELS: usize = 3;
        if items.len() < PARALLEL_MIN {
            let mut layout = Layout {
                nodes: Vec::with_capacity(2 * items.len() / LEAF_SIZE + 1),
                objects: Vec::with_capacity(items.len()),
            };
            if !items.is_empty() {
                layout.split(items, level, extent);
            }
            return Top::Subtree(layout);
        }
        let Split {
            at,
            left: l,
            right: r,
        } = choose_split(items, level, extent);
        let (left, right) = items.split_at_mut(at);
        // The left half on a thread of its own, the right one on this thread. Only the
        // top levels fork, so at most 2^PARALLEL_LEVELS threads work at once.
        let halves = if level < PARALLEL_LEVELS {
            std::thread::scope(|scope| {
                let left = scope.spawn(|| Top::build(left, level + 1, &l));
                let right = Top::build(right, level + 1, &r);
                let left = left
                    .join()
                    .unwrap_or_else(|panic| std::panic::resume_unwind(panic));
                [left, right]
            })
        } else {
            [
                Top::build(left, level + 1, &l),
                Top::build(right, level + 1, &r),
            ]
        };
        Top::Node {
            bounds: extent.bounds,
            halves: Box::new(halves),
        }
    }

    /// The nodes of the whole hierarchy.
    fn nodes(&self) -> usize {
        match self {
            Top::Node { halves, .. } => 1 + halves[0].nodes() + halves[1].nodes(),
            Top::Subtree(layout) => layout.nodes.len(),
        }
    }

    /// The box around everything below it; None for no objects.
    fn bounds(&self) -> Option<Aabb> {
        match self {
            Top::Node { bounds, .. } => Some(*bounds),
            Top::Subtree(layout) => layout.nodes.first().map(|node| node.bounds),
        }
    }
}

#[cfg(test)]
mod tests;
