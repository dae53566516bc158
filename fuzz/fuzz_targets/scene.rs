//! The loader on arbitrary bytes, and every output of what loads: it must load or
//! refuse with a located error, never panic; a scene that loads is traced a little, and
//! its tree's text, DOT, JSON, SVG tree and SVG diagram must be well formed.
//! Run: `cargo fuzz run scene` (see docs/robustness.md).
#![no_main]

use libfuzzer_sys::fuzz_target;
use raytree::app::commands::to_json;
use raytree::app::svg::{diagram_svg, tree_svg};
use raytree::diagram::View;
use raytree::tree::{Recording, to_dot};
use raytree::{Scene, SceneError, to_text};

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let scene = match Scene::parse("fuzz.toml", &text) {
        Ok(scene) => scene,
        Err(SceneError::Invalid(at)) => {
            assert!(at.line >= 1 && at.line <= text.split('\n').count());
            assert!(!at.to_string().chars().any(|c| c.is_control() && c != '\n'));
            return;
        }
        Err(other) => panic!("scene text can only be invalid, not {other}"),
    };
    let small = scene.resized(4, 3);
    let recording = Recording::of_pixel(&small, 1, 1);
    let tree = &recording.tree;
    assert!(tree.root.color.is_finite());
    for (form, out) in [("text", to_text(tree)), ("dot", to_dot(tree))] {
        assert!(
            !out.chars().any(|c| c.is_control() && c != '\n'),
            "{form} holds a control character"
        );
    }
    dot_is_balanced(&to_dot(tree));
    let json = to_json(tree).expect("a tree serialises");
    assert!(!json.chars().any(|c| c.is_control() && c != '\n'));
    for svg in [tree_svg(tree), diagram_svg(&small, tree, View::Side)] {
        if let Err(e) = roxmltree::Document::parse(&svg) {
            panic!("the SVG is not XML: {e}\n{svg}");
        }
    }
});

/// Every line's quotes pair up (escaped ones aside) and the braces close.
fn dot_is_balanced(dot: &str) {
    let mut depth = 0i32;
    for line in dot.lines() {
        let mut quotes = 0;
        let mut escaped = false;
        for c in line.chars() {
            match c {
                '\\' if !escaped => {
                    escaped = true;
                    continue;
                }
                '"' if !escaped => quotes += 1,
                '{' if !escaped && quotes % 2 == 0 => depth += 1,
                '}' if !escaped && quotes % 2 == 0 => depth -= 1,
                _ => {}
            }
            escaped = false;
        }
        assert_eq!(quotes % 2, 0, "unbalanced quotes: {line}");
    }
    assert_eq!(depth, 0, "unbalanced braces:\n{dot}");
}
