//! The commands of the `raytree` binary, as library functions so that tests can call
//! them and the binary stays a thin argument parser.

use crate::diagram::View;
pub use crate::lesson::SceneSource;
use crate::output::OutputError;
use crate::preview::{self, ColorMode};
use crate::raytree::{RayTree, Recording, diff_recordings, to_dot, to_text};
use crate::render;
use crate::scene::{MAX_PIXELS, MAX_SIDE, Override, Scene, SceneError};
use crate::trace::RayKind;
use std::io::{IsTerminal, Write};
use std::path::Path;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;

/// Why a command failed; `main` prints it and exits non-zero.
#[derive(Debug, thiserror::Error)]
pub enum CommandError {
    #[error("{0}")]
    Scene(#[from] SceneError),
    #[error("{0}")]
    Output(#[from] OutputError),
    #[error("{0}")]
    Usage(String),
    #[error("cannot write the output: {0}")]
    Stdout(#[from] std::io::Error),
    #[error("{0}")]
    Inspect(#[from] crate::tui::InspectError),
}

impl CommandError {
    /// The process exit code: 130 for a render stopped by a signal (as shells report
    /// Ctrl-C), 1 for every other failure.
    pub fn exit_code(&self) -> u8 {
        match self {
            CommandError::Output(OutputError::Interrupted(_)) => 130,
            _ => 1,
        }
    }
}

/// `--width` / `--height` overrides of the scene's image size.
#[derive(Clone, Copy, Debug, Default)]
pub struct Size {
    pub width: Option<u32>,
    pub height: Option<u32>,
}

impl Size {
    /// The scene at the requested size, checked against the same limits as a scene file.
    pub fn apply(self, scene: Scene) -> Result<Scene, CommandError> {
        if self.width.is_none() && self.height.is_none() {
            return Ok(scene);
        }
        let width = self.width.unwrap_or(scene.camera.width);
        let height = self.height.unwrap_or(scene.camera.height);
        let side_ok = |n: u32| (1..=MAX_SIDE).contains(&n);
        if !side_ok(width) || !side_ok(height) {
            return Err(CommandError::Usage(format!(
                "--width and --height must be from 1 to {MAX_SIDE}, found {width}x{height}"
            )));
        }
        if u64::from(width) * u64::from(height) > MAX_PIXELS {
            return Err(CommandError::Usage(format!(
                "the image {width}x{height} has more than {MAX_PIXELS} pixels"
            )));
        }
        Ok(scene.resized(width, height))
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TreeFormat {
    Text,
    Json,
    Dot,
    Svg,
}

/// `raytree render`: the full-resolution image as a PNG.
pub fn render(source: &SceneSource, output: &Path, size: Size) -> Result<(), CommandError> {
    let scene = size.apply(source.load()?)?;
    // Refuse a bad output path before spending time on the render.
    crate::output::check_output(output, "png")?;
    // Ctrl-C and SIGTERM stop the render between rows; the temporary file, if it was
    // begun, is removed and an existing output stays as it was.
    let stop = Arc::new(AtomicBool::new(false));
    for signal in [signal_hook::consts::SIGINT, signal_hook::consts::SIGTERM] {
        signal_hook::flag::register(signal, Arc::clone(&stop))?;
    }
    let bar = progress_bar(u64::from(scene.camera.height));
    let done = render::render_to_png(&scene, output, &|| bar.inc(1), &stop);
    bar.finish_and_clear();
    let image = done?;
    let seconds = image.traced.as_secs_f64();
    let rays = image.rays;
    let kinds: Vec<String> = RayKind::ALL
        .iter()
        .map(|&k| format!("{} {}", rays.get(k), k.name()))
        .collect();
    eprintln!(
        "rendered {}x{} in {:.3} s: {} rays ({}), {:.2} M rays/s → {}",
        image.width,
        image.height,
        seconds,
        rays.total(),
        kinds.join(", "),
        rays.total() as f64 / seconds.max(1e-9) / 1e6,
        output.display()
    );
    Ok(())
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

/// The tree of one pixel, after checking that the pixel is in the image.
pub fn pixel_tree(scene: &Scene, pixel: (u32, u32)) -> Result<RayTree, CommandError> {
    Ok(pixel_recording(scene, pixel)?.tree)
}

/// The tree and steps of one pixel, after checking that the pixel is in the image.
pub fn pixel_recording(scene: &Scene, (x, y): (u32, u32)) -> Result<Recording, CommandError> {
    let (w, h) = (scene.camera.width, scene.camera.height);
    if x >= w || y >= h {
        return Err(CommandError::Usage(format!(
            "pixel {x},{y} is outside the {w}x{h} image: x must be below {w} and y below {h}"
        )));
    }
    Ok(Recording::of_pixel(scene, x, y))
}

/// `raytree tree`: one pixel's ray tree as text, JSON or Graphviz.
pub fn tree(
    source: &SceneSource,
    pixel: (u32, u32),
    format: TreeFormat,
    size: Size,
) -> Result<(), CommandError> {
    let scene = size.apply(source.load()?)?;
    let tree = pixel_tree(&scene, pixel)?;
    let text = match format {
        TreeFormat::Text => to_text(&tree),
        TreeFormat::Json => {
            let mut json = serde_json::to_string_pretty(&tree)
                .map_err(|e| CommandError::Usage(format!("cannot write the tree as JSON: {e}")))?;
            json.push('\n');
            json
        }
        TreeFormat::Dot => to_dot(&tree),
        TreeFormat::Svg => crate::svg::tree_svg(&tree),
    };
    print(&text)
}

/// `raytree diagram`: the pixel's ray diagram as an SVG figure, written atomically.
pub fn diagram(
    source: &SceneSource,
    pixel: (u32, u32),
    view: View,
    output: &Path,
    size: Size,
) -> Result<(), CommandError> {
    crate::output::check_output(output, "svg")?;
    let scene = size.apply(source.load()?)?;
    let tree = pixel_tree(&scene, pixel)?;
    let svg = crate::svg::diagram_svg(&scene, &tree, view);
    crate::output::write_atomic(output, "svg", svg.as_bytes(), &AtomicBool::new(false))?;
    eprintln!("wrote {}", output.display());
    Ok(())
}

/// `raytree diff`: the trees of one pixel in two scenes, or in one scene before and
/// after `--set` settings, side by side with the first difference marked.
pub fn diff(
    a: &SceneSource,
    b: Option<&SceneSource>,
    settings: &[Override],
    pixel: (u32, u32),
    size: Size,
) -> Result<(), CommandError> {
    if b.is_none() && settings.is_empty() {
        return Err(CommandError::Usage(
            "diff needs a second scene or at least one --set KEY=VALUE to compare with".into(),
        ));
    }
    let b = b.unwrap_or(a);
    let scene_a = size.apply(a.load()?)?;
    let scene_b = size.apply(b.load_with(settings)?)?;
    let tree_a = pixel_recording(&scene_a, pixel)?;
    let tree_b = pixel_recording(&scene_b, pixel)?;
    let mut label_b = b.path().display().to_string();
    for s in settings {
        label_b += &format!(" --set {}", s.text);
    }
    let diff = diff_recordings(&tree_a, &a.path().display().to_string(), &tree_b, &label_b);
    print(&diff.text)
}

/// `raytree preview`: the scene in half blocks, as wide as the terminal.
pub fn preview(source: &SceneSource, cols: Option<u32>, size: Size) -> Result<(), CommandError> {
    let scene = size.apply(source.load()?)?;
    print(&preview_text(&scene, cols))
}

fn preview_text(scene: &Scene, cols: Option<u32>) -> String {
    let cols = cols.unwrap_or_else(terminal_columns).clamp(1, MAX_SIDE);
    let (w, h) = preview::fit(scene, cols, u32::MAX / 4);
    preview::to_ansi(&preview::trace_small(scene, w, h), ColorMode::from_env())
}

fn terminal_columns() -> u32 {
    if std::io::stdout().is_terminal()
        && let Ok((cols, _)) = crossterm::terminal::size()
    {
        return u32::from(cols);
    }
    80
}

/// `raytree check`: validate the scene and summarise it.
pub fn check(source: &SceneSource) -> Result<(), CommandError> {
    let scene = source.load()?;
    print(&summary(&scene))
}

/// The summary `check` prints.
pub fn summary(scene: &Scene) -> String {
    let mut kinds: Vec<(&str, usize)> = Vec::new();
    for object in &scene.objects {
        let kind = object.shape.kind();
        match kinds.iter_mut().find(|(k, _)| *k == kind) {
            Some((_, n)) => *n += 1,
            None => kinds.push((kind, 1)),
        }
    }
    let kinds: Vec<String> = kinds
        .iter()
        .map(|(k, n)| format!("{n} {k}{}", if *n == 1 { "" } else { "s" }))
        .collect();
    let mut out = String::new();
    if let Some(lesson) = &scene.lesson {
        out += &format!("lesson     {}: {}\n", lesson.number, lesson.title);
    }
    out += &format!(
        "image      {}x{}\nobjects    {}{}\nlights     {}\nmaterials  {}\nmax depth  {}\nshadows    {}\nepsilon    {:e}\n",
        scene.camera.width,
        scene.camera.height,
        scene.objects.len(),
        if kinds.is_empty() {
            String::new()
        } else {
            format!(" ({})", kinds.join(", "))
        },
        scene.lights.len(),
        scene.materials.len(),
        scene.settings.max_depth,
        scene.settings.shadows.name(),
        scene.settings.epsilon,
    );
    let warnings = scene.warnings();
    if warnings.is_empty() {
        out += "ok\n";
    } else {
        for w in warnings {
            out += &format!("warning: {w}\n");
        }
    }
    out
}

/// Print to stdout; a closed pipe (`| head`) ends quietly.
fn print(text: &str) -> Result<(), CommandError> {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        other => Ok(other?),
    }
}

/// `raytree inspect` and `raytree lesson N`: the terminal UI on the scene.
pub fn inspect(source: SceneSource, pixel: Option<(u32, u32)>) -> Result<(), CommandError> {
    let scene = source.load()?;
    if let Some(pixel) = pixel {
        // The same check as `tree`: a pixel outside the image is a usage error.
        pixel_recording(&scene, pixel)?;
    }
    let mut app = crate::tui::App::new(source, scene, ColorMode::from_env());
    if let Some((x, y)) = pixel {
        app.pick(x, y);
    }
    Ok(crate::tui::run(app)?)
}

/// `raytree` with no command: the inspector on the first lesson.
pub fn default_job() -> Result<(), CommandError> {
    let first = crate::lesson::all()
        .first()
        .map_or(1, |lesson| lesson.number);
    inspect(SceneSource::Lesson(first), None)
}

/// `raytree lessons`: number and title of every lesson.
pub fn lessons() -> Result<(), CommandError> {
    let mut text = String::new();
    for lesson in crate::lesson::all() {
        let scene = lesson.load()?;
        let title = scene
            .lesson
            .map_or_else(|| "(no [lesson] part)".to_string(), |l| l.title);
        text += &format!("{:>2}  {title}    ({})\n", lesson.number, lesson.file_name);
    }
    text += "\nOpen one with `raytree lesson N`.\n";
    print(&text)
}
