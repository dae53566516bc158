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

    #[test]
    fn ray_along_the_normal_is_not_bent() {
        let bend = refract(-DVec3::Y, DVec3::Y, 1.0, 1.5);
        assert!(close(bend.direction.unwrap(), -DVec3::Y));
        assert_eq!(bend.cos_i, 1.0);
    }
}
