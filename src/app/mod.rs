//! The application layer: what the `raytree` binary is made of. It reads and watches
//! files, writes PNG and SVG files, traces whole images in parallel and runs the
//! inspector in a terminal, all through the core library; it needs the `app` feature.
//! It is public so that the binary and the project's own tests can reach it, not as an
//! interface for other crates.

pub mod commands;
pub mod edit;
pub mod faces;
pub mod output;
pub mod palette;
pub mod preview;
pub mod progress;
pub mod reference;
pub mod render;
pub mod source;
pub mod stamp;
pub mod svg;
pub mod tui;
pub mod view;
