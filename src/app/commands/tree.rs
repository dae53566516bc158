//! `raytree tree`: one pixel's ray tree as text, JSON, Graphviz or SVG.

use super::{CommandError, SceneArgs, SizeArgs, parse_pixel, pixel_recording, print};
use crate::app::svg::tree_svg;
use crate::tree::{to_dot, to_text};

/// Print one pixel's binary ray tree.
#[derive(clap::Args, Debug)]
pub struct Tree {
    #[command(flatten)]
    scene: SceneArgs,
    /// The pixel, in full-resolution image coordinates (0,0 is the top left).
    #[arg(long, value_name = "X,Y", value_parser = parse_pixel, allow_hyphen_values = true)]
    pixel: (u32, u32),
    /// How to write the tree.
    #[arg(long, value_enum, default_value_t = TreeFormat::Text)]
    format: TreeFormat,
    #[command(flatten)]
    size: SizeArgs,
}

/// The forms of a tree `raytree tree` writes.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum TreeFormat {
    /// Indented text with every number and formula.
    Text,
    /// Every field at full precision (docs/tree-json.md).
    Json,
    /// A Graphviz graph like the paper's Figure 7.
    Dot,
    /// The tree drawn as an SVG figure.
    Svg,
}

impl Tree {
    /// Run the command.
    pub fn run(self) -> Result<(), CommandError> {
        let scene = self.size.load(&self.scene.source())?;
        let tree = pixel_recording(&scene, self.pixel)?.tree;
        let text = match self.format {
            TreeFormat::Text => to_text(&tree),
            TreeFormat::Json => serde_json::to_string_pretty(&tree)? + "\n",
            TreeFormat::Dot => to_dot(&tree),
            TreeFormat::Svg => tree_svg(&tree),
        };
        print(&text)
    }
}
