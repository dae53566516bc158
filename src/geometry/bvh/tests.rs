//! The hierarchy against testing everything, and its traversal against its definition.

use super::*;
use crate::geometry::{Ray, Shape, Span, Sphere};
use glam::DVec3;

fn spheres(n: usize) -> Vec<Shape> {
    let mut state: u64 = 12345;
    let mut next = move || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..n)
        .map(|_| {
            Shape::Sphere(Sphere {
                center: DVec3::new(next(), next(), next()) * 100.0 - 50.0,
                radius: next() * 2.0 + 0.1,
            })
        })
        .collect()
}

fn items(shapes: &[Shape]) -> Vec<(u32, Aabb)> {
    let boxes = shapes.iter().map(|s| s.bounds().unwrap());
    (0..).zip(boxes).collect()
}

fn build(shapes: &[Shape]) -> Bvh {
    Bvh::build(items(shapes))
}

#[test]
fn the_hierarchy_built_on_threads_is_the_one_built_on_one() {
    // Large enough for the top levels to be built on threads of their own and their
    // subtrees paired up one after another.
    let mut items = items(&spheres(20_000));
    let threads = Bvh::build(items.clone());
    let mut layout = Layout {
        nodes: Vec::new(),
        objects: Vec::new(),
    };
    let extent = Extent::of(&items);
    layout.split(&mut items, 0, &extent);
    let one = Bvh::from_top(Top::Subtree(layout), items.len());
    assert_eq!(threads, one);
    assert!(threads.depth() > 10);
}

/// The nearest hit over all shapes, the slow way.
fn brute_force(shapes: &[Shape], ray: &Ray) -> Option<(usize, f64)> {
    shapes
        .iter()
        .enumerate()
        .filter_map(|(i, s)| s.test(ray, Span::open(1e-9)).1.map(|t| (i, t)))
        .min_by(|a, b| a.1.total_cmp(&b.1))
}

#[test]
fn finds_the_same_nearest_hit_as_testing_everything() {
    // 20,000 objects: the top of the tree is built on two threads.
    let shapes = spheres(20_000);
    let bvh = build(&shapes);
    // The subtrees built apart are laid out as one: every object in one leaf.
    let mut objects = bvh.objects.clone();
    objects.sort_unstable();
    assert!(objects.iter().copied().eq(0..20_000));
    let mut tested_total = 0;
    for k in 0..200 {
        let angle = k as f64 * 0.37;
        let ray = Ray::new(
            DVec3::new(0.0, 0.0, -80.0),
            DVec3::new(angle.cos() * 0.4, angle.sin() * 0.4, 1.0),
        );
        let mut best: Option<(usize, f64)> = None;
        let mut tested = 0;
        bvh.traverse(&ray, 1e-9, f64::INFINITY, |i| {
            tested += 1;
            if let Some(t) = shapes[i].test(&ray, Span::open(1e-9)).1
                && best.is_none_or(|(_, b)| t < b)
            {
                best = Some((i, t));
            }
            Some(best.map_or(f64::INFINITY, |(_, t)| t))
        });
        assert_eq!(best, brute_force(&shapes, &ray), "ray {k}");
        tested_total += tested;
    }
    assert!(
        tested_total < 500 * 2000 / 20,
        "the hierarchy skips most objects: {tested_total}"
    );
}

/// What a traversal offers each object to.
type Visit<'a> = &'a mut dyn FnMut(usize) -> Option<f64>;

/// The traversal as the definition says it, by recursion: a box's objects, or its
/// two boxes tested and the nearer entered walked first, the farther then only if it
/// does not begin beyond the nearest hit found meanwhile, until `visit` stops it.
/// Returns the boxes tested.
fn by_recursion(bvh: &Bvh, ray: &Ray, (t_min, t_max): (f64, f64), visit: Visit) -> u32 {
    fn walk(
        bvh: &Bvh,
        link: Link,
        (origin, inverse, t_min): (DVec3, DVec3, f64),
        t_max: &mut f64,
        boxes: &mut u32,
        visit: Visit,
    ) -> bool {
        if link.count > 0 {
            let first = link.start as usize;
            for &object in &bvh.objects[first..first + link.count as usize] {
                match visit(object as usize) {
                    Some(t) => *t_max = t,
                    None => return false,
                }
            }
            return true;
        }
        let pair = &bvh.pairs[link.start as usize];
        *boxes += 2;
        let entries = pair.boxes.entries(origin, inverse, t_min, *t_max);
        let mut entered: Vec<(Link, f64)> = pair
            .children
            .iter()
            .zip(entries)
            .filter_map(|(&child, t)| Some((child, t?)))
            .collect();
        entered.sort_by(|a, b| a.1.total_cmp(&b.1));
        for (child, enters) in entered {
            if enters <= *t_max && !walk(bvh, child, (origin, inverse, t_min), t_max, boxes, visit)
            {
                return false;
            }
        }
        true
    }
    let inverse = traverse::slab_inverse(ray.direction);
    let Some((root, top)) = bvh.root else {
        return 1;
    };
    let [Some(_)] = root.entries(ray.origin, inverse, t_min, t_max) else {
        return 1;
    };
    let (mut boxes, mut t_max) = (1, t_max);
    walk(
        bvh,
        top,
        (ray.origin, inverse, t_min),
        &mut t_max,
        &mut boxes,
        visit,
    );
    boxes
}

#[test]
fn the_traversal_visits_what_the_recursive_definition_visits_in_its_order() {
    let shapes = spheres(20_000);
    let bvh = build(&shapes);
    for k in 0..400 {
        let angle = k as f64 * 0.37;
        // From outside the cloud of spheres, and (every other ray) from inside it,
        // where the ray starts in both boxes of a pair and enters them at one t.
        let origin = if k % 2 == 0 {
            DVec3::new(angle.sin() * 30.0, 0.0, -80.0)
        } else {
            DVec3::new(angle.sin(), angle.cos(), 0.0) * 5.0
        };
        let ray = Ray::new(
            origin,
            DVec3::new(angle.cos() * 0.4, angle.sin() * 0.4, 1.0),
        );
        // Nearest-hit rays, and rays stopped at their 3rd object (an opaque blocker).
        for stop_at in [None, Some(3)] {
            let run = |walker: &dyn Fn(Visit) -> u32| {
                let (mut order, mut best) = (Vec::new(), f64::INFINITY);
                let boxes = walker(&mut |i| {
                    order.push(i);
                    if stop_at == Some(order.len()) {
                        return None;
                    }
                    if let Some(t) = shapes[i].test(&ray, Span::open(1e-9)).1 {
                        best = best.min(t);
                    }
                    Some(best)
                });
                (boxes, order)
            };
            let fast = run(&|visit| bvh.traverse(&ray, 1e-9, f64::INFINITY, visit));
            let slow = run(&|visit| by_recursion(&bvh, &ray, (1e-9, f64::INFINITY), visit));
            assert_eq!(fast, slow, "ray {k}, stopping at {stop_at:?}");
            assert!(fast.0 > 1, "ray {k} enters the hierarchy");
        }
    }
}

#[test]
fn clustered_objects_make_a_tree_the_traversal_can_walk() {
    // Centres and radii shrinking as 2^-k pack ever smaller objects towards one point:
    // however the heuristic splits them, the depth stays bounded (SAH_LEVELS, then
    // halving) and a ray through all of them is walked without overflowing the stack.
    let shapes: Vec<Shape> = (0..400)
        .map(|k| {
            Shape::Sphere(Sphere {
                center: DVec3::new(0.5f64.powi(k), 0.0, 0.0),
                radius: 0.1 * 0.5f64.powi(k),
            })
        })
        .collect();
    let bvh = build(&shapes);
    let ray = Ray::new(DVec3::new(0.5, 0.0, 10.0), DVec3::new(-0.05, 0.0, -1.0));
    let mut visited = 0;
    bvh.traverse(&ray, 1e-9, f64::INFINITY, |_| {
        visited += 1;
        Some(f64::INFINITY)
    });
    assert!(visited > 0);
    assert!(bvh.depth() <= 48, "depth {}", bvh.depth());
}

#[test]
fn flat_shapes_have_boxes_and_planes_have_none() {
    let disc = Shape::Disc(crate::geometry::Disc {
        center: DVec3::ZERO,
        normal: DVec3::Y,
        radius: 2.0,
    });
    let b = disc.bounds().unwrap();
    assert!((b.max.x - 2.0).abs() < 1e-6 && b.max.y.abs() < 1e-6);
    let plane = Shape::Plane(crate::geometry::Plane {
        point: DVec3::ZERO,
        normal: DVec3::Y,
    });
    assert_eq!(plane.bounds(), None);
}
