//! The lines of their OBJ files that the mesh triangles a pixel's rays met (hit, or found
//! in a shadow ray's way) come from: a
//! tree names a triangle by its mesh and index, and a renderer's author looks the face
//! up in the file by its line. The core reads no file; this layer reads the mesh files
//! again, from the scene's folder, as loading did: the whole file once, for its
//! [`FaceIndex`], and then the pieces of it the triangles are in.

use crate::app::source::{mesh_file_fault, open_mesh_file};
use crate::app::stamp::Stamp;
use crate::printable;
use crate::scene::{FaceIndex, FaceLine, Mesh, Scene};
use crate::tree::{RayNode, RayTree};
use std::collections::{BTreeMap, BTreeSet};
use std::fs::File;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, PoisonError};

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

/// `n`th in figures: 1st, 2nd, 3rd, 4th, 11th, 12th, 21st.
fn ordinal(n: u32) -> String {
    let suffix = match (n % 10, n % 100) {
        (_, 11..=13) => "th",
        (1, _) => "st",
        (2, _) => "nd",
        (3, _) => "rd",
        _ => "th",
    };
    format!("{n}{suffix}")
}

impl FaceHit {
    /// Where it comes from, `terrain.obj line 231: f 39//39 48//48 40//40` (and which of
    /// the face's triangles it is, for a polygon), or why that is not known; safe to
    /// print either way.
    pub fn from(&self) -> Result<String, String> {
        let Quote { file, line, text } = self.quote()?;
        Ok(format!("{file} line {line}: {text}"))
    }

    /// Where it comes from and what that line says, apart, or why that is not known;
    /// safe to print either way.
    pub fn quote(&self) -> Result<Quote, String> {
        let FaceLine { line, text, cut } = self.face.as_ref().map_err(String::clone)?;
        let cut = match *cut {
            (_, 1) => String::new(),
            // In words: the mesh numbers its triangles from 0, a reader counts from 1.
            (k, of) => format!(" (the {} of the face's {of} triangles)", ordinal(k + 1)),
        };
        // Tabs between a face's corners show as spaces, not as escapes; a line longer
        // than a face's corners need (a long comment after them) is cut.
        let mut text = text.replace('\t', " ");
        if let Some((end, _)) = text.char_indices().nth(LONGEST_SHOWN) {
            text.truncate(end);
            text.push('…');
        }
        Ok(Quote {
            file: printable::line(&self.file).into_owned(),
            line: *line,
            text: format!("{}{cut}", printable::line(&text)),
        })
    }
}

/// A triangle's face line and where it is, each safe to print: `terrain.obj`, line 231,
/// `f 39//39 48//48 40//40` (with which of the face's triangles it is, for a polygon).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Quote {
    /// The mesh file, as the scene names it.
    pub file: String,
    /// The line, counted from 1.
    pub line: usize,
    /// The line's text.
    pub text: String,
}

/// The most characters of a face line shown.
const LONGEST_SHOWN: usize = 200;

/// The mesh triangles the trees' rays met, each with its face line, in the order of the
/// scene's meshes and the triangles' indices. Each mesh file is looked up in from
/// `folder` (the scene's) through its [`FaceIndex`], while it is the version the mesh
/// was read from.
pub fn faces_hit<'t>(
    scene: &Scene,
    folder: &Path,
    trees: impl IntoIterator<Item = &'t RayTree>,
) -> Vec<FaceHit> {
    faces_of_parts(scene, folder, &parts(trees, |node| node.mesh_triangles()))
}

/// The mesh triangles that the trees' rays which met none were tested against (see
/// [`crate::tree::RayNode::mesh_triangles_missed`]), each with its face line, as
/// [`faces_hit`] gives them.
pub fn faces_missed<'t>(
    scene: &Scene,
    folder: &Path,
    trees: impl IntoIterator<Item = &'t RayTree>,
) -> Vec<FaceHit> {
    faces_of_parts(
        scene,
        folder,
        &parts(trees, |node| node.mesh_triangles_missed()),
    )
}

/// The mesh triangles, (object, triangle), that `of` takes from each ray of the trees.
fn parts<'t, I: Iterator<Item = (usize, u32)>>(
    trees: impl IntoIterator<Item = &'t RayTree>,
    of: impl Fn(&'t RayNode) -> I,
) -> BTreeSet<(usize, u32)> {
    trees
        .into_iter()
        .flat_map(|tree| tree.nodes())
        .flat_map(of)
        .collect()
}

/// The face lines of mesh triangles `parts`, (object, triangle), in their order.
fn faces_of_parts(scene: &Scene, folder: &Path, parts: &BTreeSet<(usize, u32)>) -> Vec<FaceHit> {
    let mut found = Vec::new();
    for (index, mesh) in scene.meshes.iter().enumerate() {
        let object = scene.objects.len() + index;
        let wanted: Vec<u32> = parts
            .range((object, 0)..=(object, u32::MAX))
            .map(|&(_, k)| k)
            .collect();
        if wanted.is_empty() {
            continue;
        }
        let file = printable::line(&mesh.file);
        let faces = faces_of(folder, mesh, &wanted);
        for (at, &triangle) in wanted.iter().enumerate() {
            let face = match &faces {
                Ok(faces) => faces[at]
                    .clone()
                    .ok_or_else(|| format!("not found among the faces of {file}")),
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

/// The face lines of triangles `wanted` of `mesh`, its file read from `folder`, or why
/// they are not looked up.
fn faces_of(folder: &Path, mesh: &Mesh, wanted: &[u32]) -> Result<Vec<Option<FaceLine>>, String> {
    let file = &mesh.file;
    let shown = printable::line(file);
    let not_read = |why: String| format!("its line is not looked up: {why}");
    let (mut opened, meta) =
        open_mesh_file(folder, file).map_err(|e| not_read(mesh_file_fault(e)))?;
    let stamp = Stamp::of(&meta);
    // A file changed since the mesh was read has other lines, until the scene is read
    // again from it.
    if stamp.version().other_than(mesh.version) {
        return Err(format!(
            "its line is not looked up now: {shown} changed on disk since the scene was read from it"
        ));
    }
    let io = |e: std::io::Error| not_read(format!("{shown}: {e}"));
    let path = folder.join(file);
    let index = index_of(&path, stamp, &mut opened).map_err(io)?;
    let lines = index.face_lines(&mut opened, wanted).map_err(io)?;
    // Written to while it was read (in place: a file put in its place is another, and
    // the one opened reads as it was), its lines are of no one version.
    if Stamp::of(&opened.metadata().map_err(io)?) != stamp {
        forget_index(&path);
        return Err(format!(
            "its line is not looked up now: {shown} changed while it was read"
        ));
    }
    Ok(lines)
}

/// The index of each mesh file looked up in, with the stamp the file had when it was
/// made: a tree after the first reads only the pieces of the file its triangles are in,
/// until the file changes.
static INDEXES: Mutex<BTreeMap<PathBuf, (Stamp, Arc<FaceIndex>)>> = Mutex::new(BTreeMap::new());

/// The index of the mesh file at `path`, opened as `file` (with `stamp`): the one made
/// before while the file is unchanged, else made now (and kept).
fn index_of(path: &Path, stamp: Stamp, file: &mut File) -> std::io::Result<Arc<FaceIndex>> {
    // A lookup that panicked left no index half made: the map is whole.
    let mut indexes = INDEXES.lock().unwrap_or_else(PoisonError::into_inner);
    if let Some((made, index)) = indexes.get(path)
        && *made == stamp
    {
        return Ok(Arc::clone(index));
    }
    let index = Arc::new(FaceIndex::read(file)?);
    indexes.insert(path.to_path_buf(), (stamp, Arc::clone(&index)));
    Ok(index)
}

/// Forget the index of the file at `path` (it may have been made from a file changing).
fn forget_index(path: &Path) {
    INDEXES
        .lock()
        .unwrap_or_else(PoisonError::into_inner)
        .remove(path);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_long_face_line_is_cut() {
        let hit = |text: String| FaceHit {
            object: 0,
            triangle: 0,
            file: "m.obj".into(),
            face: Ok(FaceLine {
                line: 3,
                text,
                cut: (0, 1),
            }),
        };
        let face = "f 1 2 3 # é";
        assert_eq!(hit(face.into()).from(), Ok(format!("m.obj line 3: {face}")));
        // Of 200 characters, whole; of 201, cut.
        let full = format!("{face}{}", "x".repeat(LONGEST_SHOWN - face.chars().count()));
        assert_eq!(
            hit(full.clone()).from(),
            Ok(format!("m.obj line 3: {full}"))
        );
        let long = format!("{full}é");
        let from = hit(long.clone()).from().unwrap();
        let kept: String = long.chars().take(LONGEST_SHOWN).collect();
        assert_eq!(from, format!("m.obj line 3: {kept}…"));
    }

    #[test]
    fn a_polygons_triangle_is_counted_in_words() {
        let hit = |cut| FaceHit {
            object: 0,
            triangle: 0,
            file: "m.obj".into(),
            face: Ok(FaceLine {
                line: 3,
                text: "f 1 2 3 4".into(),
                cut,
            }),
        };
        let from = hit((0, 2)).from().unwrap();
        assert_eq!(
            from,
            "m.obj line 3: f 1 2 3 4 (the 1st of the face's 2 triangles)"
        );
        let shown: Vec<String> = [1, 2, 3, 10, 11, 12, 13, 21, 22, 112].map(ordinal).to_vec();
        assert_eq!(
            shown,
            [
                "1st", "2nd", "3rd", "10th", "11th", "12th", "13th", "21st", "22nd", "112th"
            ]
        );
    }
}
