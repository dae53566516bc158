//! What the inspector hears (input, signals, and the results of background work) and
//! what it asks the background to do. The app turns messages into state and effects; the
//! event loop carries them between the app and the background.

use super::jobs::{DifferenceJob, PreviewJob, TreeJob};
use crate::app::faces::{FaceHit, faces_hit};
use crate::app::output::OutputPath;
use crate::app::preview::Pixels;
use crate::app::reference::Difference;
use crate::app::source::{LoadError, SceneSource};
use crate::app::view::View;
use crate::scene::{FileVersion, Scene};
use crate::tree::PixelRecording;
use ratatui::crossterm::event::Event;
use std::path::PathBuf;
use std::sync::Arc;

/// Something for the app to take in.
#[derive(Debug)]
pub enum Msg {
    /// A key, a click or a new terminal size.
    Input(Event),
    /// A signal that ends the inspector (SIGTERM, SIGHUP, SIGINT, SIGQUIT).
    Signal(i32),
    /// The watched files changed, and the scene is being read again.
    Rereading {
        /// The source that is watched.
        source: SceneSource,
    },
    /// The watched scene file changed: the scene it now holds, or why it does not load.
    Reloaded {
        /// The source that was watched (a reload of a lesson left since is ignored).
        source: SceneSource,
        /// The new scene, or the error.
        result: Result<Box<Scene>, LoadError>,
    },
    /// A scene asked for with [`Effect::Open`], loaded (or why not).
    Opened {
        /// Where it came from.
        source: SceneSource,
        /// The scene, or the error.
        result: Result<Box<Scene>, LoadError>,
    },
    /// A tree job's answer.
    TreeTraced {
        /// The job's id.
        id: u64,
        /// The pixel's trees and steps, one per primary ray.
        recording: Box<PixelRecording>,
        /// The OBJ lines of the mesh triangles its rays met.
        faces: Vec<FaceHit>,
    },
    /// A preview job's answer.
    PreviewTraced {
        /// The job's id.
        id: u64,
        /// The preview.
        pixels: Box<Pixels>,
    },
    /// A difference job's answer: where raytree's image differs from the reference, or
    /// why they cannot be compared (the edited scene renders another size).
    Compared {
        /// The job's id.
        id: u64,
        /// The difference, or why there is none.
        result: Box<Result<Difference, String>>,
    },
    /// How far the running tree job is: rays traced.
    TreeProgress(u64),
    /// How far the running preview job is: its share of rows done.
    PreviewProgress(f64),
    /// A background render has done this share of its rows.
    RenderProgress(f64),
    /// A background render ended: the file written, or why not.
    Rendered(Result<PathBuf, String>),
}

/// Something the app asks of the background.
#[derive(Debug, PartialEq)]
pub enum Effect {
    /// Trace a pixel's tree (calling off an older tree job).
    Tree(TreeJob),
    /// Trace the preview (calling off an older preview job).
    Preview(PreviewJob),
    /// Render the scene and compare it with the reference (calling off an older one).
    Compare(DifferenceJob),
    /// Render the scene at full resolution to a PNG file.
    Render {
        /// The scene as it is on screen.
        scene: Arc<Scene>,
        /// The view the preview shows.
        view: View,
        /// The checked output file.
        output: OutputPath,
    },
    /// Load this source (another lesson) to switch to it.
    Open(SceneSource),
    /// Watch this source's file for changes from now on (and no other).
    Watch(SceneSource),
    /// Watch these mesh files too, each against the version the scene shown read: an
    /// edit may name a file the scene's own text does not.
    WatchMeshes(Vec<(PathBuf, FileVersion)>),
    /// Leave the inspector.
    Quit,
}

impl Msg {
    /// The answer to a tree job, with the lines of the mesh files its triangles come
    /// from (read where the job ran).
    pub fn tree(job: &TreeJob, recording: PixelRecording) -> Msg {
        let trees = recording.samples.iter().map(|r| &r.tree);
        Msg::TreeTraced {
            id: job.id,
            faces: faces_hit(&job.scene, &job.folder, trees),
            recording: Box::new(recording),
        }
    }

    /// The answer to a preview job.
    pub fn preview(job: &PreviewJob, pixels: Pixels) -> Msg {
        Msg::PreviewTraced {
            id: job.id,
            pixels: Box::new(pixels),
        }
    }
}
