//! Anti-aliasing: a grid of primary rays, Whitted's adaptive subdivision, and the trees
//! of every ray of a pixel agreeing with the image.

use raytree::app::render::render;
use raytree::scene::{Antialias, Scene};
use raytree::trace::{NoRecord, trace_pixel};
use raytree::tree::{PixelRecording, Work};

/// A checker floor seen from above, squares of side 1 with edges on whole x and z, an
/// image of 8 × 8 pixels spanning x and z from −2 to 2: half a square a pixel.
fn checker(antialias: &str) -> Scene {
    let text = format!(
        r#"[camera]
        eye = [0.13, 4, 0.07]
        look_at = [0.13, 0, 0.07]
        up = [0, 0, -1]
        fov = 53.13010235415598
        width = 8
        height = 8
        [render]
        ambient = [1, 1, 1]
        {antialias}
        [[planes]]
        point = [0, 0, 0]
        normal = [0, 1, 0]
        material = {{ ambient = 1, diffuse = 0, specular = 0, checker = {{ colors = [[1, 1, 1], [0, 0, 0]], size = 1 }} }}
        "#
    );
    Scene::parse("checker.toml", &text).unwrap_or_else(|e| panic!("{e}"))
}

fn grey(scene: &Scene, x: u32, y: u32) -> f64 {
    trace_pixel(scene, x, y, &mut NoRecord).x
}

#[test]
fn a_grid_of_rays_gives_an_edge_pixel_a_colour_between_its_squares() {
    let single = checker("");
    let grid = checker("[render.antialias]\nmode = \"grid\"\nsamples = 4");
    let (mut between, mut edges) = (0, 0);
    for y in 0..8 {
        for x in 0..8 {
            let one = grey(&single, x, y);
            assert!(one == 0.0 || one == 1.0, "one ray sees one square");
            let many = grey(&grid, x, y);
            // The tree of each ray, and their mean, are the image's.
            let pixel = PixelRecording::of_pixel(&grid, x, y, Work::default());
            assert_eq!(pixel.samples.len(), 16);
            assert_eq!(pixel.color.x, many);
            let greys: Vec<f64> = pixel.samples.iter().map(|s| s.tree.root.color.x).collect();
            let mean = pixel
                .samples
                .iter()
                .map(|s| s.tree.sample.unwrap().place.weight * s.tree.root.color.x)
                .sum::<f64>();
            assert!((mean - many).abs() < 1e-12);
            if greys.iter().any(|&g| g != greys[0]) {
                edges += 1;
                assert!(many > 0.0 && many < 1.0, "{x},{y}: {many}");
                between += 1;
            } else {
                assert_eq!(many, greys[0]);
            }
        }
    }
    // The camera is off the grid lines, so every column and row of pixels holds an edge.
    assert!(edges >= 16 && between == edges, "{edges}");
}

#[test]
fn adaptive_subdivision_cuts_only_where_the_corners_differ() {
    let adaptive =
        checker("[render.antialias]\nmode = \"adaptive\"\nthreshold = 0.1\nmax_level = 3");
    let (mut whole, mut cut) = (0, 0);
    for y in 0..8 {
        for x in 0..8 {
            let pixel = PixelRecording::of_pixel(&adaptive, x, y, Work::default());
            let samples: Vec<_> = pixel
                .samples
                .iter()
                .map(|s| s.tree.sample.unwrap())
                .collect();
            let weights: f64 = samples.iter().map(|s| s.place.weight).sum();
            assert!(
                (weights - 1.0).abs() < 1e-12,
                "{x},{y}: weights sum to {weights}"
            );
            // The first four rays go through the pixel's corners.
            let corners: Vec<[f64; 2]> = samples[..4].iter().map(|s| s.place.position).collect();
            assert_eq!(corners, [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0]]);
            let greys: Vec<f64> = pixel.samples.iter().map(|s| s.tree.root.color.x).collect();
            if greys[..4].iter().all(|&g| g == greys[0]) {
                assert_eq!(samples.len(), 4, "{x},{y}: a uniform square stays whole");
                assert!(samples.iter().all(|s| s.place.weight == 0.25));
                whole += 1;
            } else {
                // Cut down to the finest level along the edge: more than one cut.
                assert!(samples.len() > 9, "{x},{y}: {}", samples.len());
                let colour = pixel.color.x;
                assert!(colour > 0.0 && colour < 1.0);
                cut += 1;
            }
            assert_eq!(grey(&adaptive, x, y), pixel.color.x);
        }
    }
    assert!(whole > 0 && cut > 0, "{whole} {cut}");
}

/// The renderer traces each pixel corner once for the pixels around it; the trees trace
/// a pixel's own corners again. Both must give the image's bytes, pixel for pixel.
#[test]
fn shared_corners_give_the_trees_colours() {
    for antialias in [
        "[render.antialias]\nmode = \"adaptive\"\nthreshold = 0.05\nmax_level = 2",
        "[render.antialias]\nmode = \"grid\"\nsamples = 3",
    ] {
        let scene = checker(antialias).resized(24, 20);
        let image = render(&scene, &|| {});
        for y in 0..20 {
            for x in 0..24 {
                let pixel = PixelRecording::of_pixel(&scene, x, y, Work::default());
                let at = ((y * 24 + x) * 3) as usize;
                assert_eq!(
                    scene.settings.tone.to_rgb8(pixel.color),
                    image.rgb[at..at + 3],
                    "{antialias}: {x},{y}"
                );
            }
        }
    }
}

#[test]
fn the_antialias_table_is_checked_and_each_mode_reads_its_own_keys() {
    let parse = |table: &str| {
        let text = format!(
            "[camera]\neye = [0, 0, 5]\nlook_at = [0, 0, 0]\n[render.antialias]\n{table}\n"
        );
        Scene::parse("aa.toml", &text).map_err(|e| e.to_string())
    };
    let refused = |table: &str, expected: &str| {
        let message = parse(table).unwrap_err();
        assert!(
            message.contains(expected) && message.contains("aa.toml:"),
            "{table}: {message}"
        );
    };
    refused("mode = \"grid\"\nsamples = 17", "16");
    refused("mode = \"adaptive\"\nmax_level = 5", "4");
    refused("mode = \"adaptive\"\nthreshold = 2", "from 0 to 1");
    refused("samples = 4", "mode");
    refused("mode = \"smooth\"", "grid");
    // A mode ignores the other modes' keys: switching is one change.
    let adaptive = "mode = \"adaptive\"\nthreshold = 0.2\nsamples = 3";
    assert_eq!(
        parse(adaptive).unwrap().settings.antialias,
        Antialias::Adaptive {
            threshold: 0.2,
            max_level: 2
        }
    );
    let none = "mode = \"none\"\nthreshold = 0.2\nsamples = 3";
    assert_eq!(parse(none).unwrap().settings.antialias, Antialias::Single);
}
