//! Walking the hierarchy along a ray, nearer boxes first.

use super::Bvh;
use crate::geometry::Ray;
use glam::DVec3;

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
        mut t_max: f64,
        mut visit: impl FnMut(usize) -> Option<f64>,
    ) -> u32 {
        let inverse = slab_inverse(ray.direction);
        let mut boxes = 1;
        let Some((root, top)) = self.root else {
            return boxes;
        };
        let [Some(root_entry)] = root.entries(ray.origin, inverse, t_min, t_max) else {
            return boxes;
        };
        // Boxes to visit with the t at which the ray enters them, nearest on top.
        let mut stack = [(top, 0f64); 64];
        stack[0] = (top, root_entry);
        let mut depth = 1;
        while depth > 0 {
            depth -= 1;
            let (link, enters) = stack[depth];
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
            match pair.boxes.entries(ray.origin, inverse, t_min, t_max) {
                [Some(ta), Some(tb)] => {
                    let (near, far) = if ta <= tb {
                        ((a, ta), (b, tb))
                    } else {
                        ((b, tb), (a, ta))
                    };
                    stack[depth] = far;
                    stack[depth + 1] = near;
                    depth += 2;
                }
                [Some(ta), None] => {
                    stack[depth] = (a, ta);
                    depth += 1;
                }
                [None, Some(tb)] => {
                    stack[depth] = (b, tb);
                    depth += 1;
                }
                [None, None] => {}
            }
        }
        boxes
    }
}
