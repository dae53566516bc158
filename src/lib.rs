//! raytree: Whitted's recursive ray tracer, built to be read.
//!
//! One tracer serves the picture and its explanation: [`trace::trace_pixel`] is generic over a
//! [`trace::Recorder`]. Rendering passes a recorder that records nothing; the inspector,
//! the `tree` command and snapshot tests pass [`tree::TreeRecorder`], which builds the
//! pixel's binary ray tree with every number the tracer computed.
//!
//! The crate root is the core library: geometry, scenes parsed from text, the tracer, ray
//! trees and their text forms, ray diagrams and the embedded lessons. It depends on no
//! terminal, progress, signal or image crate and touches no file. A teacher's tests use
//! it with `default-features = false`:
//!
//! ```
//! use raytree::{Outcome, RayTree, Scene};
//!
//! let scene = Scene::parse(
//!     "shadow.toml",
//!     r#"
//!     [camera]
//!     eye = [0, 1, 5]
//!     look_at = [0, 0.5, 0]
//!     width = 80
//!     height = 60
//!     [[lights]]
//!     position = [0, 6, 0]
//!     [[spheres]]
//!     name = "roof"
//!     center = [0, 3, 0]
//!     radius = 0.5
//!     [[planes]]
//!     name = "floor"
//!     point = [0, 0, 0]
//!     normal = [0, 1, 0]
//!     "#,
//! )?;
//! let tree = RayTree::of_pixel(&scene, 40, 38);
//! assert_eq!(tree.root.shadows[0].outcome, Outcome::Blocked);
//! println!("{}", raytree::to_text(&tree));
//! # Ok::<(), raytree::SceneError>(())
//! ```
//!
//! The application layer (the `raytree` command, the inspector, PNG and SVG files) is
//! `raytree::app`, behind the `app` feature, which is on by default.

#![warn(missing_docs)]

pub mod diagram;
pub mod geometry;
pub mod lesson;
pub mod printable;
pub mod quiz;
pub mod scene;
pub mod trace;
pub mod tree;

#[cfg(feature = "app")]
pub mod app;

pub use geometry::Ray;
pub use scene::{Scene, SceneError};
pub use trace::RayKind;
pub use tree::{Outcome, RayNode, RayTree, Recording, to_text};
