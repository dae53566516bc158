//! Reading a scene: [`Scene::parse`] and its kin, which count the text's tables first,
//! read it with the plain reader (a large scene) or the `toml` crate, then `build` it.

use super::limits::{MAX_TABLES, too_many_tables};
use super::plain::{self, PLAIN_FROM};
use super::reuse::Outside;
use super::spec::SceneFile;
use super::{
    Located, MeshFiles, Override, Reuse, Scene, SceneDocument, SceneError, build, overrides,
};
use std::ops::Range;

impl Scene {
    /// Read and check the text of a scene file; `name` (its path, or a label) names it in
    /// errors, which give the line and column of the fault.
    ///
    /// A scene of `[[meshes]]` needs its mesh files: see [`Scene::parse_with_files`].
    pub fn parse(name: &str, text: &str) -> Result<Scene, SceneError> {
        parse(name, text, Outside::default())
    }

    /// [`Scene::parse`] with `--set` settings applied to the text first.
    pub fn parse_with(name: &str, text: &str, settings: &[Override]) -> Result<Scene, SceneError> {
        Scene::parse_files(name, text, settings, Outside::default())
    }

    /// [`Scene::parse_with`] for a scene that may name mesh files: `files` gives the
    /// bytes of each (the layer that reads files resolves them against the scene's
    /// folder).
    pub fn parse_with_files(
        name: &str,
        text: &str,
        settings: &[Override],
        files: MeshFiles,
    ) -> Result<Scene, SceneError> {
        let outside = Outside {
            files: Some(files),
            reuse: None,
        };
        Scene::parse_files(name, text, settings, outside)
    }

    /// [`Scene::parse_with_files`], taking again from `reuse` the meshes and the
    /// hierarchy of the scene read with it before where they come out the same (the
    /// inspector's edits), and keeping this scene's there for the next.
    pub fn parse_reusing(
        name: &str,
        text: &str,
        settings: &[Override],
        files: MeshFiles,
        reuse: &Reuse,
    ) -> Result<Scene, SceneError> {
        let outside = Outside {
            files: Some(files),
            reuse: Some(reuse),
        };
        Scene::parse_files(name, text, settings, outside)
    }

    fn parse_files(
        name: &str,
        text: &str,
        settings: &[Override],
        outside: Outside,
    ) -> Result<Scene, SceneError> {
        if settings.is_empty() {
            return parse(name, text, outside);
        }
        let changed = match overrides::apply(text, settings) {
            Ok(changed) => changed,
            // A text that takes no setting because its syntax is broken says why at
            // its own place, as written; any other refusal is the setting's (a value
            // the setting was to mend is not said instead).
            Err(refused) => {
                if SceneDocument::parse(text).is_err() {
                    parse(name, text, outside)?;
                }
                return Err(refused);
            }
        };
        // Only the changed text is read: a setting may mend a fault of the file (the
        // mesh file it names, a radius), as a teacher or a student tries a fix. It is
        // the file rewritten (a value changed keeps its line; a key added is a line
        // more); name it so, so that a fault is read as one that stands with the
        // setting.
        let changes: Vec<&str> = settings.iter().map(|s| s.text.as_str()).collect();
        // In brackets, so that the line and column after it are not read as the value's.
        let label = format!("{name} (with --set {})", changes.join(" --set "));
        parse(&label, &changed, outside)
    }
}

/// Places messages in the text being read.
pub(super) struct Locator<'t> {
    name: &'t str,
    text: &'t str,
}

impl Locator<'_> {
    pub(super) fn at(&self, span: Range<usize>, message: String) -> SceneError {
        SceneError::Invalid(self.located(span, message))
    }

    pub(super) fn located(&self, span: Range<usize>, message: String) -> Located {
        Located::new(self.name, self.text, span, message)
    }
}

/// Read and check scene text; `name` names it in errors.
pub(super) fn parse(name: &str, text: &str, outside: Outside) -> Result<Scene, SceneError> {
    read_and_build(name, text, outside, text.len() >= PLAIN_FROM)
}

/// [`parse`], with the plain reader tried first when `plain`.
pub(super) fn read_and_build(
    name: &str,
    text: &str,
    outside: Outside,
    plain: bool,
) -> Result<Scene, SceneError> {
    let here = Locator { name, text };
    // The plain reader counts the tables as it goes (and gives up past the limit), so
    // only a text it does not take needs the scan that counts them first.
    let file: SceneFile = match plain.then(|| plain::read(text)).flatten() {
        Some(file) => file,
        None => {
            if let Some(at) = too_many_tables(text) {
                return Err(here.at(
                    at..at,
                    format!(
                        "expected at most {MAX_TABLES} tables (objects, lights, materials, inline tables) in a scene, found more"
                    ),
                ));
            }
            toml::from_str(text).map_err(|e| super::faults::of(&here, text, e))?
        }
    };
    build::build(&here, file, outside)
}
