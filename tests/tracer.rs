//! The tracer's optics on small scenes written for each case.

use glam::DVec3;
use raytree::app::render::render;
use raytree::app::source::SceneSource;
use raytree::geometry::Ray;
use raytree::scene::Scene;
use raytree::trace::{NoRecord, trace_pixel};
use raytree::tree::{Outcome, PixelRecording, RayNode, RayTree, Recording, Work};

fn scene(text: &str) -> Scene {
    Scene::parse("test.toml", text).unwrap_or_else(|e| panic!("{e}"))
}

/// A floor point under a light, and a blocker between them whose material is `blocker`.
fn shadow_scene(policy: &str, blocker: &str, blocker_y: f64) -> Scene {
    scene(&format!(
        r#"
        [camera]
        eye = [0, 0.001, 5]
        look_at = [0, 0, 0]
        width = 9
        height = 9
        [render]
        shadows = "{policy}"
        max_depth = 1
        [[lights]]
        position = [0, 4, 0]
        [materials.floor]
        color = [1, 1, 1]
        ambient = 0
        diffuse = 1
        specular = 0.5
        [[planes]]
        name = "floor"
        point = [0, 0, 0]
        normal = [0, 1, 0]
        material = "floor"
        [[spheres]]
        name = "blocker"
        center = [0, {blocker_y}, 0]
        radius = 0.5
        material = {blocker}
        "#
    ))
}

/// Trace a ray straight down onto the floor at the origin.
fn floor_tree(scene: &Scene) -> RayNode {
    let ray = Ray::new(DVec3::new(0.0, 1e-3, 0.3), DVec3::new(0.0, -1.0, -0.3));
    let tree = Recording::of_ray(scene, &ray).tree;
    assert_eq!(tree.object_name(tree.root.hit.unwrap().object), "floor");
    tree.root
}

#[test]
fn opaque_blocker_zeroes_diffuse_and_specular() {
    let root = floor_tree(&shadow_scene("attenuate", "{ transmission = 0 }", 2.0));
    let term = root.lighting[0];
    assert_eq!(term.visibility, 0.0);
    assert_eq!(term.diffuse, DVec3::ZERO);
    assert_eq!(term.specular, DVec3::ZERO);
    assert_eq!(root.shadows[0].outcome, Outcome::Blocked);
    let t = root.shadows[0].blockers[0].t;
    assert!(
        t > 0.0 && t < 1.0,
        "a blocker lies between point and light: t = {t}"
    );
}

#[test]
fn transmitting_blocker_scales_the_light_under_attenuate() {
    let clear = floor_tree(&shadow_scene("attenuate", "{ transmission = 0 }", 10.0));
    let glass = floor_tree(&shadow_scene("attenuate", "{ transmission = 0.6 }", 2.0));
    let (c, g) = (clear.lighting[0], glass.lighting[0]);
    assert_eq!(c.visibility, 1.0);
    assert_eq!(g.visibility, 0.6);
    assert!((g.diffuse - 0.6 * c.diffuse).length() < 1e-12);
    assert!((g.specular - 0.6 * c.specular).length() < 1e-12);
    assert_eq!(glass.shadows[0].outcome, Outcome::Attenuated);
}

#[test]
fn opaque_policy_cuts_light_behind_glass() {
    let root = floor_tree(&shadow_scene("opaque", "{ transmission = 0.6 }", 2.0));
    assert_eq!(root.lighting[0].visibility, 0.0);
}

#[test]
fn blocker_beyond_the_light_does_not_shadow() {
    // The sphere at y = 6 is past the light at y = 4: its roots have t > 1.
    let root = floor_tree(&shadow_scene("attenuate", "{ transmission = 0 }", 6.0));
    assert_eq!(root.lighting[0].visibility, 1.0);
    assert_eq!(root.shadows[0].outcome, Outcome::Clear);
    assert!(root.shadows[0].blockers.is_empty());
}

#[test]
fn shadows_off_casts_no_shadow_rays() {
    let root = floor_tree(&shadow_scene("off", "{ transmission = 0 }", 2.0));
    assert!(root.shadows.is_empty());
    assert_eq!(root.lighting[0].visibility, 1.0);
}

fn glass_scene(ior: f64, reflection: f64) -> Scene {
    scene(&format!(
        r#"
        [camera]
        eye = [0, 0, 5]
        look_at = [0, 0, 0]
        width = 8
        height = 8
        [render]
        max_depth = 5
        background = [0.2, 0.4, 0.6]
        [[spheres]]
        name = "glass"
        center = [0, 0, 0]
        radius = 1
        material = {{ transmission = 0.9, reflection = {reflection}, ior = {ior} }}
        "#
    ))
}

fn trace_ray(scene: &Scene, origin: DVec3, direction: DVec3) -> RayTree {
    Recording::of_ray(scene, &Ray::new(origin, direction)).tree
}

#[test]
fn ray_through_the_centre_is_not_bent() {
    let tree = trace_ray(&glass_scene(1.5, 0.0), DVec3::new(0.0, 0.0, 5.0), -DVec3::Z);
    let inside = tree.root.refracted.as_deref().unwrap();
    assert_eq!(inside.direction, Some(-DVec3::Z));
    let out = inside.refracted.as_deref().unwrap();
    assert_eq!(out.direction, Some(-DVec3::Z));
    let r = inside.refraction.unwrap();
    assert_eq!((r.n1, r.n2), (1.5, 1.0), "leaving swaps the indices");
    assert!(!inside.hit.unwrap().entering);
}

#[test]
fn snell_holds_entering_and_leaving_the_sphere() {
    let scene = glass_scene(1.5, 0.0);
    let tree = trace_ray(&scene, DVec3::new(0.0, 0.5, 5.0), -DVec3::Z);
    let hit = tree.root.hit.unwrap();
    let inside = tree.root.refracted.as_deref().unwrap();
    let d_in = inside.direction.unwrap();
    // sin θ = |d × n| for unit vectors; n1 sin θi = n2 sin θt.
    let sin_i = (-DVec3::Z).cross(hit.normal).length();
    let sin_t = d_in.cross(hit.normal).length();
    assert!((sin_i - 1.5 * sin_t).abs() < 1e-12);
    let exit = inside.hit.unwrap();
    let d_out = inside.refracted.as_deref().unwrap().direction.unwrap();
    let sin_i2 = d_in.cross(exit.normal).length();
    let sin_t2 = d_out.cross(exit.normal).length();
    assert!((1.5 * sin_i2 - sin_t2).abs() < 1e-12);
    // Through a sphere, the way out mirrors the way in: the exit angle equals the entry angle.
    assert!((sin_t2 - sin_i).abs() < 1e-12);
}

#[test]
fn total_internal_reflection_sends_the_transmitted_share_to_the_reflected_ray() {
    // Inside a sphere of ior 2.4, a ray meeting the surface at 60° cannot leave.
    let scene = glass_scene(2.4, 0.1);
    let dir = DVec3::new(60f64.to_radians().sin(), 0.0, 60f64.to_radians().cos());
    // Start inside, aimed at the surface point on the +z side at 60° from the normal.
    let target = DVec3::new(0.0, 0.0, 1.0);
    let tree = trace_ray(&scene, target - 0.5 * dir, dir);
    let root = &tree.root;
    assert!(!root.hit.unwrap().entering);
    let bend = root.refraction.unwrap();
    assert!(bend.total_internal_reflection && bend.sin2_t > 1.0);
    assert!(root.refracted.is_none(), "no refracted ray under TIR");
    let reflected = root.reflected.as_deref().unwrap();
    assert!((reflected.weight - (0.1 + 0.9)).abs() < 1e-12);
}

#[test]
fn depth_limit_cuts_rays_and_shows_them() {
    // Two facing mirrors: the ray would bounce for ever.
    let mirrors = scene(
        r#"
        [camera]
        eye = [0, 0, 0]
        look_at = [0, 0, -1]
        [render]
        max_depth = 5
        [[planes]]
        point = [0, 0, -1]
        normal = [0, 0, 1]
        material = { reflection = 0.5 }
        [[planes]]
        point = [0, 0, 1]
        normal = [0, 0, -1]
        material = { reflection = 0.5 }
        "#,
    );
    let tree = trace_ray(&mirrors, DVec3::ZERO, DVec3::new(0.1, 0.0, -1.0));
    let mut chain = vec![&tree.root];
    while let Some(next) = chain.last().unwrap().reflected.as_deref() {
        chain.push(next);
    }
    let depths: Vec<u32> = chain.iter().map(|n| n.depth).collect();
    assert_eq!(depths, [1, 2, 3, 4, 5, 6]);
    let cut = chain.last().unwrap();
    assert_eq!((cut.outcome, cut.origin), (Outcome::Cut, None));
    assert!(chain[..5].iter().all(|n| n.outcome == Outcome::Hit));
}

/// The example scenes (lesson files) of the repository.
fn lesson_scenes() -> Vec<(String, Scene)> {
    let mut paths: Vec<_> = std::fs::read_dir("lessons")
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    paths.sort();
    assert!(paths.len() >= 3);
    paths
        .iter()
        .map(|p| {
            (
                p.display().to_string(),
                SceneSource::File(p.clone())
                    .load()
                    .unwrap_or_else(|e| panic!("{e}")),
            )
        })
        .collect()
}

#[test]
fn tree_root_colour_is_the_rendered_colour() {
    let mut checked = 0;
    for (name, scene) in lesson_scenes() {
        let small = scene.resized(64, 48);
        let image = render(&small, &|| {});
        // Every 3rd pixel of every scene: over 1000 pixels in all.
        for i in (0..64 * 48).step_by(3) {
            let (x, y) = (i % 64, i / 64);
            // With anti-aliasing the pixel is its rays' weighted sum.
            let pixel = PixelRecording::of_pixel(&small, x, y, Work::default());
            let direct = trace_pixel(&small, x, y, &mut NoRecord);
            assert_eq!(pixel.color, direct, "{name} pixel {x},{y}");
            let at = (y * 64 + x) as usize * 3;
            assert_eq!(
                scene.settings.tone.to_rgb8(pixel.color),
                image.rgb[at..at + 3],
                "{name} pixel {x},{y}"
            );
            checked += 1;
        }
    }
    assert!(checked >= 1000);
}

#[test]
fn tree_survives_a_json_round_trip() {
    for (name, scene) in lesson_scenes() {
        let tree = RayTree::of_pixel(&scene, scene.camera.width / 2, scene.camera.height / 2);
        let json = serde_json::to_string(&tree).unwrap();
        let back: RayTree = serde_json::from_str(&json).unwrap();
        assert_eq!(back, tree, "{name}");
    }
}

#[test]
fn json_uses_plain_field_names() {
    // Whitted's scene: spheres, reflection and refraction.
    let (_, scene) = lesson_scenes()
        .into_iter()
        .find(|(name, _)| name.contains("20-whitted"))
        .unwrap();
    let tree = RayTree::of_pixel(&scene, scene.camera.width / 2, scene.camera.height / 2);
    let json: serde_json::Value = serde_json::to_value(&tree).unwrap();
    let root = &json["root"];
    for key in [
        "kind",
        "depth",
        "origin",
        "direction",
        "tests",
        "hit",
        "shadows",
        "reflected",
        "refracted",
        "color",
    ] {
        assert!(root.get(key).is_some(), "missing {key}");
    }
    let sphere_test = root["tests"]
        .as_array()
        .unwrap()
        .iter()
        .find(|t| t["test"]["shape"] == "sphere")
        .unwrap();
    for key in ["a", "b", "c", "discriminant", "roots"] {
        assert!(sphere_test["test"].get(key).is_some(), "missing {key}");
    }
}

#[test]
fn step_through_visits_every_ray_in_trace_order() {
    for (name, scene) in lesson_scenes() {
        let rec = raytree::tree::Recording::of_pixel(
            &scene,
            scene.camera.width / 2,
            scene.camera.height / 2,
        );
        let ids: Vec<usize> = rec.tree.nodes().iter().map(|n| n.id).collect();
        // Node ids are the pre-order positions, and each ray's first step comes in id order.
        assert_eq!(ids, (0..ids.len()).collect::<Vec<_>>(), "{name}");
        let mut first_seen = Vec::new();
        for step in &rec.steps {
            if !first_seen.contains(&step.node) {
                first_seen.push(step.node);
            }
        }
        assert_eq!(first_seen, ids, "{name}");
        // The last step makes the pixel: line 0, or with anti-aliasing line 1, the
        // weighted sum of the pixel's rays.
        let last = rec.steps.last().unwrap();
        let pixel_line = usize::from(rec.tree.sample.is_some());
        assert_eq!(
            (last.node, last.line),
            (0, pixel_line),
            "{name}: the last step is the pixel"
        );
    }
}

#[test]
fn the_color_plus_equals_step_belongs_to_the_ray_that_adds() {
    use raytree::tree::StepEvent;
    let mut adds = 0;
    for (name, scene) in lesson_scenes() {
        let rec = Recording::of_pixel(&scene, scene.camera.width / 2, scene.camera.height / 2);
        for step in &rec.steps {
            if let StepEvent::Accumulate(child) = step.event {
                let parent = rec.tree.node(step.node).unwrap();
                assert!(
                    parent.children().any(|c| c.id == child),
                    "{name}: [{}] adds [{child}], not its child",
                    parent.id
                );
                adds += 1;
            }
        }
    }
    assert!(adds > 5, "{adds} additions seen");
}

#[test]
fn each_lights_steps_follow_the_pseudo_code_down() {
    use raytree::tree::StepEvent;
    // 0-based lines of the pseudo-code: 12 `sRay = ray from point to the light` (13 for
    // a distributed light's), 14 the facing test, 15 how much light is blocked on sRay,
    // 16 the diffuse and specular terms.
    let mut lights = 0;
    for (name, scene) in lesson_scenes() {
        for (x, y) in [(0, 0), (200, 150), (100, 220), (300, 100)] {
            let steps = Recording::of_pixel(&scene, x, y).steps;
            for (k, step) in steps.iter().enumerate() {
                let StepEvent::LightRay(i) = step.event else {
                    continue;
                };
                lights += 1;
                // This light's steps: lines 12 to 16, up to the next light of the same ray
                // (the ambient term comes before the lights, reflection after them).
                let group: Vec<usize> = steps[k..]
                    .iter()
                    .take_while(|s| {
                        (12..=16).contains(&s.line)
                            && !(s.node == step.node
                                && matches!(s.event, StepEvent::LightRay(j) if j != i))
                    })
                    .map(|s| s.line)
                    .collect();
                assert!(
                    group.windows(2).all(|w| w[0] <= w[1]),
                    "{name} pixel {x},{y}: lines {group:?} go back"
                );
                assert!(
                    matches!(group[..2], [12 | 13, 14]),
                    "{name} pixel {x},{y}: {group:?}"
                );
                assert!(
                    group[2..].iter().all(|&l| l == 15 || l == 16),
                    "{name} pixel {x},{y}: {group:?}"
                );
            }
        }
    }
    assert!(lights > 50, "{lights} lights stepped through");
}

#[test]
fn large_scenes_go_through_the_hierarchy_and_trees_still_match_the_image() {
    let mut text = String::from(
        "[camera]\neye = [0, 3, 12]\nlook_at = [0, 0, 0]\nwidth = 48\nheight = 36\n[[lights]]\nposition = [5, 9, 5]\n[[planes]]\npoint = [0, 0, 0]\nnormal = [0, 1, 0]\nmaterial = { reflection = 0.3 }\n",
    );
    for i in 0..40 {
        let (x, z) = (f64::from(i % 8) - 3.5, f64::from(i / 8) - 2.0);
        text += &format!(
            "[[spheres]]\ncenter = [{x}, 0.4, {z}]\nradius = 0.4\nmaterial = {{ reflection = 0.2 }}\n"
        );
    }
    let scene = scene(&text);
    let image = render(&scene, &|| {});
    let mut tests = 0;
    for y in 0..36 {
        for x in 0..48 {
            let tree = RayTree::of_pixel(&scene, x, y);
            let at = (y * 48 + x) as usize * 3;
            assert_eq!(
                scene.settings.tone.to_rgb8(tree.root.color),
                image.rgb[at..at + 3],
                "pixel {x},{y}"
            );
            assert!(
                tree.root.boxes.is_some(),
                "41 objects: the hierarchy is used"
            );
            tests += tree.root.tests.len();
        }
    }
    // The plane is always tested; of the 40 spheres only those in boxes a ray enters.
    let per_ray = tests as f64 / (48.0 * 36.0);
    assert!(
        per_ray < 10.0,
        "{per_ray} object tests per primary ray, of 41 objects"
    );
}
