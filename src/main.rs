//! The `raytree` command line: parses arguments, runs a command, maps errors to exit codes.

use clap::{Args, Parser, Subcommand, ValueEnum};
use raytree::commands::{self, SceneSource, Size, TreeFormat};
use raytree::diagram::View;
use raytree::scene::Override;
use std::path::PathBuf;
use std::process::ExitCode;

/// Learn and debug Whitted's recursive ray tracing: pick a pixel, read its ray tree.
#[derive(Parser)]
#[command(name = "raytree", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Render the scene at full resolution to a PNG file.
    Render {
        #[command(flatten)]
        scene: SceneArgs,
        /// The PNG file to write (written atomically: complete or not at all).
        #[arg(short, long, value_name = "FILE.png")]
        output: PathBuf,
        #[command(flatten)]
        size: SizeArgs,
    },
    /// Print one pixel's binary ray tree.
    Tree {
        #[command(flatten)]
        scene: SceneArgs,
        /// The pixel, in full-resolution image coordinates (0,0 is the top left).
        #[arg(long, value_name = "X,Y", value_parser = parse_pixel)]
        pixel: (u32, u32),
        #[arg(long, value_enum, default_value_t = Format::Text)]
        format: Format,
        #[command(flatten)]
        size: SizeArgs,
    },
    /// Print a low-resolution colour preview of the scene.
    Preview {
        #[command(flatten)]
        scene: SceneArgs,
        /// Width of the preview in terminal columns (default: the terminal's width).
        #[arg(long)]
        cols: Option<u32>,
        #[command(flatten)]
        size: SizeArgs,
    },
    /// Open the inspector: pick a pixel and step through its ray tree.
    Inspect {
        #[command(flatten)]
        scene: SceneArgs,
        /// Start on this pixel, in full-resolution image coordinates (default: the centre).
        #[arg(long, value_name = "X,Y", value_parser = parse_pixel)]
        pixel: Option<(u32, u32)>,
    },
    /// List the lessons.
    Lessons,
    /// Open lesson N in the inspector.
    Lesson {
        /// The lesson's number.
        number: u32,
    },
    /// Write a pixel's ray diagram (a cross-section of the scene with its rays) as SVG.
    Diagram {
        #[command(flatten)]
        scene: SceneArgs,
        #[arg(long, value_name = "X,Y", value_parser = parse_pixel)]
        pixel: (u32, u32),
        /// The SVG file to write.
        #[arg(short, long, value_name = "FILE.svg")]
        output: PathBuf,
        /// side: the plane of the ray and the camera's up; top: of the ray and its right.
        #[arg(long, value_enum, default_value_t = ViewArg::Side)]
        view: ViewArg,
        #[command(flatten)]
        size: SizeArgs,
    },
    /// Compare one pixel's tree in two scenes, or in one scene with --set changes.
    Diff {
        #[command(flatten)]
        scene: SceneArgs,
        /// The second scene (default: the first, with the --set changes).
        #[arg(value_name = "OTHER")]
        other: Option<PathBuf>,
        #[arg(long, value_name = "X,Y", value_parser = parse_pixel)]
        pixel: (u32, u32),
        /// Change a value of the second scene, e.g. render.epsilon=0 or render.shadows=opaque.
        #[arg(long = "set", value_name = "KEY=VALUE")]
        settings: Vec<Override>,
        #[command(flatten)]
        size: SizeArgs,
    },
    /// Check a scene file and print a summary.
    Check {
        #[command(flatten)]
        scene: SceneArgs,
    },
}

#[derive(Args)]
#[group(required = true, multiple = false)]
struct SceneArgs {
    /// The scene file (TOML).
    #[arg(value_name = "SCENE")]
    path: Option<PathBuf>,
    /// Use lesson N instead of a scene file (see `raytree lessons`).
    #[arg(long, value_name = "N")]
    lesson: Option<u32>,
}

#[derive(Args)]
struct SizeArgs {
    /// Image width in pixels, instead of the scene's.
    #[arg(long)]
    width: Option<u32>,
    /// Image height in pixels, instead of the scene's.
    #[arg(long)]
    height: Option<u32>,
}

#[derive(Clone, Copy, ValueEnum)]
enum Format {
    Text,
    Json,
    Dot,
    Svg,
}

#[derive(Clone, Copy, ValueEnum)]
enum ViewArg {
    Side,
    Top,
}

fn parse_pixel(text: &str) -> Result<(u32, u32), String> {
    let (x, y) = text
        .split_once(',')
        .ok_or_else(|| format!("expected X,Y (two whole numbers), found \"{text}\""))?;
    let number = |s: &str| {
        s.trim()
            .parse::<u32>()
            .map_err(|_| format!("expected X,Y (two whole numbers), found \"{text}\""))
    };
    Ok((number(x)?, number(y)?))
}

impl SceneArgs {
    fn source(self) -> SceneSource {
        match (self.path, self.lesson) {
            (Some(path), _) => SceneSource::File(path),
            // clap requires one of the two.
            (None, lesson) => SceneSource::Lesson(lesson.unwrap_or(1)),
        }
    }
}

impl From<SizeArgs> for Size {
    fn from(s: SizeArgs) -> Size {
        Size {
            width: s.width,
            height: s.height,
        }
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        None => commands::default_job(),
        Some(Command::Render {
            scene,
            output,
            size,
        }) => commands::render(&scene.source(), &output, size.into()),
        Some(Command::Tree {
            scene,
            pixel,
            format,
            size,
        }) => {
            let format = match format {
                Format::Text => TreeFormat::Text,
                Format::Json => TreeFormat::Json,
                Format::Dot => TreeFormat::Dot,
                Format::Svg => TreeFormat::Svg,
            };
            commands::tree(&scene.source(), pixel, format, size.into())
        }
        Some(Command::Preview { scene, cols, size }) => {
            commands::preview(&scene.source(), cols, size.into())
        }
        Some(Command::Check { scene }) => commands::check(&scene.source()),
        Some(Command::Inspect { scene, pixel }) => commands::inspect(scene.source(), pixel),
        Some(Command::Lessons) => commands::lessons(),
        Some(Command::Diagram {
            scene,
            pixel,
            output,
            view,
            size,
        }) => {
            let view = match view {
                ViewArg::Side => View::Side,
                ViewArg::Top => View::Top,
            };
            commands::diagram(&scene.source(), pixel, view, &output, size.into())
        }
        Some(Command::Diff {
            scene,
            other,
            pixel,
            settings,
            size,
        }) => {
            let other = other.map(SceneSource::File);
            commands::diff(
                &scene.source(),
                other.as_ref(),
                &settings,
                pixel,
                size.into(),
            )
        }
        Some(Command::Lesson { number }) => commands::inspect(SceneSource::Lesson(number), None),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("error: {error}");
            ExitCode::from(error.exit_code())
        }
    }
}
