//! `raytree render`: the full-resolution image as a PNG.

use super::{CommandError, SceneArgs, SettingsArgs, SizeArgs};
use crate::app::output::{OutputError, OutputPath};
use crate::app::render::render_to_png;
use crate::app::view::View;
use crate::scene::{Antialias, MAX_GRID};
use crate::trace::RayKind;
use std::io::IsTerminal;
use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::Instant;

/// Render the scene at full resolution to a PNG file.
#[derive(clap::Args, Debug)]
pub struct Render {
    #[command(flatten)]
    scene: SceneArgs,
    /// The PNG file to write (written atomically: complete or not at all).
    #[arg(short, long, value_name = "FILE.png")]
    output: PathBuf,
    #[command(flatten)]
    size: SizeArgs,
    #[command(flatten)]
    settings: SettingsArgs,
    /// What to paint: the image, or one of the debug views (the primary hit's normal or
    /// depth, the rays in each pixel's tree, the lights reaching each hit).
    #[arg(long, value_enum, default_value_t = View::Shaded)]
    view: View,
    /// Anti-alias with an N x N grid of primary rays a pixel (1 to 16), in place of the
    /// scene's [render.antialias].
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=i64::from(MAX_GRID)))]
    samples: Option<u32>,
}

impl Render {
    /// Run the command.
    pub fn run(self) -> Result<(), CommandError> {
        let reading = Instant::now();
        let mut scene = self
            .size
            .load(&self.scene.source(), self.settings.settings())?;
        let read = reading.elapsed().as_secs_f64();
        if let Some(samples) = self.samples {
            scene.settings.antialias = Antialias::Grid { samples };
        }
        // Refuse a bad output path before spending time on the render.
        let output = OutputPath::new(&self.output, "png")?;
        // Ctrl-C, SIGTERM, SIGHUP and SIGQUIT stop the render between rows; the temporary
        // file, if it was begun, is removed and an existing output stays as it was.
        let stop = Arc::new(AtomicBool::new(false));
        let signal = Arc::new(AtomicUsize::new(0));
        use signal_hook::consts::{SIGHUP, SIGINT, SIGQUIT, SIGTERM};
        for number in [SIGINT, SIGTERM, SIGHUP, SIGQUIT] {
            signal_hook::flag::register(number, Arc::clone(&stop))?;
            signal_hook::flag::register_usize(number, Arc::clone(&signal), number as usize)?;
        }
        eprintln!(
            "rendering {}{}x{} to {}",
            match self.view {
                View::Shaded => String::new(),
                view => format!("the {} view, ", view.name()),
            },
            scene.camera.width,
            scene.camera.height,
            output.path().display()
        );
        let bar = progress_bar(u64::from(scene.camera.height));
        let done = render_to_png(&scene, self.view, &output, &|| bar.inc(1), &stop);
        bar.finish_and_clear();
        let image = match done {
            Err(OutputError::Interrupted(path)) => {
                return Err(CommandError::Interrupted {
                    output: path,
                    signal: signal.load(Ordering::Relaxed) as i32,
                });
            }
            other => other?,
        };
        let seconds = image.traced.as_secs_f64();
        let rays = image.rays;
        let kinds: Vec<String> = RayKind::ALL
            .iter()
            .map(|&k| format!("{} {}", rays.get(k), k.name()))
            .collect();
        // The time to read the scene counts too where it is a large part of the whole.
        let reading = if read >= 0.05 {
            format!(" (the scene read in {read:.3} s before)")
        } else {
            String::new()
        };
        eprintln!(
            "rendered {}x{} in {:.3} s{reading}: {} rays ({}), {:.2} M rays/s → {}",
            image.width,
            image.height,
            seconds,
            rays.total(),
            kinds.join(", "),
            rays.total() as f64 / seconds.max(1e-9) / 1e6,
            output.path().display()
        );
        if rays.pruned > 0 {
            eprintln!(
                "min_weight cut {} reflected and refracted rays (and the rays below them) from the image's trees",
                rays.pruned
            );
        }
        if self.view != View::Shaded {
            eprintln!("{}", image.legend);
        }
        Ok(())
    }
}

fn progress_bar(rows: u64) -> indicatif::ProgressBar {
    if !std::io::stderr().is_terminal() {
        return indicatif::ProgressBar::hidden();
    }
    let bar = indicatif::ProgressBar::new(rows);
    if let Ok(style) =
        indicatif::ProgressStyle::with_template("tracing {bar:40} {pos}/{len} rows, {eta} left")
    {
        bar.set_style(style);
    }
    bar
}
