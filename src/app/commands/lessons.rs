//! `raytree lessons`: the course, a line per lesson.

use super::{CommandError, print};
use crate::app::source::SceneSource;
use crate::lesson;
use crate::printable;

/// List the lessons.
#[derive(clap::Args, Debug)]
pub struct Lessons {}

impl Lessons {
    /// Run the command. A lesson whose editable copy does not load is listed with its
    /// error, so that one broken file does not hide the course.
    pub fn run(self) -> Result<(), CommandError> {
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
