use super::{Ray, Rejection, Span};
use glam::DVec3;
use serde::{Deserialize, Serialize};

/// A sphere.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Sphere {
    /// The centre (the paper's l, m, n).
    pub center: DVec3,
    /// The radius r.
    pub radius: f64,
}

/// What the discriminant said.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Roots {
    /// b² − 4ac < 0: the ray's line misses the sphere.
    Miss,
    /// b² − 4ac = 0: the line touches the sphere at one point (t0 = t1).
    Tangent,
    /// b² − 4ac > 0: the line cuts the sphere, entering at t0 and leaving at t1.
    Two,
}

/// Every number of the paper's ray-sphere test, and what was made of them.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SphereTest {
    /// a = d·d.
    pub a: f64,
    /// b = 2 d·(o − c).
    pub b: f64,
    /// c = |o − c|² − r².
    pub c: f64,
    /// b² − 4ac.
    pub discriminant: f64,
    /// What the discriminant said.
    pub outcome: Roots,
    /// [t0, t1] with t0 <= t1, when the discriminant is not negative.
    pub roots: Option<[f64; 2]>,
    /// Why each root was rejected (None: acceptable).
    pub rejected: [Option<Rejection>; 2],
    /// Index into `roots` of the root kept: the nearest acceptable one.
    pub kept: Option<usize>,
}

impl SphereTest {
    /// The t of the root kept.
    pub fn t(&self) -> Option<f64> {
        Some(self.roots?[self.kept?])
    }
}

impl Sphere {
    /// The paper's test: substitute the ray into the sphere's equation and solve
    /// a t² + b t + c = 0 with the direction as traced.
    /// Returns the numbers and the t of the root kept, if any.
    #[inline(always)]
    pub fn test(&self, ray: &Ray, span: Span) -> (SphereTest, Option<f64>) {
        // Set up the quadratic
        let oc = ray.origin - self.center;
        let a = ray.direction.dot(ray.direction);
        let b = 2.0 * ray.direction.dot(oc);
        let c = oc.dot(oc) - self.radius * self.radius;
        // Compute the sphere quadratic discriminant
        let discriminant = b * b - 4.0 * a * c;
        let mut test = SphereTest {
            a,
            b,
            c,
            discriminant,
            outcome: Roots::Miss,
            roots: None,
            rejected: [None, None],
            kept: None,
        };
        // A zero direction (a = 0) or a NaN makes no quadratic: count it as a miss.
        if discriminant.is_nan() || discriminant < 0.0 || a <= 0.0 {
            return (test, None);
        }
        test.outcome = if discriminant == 0.0 {
            Roots::Tangent
        } else {
            Roots::Two
        };
        let root = discriminant.sqrt();
        let roots = [(-b - root) / (2.0 * a), (-b + root) / (2.0 * a)];
        test.roots = Some(roots);
        test.rejected = [span.judge(roots[0]), span.judge(roots[1])];
        // Keep the nearest root in front of the origin and past epsilon
        test.kept = test.rejected.iter().position(Option::is_none);
        (test, test.t())
    }

    /// The outward unit normal at a point of the surface.
    pub fn normal_at(&self, point: DVec3) -> DVec3 {
        // Normalised rather than divided by r: for a tiny sphere far from the origin the
        // hit point's rounding is a large share of r.
        (point - self.center).normalize_or(DVec3::Z)
    }

    /// Longitude and latitude as arc lengths, so a checker square is `size` wide on
    /// the sphere's equator.
    pub fn surface_coordinates(&self, point: DVec3) -> (f64, f64) {
        let normal = self.normal_at(point);
        let longitude = normal.z.atan2(normal.x);
        let latitude = normal.y.clamp(-1.0, 1.0).asin();
        (longitude * self.radius, latitude * self.radius)
    }

    /// The paper's expanded form of c: l² + m² + n² + x1² + y1² + z1² + 2(−l x1 − m y1 − n z1) − r².
    pub fn paper_c(&self, origin: DVec3) -> f64 {
        let (l, m, n) = (self.center.x, self.center.y, self.center.z);
        let (x1, y1, z1) = (origin.x, origin.y, origin.z);
        l * l + m * m + n * n + x1 * x1 + y1 * y1 + z1 * z1 + 2.0 * (-l * x1 - m * y1 - n * z1)
            - self.radius * self.radius
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const EPS: f64 = 1e-6;

    fn unit() -> Sphere {
        Sphere {
            center: DVec3::ZERO,
            radius: 1.0,
        }
    }

    fn cast(origin: DVec3) -> SphereTest {
        unit().test(&Ray::new(origin, DVec3::Z), Span::open(EPS)).0
    }

    #[test]
    fn head_on_ray_cuts_at_four_and_six() {
        let t = cast(DVec3::new(0.0, 0.0, -5.0));
        assert_eq!((t.a, t.b, t.c, t.discriminant), (1.0, -10.0, 24.0, 4.0));
        assert_eq!(t.outcome, Roots::Two);
        assert_eq!(t.roots, Some([4.0, 6.0]));
        assert_eq!(t.kept, Some(0));
        assert_eq!(t.t(), Some(4.0));
    }

    #[test]
    fn grazing_ray_is_tangent() {
        let t = cast(DVec3::new(0.0, 1.0, -5.0));
        assert_eq!(t.discriminant, 0.0);
        assert_eq!(t.outcome, Roots::Tangent);
        assert_eq!(t.roots, Some([5.0, 5.0]));
    }

    #[test]
    fn passing_ray_misses() {
        let t = cast(DVec3::new(0.0, 2.0, -5.0));
        assert_eq!(t.discriminant, -12.0);
        assert_eq!(t.outcome, Roots::Miss);
        assert_eq!(t.roots, None);
        assert_eq!(t.t(), None);
    }

    #[test]
    fn ray_from_inside_keeps_the_far_root() {
        let t = cast(DVec3::ZERO);
        assert_eq!(t.roots, Some([-1.0, 1.0]));
        assert_eq!(t.rejected, [Some(Rejection::BehindOrigin), None]);
        assert_eq!(t.t(), Some(1.0));
    }

    #[test]
    fn sphere_behind_the_origin_is_not_hit() {
        let t = cast(DVec3::new(0.0, 0.0, 5.0));
        assert_eq!(t.roots, Some([-6.0, -4.0]));
        assert_eq!(t.rejected, [Some(Rejection::BehindOrigin); 2]);
        assert_eq!(t.t(), None);
    }

    #[test]
    fn unnormalised_direction_scales_a_and_t() {
        let s = unit();
        let ray = Ray::new(DVec3::new(0.0, 0.0, -5.0), DVec3::new(0.0, 0.0, 2.0));
        let (t, hit) = s.test(&ray, Span::open(EPS));
        assert_eq!(t.a, 4.0);
        assert_eq!(hit, Some(2.0));
        assert_eq!(s.normal_at(ray.at(2.0)), DVec3::new(0.0, 0.0, -1.0));
    }

    #[test]
    fn shadow_segment_ignores_blockers_past_the_light() {
        let s = unit();
        // The light sits at z = -2, before the sphere: the sphere is at t > 1.
        let ray = Ray::new(DVec3::new(0.0, 0.0, -5.0), DVec3::new(0.0, 0.0, 3.0));
        let (t, hit) = s.test(&ray, Span::segment(EPS));
        assert_eq!(t.rejected, [Some(Rejection::BeyondEnd); 2]);
        assert!(hit.is_none());
    }

    #[test]
    fn paper_expanded_c_matches_the_compact_form() {
        // A small deterministic generator: the test must not depend on a random crate.
        let mut state: u64 = 0x9e3779b97f4a7c15;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64 * 200.0 - 100.0
        };
        for _ in 0..1000 {
            let sphere = Sphere {
                center: DVec3::new(next(), next(), next()),
                radius: next().abs() + 0.1,
            };
            let origin = DVec3::new(next(), next(), next());
            let ray = Ray::new(origin, DVec3::new(next(), next(), next()));
            let compact = sphere.test(&ray, Span::open(EPS)).0.c;
            let expanded = sphere.paper_c(origin);
            let scale = origin.length_squared() + sphere.center.length_squared() + 1.0;
            assert!(
                (compact - expanded).abs() <= 1e-12 * scale,
                "{compact} vs {expanded}"
            );
        }
    }
}
