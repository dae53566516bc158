//! Where a distributed light's shadow rays go: N × N points, one in each cell of a grid
//! over the light's surface (stratified), placed within its cell by a hash of the point
//! being lit, so that a pixel's tree, the image and any thread count agree bit for bit.

use crate::scene::{Light, LightShape};
use glam::DVec3;

/// The point of `light` that shadow ray `sample` (0 ≤ sample < N²) from `point` aims at.
///
/// A rect's cell (i, j) = (sample mod N, sample div N) spans [i/N, (i+1)/N] along
/// edge_u and [j/N, (j+1)/N] along edge_v. A sphere looks like a disc of its radius from
/// any point outside it, so its samples lie on the disc facing the point, in cells of
/// equal area: ring i of N (by the square root of the radius), sector j of N.
pub fn light_point(light: &Light, index: usize, sample: u32, point: DVec3) -> DVec3 {
    let n = f64::from(light.samples);
    let (i, j) = (
        f64::from(sample % light.samples),
        f64::from(sample / light.samples),
    );
    let (a, b) = jitter(point, index, sample);
    let (u, v) = ((i + a) / n, (j + b) / n);
    match light.shape {
        LightShape::Point => light.position,
        LightShape::Rect { edge_u, edge_v } => {
            light.position + (u - 0.5) * edge_u + (v - 0.5) * edge_v
        }
        LightShape::Sphere { radius } => {
            let facing = (point - light.position).try_normalize().unwrap_or(DVec3::Z);
            let (t1, t2) = facing.any_orthonormal_pair();
            let (r, angle) = (radius * u.sqrt(), std::f64::consts::TAU * v);
            light.position + r * (angle.cos() * t1 + angle.sin() * t2)
        }
    }
}

/// Two numbers in [0, 1) for a sample's place in its cell, from the point lit, the
/// light and the sample.
fn jitter(point: DVec3, light: usize, sample: u32) -> (f64, f64) {
    let seed = [point.x, point.y, point.z]
        .iter()
        .fold(mix(light as u64), |h, c| mix(h ^ c.to_bits()));
    let first = mix(seed ^ u64::from(sample));
    (unit(first), unit(mix(first)))
}

/// SplitMix64's finaliser: every bit of the input moves about half of the output's.
fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The top 53 bits as a number in [0, 1).
fn unit(bits: u64) -> f64 {
    (bits >> 11) as f64 / (1u64 << 53) as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    fn light(shape: LightShape, samples: u32) -> Light {
        Light {
            name: "tube".into(),
            position: DVec3::new(0.0, 5.0, 0.0),
            color: DVec3::ONE,
            shape,
            samples,
        }
    }

    #[test]
    fn a_rect_lights_samples_fill_one_cell_each() {
        let rect = LightShape::Rect {
            edge_u: DVec3::new(4.0, 0.0, 0.0),
            edge_v: DVec3::new(0.0, 0.0, 1.0),
        };
        let l = light(rect, 4);
        let point = DVec3::new(0.3, 0.0, -0.2);
        let mut cells: Vec<(i32, i32)> = (0..16)
            .map(|s| {
                let p = light_point(&l, 0, s, point);
                assert_eq!(p.y, 5.0);
                // Cell widths: 1 along x (4 / 4), 0.25 along z.
                (
                    ((p.x + 2.0) / 1.0).floor() as i32,
                    ((p.z + 0.5) / 0.25).floor() as i32,
                )
            })
            .collect();
        cells.sort();
        cells.dedup();
        assert_eq!(cells.len(), 16);
        assert!(
            cells
                .iter()
                .all(|&(i, j)| (0..4).contains(&i) && (0..4).contains(&j))
        );
        // The same point gives the same samples; another point, others.
        assert_eq!(light_point(&l, 0, 5, point), light_point(&l, 0, 5, point));
        assert_ne!(light_point(&l, 0, 5, point), light_point(&l, 0, 5, -point));
    }

    #[test]
    fn a_sphere_lights_samples_lie_on_the_disc_facing_the_point() {
        let l = light(LightShape::Sphere { radius: 0.5 }, 3);
        let point = DVec3::new(1.0, 0.0, 2.0);
        let facing = (point - l.position).normalize();
        for s in 0..9 {
            let offset = light_point(&l, 2, s, point) - l.position;
            assert!(offset.length() <= 0.5 + 1e-12);
            assert!(offset.dot(facing).abs() < 1e-12);
        }
    }
}
