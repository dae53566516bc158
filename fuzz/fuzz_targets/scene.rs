//! The scene loader on arbitrary bytes: it must load or refuse, never panic. A scene that
//! loads is traced a little too. Run: `cargo fuzz run scene` (see docs/robustness.md).
#![no_main]

use libfuzzer_sys::fuzz_target;
use raytree::{RayTree, Scene};

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    if let Ok(scene) = Scene::parse("fuzz.toml", &text) {
        let small = scene.resized(4, 3);
        let tree = RayTree::of_pixel(&small, 1, 1);
        assert!(tree.root.color.is_finite());
    }
});
