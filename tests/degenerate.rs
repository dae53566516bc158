//! Degenerate geometry has defined results: every colour is finite and every tree says
//! what happened.

use glam::DVec3;
use raytree::app::render::render;
use raytree::geometry::{Ray, ShapeTest, TriangleMiss};
use raytree::scene::Scene;
use raytree::tree::{Outcome, RayNode, RayTree, Recording};

fn scene(text: &str) -> Scene {
    Scene::parse("degenerate.toml", text).unwrap_or_else(|e| panic!("{e}"))
}

const CAMERA: &str = "[camera]\neye = [0, 1, 6]\nlook_at = [0, 0.5, 0]\nwidth = 32\nheight = 24\n";

/// Every number a tree holds is finite, in every node.
fn assert_finite(node: &RayNode) {
    let finite = |v: DVec3| v.is_finite();
    assert!(finite(node.color), "colour of [{}]", node.id);
    assert!(node.weight.is_finite());
    if let Some(hit) = &node.hit {
        assert!(
            hit.t.is_finite() && finite(hit.point) && finite(hit.normal),
            "hit of [{}]",
            node.id
        );
    }
    for term in &node.lighting {
        assert!(term.n_dot_l.is_finite() && term.visibility.is_finite());
        assert!(finite(term.diffuse) && finite(term.specular));
    }
    for child in node.children() {
        assert_finite(child);
    }
}

/// Render the scene and take every pixel's tree: all finite.
fn assert_defined(scene: &Scene) {
    let image = render(scene, &|| {});
    assert_eq!(
        image.rgb.len(),
        (scene.camera.width * scene.camera.height * 3) as usize
    );
    for y in 0..scene.camera.height {
        for x in 0..scene.camera.width {
            assert_finite(&RayTree::of_pixel(scene, x, y).root);
        }
    }
}

fn trace_one(scene: &Scene, origin: DVec3, direction: DVec3) -> RayTree {
    Recording::of_ray(scene, &Ray::new(origin, direction)).tree
}

#[test]
fn rays_parallel_to_flat_objects_miss_them() {
    let s = scene(&format!(
        "{CAMERA}[[planes]]\npoint = [0, 0, 0]\nnormal = [0, 1, 0]\n[[discs]]\ncenter = [0, 1, 0]\nnormal = [0, 1, 0]\nradius = 1\n[[quads]]\ncorner = [0, 2, 0]\nedge_u = [1, 0, 0]\nedge_v = [0, 0, 1]\n[[triangles]]\na = [0, 3, 0]\nb = [1, 3, 0]\nc = [0, 3, 1]\n"
    ));
    // Along x at the heights of the plane, the disc, the quad and the triangle: in their
    // planes.
    for y in [0.0, 1.0, 2.0, 3.0] {
        let tree = trace_one(&s, DVec3::new(-5.0, y, 0.5), DVec3::X);
        assert_eq!(tree.root.outcome, Outcome::Miss, "y = {y}");
        for test in &tree.root.tests {
            let plane = match test.test {
                ShapeTest::Plane(p) => p,
                ShapeTest::Disc(d) => d.plane,
                ShapeTest::Quad(q) => q.plane,
                ShapeTest::Triangle(t) => {
                    assert_eq!(
                        (t.determinant, t.missed),
                        (0.0, Some(TriangleMiss::Parallel))
                    );
                    continue;
                }
                ShapeTest::Sphere(_) => unreachable!(),
            };
            assert_eq!((plane.d_dot_n, plane.t), (0.0, None));
        }
    }
    assert_defined(&s);
}

#[test]
fn a_ray_starting_on_a_sphere_does_not_hit_it_again_going_out() {
    let s = scene(&format!(
        "{CAMERA}[[spheres]]\ncenter = [0, 0, 0]\nradius = 1\n"
    ));
    let on = DVec3::new(0.0, 0.0, 1.0);
    let out = trace_one(&s, on, DVec3::Z);
    assert_eq!(out.root.outcome, Outcome::Miss);
    let inward = trace_one(&s, on, -DVec3::Z);
    let hit = inward.root.hit.unwrap();
    assert!(
        (hit.t - 2.0).abs() < 1e-12 && !hit.entering,
        "the far side, from inside"
    );
}

#[test]
fn a_grazing_ray_gets_a_defined_answer() {
    let s = scene(&format!(
        "{CAMERA}[[spheres]]\ncenter = [0, 0, 0]\nradius = 1\n"
    ));
    // Tangent lines a rounding error either side of the sphere.
    for offset in [-1e-15, 0.0, 1e-15] {
        let tree = trace_one(&s, DVec3::new(0.0, 1.0 + offset, -5.0), DVec3::Z);
        let ShapeTest::Sphere(test) = tree.root.tests[0].test else {
            unreachable!()
        };
        assert!(
            test.discriminant.abs() < 1e-12,
            "discriminant {}",
            test.discriminant
        );
        match test.roots {
            Some([t0, t1]) => assert!(t0 <= t1 && (t0 - 5.0).abs() < 1e-6),
            None => assert_eq!(tree.root.outcome, Outcome::Miss),
        }
        assert_finite(&tree.root);
    }
}

#[test]
fn a_light_inside_a_sphere_is_shut_in() {
    let text = format!(
        "{CAMERA}[[lights]]\nposition = [0, 1, 0]\n[[spheres]]\nname = \"lamp shade\"\ncenter = [0, 1, 0]\nradius = 0.5\nmaterial = {{ transmission = 0.5 }}\n[[planes]]\nname = \"floor\"\npoint = [0, 0, 0]\nnormal = [0, 1, 0]\n"
    );
    let s = scene(&text);
    assert_eq!(
        s.warnings(),
        [
            "light light#1 is inside sphere lamp shade: shadow rays from outside it are attenuated, keeping 0.5 of the light"
        ]
    );
    // A floor point: its shadow ray passes the shade once (the light is inside it).
    let tree = trace_one(&s, DVec3::new(1.0, 2.0, 0.0), DVec3::new(0.0, -1.0, 0.0));
    assert_eq!(tree.object_name(tree.root.hit.unwrap().object), "floor");
    let shadow = &tree.root.shadows[0];
    assert_eq!(shadow.outcome, Outcome::Attenuated);
    assert_eq!(tree.root.lighting[0].visibility, 0.5);
    assert_defined(&s);
    // The warning says what the trees say, whatever the shade and the policy.
    let warning = |transmission: &str, policy: &str| {
        let text = text
            .replace(
                "transmission = 0.5",
                &format!("transmission = {transmission}"),
            )
            .replace(
                "[[lights]]",
                &format!("[render]\nshadows = \"{policy}\"\n[[lights]]"),
            );
        let s = scene(&text);
        let tree = trace_one(&s, DVec3::new(1.0, 2.0, 0.0), DVec3::new(0.0, -1.0, 0.0));
        let outcome = tree.root.shadows.first().map(|r| r.outcome);
        (s.warnings().join(""), outcome)
    };
    let (w, outcome) = warning("0", "attenuate");
    assert!(
        w.contains("which transmits nothing: every shadow ray from outside it is blocked"),
        "{w}"
    );
    assert_eq!(outcome, Some(Outcome::Blocked));
    let (w, outcome) = warning("0.9", "opaque");
    assert!(
        w.contains("under opaque shadows every shadow ray from outside it is blocked"),
        "{w}"
    );
    assert_eq!(outcome, Some(Outcome::Blocked));
    let (w, outcome) = warning("1", "attenuate");
    assert!(
        w.contains("which lets all light through: shadow rays from outside it pass it unchanged"),
        "{w}"
    );
    assert_eq!(outcome, Some(Outcome::Clear));
    let (w, outcome) = warning("0.9", "off");
    assert!(w.contains("shadows are off"), "{w}");
    assert_eq!(outcome, None);
}

#[test]
fn a_blocker_that_lets_all_light_through_leaves_the_shadow_ray_clear() {
    let s = scene(&format!(
        "{CAMERA}[[lights]]\nposition = [0, 4, 0]\n[[spheres]]\nname = \"air\"\ncenter = [0, 2, 0]\nradius = 0.5\nmaterial = {{ transmission = 1 }}\n[[planes]]\nname = \"floor\"\npoint = [0, 0, 0]\nnormal = [0, 1, 0]\n"
    ));
    let tree = trace_one(&s, DVec3::new(0.0, 1.0, 0.1), DVec3::new(0.0, -1.0, -0.1));
    let shadow = &tree.root.shadows[0];
    assert_eq!(shadow.blockers.len(), 1);
    assert_eq!(shadow.blockers[0].transmission, 1.0);
    assert_eq!(shadow.outcome, Outcome::Clear);
    assert_eq!(tree.root.lighting[0].visibility, 1.0);
    let text = raytree::to_text(&tree);
    assert!(
        text.contains("[1] shadow d1 → light#1: clear through air t="),
        "{text}"
    );
}

#[test]
fn a_ray_that_touches_a_sphere_meets_its_outside() {
    let s = scene(&format!(
        "{CAMERA}[[spheres]]\nname = \"ball\"\ncenter = [0, 0, 0]\nradius = 1\n"
    ));
    // a = 1, b = −10, c = 25: the discriminant is exactly 0 at (0, 1, 0).
    let tree = trace_one(&s, DVec3::new(0.0, 1.0, -5.0), DVec3::Z);
    let ShapeTest::Sphere(test) = tree.root.tests[0].test else {
        unreachable!()
    };
    assert_eq!(test.discriminant, 0.0);
    let hit = tree.root.hit.unwrap();
    assert!(hit.entering, "it never went in");
    assert_eq!(hit.normal, DVec3::Y, "the outward normal");
    let text = raytree::to_text(&tree);
    assert!(
        text.contains("nearest: ball at t = 5.000, touching (tangent"),
        "{text}"
    );
}

#[test]
fn a_camera_inside_a_glass_sphere_sees_out_through_it() {
    let s = scene(
        "[camera]\neye = [0, 0, 0]\nlook_at = [0, 0, -1]\nwidth = 24\nheight = 16\n[render]\nbackground = [0.2, 0.3, 0.4]\n[[spheres]]\ncenter = [0, 0, 0]\nradius = 2\nmaterial = { transmission = 0.9, ior = 1.5 }\n",
    );
    let tree = RayTree::of_pixel(&s, 12, 8);
    let hit = tree.root.hit.unwrap();
    assert!(!hit.entering, "the primary ray leaves the sphere");
    let bend = tree.root.refraction.unwrap();
    assert_eq!((bend.n1, bend.n2), (1.5, 1.0));
    assert_eq!(
        tree.root.refracted.as_deref().unwrap().outcome,
        Outcome::Miss
    );
    assert_defined(&s);
}

#[test]
fn coincident_objects_keep_the_first_and_show_both() {
    let s = scene(&format!(
        "{CAMERA}[[lights]]\nposition = [2, 5, 5]\n[[spheres]]\nname = \"first\"\ncenter = [0, 0.5, 0]\nradius = 1\n[[spheres]]\nname = \"twin\"\ncenter = [0, 0.5, 0]\nradius = 1\n"
    ));
    let tree = RayTree::of_pixel(&s, 16, 12);
    assert_eq!(tree.root.tests.len(), 2);
    assert_eq!(tree.object_name(tree.root.hit.unwrap().object), "first");
    let ts: Vec<f64> = tree
        .root
        .tests
        .iter()
        .map(|t| match t.test {
            ShapeTest::Sphere(s) => s.t().unwrap(),
            _ => unreachable!(),
        })
        .collect();
    assert_eq!(ts[0], ts[1]);
    assert_defined(&s);
}

#[test]
fn empty_scenes_are_background_or_ambient() {
    let nothing = scene(&format!("{CAMERA}[render]\nbackground = [0.1, 0.2, 0.3]\n"));
    assert!(nothing.warnings().iter().any(|w| w.contains("no objects")));
    let image = render(&nothing, &|| {});
    assert!(image.rgb.chunks(3).all(|p| p == [26, 51, 77]));
    let dark = scene(&format!(
        "{CAMERA}[render]\nambient = [0.5, 0.5, 0.5]\n[[spheres]]\ncenter = [0, 0.5, 0]\nradius = 1\nmaterial = {{ color = [1, 0, 0] }}\n"
    ));
    assert_eq!(
        dark.warnings(),
        ["the scene has no lights: surfaces get only ambient light"]
    );
    let bytes = scene(&format!(
        "{CAMERA}[[spheres]]\ncenter = [0, 0.5, 0]\nradius = 1\nmaterial = {{ color = [255, 0, 0] }}\n"
    ));
    assert!(
        bytes
            .warnings()
            .iter()
            .any(|w| w.contains("colour [255, 0, 0] has a channel above 1")),
        "{:?}",
        bytes.warnings()
    );
    let checker = scene(&format!(
        "{CAMERA}[[spheres]]\ncenter = [0, 0.5, 0]\nradius = 1\nmaterial = {{ checker = {{ colors = [[1, 1, 1], [0, 128, 0]], size = 1 }} }}\n"
    ));
    assert!(
        checker
            .warnings()
            .iter()
            .any(|w| w.contains("colour [0, 128, 0] has a channel above 1")),
        "{:?}",
        checker.warnings()
    );
    let tree = RayTree::of_pixel(&dark, 16, 12);
    assert_eq!(tree.root.color, DVec3::new(0.5, 0.0, 0.0), "ambient only");
    assert_defined(&dark);
}

#[test]
fn a_name_given_twice_is_warned_of() {
    let ball =
        |x: f64| format!("[[spheres]]\nname = \"orange\"\ncenter = [{x}, 0, 0]\nradius = 0.5\n");
    let light = "[[lights]]\nname = \"sun\"\nposition = [0, 5, 5]\n";
    let twice = scene(&format!(
        "{CAMERA}{light}{light}{}{}",
        ball(-1.0),
        ball(1.0)
    ));
    assert_eq!(
        twice.warnings(),
        [
            // In the order of the file: the lights come first in it.
            "degenerate.toml:10:8: 2 lights are named sun: a tree naming sun may mean any of them; give each a name of its own",
            "degenerate.toml:17:8: 2 objects are named orange: a tree naming orange may mean any of them; give each a name of its own"
        ]
    );
    // A name the scene gives an unnamed object, written for another.
    let unnamed = "[[spheres]]\ncenter = [0, 0, 0]\nradius = 0.5\n";
    let clash = scene(&format!(
        "{CAMERA}{light}{unnamed}{}",
        ball(1.0).replace("orange", "sphere#1")
    ));
    assert_eq!(
        clash.warnings(),
        [
            "degenerate.toml:13:8: 2 objects are named sphere#1 (one not named: the scene names it so): a tree naming sphere#1 may mean any of them; give each a name of its own"
        ]
    );
    let once = scene(&format!("{CAMERA}{light}{}", ball(0.0)));
    assert!(once.warnings().is_empty(), "{:?}", once.warnings());
}

/// Pixels of a lit sphere whose shadow ray to the light is blocked by the sphere itself.
fn self_shadowed(epsilon: f64) -> usize {
    let s = scene(&format!(
        "[camera]\neye = [0, 0, 5]\nlook_at = [0, 0, 0]\nwidth = 64\nheight = 64\n[render]\nepsilon = {epsilon:e}\n[[lights]]\nposition = [0, 0, 10]\n[[spheres]]\nname = \"ball\"\ncenter = [0, 0, 0]\nradius = 1.3\n"
    ));
    let mut count = 0;
    for y in 0..64 {
        for x in 0..64 {
            let tree = RayTree::of_pixel(&s, x, y);
            // The light is behind the camera: every visible point of the ball faces it.
            if let Some(shadow) = tree.root.shadows.first() {
                count += usize::from(shadow.outcome == Outcome::Blocked);
            }
        }
    }
    count
}

#[test]
fn no_shadow_acne_at_the_default_epsilon_but_acne_at_zero() {
    assert_eq!(self_shadowed(1e-6), 0, "no speckles at the default epsilon");
    let acne = self_shadowed(0.0);
    assert!(
        acne > 50,
        "at epsilon 0 rounding makes points shadow themselves: {acne} pixels"
    );
}

#[test]
fn a_tree_that_would_grow_without_bound_is_capped_and_marked() {
    // Glass spheres inside a mirror sphere, at the deepest max depth: every glass hit
    // spawns two rays and nothing escapes, so the full tree would have ~2^16 rays.
    let s = scene(
        "[camera]\neye = [0, 0, 0]\nlook_at = [0, 0, -1]\nwidth = 8\nheight = 6\n[render]\nmax_depth = 16\n[materials.glass]\nreflection = 0.4\ntransmission = 0.6\nior = 1.0\n[[spheres]]\ncenter = [0, 0, 0]\nradius = 3\nmaterial = \"glass\"\n[[spheres]]\ncenter = [0, 0, 0]\nradius = 6\nmaterial = \"glass\"\n[[spheres]]\ncenter = [0, 0, 0]\nradius = 10\nmaterial = { reflection = 1.0 }\n",
    );
    let tree = RayTree::of_pixel(&s, 4, 3);
    assert!(tree.truncated);
    assert_eq!(tree.nodes().len(), raytree::tree::MAX_NODES);
    // The colour is still the renderer's: the tracer went on, only the tree stopped growing.
    let direct = raytree::trace::trace_pixel(&s, 4, 3, &mut raytree::trace::NoRecord);
    assert_eq!(tree.root.color, direct);
    assert!(raytree::tree::to_text(&tree).contains("(truncated: a tree keeps at most 20000 rays"));
}

#[test]
fn a_ray_through_thousands_of_overlapping_objects_keeps_a_bounded_record() {
    // 20,000 copies of one mirror sphere around the camera: every ray tests them all.
    let mut text = String::from("spheres = [\n");
    for _ in 0..20_000 {
        text += "{ center = [0, 0, 0], radius = 5, material = \"m\" },\n";
    }
    text += "]\n[camera]\neye = [0, 0, 0]\nlook_at = [0, 0, -1]\nwidth = 4\nheight = 4\n";
    text += "[render]\nmax_depth = 16\n[materials.m]\nreflection = 0.9\n";
    let s = scene(&text);
    let tree = RayTree::of_pixel(&s, 2, 2);
    let tests: usize = tree.nodes().iter().map(|n| n.tests.len()).sum();
    assert_eq!(tests, raytree::tree::MAX_TESTS);
    assert!(tree.truncated);
}

#[test]
fn a_list_longer_than_its_value_is_refused_not_cut() {
    // `[f64; 3]` as serde reads it would take the first three and pass over the rest.
    let cases = [
        (
            "[camera]\neye = [0, 1, 6, 1]\nlook_at = [0, 0, 0]\n",
            "2:7: expected an array of length 3, found 4 values",
        ),
        (
            "[camera]\neye = [0, 1, 6]\nlook_at = [0, 0, 0]\nup = [0, 1, 0, 0]\n",
            "4:6: expected an array of length 3, found 4 values",
        ),
        (
            &format!("{CAMERA}[materials.red]\ncolor = [1, 0, 0, 1]\n"),
            "7:9: expected an array of length 3, found 4 values",
        ),
        (
            &format!(
                "{CAMERA}[materials.floor]\nchecker = {{ colors = [[1, 1, 1], [0, 0, 0], [1, 0, 0]], size = 1 }}\n"
            ),
            "7:22: expected an array of length 2, found 3 values",
        ),
        (
            &format!(
                "{CAMERA}[lesson]\nnumber = 30\ntitle = \"t\"\ntext = \"x\"\nprobes = [{{ pixel = [1, 2, 3], note = \"n\" }}]\n"
            ),
            "10:21: expected an array of length 2, found 3 values",
        ),
    ];
    for (text, said) in cases {
        let error = Scene::parse("long.toml", text).unwrap_err().brief();
        assert_eq!(error, format!("long.toml:{said}"), "{text}");
    }
}
