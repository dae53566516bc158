//! The example docs/teaching.md points to: a teacher's own test that traces one pixel of
//! their own scene into a ray tree, checks what the lesson claims, and snapshots the tree.

use raytree::{Outcome, RayTree, Scene, to_text};

const SCENE: &str = r#"
[camera]
eye = [0, 1, 5]
look_at = [0, 0.5, 0]
width = 80
height = 60

[[lights]]
name = "lamp"
position = [0, 6, 0]

[[spheres]]
name = "roof"
center = [0, 3, 0]
radius = 0.5

[[planes]]
name = "floor"
point = [0, 0, 0]
normal = [0, 1, 0]
"#;

#[test]
fn the_floor_under_the_roof_is_in_shadow() {
    let scene = Scene::parse("my-lesson.toml", SCENE).expect("the scene is valid");
    // The floor point straight under the roof sphere and the lamp.
    let tree = RayTree::of_pixel(&scene, 40, 38);
    let hit = tree.root.hit.expect("the primary ray hits");
    assert_eq!(tree.object_name(hit.object), "floor");
    let shadow = &tree.root.shadows[0];
    assert_eq!(shadow.outcome, Outcome::Blocked);
    assert_eq!(tree.object_name(shadow.blockers[0].object), "roof");
    insta::assert_snapshot!(to_text(&tree));
}
