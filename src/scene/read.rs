//! From scene text to its TOML form: the count of tables first, then the plain reader
//! for a large scene or the `toml` crate, then `build`.

use super::limits::{MAX_TABLES, too_many_tables};
use super::plain::{self, PLAIN_FROM};
use super::spec::SceneFile;
use super::{Located, MeshFiles, Scene, SceneError, build};
use crate::printable;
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
        None => toml::from_str(text).map_err(|e| {
            let span = e.span().unwrap_or(0..0);
            let message = plainer(e.message(), text.get(span.clone()).unwrap_or(""));
            here.at(span, message)
        })?,
    };
    build::build(&here, file, files)
}

/// The toml crate's message, in words a scene's author reads more easily where its own
/// are terse; `at` is the text it points at.
fn plainer(message: &str, at: &str) -> String {
    match message {
        "duplicate key" => format!(
            "\"{}\" is given twice: a key (or a [table]) may be given once",
            printable::line(at)
        ),
        "invalid float, expected nothing" => {
            "expected a number such as 2, -0.5 or 1e-3 to end here".to_string()
        }
        _ => message.to_string(),
    }
}
