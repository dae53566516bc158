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
        // The boxes are in the tree now: free them before it is laid out.
        drop(items);
        let mut layout = Layout {
            nodes: Vec::with_capacity(top.nodes()),
            objects: Vec::with_capacity(objects),
        };
        top.lay(&mut layout);
        Bvh::from_layout(layout)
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
/// their own), each subtree below it built as a layout of its own, and all of them laid
/// out in one array at the end, so that no level copies the nodes below it.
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

    /// Append the hierarchy depth first (a node, its first child's subtree, then its
    /// second's), each subtree's indices shifted to where it lands.
    fn lay(self, layout: &mut Layout) {
        match self {
            Top::Node { bounds, halves } => {
                let [left, right] = *halves;
                layout.inner(bounds, |l| left.lay(l), |l| right.lay(l));
            }
            Top::Subtree(sub) => {
                let (node_offset, object_offset) =
                    (layout.nodes.len() as u32, layout.objects.len() as u32);
                layout.nodes.extend(sub.nodes.into_iter().map(|node| Node {
                    start: node.start
                        + if node.count > 0 {
                            object_offset
                        } else {
                            node_offset
                        },
                    ..node
                }));
                layout.objects.extend(sub.objects);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{Ray, Shape, Span, Sphere};
    use glam::DVec3;

    fn spheres(n: usize) -> Vec<Shape> {
        let mut state: u64 = 12345;
        let mut next = move || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        (0..n)
            .map(|_| {
                Shape::Sphere(Sphere {
                    center: DVec3::new(next(), next(), next()) * 100.0 - 50.0,
                    radius: next() * 2.0 + 0.1,
                })
            })
            .collect()
    }

    fn build(shapes: &[Shape]) -> Bvh {
        let items = shapes
            .iter()
            .enumerate()
            .map(|(i, s)| (i as u32, s.bounds().unwrap()))
            .collect();
        Bvh::build(items)
    }

    /// The nearest hit over all shapes, the slow way.
    fn brute_force(shapes: &[Shape], ray: &Ray) -> Option<(usize, f64)> {
        shapes
            .iter()
            .enumerate()
            .filter_map(|(i, s)| s.test(ray, Span::open(1e-9)).1.map(|t| (i, t)))
            .min_by(|a, b| a.1.total_cmp(&b.1))
    }

    #[test]
    fn finds_the_same_nearest_hit_as_testing_everything() {
        // 20,000 objects: the top of the tree is built on two threads.
        let shapes = spheres(20_000);
        let bvh = build(&shapes);
        // The subtrees built apart are laid out as one: every object in one leaf.
        let mut objects = bvh.objects.clone();
        objects.sort_unstable();
        assert!(objects.iter().copied().eq(0..20_000));
        let mut tested_total = 0;
        for k in 0..200 {
            let angle = k as f64 * 0.37;
            let ray = Ray::new(
                DVec3::new(0.0, 0.0, -80.0),
                DVec3::new(angle.cos() * 0.4, angle.sin() * 0.4, 1.0),
            );
            let mut best: Option<(usize, f64)> = None;
            let mut tested = 0;
            bvh.traverse(&ray, 1e-9, f64::INFINITY, |i| {
                tested += 1;
                if let Some(t) = shapes[i].test(&ray, Span::open(1e-9)).1
                    && best.is_none_or(|(_, b)| t < b)
                {
                    best = Some((i, t));
                }
                Some(best.map_or(f64::INFINITY, |(_, t)| t))
            });
            assert_eq!(best, brute_force(&shapes, &ray), "ray {k}");
            tested_total += tested;
        }
        assert!(
            tested_total < 500 * 2000 / 20,
            "the hierarchy skips most objects: {tested_total}"
        );
    }

    #[test]
    fn clustered_objects_make_a_tree_the_traversal_can_walk() {
        // Centres and radii shrinking as 2^-k pack ever smaller objects towards one point:
        // however the heuristic splits them, the depth stays bounded (SAH_LEVELS, then
        // halving) and a ray through all of them is walked without overflowing the stack.
        let shapes: Vec<Shape> = (0..400)
            .map(|k| {
                Shape::Sphere(Sphere {
                    center: DVec3::new(0.5f64.powi(k), 0.0, 0.0),
                    radius: 0.1 * 0.5f64.powi(k),
                })
            })
            .collect();
        let bvh = build(&shapes);
        let ray = Ray::new(DVec3::new(0.5, 0.0, 10.0), DVec3::new(-0.05, 0.0, -1.0));
        let mut visited = 0;
        bvh.traverse(&ray, 1e-9, f64::INFINITY, |_| {
            visited += 1;
            Some(f64::INFINITY)
        });
        assert!(visited > 0);
        assert!(bvh.depth() <= 48, "depth {}", bvh.depth());
    }

    #[test]
    fn flat_shapes_have_boxes_and_planes_have_none() {
        let disc = Shape::Disc(crate::geometry::Disc {
            center: DVec3::ZERO,
            normal: DVec3::Y,
            radius: 2.0,
        });
        let b = disc.bounds().unwrap();
        assert!((b.max.x - 2.0).abs() < 1e-6 && b.max.y.abs() < 1e-6);
        let plane = Shape::Plane(crate::geometry::Plane {
            point: DVec3::ZERO,
            normal: DVec3::Y,
        });
        assert_eq!(plane.bounds(), None);
    }
}
