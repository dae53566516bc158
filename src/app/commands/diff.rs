//! `raytree diff`: one pixel's tree in two scenes, or in one scene before and after
//! `--set` changes, side by side with the first difference marked.

use super::{
    CommandError, SizeArgs, checked_sample, parse_pixel, pixel_samples, print, warn_about_meshes,
};
use crate::app::source::{LoadError, SceneSource};
use crate::scene::Override;
use crate::tree::{TreeDiff, diff_recordings};
use std::path::PathBuf;

/// Compare one pixel's tree in two scenes, or in one scene with --set changes.
#[derive(clap::Args, Debug)]
pub struct Diff {
    /// The scene file (TOML), then the scene to compare it with (default: the first,
    /// with the --set changes). With --lesson, the one file given is compared with the
    /// lesson: `diff --lesson 6 homework.toml`.
    #[arg(value_name = "SCENE", num_args = 0..=2)]
    files: Vec<PathBuf>,
    /// Use lesson N as the first scene (see `raytree lessons`).
    #[arg(long, value_name = "N")]
    lesson: Option<u32>,
    /// The pixel, in full-resolution image coordinates (0,0 is the top left).
    #[arg(long, value_name = "X,Y", value_parser = parse_pixel, allow_hyphen_values = true)]
    pixel: (u32, u32),
    /// Change a value of the second scene, e.g. render.epsilon=0 or render.shadows=opaque.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    settings: Vec<Override>,
    /// With anti-aliasing, only this primary ray of the pixel (0 first); without it,
    /// every ray is compared with the same ray of the other scene.
    #[arg(long, value_name = "K")]
    sample: Option<usize>,
    #[command(flatten)]
    size: SizeArgs,
}

impl Diff {
    /// The first scene (a file or the lesson) and the second file, if one is given.
    fn scenes(&self) -> Result<(SceneSource, Option<PathBuf>), CommandError> {
        let usage = |what: &str| Err(CommandError::Usage(what.into()));
        match (self.lesson, self.files.as_slice()) {
            (Some(n), [] | [_]) => Ok((SceneSource::Lesson(n), self.files.first().cloned())),
            (Some(_), _) => usage(
                "with --lesson N, give one scene file at most: the one to compare with the lesson",
            ),
            (None, [first]) => Ok((SceneSource::File(first.clone()), None)),
            (None, [first, second]) => Ok((SceneSource::File(first.clone()), Some(second.clone()))),
            (None, []) => usage("diff needs a scene: a file, or --lesson N"),
            (None, _) => usage("diff compares two scenes: give two files at most"),
        }
    }

    /// Run the command.
    pub fn run(self) -> Result<(), CommandError> {
        let (a, other) = self.scenes()?;
        if other.is_none() && self.settings.is_empty() {
            return Err(CommandError::Usage(
                "diff needs a second scene or at least one --set KEY=VALUE to compare with".into(),
            ));
        }
        let b = other.map_or_else(|| a.clone(), SceneSource::File);
        // Labelled by the names their texts were read under (a built-in lesson's).
        let (text_a, text_b) = (a.read()?, b.read()?);
        let scene_a = self
            .size
            .apply(text_a.parse(&[]).map_err(LoadError::from)?)?;
        let scene_b = self
            .size
            .apply(text_b.parse(&self.settings).map_err(LoadError::from)?)?;
        let label_a = text_a.name.clone();
        let mut label_b = text_b.name.clone();
        for s in &self.settings {
            label_b += &format!(" --set {}", s.text);
        }
        // Each scene's warnings, named: the second's but for those of the first.
        warn_about_meshes(&scene_a, &[], Some(&label_a));
        warn_about_meshes(&scene_b, &scene_a.mesh_warnings(), Some(&label_b));
        let (a, b) = (
            pixel_samples(&scene_a, self.pixel)?.samples,
            pixel_samples(&scene_b, self.pixel)?.samples,
        );
        // Each primary ray against the same ray of the other: with anti-aliasing, a
        // difference may be in any of them.
        let count = a.len().min(b.len());
        let rays = match self.sample {
            Some(k) => vec![checked_sample(count, k, self.pixel)?],
            None => (0..count).collect(),
        };
        let diffs: Vec<TreeDiff> = rays
            .iter()
            .map(|&k| diff_recordings(&a[k], &label_a, &b[k], &label_b))
            .collect();
        let mut text = side_by_side(&diffs, &rays);
        if a.len() != b.len() {
            text += &format!(
                "\nA has {} primary rays at this pixel and B {}: the first {} are compared\n",
                a.len(),
                b.len(),
                count
            );
        }
        print(&text)
    }
}

/// The comparisons of a pixel's primary rays `rays` (their indices, from 0) under one
/// pair of labels: each ray whose trees differ in full, then those whose trees are the
/// same on one line.
fn side_by_side(diffs: &[TreeDiff], rays: &[usize]) -> String {
    let differing: Vec<&TreeDiff> = diffs.iter().filter(|d| d.first.is_some()).collect();
    let same: Vec<usize> = rays
        .iter()
        .zip(diffs)
        .filter(|(_, d)| d.first.is_none())
        .map(|(&k, _)| k)
        .collect();
    let Some(first) = differing.first().copied().or(diffs.first()) else {
        return String::new();
    };
    let mut text = first.text();
    for diff in differing.iter().skip(1) {
        text += "\n";
        text += &diff.unlabelled(usize::MAX);
    }
    if diffs.len() > 1 && !same.is_empty() {
        let listed: Vec<String> = same.iter().map(|k| (k + 1).to_string()).collect();
        text += &format!(
            "\nthe trees of its primary rays {} of {} are the same (--sample from 0)\n",
            listed.join(", "),
            rays.len()
        );
    }
    text
}
