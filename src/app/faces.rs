//! The lines of their OBJ files that the mesh triangles a pixel's rays met (hit, or found
//! in a shadow ray's way) come from: a
//! tree names a triangle by its mesh and index, and a renderer's author looks the face
//! up in the file by its line. The core reads no file; this layer reads the mesh files
//! again, from the scene's folder, as loading did.

use crate::app::source::read_mesh_file;
use crate::printable;
use crate::scene::{FaceLine, Scene, face_lines};
use crate::tree::RayTree;
use std::collections::BTreeSet;
use std::path::Path;

/// A mesh triangle a ray hit or a shadow ray met, and the line of its file it comes from.
#[derive(Clone, Debug, PartialEq)]
pub struct FaceHit {
    /// The mesh, as trees number objects (after the scene's objects).
    pub object: usize,
    /// The triangle's index among its file's triangles.
    pub triangle: u32,
    /// The mesh file, as the scene names it.
    pub file: String,
    /// Its face line, or why that is not known (safe to print).
    pub face: Result<FaceLine, String>,
}

impl FaceHit {
    /// Where it comes from, `terrain.obj line 231: f 39//39 48//48 40//40` (and which of
    /// the face's triangles it is, for a polygon), or why that is not known; safe to
    /// print either way.
    pub fn from(&self) -> Result<String, String> {
        let FaceLine { line, text, cut } = self.face.as_ref().map_err(String::clone)?;
        let cut = match *cut {
            (_, 1) => String::new(),
            (k, of) => format!(" (the face's triangle {} of {of})", k + 1),
        };
        // Tabs between a face's corners show as spaces, not as escapes.
        let text = text.replace('\t', " ");
        Ok(format!(
            "{} line {line}: {}{cut}",
            printable::line(&self.file),
            printable::line(&text)
        ))
    }
}

/// The mesh triangles the trees' rays met, each with its face line, in the order of the
/// scene's meshes and the triangles' indices. Each mesh file is read once from `folder`,
/// unless it is longer than `largest` bytes; none is read without a folder (the files
/// there are not known to be those the scene was read from).
pub fn faces_hit<'t>(
    scene: &Scene,
    folder: Option<&Path>,
    trees: impl IntoIterator<Item = &'t RayTree>,
    largest: Option<u64>,
) -> Vec<FaceHit> {
    let hits: BTreeSet<(usize, u32)> = trees
        .into_iter()
        .flat_map(|tree| tree.nodes())
        .flat_map(|node| node.mesh_triangles())
        .collect();
    let mut found = Vec::new();
    for (index, mesh) in scene.meshes.iter().enumerate() {
        let object = scene.objects.len() + index;
        let wanted: Vec<u32> = hits
            .range((object, 0)..=(object, u32::MAX))
            .map(|&(_, k)| k)
            .collect();
        if wanted.is_empty() {
            continue;
        }
        let file = printable::line(&mesh.file);
        let faces = faces_of(folder, &mesh.file, &wanted, largest);
        for (at, &triangle) in wanted.iter().enumerate() {
            let face = match &faces {
                Ok(faces) => faces[at]
                    .clone()
                    .ok_or_else(|| format!("not in {file} (it has fewer triangles now)")),
                Err(why) => Err(why.clone()),
            };
            found.push(FaceHit {
                object,
                triangle,
                file: mesh.file.clone(),
                face,
            });
        }
    }
    found
}

/// The face lines of triangles `wanted` of mesh file `file`, read from `folder`, or why
/// they are not looked up.
fn faces_of(
    folder: Option<&Path>,
    file: &str,
    wanted: &[u32],
    largest: Option<u64>,
) -> Result<Vec<Option<FaceLine>>, String> {
    let shown = printable::line(file);
    let Some(folder) = folder else {
        return Err(format!(
            "its line is not looked up now: the scene's files on disk do not load, and \
             {shown} may not be the one the scene shown was read from"
        ));
    };
    if let Some(largest) = largest {
        let size = std::fs::metadata(folder.join(file)).map_or(0, |m| m.len());
        if size > largest {
            return Err(format!(
                "its line is not looked up here: {shown} is {:.1} MB, over the {} MB read again with each tree; raytree tree gives it",
                size as f64 / 1e6,
                largest / 1_000_000
            ));
        }
    }
    read_mesh_file(folder, file)
        .map(|bytes| face_lines(&bytes, wanted))
        .map_err(|e| format!("{shown} not read again: {e}"))
}
