use crate::geometry::Ray;
use glam::DVec3;

/// A pinhole camera: the paper's centre of projection and a window on the image plane
/// one unit in front of it.
#[derive(Clone, Debug, PartialEq)]
pub struct Camera {
    /// The centre of projection, where every primary ray starts.
    pub eye: DVec3,
    look_at: DVec3,
    up: DVec3,
    /// Vertical field of view, degrees.
    fov: f64,
    /// The image's width in pixels.
    pub width: u32,
    /// The image's height in pixels.
    pub height: u32,
    // The orthonormal frame, derived once: forward, right and true up.
    forward: DVec3,
    right: DVec3,
    true_up: DVec3,
    /// Half the image plane's height at distance 1: tan(fov / 2).
    half_height: f64,
}

impl Camera {
    /// A camera; None when the view direction is zero or parallel to `up`.
    pub fn new(
        eye: DVec3,
        look_at: DVec3,
        up: DVec3,
        fov: f64,
        width: u32,
        height: u32,
    ) -> Option<Camera> {
        let forward = (look_at - eye).try_normalize()?;
        let right = forward.cross(up).try_normalize()?;
        // Parallel up and view vectors leave a cross product of rounding noise.
        if forward.cross(up.normalize()).length() < 1e-9 {
            return None;
        }
        Some(Camera {
            eye,
            look_at,
            up,
            fov,
            width,
            height,
            forward,
            right,
            true_up: right.cross(forward),
            half_height: (fov.to_radians() / 2.0).tan(),
        })
    }

    /// The same camera with an image of another size (the field of view is kept).
    pub fn resized(&self, width: u32, height: u32) -> Camera {
        Camera {
            width,
            height,
            ..self.clone()
        }
    }

    /// The unit view direction, from the eye towards `look_at`.
    pub fn forward(&self) -> DVec3 {
        self.forward
    }

    /// The camera's right: forward × true up.
    pub fn right(&self) -> DVec3 {
        self.right
    }

    /// Half the image window's width and height at distance 1, as primary rays use them.
    pub fn half_extents(&self) -> (f64, f64) {
        let half_width = self.half_height * f64::from(self.width) / f64::from(self.height);
        (half_width, self.half_height)
    }

    /// The camera's unit up, perpendicular to the view direction.
    pub fn true_up(&self) -> DVec3 {
        self.true_up
    }

    /// The primary ray through the centre of pixel (x, y), y growing downwards.
    ///
    /// Its direction runs from the eye to the pixel's point on the image plane at
    /// distance 1, unnormalised, as in the paper.
    pub fn primary_ray(&self, x: u32, y: u32) -> Ray {
        self.primary_ray_at(f64::from(x) + 0.5, f64::from(y) + 0.5)
    }

    /// The primary ray through the point (x, y) of the image, in pixels from its top
    /// left corner: pixel (0, 0) spans [0, 1] × [0, 1] and its centre is (0.5, 0.5).
    pub fn primary_ray_at(&self, x: f64, y: f64) -> Ray {
        let (half_width, half_height) = self.half_extents();
        let u = (x / f64::from(self.width) * 2.0 - 1.0) * half_width;
        let v = (1.0 - y / f64::from(self.height) * 2.0) * half_height;
        Ray::new(self.eye, self.forward + u * self.right + v * self.true_up)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn camera() -> Camera {
        Camera::new(DVec3::new(0.0, 0.0, 5.0), DVec3::ZERO, DVec3::Y, 90.0, 4, 2).unwrap()
    }

    #[test]
    fn rays_pass_through_pixel_centres_on_the_image_plane() {
        let c = camera();
        // Half height tan(45°) = 1, half width 2; pixel (0, 0) centre is at u = -1.5, v = 0.5.
        let ray = c.primary_ray(0, 0);
        assert!((ray.direction - DVec3::new(-1.5, 0.5, -1.0)).length() < 1e-12);
        assert_eq!(ray.origin, DVec3::new(0.0, 0.0, 5.0));
    }

    #[test]
    fn up_parallel_to_the_view_has_no_camera() {
        assert!(Camera::new(DVec3::ZERO, DVec3::Y, DVec3::Y, 60.0, 8, 8).is_none());
        assert!(Camera::new(DVec3::ZERO, DVec3::ZERO, DVec3::Y, 60.0, 8, 8).is_none());
    }
}
