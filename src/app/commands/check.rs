//! `raytree check`: validate a scene and summarise it.

use super::{CommandError, SceneArgs, SettingsArgs, note_lesson_copy, print};
use crate::app::source::LoadError;
use crate::printable;
use crate::scene::{Antialias, LightShape, Scene};
use crate::trace::Tone;

/// Check a scene file and print a summary.
#[derive(clap::Args, Debug)]
pub struct Check {
    #[command(flatten)]
    scene: SceneArgs,
    #[command(flatten)]
    settings: SettingsArgs,
}

impl Check {
    /// Run the command.
    pub fn run(self) -> Result<(), CommandError> {
        let source = self.scene.source();
        let text = source.read()?;
        note_lesson_copy(&source, &text);
        let settings = self.settings.settings();
        let scene = text.parse(settings).map_err(LoadError::from)?;
        // Each question answered as the quiz answers it, so that a lesson whose quiz
        // cannot run is not said to be ok.
        let questions = scene.lesson.as_ref().map_or(&[][..], |l| &l.questions);
        let unanswered: Vec<String> = questions
            .iter()
            .filter_map(|q| super::quiz::answer(&text, settings, q).err())
            .map(|e| e.brief())
            .collect();
        let count = unanswered.len();
        print(&summary(&scene, (questions.len(), unanswered)))?;
        // Its quiz would refuse to start: the lesson is not fit to give.
        if count > 0 {
            return Err(CommandError::Unanswered {
                count,
                of: questions.len(),
            });
        }
        Ok(())
    }
}

/// The summary `check` prints: what the scene holds, then its warnings or `ok`; with
/// the count of the lesson's questions and why those the tracer cannot answer cannot be.
fn summary(scene: &Scene, (questions, unanswered): (usize, Vec<String>)) -> String {
    let mut kinds: Vec<(&str, usize)> = Vec::new();
    let kinds_of = scene.objects.iter().map(|o| o.shape.kind());
    for kind in kinds_of.chain(scene.meshes.iter().map(|_| "mesh")) {
        match kinds.iter_mut().find(|(k, _)| *k == kind) {
            Some((_, n)) => *n += 1,
            None => kinds.push((kind, 1)),
        }
    }
    let kinds: Vec<String> = kinds
        .iter()
        .map(|(k, n)| match (n, *k) {
            (1, _) => format!("1 {k}"),
            (_, "mesh") => format!("{n} meshes"),
            _ => format!("{n} {k}s"),
        })
        .collect();
    let mut out = String::new();
    if let Some(lesson) = &scene.lesson {
        out += &format!(
            "lesson     {}: {}\n",
            lesson.number,
            printable::line(&lesson.title)
        );
    }
    out += &format!(
        "image      {}x{}\nobjects    {}{}\nlights     {}\nmaterials  {}\nmax depth  {}\nshadows    {}\nepsilon    {:e}\n",
        scene.camera.width,
        scene.camera.height,
        scene.object_count(),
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
    let s = &scene.settings;
    if s.min_weight > 0.0 {
        out += &format!("min weight {}\n", s.min_weight);
    }
    let distributed: Vec<String> = scene
        .lights
        .iter()
        .filter_map(|l| {
            let n = l.samples;
            match l.shape {
                LightShape::Point => None,
                LightShape::Rect { .. } => Some(format!("{} rect, {n}x{n} rays", l.name)),
                LightShape::Sphere { .. } => Some(format!("{} sphere, {n}x{n} rays", l.name)),
            }
        })
        .collect();
    if !distributed.is_empty() {
        out += &format!("area       {}\n", printable::line(&distributed.join("; ")));
    }
    for mesh in &scene.meshes {
        let dropped = mesh.triangles - mesh.primitives.len();
        out += &format!(
            "mesh       {}: {} triangle{} from {}{}{}\n",
            printable::line(&mesh.name),
            mesh.triangles,
            if mesh.triangles == 1 { "" } else { "s" },
            printable::line(&mesh.file),
            if dropped > 0 {
                format!(", {dropped} of no area left out")
            } else {
                String::new()
            },
            if mesh.normals.is_some() {
                ", smooth"
            } else {
                ""
            }
        );
    }
    match s.antialias {
        Antialias::Single => {}
        Antialias::Grid { samples: n } => {
            out += &format!("antialias  grid, {n}x{n} rays a pixel\n")
        }
        Antialias::Adaptive {
            threshold,
            max_level,
        } => {
            out +=
                &format!("antialias  adaptive, threshold {threshold}, at most {max_level} cuts\n")
        }
    }
    if s.tone != Tone::default() {
        out += &format!("tone       {}, gamma {}\n", s.tone.map.name(), s.tone.gamma);
    }
    let mut warnings = scene.warnings();
    let (quoted, wrong) = crate::quiz::check_lesson(scene);
    warnings.extend(wrong.into_iter().map(|w| format!("quoted number: {w}")));
    if quoted > 0 {
        let numbers = if quoted == 1 { "number" } else { "numbers" };
        out += &format!("quoted     {quoted} {numbers} checked against the tracer\n");
    }
    if questions > 0 {
        let answered = questions - unanswered.len();
        out += &format!("questions  {answered} of {questions} answered by the tracer\n");
    }
    for fault in &unanswered {
        out += &format!("error: {}\n", printable::line(fault));
    }
    for w in &warnings {
        out += &format!("warning: {}\n", printable::line(w));
    }
    if warnings.is_empty() && unanswered.is_empty() {
        out += "ok\n";
    }
    out
}
