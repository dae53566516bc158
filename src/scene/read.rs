//! From scene text to its TOML form: the count of tables first, then the plain reader
//! for a large scene or the `toml` crate, then `build`.

use super::limits::{MAX_TABLES, too_many_tables};
use super::plain::{self, PLAIN_FROM};
use super::spec::SceneFile;
use super::{Located, MeshFiles, Scene, SceneError, build};
use std::ops::Range;

/// Places messages in the text being read.
pub(super) struct Locator<'t> {
    name: &'t str,
    text: &'t str,
}

impl Locator<'_> {
    pub(super) fn at(&self, span: Range<usize>, message: String) -> SceneError {
        SceneError::Invalid(Located::new(self.name, self.text, span, message))
    }
}

/// Read and check scene text; `name` names it in errors.
pub(super) fn parse(name: &str, text: &str, files: Option<MeshFiles>) -> Result<Scene, SceneError> {
    read_and_build(name, text, files, text.len() >= PLAIN_FROM)
}

/// [`parse`], with the plain reader tried first when `plain`.
pub(super) fn read_and_build(
    name: &str,
    text: &str,
    files: Option<MeshFiles>,
    plain: bool,
) -> Result<Scene, SceneError> {
    let here = Locator { name, text };
    if let Some(at) = too_many_tables(text) {
        return Err(here.at(
            at..at,
            format!(
                "expected at most {MAX_TABLES} tables (objects, lights, materials, inline tables) in a scene, found more"
            ),
        ));
    }
    let file: SceneFile = match plain.then(|| plain::read(text)).flatten() {
        Some(file) => file,
        None => toml::from_str(text)
            .map_err(|e| here.at(e.span().unwrap_or(0..0), e.message().to_string()))?,
    };
    build::build(&here, file, files)
}
