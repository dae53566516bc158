//! Where a mesh's triangles go: the scale, rotation and translation its `[[meshes]]`
//! table gives, applied to each vertex (and its inverse transpose to each normal).

use super::super::SceneError;
use super::super::read::Locator;
use super::super::spec::MeshSpec;
use crate::scene::MAX_MAGNITUDE;
use glam::{DMat3, DVec3};

/// The transform of a mesh: each vertex is scaled, rotated about x, then y, then z, and
/// then moved by `translate` (so `translate` is where the file's origin lands).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Transform {
    pub linear: DMat3,
    pub translate: DVec3,
    /// The inverse transpose of `linear`, which carries normals.
    pub normals: DMat3,
}

impl Transform {
    pub fn new(scale: DVec3, degrees: DVec3, translate: DVec3) -> Transform {
        let rotate = DMat3::from_rotation_z(degrees.z.to_radians())
            * DMat3::from_rotation_y(degrees.y.to_radians())
            * DMat3::from_rotation_x(degrees.x.to_radians());
        let linear = rotate * DMat3::from_diagonal(scale);
        Transform {
            linear,
            translate,
            normals: rotate * DMat3::from_diagonal(scale.recip()),
        }
    }

    pub fn point(&self, p: DVec3) -> DVec3 {
        self.linear * p + self.translate
    }

    /// Whether it mirrors (an odd number of negative scales): the file's corners then
    /// run clockwise seen from the side that was their front.
    pub fn mirrors(&self) -> bool {
        self.linear.determinant() < 0.0
    }
}

/// The scale of a mesh: one number or one per axis, none of them zero.
pub(super) fn scale(here: &Locator, spec: &MeshSpec) -> Result<DVec3, SceneError> {
    let Some(value) = &spec.scale else {
        return Ok(DVec3::ONE);
    };
    let number = |v: &toml::Value| match v {
        toml::Value::Float(x) => Some(*x),
        toml::Value::Integer(i) => Some(*i as f64),
        _ => None,
    };
    let scale = match value.get_ref() {
        toml::Value::Array(axes) if axes.len() == 3 => {
            let axes: Option<Vec<f64>> = axes.iter().map(number).collect();
            axes.map(|a| DVec3::new(a[0], a[1], a[2]))
        }
        v => number(v).map(DVec3::splat),
    };
    // Held to every scene number's largest magnitude, as `translate` is: a vertex
    // scaled stays far from overflow in the tests' squares and products.
    let fits = |s: DVec3| {
        s.is_finite() && s.cmpne(DVec3::ZERO).all() && s.abs().max_element() <= MAX_MAGNITUDE
    };
    match scale {
        Some(s) if fits(s) => Ok(s),
        _ => Err(here.at(
            value.span(),
            format!(
                "expected a scale: a number, or [x, y, z], finite, not 0 and of magnitude at most {MAX_MAGNITUDE:e}"
            ),
        )),
    }
}
