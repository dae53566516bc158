//! A bounding volume hierarchy over the bounded objects of a scene, so that a ray tests
//! the few objects near it instead of all of them. Built once per scene load.

use super::{Ray, Shape};
use glam::DVec3;

/// An axis-aligned box.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb {
    pub min: DVec3,
    pub max: DVec3,
}

impl Aabb {
    const EMPTY: Aabb = Aabb {
        min: DVec3::INFINITY,
        max: DVec3::NEG_INFINITY,
    };

    fn union(self, other: Aabb) -> Aabb {
        Aabb {
            min: self.min.min(other.min),
            max: self.max.max(other.max),
        }
    }

    fn centre(&self) -> DVec3 {
        (self.min + self.max) / 2.0
    }

    /// The slab test: where the ray enters the box, if it is inside it somewhere in
    /// [t_min, t_max].
    #[inline(always)]
    fn entry(&self, origin: DVec3, inverse: DVec3, t_min: f64, t_max: f64) -> Option<f64> {
        // Plain comparisons, not f64::min/max: `inverse` has no infinities (see
        // `slab_inverse`), so no NaN can arise and the NaN-aware versions only cost time.
        let (mut near, mut far) = (t_min, t_max);
        for axis in 0..3 {
            let t0 = (self.min[axis] - origin[axis]) * inverse[axis];
            let t1 = (self.max[axis] - origin[axis]) * inverse[axis];
            let (lo, hi) = if t0 < t1 { (t0, t1) } else { (t1, t0) };
            near = if lo > near { lo } else { near };
            far = if hi < far { hi } else { far };
        }
        (near <= far).then_some(near)
    }

    fn area(&self) -> f64 {
        let e = (self.max - self.min).max(DVec3::ZERO);
        2.0 * (e.x * e.y + e.y * e.z + e.z * e.x)
    }
}

impl Shape {
    /// The box around the shape; None for the unbounded plane.
    pub fn bounds(&self) -> Option<Aabb> {
        let b = match self {
            Shape::Sphere(s) => Aabb {
                min: s.center - DVec3::splat(s.radius),
                max: s.center + DVec3::splat(s.radius),
            },
            Shape::Disc(d) => {
                // Along each axis a disc reaches r·sqrt(1 − n_axis²) from its centre.
                let reach = (DVec3::ONE - d.normal * d.normal)
                    .max(DVec3::ZERO)
                    .powf(0.5)
                    * d.radius;
                Aabb {
                    min: d.center - reach,
                    max: d.center + reach,
                }
            }
            Shape::Quad(q) => [q.edge_u, q.edge_v, q.edge_u + q.edge_v].iter().fold(
                Aabb {
                    min: q.corner,
                    max: q.corner,
                },
                |b, &e| {
                    b.union(Aabb {
                        min: q.corner + e,
                        max: q.corner + e,
                    })
                },
            ),
            Shape::Plane(_) => return None,
        };
        // Widen flat boxes a little so rounding cannot make a ray miss a face lying in them.
        let pad = DVec3::splat(1e-9) * (b.max - b.min).max_element().max(1.0);
        Some(Aabb {
            min: b.min - pad,
            max: b.max + pad,
        })
    }
}

#[derive(Clone, Debug, PartialEq)]
struct Node {
    bounds: Aabb,
    /// Leaf: the first index into `Bvh::objects`; inner node: the second child (the first
    /// child follows the node itself).
    start: u32,
    /// Objects in a leaf; 0 for an inner node.
    count: u32,
}

/// Objects at most per leaf.
const LEAF_SIZE: usize = 4;

/// Below this depth splits follow the surface area heuristic; deeper, they halve the
/// objects, so that however the objects cluster the tree is at most about
/// SAH_LEVELS + log2(objects) deep and the traversal stack (64 entries) cannot overflow.
const SAH_LEVELS: usize = 32;

/// Partition `items` for two children of a node at depth `level`; returns where the
/// second child starts.
fn choose_split(items: &mut [(u32, Aabb)], level: usize) -> usize {
    if level < SAH_LEVELS {
        return sah_split(items);
    }
    median_split(items)
}

/// The box around the centres of the items' boxes.
fn centre_bounds(items: &[(u32, Aabb)]) -> Aabb {
    items.iter().fold(Aabb::EMPTY, |b, (_, i)| {
        let c = i.centre();
        b.union(Aabb { min: c, max: c })
    })
}

/// Halve `items` at the median centre along the axis where the centres spread most.
fn median_split(items: &mut [(u32, Aabb)]) -> usize {
    let centres = centre_bounds(items);
    let extent = centres.max - centres.min;
    let axis = if extent.x >= extent.y && extent.x >= extent.z {
        0
    } else if extent.y >= extent.z {
        1
    } else {
        2
    };
    let mid = items.len() / 2;
    items.select_nth_unstable_by(mid, |a, b| {
        a.1.centre()[axis].total_cmp(&b.1.centre()[axis])
    });
    mid
}

/// 1 / d per component, with a zero component taken as a tiny one of the same sign: a
/// huge but finite inverse, so that the slab test never computes 0 × ∞.
fn slab_inverse(d: DVec3) -> DVec3 {
    let safe = |c: f64| {
        if c.abs() < 1e-300 {
            1.0 / 1e-300f64.copysign(c)
        } else {
            1.0 / c
        }
    };
    DVec3::new(safe(d.x), safe(d.y), safe(d.z))
}

/// Partition `items` for two children and return where the second starts: the best of
/// 16 candidate planes per axis by the surface area heuristic (the expected cost of a
/// ray that meets the node is proportional to each child's area times its object count).
fn sah_split(items: &mut [(u32, Aabb)]) -> usize {
    const BINS: usize = 16;
    let centres = centre_bounds(items);
    let mut best: Option<(f64, usize, f64)> = None; // (cost, axis, plane)
    for axis in 0..3 {
        let (lo, hi) = (centres.min[axis], centres.max[axis]);
        if hi <= lo {
            continue;
        }
        let bin_of = |c: f64| (((c - lo) / (hi - lo) * BINS as f64) as usize).min(BINS - 1);
        let mut bins = [(Aabb::EMPTY, 0usize); BINS];
        for (_, b) in items.iter() {
            let bin = &mut bins[bin_of(b.centre()[axis])];
            bin.0 = bin.0.union(*b);
            bin.1 += 1;
        }
        // Sweep from the right to know each suffix's box and count.
        let mut right = [(Aabb::EMPTY, 0usize); BINS];
        let mut acc = (Aabb::EMPTY, 0);
        for i in (1..BINS).rev() {
            acc = (acc.0.union(bins[i].0), acc.1 + bins[i].1);
            right[i] = acc;
        }
        let mut left = (Aabb::EMPTY, 0);
        for i in 1..BINS {
            left = (left.0.union(bins[i - 1].0), left.1 + bins[i - 1].1);
            if left.1 == 0 || right[i].1 == 0 {
                continue;
            }
            let cost = left.0.area() * left.1 as f64 + right[i].0.area() * right[i].1 as f64;
            if best.is_none_or(|(c, _, _)| cost < c) {
                best = Some((cost, axis, lo + (hi - lo) * i as f64 / BINS as f64));
            }
        }
    }
    match best {
        Some((_, axis, plane)) => {
            let mut split = 0;
            for i in 0..items.len() {
                if items[i].1.centre()[axis] < plane {
                    items.swap(i, split);
                    split += 1;
                }
            }
            // Rounding can put a plane's whole bin on one side: then halve instead.
            if split == 0 || split == items.len() {
                items.len() / 2
            } else {
                split
            }
        }
        // Every centre in one point: any halving will do.
        None => items.len() / 2,
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Bvh {
    nodes: Vec<Node>,
    /// Object indices, grouped by leaf.
    objects: Vec<u32>,
}

impl Bvh {
    /// Build over `(object index, box)` pairs, splitting each node where the surface area
    /// heuristic says a ray will do the least work.
    pub fn build(mut items: Vec<(u32, Aabb)>) -> Bvh {
        Bvh::subtree(&mut items, 0)
    }

    /// The hierarchy over `items`, its two halves built on two threads when large.
    fn subtree(items: &mut [(u32, Aabb)], level: usize) -> Bvh {
        /// Below this many objects a subtree is built on one thread.
        const PARALLEL_MIN: usize = 8192;
        if items.len() < PARALLEL_MIN {
            let mut bvh = Bvh {
                nodes: Vec::with_capacity(2 * items.len() / LEAF_SIZE + 1),
                objects: Vec::with_capacity(items.len()),
            };
            if !items.is_empty() {
                bvh.split(items, level);
            }
            return bvh;
        }
        let bounds = items.iter().fold(Aabb::EMPTY, |b, (_, i)| b.union(*i));
        let mid = choose_split(items, level);
        let (left, right) = items.split_at_mut(mid);
        let (left, right) = rayon::join(
            || Bvh::subtree(left, level + 1),
            || Bvh::subtree(right, level + 1),
        );
        // Lay the root, then the left subtree, then the right, shifting their indices.
        let (left_nodes, left_objects) = (left.nodes.len() as u32, left.objects.len() as u32);
        let mut nodes = Vec::with_capacity(1 + left.nodes.len() + right.nodes.len());
        nodes.push(Node {
            bounds,
            start: 1 + left_nodes,
            count: 0,
        });
        let shifted = |node: Node, node_offset: u32, object_offset: u32| Node {
            start: node.start
                + if node.count > 0 {
                    object_offset
                } else {
                    node_offset
                },
            ..node
        };
        nodes.extend(left.nodes.into_iter().map(|n| shifted(n, 1, 0)));
        nodes.extend(
            right
                .nodes
                .into_iter()
                .map(|n| shifted(n, 1 + left_nodes, left_objects)),
        );
        let mut objects = left.objects;
        objects.extend(right.objects);
        Bvh { nodes, objects }
    }

    fn split(&mut self, items: &mut [(u32, Aabb)], level: usize) {
        let bounds = items.iter().fold(Aabb::EMPTY, |b, (_, i)| b.union(*i));
        let at = self.nodes.len();
        if items.len() <= LEAF_SIZE {
            self.nodes.push(Node {
                bounds,
                start: self.objects.len() as u32,
                count: items.len() as u32,
            });
            self.objects.extend(items.iter().map(|(i, _)| *i));
            return;
        }
        let mid = choose_split(items, level);
        self.nodes.push(Node {
            bounds,
            start: 0,
            count: 0,
        });
        let (left, right) = items.split_at_mut(mid);
        self.split(left, level + 1);
        self.nodes[at].start = self.nodes.len() as u32;
        self.split(right, level + 1);
    }

    /// The number of levels from the root to the deepest leaf.
    pub fn depth(&self) -> usize {
        fn down(nodes: &[Node], at: usize) -> usize {
            let node = &nodes[at];
            if node.count > 0 {
                1
            } else {
                1 + down(nodes, at + 1).max(down(nodes, node.start as usize))
            }
        }
        if self.nodes.is_empty() {
            0
        } else {
            down(&self.nodes, 0)
        }
    }

    /// Offer `visit` every object whose leaf box the ray enters within [t_min, t_max],
    /// nearer boxes first. `visit` returns the new t_max (the nearest hit so far, to skip
    /// boxes beyond it) or None to stop. Returns the number of boxes tested.
    #[inline(always)]
    pub fn traverse(
        &self,
        ray: &Ray,
        t_min: f64,
        mut t_max: f64,
        mut visit: impl FnMut(usize) -> Option<f64>,
    ) -> u32 {
        let inverse = slab_inverse(ray.direction);
        let entry = |node: u32, t_max: f64| {
            self.nodes[node as usize]
                .bounds
                .entry(ray.origin, inverse, t_min, t_max)
        };
        let mut boxes = 1;
        let Some(root_entry) = self.nodes.first().and_then(|_| entry(0, t_max)) else {
            return boxes;
        };
        // Nodes to visit with the t at which the ray enters them, nearest on top.
        let mut stack = [(0u32, 0f64); 64];
        stack[0] = (0, root_entry);
        let mut depth = 1;
        while depth > 0 {
            depth -= 1;
            let (index, enters) = stack[depth];
            // A hit found meanwhile may lie before this box.
            if enters > t_max {
                continue;
            }
            let node = &self.nodes[index as usize];
            if node.count > 0 {
                let first = node.start as usize;
                for &object in &self.objects[first..first + node.count as usize] {
                    match visit(object as usize) {
                        Some(t) => t_max = t,
                        None => return boxes,
                    }
                }
                continue;
            }
            let (a, b) = (index + 1, node.start);
            boxes += 2;
            match (entry(a, t_max), entry(b, t_max)) {
                (Some(ta), Some(tb)) => {
                    let (near, far) = if ta <= tb {
                        ((a, ta), (b, tb))
                    } else {
                        ((b, tb), (a, ta))
                    };
                    stack[depth] = far;
                    stack[depth + 1] = near;
                    depth += 2;
                }
                (Some(ta), None) => {
                    stack[depth] = (a, ta);
                    depth += 1;
                }
                (None, Some(tb)) => {
                    stack[depth] = (b, tb);
                    depth += 1;
                }
                (None, None) => {}
            }
        }
        boxes
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{Span, Sphere};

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

/// How a scene finds the objects a ray may hit.
#[derive(Clone, Debug, PartialEq)]
pub struct Accel {
    /// None: test every object in order, as the paper does.
    bvh: Option<Bvh>,
    /// Objects no box can hold (planes), tested before the hierarchy.
    unbounded: Vec<usize>,
    count: usize,
}

/// Scenes with at most this many objects are traced the paper's way, every object
/// tested in order; their trees list every test. Larger scenes use the hierarchy.
pub const LINEAR_LIMIT: usize = 16;

impl Accel {
    pub fn build(shapes: &[Shape]) -> Accel {
        let count = shapes.len();
        if count <= LINEAR_LIMIT {
            return Accel {
                bvh: None,
                unbounded: Vec::new(),
                count,
            };
        }
        let mut unbounded = Vec::new();
        let mut items = Vec::new();
        for (i, shape) in shapes.iter().enumerate() {
            match shape.bounds() {
                Some(b) => items.push((i as u32, b)),
                None => unbounded.push(i),
            }
        }
        Accel {
            bvh: Some(Bvh::build(items)),
            unbounded,
            count,
        }
    }

    /// Offer `visit` the objects the ray may hit within `span` (see [`Bvh::traverse`]).
    /// Returns the number of boxes tested, or None when every object was offered in order.
    #[inline(always)]
    pub fn visit(
        &self,
        ray: &Ray,
        span: super::Span,
        mut visit: impl FnMut(usize) -> Option<f64>,
    ) -> Option<u32> {
        let Some(bvh) = &self.bvh else {
            for i in 0..self.count {
                if visit(i).is_none() {
                    break;
                }
            }
            return None;
        };
        let mut t_max = span.max;
        for &i in &self.unbounded {
            match visit(i) {
                Some(t) => t_max = t,
                None => return Some(0),
            }
        }
        Some(bvh.traverse(ray, span.min, t_max, visit))
    }
}
