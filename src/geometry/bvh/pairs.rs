//! The hierarchy as the traversal reads it: an inner node's two children side by side,
//! each coordinate of their boxes in two lanes, so that one slab test meets both boxes in
//! the same instructions (two-wide vector arithmetic) and from one place in memory. Each
//! lane computes what a test of its box alone would, to the bit.

use super::{Bvh, Node, Top};
use crate::geometry::Aabb;
use glam::DVec3;

/// What a box of the hierarchy holds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Link {
    /// A leaf: the first of its objects in `Bvh::objects`; an inner node: its [`Pair`].
    pub start: u32,
    /// The objects of a leaf; 0 for an inner node.
    pub count: u32,
}

/// N boxes side by side, each coordinate in N lanes: `min[axis][box]`, `max[axis][box]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Boxes<const N: usize> {
    min: [[f64; N]; 3],
    max: [[f64; N]; 3],
}

impl<const N: usize> Boxes<N> {
    fn new(boxes: [Aabb; N]) -> Self {
        Boxes {
            min: [0, 1, 2].map(|axis| boxes.map(|b| b.min[axis])),
            max: [0, 1, 2].map(|axis| boxes.map(|b| b.max[axis])),
        }
    }

    /// The slab test of each box: where the ray enters it, if it is inside it somewhere
    /// in [t_min, t_max].
    #[inline(always)]
    pub fn entries(
        &self,
        origin: DVec3,
        inverse: DVec3,
        t_min: f64,
        t_max: f64,
    ) -> [Option<f64>; N] {
        // Plain comparisons, not f64::min/max: `inverse` has no infinities (see
        // `slab_inverse`), so no NaN can arise and the NaN-aware versions only cost time.
        let (mut near, mut far) = ([t_min; N], [t_max; N]);
        for axis in 0..3 {
            let (o, inv) = (origin[axis], inverse[axis]);
            for k in 0..N {
                let t0 = (self.min[axis][k] - o) * inv;
                let t1 = (self.max[axis][k] - o) * inv;
                let (lo, hi) = if t0 < t1 { (t0, t1) } else { (t1, t0) };
                near[k] = if lo > near[k] { lo } else { near[k] };
                far[k] = if hi < far[k] { hi } else { far[k] };
            }
        }
        std::array::from_fn(|k| (near[k] <= far[k]).then_some(near[k]))
    }
}

/// The two children of an inner node.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Pair {
    pub boxes: Boxes<2>,
    /// The first child, then the second.
    pub children: [Link; 2],
}

impl Bvh {
    /// The hierarchy the build made, its children paired, depth first: the top's nodes,
    /// and each subtree's below them, straight from the subtree's own layout.
    pub(super) fn from_top(top: Top, objects: usize) -> Bvh {
        let mut pairs = Vec::with_capacity(top.nodes() / 2);
        let mut list = Vec::with_capacity(objects);
        let root = top
            .bounds()
            .map(|bounds| (Boxes::new([bounds]), pair_top(top, &mut pairs, &mut list)));
        Bvh {
            root,
            pairs,
            objects: list,
        }
    }
}

/// The link to `top`, its pairs appended to `pairs` and its leaves' objects to `objects`.
fn pair_top(top: Top, pairs: &mut Vec<Pair>, objects: &mut Vec<u32>) -> Link {
    match top {
        Top::Node { halves, .. } => {
            let [left, right] = *halves;
            let boxes = [&left, &right]
                .map(|half| half.bounds().expect("a split leaves objects on both sides"));
            paired(pairs, boxes, |pairs| {
                [left, right].map(|half| pair_top(half, pairs, objects))
            })
        }
        Top::Subtree(layout) => {
            let first = objects.len() as u32;
            objects.extend(&layout.objects);
            pair_up(&layout.nodes, 0, first, pairs)
        }
    }
}

/// The link to node `at` of a subtree's layout, its subtree's pairs appended to `pairs`,
/// its leaves' objects counted from `first` in the hierarchy's list.
fn pair_up(nodes: &[Node], at: usize, first: u32, pairs: &mut Vec<Pair>) -> Link {
    let node = &nodes[at];
    if node.count > 0 {
        return Link {
            start: first + node.start,
            count: node.count,
        };
    }
    let children = [at + 1, node.start as usize];
    let boxes = children.map(|child| nodes[child].bounds);
    paired(pairs, boxes, |pairs| {
        children.map(|child| pair_up(nodes, child, first, pairs))
    })
}

/// The link to a pair of boxes appended to `pairs`, their children's links made by
/// `links` once their subtrees, laid out after the pair, are.
fn paired(
    pairs: &mut Vec<Pair>,
    boxes: [Aabb; 2],
    links: impl FnOnce(&mut Vec<Pair>) -> [Link; 2],
) -> Link {
    let index = pairs.len();
    pairs.push(Pair {
        boxes: Boxes::new(boxes),
        children: [Link { start: 0, count: 0 }; 2],
    });
    pairs[index].children = links(pairs);
    Link {
        start: index as u32,
        count: 0,
    }
}
