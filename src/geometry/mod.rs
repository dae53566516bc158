//! Rays and the intersection tests of the paper's objects.
//!
//! Every test returns *what it computed* (the sphere quadratic's a, b, c and
//! discriminant, a plane's d·n, a disc's distance from its centre, ...) along with
//! the verdict, so that the tracer's recorder can show a student every number.

mod accel;
mod bounds;
mod bvh;
mod flat;
mod ray;
mod sphere;
mod triangle;

pub use accel::{Accel, LINEAR_LIMIT};
pub use bounds::Aabb;
pub use bvh::Bvh;
pub use flat::{Disc, DiscTest, Plane, PlaneTest, Quad, QuadTest};
pub use ray::Ray;
pub use sphere::{Roots, Sphere, SphereTest};
pub use triangle::{Triangle, TriangleMiss, TriangleTest};

use glam::DVec3;
use serde::{Deserialize, Serialize};

/// The range of t a test accepts: roots at or below `min` are self-hits (the paper's
/// epsilon) and roots at or beyond `max` lie past the end of the ray (a shadow ray stops
/// at its light, t = 1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Span {
    /// Roots at or below this (in magnitude) are self-hits.
    pub min: f64,
    /// Roots at or past this are beyond the end of the ray.
    pub max: f64,
}

impl Span {
    /// A ray from `epsilon` to infinity: primary, reflected and refracted rays.
    pub fn open(epsilon: f64) -> Self {
        Span {
            min: epsilon,
            max: f64::INFINITY,
        }
    }

    /// The segment of a shadow ray between its point and its light.
    pub fn segment(epsilon: f64) -> Self {
        Span {
            min: epsilon,
            max: 1.0,
        }
    }

    /// Why a root t is kept or rejected. A root within epsilon of 0 on either side is the
    /// surface the ray starts on: which side rounding put it is noise, so it is "below
    /// epsilon" either way (with epsilon 0 only an exact 0 is).
    pub fn judge(&self, t: f64) -> Option<Rejection> {
        if t.abs() <= self.min {
            Some(Rejection::BelowEpsilon)
        } else if t < 0.0 {
            Some(Rejection::BehindOrigin)
        } else if t >= self.max {
            Some(Rejection::BeyondEnd)
        } else {
            None
        }
    }
}

/// Why a candidate root was not kept.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Rejection {
    /// t < 0: the surface is behind the ray's origin.
    BehindOrigin,
    /// |t| <= epsilon: the ray would hit the surface it starts on.
    BelowEpsilon,
    /// t at or past the end of the ray (a shadow ray's light at t = 1).
    BeyondEnd,
}

impl Rejection {
    /// The reason in words, as the text tree gives it.
    pub fn describe(self) -> &'static str {
        match self {
            Rejection::BehindOrigin => "behind the origin",
            Rejection::BelowEpsilon => "below epsilon",
            Rejection::BeyondEnd => "beyond the end of the ray",
        }
    }
}

/// Below this |d·n| a ray counts as parallel to a flat surface.
pub const PARALLEL: f64 = 1e-12;

/// Two unit vectors spanning the plane perpendicular to `n` (for surface coordinates).
pub fn tangent_basis(n: DVec3) -> (DVec3, DVec3) {
    // Pick the world axis least aligned with n so the cross product is well conditioned.
    let helper = if n.x.abs() < 0.9 { DVec3::X } else { DVec3::Y };
    let u = helper.cross(n).normalize();
    (u, n.cross(u))
}

/// Any of the paper's objects.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    /// A sphere: centre and radius.
    Sphere(Sphere),
    /// The paper's circle: a disc with a centre, a normal and a radius.
    Disc(Disc),
    /// An infinite plane.
    Plane(Plane),
    /// A parallelogram spanned by two edges from a corner. Boxed: its numbers made once
    /// are twice a triangle's, and a mesh holds a million shapes.
    Quad(Box<Quad>),
    /// A triangle, tested by Möller–Trumbore.
    Triangle(Triangle),
}

// A mesh's triangles are most of a large scene's memory: a shape is no larger than one
// and its tag.
const _: () = assert!(std::mem::size_of::<Shape>() <= std::mem::size_of::<Triangle>() + 8);

/// The numbers of one object test, whichever the shape.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "shape", rename_all = "snake_case")]
pub enum ShapeTest {
    /// The quadratic of a sphere.
    Sphere(SphereTest),
    /// A plane crossing and the distance from a disc's centre.
    Disc(DiscTest),
    /// A plane crossing.
    Plane(PlaneTest),
    /// A plane crossing and a quad's edge coordinates.
    Quad(QuadTest),
    /// Möller–Trumbore's determinant, barycentric u and v, and t.
    Triangle(TriangleTest),
}

impl ShapeTest {
    /// The t the test kept, if any: the one [`Shape::test`] gave with it.
    pub fn kept(&self) -> Option<f64> {
        match self {
            ShapeTest::Sphere(s) => s.t(),
            ShapeTest::Plane(p) => p.accepted(),
            ShapeTest::Disc(d) => d.plane.accepted().filter(|_| d.inside),
            ShapeTest::Quad(q) => q.plane.accepted().filter(|_| q.inside),
            ShapeTest::Triangle(t) => t.accepted(),
        }
    }

    /// The kind of shape the test was of.
    pub fn kind(&self) -> &'static str {
        match self {
            ShapeTest::Sphere(_) => "sphere",
            ShapeTest::Disc(_) => "disc",
            ShapeTest::Plane(_) => "plane",
            ShapeTest::Quad(_) => "quad",
            ShapeTest::Triangle(_) => "triangle",
        }
    }
}

impl Shape {
    /// The geometric unit normal at a point of the surface: outward for a sphere, as
    /// declared for flat shapes.
    pub fn normal_at(&self, point: DVec3) -> DVec3 {
        match self {
            Shape::Sphere(s) => s.normal_at(point),
            Shape::Disc(d) => d.normal,
            Shape::Plane(p) => p.normal,
            Shape::Quad(q) => q.normal(),
            Shape::Triangle(t) => t.normal(),
        }
    }

    /// Surface coordinates in scene units, for patterns such as checkers.
    pub fn surface_coordinates(&self, point: DVec3) -> (f64, f64) {
        match self {
            Shape::Sphere(s) => s.surface_coordinates(point),
            Shape::Disc(d) => d.surface_coordinates(point),
            Shape::Plane(p) => p.surface_coordinates(point),
            Shape::Quad(q) => q.surface_coordinates(point),
            Shape::Triangle(t) => t.surface_coordinates(point),
        }
    }

    /// The kind of shape, as scene files and trees name it.
    pub fn kind(&self) -> &'static str {
        match self {
            Shape::Sphere(_) => "sphere",
            Shape::Disc(_) => "disc",
            Shape::Plane(_) => "plane",
            Shape::Quad(_) => "quad",
            Shape::Triangle(_) => "triangle",
        }
    }

    /// Intersect the ray with this shape within `span`: the numbers, and the t kept.
    #[inline(always)]
    pub fn test(&self, ray: &Ray, span: Span) -> (ShapeTest, Option<f64>) {
        match self {
            Shape::Sphere(s) => {
                let (test, hit) = s.test(ray, span);
                (ShapeTest::Sphere(test), hit)
            }
            Shape::Disc(d) => {
                let (test, hit) = d.test(ray, span);
                (ShapeTest::Disc(test), hit)
            }
            Shape::Plane(p) => {
                let (test, hit) = p.test(ray, span);
                (ShapeTest::Plane(test), hit)
            }
            Shape::Quad(q) => {
                let (test, hit) = q.test(ray, span);
                (ShapeTest::Quad(test), hit)
            }
            Shape::Triangle(t) => {
                let (test, hit) = t.test(ray, span);
                (ShapeTest::Triangle(test), hit)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_tests_kept_t_is_the_one_the_shape_gave_with_it() {
        let shapes = [
            Shape::Sphere(Sphere {
                center: DVec3::ZERO,
                radius: 1.0,
            }),
            Shape::Disc(Disc {
                center: DVec3::ZERO,
                normal: DVec3::Z,
                radius: 1.0,
            }),
            Shape::Plane(Plane {
                point: DVec3::ZERO,
                normal: DVec3::Z,
            }),
            Shape::Quad(Box::new(Quad::new(
                DVec3::new(-1.0, -1.0, 0.0),
                DVec3::new(2.0, 0.0, 0.0),
                DVec3::new(0.0, 2.0, 0.0),
            ))),
            Shape::Triangle(Triangle {
                vertices: [DVec3::new(-1.0, -1.0, 0.0), DVec3::X, DVec3::Y],
            }),
        ];
        for shape in &shapes {
            let (mut kept, mut missed) = (0, 0);
            // Rays from in front of, on and behind each shape, straight at it and
            // aslant, as open rays and as segments that stop short.
            for x in -6..=6 {
                for z in [-3.0, 0.0, 0.5, 3.0] {
                    let origin = DVec3::new(f64::from(x) * 0.3, 0.2, z);
                    for direction in [DVec3::NEG_Z, DVec3::new(0.3, -0.1, -1.0), DVec3::X] {
                        let ray = Ray::new(origin, direction * 2.0);
                        for span in [Span::open(1e-4), Span::segment(1e-4)] {
                            let (test, t) = shape.test(&ray, span);
                            assert_eq!(test.kept(), t, "{} {ray:?} {span:?}", shape.kind());
                            kept += usize::from(t.is_some());
                            missed += usize::from(t.is_none());
                        }
                    }
                }
            }
            assert!(
                kept > 10 && missed > 10,
                "{}: {kept} {missed}",
                shape.kind()
            );
        }
    }
}
