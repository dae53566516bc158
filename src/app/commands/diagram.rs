//! `raytree diagram`: a pixel's ray diagram as an SVG figure.

use super::{
    CommandError, SceneArgs, SettingsArgs, SizeArgs, checked_sample, parse_pixel, pixel_samples,
};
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
    /// With anti-aliasing, the primary ray of the pixel to draw (0 first).
    #[arg(long, value_name = "K", default_value_t = 0)]
    sample: usize,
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
        let mut samples = pixel_samples(&scene, self.pixel)?.samples;
        let count = samples.len();
        let recording = samples.swap_remove(checked_sample(count, self.sample, self.pixel)?);
        let svg = diagram_svg(&scene, &recording.tree, self.view);
        output.write(svg.as_bytes(), &AtomicBool::new(false))?;
        let which = if count > 1 {
            format!(
                " (primary ray {} of the pixel's {count}, --sample {}; --sample K, from 0, for another)",
                self.sample + 1,
                self.sample
            )
        } else {
            String::new()
        };
        eprintln!("wrote {}{which}", output.path().display());
        Ok(())
    }
}
