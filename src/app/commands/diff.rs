//! `raytree diff`: one pixel's tree in two scenes, or in one scene before and after
//! `--set` changes, side by side with the first difference marked.

use super::{
    CommandError, SceneArgs, SizeArgs, parse_pixel, pixel_recording, print, warn_about_meshes,
};
use crate::app::source::SceneSource;
use crate::scene::Override;
use crate::tree::diff_recordings;
use std::path::PathBuf;

/// Compare one pixel's tree in two scenes, or in one scene with --set changes.
#[derive(clap::Args, Debug)]
pub struct Diff {
    #[command(flatten)]
    scene: SceneArgs,
    /// The second scene (default: the first, with the --set changes).
    #[arg(value_name = "OTHER")]
    other: Option<PathBuf>,
    /// The pixel, in full-resolution image coordinates (0,0 is the top left).
    #[arg(long, value_name = "X,Y", value_parser = parse_pixel, allow_hyphen_values = true)]
    pixel: (u32, u32),
    /// Change a value of the second scene, e.g. render.epsilon=0 or render.shadows=opaque.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    settings: Vec<Override>,
    #[command(flatten)]
    size: SizeArgs,
}

impl Diff {
    /// Run the command.
    pub fn run(self) -> Result<(), CommandError> {
        if self.other.is_none() && self.settings.is_empty() {
            return Err(CommandError::Usage(
                "diff needs a second scene or at least one --set KEY=VALUE to compare with".into(),
            ));
        }
        let a = self.scene.source();
        let b = self.other.map_or_else(|| a.clone(), SceneSource::File);
        let scene_a = self.size.apply(a.load()?)?;
        let scene_b = self.size.apply(b.load_with(&self.settings)?)?;
        let label_a = a.path().display().to_string();
        let mut label_b = b.path().display().to_string();
        for s in &self.settings {
            label_b += &format!(" --set {}", s.text);
        }
        // Each scene's warnings, named: the second's but for those of the first.
        warn_about_meshes(&scene_a, &[], Some(&label_a));
        warn_about_meshes(&scene_b, &scene_a.mesh_warnings(), Some(&label_b));
        let tree_a = pixel_recording(&scene_a, self.pixel)?;
        let tree_b = pixel_recording(&scene_b, self.pixel)?;
        let diff = diff_recordings(&tree_a, &label_a, &tree_b, &label_b);
        print(&diff.text)
    }
}
