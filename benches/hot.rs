//! The hot functions, timed: `cargo bench`. Whole renders are timed by scripts/bench.sh.

use divan::{Bencher, black_box};
use glam::DVec3;
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
use raytree::app::preview;
use raytree::app::preview::ColorMode;
use raytree::app::source::SceneSource;
use raytree::app::tui::{App, Effect, PreviewJob, Progress};
use raytree::geometry::{Accel, Ray, Shape, Span, Sphere, Triangle};
use raytree::scene::{FaceIndex, Scene, face_lines};
use raytree::trace::{NoRecord, trace_pixel};
use raytree::tree::Recording;

fn main() {
    divan::main();
}

fn classic() -> Scene {
    SceneSource::File("benches/scenes/classic.toml".into())
        .load()
        .expect("the benchmark scene loads")
}

/// Two facing mirrors and a glass sphere between them, at max depth 10: the deepest tree.
fn mirrors() -> Scene {
    let mut scene = SceneSource::Lesson(15).load().expect("lesson 15 loads");
    scene.settings.max_depth = 10;
    scene
}

#[divan::bench]
fn sphere_test(bencher: Bencher) {
    let sphere = Sphere {
        center: DVec3::ZERO,
        radius: 1.0,
    };
    let ray = Ray::new(DVec3::new(0.0, 0.2, -5.0), DVec3::new(0.01, 0.0, 1.0));
    bencher.bench(|| sphere.test(black_box(&ray), Span::open(1e-6)));
}

#[divan::bench]
fn primary_ray_of_the_classic_scene(bencher: Bencher) {
    let scene = classic();
    // A pixel on the glass sphere: reflected, refracted and shadow rays below it.
    bencher.bench(|| trace_pixel(&scene, black_box(760), black_box(650), &mut NoRecord));
}

#[divan::bench]
fn tree_of_one_pixel_at_depth_10(bencher: Bencher) {
    let scene = mirrors();
    let (x, y) = scene.lesson.as_ref().unwrap().probes[0].pixel;
    bencher.bench(|| Recording::of_pixel(&scene, black_box(x), black_box(y)));
}

#[divan::bench]
fn preview_frame_200x200(bencher: Bencher) {
    let scene = SceneSource::Lesson(20).load().unwrap();
    bencher.bench(|| preview::trace_small(&scene, black_box(200), black_box(200)));
}

/// The inspector on lesson 20 at 160×50, its first tree and preview traced.
fn inspector_160x50() -> App {
    let source = SceneSource::Lesson(20);
    let scene = source.load().unwrap();
    let mut app = App::new(source, scene, None, ColorMode::TrueColor);
    app.resize(160, 50);
    app.work_here();
    app
}

/// The preview job the inspector on `source` asks for in a terminal of this size.
fn preview_job(source: SceneSource, width: u16, height: u16) -> PreviewJob {
    let scene = source.load().unwrap_or_else(|e| panic!("{e}"));
    let mut app = App::new(source, scene, None, ColorMode::TrueColor);
    app.resize(width, height);
    app.take_effects()
        .into_iter()
        .find_map(|e| match e {
            Effect::Preview(job) => Some(job),
            _ => None,
        })
        .expect("a preview is asked for")
}

#[divan::bench]
fn supersampled_preview_panel_160x50(bencher: Bencher) {
    // The preview job a 160×50 terminal asks for: the panel's size, 3×3 samples a pixel.
    let job = preview_job(SceneSource::Lesson(20), 160, 50);
    assert!(job.width >= 90, "the panel is {}×{}", job.width, job.height);
    bencher.bench(|| job.run(&Progress::default()));
}

/// The preview job a 120×40 terminal asks for, on a mesh: the scene file named by
/// RAYTREE_BENCH_MESH (scripts/bench.sh makes a terrain of a million triangles), or the
/// small terrain of the tests.
#[divan::bench]
fn mesh_preview_panel_120x40(bencher: Bencher) {
    let path = std::env::var("RAYTREE_BENCH_MESH").unwrap_or("tests/scenes/mesh.toml".into());
    let job = preview_job(SceneSource::File(path.into()), 120, 40);
    bencher.bench(|| job.run(&Progress::default()));
}

#[divan::bench]
fn key_to_redrawn_screen_160x50(bencher: Bencher) {
    // A key that picks the next pixel: its tree traced, the whole screen drawn.
    let mut app = inspector_160x50();
    let mut terminal = Terminal::new(TestBackend::new(160, 50)).unwrap();
    let mut right = true;
    bencher.bench_local(|| {
        let code = if right { KeyCode::Right } else { KeyCode::Left };
        right = !right;
        app.key(KeyEvent::new(code, KeyModifiers::NONE));
        app.work_here();
        terminal.draw(|frame| app.draw(frame)).unwrap();
    });
}

#[divan::bench]
fn first_inspector_frame_120x40(bencher: Bencher) {
    bencher.bench(|| {
        let source = SceneSource::Lesson(20);
        let scene = source.load().unwrap();
        let mut app = App::new(source, scene, None, ColorMode::TrueColor);
        app.resize(120, 40);
        // The tree and the preview, as the background's workers would trace them.
        app.work_here();
        let mut terminal = Terminal::new(TestBackend::new(120, 40)).unwrap();
        terminal.draw(|frame| app.draw(frame)).unwrap();
    });
}

#[divan::bench(args = [1_000, 10_000, 100_000])]
fn bvh_build(bencher: Bencher, n: usize) {
    let shapes: Vec<Shape> = (0..n)
        .map(|i| {
            let f = i as f64;
            Shape::Sphere(Sphere {
                center: DVec3::new(
                    (f * 0.618).fract() * 100.0,
                    (f * 0.414).fract() * 100.0,
                    (f * 0.732).fract() * 100.0,
                ),
                radius: 0.3,
            })
        })
        .collect();
    bencher.bench(|| Accel::build(black_box(&shapes).iter()));
}

/// The hierarchy over a terrain of `n` triangles, in rows as a mesh file gives them (the
/// million of scripts/gen-mesh.py's largest, without reading a file).
#[divan::bench(args = [100_000, 1_000_000], sample_count = 10)]
fn bvh_build_terrain(bencher: Bencher, n: usize) {
    let side = ((n / 2) as f64).sqrt() as usize;
    let vertex = |x: usize, z: usize| {
        let (u, v) = (x as f64 / side as f64, z as f64 / side as f64);
        DVec3::new(u, ((u * 9.0).sin() + (v * 7.0).cos()) * 0.1, v)
    };
    let shapes: Vec<Shape> = (0..side * side)
        .flat_map(|k| {
            let (x, z) = (k % side, k / side);
            let [a, b, c, d] =
                [(x, z), (x + 1, z), (x, z + 1), (x + 1, z + 1)].map(|(x, z)| vertex(x, z));
            [[a, b, c], [b, d, c]].map(|vertices| Shape::Triangle(Triangle { vertices }))
        })
        .collect();
    bencher.bench(|| Accel::build(black_box(&shapes).iter()));
}

/// The OBJ file named by RAYTREE_BENCH_OBJ (scripts/bench.sh makes a terrain of a million
/// triangles), or the small terrain of the tests, from memory.
fn bench_obj() -> Vec<u8> {
    let path = std::env::var("RAYTREE_BENCH_OBJ").unwrap_or("tests/scenes/terrain.obj".into());
    std::fs::read(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// The index the inspector makes of a mesh file the first time it looks a face line up.
#[divan::bench(sample_count = 10)]
fn face_index(bencher: Bencher) {
    let bytes = bench_obj();
    bencher.bench(|| FaceIndex::read(black_box(&bytes[..])).unwrap());
}

/// A tree's face lines looked up with the index (five triangles, spread over the file),
/// and read from the whole file.
#[divan::bench(args = ["index", "whole"])]
fn face_lines_of_five(bencher: Bencher, how: &str) {
    let bytes = bench_obj();
    let index = FaceIndex::read(&bytes[..]).unwrap();
    let wanted: Vec<u32> = (1..=5).map(|k| index.triangles() / 6 * k).collect();
    match how {
        "index" => bencher.bench(|| {
            index
                .face_lines(std::io::Cursor::new(&bytes), black_box(&wanted))
                .unwrap()
        }),
        _ => bencher.bench(|| face_lines(black_box(&bytes), black_box(&wanted))),
    }
}
