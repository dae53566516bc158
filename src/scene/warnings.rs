//! What a scene allows but its author probably did not mean: `check` says all of it,
//! and every command that loads a scene says what its mesh files hold.

use super::read::Locator;
use super::{Light, Object, Scene, ShadowPolicy};
use crate::geometry::Shape;
use std::collections::HashSet;

/// A name given to two or more `kind` (objects, lights): a tree's "blocked by orange"
/// and `:remove orange` could be of either. `names` are the final names (`sphere#2` for
/// one not named), each with where its name is written; a warning is located at the first
/// name written again, and comes with that place, to be said in the order of the file.
pub(super) fn named_twice<'n>(
    here: &Locator,
    kind: &str,
    names: impl Iterator<Item = (&'n str, Option<usize>)>,
) -> Vec<(usize, String)> {
    let names: Vec<(&str, Option<usize>)> = names.collect();
    // Names the scene gives (`sphere#2`) differ from each other: two the same need one
    // written, so only those written, and those the same as one, are compared (none of
    // a generated scene's 100,000 unnamed spheres).
    let given: HashSet<&str> = (names.iter())
        .filter(|(_, at)| at.is_some())
        .map(|&(name, _)| name)
        .collect();
    let mut names: Vec<(&str, Option<usize>)> = (names.into_iter())
        .filter(|(name, _)| given.contains(name))
        .collect();
    // Sorted by name, stably: each name's places stay in the order of the file.
    names.sort_by_key(|&(name, _)| name);
    names
        .chunk_by(|a, b| a.0 == b.0)
        .filter(|run| run.len() > 1)
        .map(|run| {
            let (name, places) = (run[0].0, run);
            let written: Vec<usize> = places.iter().filter_map(|&(_, at)| at).collect();
            // No line in the words (the place is said before them): an edit that moves
            // lines must not make the warning look new.
            let unnamed = if places.len() > written.len() {
                " (one not named: the scene names it so)"
            } else {
                ""
            };
            let message = format!(
                "{} {kind} are named {name}{unnamed}: a tree naming {name} may mean any of them; give each a name of its own",
                places.len(),
            );
            // Where it is written again; the first place if only one was written.
            let at = written.get(1).or(written.first()).copied().unwrap_or(0);
            (at, here.located(at..at, message).brief())
        })
        .collect()
}

impl Scene {
    /// Things that are allowed but probably not meant, for `check`: the meshes' (see
    /// [`Scene::mesh_warnings`]), then the scene file's own.
    pub fn warnings(&self) -> Vec<String> {
        let mut warnings = self.mesh_warnings();
        if let Some(lesson) = &self.lesson {
            warnings.extend(lesson.left_out.iter().cloned());
        }
        if self.objects.is_empty() && self.meshes.is_empty() {
            warnings.push("the scene has no objects: every pixel is background".to_string());
        }
        warnings.extend(self.names_twice.iter().cloned());
        if self.lights.is_empty() {
            warnings.push("the scene has no lights: surfaces get only ambient light".to_string());
        }
        for light in &self.lights {
            for object in &self.objects {
                if let Shape::Sphere(s) = object.shape
                    && (light.position - s.center).length() < s.radius
                {
                    warnings.push(self.light_inside(light, object));
                }
            }
        }
        for m in &self.materials {
            // Colours written as bytes, 0 to 255, as image editors show them.
            let checker = m.checker.iter().flat_map(|c| c.colors);
            if let Some(c) = std::iter::once(m.color)
                .chain(checker)
                .find(|c| c.max_element() > 1.0)
            {
                warnings.push(format!(
                    "material {}: colour [{}, {}, {}] has a channel above 1, which reflects more light than arrives: a colour runs from 0 to 1 (for bytes, divide by 255)",
                    m.name, c.x, c.y, c.z
                ));
            }
            if m.reflection + m.transmission > 1.0 {
                warnings.push(format!(
                    "material {}: reflection + transmission = {} > 1 adds light",
                    m.name,
                    m.reflection + m.transmission
                ));
            }
        }
        warnings
    }

    /// What the meshes' files hold that is probably not meant: no triangles, triangles of
    /// no area, smooth shading without normals. Every command that loads a scene says
    /// these, as the files are not the scene's text (a scene file's own oddities, such as
    /// a lesson's missing lights, are meant more often and only `check` says them).
    /// Those of meshes that draw nothing come first: they matter most.
    pub fn mesh_warnings(&self) -> Vec<String> {
        let (mut nothing, mut warnings) = (Vec::new(), Vec::new());
        for mesh in &self.meshes {
            let (name, total) = (&mesh.name, mesh.triangles);
            let dropped = total - mesh.primitives.len();
            if total == 0 {
                nothing.push(format!(
                    "mesh {name}: {} holds no triangles: the mesh draws nothing",
                    mesh.file
                ));
                continue;
            }
            if dropped > 0 {
                let (some, [have, are, _]) = some_triangles(dropped, total);
                let some = format!("{some} in {}", mesh.file);
                if dropped == total {
                    // Nothing is drawn: how it would be shaded does not matter.
                    nothing.push(format!(
                        "mesh {name}: {some} {have} no area: the mesh draws nothing"
                    ));
                    continue;
                }
                warnings.push(format!(
                    "mesh {name}: {some} {have} no area and {are} left out"
                ));
            }
            if mesh.smooth_without_normals {
                warnings.push(format!(
                    "mesh {name}: smooth = true, but {} has no vertex normals: it is shaded flat",
                    mesh.file
                ));
            }
            let against = mesh.normals.as_ref().map_or(0, |n| n.against);
            if against > 0 {
                let (of, _) = some_triangles(against, mesh.primitives.len());
                warnings.push(format!(
                    "mesh {name}: the vertex normals of {of} in {} point to the back of their face (its front is where its corners run counter-clockwise): they are turned round for shading; are the file's normals, or its winding, reversed?",
                    mesh.file
                ));
            }
            if let Some(folded) = &mesh.folded {
                let (file, first) = (&mesh.file, &folded.first);
                let (faces, them) = match folded.faces {
                    1 => (format!("the face at {first} of {file} is"), "it"),
                    n => (
                        format!("{n} faces of {file}, the first at {first}, are"),
                        "each",
                    ),
                };
                warnings.push(format!(
                    "mesh {name}: {faces} cut into triangles that face opposite ways: raytree fans a face from its first corner, which covers what is not the face where it dents in at another corner; cut {them} into triangles in the file, or start {them} at the corner where it dents in"
                ));
            }
            if let Some(normals) = &mesh.normals
                && let Some(first) = &normals.first_flat
            {
                let (of, [have, _, they]) = some_triangles(normals.flat, mesh.primitives.len());
                let which = if normals.flat > 1 { "the first: " } else { "" };
                let names = if first.unusable {
                    "a normal of length 0 or not a number"
                } else {
                    "no normal at a corner"
                };
                warnings.push(format!(
                    "mesh {name}: smooth = true, but {of} {have} a corner without a usable normal in {} ({which}{} names {names}): {they} shaded flat",
                    mesh.file, first.at
                ));
            }
        }
        nothing.extend(warnings);
        nothing
    }

    /// What a light inside a sphere means for the shadow rays of points outside it, which
    /// all cross the sphere, under the scene's shadow policy.
    fn light_inside(&self, light: &Light, sphere: &Object) -> String {
        let inside = format!("light {} is inside sphere {}", light.name, sphere.name);
        let transmission = self.material(sphere).transmission.min(1.0);
        match self.settings.shadows {
            ShadowPolicy::Off => format!(
                "{inside}; shadows are off, so it lights every point facing it as if {} were not there",
                sphere.name
            ),
            ShadowPolicy::Opaque => {
                format!(
                    "{inside}: under opaque shadows every shadow ray from outside it is blocked"
                )
            }
            ShadowPolicy::Attenuate if transmission == 0.0 => format!(
                "{inside}, which transmits nothing: every shadow ray from outside it is blocked"
            ),
            ShadowPolicy::Attenuate if transmission == 1.0 => format!(
                "{inside}, which lets all light through: shadow rays from outside it pass it unchanged"
            ),
            ShadowPolicy::Attenuate => format!(
                "{inside}: shadow rays from outside it are attenuated, keeping {transmission} of the light"
            ),
        }
    }
}

/// `n` of a mesh's `total` triangles in words ("its one triangle", "all its 4
/// triangles", "3 of its 4 triangles"), and the verbs that agree with it: has/have,
/// is/are, it is/they are.
fn some_triangles(n: usize, total: usize) -> (String, [&'static str; 3]) {
    let some = match (n, total) {
        (1, 1) => "its one triangle".to_string(),
        (2, 2) => "both its triangles".to_string(),
        (n, total) if n == total => format!("all its {total} triangles"),
        (n, total) => format!("{n} of its {total} triangles"),
    };
    let verbs = if n == 1 {
        ["has", "is", "it is"]
    } else {
        ["have", "are", "they are"]
    };
    (some, verbs)
}
