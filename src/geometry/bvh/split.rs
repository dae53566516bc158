//! Where a node of the hierarchy is split in two: by the surface area heuristic, or at
//! the median where objects cluster too deep for it.

use crate::geometry::Aabb;
use glam::DVec3;

/// Below this depth splits follow the surface area heuristic; deeper, they halve the
/// objects, so that however the objects cluster the tree is at most about
/// SAH_LEVELS + log2(objects) deep and the traversal stack stays short.
const SAH_LEVELS: usize = 32;

/// The boxes around a node's items and around their centres, which its split needs.
/// The split gives each child its own, read off the bins, so no level of the build
/// passes over its items more than twice (once to bin them, once to partition them).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Extent {
    pub bounds: Aabb,
    pub centres: Aabb,
}

impl Extent {
    const EMPTY: Extent = Extent {
        bounds: Aabb::EMPTY,
        centres: Aabb::EMPTY,
    };

    /// The extent of `items`, in one pass.
    pub(super) fn of(items: &[(u32, Aabb)]) -> Extent {
        items
            .iter()
            .fold(Extent::EMPTY, |e, (_, b)| e.with(*b, b.centre()))
    }

    fn with(self, b: Aabb, c: DVec3) -> Extent {
        Extent {
            bounds: self.bounds.union(b),
            centres: self.centres.union(Aabb { min: c, max: c }),
        }
    }
}

/// Where a node's items were partitioned, and the extents of the two children.
pub(super) struct Split {
    /// The second child's first item.
    pub at: usize,
    pub left: Extent,
    pub right: Extent,
}

/// Partition `items` (of extent `extent`) for two children of a node at depth `level`.
pub(super) fn choose_split(items: &mut [(u32, Aabb)], level: usize, extent: &Extent) -> Split {
    if level < SAH_LEVELS
        && let Some(split) = sah_split(items, extent)
    {
        return split;
    }
    if level < SAH_LEVELS {
        // Every centre in one point: any halving will do.
        return halves(items, items.len() / 2);
    }
    median_split(items, extent)
}

/// The split at `at`, the children's extents folded from their items.
fn halves(items: &[(u32, Aabb)], at: usize) -> Split {
    Split {
        at,
        left: Extent::of(&items[..at]),
        right: Extent::of(&items[at..]),
    }
}

/// Halve `items` at the median centre along the axis where the centres spread most.
fn median_split(items: &mut [(u32, Aabb)], extent: &Extent) -> Split {
    let axis = widest(extent.centres.max - extent.centres.min);
    let mid = items.len() / 2;
    items.select_nth_unstable_by(mid, |a, b| {
        a.1.centre()[axis].total_cmp(&b.1.centre()[axis])
    });
    halves(items, mid)
}

/// The axis along which `spread` is largest (x on a tie).
fn widest(spread: DVec3) -> usize {
    if spread.x >= spread.y && spread.x >= spread.z {
        0
    } else if spread.y >= spread.z {
        1
    } else {
        2
    }
}

/// Bins of the surface area heuristic.
const BINS: usize = 16;

/// The best of the 15 planes between 16 bins by the surface area heuristic (the expected cost of a
/// ray that meets the node is proportional to each child's area times its object count),
/// along the axis where the centres spread most: the other two rarely hold the best
/// plane, and binning them too was most of the build's time. None when every centre is
/// one point.
fn sah_split(items: &mut [(u32, Aabb)], extent: &Extent) -> Option<Split> {
    let (lo, hi) = (extent.centres.min, extent.centres.max);
    let axis = widest(hi - lo);
    let (lo, spread) = (lo[axis], hi[axis] - lo[axis]);
    if spread <= 0.0 {
        return None;
    }
    let scale = BINS as f64 / spread;
    // Through u32, which converts in fewer instructions than usize: the binning is most
    // of the build's time. (c − lo) · scale is never negative.
    let bin = |c: f64| (((c - lo) * scale) as u32).min(BINS as u32 - 1) as usize;
    let mut bins = [(Aabb::EMPTY, 0usize); BINS];
    for (_, b) in items.iter() {
        let bin = &mut bins[bin(b.centre()[axis])];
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
    let mut best: Option<(f64, usize)> = None; // (cost, first bin on the right)
    let mut left = (Aabb::EMPTY, 0);
    for i in 1..BINS {
        left = (left.0.union(bins[i - 1].0), left.1 + bins[i - 1].1);
        if left.1 == 0 || right[i].1 == 0 {
            continue;
        }
        let cost = left.0.area() * left.1 as f64 + right[i].0.area() * right[i].1 as f64;
        if best.is_none_or(|(c, _)| cost < c) {
            best = Some((cost, i));
        }
    }
    let (_, first_right) = best?;
    // Each child's box is the box around its bins' boxes; partition by the bins the
    // costs were counted in, folding only the box around each child's centres.
    let join = |bins: &[(Aabb, usize)]| bins.iter().fold(Aabb::EMPTY, |a, b| a.union(b.0));
    let (left, right) = bins.split_at(first_right);
    let (left, right) = (join(left), join(right));
    let (mut at, mut left_centres, mut right_centres) = (0, Aabb::EMPTY, Aabb::EMPTY);
    for i in 0..items.len() {
        let c = items[i].1.centre();
        let point = Aabb { min: c, max: c };
        if bin(c[axis]) < first_right {
            items.swap(i, at);
            at += 1;
            left_centres = left_centres.union(point);
        } else {
            right_centres = right_centres.union(point);
        }
    }
    Some(Split {
        at,
        left: Extent {
            bounds: left,
            centres: left_centres,
        },
        right: Extent {
            bounds: right,
            centres: right_centres,
        },
    })
}
