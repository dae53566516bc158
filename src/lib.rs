//! raytree: Whitted's recursive ray tracer, built to be read.
//!
//! One tracer serves the picture and its explanation: [`trace::trace`] is generic over a
//! [`trace::Recorder`]. Rendering passes a recorder that records nothing; the inspector,
//! the `tree` command and snapshot tests pass [`raytree::TreeRecorder`], which builds the
//! pixel's binary ray tree with every number the tracer computed.

pub mod commands;
pub mod diagram;
pub mod geometry;
pub mod lesson;
pub mod output;
pub mod preview;
pub mod raytree;
pub mod render;
pub mod scene;
pub mod svg;
pub mod trace;
pub mod tui;
