//! The numbered lessons of the course (`lessons/NN-slug.toml`), embedded in the library.
//!
//! A lesson is a scene file with a `[lesson]` part. Here it is only text: where a lesson
//! is read from when the inspector opens it (an editable copy in `./lessons/` first) is
//! decided by the application layer.

use crate::scene::{Override, Scene, SceneError};

/// The folder the lesson files live in, relative to the project (and to a class's
/// working folder, where an editable copy may be).
pub const FOLDER: &str = "lessons";

/// One embedded lesson file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LessonFile {
    /// The number in the file name: `06-shadows.toml` is lesson 6.
    pub number: u32,
    /// The file's name, such as `06-shadows.toml`.
    pub file_name: &'static str,
    /// The file's text, as it was when the library was built.
    pub text: &'static str,
}

include!(concat!(env!("OUT_DIR"), "/lessons.rs"));

impl LessonFile {
    /// The name errors give the lesson: its path in the project, `lessons/06-shadows.toml`.
    pub fn name(&self) -> String {
        format!("{FOLDER}/{}", self.file_name)
    }

    /// The lesson's scene, parsed from the embedded text.
    pub fn scene(&self) -> Result<Scene, SceneError> {
        self.scene_with(&[])
    }

    /// [`LessonFile::scene`] with `--set` settings applied.
    pub fn scene_with(&self, settings: &[Override]) -> Result<Scene, SceneError> {
        Scene::parse_with(&self.name(), self.text, settings)
    }
}

/// Every lesson, in order.
pub fn all() -> &'static [LessonFile] {
    LESSONS
}

/// There is no lesson with the number asked for.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error(
    "there is no lesson {number}; the lessons are {} (see `raytree lessons`)",
    numbers()
)]
pub struct NoLesson {
    /// The number asked for.
    pub number: u32,
}

fn numbers() -> String {
    let numbers: Vec<String> = LESSONS.iter().map(|l| l.number.to_string()).collect();
    numbers.join(", ")
}

/// Lesson `number`, or an error that lists the lessons there are.
pub fn find(number: u32) -> Result<LessonFile, NoLesson> {
    LESSONS
        .iter()
        .find(|l| l.number == number)
        .copied()
        .ok_or(NoLesson { number })
}

/// The lesson `step` places before (negative) or after (positive) lesson `number`.
pub fn neighbour(number: u32, step: i64) -> Option<LessonFile> {
    let at = LESSONS.iter().position(|l| l.number == number)?;
    let to = usize::try_from(at as i64 + step).ok()?;
    LESSONS.get(to).copied()
}
