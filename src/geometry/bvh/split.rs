//! Where a node of the hierarchy is split in two: by the surface area heuristic, or at
//! the median where objects cluster too deep for it.

use crate::geometry::Aabb;

/// Below this depth splits follow the surface area heuristic; deeper, they halve the
/// objects, so that however the objects cluster the tree is at most about
/// SAH_LEVELS + log2(objects) deep and the traversal stack (64 entries) cannot overflow.
const SAH_LEVELS: usize = 32;

/// Partition `items` for two children of a node at depth `level`; returns where the
/// second child starts.
pub(super) fn choose_split(items: &mut [(u32, Aabb)], level: usize) -> usize {
    if level < SAH_LEVELS {
        return sah_split(items);
    }
    median_split(items)
}

/// The box around the centres of the items' boxes.
pub(super) fn centre_bounds(items: &[(u32, Aabb)]) -> Aabb {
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
