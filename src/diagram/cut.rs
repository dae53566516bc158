//! Where the scene's objects cut the section plane, and the image plane's trace in it.

use super::section::{OFF_PLANE, Section};
use super::{Figure, MISS_LENGTH};
use crate::geometry::Shape;
use crate::scene::Scene;
use crate::tree::RayTree;
use glam::DVec3;

/// Where an object cuts the section plane.
pub(super) fn cut(name: &str, shape: &Shape, section: &Section, scale: f64) -> Option<Figure> {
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
        Shape::Quad(q) => polygon(
            name,
            &[
                q.corner(),
                q.corner() + q.edge_u(),
                q.corner() + q.edge_u() + q.edge_v(),
                q.corner() + q.edge_v(),
            ],
            section,
            scale,
        ),
        Shape::Triangle(t) => polygon(name, &t.vertices, section, scale),
    }
}

/// Where a flat polygon's outline crosses the section: the segment between the first and
/// last points where its edges cross (a convex polygon crosses a plane at most twice).
fn polygon(name: String, corners: &[DVec3], section: &Section, scale: f64) -> Option<Figure> {
    let mut crossings = Vec::new();
    for (i, &a) in corners.iter().enumerate() {
        let b = corners[(i + 1) % corners.len()];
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
pub(super) fn image_plane(scene: &Scene, tree: &RayTree, section: &Section) -> Option<Figure> {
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
