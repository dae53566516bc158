//! The plane a ray diagram is drawn in: through the primary ray, along the camera's up
//! (side view) or its right (top view).

use crate::scene::Scene;
use crate::tree::RayTree;
use glam::{DVec2, DVec3};

/// Which plane through the primary ray is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum View {
    /// The plane of the primary ray and the camera's up vector: up is up.
    #[default]
    Side,
    /// The plane of the primary ray and the camera's right vector, seen from above.
    Top,
}

/// A plane through the eye with two in-plane axes and its normal.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Section {
    /// The eye, where the primary ray starts: the diagram's origin.
    pub origin: DVec3,
    /// The diagram's x axis: along the primary ray.
    pub x: DVec3,
    /// The diagram's y axis.
    pub y: DVec3,
    /// Normal to the plane: the distance of a point from the section.
    pub normal: DVec3,
}

/// Points farther than this from the section plane count as off it, as a share of the
/// scene's size: about what a reader could see in the picture.
pub(super) const OFF_PLANE: f64 = 1e-3;

impl Section {
    /// The section through the primary ray of `tree` in the scene's camera frame.
    pub fn through(scene: &Scene, tree: &RayTree, view: View) -> Section {
        let origin = tree.root.origin.unwrap_or(scene.camera.eye);
        let forward = tree
            .root
            .direction
            .and_then(|d| d.try_normalize())
            .unwrap_or(scene.camera.forward());
        let up = scene.camera.true_up();
        let right = scene.camera.right();
        let across = match view {
            View::Side => up,
            View::Top => -right,
        };
        // The axis in the plane perpendicular to the ray; fall back to the other camera
        // axis if the ray runs along this one.
        let y = (across - across.dot(forward) * forward)
            .try_normalize()
            .unwrap_or_else(|| (right - right.dot(forward) * forward).normalize());
        Section {
            origin,
            x: forward,
            y,
            normal: forward.cross(y),
        }
    }

    /// A point's place in the diagram: its coordinates along the section's axes.
    pub fn project(&self, p: DVec3) -> DVec2 {
        let local = p - self.origin;
        DVec2::new(local.dot(self.x), local.dot(self.y))
    }

    /// Signed distance of a point from the plane.
    pub fn height(&self, p: DVec3) -> f64 {
        (p - self.origin).dot(self.normal)
    }
}
