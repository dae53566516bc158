//! The course: every lesson loads and renders, its probes are inside the image, and the
//! ray tree of every probe is a reviewed snapshot, the statement of what the lesson teaches.

use raytree::geometry::ShapeTest;
use raytree::lesson;
use raytree::scene::{Scene, ShadowPolicy};
use raytree::trace::{NoRecord, trace_pixel};
use raytree::tree::{Outcome, RayNode, RayTree, to_text};

fn lesson_scene(number: u32) -> Scene {
    let lesson = lesson::find(number).unwrap_or_else(|e| panic!("{e}"));
    lesson.scene().unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn the_lessons_are_numbered_like_their_files_from_one() {
    let lessons = lesson::all();
    let numbers: Vec<u32> = lessons.iter().map(|l| l.number).collect();
    assert_eq!(numbers, (1..=20).collect::<Vec<_>>());
    for l in lessons {
        let scene = l.scene().unwrap_or_else(|e| panic!("{e}"));
        let part = scene
            .lesson
            .unwrap_or_else(|| panic!("{} has no [lesson]", l.file_name));
        assert_eq!(part.number, l.number, "{}", l.file_name);
        assert!(
            !part.title.is_empty() && part.text.len() > 200,
            "{}",
            l.file_name
        );
        assert!(!part.probes.is_empty(), "{} has probes", l.file_name);
        // A probe or question outside the image would be left out.
        assert_eq!(part.left_out, Vec::<String>::new(), "{}", l.file_name);
        assert!((1..=6).contains(&part.exercises.len()), "{}", l.file_name);
    }
}

/// An exercise a question could not hold names the command that checks it: every
/// exercise says which `raytree` command (or inspector command) shows the answer.
#[test]
fn every_exercise_names_the_command_that_checks_it() {
    for l in lesson::all() {
        let scene = l.scene().unwrap();
        for exercise in &scene.lesson.unwrap().exercises {
            assert!(
                exercise.contains("raytree "),
                "{}: an exercise names no command: {exercise}",
                l.file_name
            );
        }
    }
}

#[test]
fn embedded_lessons_are_the_files_in_the_lessons_folder() {
    for l in lesson::all() {
        let on_disk = std::fs::read_to_string(l.name()).unwrap();
        assert_eq!(
            on_disk, l.text,
            "{} is embedded as it is on disk",
            l.file_name
        );
    }
}

#[test]
fn every_lesson_renders_its_objects_and_probes_them() {
    for l in lesson::all() {
        let scene = l.scene().unwrap();
        let tone = scene.settings.tone;
        let background = tone.to_rgb8(scene.settings.background);
        let small = scene.resized(40, 30);
        let objects = (0..40 * 30)
            .filter(|i| {
                tone.to_rgb8(trace_pixel(&small, i % 40, i / 40, &mut NoRecord)) != background
            })
            .count();
        assert!(
            objects > 40,
            "{}: the objects cover part of the image",
            l.file_name
        );
        // Every probe looks at something: its primary ray hits an object, or it is the
        // lesson's point to show a miss.
        let hits = scene.lesson.as_ref().unwrap().probes.iter().filter(|p| {
            RayTree::of_pixel(&scene, p.pixel.0, p.pixel.1)
                .root
                .hit
                .is_some()
        });
        assert!(
            hits.count() > 0,
            "{}: some probe hits an object",
            l.file_name
        );
    }
}

#[test]
fn an_unknown_lesson_lists_the_valid_ones() {
    let err = lesson::find(42).unwrap_err().to_string();
    assert_eq!(
        err,
        "there is no lesson 42; the lessons are 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20 (see `raytree lessons`)"
    );
}

#[test]
fn probe_trees() {
    for l in lesson::all() {
        let scene = l.scene().unwrap();
        for (i, probe) in scene.lesson.as_ref().unwrap().probes.iter().enumerate() {
            let tree = RayTree::of_pixel(&scene, probe.pixel.0, probe.pixel.1);
            let name = format!("lesson_{:02}_probe_{}", l.number, i + 1);
            insta::with_settings!({ description => raytree::quiz::plain(&probe.note).into_owned(), omit_expression => true }, {
                insta::assert_snapshot!(name, to_text(&tree));
            });
        }
    }
}

fn probe_tree(number: u32, probe: usize) -> RayTree {
    let scene = lesson_scene(number);
    let (x, y) = scene.lesson.as_ref().unwrap().probes[probe].pixel;
    RayTree::of_pixel(&scene, x, y)
}

fn sphere_discriminant(tree: &RayTree) -> f64 {
    match tree.root.tests[0].test {
        ShapeTest::Sphere(s) => s.discriminant,
        other => panic!("expected a sphere test, found {other:?}"),
    }
}

#[test]
fn lesson_2_probes_miss_graze_and_cut() {
    let miss = sphere_discriminant(&probe_tree(2, 0));
    let graze = sphere_discriminant(&probe_tree(2, 1));
    let cut = sphere_discriminant(&probe_tree(2, 3));
    assert!(miss < 0.0);
    assert!(cut > 0.0);
    assert!(
        graze > 0.0 && graze < 0.001 * cut,
        "the graze is near 0: {graze} vs {cut}"
    );
    assert_eq!(probe_tree(2, 0).root.outcome, Outcome::Miss);
    assert_eq!(probe_tree(2, 1).root.outcome, Outcome::Hit);
}

/// The first node, in trace order, that satisfies `f`.
fn find(tree: &RayTree, f: impl Fn(&RayNode) -> bool) -> Option<&RayNode> {
    tree.nodes().into_iter().find(|n| f(n))
}

/// The first ray, in trace order, that hits the prism's slope.
fn first_slope_hit(tree: &RayTree) -> &RayNode {
    find(tree, |n| {
        n.hit.is_some_and(|h| tree.object_name(h.object) == "slope")
    })
    .expect("the light reaches the slope")
}

#[test]
fn lesson_11_probe_is_totally_reflected() {
    let tree = probe_tree(11, 0);
    let slope = first_slope_hit(&tree);
    assert!(
        slope
            .refraction
            .is_some_and(|r| r.total_internal_reflection && r.sin2_t > 1.0)
    );
    assert!(slope.refracted.is_none(), "no refracted child under TIR");
    let reflected = slope.reflected.as_deref().unwrap();
    assert!(
        (reflected.weight - 0.95).abs() < 1e-12,
        "reflection 0.1 + transmission 0.85"
    );
    // One row higher the light gets out through the slope.
    let tree = probe_tree(11, 2);
    let slope = first_slope_hit(&tree);
    assert!(
        slope
            .refraction
            .is_some_and(|r| !r.total_internal_reflection && r.sin2_t < 1.0)
    );
    assert!(slope.refracted.is_some());
}

#[test]
fn lesson_14_probe_differs_between_attenuate_and_opaque() {
    let mut scene = lesson_scene(14);
    let (x, y) = scene.lesson.as_ref().unwrap().probes[0].pixel;
    assert_eq!(scene.settings.shadows, ShadowPolicy::Attenuate);
    let attenuated = RayTree::of_pixel(&scene, x, y);
    scene.settings.shadows = ShadowPolicy::Opaque;
    let opaque = RayTree::of_pixel(&scene, x, y);
    let shadow = |t: &RayTree| t.root.shadows[0].clone();
    assert_eq!(shadow(&attenuated).outcome, Outcome::Attenuated);
    assert_eq!(attenuated.root.lighting[0].visibility, 0.7);
    assert_eq!(shadow(&opaque).outcome, Outcome::Blocked);
    assert_eq!(opaque.root.lighting[0].visibility, 0.0);
    assert!(opaque.root.color.length() < attenuated.root.color.length());
}

#[test]
fn lesson_6_readme_pixel_has_one_clear_and_one_blocked_light() {
    let scene = lesson_scene(6);
    let tree = RayTree::of_pixel(&scene, 212, 87);
    let outcomes: Vec<Outcome> = tree.root.shadows.iter().map(|s| s.outcome).collect();
    assert_eq!(outcomes, [Outcome::Clear, Outcome::Blocked]);
    let blocker = tree.root.shadows[1].blockers[0];
    assert!(blocker.t > 0.0 && blocker.t < 1.0);
}

#[test]
fn lesson_9_probe_reaches_the_depth_limit() {
    let scene = lesson_scene(9);
    let lesson = scene.lesson.as_ref().unwrap();
    let cut = lesson.probes.iter().any(|p| {
        let tree = RayTree::of_pixel(&scene, p.pixel.0, p.pixel.1);
        find(&tree, |n| n.outcome == Outcome::Cut).is_some()
    });
    assert!(cut, "some probe of lesson 9 shows a ray cut by max depth");
}

#[test]
fn a_probe_outside_the_image_is_left_out_and_warned_of_where_it_is_written() {
    let l = lesson::find(6).unwrap();
    // Every `[212, 87]` (a probe and two questions), moved off the 400x300 image.
    let text = l.text.replace("[212, 87]", "[400, 87]");
    let scene = Scene::parse(&l.name(), &text).unwrap();
    let lesson = scene.lesson.as_ref().unwrap();
    let kept = lesson::find(6).unwrap().scene().unwrap().lesson.unwrap();
    assert_eq!(lesson.probes.len(), kept.probes.len() - 1);
    assert_eq!(lesson.questions.len(), kept.questions.len() - 2);
    assert!(lesson.probes.iter().all(|p| p.pixel != (400, 87)));
    // The others keep the numbers they have in the file, as check's messages give them.
    let probes: Vec<usize> = lesson.probes.iter().map(|p| p.number).collect();
    assert_eq!(probes, [2, 3, 4]);
    let questions: Vec<usize> = lesson.questions.iter().map(|q| q.number).collect();
    assert_eq!(questions, [2, 3]);
    let misquoted = Scene::parse(&l.name(), &text.replace("{0.1233|", "{0.9|")).unwrap();
    let (_, problems) = raytree::quiz::check_lesson(&misquoted);
    assert_eq!(problems.len(), 1, "{problems:?}");
    assert!(
        problems[0].starts_with("lesson 6, probe 3: "),
        "{problems:?}"
    );
    let line = text.lines().position(|l| l.contains("[400, 87]")).unwrap() + 1;
    let warnings = scene.warnings();
    assert_eq!(
        warnings[0],
        format!(
            "lessons/06-shadows.toml:{line}:13: probe pixel 400,87 is outside the 400x300 image: left out (a lesson's pixels are of the image it was written for: keep its camera.width and camera.height, and --width and --height draw another size with them)"
        )
    );
    let questions = warnings
        .iter()
        .filter(|w| w.contains(": question pixel 400,87 is outside"));
    assert_eq!(questions.count(), 2, "{warnings:?}");
    // A copy made 100 wide leaves every question out: a quiz says why it has none.
    let narrow = Scene::parse(&l.name(), &l.text.replace("width = 400", "width = 100")).unwrap();
    assert!(narrow.lesson.as_ref().unwrap().questions.is_empty());
    assert_eq!(
        narrow.no_questions(),
        "has no questions to ask: its 4 are of pixels outside the image, and left out (check says where)"
    );
}

/// Every question's answer, computed by the tracer (never written in the lesson file),
/// with the step it comes from: a change to the tracer that changes an answer shows here.
#[test]
fn question_answers() {
    for lesson in raytree::lesson::all() {
        let scene = lesson.scene().unwrap();
        let questions = &scene.lesson.as_ref().unwrap().questions;
        let mut out = String::new();
        for (i, q) in questions.iter().enumerate() {
            let changed = lesson.scene_with(&q.set).unwrap();
            let answer = raytree::quiz::answer(&changed, q).unwrap_or_else(|e| panic!("{e}"));
            let changes: Vec<&str> = q.set.iter().map(|s| s.text.as_str()).collect();
            out += &format!(
                "{}. pixel {},{} ray {} {}{}{}: {}\n",
                i + 1,
                q.pixel.0,
                q.pixel.1,
                q.ray,
                q.quantity.name(),
                q.object
                    .as_ref()
                    .map_or(String::new(), |o| format!(" of {o}")),
                if changes.is_empty() {
                    String::new()
                } else {
                    format!(" with --set {}", changes.join(" --set "))
                },
                answer.value
            );
            if let Some((step, text)) = &answer.step {
                out += &format!("   from step {step}: {text}\n");
            }
        }
        let name = format!("lesson_{:02}_questions", lesson.number);
        insta::with_settings!({ omit_expression => true }, {
            insta::assert_snapshot!(name, out);
        });
    }
}

#[test]
fn a_question_is_checked_where_it_is_written() {
    let lesson = |question: &str| {
        let text = format!(
            "[camera]\neye = [0, 0, 5]\nlook_at = [0, 0, 0]\nwidth = 20\nheight = 10\n[[lights]]\nname = \"sun\"\nposition = [0, 5, 0]\n[[spheres]]\nname = \"ball\"\ncenter = [0, 0, 0]\nradius = 1\n[lesson]\nnumber = 1\ntitle = \"t\"\ntext = \"x\"\n[[lesson.questions]]\nask = \"?\"\n{question}\n"
        );
        Scene::parse("q.toml", &text)
            .map(|_| ())
            .map_err(|e| e.to_string())
    };
    assert_eq!(lesson("pixel = [1, 1]\nquantity = \"t\""), Ok(()));
    let refused = |question: &str, line: u32, expected: &str| {
        let message = lesson(question).unwrap_err();
        assert!(message.contains(&format!("q.toml:{line}:")), "{message}");
        assert!(message.contains(expected), "{message}");
    };
    // The question's lines start at line 18 (`ask`).
    let cases = [
        (
            "pixel = [20, 1]\nquantity = \"colour\"",
            20,
            "expected a quantity, one of t, a, b",
        ),
        (
            "pixel = [1, 1]\nquantity = \"colour\"",
            20,
            "expected a quantity, one of t, a, b",
        ),
        (
            "pixel = [1, 1]\nray = \"primary.mirror\"\nquantity = \"t\"",
            20,
            "expected reflected, refracted or shadow[LIGHT]",
        ),
        (
            "pixel = [1, 1]\nray = \"primary.shadow[sun].reflected\"\nquantity = \"t\"",
            20,
            "only at the end",
        ),
        (
            "pixel = [1, 1]\nray = \"primary.shadow[moon]\"\nquantity = \"t\"",
            20,
            "a light of the scene, found \"moon\"",
        ),
        (
            "pixel = [1, 1]\nquantity = \"t\"\nobject = \"cube\"",
            21,
            "an object of the scene, found \"cube\"",
        ),
        (
            "pixel = [1, 1]\nquantity = \"t\"\nset = [\"radius\"]",
            21,
            "expected KEY=VALUE",
        ),
        (
            "pixel = [1, 1]\nquantity = \"t\"\nanswer = 4",
            21,
            "unknown field `answer`",
        ),
    ];
    for (question, line, expected) in cases {
        refused(question, line, expected);
    }
}

/// Every number a lesson quotes with a mark ({7.7660|discriminant}) is the tracer's, at
/// the digits written: a change to the tracer that changes one fails here, naming it.
#[test]
fn every_quoted_number_is_the_tracers() {
    let mut checked = 0;
    let mut wrong = Vec::new();
    for lesson in raytree::lesson::all() {
        let scene = lesson.scene().unwrap();
        let (n, problems) = raytree::quiz::check_lesson(&scene);
        checked += n;
        wrong.extend(problems);
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
    assert!(checked >= 30, "only {checked} quoted numbers are marked");
}
