//! The numbered lessons (`lessons/NN-slug.toml`), embedded in the binary, and where a
//! command's scene comes from: a file or a lesson.

use crate::scene::{Override, Scene, SceneError};
use std::path::{Path, PathBuf};

include!(concat!(env!("OUT_DIR"), "/lessons.rs"));

/// The folder lessons are edited in; a copy there is preferred to the embedded one so
/// that edits show at once (and the inspector can watch them).
pub const FOLDER: &str = "lessons";

/// One embedded lesson file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LessonFile {
    /// The number in the file name: `05-shadows.toml` is lesson 5.
    pub number: u32,
    pub file_name: &'static str,
    pub text: &'static str,
}

impl LessonFile {
    /// Where the editable copy would be.
    pub fn path(&self) -> PathBuf {
        Path::new(FOLDER).join(self.file_name)
    }

    /// The lesson's scene: the editable copy if there is one here, else the embedded text.
    pub fn load(&self) -> Result<Scene, SceneError> {
        self.load_with(&[])
    }

    /// [`LessonFile::load`] with `--set` settings applied.
    pub fn load_with(&self, settings: &[Override]) -> Result<Scene, SceneError> {
        let path = self.path();
        if path.is_file() {
            Scene::load_with(&path, settings)
        } else {
            Scene::parse_with(&path, self.text, settings)
        }
    }
}

/// Every lesson, in order.
pub fn all() -> Vec<LessonFile> {
    EMBEDDED
        .iter()
        .filter_map(|&(file_name, text)| {
            let number = file_name.split('-').next()?.parse().ok()?;
            Some(LessonFile {
                number,
                file_name,
                text,
            })
        })
        .collect()
}

/// Lesson `number`, or an error that lists the lessons there are.
pub fn find(number: u32) -> Result<LessonFile, SceneError> {
    let lessons = all();
    lessons
        .iter()
        .find(|l| l.number == number)
        .copied()
        .ok_or_else(|| {
            let valid: Vec<String> = lessons.iter().map(|l| l.number.to_string()).collect();
            SceneError::NoLesson {
                number,
                valid: valid.join(", "),
            }
        })
}

/// Where a command's scene comes from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SceneSource {
    File(PathBuf),
    Lesson(u32),
}

impl SceneSource {
    pub fn load(&self) -> Result<Scene, SceneError> {
        self.load_with(&[])
    }

    /// The scene with `--set` settings applied.
    pub fn load_with(&self, settings: &[Override]) -> Result<Scene, SceneError> {
        match self {
            SceneSource::File(path) => Scene::load_with(path, settings),
            SceneSource::Lesson(n) => find(*n)?.load_with(settings),
        }
    }

    /// The file to show and to watch for edits (for a lesson, its editable copy).
    pub fn path(&self) -> PathBuf {
        match self {
            SceneSource::File(path) => path.clone(),
            SceneSource::Lesson(n) => find(*n).map_or_else(|_| PathBuf::from(FOLDER), |l| l.path()),
        }
    }

    /// The lesson before or after this one (`step` of -1 or 1), if this is a lesson.
    pub fn neighbour(&self, step: i64) -> Option<SceneSource> {
        let SceneSource::Lesson(n) = self else {
            return None;
        };
        let lessons = all();
        let at = lessons.iter().position(|l| l.number == *n)?;
        let to = usize::try_from(at as i64 + step).ok()?;
        lessons.get(to).map(|l| SceneSource::Lesson(l.number))
    }
}
