//! The scene file or one of its mesh files changed on disk: the scene read again, the
//! edits applied again to it, and what changed said.

use super::App;
use crate::app::tui::jobs::TREE_BUDGET;
use crate::app::tui::message::Effect;
use crate::printable;
use crate::scene::{Change, Reuse, Scene, SceneDocument};
use std::sync::Arc;

impl App {
    /// The lines of the mesh files the tree's triangles come from looked up again (a
    /// file changed on disk), with the tree traced as far as the one shown was (`F` may
    /// have traced all of it).
    pub(super) fn look_faces_up_again(&mut self) {
        if self.state.scene.meshes.is_empty() {
            return;
        }
        let shown = self.state.recording.as_ref();
        let whole = shown.is_some_and(|r| !r.tree.unfinished);
        self.trace_tree((!whole).then_some(TREE_BUDGET));
    }

    /// The scene file or one of its mesh files changed on disk, and the scene loads as
    /// `scene`. With edits unsaved, they are applied again to the file's new text (those
    /// that no longer apply are said); the file written back from here, with its mesh
    /// files unchanged, is no change at all.
    pub(super) fn reloaded(&mut self, scene: Scene) {
        // A save that mends the fault the last one had is said to, whatever it changed.
        let mended = self.state.reload_error.take().is_some();
        let mut note = String::new();
        let read = self.state.source.read();
        let changes = match (self.state.text.as_deref(), &read) {
            (Some(was), Ok(now)) => value_changes(was, &now.text),
            _ => None,
        };
        if let Ok(now) = &read {
            self.state.text = Some(now.text.to_string());
        }
        let (scene, rebased) = match (self.state.editor.as_mut(), read) {
            // The file is the editor's text: `scene` is the editor's, with the mesh files
            // as they are now.
            (Some(editor), Ok(text)) if editor.holds(&text.text) => (scene, false),
            (Some(editor), Ok(text)) => match editor.rebase(&text.text, Reuse::of(&scene)) {
                Ok((edited, dropped)) => {
                    if editor.unsaved() {
                        let edits = match editor.edits().len() {
                            1 => "edit".to_string(),
                            n => format!("{n} edits"),
                        };
                        note = format!(", your {edits} applied to it again");
                    }
                    for refused in dropped {
                        note += &format!("; dropped {refused}");
                    }
                    (edited, true)
                }
                Err(_) => (scene, false),
            },
            _ => (scene, false),
        };
        let files = files_changed(&self.state.scene, &scene);
        // A comment or the layout changed, no value: the scene differs only in where
        // its values are written, which its messages point at.
        let layout_only = changes.as_ref().is_some_and(Vec::is_empty) && files.is_empty();
        if !rebased && (scene == *self.state.scene || layout_only) {
            // Nothing to show anew; but the lines of the mesh files that the tree's
            // triangles come from may have moved (a comment added): the scene read now
            // knows the versions of the files they are in.
            self.state.scene = Arc::new(scene);
            self.watch_meshes_shown();
            self.look_faces_up_again();
            if !files.is_empty() {
                self.state.say(format!(
                    "{files} changed; the scene is the same (its OBJ lines looked up again)"
                ));
            } else if mended {
                self.state.say(format!(
                    "{} reads again: the scene is as it was before the fault",
                    self.state.path_shown()
                ));
            } else if layout_only {
                self.state.say(format!(
                    "{}: only comments or layout changed; the scene is the same",
                    self.state.path_shown()
                ));
            }
            return;
        }
        let changes = changes.map_or_else(String::new, |changes| said(&changes));
        // The comparison is of what this reload changed, as after an edit.
        self.pin_before_change();
        self.state.scene = Arc::new(scene);
        let why = if files.is_empty() {
            String::new()
        } else {
            format!(" ({files} changed)")
        };
        // The picked pixel outside an image made smaller goes to its edge: said, as the
        // tree shown is then of another pixel.
        let (x, y) = self.state.cursor;
        let (cx, cy) = self.state.clamp(x, y);
        if (cx, cy) != (x, y) {
            note += &format!("; pixel {x},{y} is outside the image now: {cx},{cy} picked");
        }
        self.state.say(format!(
            "reloaded {}{changes}{why}{note}",
            self.state.path_shown()
        ));
        self.warn_about_meshes();
        self.watch_meshes_shown();
        // The same pixel, inside the new image, and a fresh preview (the old one shows
        // until it comes).
        self.pick(x, y);
        self.trace_preview(true);
        self.compare();
    }

    /// Have the watch look at the mesh files the scene shown read, against the versions
    /// it read: an edit may name one the scene file does not (`:set meshes.0.file`).
    pub(super) fn watch_meshes_shown(&mut self) {
        let folder = self.state.source.folder();
        let files = (self.state.scene.meshes.iter())
            .map(|m| (folder.join(&m.file), m.version))
            .collect();
        self.effects.push(Effect::WatchMeshes(files));
    }

    /// Say what the scene's mesh files hold that is probably not meant (no triangles at
    /// all, say): the first on the status line, all of them in the log (`m`).
    pub(super) fn warn_about_meshes(&mut self) {
        self.warn_of(Scene::mesh_warnings, None);
    }

    /// Say the `warnings` of the scene that the scene `before` (the one an edit was made
    /// to) did not have: the first on the status line, all of them in the log (`m`).
    /// An edit is told of all that `check` would say of it (`reflection + transmission
    /// = 1.5 > 1 adds light`), a scene opened or read again of its mesh files' only.
    pub(super) fn warn_of(&mut self, warnings: fn(&Scene) -> Vec<String>, before: Option<&Scene>) {
        let known = before.map(warnings).unwrap_or_default();
        let known: Vec<&str> = known.iter().map(|w| unplaced(w)).collect();
        let new: Vec<String> = (warnings(&self.state.scene).into_iter())
            .filter(|w| !known.contains(&unplaced(w)))
            .map(|w| format!("warning: {}", printable::line(&w)))
            .collect();
        self.state.say_first_of(&new);
    }
}

/// A warning without the place in the file it starts with (`s.toml (edited):84:13: `),
/// which the reading of an edit names otherwise than the scene's, and an edit that adds
/// a line moves.
fn unplaced(warning: &str) -> &str {
    let digits = |s: &str| !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit());
    for (at, _) in warning.match_indices(": ") {
        let mut parts = warning[..at].rsplitn(3, ':');
        if let (Some(column), Some(line), Some(_)) = (parts.next(), parts.next(), parts.next())
            && digits(column)
            && digits(line)
        {
            return &warning[at + 2..];
        }
    }
    warning
}

/// The mesh files of `new` read from another version of the file than `shown`'s mesh
/// of that file was, as the status line names them (each once).
fn files_changed(shown: &Scene, new: &Scene) -> String {
    let mut files: Vec<_> = Vec::new();
    for mesh in &new.meshes {
        let before = shown.meshes.iter().find(|m| m.file == mesh.file);
        let file = printable::line(&mesh.file);
        if before.is_some_and(|m| mesh.version.other_than(m.version)) && !files.contains(&file) {
            files.push(file);
        }
    }
    files.join(", ")
}

/// What the scene file read again changed, value by value; None when it is not
/// compared: a large scene's hundreds of thousands of values, a text unchanged (a mesh
/// file changed, or the file written from here) or one that does not parse.
fn value_changes(was: &str, now: &str) -> Option<Vec<Change>> {
    if was == now || was.len().max(now.len()) > 1 << 20 {
        return None;
    }
    let (Ok(was), Ok(now)) = (SceneDocument::parse(was), SceneDocument::parse(now)) else {
        return None;
    };
    Some(was.changes(&now))
}

/// The changes for the status line: `: spheres.big.radius 1 → 1.1`, the first three
/// values changed and how many there are.
fn said(changes: &[Change]) -> String {
    let shown: Vec<String> = changes
        .iter()
        .take(3)
        .map(|change| match change {
            Change::Value { key, was, now } => {
                let key = printable::line(key);
                match (was, now) {
                    (Some(was), Some(now)) => {
                        format!("{key} {} → {}", printable::line(was), printable::line(now))
                    }
                    (None, Some(now)) => format!("{key} = {} (new)", printable::line(now)),
                    (_, None) => format!("{key} removed"),
                }
            }
            Change::Entry { key, added } => {
                let how = if *added { "added" } else { "removed" };
                format!("{} {how}", printable::line(key))
            }
        })
        .collect();
    match changes.len() {
        0 => String::new(),
        1..=3 => format!(": {}", shown.join(", ")),
        n => format!(": {}, … ({n} changes)", shown.join(", ")),
    }
}

#[cfg(test)]
mod tests {
    use super::unplaced;

    #[test]
    fn a_warning_is_compared_without_its_place() {
        assert_eq!(
            unplaced("w6.toml (edited):84:13: probe pixel 212,87 is outside"),
            "probe pixel 212,87 is outside"
        );
        assert_eq!(
            unplaced("material mirror: reflection + transmission = 1.5 > 1"),
            "material mirror: reflection + transmission = 1.5 > 1"
        );
    }
}
