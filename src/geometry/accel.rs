//! How a scene finds the objects a ray may hit: every object in order for small scenes,
//! as the paper does, the bounding volume hierarchy for large ones.

use super::{Bvh, Ray, Shape, Span};
use std::sync::Arc;

/// How a scene finds the objects a ray may hit.
#[derive(Clone, Debug, PartialEq)]
pub struct Accel {
    /// None: test every object in order, as the paper does. Shared: scenes read again
    /// for an edit take the hierarchy of the one before, which for a million triangles
    /// is some 60 MB to copy.
    bvh: Option<Arc<Bvh>>,
    /// Objects no box can hold (planes), tested before the hierarchy.
    unbounded: Vec<usize>,
    count: usize,
}

/// Scenes with at most this many objects are traced the paper's way, every object
/// tested in order; their trees list every test. Larger scenes use the hierarchy.
pub const LINEAR_LIMIT: usize = 16;

impl Accel {
    /// Prepare to trace the scene of these shapes (in the order the tracer numbers them).
    pub fn build<'s>(shapes: impl ExactSizeIterator<Item = &'s Shape>) -> Accel {
        let count = shapes.len();
        if count <= LINEAR_LIMIT {
            return Accel {
                bvh: None,
                unbounded: Vec::new(),
                count,
            };
        }
        let mut unbounded = Vec::new();
        let mut items = Vec::with_capacity(count);
        for (i, shape) in shapes.enumerate() {
            match shape.bounds() {
                Some(b) => items.push((i as u32, b)),
                None => unbounded.push(i),
            }
        }
        Accel {
            bvh: Some(Arc::new(Bvh::build(items))),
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
        span: Span,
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
