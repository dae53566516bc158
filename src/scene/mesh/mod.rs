//! Triangle meshes from OBJ files: `[[meshes]]` names a file, a material and a transform,
//! and its triangles join the scene's primitives, through the hierarchy like any object.
//!
//! The OBJ text is parsed by `tobj` (`read`, a large file on two threads: `halves`); the
//! core reads no file, so the layer above hands over the bytes of each file a scene names
//! ([`MeshFiles`]). `tobj` says what is wrong but not where: `obj_lines` finds the line
//! (and [`face_lines`] a triangle's, or a [`FaceIndex`] without reading the whole file).

mod corners;
mod face_index;
mod faces;
mod file;
mod folds;
mod halves;
mod obj_lines;
mod parsed;
mod read;
mod transform;

use super::build::name_or;
use super::read::Locator;
use super::reuse::{KeptMesh, Outside, mesh_key};
use super::spec::MeshSpec;
pub use face_index::FaceIndex;
pub use faces::{FaceLine, face_lines};
pub use file::{FileVersion, MeshFile, MeshFiles};
pub use folds::Folded;
use glam::DVec3;
pub(super) use parsed::Parsed;
use parsed::Triangles;
use std::ops::Range;
use std::sync::Arc;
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
    /// The file's faces of four corners or more whose triangles face opposite ways.
    pub folded: Option<Folded>,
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
    /// Kept triangles whose corners' normals point, together, to the back of the face
    /// (against its winding): the file's normals or its winding are probably reversed.
    /// A hit turns the interpolated normal round to the side of the face's own.
    pub against: usize,
    /// The first of the triangles shaded flat, so that a warning can point at its face.
    pub first_flat: Option<FlatFace>,
}

/// The face of the first triangle of a smooth mesh that is shaded flat, and why.
#[derive(Clone, Debug, PartialEq)]
pub struct FlatFace {
    /// The triangle, by its index among the file's triangles.
    pub triangle: u32,
    /// A corner names a normal that cannot be normalised (of length 0, or not a
    /// number); else a corner names no normal at all.
    pub unusable: bool,
    /// `line N (`f …`)`: where the face is in the file, read from its bytes once the
    /// mesh is made.
    pub at: String,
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
                        folded: mesh.folded.clone(),
                    };
                    kept.push(mesh);
                    (read, version)
                }
                None => {
                    // The file's triangles as read for a mesh of the same file version
                    // (another of this scene, or one of the scene before, kept by the
                    // editor) are transformed again; else the file is read.
                    let parsed = key.and_then(|(reuse, key)| {
                        kept.iter()
                            .find(|m| m.key.file == key.file)
                            .and_then(|m| m.parsed.clone())
                            .or_else(|| reuse.parsed(key.file))
                    });
                    let parsed = match parsed {
                        Some(parsed) => parsed,
                        None => {
                            let bytes = mesh_file.bytes().map_err(cannot_read)?;
                            Arc::new(
                                Parsed::read(bytes, spec.smooth)
                                    .map_err(|why| at(format!("in mesh file \"{file}\", {why}")))?,
                            )
                        }
                    };
                    let bytes = &mut mesh_file;
                    let mut read = parsed
                        .mesh(
                            &transform,
                            spec.smooth,
                            move || bytes.bytes(),
                            (primitives, entity),
                        )
                        .map_err(cannot_read)?;
                    // Only a warning's place: a file that cannot be read again for it
                    // names the triangle instead.
                    if let Some(first) = read.normals.as_mut().and_then(|n| n.first_flat.as_mut()) {
                        first.at = face_at(mesh_file.bytes().ok(), first.triangle);
                    }
                    if let Some((_, key)) = key {
                        kept.push(KeptMesh {
                            key,
                            primitives: primitives[start..].to_vec(),
                            normals: read.normals.clone(),
                            total: read.total,
                            had_normals: read.had_normals,
                            folded: read.folded.clone(),
                            parsed: Some(parsed),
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
            folded: read.folded,
            version,
            transform: [scale, rotate, translate],
        });
    }
    if let Some(reuse) = outside.reuse {
        reuse.keep_meshes(kept);
    }
    Ok(meshes)
}

/// `line N (`f …`)`: the face of the file's triangle `triangle`, found in the file's
/// `bytes`; without them (the file cannot be read again), the triangle's number.
fn face_at(bytes: Option<&[u8]>, triangle: u32) -> String {
    let face = bytes.and_then(|b| Some((b, face_lines(b, &[triangle]).pop().flatten()?)));
    match face {
        Some((bytes, face)) => obj_lines::at_line(obj_lines::without_bom(bytes), face.line),
        None => format!("triangle {triangle}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const CUBE_CORNER: &str = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n";

    /// The error of reading OBJ bytes untransformed.
    fn error_of(bytes: &[u8]) -> String {
        Parsed::read(bytes, true).err().unwrap()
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
            err.starts_with("line 5 (`f 1 2 4`), column 7: a face names a vertex"),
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
            "line 2 (`v 1 zero 0`), column 5: expected a vertex: v and three numbers, x y z, found `zero`"
        );
        let binary = b"v 0 0 0\n\xff\xfe\x00\n";
        let err = error_of(binary);
        assert_eq!(
            err,
            "line 2: not UTF-8 text; expected an OBJ file, which is text"
        );
        // Not a number, and a number larger than a scene's may be.
        for (text, line) in [
            (
                "v 0 0 0\nv 1 0 0\nv 0 1 nan\nf 1 2 3\n",
                "line 3 (`v 0 1 nan`)",
            ),
            (
                "v 0 0 0\nv 1e10 0 0\nv 0 1 0\nf 1 2 3\n",
                "line 2 (`v 1e10 0 0`)",
            ),
        ] {
            assert_eq!(
                error_of(text.as_bytes()),
                format!(
                    "{line}: expected a vertex of three finite numbers, each of magnitude at most 1e9"
                )
            );
        }
    }

    #[test]
    fn smooth_normals_follow_the_rotation() {
        // The normal (0, 0, 1) turned 90° about x points along −y.
        let t = Transform::new(DVec3::ONE, DVec3::new(90.0, 0.0, 0.0), DVec3::ZERO);
        let mut primitives = Vec::new();
        let bytes = CUBE_CORNER.as_bytes();
        let parsed = Parsed::read(bytes, true).unwrap();
        let read = parsed
            .mesh(&t, true, || Ok(bytes), (&mut primitives, 0))
            .unwrap();
        let [na, _, _] = read.normals.unwrap().at(0).unwrap();
        assert!((na - DVec3::NEG_Y).length() < 1e-12, "{na}");
        assert_eq!((read.total, primitives.len()), (1, 1));
    }
}
