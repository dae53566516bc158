//! What each ray of a tree brings to its pixel: the tree's answer to "where does this
//! colour come from", as a frame debugger's pixel history answers it for a draw call.

use super::{RayNode, RayTree};
use crate::trace::RayKind;
use glam::DVec3;

impl RayTree {
    /// The colour each ray adds to the pixel, indexed by ray id. The primary ray's is the
    /// pixel's colour; a reflected or refracted ray's is the colour it returns times the
    /// weights along its path; a shadow ray's is what its light added at the hit it left
    /// from (the diffuse and specular terms), times the weights to that hit (one of a
    /// distributed light's rays: its part of them, by what it let through). A ray's
    /// share less its children's is the ambient term of its own hit.
    pub fn shares(&self) -> Vec<DVec3> {
        let mut shares = Vec::new();
        gather(&self.root, 1.0, &mut shares);
        shares
    }
}

/// `node`'s share and its children's, `scale` being the product of the weights from the
/// primary ray to `node` (its own included).
fn gather(node: &RayNode, scale: f64, shares: &mut Vec<DVec3>) {
    set(shares, node.id, scale * node.color);
    for shadow in &node.shadows {
        let added = node
            .lighting
            .iter()
            .find(|term| Some(term.light) == shadow.light)
            .map_or(DVec3::ZERO, |term| term.diffuse + term.specular);
        // A distributed light's terms scale with the mean of its rays' visibilities: each
        // ray brings its part of that mean.
        let part = if shadow.sample.is_some() {
            let all: f64 = node
                .shadows
                .iter()
                .filter(|s| s.light == shadow.light)
                .map(RayNode::visibility)
                .sum();
            if all > 0.0 {
                shadow.visibility() / all
            } else {
                0.0
            }
        } else {
            1.0
        };
        set(shares, shadow.id, scale * part * added);
    }
    for child in [&node.reflected, &node.refracted].into_iter().flatten() {
        debug_assert_ne!(child.kind, RayKind::Shadow);
        gather(child, scale * child.weight, shares);
    }
}

fn set(shares: &mut Vec<DVec3>, id: usize, share: DVec3) {
    if shares.len() <= id {
        shares.resize(id + 1, DVec3::ZERO);
    }
    shares[id] = share;
}

#[cfg(test)]
mod tests {
    use crate::lesson;
    use crate::tree::{RayNode, RayTree};
    use glam::DVec3;

    /// Lesson 20's probe pixels (the Whitted scene): mirror and glass, shadow rays at
    /// each hit.
    fn probes() -> Vec<RayTree> {
        let scene = lesson::find(20).unwrap().scene().unwrap();
        let probes = &scene.lesson.as_ref().unwrap().probes;
        probes
            .iter()
            .map(|p| RayTree::of_pixel(&scene, p.pixel.0, p.pixel.1))
            .collect()
    }

    #[test]
    fn the_primary_ray_brings_the_whole_pixel() {
        for tree in probes() {
            assert_eq!(tree.shares()[0], tree.root.color);
        }
    }

    /// Every ray that hit: its share is its ambient term, scaled by the weights to it,
    /// plus its children's shares; returns how many rays were checked.
    fn check(node: &RayNode, scale: f64, shares: &[DVec3]) -> usize {
        let mut checked = 0;
        if let Some(ambient) = node.ambient {
            let children: DVec3 = node.children().map(|c| shares[c.id]).sum();
            let gap = shares[node.id] - children - scale * ambient;
            assert!(gap.abs().max_element() < 1e-12, "ray {}: {gap}", node.id);
            checked += 1;
        }
        for child in [&node.reflected, &node.refracted].into_iter().flatten() {
            checked += check(child, scale * child.weight, shares);
        }
        checked
    }

    #[test]
    fn a_ray_brings_its_ambient_term_and_its_childrens_shares() {
        let mut checked = 0;
        for tree in probes() {
            let shares = tree.shares();
            assert_eq!(shares.len(), tree.nodes().len());
            checked += check(&tree.root, 1.0, &shares);
        }
        assert!(checked >= 10, "{checked} hits");
    }
}
