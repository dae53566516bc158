//! Glass inside glass: the transparent objects a ray travels inside, which give the
//! indices of refraction on each side of the next transparent surface it meets.
//!
//! The containment list of The Ray Tracer Challenge, carried down the ray tree rather
//! than rebuilt from every intersection along each ray: a refracted ray inherits its
//! parent's list changed by the surface it crossed, a reflected ray its parent's list as
//! it was (it stays on the same side). The eye is in air.

use crate::scene::{MAX_DEPTH, Scene};

/// The objects a ray is inside, outermost first. A ray is inside at most one object
/// per refraction above it in the tree, so [`MAX_DEPTH`] entries always suffice.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Media {
    objects: [usize; MAX_DEPTH as usize],
    len: usize,
}

/// The two sides of a transparent surface, as the containment list gives them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Crossing {
    /// The index of refraction the ray comes from.
    pub n1: f64,
    /// The index it goes into.
    pub n2: f64,
    /// What the ray is inside once it has crossed.
    pub beyond: Media,
}

impl Media {
    /// Outside everything: air, index 1.
    pub const AIR: Media = Media {
        objects: [0; MAX_DEPTH as usize],
        len: 0,
    };

    /// The objects, outermost first.
    pub fn objects(&self) -> &[usize] {
        &self.objects[..self.len]
    }

    /// The index of refraction of the innermost medium (1 for air).
    fn ior(&self, scene: &Scene) -> f64 {
        self.objects()
            .last()
            .map_or(1.0, |&o| scene.materials[scene.material_index(o)].ior)
    }

    /// Cross the surface of `object`, entering it (its front side) or leaving it.
    ///
    /// Entering puts the object innermost. Leaving takes out the innermost entry of the
    /// same material, so that the faces of a closed solid made of flat objects (a prism
    /// of quads) count as one object, and so that of two overlapping spheres of one glass
    /// either exit leaves "glass". Leaving what the list does not hold (a ray that began
    /// inside, a lone pane of glass met from behind) comes from the object's own index.
    pub fn cross(&self, scene: &Scene, object: usize, entering: bool) -> Crossing {
        let material = scene.material_index(object);
        let ior = scene.materials[material].ior;
        let mut beyond = *self;
        let mut n1 = self.ior(scene);
        if entering {
            // Always room: see the type's comment.
            if beyond.len < beyond.objects.len() {
                beyond.objects[beyond.len] = object;
                beyond.len += 1;
            }
            return Crossing {
                n1,
                n2: ior,
                beyond,
            };
        }
        let held = self
            .objects()
            .iter()
            .rposition(|&o| scene.material_index(o) == material);
        match held {
            Some(at) => {
                beyond.objects.copy_within(at + 1..self.len, at);
                beyond.len -= 1;
            }
            None => n1 = ior,
        }
        Crossing {
            n1,
            n2: beyond.ior(scene),
            beyond,
        }
    }
}
