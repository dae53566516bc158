//! Changing a scene while it is on screen: values set, objects, lights and materials
//! added and removed, with undo and redo, and the result written back to its file with
//! the file's comments and layout kept.
//!
//! The scene is always its file's text with the edits applied in order, checked as the
//! file itself would be: an edit the loader would refuse is not applied, so the scene
//! never holds what its file could not. When the file changes on disk the edits are
//! applied again to its new text.

mod command;

pub use command::{COMMANDS, Command, complete, words};

use crate::app::source::parse_scene;
use crate::printable;
use crate::scene::{Reuse, Scene, SceneDocument, SceneError};
use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// One change of the scene, as the user asked for it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Edit {
    /// Set the value at a dotted key: `spheres.0.radius` to `0.5`.
    Set {
        /// The dotted key.
        key: String,
        /// The value, TOML or a word.
        value: String,
    },
    /// Add a sphere, disc, plane, quad, triangle, mesh or light with these keys, or a material.
    Add {
        /// `sphere`, `disc`, `plane`, `quad`, `triangle`, `light` or `material`.
        kind: String,
        /// The new entry's name (a material's is required).
        name: Option<String>,
        /// Its keys and values.
        fields: Vec<(String, String)>,
    },
    /// Remove the object, light or material of this name.
    Remove {
        /// Its name (or kind and position, `sphere#2`).
        name: String,
    },
}

impl fmt::Display for Edit {
    /// The edit as the command line writes it.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Edit::Set { key, value } => write!(f, "set {key} {value}"),
            Edit::Add { kind, name, fields } => {
                write!(f, "add {kind}")?;
                if let Some(name) = name {
                    write!(f, " {name}")?;
                }
                for (key, value) in fields {
                    write!(f, " {key}={value}")?;
                }
                Ok(())
            }
            Edit::Remove { name } => write!(f, "remove {name}"),
        }
    }
}

impl Edit {
    /// Apply the edit to a document.
    fn apply(&self, doc: &mut SceneDocument) -> Result<(), String> {
        match self {
            Edit::Set { key, value } => {
                crate::scene::check_key(key)?;
                doc.set(key, value)
            }
            Edit::Add { kind, name, fields } => {
                let mut fields = fields.clone();
                if kind == "material" {
                    let Some(name) = name.as_deref() else {
                        // What was read instead shows what went wrong: a name holding
                        // `[` reads on to the next `]`, as an array does.
                        let found = fields.first().map_or(String::new(), |(k, v)| {
                            format!(", found \"{}={}\"", printable::line(k), printable::line(v))
                        });
                        return Err(format!(
                            "a material needs a name before its KEY=VALUE pairs: add material NAME key=value …{found}"
                        ));
                    };
                    return doc.add_material(name, &fields).map(drop);
                }
                if let Some(name) = name {
                    // Quoted, so that a name such as `1` stays a name.
                    let quoted = toml_edit::Value::from(name.as_str()).to_string();
                    fields.insert(0, ("name".into(), quoted));
                }
                doc.add(kind, &fields).map(drop)
            }
            Edit::Remove { name } => doc.remove(name).map(drop),
        }
    }
}

/// Why an edit was not applied.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum Refused {
    /// The edit cannot be made to the file's text (no such key, no such object).
    #[error("{edit}: {reason}")]
    Edit {
        /// The edit, as the command line writes it.
        edit: String,
        /// Why not.
        reason: String,
    },
    /// The edited scene would not load: the loader's own message.
    #[error("{edit}: {error}")]
    Scene {
        /// The edit, as the command line writes it.
        edit: String,
        /// What the loader says of the edited text.
        error: SceneError,
    },
}

/// A scene file's text and the edits made to it since it was read or written.
#[derive(Clone, Debug)]
pub struct Editor {
    /// The name errors give the file.
    name: String,
    /// The folder its mesh files are named from.
    folder: PathBuf,
    /// The file's text, as read or written last.
    base: String,
    /// The edits since, in order.
    edits: Vec<Edit>,
    /// Edits undone, the last undone last, for redo.
    undone: Vec<Edit>,
    /// The base with the edits applied.
    current: SceneDocument,
    /// The meshes and hierarchy of the scene checked last, taken again by the next edit
    /// where they come out the same: a step of a value on a scene of a million-triangle
    /// mesh does not read the mesh or build its hierarchy again.
    reuse: Arc<Reuse>,
}

impl Editor {
    /// An editor on a file's text (named `name` in errors), which must load as a scene;
    /// its reading takes from `reuse` (the scene shown's, [`Reuse::of`]) what comes out
    /// the same.
    pub fn new(name: &str, text: &str, folder: &Path, reuse: Reuse) -> Result<Editor, SceneError> {
        let reuse = Arc::new(reuse);
        parse_scene(name, text, &[], folder, Some(&reuse))?;
        let current = SceneDocument::parse(text).expect("a scene that loads is TOML");
        Ok(Editor {
            name: name.to_string(),
            folder: folder.to_path_buf(),
            base: text.to_string(),
            edits: Vec::new(),
            undone: Vec::new(),
            current,
            reuse,
        })
    }

    /// Apply `edit`, if the scene it makes loads; the new scene comes back. With `step`
    /// (the edit panel's + and −), a new value for the key the last edit set replaces
    /// that edit: a value stepped many times is one edit to undo; an edit typed is one
    /// of its own.
    pub fn apply(&mut self, edit: Edit, step: bool) -> Result<Scene, Refused> {
        // Refused, it is named as typed; kept, by the entry's name: applied again to the
        // file changed on disk, the edit is of the same object wherever the file now
        // puts it.
        let typed = edit.to_string();
        let edit = match edit {
            Edit::Set { key, value } => Edit::Set {
                key: self.current.named_key(&key),
                value,
            },
            other => other,
        };
        let mut doc = self.current.clone();
        let refused = |reason| Refused::Edit {
            edit: typed.clone(),
            reason,
        };
        edit.apply(&mut doc).map_err(refused)?;
        let scene = self.check(&doc, &typed)?;
        if step && self.steps_last(&edit) {
            self.edits.pop();
        }
        self.edits.push(edit);
        self.undone.clear();
        self.current = doc;
        Ok(scene)
    }

    /// Whether `edit` sets the key the last edit set.
    pub fn steps_last(&self, edit: &Edit) -> bool {
        matches!(
            (self.edits.last(), edit),
            (Some(Edit::Set { key: a, .. }), Edit::Set { key: b, .. })
                if *a == self.current.named_key(b)
        )
    }

    /// Undo the last edit: the scene before it, or None when there is nothing to undo.
    pub fn undo(&mut self) -> Option<Scene> {
        let edit = self.edits.pop()?;
        self.undone.push(edit);
        Some(self.rebuild())
    }

    /// Redo the last edit undone: the scene after it, or None when there is none.
    pub fn redo(&mut self) -> Option<Result<Scene, Refused>> {
        let edit = self.undone.pop()?;
        let undone = std::mem::take(&mut self.undone);
        let result = self.apply(edit, false);
        self.undone = undone;
        Some(result)
    }

    /// Drop every edit: the file's scene as last read or written.
    pub fn reset(&mut self) -> Scene {
        self.edits.clear();
        self.undone.clear();
        self.rebuild()
    }

    /// The file changed on disk: its new text, with the edits applied again. Edits that
    /// no longer apply are dropped and come back; an error if the new text itself does
    /// not load (the editor keeps what it had). Its readings take from `reuse` (that of
    /// the new text read already, [`Reuse::of`]) what comes out the same.
    pub fn rebase(
        &mut self,
        text: &str,
        reuse: Reuse,
    ) -> Result<(Scene, Vec<Refused>), SceneError> {
        let reuse = Arc::new(reuse);
        let mut scene = parse_scene(&self.name, text, &[], &self.folder, Some(&reuse))?;
        self.reuse = reuse;
        self.base = text.to_string();
        let edits = std::mem::take(&mut self.edits);
        self.current = SceneDocument::parse(text).expect("a scene that loads is TOML");
        let mut dropped = Vec::new();
        for edit in edits {
            match self.apply(edit, false) {
                Ok(edited) => scene = edited,
                Err(refused) => dropped.push(refused),
            }
        }
        Ok((scene, dropped))
    }

    /// The text was written to the file: it is the base from now on, with no edits.
    pub fn saved(&mut self) {
        self.base = self.text();
        self.edits.clear();
        self.undone.clear();
    }

    /// The text is a file's now, called `name` in errors (a built-in lesson's, written
    /// to its copy).
    pub fn rename(&mut self, name: &str) {
        self.name = name.to_string();
    }

    /// The scene as it is now.
    pub fn scene(&self) -> Scene {
        parse_scene(
            &self.name,
            &self.text(),
            &[],
            &self.folder,
            Some(&self.reuse),
        )
        .expect("every edit was checked")
    }

    /// The text as it is now: the file's, with the edits.
    pub fn text(&self) -> String {
        self.current.text()
    }

    /// The edits made since the file was read or written.
    pub fn edits(&self) -> &[Edit] {
        &self.edits
    }

    /// Whether the scene has edits its file does not have.
    pub fn unsaved(&self) -> bool {
        !self.edits.is_empty()
    }

    /// The text the edits apply to: the file as it was read (or last written).
    pub fn base(&self) -> &str {
        &self.base
    }

    /// Whether `text` is the text the editor holds now (the file, written back).
    pub fn holds(&self, text: &str) -> bool {
        self.text() == text
    }

    /// The document as it is now, for completion and the edit panel.
    pub fn document(&self) -> &SceneDocument {
        &self.current
    }

    /// The base with the edits applied, again.
    fn rebuild(&mut self) -> Scene {
        let mut doc = SceneDocument::parse(&self.base).expect("the base loads");
        for edit in &self.edits {
            edit.apply(&mut doc).expect("every edit applied before");
        }
        self.current = doc;
        self.scene()
    }

    /// The scene `doc` holds, if it loads; the loader's message names the file as
    /// edited.
    fn check(&self, doc: &SceneDocument, edit: &str) -> Result<Scene, Refused> {
        let name = format!("{} (edited)", self.name);
        let scene = parse_scene(&name, &doc.text(), &[], &self.folder, Some(&self.reuse));
        scene.map_err(|error| Refused::Scene {
            edit: printable::line(edit).into_owned(),
            error,
        })
    }
}

#[cfg(test)]
mod tests;
