//! `raytree diagram`: a pixel's ray diagram as an SVG figure.

use super::{CommandError, SceneArgs, SettingsArgs, SizeArgs, parse_pixel, pixel_recording};
use crate::app::output::OutputPath;
use crate::app::svg::diagram_svg;
use crate::diagram::View;
use clap::builder::PossibleValue;
use std::path::PathBuf;
use std::sync::atomic::AtomicBool;

/// Write a pixel's ray diagram (a cross-section of the scene with its rays) as SVG.
#[derive(clap::Args, Debug)]
pub struct Diagram {
    #[command(flatten)]
    scene: SceneArgs,
    /// The pixel, in full-resolution image coordinates (0,0 is the top left).
    #[arg(long, value_name = "X,Y", value_parser = parse_pixel, allow_hyphen_values = true)]
    pixel: (u32, u32),
    /// The SVG file to write (written atomically).
    #[arg(short, long, value_name = "FILE.svg")]
    output: PathBuf,
    /// Which plane through the primary ray to draw.
    #[arg(long, value_enum, default_value = "side")]
    view: View,
    #[command(flatten)]
    size: SizeArgs,
    #[command(flatten)]
    settings: SettingsArgs,
}

impl clap::ValueEnum for View {
    fn value_variants<'a>() -> &'a [Self] {
        &[View::Side, View::Top]
    }

    fn to_possible_value(&self) -> Option<PossibleValue> {
        Some(match self {
            View::Side => {
                PossibleValue::new("side").help("the plane of the ray and the camera's up")
            }
            View::Top => {
                PossibleValue::new("top").help("the plane of the ray and the camera's right")
            }
        })
    }
}

impl Diagram {
    /// Run the command.
    pub fn run(self) -> Result<(), CommandError> {
        let output = OutputPath::new(&self.output, "svg")?;
        let scene = self
            .size
            .load(&self.scene.source(), self.settings.settings())?;
        let tree = pixel_recording(&scene, self.pixel)?.tree;
        let svg = diagram_svg(&scene, &tree, self.view);
        output.write(svg.as_bytes(), &AtomicBool::new(false))?;
        eprintln!("wrote {}", output.path().display());
        Ok(())
    }
}
