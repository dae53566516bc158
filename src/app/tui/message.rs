//! What the inspector hears (input, and the results of background work) and what it asks
//! the background to do. The app turns messages into state and effects; the event loop
//! carries them between the app and the background.

use crate::app::output::OutputPath;
use crate::app::source::{LoadError, SceneSource};
use crate::scene::Scene;
use ratatui::crossterm::event::Event;
use std::path::PathBuf;

/// Something for the app to take in.
#[derive(Debug)]
pub enum Msg {
    /// A key, a click or a new terminal size.
    Input(Event),
    /// The watched scene file changed: the scene it now holds, or why it does not load.
    Reloaded {
        /// The source that was watched (a reload of a lesson left since is ignored).
        source: SceneSource,
        /// The new scene, or the error.
        result: Result<Box<Scene>, LoadError>,
    },
    /// A background render has done this share of its rows.
    RenderProgress(f64),
    /// A background render ended: the file written, or why not.
    Rendered(Result<PathBuf, String>),
}

/// Something the app asks of the background.
#[derive(Debug, PartialEq)]
pub enum Effect {
    /// Render the scene at full resolution to a PNG file.
    Render {
        /// The scene as it is on screen.
        scene: Box<Scene>,
        /// The checked output file.
        output: OutputPath,
    },
    /// Watch this source's file for changes from now on (and no other).
    Watch(SceneSource),
    /// Leave the inspector.
    Quit,
}
