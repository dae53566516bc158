//! The flat objects: the infinite plane, the paper's "circle" (a disc) and the quad.
//! All three first cross the ray with their plane, then check their own bounds.

use super::{PARALLEL, Ray, Rejection, Span, tangent_basis};
use glam::DVec3;
use serde::{Deserialize, Serialize};

/// An infinite plane through a point.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Plane {
    /// A point of the plane.
    pub point: DVec3,
    /// Unit normal.
    pub normal: DVec3,
}

/// The paper's circle: the points of a plane within a radius of a centre.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Disc {
    /// The centre.
    pub center: DVec3,
    /// Unit normal.
    pub normal: DVec3,
    /// The radius.
    pub radius: f64,
}

/// A parallelogram: `corner + α·edge_u + β·edge_v` for α, β in [0, 1].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Quad {
    corner: DVec3,
    edge_u: DVec3,
    edge_v: DVec3,
    /// edge_u × edge_v normalised, n / (n·n) with n = edge_u × edge_v, and the edges'
    /// lengths: made once rather than for every ray (square roots and divisions a test),
    /// from the same operations, so every number is the same.
    normal: DVec3,
    w: DVec3,
    lengths: (f64, f64),
}

/// The numbers of crossing a ray with a plane: t = (p − o)·n / (d·n).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlaneTest {
    /// d·n: zero when the ray runs parallel to the plane.
    pub d_dot_n: f64,
    /// None when the ray is parallel to the plane.
    pub t: Option<f64>,
    /// Why the crossing was not kept (None: acceptable).
    pub rejected: Option<Rejection>,
}

impl PlaneTest {
    /// The t of an acceptable crossing.
    pub fn accepted(&self) -> Option<f64> {
        self.t.filter(|_| self.rejected.is_none())
    }
}

/// A plane crossing followed by the distance check of a disc.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct DiscTest {
    /// The crossing with the disc's plane.
    pub plane: PlaneTest,
    /// Distance of the crossing point from the centre, when the plane was crossed.
    pub distance: Option<f64>,
    /// Whether the crossing lies within the radius.
    pub inside: bool,
}

/// A plane crossing followed by the edge coordinates of a quad.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct QuadTest {
    /// The crossing with the quad's plane.
    pub plane: PlaneTest,
    /// Coordinates (α, β) of the crossing point along the two edges.
    pub edges: Option<[f64; 2]>,
    /// Whether both coordinates lie in [0, 1].
    pub inside: bool,
}

/// A crossing with a flat shape's plane.
struct FlatHit {
    pub test: PlaneTest,
    pub point: Option<DVec3>,
}

/// Cross the ray with the plane through `point` with unit `normal`.
#[inline(always)]
fn cross_plane(ray: &Ray, point: DVec3, normal: DVec3, span: Span) -> FlatHit {
    let d_dot_n = ray.direction.dot(normal);
    if d_dot_n.abs() < PARALLEL || d_dot_n.is_nan() {
        return FlatHit {
            test: PlaneTest {
                d_dot_n,
                t: None,
                rejected: None,
            },
            point: None,
        };
    }
    let t = (point - ray.origin).dot(normal) / d_dot_n;
    let rejected = span.judge(t);
    FlatHit {
        test: PlaneTest {
            d_dot_n,
            t: Some(t),
            rejected,
        },
        point: rejected.is_none().then(|| ray.at(t)),
    }
}

/// Coordinates of `local` (relative to a point of the plane) along two tangents of `normal`.
fn plane_coordinates(local: DVec3, normal: DVec3) -> (f64, f64) {
    let (u, v) = tangent_basis(normal);
    (local.dot(u), local.dot(v))
}

impl Plane {
    /// Returns the numbers and the t of the crossing kept, if any.
    #[inline(always)]
    pub fn test(&self, ray: &Ray, span: Span) -> (PlaneTest, Option<f64>) {
        let hit = cross_plane(ray, self.point, self.normal, span);
        (hit.test, hit.point.and(hit.test.t))
    }

    /// Coordinates along two unit tangents of the normal, from the plane's point (for
    /// checkers).
    pub fn surface_coordinates(&self, point: DVec3) -> (f64, f64) {
        plane_coordinates(point - self.point, self.normal)
    }
}

impl Disc {
    /// Cross the disc's plane, then measure the distance from the centre. Returns the
    /// numbers and the t kept, if any.
    #[inline(always)]
    pub fn test(&self, ray: &Ray, span: Span) -> (DiscTest, Option<f64>) {
        let hit = cross_plane(ray, self.center, self.normal, span);
        let distance = hit.point.map(|p| (p - self.center).length());
        let inside = distance.is_some_and(|d| d <= self.radius);
        let test = DiscTest {
            plane: hit.test,
            distance,
            inside,
        };
        (test, hit.test.t.filter(|_| inside))
    }

    /// Coordinates along two unit tangents of the normal, from the centre (for checkers).
    pub fn surface_coordinates(&self, point: DVec3) -> (f64, f64) {
        plane_coordinates(point - self.center, self.normal)
    }
}

impl Quad {
    /// The quad of a corner and two edges (not parallel: the scene's reader refuses those).
    pub fn new(corner: DVec3, edge_u: DVec3, edge_v: DVec3) -> Quad {
        let n = edge_u.cross(edge_v);
        Quad {
            corner,
            edge_u,
            edge_v,
            normal: n.normalize(),
            w: n / n.dot(n),
            lengths: (edge_u.length(), edge_v.length()),
        }
    }

    /// The corner the edges start from.
    pub fn corner(&self) -> DVec3 {
        self.corner
    }

    /// The first edge (α runs along it).
    pub fn edge_u(&self) -> DVec3 {
        self.edge_u
    }

    /// The second edge (β runs along it).
    pub fn edge_v(&self) -> DVec3 {
        self.edge_v
    }

    /// The unit normal, edge_u × edge_v normalised.
    pub fn normal(&self) -> DVec3 {
        self.normal
    }

    /// Edge coordinates of a point of the quad's plane: with n = edge_u × edge_v and
    /// w = n / (n·n), α = w·(p × edge_v) and β = w·(edge_u × p), p relative to the corner.
    fn edge_coordinates(&self, point: DVec3) -> [f64; 2] {
        let local = point - self.corner;
        [
            self.w.dot(local.cross(self.edge_v)),
            self.w.dot(self.edge_u.cross(local)),
        ]
    }

    /// Cross the quad's plane, then find the edge coordinates α and β. Returns the
    /// numbers and the t kept, if any.
    #[inline(always)]
    pub fn test(&self, ray: &Ray, span: Span) -> (QuadTest, Option<f64>) {
        let hit = cross_plane(ray, self.corner, self.normal(), span);
        let edges = hit.point.map(|p| self.edge_coordinates(p));
        let inside = edges.is_some_and(|e| e.iter().all(|c| (0.0..=1.0).contains(c)));
        let test = QuadTest {
            plane: hit.test,
            edges,
            inside,
        };
        (test, hit.test.t.filter(|_| inside))
    }

    /// Distances along the edges, so a checker square is `size` wide in scene units.
    pub fn surface_coordinates(&self, point: DVec3) -> (f64, f64) {
        let [alpha, beta] = self.edge_coordinates(point);
        (alpha * self.lengths.0, beta * self.lengths.1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SPAN: Span = Span {
        min: 1e-6,
        max: f64::INFINITY,
    };

    fn down_from(x: f64, z: f64) -> Ray {
        Ray::new(DVec3::new(x, 2.0, z), DVec3::new(0.0, -1.0, 0.0))
    }

    #[test]
    fn ray_meets_the_floor_plane() {
        let floor = Plane {
            point: DVec3::ZERO,
            normal: DVec3::Y,
        };
        let (test, hit) = floor.test(&down_from(3.0, 4.0), SPAN);
        assert_eq!(test.d_dot_n, -1.0);
        assert_eq!(test.t, Some(2.0));
        assert_eq!(hit, Some(2.0));
    }

    #[test]
    fn parallel_ray_misses_every_flat_shape() {
        let ray = Ray::new(DVec3::new(0.0, 1.0, 0.0), DVec3::X);
        let plane = Plane {
            point: DVec3::ZERO,
            normal: DVec3::Y,
        };
        let (test, hit) = plane.test(&ray, SPAN);
        assert_eq!((test.d_dot_n, test.t, hit), (0.0, None, None));
        let disc = Disc {
            center: DVec3::ZERO,
            normal: DVec3::Y,
            radius: 5.0,
        };
        assert_eq!(disc.test(&ray, SPAN).0.distance, None);
    }

    #[test]
    fn disc_keeps_points_within_its_radius() {
        let disc = Disc {
            center: DVec3::ZERO,
            normal: DVec3::Y,
            radius: 1.0,
        };
        let (inside, hit) = disc.test(&down_from(0.6, 0.8), SPAN);
        assert!(inside.inside && hit.is_some());
        assert!((inside.distance.unwrap() - 1.0).abs() < 1e-12);
        let (outside, miss) = disc.test(&down_from(0.8, 0.8), SPAN);
        assert!(!outside.inside && miss.is_none());
    }

    #[test]
    fn quad_edge_coordinates_locate_the_point() {
        let quad = Quad::new(
            DVec3::ZERO,
            DVec3::new(4.0, 0.0, 0.0),
            DVec3::new(0.0, 0.0, -2.0),
        );
        let (test, hit) = quad.test(&down_from(1.0, -1.5), SPAN);
        let [alpha, beta] = test.edges.unwrap();
        assert!((alpha - 0.25).abs() < 1e-12 && (beta - 0.75).abs() < 1e-12);
        assert!(hit.is_some());
        let (test, hit) = quad.test(&down_from(5.0, -1.0), SPAN);
        assert!(!test.inside && hit.is_none());
    }

    #[test]
    fn crossing_behind_the_origin_is_rejected() {
        let floor = Plane {
            point: DVec3::new(0.0, 3.0, 0.0),
            normal: DVec3::Y,
        };
        let (test, hit) = floor.test(&down_from(0.0, 0.0), SPAN);
        assert_eq!(test.t, Some(-1.0));
        assert_eq!(test.rejected, Some(Rejection::BehindOrigin));
        assert!(hit.is_none());
    }
}
