//! A student's quiz progress, kept per user in the platform's data folder
//! (`~/.local/share/raytree/progress.json` on Linux, or under `$XDG_DATA_HOME`): for
//! each lesson, how many questions were asked and how many answered right.

use super::output::{OutputError, OutputPath};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::sync::atomic::AtomicBool;

/// The questions asked and answered right, of one lesson.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Tally {
    /// Questions asked.
    pub asked: u64,
    /// Of those, answered within their tolerance.
    pub right: u64,
}

/// Every lesson's tally, by the lesson's name (`lesson 2`, or a file's path).
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Progress {
    /// The tallies.
    pub lessons: BTreeMap<String, Tally>,
}

/// The progress file, where the platform has a data folder for the user.
pub fn file() -> Option<PathBuf> {
    directories::ProjectDirs::from("", "", "raytree").map(|d| d.data_dir().join("progress.json"))
}

impl Progress {
    /// The progress kept so far: none when there is no file yet, or when it cannot be
    /// read (a progress file is a convenience, never a reason to stop a quiz).
    pub fn load() -> Progress {
        file()
            .and_then(|path| std::fs::read(path).ok())
            .and_then(|bytes| serde_json::from_slice(&bytes).ok())
            .unwrap_or_default()
    }

    /// Add a quiz's questions to `lesson`'s tally, and keep the result.
    pub fn record(lesson: &str, asked: u64, right: u64) -> Result<Tally, OutputError> {
        let mut progress = Progress::load();
        let tally = progress.lessons.entry(lesson.to_string()).or_default();
        tally.asked += asked;
        tally.right += right;
        let tally = *tally;
        progress.save()?;
        Ok(tally)
    }

    /// Forget every tally.
    pub fn reset() -> Result<(), OutputError> {
        Progress::default().save()
    }

    fn save(&self) -> Result<(), OutputError> {
        let Some(path) = file() else { return Ok(()) };
        if let Some(folder) = path.parent() {
            std::fs::create_dir_all(folder).map_err(|e| OutputError::Write(folder.into(), e))?;
        }
        let bytes = serde_json::to_vec_pretty(self).expect("a map of counts serialises");
        OutputPath::new(&path, "json")?.write(&bytes, &AtomicBool::new(false))
    }
}
