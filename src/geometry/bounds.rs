//! Axis-aligned boxes around the bounded shapes, for the bounding volume hierarchy.

use super::Shape;
use glam::DVec3;

/// An axis-aligned box.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb {
    /// The corner with the smallest coordinates.
    pub min: DVec3,
    /// The corner with the largest coordinates.
    pub max: DVec3,
}

impl Aabb {
    pub(super) const EMPTY: Aabb = Aabb {
        min: DVec3::INFINITY,
        max: DVec3::NEG_INFINITY,
    };

    /// The box around both. Plain comparisons, not DVec3::min and max: no box holds a
    /// NaN (scene numbers and mesh vertices are checked finite), and the NaN-aware
    /// versions take more instructions in the hierarchy's build, which joins every box
    /// at each level.
    pub(super) fn union(self, other: Aabb) -> Aabb {
        let min = |a: f64, b: f64| if b < a { b } else { a };
        let max = |a: f64, b: f64| if b > a { b } else { a };
        let (p, q) = (self, other);
        Aabb {
            min: DVec3::new(
                min(p.min.x, q.min.x),
                min(p.min.y, q.min.y),
                min(p.min.z, q.min.z),
            ),
            max: DVec3::new(
                max(p.max.x, q.max.x),
                max(p.max.y, q.max.y),
                max(p.max.z, q.max.z),
            ),
        }
    }

    pub(super) fn centre(&self) -> DVec3 {
        (self.min + self.max) / 2.0
    }

    pub(super) fn area(&self) -> f64 {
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
            Shape::Quad(q) => [q.edge_u(), q.edge_v(), q.edge_u() + q.edge_v()]
                .iter()
                .fold(
                    Aabb {
                        min: q.corner(),
                        max: q.corner(),
                    },
                    |b, &e| {
                        b.union(Aabb {
                            min: q.corner() + e,
                            max: q.corner() + e,
                        })
                    },
                ),
            Shape::Triangle(t) => {
                let [a, b, c] = t.vertices;
                Aabb {
                    min: a.min(b).min(c),
                    max: a.max(b).max(c),
                }
            }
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
