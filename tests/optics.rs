//! Glass inside glass, Fresnel and pruning by weight, each on a scene written for it.

use glam::DVec3;
use raytree::geometry::Ray;
use raytree::scene::Scene;
use raytree::trace::{RayCounter, RayKind, trace_pixel};
use raytree::tree::{Outcome, RayNode, RayTree, Recording, node_summary};

fn scene(text: &str) -> Scene {
    Scene::parse("test.toml", text).unwrap_or_else(|e| panic!("{e}"))
}

const CAMERA: &str = "[camera]\neye = [0, 0, -4]\nlook_at = [0, 0, 0]\nwidth = 9\nheight = 9\n";

/// The refracted rays from the root down, the root first.
fn refracted_chain(tree: &RayTree) -> Vec<&RayNode> {
    let mut chain = vec![&tree.root];
    while let Some(next) = chain[chain.len() - 1].refracted.as_deref() {
        chain.push(next);
    }
    chain
}

/// The Ray Tracer Challenge's table: three overlapping glass spheres on the z axis, a
/// ray along it, six hits.
#[test]
fn indices_of_refraction_come_from_the_objects_the_ray_is_inside() {
    let s = scene(&format!(
        r#"{CAMERA}
        [render]
        max_depth = 8
        [[spheres]]
        name = "A"
        center = [0, 0, 0]
        radius = 2
        material = {{ transmission = 1, ior = 1.5 }}
        [[spheres]]
        name = "B"
        center = [0, 0, -0.25]
        radius = 1
        material = {{ transmission = 1, ior = 2.0 }}
        [[spheres]]
        name = "C"
        center = [0, 0, 0.25]
        radius = 1
        material = {{ transmission = 1, ior = 2.5 }}
        "#
    ));
    let ray = Ray::new(DVec3::new(0.0, 0.0, -4.0), DVec3::Z);
    let tree = Recording::of_ray(&s, &ray).tree;
    let hits: Vec<_> = refracted_chain(&tree)
        .iter()
        .filter_map(|node| {
            let r = node.refraction?;
            let name = |&o: &usize| tree.object_name(o).into_owned();
            let hit = tree.object_name(node.hit?.object).into_owned();
            Some((hit, r.n1, r.n2, node.inside.iter().map(name).collect()))
        })
        .collect();
    let expected: [(&str, f64, f64, &[&str]); 6] = [
        ("A", 1.0, 1.5, &[]),
        ("B", 1.5, 2.0, &["A"]),
        ("C", 2.0, 2.5, &["A", "B"]),
        ("B", 2.5, 2.5, &["A", "B", "C"]),
        ("C", 2.5, 1.5, &["A", "C"]),
        ("A", 1.5, 1.0, &["A"]),
    ];
    let expected: Vec<(String, f64, f64, Vec<String>)> = expected
        .iter()
        .map(|&(hit, n1, n2, inside)| {
            let inside = inside.iter().map(|s| s.to_string()).collect();
            (hit.to_string(), n1, n2, inside)
        })
        .collect();
    assert_eq!(hits, expected);
}

/// A hollow glass sphere (Whitted's): glass between two spheres of air, the inner one a
/// sphere of a material of index 1 that is transparent. The ray goes glass → air inside
/// → glass → out.
#[test]
fn a_hollow_sphere_is_glass_then_air_then_glass() {
    let s = scene(&format!(
        r#"{CAMERA}
        [render]
        max_depth = 8
        [materials.glass]
        transmission = 1
        ior = 1.5
        [materials.air]
        transmission = 1
        ior = 1
        [[spheres]]
        name = "shell"
        center = [0, 0, 0]
        radius = 1
        material = "glass"
        [[spheres]]
        name = "hollow"
        center = [0, 0, 0]
        radius = 0.9
        material = "air"
        "#
    ));
    let ray = Ray::new(DVec3::new(0.0, 0.1, -4.0), DVec3::Z);
    let tree = Recording::of_ray(&s, &ray).tree;
    let n: Vec<(f64, f64)> = refracted_chain(&tree)
        .iter()
        .filter_map(|node| node.refraction.map(|r| (r.n1, r.n2)))
        .collect();
    assert_eq!(n, [(1.0, 1.5), (1.5, 1.0), (1.0, 1.5), (1.5, 1.0)]);
}

/// A lone pane of glass is entered by its front and left by its back: a ray through it
/// from the front goes 1 → 1.5 and keeps going inside glass (a pane has no thickness).
#[test]
fn a_pane_is_entered_by_its_front_and_left_by_its_back() {
    let pane = |eye_z: f64| {
        scene(&format!(
            r#"[camera]
            eye = [0, 0, {eye_z}]
            look_at = [0, 0, 0]
            [[quads]]
            name = "pane"
            corner = [-1, -1, 0]
            edge_u = [2, 0, 0]
            edge_v = [0, 2, 0]
            material = {{ transmission = 1, ior = 1.5 }}
            "#
        ))
    };
    // The quad's normal is edge_u × edge_v = +z: its front faces +z.
    let front = pane(4.0);
    let from_front = Recording::of_ray(&front, &Ray::new(DVec3::Z * 4.0, -DVec3::Z)).tree;
    let r = from_front.root.refraction.unwrap();
    assert_eq!((r.n1, r.n2), (1.0, 1.5));
    let back = pane(-4.0);
    let from_back = Recording::of_ray(&back, &Ray::new(-DVec3::Z * 4.0, DVec3::Z)).tree;
    let r = from_back.root.refraction.unwrap();
    assert_eq!((r.n1, r.n2), (1.5, 1.0));
}

fn fresnel_sphere(reflection: f64) -> Scene {
    scene(&format!(
        r#"{CAMERA}
        [render]
        max_depth = 6
        [[spheres]]
        name = "ball"
        center = [0, 0, 0]
        radius = 1
        material = {{ transmission = 0.9, reflection = {reflection}, ior = 1.5, fresnel = true }}
        "#
    ))
}

#[test]
fn fresnel_gives_schlicks_reflectance_head_on_and_near_the_edge() {
    let s = fresnel_sphere(0.0);
    let head_on = Recording::of_ray(&s, &Ray::new(DVec3::new(0.0, 0.0, -4.0), DVec3::Z)).tree;
    let r = head_on.root.refraction.unwrap().reflectance.unwrap();
    assert!((r - 0.04).abs() < 1e-12, "{r}");
    let edge = Recording::of_ray(&s, &Ray::new(DVec3::new(0.0, 0.99, -4.0), DVec3::Z)).tree;
    let r = edge.root.refraction.unwrap().reflectance.unwrap();
    assert!((r - 0.48873).abs() < 1e-4, "{r}");
    // Without Fresnel the record says so.
    let plain = scene(&format!(
        "{CAMERA}[[spheres]]\nradius = 1\ncenter = [0, 0, 0]\nmaterial = {{ transmission = 1, ior = 1.5 }}\n"
    ));
    let tree = Recording::of_ray(&plain, &Ray::new(DVec3::new(0.0, 0.0, -4.0), DVec3::Z)).tree;
    assert_eq!(tree.root.refraction.unwrap().reflectance, None);
}

/// At every Fresnel hit the reflected ray takes kr + R kt and the refracted ray
/// (1 − R) kt: the two share the surface's light, and total internal reflection is R = 1.
#[test]
fn fresnel_divides_the_transmitted_light_between_the_two_rays() {
    let (kr, kt) = (0.05, 0.9);
    let s = fresnel_sphere(kr);
    let (mut checked, mut total_internal) = (0, 0);
    // Rays into a sphere leave it at the angle they entered, so never totally reflected;
    // a ray that starts inside, 45° off the normal, is (the book's case).
    let inside = Ray::new(DVec3::new(0.0, 0.0, 0.5f64.sqrt()), DVec3::Y);
    let trees = (0..81)
        .map(|i| RayTree::of_pixel(&s, i % 9, i / 9))
        .chain([Recording::of_ray(&s, &inside).tree]);
    for tree in trees {
        for node in tree.nodes() {
            let Some(r) = node.refraction else { continue };
            let reflectance = r.reflectance.unwrap();
            assert!((0.0..=1.0).contains(&reflectance));
            if r.total_internal_reflection {
                assert_eq!(reflectance, 1.0);
                assert!(node.refracted.is_none());
                total_internal += 1;
            }
            let reflected = node.reflected.as_ref().map_or(0.0, |c| c.weight);
            let refracted = node.refracted.as_ref().map_or(0.0, |c| c.weight);
            assert_eq!(reflected, kr + reflectance * kt);
            assert_eq!(refracted, (1.0 - reflectance) * kt);
            assert!((reflected + refracted - (kr + kt)).abs() < 1e-12);
            checked += 1;
        }
    }
    assert!(
        checked > 20 && total_internal > 0,
        "{checked} {total_internal}"
    );
}

fn mirror_pair(min_weight: f64) -> Scene {
    scene(&format!(
        r#"[camera]
        eye = [0, 0, 0]
        look_at = [0, 0, 1]
        width = 5
        height = 5
        [render]
        max_depth = 16
        min_weight = {min_weight}
        [[lights]]
        position = [0, 0.5, 0]
        [materials.mirror]
        reflection = 0.5
        [[planes]]
        name = "ahead"
        point = [0, 0, 1]
        normal = [0, 0, -1]
        material = "mirror"
        [[planes]]
        name = "behind"
        point = [0, 0, -1]
        normal = [0, 0, 1]
        material = "mirror"
        "#
    ))
}

/// Two facing mirrors at depth 16: halving at every bounce, the path weight is 0.5^k, so
/// min_weight = 0.001 stops the reflected ray of depth 11 (0.5^10 = 0.00098).
#[test]
fn pruning_by_weight_keeps_a_mirror_pairs_tree_small() {
    let full = RayTree::of_pixel(&mirror_pair(0.0), 2, 2);
    let pruned = RayTree::of_pixel(&mirror_pair(0.001), 2, 2);
    let deepest = |t: &RayTree| t.nodes().iter().map(|n| n.depth).max().unwrap();
    assert_eq!(deepest(&full), 17);
    assert_eq!(deepest(&pruned), 11);
    assert!(pruned.nodes().len() < full.nodes().len() * 2 / 3);
    let cut: Vec<_> = pruned
        .nodes()
        .into_iter()
        .filter(|n| n.outcome == Outcome::Pruned)
        .collect();
    assert_eq!(cut.len(), 1);
    let (node, weight) = (cut[0], 0.5f64.powi(10));
    assert_eq!(
        (node.kind, node.depth, node.origin),
        (RayKind::Reflected, 11, None)
    );
    assert_eq!(node.path_weight, weight);
    assert_eq!(
        node_summary(&pruned, node),
        "reflected d11 w0.5000: cut by weight (9.766e-4 < 0.001000)"
    );
    // The image's statistics count the rays the limit saved: one per pixel here.
    let mut counter = RayCounter::default();
    let s = mirror_pair(0.001);
    for (x, y) in [(0, 0), (2, 2), (4, 1)] {
        trace_pixel(&s, x, y, &mut counter);
    }
    assert_eq!(counter.pruned, 3);
    // Nothing is pruned without the limit, and the colours differ by at most what the
    // cut rays would have brought: a path weight below 0.001 of colours at most 1.
    let delta = (full.root.color - pruned.root.color).abs().max_element();
    assert!(delta > 0.0 && delta < 0.001 * 2.0, "{delta}");
}

/// A white sphere under two lights is brighter than 1 at its centre: clamped it turns
/// white, by its largest channel it keeps its colour; gamma brightens the middle.
#[test]
fn the_tone_setting_decides_the_images_bytes() {
    let text = r#"[camera]
        eye = [0, 0, -4]
        look_at = [0, 0, 0]
        width = 9
        height = 9
        [render]
        ambient = [0, 0, 0]
        [[lights]]
        position = [0, 0, -5]
        intensity = 3
        [[spheres]]
        center = [0, 0, 0]
        radius = 1
        material = { color = [1, 0.5, 0.25], ambient = 0, diffuse = 1, specular = 0 }
        "#;
    let centre = |settings: &[&str]| {
        let settings: Vec<_> = settings.iter().map(|s| s.parse().unwrap()).collect();
        let s = Scene::parse_with("tone.toml", text, &settings).unwrap_or_else(|e| panic!("{e}"));
        // The renderer's bytes for a pixel (tests/tracer.rs checks that they are).
        let bytes = s
            .settings
            .tone
            .to_rgb8(trace_pixel(&s, 4, 4, &mut RayCounter::default()));
        let traced = RayTree::of_pixel(&s, 4, 4).root.color;
        (bytes, traced)
    };
    let (clamped, traced) = centre(&[]);
    assert!(
        traced.x > 2.0 && traced.y > 1.0 && traced.z < 1.0,
        "{traced}"
    );
    assert_eq!(clamped[..2], [255, 255]);
    let (kept, same) = centre(&["render.tone=max-channel"]);
    assert_eq!(
        same, traced,
        "the tone changes the bytes, not the traced colour"
    );
    let expected = |c: f64| (c / traced.x * 255.0 + 0.5) as u8;
    assert_eq!(kept, [255, expected(traced.y), expected(traced.z)]);
    let (encoded, _) = centre(&["render.tone=max-channel", "render.gamma=2.2"]);
    assert!(encoded[1] > kept[1] && encoded[2] > kept[2], "{encoded:?}");
    let refused = Scene::parse_with("tone.toml", text, &["render.tone=soft".parse().unwrap()]);
    let message = refused.unwrap_err().to_string();
    assert!(
        message.contains("clamp") && message.contains("max-channel"),
        "{message}"
    );
}

/// A 2 × 2 square light 4 above the floor and a 2 × 2 opaque square halfway: a floor
/// point at x sees the light through the blocker's edge when 1 < |x| < 3 (the penumbra),
/// none of it nearer (the umbra), all of it farther.
#[test]
fn a_distributed_light_casts_a_penumbra() {
    let s = scene(
        r#"[camera]
        eye = [0, 1, 5]
        look_at = [0, 0, 0]
        [[lights]]
        name = "panel"
        position = [0, 4, 0]
        shape = "rect"
        edge_u = [2, 0, 0]
        edge_v = [0, 0, 2]
        samples = 4
        [[planes]]
        name = "floor"
        point = [0, 0, 0]
        normal = [0, 1, 0]
        [[quads]]
        name = "blocker"
        corner = [-1, 2, -1]
        edge_u = [2, 0, 0]
        edge_v = [0, 0, 2]
        "#,
    );
    let visibility = |x: f64| {
        let ray = Ray::new(DVec3::new(x, 1.0, 0.0), -DVec3::Y);
        let tree = Recording::of_ray(&s, &ray).tree;
        let term = tree.root.lighting[0];
        assert_eq!(term.samples, 16);
        assert_eq!(tree.root.shadows.len(), 16);
        // The light's visibility is the mean of its rays'.
        let mean = tree
            .root
            .shadows
            .iter()
            .map(RayNode::visibility)
            .sum::<f64>()
            / 16.0;
        assert_eq!(term.visibility, mean);
        let samples: Vec<_> = tree.root.shadows.iter().map(|s| s.sample).collect();
        assert_eq!(samples, (0..16).map(Some).collect::<Vec<_>>());
        term.visibility
    };
    for x in [0.0, 0.5, -0.9] {
        assert_eq!(visibility(x), 0.0, "umbra at {x}");
    }
    let band: Vec<f64> = [1.3, 1.7, 2.0, 2.3, 2.7]
        .iter()
        .map(|&x| visibility(x))
        .collect();
    assert!(
        band.iter().all(|&v| v > 0.0 && v < 1.0),
        "penumbra {band:?}"
    );
    assert!(
        band.windows(2).all(|w| w[0] <= w[1]),
        "brighter outwards {band:?}"
    );
    for x in [3.2, 5.0, -4.0] {
        assert_eq!(visibility(x), 1.0, "lit at {x}");
    }
    // The row that stands for the light's rays says what they found.
    let ray = Ray::new(DVec3::new(2.0, 1.0, 0.0), -DVec3::Y);
    let tree = Recording::of_ray(&s, &ray).tree;
    let summary = raytree::tree::light_group_summary(&tree, &tree.root, 0);
    let reach = tree
        .root
        .shadows
        .iter()
        .filter(|s| s.outcome != Outcome::Blocked)
        .count();
    assert!(reach > 0 && reach < 16);
    assert_eq!(
        summary,
        format!(
            "shadow d1 → panel: {reach} of 16 reach → visibility {}",
            raytree::tree::number(tree.root.lighting[0].visibility)
        )
    );
}

#[test]
fn a_lights_shape_and_its_keys_must_agree() {
    let light = |keys: &str| {
        let text = format!(
            "[camera]\neye = [0, 0, 5]\nlook_at = [0, 0, 0]\n\n[[lights]]\nposition = [0, 4, 0]\n{keys}\n"
        );
        Scene::parse("lights.toml", &text)
            .map(|_| ())
            .map_err(|e| e.to_string())
    };
    let refused = |keys: &str, expected: &str| {
        let message = light(keys).unwrap_err();
        assert!(message.contains(expected), "{keys}: {message}");
        // At the light's table, or at the value that is wrong.
        assert!(
            message.contains("lights.toml:5:1") || message.contains("lights.toml:7:9"),
            "located: {message}"
        );
    };
    refused(
        "shape = \"rect\"\nedge_u = [1, 0, 0]",
        "expected edge_v on a rect light",
    );
    refused("shape = \"sphere\"", "expected radius on a sphere light");
    refused("radius = 1", "expected no radius on a point light");
    refused("samples = 4", "expected samples = 1 on a point light");
    refused(
        "shape = \"rect\"\nedge_u = [1, 0, 0]\nedge_v = [2, 0, 0]",
        "not parallel",
    );
    refused("shape = \"tube\"", "point");
    let message = light("shape = \"rect\"\nedge_u = [1, 0, 0]\nedge_v = [0, 0, 1]\nsamples = 17")
        .unwrap_err();
    assert!(message.contains("16"), "{message}");
    assert_eq!(
        light("shape = \"sphere\"\nradius = 0.5\nsamples = 3"),
        Ok(())
    );
}
