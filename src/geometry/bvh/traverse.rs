//! Walking the hierarchy along a ray, nearer boxes first.

use super::Bvh;
use super::pairs::Link;
use crate::geometry::Ray;
use glam::DVec3;
use std::cell::Cell;

thread_local! {
    /// Each thread's traversal stack, kept from one ray to the next: a fresh array as deep
    /// as any tree can need was written in full for every ray, about a tenth of a shadow
    /// ray's time on the 100,000-sphere scene.
    static STACK: Cell<Vec<(Link, f64)>> = const { Cell::new(Vec::new()) };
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

impl Bvh {
    /// Offer `visit` every object whose leaf box the ray enters within [t_min, t_max],
    /// nearer boxes first. `visit` returns the new t_max (the nearest hit so far, to skip
    /// boxes beyond it) or None to stop. Returns the number of boxes tested.
    #[inline(always)]
    pub fn traverse(
        &self,
        ray: &Ray,
        t_min: f64,
        t_max: f64,
        visit: impl FnMut(usize) -> Option<f64>,
    ) -> u32 {
        let inverse = slab_inverse(ray.direction);
        let Some((root, top)) = self.root else {
            return 1;
        };
        let [Some(root_entry)] = root.entries(ray.origin, inverse, t_min, t_max) else {
            return 1;
        };
        // Taken, not borrowed: were `visit` ever to traverse again, it would start a
        // stack of its own rather than find this one in use.
        let mut stack = STACK.take();
        stack.clear();
        // Room for any tree of the build's depth, so that a thread allocates it once.
        stack.reserve(64);
        stack.push((top, root_entry));
        let boxes = self.walk(ray.origin, inverse, t_min, t_max, &mut stack, visit);
        STACK.set(stack);
        boxes
    }

    /// The traversal from the boxes on `stack` (each with the t at which the ray enters
    /// it, nearest on top); returns the boxes tested, the root's included.
    #[inline(always)]
    fn walk(
        &self,
        origin: DVec3,
        inverse: DVec3,
        t_min: f64,
        mut t_max: f64,
        stack: &mut Vec<(Link, f64)>,
        mut visit: impl FnMut(usize) -> Option<f64>,
    ) -> u32 {
        let mut boxes = 1;
        while let Some((link, enters)) = stack.pop() {
            // A hit found meanwhile may lie before this box.
            if enters > t_max {
                continue;
            }
            if link.count > 0 {
                let first = link.start as usize;
                for &object in &self.objects[first..first + link.count as usize] {
                    match visit(object as usize) {
                        Some(t) => t_max = t,
                        None => return boxes,
                    }
                }
                continue;
            }
            let pair = &self.pairs[link.start as usize];
            let [a, b] = pair.children;
            boxes += 2;
            match pair.boxes.entries(origin, inverse, t_min, t_max) {
                [Some(ta), Some(tb)] => {
                    let (near, far) = if ta <= tb {
                        ((a, ta), (b, tb))
                    } else {
                        ((b, tb), (a, ta))
                    };
                    stack.push(far);
                    stack.push(near);
                }
                [Some(ta), None] => stack.push((a, ta)),
                [None, Some(tb)] => stack.push((b, tb)),
                [None, None] => {}
            }
        }
        boxes
    }
}
