use glam::DVec3;
use serde::{Deserialize, Serialize};

/// A ray `origin + t * direction`, written parametrically as in the paper.
///
/// The direction is kept as traced and is *not* normalised: a primary ray runs from the
/// eye to its pixel on the image plane and a shadow ray from a point to its light, so
/// the paper's `a = d·d` is generally not 1 and a shadow blocker lies at 0 < t < 1.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Ray {
    /// Where the ray starts (t = 0).
    pub origin: DVec3,
    /// Where it goes: the point at t = 1 is origin + direction.
    pub direction: DVec3,
}

impl Ray {
    /// The ray from `origin` along `direction`.
    pub fn new(origin: DVec3, direction: DVec3) -> Self {
        Ray { origin, direction }
    }

    /// The point at parameter t.
    pub fn at(&self, t: f64) -> DVec3 {
        self.origin + t * self.direction
    }
}
