//! The renderer's hot path: it allocates nothing per ray, and the image it paints is the
//! image the tree recorder describes, byte for byte.

use raytree::app::output::OutputPath;
use raytree::app::render::{Rendered, render, write_png};
use raytree::app::source::SceneSource;
use raytree::scene::Scene;
use raytree::trace::{NoRecord, RayCounter, trace_pixel};
use raytree::tree::{PixelRecording, RayTree, Work};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

/// Counts the allocations of each thread (tests run side by side on several threads).
struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.with(|n| n.set(n.get() + 1));
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn scene(path: &str) -> Scene {
    SceneSource::File(path.into())
        .load()
        .unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn tracing_allocates_nothing_per_ray() {
    // Reflection, refraction, shadows and a checker; and a scene large enough for the BVH.
    let mut big = String::from(
        "[camera]\neye = [0, 3, 9]\nlook_at = [0, 0, 0]\nwidth = 64\nheight = 48\n[[lights]]\nposition = [3, 8, 4]\n",
    );
    for i in 0..30 {
        big += &format!(
            "[[spheres]]\ncenter = [{}, 0.5, {}]\nradius = 0.45\nmaterial = {{ reflection = 0.3, transmission = 0.3, ior = 1.3 }}\n",
            i % 6 - 3,
            i / 6 - 2
        );
    }
    let big = Scene::parse("big.toml", &big).unwrap();
    for scene in [scene("lessons/20-whitted.toml").resized(64, 48), big] {
        let mut counter = RayCounter::default();
        // A thread's hierarchy traversal stack is allocated on its first ray and kept.
        std::hint::black_box(trace_pixel(&scene, 32, 24, &mut NoRecord));
        let before = allocations();
        for y in 0..48 {
            for x in 0..64 {
                std::hint::black_box(trace_pixel(&scene, x, y, &mut counter));
                std::hint::black_box(trace_pixel(&scene, x, y, &mut NoRecord));
            }
        }
        let after = allocations();
        assert!(counter.total() > 2 * 64 * 48, "secondary rays were traced");
        assert_eq!(
            after - before,
            0,
            "allocations while tracing {} rays",
            counter.total()
        );
        // The counter works: building a tree allocates.
        std::hint::black_box(RayTree::of_pixel(&scene, 32, 24));
        assert!(allocations() > after);
    }
}

#[test]
fn the_renderers_png_is_the_tree_recorders_png() {
    let dir = tempfile::tempdir().unwrap();
    for path in [
        "lessons/15-ray-tree.toml",
        "lessons/20-whitted.toml",
        "benches/scenes/classic.toml",
    ] {
        let scene = scene(path).resized(80, 45);
        let fast = render(&scene, &|| {});
        // Every pixel again, through the tree recorder.
        let mut rgb = Vec::new();
        for y in 0..45 {
            for x in 0..80 {
                rgb.extend(
                    scene
                        .settings
                        .tone
                        .to_rgb8(PixelRecording::of_pixel(&scene, x, y, Work::default()).color),
                );
            }
        }
        let slow = Rendered {
            width: 80,
            height: 45,
            rgb,
            rays: fast.rays,
        };
        let output = |name: &str| OutputPath::new(&dir.path().join(name), "png").unwrap();
        let (a, b) = (output("fast.png"), output("slow.png"));
        write_png(&fast, &a).unwrap();
        write_png(&slow, &b).unwrap();
        assert_eq!(
            std::fs::read(a.path()).unwrap(),
            std::fs::read(b.path()).unwrap(),
            "{path}"
        );
    }
}
