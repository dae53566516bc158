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
    /// Add a sphere, disc, plane, quad, triangle or light with these keys, or a material.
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
                    let name = name
                        .as_deref()
                        .ok_or("a material needs a name: add material NAME key=value …")?;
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

    /// Apply `edit`, if the scene it makes loads; the new scene comes back. A new value
    /// for the key the last edit set replaces that edit (a value stepped many times is
    /// one edit to undo).
    pub fn apply(&mut self, edit: Edit) -> Result<Scene, Refused> {
        let mut doc = self.current.clone();
        let refused = |reason| Refused::Edit {
            edit: edit.to_string(),
            reason,
        };
        edit.apply(&mut doc).map_err(refused)?;
        let scene = self.check(&doc, &edit)?;
        let same_key = matches!(
            (self.edits.last(), &edit),
            (Some(Edit::Set { key: a, .. }), Edit::Set { key: b, .. }) if a == b
        );
        if same_key {
            self.edits.pop();
        }
        self.edits.push(edit);
        self.undone.clear();
        self.current = doc;
        Ok(scene)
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
        let result = self.apply(edit);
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
            match self.apply(edit) {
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
    fn check(&self, doc: &SceneDocument, edit: &Edit) -> Result<Scene, Refused> {
        let name = format!("{} (edited)", self.name);
        let scene = parse_scene(&name, &doc.text(), &[], &self.folder, Some(&self.reuse));
        scene.map_err(|error| Refused::Scene {
            edit: printable::line(&edit.to_string()).into_owned(),
            error,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str = "# A test scene.\n[camera]\neye = [0, 0, 5]\nlook_at = [0, 0, 0]\nwidth = 8\nheight = 6\n\n[[lights]]\nposition = [2, 3, 4]\n\n[[spheres]]\nname = \"ball\" # the only one\ncenter = [0, 0, 0]\nradius = 1\n";

    fn set(key: &str, value: &str) -> Edit {
        Edit::Set {
            key: key.into(),
            value: value.into(),
        }
    }

    fn radius(scene: &Scene) -> f64 {
        match &scene.objects[0].shape {
            crate::geometry::Shape::Sphere(s) => s.radius,
            _ => unreachable!(),
        }
    }

    #[test]
    fn edits_apply_undo_and_redo() {
        let mut editor = Editor::new("t.toml", TEXT, Path::new("."), Reuse::default()).unwrap();
        assert!(!editor.unsaved());
        let scene = editor.apply(set("spheres.0.radius", "0.5")).unwrap();
        assert_eq!(radius(&scene), 0.5);
        // Stepping the same value again is the same edit.
        editor.apply(set("spheres.0.radius", "0.6")).unwrap();
        editor.apply(set("render.max_depth", "2")).unwrap();
        assert_eq!(editor.edits().len(), 2);
        let scene = editor.undo().unwrap();
        assert_eq!((radius(&scene), scene.settings.max_depth), (0.6, 5));
        let scene = editor.undo().unwrap();
        assert_eq!(radius(&scene), 1.0);
        assert!(editor.undo().is_none());
        let scene = editor.redo().unwrap().unwrap();
        assert_eq!(radius(&scene), 0.6);
        assert!(editor.text().contains("name = \"ball\" # the only one\n"));
        assert!(editor.text().starts_with("# A test scene.\n"));
    }

    #[test]
    fn a_value_the_loader_refuses_is_not_applied_and_named() {
        let mut editor = Editor::new("t.toml", TEXT, Path::new("."), Reuse::default()).unwrap();
        let refused = editor.apply(set("spheres.0.radius", "-1")).unwrap_err();
        let message = refused.to_string();
        assert!(
            message.starts_with(
                "set spheres.0.radius -1: t.toml (edited):14:10: expected a number > 0, found -1"
            ),
            "{message}"
        );
        let refused = editor.apply(set("spheres.3.radius", "1")).unwrap_err();
        assert_eq!(
            refused.to_string(),
            "set spheres.3.radius 1: index 3 is past the end: the array has 1 entries"
        );
        assert!(!editor.unsaved(), "nothing was applied");
        assert_eq!(editor.text(), TEXT);
    }

    #[test]
    fn objects_and_materials_are_added_and_removed() {
        let mut editor = Editor::new("t.toml", TEXT, Path::new("."), Reuse::default()).unwrap();
        let add = Edit::Add {
            kind: "sphere".into(),
            name: Some("small".into()),
            fields: vec![
                ("center".into(), "[1, 0, 0]".into()),
                ("radius".into(), "0.25".into()),
                ("material".into(), "glass".into()),
            ],
        };
        // No material named glass yet: the loader refuses it.
        let refused = editor.apply(add.clone()).unwrap_err().to_string();
        assert!(refused.contains("glass"), "{refused}");
        let glass = Edit::Add {
            kind: "material".into(),
            name: Some("glass".into()),
            fields: vec![
                ("transmission".into(), "0.9".into()),
                ("ior".into(), "1.5".into()),
            ],
        };
        editor.apply(glass).unwrap();
        let scene = editor.apply(add).unwrap();
        assert_eq!(scene.objects.len(), 2);
        assert_eq!(scene.objects[1].name, "small");
        let scene = editor
            .apply(Edit::Remove {
                name: "ball".into(),
            })
            .unwrap();
        assert_eq!(scene.objects.len(), 1);
        assert_eq!(editor.edits().len(), 3);
        let scene = editor.reset();
        assert_eq!(scene.objects[0].name, "ball");
    }

    #[test]
    fn edits_are_applied_again_to_a_changed_file() {
        let mut editor = Editor::new("t.toml", TEXT, Path::new("."), Reuse::default()).unwrap();
        editor.apply(set("spheres.0.radius", "0.5")).unwrap();
        editor.apply(set("lights.0.color", "[1, 0, 0]")).unwrap();
        // The file gains a line and loses its light.
        let changed = TEXT.replace(
            "[[lights]]\nposition = [2, 3, 4]\n",
            "[render]\nmax_depth = 2\n",
        );
        let (scene, dropped) = editor.rebase(&changed, Reuse::default()).unwrap();
        assert_eq!((radius(&scene), scene.settings.max_depth), (0.5, 2));
        assert_eq!(dropped.len(), 1, "the light's edit no longer applies");
        assert!(dropped[0].to_string().starts_with("set lights.0.color"));
        // Written back: the text is the base, nothing is unsaved.
        editor.saved();
        assert!(!editor.unsaved());
        assert!(editor.holds(&changed.replace("radius = 1", "radius = 0.5")));
    }
}
