//! Triangles in scene files: the tree's Möller–Trumbore numbers, the shading that follows
//! from the triangle's normal, the error for a triangle with no area, and the questions a
//! lesson may ask of a triangle test.

use raytree::geometry::{ShapeTest, TriangleMiss};
use raytree::quiz::{Value, answer};
use raytree::{RayTree, Scene};

/// A unit-ish triangle in the plane z = 0 facing a camera on the z axis 4 units away.
const SCENE: &str = r#"
[camera]
eye = [0, 0, 4]
look_at = [0, 0, 0]
width = 40
height = 30

[[lights]]
name = "lamp"
position = [0, 0, 8]

[[triangles]]
name = "tri"
a = [-1, -1, 0]
b = [1, -1, 0]
c = [0, 1, 0]
material = { color = [1, 1, 1], ambient = 0, diffuse = 1, specular = 0 }
"#;

fn scene(text: &str) -> Scene {
    Scene::parse("triangles.toml", text).unwrap_or_else(|e| panic!("{e}"))
}

fn triangle_test(tree: &RayTree) -> raytree::geometry::TriangleTest {
    match tree.root.tests[0].test {
        ShapeTest::Triangle(t) => t,
        other => panic!("expected a triangle test, found {other:?}"),
    }
}

#[test]
fn the_centre_ray_has_the_hand_computed_numbers() {
    // The ray through the image centre runs straight down −z from (0, 0, 4): with
    // e1 = (2, 0, 0), e2 = (1, 2, 0) and d = (0, 0, −1), det = e1·(d × e2) = 4; from
    // s = (1, 1, 4), u = s·(d × e2) / det = (2 − 1) / 4 = 0.25, v = d·(s × e1) / det = 0.5,
    // t = 4. The even-sized image has no centre pixel, so trace the ray itself.
    let scene = scene(SCENE);
    let ray = raytree::Ray::new(glam::DVec3::new(0.0, 0.0, 4.0), glam::DVec3::NEG_Z);
    let tree = raytree::Recording::of_ray(&scene, &ray).tree;
    let t = triangle_test(&tree);
    // The corners the numbers come from are in the tree, as the text shows them.
    let corners = [[-1.0, -1.0, 0.0], [1.0, -1.0, 0.0], [0.0, 1.0, 0.0]];
    assert_eq!(t.vertices, corners.map(glam::DVec3::from_array));
    let text = raytree::to_text(&tree);
    assert!(
        text.contains("a = (-1.000, -1.000, 0)  b = (1.000, -1.000, 0)  c = (0, 1.000, 0)"),
        "{text}"
    );
    assert_eq!(t.determinant, 4.0);
    assert_eq!((t.u, t.v, t.t), (Some(0.25), Some(0.5), Some(4.0)));
    let hit = tree.root.hit.expect("the centre ray hits the triangle");
    assert_eq!(hit.normal, glam::DVec3::Z);
    assert!(
        hit.entering,
        "the ray meets the front, where a, b, c run counter-clockwise"
    );
    // A lamp straight behind the eye: N·L = 1 and diffuse 1, so the colour is white.
    assert_eq!(tree.root.lighting[0].n_dot_l, 1.0);
    assert_eq!(tree.root.color, glam::DVec3::ONE);
}

#[test]
fn a_corner_pixel_misses_and_the_tree_says_which_test() {
    let scene = scene(SCENE);
    let tree = RayTree::of_pixel(&scene, 0, 0);
    let t = triangle_test(&tree);
    assert!(tree.root.hit.is_none());
    // The top-left corner is left of the edge from a to c (u < 0).
    assert_eq!(t.missed, Some(TriangleMiss::UOutside));
    assert!(t.u.unwrap() < 0.0 && t.v.is_none() && t.t.is_none());
    let text = raytree::to_text(&tree);
    assert!(text.contains("u outside [0, 1] → miss"), "{text}");
}

#[test]
fn a_triangle_with_no_area_is_refused_at_its_third_corner() {
    let text = SCENE.replace("c = [0, 1, 0]", "c = [3, -1, 0]");
    let err = Scene::parse("flat.toml", &text).unwrap_err().to_string();
    assert!(err.contains("flat.toml:16:5"), "{err}");
    assert!(
        err.contains("expected c off the line through a and b (the triangle would have no area)"),
        "{err}"
    );
}

#[test]
fn questions_ask_for_the_determinant_and_the_barycentric_weights() {
    let question = |quantity: &str| {
        format!(
            "{SCENE}\n[lesson]\nnumber = 1\ntitle = \"t\"\ntext = \"t\"\n\
             [[lesson.questions]]\nask = \"?\"\npixel = [20, 16]\nquantity = \"{quantity}\"\nobject = \"tri\"\n"
        )
    };
    let tree = RayTree::of_pixel(&scene(SCENE), 20, 16);
    let t = triangle_test(&tree);
    for (quantity, expected) in [
        ("determinant", t.determinant),
        ("u", t.u.unwrap()),
        ("v", t.v.unwrap()),
        ("t", t.t.unwrap()),
    ] {
        let scene = scene(&question(quantity));
        let lesson = scene.lesson.as_ref().unwrap();
        let got = answer(&scene, &lesson.questions[0]).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(got.value, Value::Number(expected), "{quantity}");
    }
}

#[test]
fn a_triangle_that_blocks_a_shadow_ray_says_so_after_its_t() {
    // A floor behind the triangle (z = -1) and the lamp between them and the camera
    // (z = 2): the floor points behind the triangle are in its shadow.
    let text = SCENE.replace("position = [0, 0, 8]", "position = [0, 0, 2]")
        + "[[planes]]\npoint = [0, 0, -1]\nnormal = [0, 0, 1]\n";
    let scene = scene(&text);
    let tree = (0..30)
        .flat_map(|y| (0..40).map(move |x| (x, y)))
        .map(|(x, y)| RayTree::of_pixel(&scene, x, y))
        .find(|t| {
            t.root
                .shadows
                .first()
                .is_some_and(|s| s.blockers.iter().any(|b| t.object_name(b.object) == "tri"))
        })
        .expect("a floor pixel in the triangle's shadow");
    let text = raytree::to_text(&tree);
    // Its line ends with the verdict, not with "blocks at" and nothing after.
    let line = text
        .lines()
        .find(|l| l.contains("t = e2·((o − a) × e1) / det = "))
        .expect("the triangle's t");
    assert!(line.ends_with(" → blocks"), "{line}");
}
