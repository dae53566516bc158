//! What a scene read anew may take again from the scene read before it: the inspector's
//! edits of a scene with a large mesh read the whole scene again for every step of a
//! value, where the mesh's file, transform and the hierarchy mostly stay the same.

use super::mesh::{Folded, Parsed};
use super::{FileVersion, MeshFiles, Primitive, Scene, SmoothNormals};
use crate::geometry::{Accel, Shape};
use glam::DVec3;
use std::fmt;
use std::hash::{DefaultHasher, Hasher};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

/// The meshes read and the hierarchy built for the scene read last, taken again by the
/// next scene where they would come out the same (a mesh of the same file bytes,
/// transform, smoothness and place among the objects; a hierarchy over the same shapes;
/// a file's triangles as read, before a transform, for a mesh of the same file bytes).
/// It holds one scene's meshes and hierarchy and its files' triangles, so it costs
/// about their memory (for a million-triangle file, some 50 MB of the last).
#[derive(Default)]
pub struct Reuse {
    meshes: Mutex<Vec<KeptMesh>>,
    accel: Mutex<Option<(u64, Accel)>>,
    /// Meshes and hierarchies taken again so far.
    taken: AtomicUsize,
}

/// A mesh as reading its file left it: its primitives, and what else was read.
#[derive(Debug)]
pub(super) struct KeptMesh {
    pub key: MeshKey,
    pub primitives: Vec<Primitive>,
    pub normals: Option<SmoothNormals>,
    pub total: usize,
    pub had_normals: bool,
    pub folded: Option<Folded>,
    /// Its file's triangles as read, before the transform, so that a mesh of the same
    /// file with another transform or smoothness does not read the file again; None for
    /// a mesh of a scene shown ([`Reuse::of`]: a scene does not keep them).
    pub parsed: Option<Arc<Parsed>>,
}

impl fmt::Debug for Reuse {
    // The counts, not the million triangles a mesh may keep.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let meshes = self.meshes.lock().map_or(0, |m| m.len());
        let accel = self.accel.lock().is_ok_and(|a| a.is_some());
        f.debug_struct("Reuse")
            .field("meshes", &meshes)
            .field("hierarchy", &accel)
            .field("taken", &self.taken())
            .finish()
    }
}

impl Reuse {
    /// How many meshes and hierarchies were taken again instead of being made anew.
    pub fn taken(&self) -> usize {
        self.taken.load(Ordering::Relaxed)
    }

    /// The mesh kept under `key`, if any, taken out (the scene read now keeps it again).
    pub(super) fn take_mesh(&self, key: MeshKey) -> Option<KeptMesh> {
        let mut kept = self.meshes.lock().ok()?;
        let at = kept.iter().position(|m| m.key == key)?;
        self.taken.fetch_add(1, Ordering::Relaxed);
        Some(kept.swap_remove(at))
    }

    /// The triangles as read of the file known by `file` (a [`MeshKey`]'s), if a mesh
    /// kept has them.
    pub(super) fn parsed(&self, file: u64) -> Option<Arc<Parsed>> {
        let kept = self.meshes.lock().ok()?;
        let parsed = kept.iter().find(|m| m.key.file == file)?.parsed.clone()?;
        self.taken.fetch_add(1, Ordering::Relaxed);
        Some(parsed)
    }

    /// Keep the meshes of the scene just read, in place of those of the one before.
    pub(super) fn keep_meshes(&self, meshes: Vec<KeptMesh>) {
        if let Ok(mut kept) = self.meshes.lock() {
            *kept = meshes;
        }
    }

    /// What `scene` may give the next scene read: its meshes of files whose versions
    /// are known (their bytes are not kept to hash) and its hierarchy. The inspector's
    /// editor starts from the scene shown, so that its first reading of the same files
    /// does not parse a large mesh or build its hierarchy again.
    pub fn of(scene: &Scene) -> Reuse {
        let objects = scene.objects.len();
        let meshes = scene
            .meshes
            .iter()
            .enumerate()
            .filter(|(_, m)| m.version.0.is_some());
        let meshes: Vec<KeptMesh> = (meshes.map(|(i, m)| KeptMesh {
            key: mesh_key(
                (&[], m.version),
                m.transform,
                m.smooth(),
                (objects + i) as u32,
            ),
            primitives: scene.primitives[m.primitives.clone()].to_vec(),
            normals: m.normals.clone(),
            total: m.triangles,
            // Read only for a smooth mesh, which had normals unless it is said not to.
            had_normals: !m.smooth_without_normals,
            folded: m.folded.clone(),
            parsed: None,
        }))
        .collect();
        // The hierarchy is known by its meshes' keys: when every mesh has one.
        let keys = meshes.iter().map(|m| m.key.shapes);
        let accel = (meshes.len() == scene.meshes.len()).then(|| {
            (
                accel_key(&scene.primitives[..objects], keys),
                scene.accel.clone(),
            )
        });
        Reuse {
            meshes: Mutex::new(meshes),
            accel: Mutex::new(accel),
            taken: AtomicUsize::new(0),
        }
    }

    /// The hierarchy over `primitives`, the scene's `objects` and then the triangles of
    /// the meshes just kept: the one kept if it was built over the same shapes, else a
    /// new one, kept for the next scene.
    pub(super) fn accel(&self, primitives: &[Primitive], objects: usize) -> Accel {
        let build = || Accel::build(primitives.iter().map(|p| &p.shape));
        let Ok(meshes) = self.meshes.lock() else {
            return build();
        };
        let key = accel_key(&primitives[..objects], meshes.iter().map(|m| m.key.shapes));
        drop(meshes);
        let Ok(mut kept) = self.accel.lock() else {
            return build();
        };
        if let Some((_, accel)) = kept.as_ref().filter(|(k, _)| *k == key) {
            self.taken.fetch_add(1, Ordering::Relaxed);
            return accel.clone();
        }
        let accel = build();
        *kept = Some((key, accel.clone()));
        accel
    }
}

/// Where a scene's reading gets what is not in its text: the bytes of the mesh files it
/// names, and what it may take again from the scene read before.
#[derive(Clone, Copy, Default)]
pub(super) struct Outside<'a> {
    pub files: Option<MeshFiles<'a>>,
    pub reuse: Option<&'a Reuse>,
}

/// What a mesh is known by: its file (the file's version, or its bytes when that is not
/// known), what its triangles' shapes are made from (the file and the numbers of its
/// transform), and the whole mesh (those, its smoothness and its place among the scene's
/// objects).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct MeshKey {
    pub file: u64,
    pub shapes: u64,
    pub mesh: u64,
}

/// The key of a mesh read from `bytes` of `version` with the transform's `numbers`.
pub(super) fn mesh_key(
    (bytes, version): (&[u8], FileVersion),
    numbers: [DVec3; 3],
    smooth: bool,
    entity: u32,
) -> MeshKey {
    let mut hash = DefaultHasher::new();
    match version.0 {
        Some(version) => hash.write_u64(version),
        None => hash.write(bytes),
    }
    let file = hash.finish();
    for x in numbers.iter().flat_map(|v| v.to_array()) {
        hash.write_u64(x.to_bits());
    }
    let shapes = hash.finish();
    hash.write_u8(u8::from(smooth));
    hash.write_u32(entity);
    MeshKey {
        file,
        shapes,
        mesh: hash.finish(),
    }
}

/// The key of a hierarchy: every number of the objects' shapes, then what the shapes
/// of the meshes' triangles after them are made from (so that a million triangles are
/// not hashed again with each edit; a mesh read flat or smooth has the same shapes).
fn accel_key(objects: &[Primitive], meshes: impl Iterator<Item = u64>) -> u64 {
    let mut hash = DefaultHasher::new();
    for p in objects {
        shape_bits(&p.shape, &mut hash);
    }
    for key in meshes {
        hash.write_u64(key);
    }
    hash.finish()
}

/// A shape's kind and every number of it, to the bit.
fn shape_bits(shape: &Shape, hash: &mut impl Hasher) {
    let mut put = |kind: u8, vectors: &[DVec3], scalar: f64| {
        hash.write_u8(kind);
        for x in vectors.iter().flat_map(|v| v.to_array()) {
            hash.write_u64(x.to_bits());
        }
        hash.write_u64(scalar.to_bits());
    };
    match shape {
        Shape::Sphere(s) => put(0, &[s.center], s.radius),
        Shape::Disc(d) => put(1, &[d.center, d.normal], d.radius),
        Shape::Plane(p) => put(2, &[p.point, p.normal], 0.0),
        Shape::Quad(q) => put(3, &[q.corner(), q.edge_u(), q.edge_v()], 0.0),
        Shape::Triangle(t) => put(4, &t.vertices, 0.0),
    }
}
