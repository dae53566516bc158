//! `raytree lessons`: the course, a line per lesson.

use super::{CommandError, print};
use crate::app::output::{OutputError, OutputPath};
use crate::app::source::SceneSource;
use crate::lesson;
use crate::printable;
use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;

/// List the lessons, or write them out as files to edit.
#[derive(clap::Args, Debug)]
pub struct Lessons {
    /// Write the built-in lessons' files to this folder (made if missing), to edit them;
    /// run raytree from the folder above a `lessons` folder and `raytree lesson N` opens
    /// the copies.
    #[arg(long, value_name = "DIR")]
    export: Option<PathBuf>,
    /// With --export: replace files of the same names.
    #[arg(long, requires = "export")]
    force: bool,
}

impl Lessons {
    /// Run the command. A lesson whose editable copy does not load is listed with its
    /// error, so that one broken file does not hide the course.
    pub fn run(self) -> Result<(), CommandError> {
        if let Some(folder) = &self.export {
            return export(folder, self.force);
        }
        let mut text = String::new();
        for l in lesson::all() {
            let title = match SceneSource::Lesson(l.number).load() {
                Ok(scene) => scene
                    .lesson
                    .map_or_else(|| "(no [lesson] part)".to_string(), |part| part.title),
                Err(e) => format!(
                    "(does not load: {})",
                    e.to_string().lines().next().unwrap_or_default()
                ),
            };
            text += &format!(
                "{:>2}  {}    ({})\n",
                l.number,
                printable::line(&title),
                l.file_name
            );
        }
        text += "\nOpen one with `raytree lesson N`.\n";
        print(&text)
    }
}

/// Write every built-in lesson's file into `folder`. Without `force` no file there is
/// replaced: if any is there already, nothing is written. Each file is written whole.
fn export(folder: &Path, force: bool) -> Result<(), CommandError> {
    let lessons = lesson::all();
    let there: Vec<String> = lessons
        .iter()
        .filter(|l| folder.join(l.file_name).exists())
        .map(|l| l.file_name.to_string())
        .collect();
    if !force && !there.is_empty() {
        return Err(CommandError::Usage(format!(
            "{} already holds {} ({}); --force replaces them",
            folder.display(),
            if there.len() == 1 {
                "a lesson file"
            } else {
                "lesson files"
            },
            there.join(", ")
        )));
    }
    std::fs::create_dir_all(folder)
        .map_err(|e| CommandError::Output(OutputError::Write(folder.to_path_buf(), e)))?;
    for l in lessons {
        let path = folder.join(l.file_name);
        let output = if force {
            OutputPath::new(&path, "toml")?
        } else {
            OutputPath::new_file(&path, "toml")?
        };
        output.write(l.text.as_bytes(), &AtomicBool::new(false))?;
    }
    let first = lessons.first().map_or("", |l| l.file_name);
    print(&format!(
        "wrote {} lessons to {}\nEdit them and open one with `raytree inspect {}`; from the folder that holds a `lessons` folder, `raytree lesson N` opens its copy.\n",
        lessons.len(),
        folder.display(),
        folder.join(first).display()
    ))
}
