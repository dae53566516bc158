//! `--set KEY=VALUE` on arbitrary settings and scenes: the first lines of the input are
//! settings, the rest (after a line `---`) the scene. Reading a setting may refuse it; a
//! setting that reads is applied, and the changed scene loads or is refused with an error,
//! never a panic. Run: `cargo fuzz run overrides` (see docs/robustness.md).
#![no_main]

use libfuzzer_sys::fuzz_target;
use raytree::scene::Override;
use raytree::{RayTree, Scene};

fuzz_target!(|data: &[u8]| {
    let input = String::from_utf8_lossy(data);
    let (settings, scene) = input.split_once("\n---\n").unwrap_or((&input, ""));
    let settings: Vec<Override> = settings
        .lines()
        .filter_map(|line| line.parse::<Override>().ok())
        .collect();
    if let Ok(scene) = Scene::parse_with("fuzz.toml", scene, &settings) {
        let tree = RayTree::of_pixel(&scene.resized(3, 2), 1, 1);
        assert!(tree.root.color.is_finite());
    }
});
