//! Triangle meshes from OBJ files: `[[meshes]]` names a file, a material and a transform,
//! and its triangles join the scene's primitives, through the hierarchy like any object.
//!
//! The OBJ text is parsed by `tobj` (`read`, a large file on two threads: `halves`); the
//! core reads no file, so the layer above hands over the bytes of each file a scene names
//! ([`MeshFiles`]). `tobj` says what is wrong but not where: `obj_lines` finds the line
//! (and [`face_lines`] a triangle's, or a [`FaceIndex`] without reading the whole file).

mod face_index;
mod faces;
mod file;
mod halves;
mod obj_lines;
mod read;
mod transform;

use super::build::name_or;
use super::read::Locator;
use super::reuse::{KeptMesh, Outside, mesh_key};
use super::spec::MeshSpec;
use crate::geometry::{Shape, Triangle};
pub use face_index::FaceIndex;
pub use faces::{FaceLine, face_lines};
pub use file::{FileVersion, MeshFile, MeshFiles};
use glam::DVec3;
use obj_lines::{at_line, non_finite_vertex, without_bom};
use read::models;
use std::ops::Range;
use transform::{Transform, scale};

/// The most triangles a mesh may have. A mesh is held as the scene's primitives and
/// their hierarchy, some 300 bytes a triangle, so this many cost about 6 GB.
pub const MAX_MESH_TRIANGLES: usize = 20_000_000;

/// A mesh of the scene: its triangles are the primitives `first..first + count` of
/// [`super::Scene::primitives`].
#[derive(Clone, Debug, PartialEq)]
pub struct Mesh {
    /// Its name, or `mesh#N`.
    pub name: String,
    /// The OBJ file, as the scene names it.
    pub file: String,
    /// Index into `Scene::materials`.
    pub material: usize,
    /// Where its triangles are among the scene's primitives.
    pub primitives: Range<usize>,
    /// The triangles in the file (after its polygons are cut into triangles), counting
    /// those with no area, which are left out.
    pub triangles: usize,
    /// For `smooth = true` with normals in the file: the vertex normals.
    pub normals: Option<SmoothNormals>,
    /// `smooth = true` asked for normals the file does not have.
    pub smooth_without_normals: bool,
    /// The version of the file it was read from.
    pub version: FileVersion,
    /// The numbers its triangles were made with: scale, rotation (degrees about x, y,
    /// z) and translation.
    pub transform: [DVec3; 3],
}

impl Mesh {
    /// Whether the scene asked for it smooth (`smooth = true`).
    pub fn smooth(&self) -> bool {
        self.normals.is_some() || self.smooth_without_normals
    }
}

/// The vertex normals of a smooth mesh, shared by the triangles that meet at a vertex (a
/// million-triangle mesh keeps 24 MB of them, not the 72 MB of three per triangle).
#[derive(Clone, Debug, PartialEq)]
pub struct SmoothNormals {
    /// The file's normals, transformed and of unit length.
    pub normals: Vec<DVec3>,
    /// For each kept triangle, the normals at a, b and c; `u32::MAX` at each for one
    /// shaded flat.
    pub corners: Vec<[u32; 3]>,
    /// Kept triangles shaded flat, by their own normal, as in a flat mesh: a corner of
    /// their face names no normal in the file, or one that cannot be normalised.
    pub flat: usize,
}

/// The corners of a triangle of a smooth mesh that is shaded flat.
const FLAT: [u32; 3] = [u32::MAX; 3];

impl SmoothNormals {
    /// The normals at the corners of kept triangle `k`; None when it is shaded flat.
    #[inline]
    pub fn at(&self, k: usize) -> Option<[DVec3; 3]> {
        let corners = self.corners[k];
        (corners != FLAT).then(|| corners.map(|i| self.normals[i as usize]))
    }
}

impl Mesh {
    /// The normal to shade by at barycentric (u, v) of kept triangle `k`: the vertex
    /// normals interpolated, or None for a flat mesh or a triangle shaded flat.
    pub fn smooth_normal(&self, k: usize, (u, v): (f64, f64)) -> Option<DVec3> {
        let [na, nb, nc] = self.normals.as_ref()?.at(k)?;
        (na * (1.0 - u - v) + nb * u + nc * v).try_normalize()
    }
}

/// What reading an OBJ file found beside its triangles: the normals of a smooth mesh.
struct Triangles {
    normals: Option<SmoothNormals>,
    total: usize,
    had_normals: bool,
}

/// Read an OBJ file's bytes, its triangles (transformed, those with area) appended to
/// `primitives` as parts of object `entity`; errors name the file's line.
fn read_obj(
    bytes: &[u8],
    transform: &Transform,
    smooth: bool,
    (primitives, entity): (&mut Vec<super::Primitive>, u32),
) -> Result<Triangles, String> {
    let bytes = without_bom(bytes);
    let models = models(bytes)?;
    if models
        .iter()
        .any(|m| m.mesh.positions.iter().any(|x| !x.is_finite()))
    {
        let line = non_finite_vertex(bytes).unwrap_or(1);
        return Err(format!(
            "{}: expected a vertex of three finite numbers",
            at_line(bytes, line)
        ));
    }
    let total: usize = models.iter().map(|m| m.mesh.indices.len() / 3).sum();
    if total > MAX_MESH_TRIANGLES {
        return Err(format!(
            "expected at most {MAX_MESH_TRIANGLES} triangles in a mesh, found {total}"
        ));
    }
    let had_normals = models.iter().any(|m| !m.mesh.normal_indices.is_empty());
    let smooth = smooth && had_normals;
    primitives.reserve(total);
    let mut normals = smooth.then(|| SmoothNormals {
        normals: Vec::new(),
        corners: Vec::with_capacity(total),
        flat: 0,
    });
    // The triangles whose face names no normal at some corner, in order (tobj gave
    // those corners another face's).
    let unnamed = if smooth {
        faces::without_normals(bytes)
    } else {
        Vec::new()
    };
    let mut unnamed = unnamed.iter().peekable();
    let mut index = 0u32;
    for model in &models {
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
            let vertices = [vertex(corners[0]), vertex(corners[1]), vertex(corners[2])];
            let (e1, e2) = (vertices[1] - vertices[0], vertices[2] - vertices[0]);
            let area = e1.cross(e2).length();
            if area > 1e-12 * e1.length() * e2.length() && area.is_finite() {
                if let Some(list) = &mut normals {
                    let at_corners = mesh
                        .normal_indices
                        .get(face * 3..face * 3 + 3)
                        .filter(|_| named)
                        .and_then(|n| Some([normal(n[0])?, normal(n[1])?, normal(n[2])?]));
                    let corners = at_corners.unwrap_or_else(|| {
                        // A corner without a usable normal: shaded by the face's own.
                        list.flat += 1;
                        FLAT
                    });
                    list.corners.push(corners);
                }
                primitives.push(super::Primitive {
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
        total,
        had_normals,
    })
}

/// The scene's meshes, their triangles appended to `shapes` as primitives (with the
/// index of the mesh's entity and of the triangle in its file).
pub(super) fn meshes(
    here: &Locator,
    specs: &[MeshSpec],
    outside: Outside,
    mut material: impl FnMut(usize, &MeshSpec) -> Result<usize, super::SceneError>,
    primitives: &mut Vec<super::Primitive>,
    first_entity: usize,
) -> Result<Vec<Mesh>, super::SceneError> {
    let mut meshes = Vec::new();
    let mut kept = Vec::new();
    for (i, spec) in specs.iter().enumerate() {
        let file = spec.file.get_ref();
        let at = |message: String| here.at(spec.file.span(), message);
        let Some(files) = outside.files else {
            return Err(at(format!(
                "cannot read mesh file \"{file}\": this scene was given as text, without its folder (open it from its file)"
            )));
        };
        let (scale, rotate, translate) = (
            scale(here, spec)?,
            spec.rotate.map_or(DVec3::ZERO, |r| r.0),
            spec.translate.map_or(DVec3::ZERO, |t| t.0),
        );
        let transform = Transform::new(scale, rotate, translate);
        let material = material(i, spec)?;
        let start = primitives.len();
        let entity = (first_entity + i) as u32;
        let (read, version) = {
            // The file's bytes go as soon as its triangles are read.
            let cannot_read = |why| at(format!("in mesh file \"{file}\": {why}"));
            let mut mesh_file = files(file).map_err(cannot_read)?;
            let version = mesh_file.version;
            // Only a reading that may reuse pays for a key (a hash of the file's bytes
            // when their version is not known: only then are they read for it).
            let key = match outside.reuse {
                Some(reuse) => {
                    let bytes = match version.0 {
                        Some(_) => &[][..],
                        None => mesh_file.bytes().map_err(cannot_read)?,
                    };
                    let numbers = [scale, rotate, translate];
                    Some((
                        reuse,
                        mesh_key((bytes, version), numbers, spec.smooth, entity),
                    ))
                }
                None => None,
            };
            match key.and_then(|(reuse, key)| reuse.take_mesh(key)) {
                Some(mesh) => {
                    primitives.extend_from_slice(&mesh.primitives);
                    let read = Triangles {
                        normals: mesh.normals.clone(),
                        total: mesh.total,
                        had_normals: mesh.had_normals,
                    };
                    kept.push(mesh);
                    (read, version)
                }
                None => {
                    let bytes = mesh_file.bytes().map_err(cannot_read)?;
                    let read = read_obj(bytes, &transform, spec.smooth, (primitives, entity))
                        .map_err(|why| at(format!("in mesh file \"{file}\", {why}")))?;
                    if let Some((_, key)) = key {
                        kept.push(KeptMesh {
                            key,
                            primitives: primitives[start..].to_vec(),
                            normals: read.normals.clone(),
                            total: read.total,
                            had_normals: read.had_normals,
                        });
                    }
                    (read, version)
                }
            }
        };
        meshes.push(Mesh {
            name: name_or(&spec.name, "mesh", i),
            file: file.clone(),
            material,
            primitives: start..primitives.len(),
            triangles: read.total,
            normals: read.normals,
            smooth_without_normals: spec.smooth && !read.had_normals,
            version,
            transform: [scale, rotate, translate],
        });
    }
    if let Some(reuse) = outside.reuse {
        reuse.keep_meshes(kept);
    }
    Ok(meshes)
}

#[cfg(test)]
mod tests {
    use super::*;

    const CUBE_CORNER: &str = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n";

    /// The error of reading OBJ bytes untransformed.
    fn error_of(bytes: &[u8]) -> String {
        let identity = Transform::new(DVec3::ONE, DVec3::ZERO, DVec3::ZERO);
        read_obj(bytes, &identity, false, (&mut Vec::new(), 0))
            .err()
            .unwrap()
    }

    #[test]
    fn the_transform_scales_then_rotates_then_translates() {
        // (1, 0, 0) scaled by 2 is (2, 0, 0); 90° about z takes it to (0, 2, 0); then +1 in x.
        let t = Transform::new(DVec3::splat(2.0), DVec3::new(0.0, 0.0, 90.0), DVec3::X);
        assert!((t.point(DVec3::X) - DVec3::new(1.0, 2.0, 0.0)).length() < 1e-12);
    }

    #[test]
    fn a_face_past_the_vertices_is_located_on_its_line() {
        let text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 4\n";
        let err = error_of(text.as_bytes());
        assert!(
            err.starts_with("line 5 (`f 1 2 4`): a face names a vertex"),
            "{err}"
        );
        // A positive index may name a vertex given after the face.
        let forward = "f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n";
        let err = error_of(forward.as_bytes());
        assert!(err.starts_with("line 5 (`f 1 2 9`)"), "{err}");
    }

    #[test]
    fn a_broken_number_is_located_on_its_line() {
        let text = "v 0 0 0\nv 1 zero 0\nv 0 1 0\nf 1 2 3\n";
        let err = error_of(text.as_bytes());
        assert_eq!(
            err,
            "line 2 (`v 1 zero 0`): expected a vertex: v and three numbers, x y z"
        );
        let binary = b"v 0 0 0\n\xff\xfe\x00\n";
        let err = error_of(binary);
        assert_eq!(
            err,
            "line 2: not UTF-8 text; expected an OBJ file, which is text"
        );
        let text = "v 0 0 0\nv 1 0 0\nv 0 1 nan\nf 1 2 3\n";
        let err = error_of(text.as_bytes());
        assert_eq!(
            err,
            "line 3 (`v 0 1 nan`): expected a vertex of three finite numbers"
        );
    }

    #[test]
    fn smooth_normals_follow_the_rotation() {
        // The normal (0, 0, 1) turned 90° about x points along −y.
        let t = Transform::new(DVec3::ONE, DVec3::new(90.0, 0.0, 0.0), DVec3::ZERO);
        let mut primitives = Vec::new();
        let read = read_obj(CUBE_CORNER.as_bytes(), &t, true, (&mut primitives, 0)).unwrap();
        let [na, _, _] = read.normals.unwrap().at(0).unwrap();
        assert!((na - DVec3::NEG_Y).length() < 1e-12, "{na}");
        assert_eq!((read.total, primitives.len()), (1, 1));
    }
}
