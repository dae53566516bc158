//! The ray diagram: a 2D cross-section of the scene through a pixel's primary ray, like
//! the paper's Figures 4 and 6. Objects become the curves where they cut the plane; the
//! rays of the tree become segments. Used by the inspector's diagram panel and by SVG
//! figures; it computes geometry for drawing only, never optics.

use crate::geometry::Shape;
use crate::raytree::{Outcome, RayNode, RayTree};
use crate::scene::Scene;
use crate::trace::RayKind;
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
const OFF_PLANE: f64 = 1e-3;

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

    pub fn project(&self, p: DVec3) -> DVec2 {
        let local = p - self.origin;
        DVec2::new(local.dot(self.x), local.dot(self.y))
    }

    /// Signed distance of a point from the plane.
    pub fn height(&self, p: DVec3) -> f64 {
        (p - self.origin).dot(self.normal)
    }
}

/// Something drawn in the diagram.
#[derive(Clone, Debug, PartialEq)]
pub enum Figure {
    /// A sphere's cut: a circle. `cut` is false when the sphere misses the plane and the
    /// circle is its outline seen along the normal, drawn as such.
    Circle {
        name: String,
        center: DVec2,
        radius: f64,
        cut: bool,
    },
    /// A flat object's cut: a segment (a plane's runs far past the view and is clipped).
    Segment {
        name: String,
        from: DVec2,
        to: DVec2,
    },
    Light {
        name: String,
        at: DVec2,
        off_plane: bool,
    },
    Eye {
        at: DVec2,
    },
    /// The image plane's trace in the section, the window the pixel is on.
    ImagePlane {
        from: DVec2,
        to: DVec2,
    },
    Ray(RaySegment),
}

/// One ray of the tree as drawn.
#[derive(Clone, Debug, PartialEq)]
pub struct RaySegment {
    pub node: usize,
    pub kind: RayKind,
    pub from: DVec2,
    pub to: DVec2,
    /// A shadow ray that was blocked (or attenuated) before its light.
    pub blocked: bool,
    /// The ray leaves the section plane: the segment is its projection.
    pub projected: bool,
}

/// How far a ray that hits nothing is drawn, as a multiple of the diagram's size.
const MISS_LENGTH: f64 = 1.5;

/// The figures of a tree's diagram.
pub fn figures(scene: &Scene, tree: &RayTree, section: &Section) -> Vec<Figure> {
    let scale = scene_scale(scene, tree);
    let mut out = Vec::new();
    for object in &scene.objects {
        if let Some(f) = cut(&object.name, &object.shape, section, scale) {
            out.push(f);
        }
    }
    for light in &scene.lights {
        out.push(Figure::Light {
            name: light.name.clone(),
            at: section.project(light.position),
            off_plane: section.height(light.position).abs() > OFF_PLANE * scale,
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
    })
}

/// Where an object cuts the section plane.
fn cut(name: &str, shape: &Shape, section: &Section, scale: f64) -> Option<Figure> {
    let name = name.to_string();
    match shape {
        Shape::Sphere(s) => {
            let h = section.height(s.center);
            let center = section.project(s.center);
            Some(if h.abs() < s.radius {
                Figure::Circle {
                    name,
                    center,
                    radius: (s.radius * s.radius - h * h).sqrt(),
                    cut: true,
                }
            } else {
                Figure::Circle {
                    name,
                    center,
                    radius: s.radius,
                    cut: false,
                }
            })
        }
        Shape::Plane(p) => {
            let (point, dir) = plane_line(p.point, p.normal, section)?;
            let reach = scale * MISS_LENGTH * 2.0;
            Some(Figure::Segment {
                name,
                from: section.project(point - dir * reach),
                to: section.project(point + dir * reach),
            })
        }
        Shape::Disc(d) => {
            // The chord of the disc along its plane's line through the section.
            let (point, dir) = plane_line(d.center, d.normal, section)?;
            let along = (d.center - point).dot(dir);
            let offset = (d.center - (point + along * dir)).length();
            if offset > d.radius {
                return None;
            }
            let half = (d.radius * d.radius - offset * offset).sqrt();
            let mid = point + along * dir;
            Some(Figure::Segment {
                name,
                from: section.project(mid - half * dir),
                to: section.project(mid + half * dir),
            })
        }
        Shape::Quad(q) => {
            // Clip the quad's outline against the plane: the points where its edges cross.
            let corners = [
                q.corner,
                q.corner + q.edge_u,
                q.corner + q.edge_u + q.edge_v,
                q.corner + q.edge_v,
            ];
            let mut crossings = Vec::new();
            for i in 0..4 {
                let (a, b) = (corners[i], corners[(i + 1) % 4]);
                let (ha, hb) = (section.height(a), section.height(b));
                if ha.abs() <= OFF_PLANE * scale {
                    crossings.push(a);
                } else if ha * hb < 0.0 {
                    crossings.push(a + (b - a) * (ha / (ha - hb)));
                }
            }
            let (first, last) = (crossings.first()?, crossings.last()?);
            Some(Figure::Segment {
                name,
                from: section.project(*first),
                to: section.project(*last),
            })
        }
    }
}

/// The line where a plane (point, normal) meets the section: a point on it and its unit
/// direction; None when the two planes are parallel.
fn plane_line(point: DVec3, normal: DVec3, section: &Section) -> Option<(DVec3, DVec3)> {
    let dir = normal.cross(section.normal).try_normalize()?;
    // The point of the line nearest the section's origin: solve within the section plane
    // for the point whose distance along `normal` matches the plane.
    let in_plane = section.normal.cross(dir); // in the section, perpendicular to the line
    let denom = in_plane.dot(normal);
    if denom.abs() < 1e-12 {
        return None;
    }
    let s = (point - section.origin).dot(normal) / denom;
    Some((section.origin + s * in_plane, dir))
}

/// The image plane's trace: the window one unit in front of the eye, through the pixel.
fn image_plane(scene: &Scene, tree: &RayTree, section: &Section) -> Option<Figure> {
    let cam = &scene.camera;
    let pixel_point = cam.eye + tree.root.direction?;
    let (half_width, half_height) = cam.half_extents();
    let (axis, half) = if section.y.dot(cam.true_up()).abs() >= section.y.dot(cam.right()).abs() {
        (cam.true_up(), half_height)
    } else {
        (cam.right(), half_width)
    };
    // The window's centre line along `axis`, shifted to pass through the pixel.
    let centre = cam.eye + cam.forward();
    let offset = (pixel_point - centre).dot(axis);
    Some(Figure::ImagePlane {
        from: section.project(pixel_point + (-half - offset) * axis),
        to: section.project(pixel_point + (half - offset) * axis),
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
    use std::path::Path;

    fn scene() -> Scene {
        Scene::parse(
            Path::new("d.toml"),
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
            top.height(DVec3::new(3.0, 0.0, 5.0)).abs() < 1e-9,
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
