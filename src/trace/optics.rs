//! The directions and terms of Whitted's shading model.

use glam::DVec3;

/// The mirror direction of unit `d` about unit `n`: r = d − 2 (d·n) n.
#[inline]
pub fn reflect(d: DVec3, n: DVec3) -> DVec3 {
    d - 2.0 * d.dot(n) * n
}

/// Snell's law for unit `d` meeting a surface whose unit normal `n` faces the ray,
/// going from index `n1` into index `n2`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Snell {
    /// cos θi = −d·n.
    pub cos_i: f64,
    /// sin² θt = (n1/n2)² (1 − cos² θi); above 1 there is no refracted ray.
    pub sin2_t: f64,
    /// The refracted unit direction, None under total internal reflection.
    pub direction: Option<DVec3>,
}

/// Snell's law: the refracted direction of unit `d` at unit normal `n` (facing the ray),
/// from index `n1` into `n2`, with the numbers that decide it.
#[inline]
pub fn refract(d: DVec3, n: DVec3, n1: f64, n2: f64) -> Snell {
    let eta = n1 / n2;
    let cos_i = (-d.dot(n)).min(1.0);
    let sin2_t = eta * eta * (1.0 - cos_i * cos_i);
    let direction = (sin2_t <= 1.0).then(|| eta * d + (eta * cos_i - (1.0 - sin2_t).sqrt()) * n);
    Snell {
        cos_i,
        sin2_t,
        direction,
    }
}

/// Schlick's approximation of the Fresnel reflectance, with the numbers it is made of.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Schlick {
    /// The reflectance head-on: R0 = ((n1 − n2) / (n1 + n2))².
    pub r0: f64,
    /// The cosine the approximation uses: cos θi, or cos θt when n1 > n2 (the larger
    /// angle, so that R reaches 1 where total internal reflection begins).
    pub cos: f64,
    /// R = R0 + (1 − R0)(1 − cos)⁵: the share of the light the surface reflects; 1 under
    /// total internal reflection.
    pub reflectance: f64,
}

/// Schlick's reflectance from index `n1` into `n2`, with Snell's cos θi and sin² θt.
#[inline]
pub fn schlick(n1: f64, n2: f64, cos_i: f64, sin2_t: f64) -> Schlick {
    let r0 = ((n1 - n2) / (n1 + n2)).powi(2);
    let cos = if n1 > n2 {
        (1.0 - sin2_t).max(0.0).sqrt()
    } else {
        cos_i
    };
    // The same test as `refract`'s: beyond it there is no refracted ray.
    let reflectance = if sin2_t > 1.0 {
        1.0
    } else {
        r0 + (1.0 - r0) * (1.0 - cos).powi(5)
    };
    Schlick {
        r0,
        cos,
        reflectance,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: DVec3, b: DVec3) -> bool {
        (a - b).length() < 1e-12
    }

    #[test]
    fn reflection_mirrors_about_the_normal() {
        let d = DVec3::new(1.0, -1.0, 0.0).normalize();
        assert!(close(
            reflect(d, DVec3::Y),
            DVec3::new(1.0, 1.0, 0.0).normalize()
        ));
    }

    #[test]
    fn refraction_into_glass_obeys_snell() {
        // 45° into glass: sin θt = sin 45° / 1.5.
        let d = DVec3::new(1.0, -1.0, 0.0).normalize();
        let bend = refract(d, DVec3::Y, 1.0, 1.5);
        let t = bend.direction.unwrap();
        let sin_t = t.x / t.length();
        assert!((sin_t - (0.5f64.sqrt() / 1.5)).abs() < 1e-12);
        assert!((t.length() - 1.0).abs() < 1e-12);
        assert!((bend.sin2_t - 0.5 / 2.25).abs() < 1e-12);
    }

    #[test]
    fn refraction_out_of_glass_bends_away_and_back() {
        let d = DVec3::new(1.0, -1.0, 0.0).normalize();
        let inside = refract(d, DVec3::Y, 1.0, 1.5).direction.unwrap();
        let out = refract(inside, DVec3::Y, 1.5, 1.0).direction.unwrap();
        assert!(close(out, d));
    }

    #[test]
    fn steep_exit_from_glass_is_totally_reflected() {
        // 60° inside glass: sin² θt = 2.25 · 0.75 > 1.
        let d = DVec3::new(60f64.to_radians().sin(), -(60f64.to_radians().cos()), 0.0);
        let bend = refract(d, DVec3::Y, 1.5, 1.0);
        assert!(bend.sin2_t > 1.0);
        assert_eq!(bend.direction, None);
    }

    /// The Ray Tracer Challenge's three numbers.
    #[test]
    fn schlick_gives_the_books_reflectances() {
        // Inside glass at 45° from the axis of a unit sphere (√2/2 off-centre): beyond
        // the critical angle.
        let outward = DVec3::new(0.0, 1.0, 1.0).normalize();
        let snell = refract(DVec3::Y, -outward, 1.5, 1.0);
        assert_eq!(snell.direction, None);
        assert_eq!(
            schlick(1.5, 1.0, snell.cos_i, snell.sin2_t).reflectance,
            1.0
        );
        // Head-on into glass of index 1.5.
        let snell = refract(-DVec3::Y, DVec3::Y, 1.0, 1.5);
        assert!((schlick(1.0, 1.5, snell.cos_i, snell.sin2_t).reflectance - 0.04).abs() < 1e-12);
        // A ray 0.99 off-centre of a unit sphere, met from air.
        let point = DVec3::new(0.0, 0.99, -(1.0 - 0.99f64 * 0.99).sqrt());
        let snell = refract(DVec3::Z, point, 1.0, 1.5);
        let r = schlick(1.0, 1.5, snell.cos_i, snell.sin2_t).reflectance;
        // The book's 0.48873 is within its own tolerance of 1e-4 of the exact value,
        // 0.04 + 0.96 (1 − √0.0199)⁵ = 0.488814...
        let exact = 0.04 + 0.96 * (1.0 - 0.0199f64.sqrt()).powi(5);
        assert!(
            (r - exact).abs() < 1e-12 && (r - 0.48873).abs() < 1e-4,
            "{r}"
        );
    }

    #[test]
    fn ray_along_the_normal_is_not_bent() {
        let bend = refract(-DVec3::Y, DVec3::Y, 1.0, 1.5);
        assert!(close(bend.direction.unwrap(), -DVec3::Y));
        assert_eq!(bend.cos_i, 1.0);
    }
}
