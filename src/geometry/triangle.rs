//! The triangle, intersected by Möller and Trumbore's method: the hit point written as
//! `a + u·(b − a) + v·(c − a)` and solved for u, v and t at once with Cramer's rule, so a
//! student reads the determinant and the two barycentric coordinates that decide the hit.

use super::{PARALLEL, Ray, Rejection, Span};
use glam::DVec3;
use serde::{Deserialize, Serialize};

/// A triangle with corners a, b, c; its front is the side from which they run
/// counter-clockwise, where `(b − a) × (c − a)` points.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Triangle {
    /// The corners a, b, c.
    pub vertices: [DVec3; 3],
}

/// Which of Möller–Trumbore's tests turned the ray away before t was judged.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TriangleMiss {
    /// The determinant is (nearly) zero: the ray runs parallel to the triangle's plane.
    Parallel,
    /// u < 0 or u > 1: the crossing is beyond the edge opposite b, or past b.
    UOutside,
    /// v < 0 or v > 1: the crossing is beyond the edge opposite c, or past c.
    VOutside,
    /// u + v > 1: the crossing is beyond the edge from b to c.
    SumOutside,
}

impl TriangleMiss {
    /// The reason in words, as the text tree and the details give it.
    pub fn describe(self) -> &'static str {
        match self {
            TriangleMiss::Parallel => "parallel to the triangle",
            TriangleMiss::UOutside => "u outside [0, 1]",
            TriangleMiss::VOutside => "v outside [0, 1]",
            TriangleMiss::SumOutside => "u + v > 1",
        }
    }
}

/// The numbers of one Möller–Trumbore test. Each is None when an earlier test had
/// already turned the ray away, as the method stops there.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TriangleTest {
    /// The corners a, b, c the test was made with (a mesh's after its transform).
    pub vertices: [DVec3; 3],
    /// det = e1·(d × e2), with e1 = b − a and e2 = c − a: zero when the ray is parallel.
    pub determinant: f64,
    /// u = (o − a)·(d × e2) / det, the weight of b.
    pub u: Option<f64>,
    /// v = d·((o − a) × e1) / det, the weight of c.
    pub v: Option<f64>,
    /// t = e2·((o − a) × e1) / det, when u and v put the crossing inside.
    pub t: Option<f64>,
    /// Why the crossing is not on the triangle (None: it is).
    pub missed: Option<TriangleMiss>,
    /// Why t was not kept, when the crossing is on the triangle.
    pub rejected: Option<Rejection>,
}

impl TriangleTest {
    /// The t kept: on the triangle and accepted by the span.
    pub fn accepted(&self) -> Option<f64> {
        self.t
            .filter(|_| self.missed.is_none() && self.rejected.is_none())
    }
}

impl Triangle {
    /// The two edges from a: e1 = b − a, e2 = c − a.
    #[inline(always)]
    fn edges(&self) -> (DVec3, DVec3) {
        let [a, b, c] = self.vertices;
        (b - a, c - a)
    }

    /// The unit normal, (b − a) × (c − a) normalised.
    pub fn normal(&self) -> DVec3 {
        let (e1, e2) = self.edges();
        e1.cross(e2).normalize()
    }

    /// Möller–Trumbore: the numbers, and the t kept if any.
    #[inline(always)]
    pub fn test(&self, ray: &Ray, span: Span) -> (TriangleTest, Option<f64>) {
        let (e1, e2) = self.edges();
        let p = ray.direction.cross(e2);
        let determinant = e1.dot(p);
        let mut test = TriangleTest {
            vertices: self.vertices,
            determinant,
            u: None,
            v: None,
            t: None,
            missed: None,
            rejected: None,
        };
        // det = −d·(e1 × e2): compared with |e1 × e2| it is d·n, the plane test's measure
        // of parallel, so a triangle and a quad in one plane agree on which rays graze it.
        if determinant.abs() < PARALLEL * e1.cross(e2).length() || determinant.is_nan() {
            test.missed = Some(TriangleMiss::Parallel);
            return (test, None);
        }
        let inverse = 1.0 / determinant;
        let s = ray.origin - self.vertices[0];
        let u = s.dot(p) * inverse;
        test.u = Some(u);
        if !(0.0..=1.0).contains(&u) {
            test.missed = Some(TriangleMiss::UOutside);
            return (test, None);
        }
        let q = s.cross(e1);
        let v = ray.direction.dot(q) * inverse;
        test.v = Some(v);
        if !(0.0..=1.0).contains(&v) {
            test.missed = Some(TriangleMiss::VOutside);
            return (test, None);
        }
        if u + v > 1.0 {
            test.missed = Some(TriangleMiss::SumOutside);
            return (test, None);
        }
        let t = e2.dot(q) * inverse;
        test.t = Some(t);
        test.rejected = span.judge(t);
        (test, test.accepted())
    }

    /// The barycentric coordinates (u, v) of a point of the triangle's plane: the same
    /// weights of b and c the test found, recovered from the point (for smooth normals
    /// and surface coordinates, which are asked for after the nearest hit is known).
    pub fn barycentric(&self, point: DVec3) -> (f64, f64) {
        let (e1, e2) = self.edges();
        let n = e1.cross(e2);
        let w = n / n.dot(n);
        let local = point - self.vertices[0];
        (w.dot(local.cross(e2)), w.dot(e1.cross(local)))
    }

    /// Distances along the two edges from a, so a checker square is `size` wide along
    /// them in scene units.
    pub fn surface_coordinates(&self, point: DVec3) -> (f64, f64) {
        let (e1, e2) = self.edges();
        let (u, v) = self.barycentric(point);
        (u * e1.length(), v * e2.length())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SPAN: Span = Span {
        min: 1e-6,
        max: f64::INFINITY,
    };

    /// The triangle (0,0,0), (2,0,0), (0,2,0) in the plane z = 0, its front facing +z.
    fn corner_triangle() -> Triangle {
        Triangle {
            vertices: [
                DVec3::ZERO,
                DVec3::new(2.0, 0.0, 0.0),
                DVec3::new(0.0, 2.0, 0.0),
            ],
        }
    }

    /// A ray from z = 4 straight down the z axis, through (x, y, 0).
    fn down_to(x: f64, y: f64) -> Ray {
        Ray::new(DVec3::new(x, y, 4.0), DVec3::new(0.0, 0.0, -1.0))
    }

    #[test]
    fn hit_inside_gives_the_hand_computed_numbers() {
        // e1 = (2,0,0), e2 = (0,2,0), d = (0,0,−1): p = d × e2 = (2,0,0), det = e1·p = 4;
        // s = (0.5,0.25,4): u = s·p / 4 = 0.25; q = s × e1 = (0,8,−0.5), v = d·q / 4 =
        // 0.125, t = e2·q / 4 = 4.
        let (test, hit) = corner_triangle().test(&down_to(0.5, 0.25), SPAN);
        assert_eq!(test.determinant, 4.0);
        assert_eq!(test.u, Some(0.25));
        assert_eq!(test.v, Some(0.125));
        assert_eq!(test.t, Some(4.0));
        assert_eq!((test.missed, test.rejected), (None, None));
        assert_eq!(hit, Some(4.0));
    }

    #[test]
    fn each_rejection_is_named() {
        let tri = corner_triangle();
        let miss = |ray: Ray| tri.test(&ray, SPAN).0;
        let parallel = miss(Ray::new(DVec3::new(0.5, 0.5, 1.0), DVec3::X));
        assert_eq!(parallel.missed, Some(TriangleMiss::Parallel));
        assert_eq!((parallel.determinant, parallel.u), (0.0, None));
        let u = miss(down_to(-0.5, 0.5));
        assert_eq!(
            (u.missed, u.u, u.v),
            (Some(TriangleMiss::UOutside), Some(-0.25), None)
        );
        let v = miss(down_to(0.5, 2.5));
        assert_eq!(
            (v.missed, v.v, v.t),
            (Some(TriangleMiss::VOutside), Some(1.25), None)
        );
        let sum = miss(down_to(1.5, 1.0));
        assert_eq!(
            (sum.missed, sum.u, sum.v),
            (Some(TriangleMiss::SumOutside), Some(0.75), Some(0.5))
        );
        // Behind: the same crossing seen from a ray going up, away from it.
        let behind = miss(Ray::new(DVec3::new(0.5, 0.25, 4.0), DVec3::Z));
        assert_eq!((behind.missed, behind.t), (None, Some(-4.0)));
        assert_eq!(behind.rejected, Some(Rejection::BehindOrigin));
        // Below epsilon: a ray starting on the triangle.
        let on = miss(Ray::new(
            DVec3::new(0.5, 0.25, 0.0),
            DVec3::new(0.0, 0.0, -1.0),
        ));
        assert_eq!(on.rejected, Some(Rejection::BelowEpsilon));
        assert_eq!(on.accepted(), None);
    }

    #[test]
    fn back_face_is_hit_with_a_negative_determinant() {
        let ray = Ray::new(DVec3::new(0.5, 0.25, -4.0), DVec3::Z);
        let (test, hit) = corner_triangle().test(&ray, SPAN);
        assert_eq!(test.determinant, -4.0);
        assert_eq!(hit, Some(4.0));
    }

    #[test]
    fn barycentric_recovers_the_tests_u_and_v() {
        let tri = corner_triangle();
        let ray = down_to(0.5, 0.25);
        let (test, hit) = tri.test(&ray, SPAN);
        let (u, v) = tri.barycentric(ray.at(hit.unwrap()));
        assert!((u - test.u.unwrap()).abs() < 1e-15 && (v - test.v.unwrap()).abs() < 1e-15);
        assert_eq!(tri.normal(), DVec3::Z);
    }
}
