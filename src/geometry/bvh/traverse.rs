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
pub(super) fn slab_inverse(d: DVec3) -> DVec3 {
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
        let [Some(_)] = root.entries(ray.origin, inverse, t_min, t_max) else {
            return 1;
        };
        // Taken, not borrowed: were `visit` ever to traverse again, it would start a
        // stack of its own rather than find this one in use.
        let mut stack = STACK.take();
        stack.clear();
        // Room for any tree of the build's depth, so that a thread allocates it once.
        stack.reserve(64);
        let boxes = self.walk(ray.origin, inverse, (t_min, t_max), top, &mut stack, visit);
        STACK.set(stack);
        boxes
    }

    /// The traversal from box `link`, which the ray enters within [t_min, t_max], with
    /// `stack` for the boxes put off (each with the t at which the ray enters it,
    /// nearest on top); returns the boxes tested, the root's included.
    #[inline(always)]
    fn walk(
        &self,
        origin: DVec3,
        inverse: DVec3,
        (t_min, mut t_max): (f64, f64),
        mut link: Link,
        stack: &mut Vec<(Link, f64)>,
        mut visit: impl FnMut(usize) -> Option<f64>,
    ) -> u32 {
        let mut boxes = 1;
        loop {
            if link.count > 0 {
                let first = link.start as usize;
                for &object in &self.objects[first..first + link.count as usize] {
                    match visit(object as usize) {
                        Some(t) => t_max = t,
                        None => return boxes,
                    }
                }
            } else {
                let pair = &self.pairs[link.start as usize];
                let [a, b] = pair.children;
                boxes += 2;
                // The nearer box entered is the next one, straight away: nothing found
                // since its test can lie before it. The farther waits on the stack.
                match pair.boxes.entries(origin, inverse, t_min, t_max) {
                    [Some(ta), Some(tb)] => {
                        let (near, far) = if ta <= tb { (a, (b, tb)) } else { (b, (a, ta)) };
                        stack.push(far);
                        link = near;
                        continue;
                    }
                    [Some(_), None] => {
                        link = a;
                        continue;
                    }
                    [None, Some(_)] => {
                        link = b;
                        continue;
                    }
                    [None, None] => {}
                }
            }
            // The nearest box put off, unless a hit found meanwhile lies before it.
            loop {
                let Some((next, enters)) = stack.pop() else {
                    return boxes;
                };
                if enters <= t_max {
                    link = next;
                    break;
                }
            }
        }
    }
}
