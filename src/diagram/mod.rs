//! The ray diagram: a 2D cross-section of the scene through a pixel's primary ray, like
//! the paper's Figures 4 and 6. Objects become the curves where they cut the plane; the
//! rays of the tree become segments. Used by the inspector's diagram panel and by SVG
//! figures; it computes geometry for drawing only, never optics.

mod cut;
pub mod labels;
mod section;

pub use section::{Section, View};

use crate::printable;
use crate::scene::{Light, LightShape, Scene};
use crate::trace::RayKind;
use crate::tree::{Outcome, RayNode, RayTree};
use cut::{cut, image_plane};
use glam::DVec2;
use section::OFF_PLANE;

/// Something drawn in the diagram.
#[derive(Clone, Debug, PartialEq)]
pub enum Figure {
    /// A sphere's cut: a circle. `cut` is false when the sphere misses the plane and the
    /// circle is its outline seen along the normal, drawn as such.
    Circle {
        /// The sphere's name.
        name: String,
        /// The circle's centre in the diagram.
        center: DVec2,
        /// Its radius in scene units.
        radius: f64,
        /// Whether the plane cuts the sphere.
        cut: bool,
    },
    /// A flat object's cut: a segment (a plane's runs far past the view and is clipped).
    Segment {
        /// The object's name.
        name: String,
        /// One end of the cut.
        from: DVec2,
        /// The other end.
        to: DVec2,
    },
    /// A light, as a point (its position projected when it is off the plane).
    Light {
        /// The light's name.
        name: String,
        /// Where it is drawn.
        at: DVec2,
        /// Whether it lies off the plane (and is drawn where it projects).
        off_plane: bool,
        /// A distributed light's surface as projected, a closed outline (the rect's four
        /// corners, the sphere's silhouette); empty for a point light.
        outline: Vec<DVec2>,
    },
    /// The eye, where every primary ray starts.
    Eye {
        /// Where it is drawn.
        at: DVec2,
    },
    /// The image plane's trace in the section, the window the pixel is on.
    ImagePlane {
        /// One edge of the window.
        from: DVec2,
        /// The other edge.
        to: DVec2,
    },
    /// A ray of the tree.
    Ray(RaySegment),
}

/// One ray of the tree as drawn.
#[derive(Clone, Debug, PartialEq)]
pub struct RaySegment {
    /// The ray's id in the tree.
    pub node: usize,
    /// Primary, shadow, reflected or refracted.
    pub kind: RayKind,
    /// Where the ray starts, in the diagram.
    pub from: DVec2,
    /// Where it ends: its hit, its first blocker or light, or far away for a miss.
    pub to: DVec2,
    /// A shadow ray that was blocked (or attenuated) before its light.
    pub blocked: bool,
    /// The ray leaves the section plane: the segment is its projection.
    pub projected: bool,
    /// One of a distributed light's shadow rays after its first: drawn, but left
    /// unlabelled, the first ray's label standing for them all.
    pub grouped: bool,
}

/// How far a ray that hits nothing is drawn, as a multiple of the diagram's size.
pub(super) const MISS_LENGTH: f64 = 1.5;

/// The figures of a tree's diagram.
pub fn figures(scene: &Scene, tree: &RayTree, section: &Section) -> Vec<Figure> {
    let scale = scene_scale(scene, tree);
    let mut out = Vec::new();
    // Each primitive's cut; a mesh's triangles are cut one by one and named once, at
    // the first (an unnamed figure is drawn without a label).
    let mut named = vec![false; scene.object_count()];
    for primitive in &scene.primitives {
        let object = primitive.object as usize;
        let name = match named[object] {
            false => printable::line(scene.object_name(object)),
            true => "".into(),
        };
        if let Some(f) = cut(&name, &primitive.shape, section, scale) {
            named[object] = true;
            out.push(f);
        }
    }
    for light in &scene.lights {
        out.push(Figure::Light {
            name: printable::line(&light.name).into_owned(),
            at: section.project(light.position),
            off_plane: section.height(light.position).abs() > OFF_PLANE * scale,
            outline: outline(light, section),
        });
    }
    out.push(Figure::Eye {
        at: section.project(scene.camera.eye),
    });
    if let Some(window) = image_plane(scene, tree, section) {
        out.push(window);
    }
    for node in tree.nodes() {
        if let Some(ray) = ray_segment(node, section, scale) {
            out.push(Figure::Ray(ray));
        }
    }
    out
}

/// The projected outline of a distributed light's surface.
fn outline(light: &Light, section: &Section) -> Vec<DVec2> {
    let c = light.position;
    match light.shape {
        LightShape::Point => Vec::new(),
        LightShape::Rect { edge_u, edge_v } => [(-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)]
            .iter()
            .map(|&(a, b)| section.project(c + a * edge_u + b * edge_v))
            .collect(),
        LightShape::Sphere { radius } => {
            // A sphere projects to a circle of its radius about its projected centre.
            let centre = section.project(c);
            (0..24)
                .map(|k| {
                    let angle = std::f64::consts::TAU * f64::from(k) / 24.0;
                    centre + radius * DVec2::new(angle.cos(), angle.sin())
                })
                .collect()
        }
    }
}

/// A length that stands for the scene's size: miss rays and tolerances scale with it.
fn scene_scale(scene: &Scene, tree: &RayTree) -> f64 {
    let mut extent: f64 = 1.0;
    for node in tree.nodes() {
        if let (Some(o), Some(hit)) = (node.origin, node.hit) {
            extent = extent.max((hit.point - o).length());
        }
    }
    for light in &scene.lights {
        extent = extent.max((light.position - scene.camera.eye).length());
    }
    extent
}

fn ray_segment(node: &RayNode, section: &Section, scale: f64) -> Option<RaySegment> {
    let (origin, direction) = (node.origin?, node.direction?);
    let end = match node.kind {
        RayKind::Shadow => {
            let first_blocker = node.blockers.iter().map(|b| b.t).fold(1.0, f64::min);
            origin + first_blocker * direction
        }
        // A miss is drawn long, to stand for a ray that goes on.
        _ => node
            .hit
            .map_or(origin + direction.normalize() * scale * MISS_LENGTH, |h| {
                h.point
            }),
    };
    let projected = [origin, end]
        .iter()
        .any(|p| section.height(*p).abs() > OFF_PLANE * scale);
    Some(RaySegment {
        node: node.id,
        kind: node.kind,
        from: section.project(origin),
        to: section.project(end),
        blocked: matches!(node.outcome, Outcome::Blocked | Outcome::Attenuated),
        projected,
        grouped: node.sample.is_some_and(|s| s > 0),
    })
}

/// The box to fit the view to: the primary ray, and every point where a ray starts (the
/// hit points that sent rays on) within reach of the primary hit, reach being one and a
/// half times the primary ray's length. That is where the tree happens; rays that go
/// farther run on past the edge of the view.
pub fn ray_bounds(figures: &[Figure]) -> (DVec2, DVec2) {
    let primary = figures.iter().find_map(|f| match f {
        Figure::Ray(r) if r.kind == RayKind::Primary => Some(r),
        _ => None,
    });
    let Some(primary) = primary else {
        return (DVec2::splat(-1.0), DVec2::splat(1.0));
    };
    let reach = 1.5 * (primary.to - primary.from).length();
    let (mut lo, mut hi) = (primary.from.min(primary.to), primary.from.max(primary.to));
    for f in figures {
        if let Figure::Ray(r) = f
            && (r.from - primary.to).length() <= reach
        {
            lo = lo.min(r.from);
            hi = hi.max(r.from);
        }
    }
    let pad = ((hi - lo) * 0.15).max(DVec2::splat(0.1));
    (lo - pad, hi + pad)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scene() -> Scene {
        Scene::parse("d.toml",
            "[camera]\neye = [0, 0, 5]\nlook_at = [0, 0, 0]\nwidth = 20\nheight = 20\n[[lights]]\nname = \"off\"\nposition = [3, 0, 5]\n[[lights]]\nname = \"on\"\nposition = [0, 3, 5]\n[[spheres]]\ncenter = [0, 0, 0]\nradius = 1\nmaterial = { reflection = 0.5 }\n",
        )
        .unwrap()
    }

    #[test]
    fn a_ray_in_the_plane_keeps_its_length() {
        let s = scene();
        let tree = RayTree::of_pixel(&s, 10, 10);
        let section = Section::through(&s, &tree, View::Side);
        let figures = figures(&s, &tree, &section);
        let Some(Figure::Ray(primary)) = figures
            .iter()
            .find(|f| matches!(f, Figure::Ray(r) if r.node == 0))
        else {
            panic!("the primary ray is drawn");
        };
        let hit = tree.root.hit.unwrap();
        let length_3d = (hit.point - tree.root.origin.unwrap()).length();
        assert!(((primary.to - primary.from).length() - length_3d).abs() < 1e-9);
        assert!(!primary.projected);
        // It runs along the diagram's x axis from the eye.
        assert!(primary.from.length() < 1e-12 && primary.to.y.abs() < 1e-9);
    }

    #[test]
    fn a_ray_out_of_the_plane_is_marked_projected() {
        let s = scene();
        let tree = RayTree::of_pixel(&s, 10, 10);
        let section = Section::through(&s, &tree, View::Side);
        let figures = figures(&s, &tree, &section);
        let shadow_to = |light: &str| {
            let index = tree.lights.iter().position(|l| l == light).unwrap();
            let node = tree
                .root
                .shadows
                .iter()
                .find(|n| n.light == Some(index))
                .unwrap()
                .id;
            figures.iter().find_map(|f| match f {
                Figure::Ray(r) if r.node == node => Some(r.clone()),
                _ => None,
            })
        };
        // The side view holds up: the light above the eye is in the plane, the one to
        // the right is not.
        assert!(!shadow_to("on").unwrap().projected);
        assert!(shadow_to("off").unwrap().projected);
        let top = Section::through(&s, &tree, View::Top);
        assert!(
            top.height(glam::DVec3::new(3.0, 0.0, 5.0)).abs() < 1e-9,
            "the top view holds the right light"
        );
    }

    #[test]
    fn a_sphere_through_the_plane_is_cut_in_a_circle() {
        let s = scene();
        let tree = RayTree::of_pixel(&s, 10, 10);
        let section = Section::through(&s, &tree, View::Side);
        let circle = figures(&s, &tree, &section)
            .into_iter()
            .find_map(|f| match f {
                Figure::Circle {
                    radius,
                    cut,
                    center,
                    ..
                } => Some((radius, cut, center)),
                _ => None,
            });
        let (radius, cut, center) = circle.unwrap();
        assert!(cut && radius > 0.99 && radius <= 1.0);
        assert!((center.x - 5.0).abs() < 0.01);
    }
}
