//! Lights: points, and the paper's distributed sources, checked against their keys.

use super::SceneError;
use super::build::name_or;
use super::read::Locator;
use super::spec::{LightShapeName, LightSpec};
use glam::DVec3;
use toml::Spanned;

/// A light: a point, or the paper's distributed source, whose effect is the sum over
/// points of its surface.
#[derive(Clone, Debug, PartialEq)]
pub struct Light {
    /// Its name, or `light#N`.
    pub name: String,
    /// Where it is: the point, or the centre of its surface.
    pub position: DVec3,
    /// Colour times intensity.
    pub color: DVec3,
    /// A point, a rectangle or a sphere.
    pub shape: LightShape,
    /// N: a distributed light sends N × N shadow rays from each point it lights; 1 for
    /// a point light.
    pub samples: u32,
}

/// The surface a light shines from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LightShape {
    /// A point at the light's position.
    Point,
    /// A rectangle centred on the position, with these two edges (a fluorescent tube:
    /// a long thin one).
    Rect {
        /// One edge, whole length.
        edge_u: DVec3,
        /// The other edge.
        edge_v: DVec3,
    },
    /// A ball of this radius centred on the position.
    Sphere {
        /// Its radius.
        radius: f64,
    },
}

impl Light {
    /// The shadow rays a point sends to this light: N × N for a distributed light.
    pub fn shadow_rays(&self) -> u32 {
        self.samples * self.samples
    }
}

/// A light, its shape checked against the keys it has.
pub(super) fn light(
    here: &Locator,
    index: usize,
    spec: &Spanned<LightSpec>,
) -> Result<Light, SceneError> {
    let l = spec.get_ref();
    let fault = |message: String| Err(here.at(spec.span(), message));
    let given = [
        ("edge_u", l.edge_u.is_some()),
        ("edge_v", l.edge_v.is_some()),
        ("radius", l.radius.is_some()),
    ];
    let wants: &[&str] = match l.shape {
        LightShapeName::Point => &[],
        LightShapeName::Rect => &["edge_u", "edge_v"],
        LightShapeName::Sphere => &["radius"],
    };
    let shape_name = match l.shape {
        LightShapeName::Point => "a point light",
        LightShapeName::Rect => "a rect light",
        LightShapeName::Sphere => "a sphere light",
    };
    for (key, present) in given {
        if present && !wants.contains(&key) {
            return fault(format!(
                "expected no {key} on {shape_name} (edge_u and edge_v belong to shape = \"rect\", radius to shape = \"sphere\")"
            ));
        }
        if !present && wants.contains(&key) {
            return fault(format!("expected {key} on {shape_name}"));
        }
    }
    let shape = match (l.edge_u, l.edge_v, l.radius) {
        (Some(u), Some(v), _) => {
            let (u, v) = (u.0, v.0);
            if u.cross(v).length() <= 1e-12 * u.length() * v.length() {
                return fault(
                    "expected edge_v not parallel to edge_u (the light would be a line)".into(),
                );
            }
            LightShape::Rect {
                edge_u: u,
                edge_v: v,
            }
        }
        (_, _, Some(radius)) => LightShape::Sphere { radius: radius.0 },
        _ => LightShape::Point,
    };
    let samples = match (shape, l.samples) {
        (LightShape::Point, Some(n)) if n.0 > 1 => {
            return fault(format!(
                "expected samples = 1 on a point light, found {}: only a rect or sphere light has points to sample",
                n.0
            ));
        }
        (_, Some(n)) => n.0,
        (LightShape::Point, None) => 1,
        // Enough for a visible penumbra, cheap enough for the inspector.
        (_, None) => 4,
    };
    Ok(Light {
        name: name_or(&l.name, "light", index),
        position: l.position.0,
        color: l.color.0 * l.intensity.0,
        shape,
        samples,
    })
}
