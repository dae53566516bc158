//! An OBJ file's triangles as `tobj` read them, before any transform, and the mesh made
//! of them with a transform. The two are apart so that the inspector's editor can keep
//! the first: a step of a mesh's transform or smoothness then transforms the triangles
//! again instead of reading and parsing a file of a million of them.

use super::folds::{Folded, folded};
use super::obj_lines::{at_line, coordinate_in_range, vertex_out_of_range, without_bom};
use super::read::{Models, models};
use super::transform::Transform;
use super::{FLAT, FlatFace, MAX_MESH_TRIANGLES, SmoothNormals, faces};
use crate::geometry::{Shape, Triangle};
use glam::DVec3;
use std::sync::OnceLock;

/// An OBJ file's triangles in the file's own space.
#[derive(Debug)]
pub(in crate::scene) struct Parsed {
    models: Vec<tobj::Model>,
    /// The triangles in the file (after its polygons are cut into triangles).
    pub total: usize,
    /// Whether the file names normals at its faces' corners.
    pub had_normals: bool,
    /// Its faces that do not survive being cut into triangles.
    pub folded: Option<Folded>,
    /// The triangles whose face names no normal at some corner, in order (tobj gave
    /// those corners another face's); read from the file's bytes when a smooth mesh of
    /// the file first needs them.
    unnamed: OnceLock<Vec<u32>>,
}

/// What making a mesh of a file found beside its triangles: the normals of a smooth mesh.
pub(super) struct Triangles {
    pub normals: Option<SmoothNormals>,
    pub total: usize,
    pub had_normals: bool,
    pub folded: Option<Folded>,
}

impl Parsed {
    /// Read an OBJ file's bytes; errors name the file's line. For a `smooth` mesh, a
    /// large file also finds its faces without normals as it is read.
    pub(super) fn read(bytes: &[u8], smooth: bool) -> Result<Parsed, String> {
        let bytes = without_bom(bytes);
        let Models { models, unnamed } = models(bytes, smooth)?;
        if models
            .iter()
            .any(|m| m.mesh.positions.iter().any(|&x| !coordinate_in_range(x)))
        {
            let line = vertex_out_of_range(bytes).unwrap_or(1);
            return Err(format!(
                "{}: expected a vertex of three finite numbers, each of magnitude at most {:e}",
                at_line(bytes, line),
                crate::scene::MAX_MAGNITUDE
            ));
        }
        let total: usize = models.iter().map(|m| m.mesh.indices.len() / 3).sum();
        if total > MAX_MESH_TRIANGLES {
            return Err(format!(
                "expected at most {MAX_MESH_TRIANGLES} triangles in a mesh, found {total}"
            ));
        }
        let had_normals = models.iter().any(|m| !m.mesh.normal_indices.is_empty());
        Ok(Parsed {
            folded: folded(&models, bytes),
            models,
            total,
            had_normals,
            unnamed: unnamed.map_or_else(OnceLock::new, OnceLock::from),
        })
    }

    /// The triangles whose faces name no normal at some corner, from the file's `bytes`
    /// the first time they are asked for.
    fn unnamed<'b>(
        &self,
        bytes: impl FnOnce() -> Result<&'b [u8], String>,
    ) -> Result<&[u32], String> {
        if let Some(unnamed) = self.unnamed.get() {
            return Ok(unnamed);
        }
        let unnamed = faces::without_normals(without_bom(bytes()?));
        Ok(self.unnamed.get_or_init(|| unnamed))
    }

    /// The mesh of these triangles with `transform`: its triangles (those with area)
    /// appended to `primitives` as parts of object `entity`. A smooth one needs the
    /// file's `bytes` (see [`Parsed::unnamed`]), whose error is returned.
    pub(super) fn mesh<'b>(
        &self,
        transform: &Transform,
        smooth: bool,
        bytes: impl FnOnce() -> Result<&'b [u8], String>,
        (primitives, entity): (&mut Vec<super::super::Primitive>, u32),
    ) -> Result<Triangles, String> {
        let smooth = smooth && self.had_normals;
        primitives.reserve(self.total);
        let mut normals = smooth.then(|| SmoothNormals {
            normals: Vec::new(),
            corners: Vec::with_capacity(self.total),
            flat: 0,
            against: 0,
            first_flat: None,
        });
        let unnamed = if smooth { self.unnamed(bytes)? } else { &[] };
        let mut unnamed = unnamed.iter().peekable();
        // A mirroring transform takes each face's corners a, c, b, so that the front is
        // still where the file's winding put it, and glass is still entered from outside.
        let order = if transform.mirrors() {
            [0, 2, 1]
        } else {
            [0, 1, 2]
        };
        let mut index = 0u32;
        for model in &self.models {
            let mesh = &model.mesh;
            // Each vertex and normal transformed once, not once for every face it is in.
            let positions: Vec<DVec3> = mesh
                .positions
                .chunks_exact(3)
                .map(|p| transform.point(DVec3::new(p[0], p[1], p[2])))
                .collect();
            let vertex = |i: u32| positions[i as usize];
            // The model's normals, transformed, go after those of the models before it; a
            // normal that cannot be normalised is left out (None), and a face with such a
            // corner is shaded flat.
            let first = normals.as_ref().map_or(0, |n| n.normals.len()) as u32;
            let mut usable = Vec::new();
            if let Some(list) = &mut normals {
                for n in mesh.normals.chunks_exact(3) {
                    let turned = (transform.normals * DVec3::new(n[0], n[1], n[2])).try_normalize();
                    usable.push(turned.is_some());
                    list.normals.push(turned.unwrap_or(DVec3::ZERO));
                }
            }
            let normal = |i: u32| {
                usable
                    .get(i as usize)
                    .copied()
                    .unwrap_or(false)
                    .then_some(first + i)
            };
            for (face, corners) in mesh.indices.chunks_exact(3).enumerate() {
                let named = unnamed.next_if_eq(&&index).is_none();
                let corners = order.map(|k| corners[k]);
                let vertices = corners.map(vertex);
                let (e1, e2) = (vertices[1] - vertices[0], vertices[2] - vertices[0]);
                let face_normal = e1.cross(e2);
                let area = face_normal.length();
                if area > 1e-12 * e1.length() * e2.length() && area.is_finite() {
                    if let Some(list) = &mut normals {
                        let corner_normals = mesh.normal_indices.get(face * 3..face * 3 + 3);
                        let at_corners = corner_normals.filter(|_| named).and_then(|n| {
                            let [a, b, c] = order.map(|k| normal(n[k]));
                            Some([a?, b?, c?])
                        });
                        let corners = at_corners.unwrap_or_else(|| {
                            // A corner without a usable normal: shaded by the face's own.
                            list.flat += 1;
                            list.first_flat.get_or_insert_with(|| FlatFace {
                                triangle: index,
                                unusable: named
                                    && corner_normals.is_some_and(|n| {
                                        n.iter().any(|&i| usable.get(i as usize) == Some(&false))
                                    }),
                                at: String::new(),
                            });
                            FLAT
                        });
                        let sum: DVec3 = at_corners
                            .into_iter()
                            .flatten()
                            .map(|i| list.normals[i as usize])
                            .sum();
                        list.against += usize::from(sum.dot(face_normal) < 0.0);
                        list.corners.push(corners);
                    }
                    primitives.push(super::super::Primitive {
                        shape: Shape::Triangle(Triangle { vertices }),
                        object: entity,
                        part: index,
                    });
                }
                index += 1;
            }
        }
        Ok(Triangles {
            normals,
            total: self.total,
            had_normals: self.had_normals,
            folded: self.folded.clone(),
        })
    }
}
