//! Hostile scene text never panics the loader: it loads, or it fails with a location
//! inside the text. Mutated lesson files that still load render finite colours.

use proptest::prelude::*;
use raytree::lesson;
use raytree::scene::{Scene, SceneError};
use raytree::tree::RayTree;

/// Parse and check the answer's shape: a scene, or an error that points into the text.
fn parse(text: &str) -> Option<Scene> {
    match Scene::parse("fuzz.toml", text) {
        Ok(scene) => Some(scene),
        Err(e @ (SceneError::Invalid(_) | SceneError::Several { .. })) => {
            let lines = text.split('\n').count();
            assert!(e.places().len() <= raytree::scene::MAX_FAULTS);
            for at in e.places() {
                assert!(
                    at.line >= 1 && at.line <= lines,
                    "line {} of {lines}: {}",
                    at.line,
                    at.message
                );
                assert!(at.column >= 1, "column {}", at.column);
                assert!(!at.message.is_empty());
            }
            let order = e
                .places()
                .windows(2)
                .all(|w| (w[0].line, w[0].column) <= (w[1].line, w[1].column));
            assert!(order, "in the order of the text: {e}");
            None
        }
        Err(other) => panic!("text can only be invalid, not {other}"),
    }
}

/// A loaded scene traces: a few pixels' trees, every colour finite.
fn trace_a_little(scene: &Scene) {
    let small = scene.resized(6, 4);
    for (x, y) in [(0, 0), (3, 2), (5, 3)] {
        let tree = RayTree::of_pixel(&small, x, y);
        assert!(tree.root.color.is_finite());
        assert!(tree.nodes().len() <= raytree::tree::MAX_NODES);
    }
}

/// Pieces of scene files: real keys and tables, values of every kind including hostile ones.
fn fragment() -> impl Strategy<Value = String> {
    let key = prop::sample::select(vec![
        "eye",
        "look_at",
        "up",
        "fov",
        "width",
        "height",
        "max_depth",
        "background",
        "ambient",
        "shadows",
        "epsilon",
        "position",
        "color",
        "intensity",
        "center",
        "radius",
        "normal",
        "point",
        "corner",
        "edge_u",
        "edge_v",
        "material",
        "name",
        "ior",
        "transmission",
        "reflection",
        "checker",
        "number",
        "title",
        "text",
        "probes",
        "pixel",
    ]);
    let value = prop_oneof![
        any::<f64>().prop_map(|x| format!("{x:?}")),
        any::<i64>().prop_map(|x| x.to_string()),
        prop::sample::select(vec![
            "nan",
            "inf",
            "-inf",
            "1e308",
            "-0.0",
            "0",
            "\"opaque\"",
            "\"\"",
            "true"
        ])
        .prop_map(str::to_string),
        (any::<f32>(), any::<f32>(), any::<f32>())
            .prop_map(|(a, b, c)| format!("[{a:?}, {b:?}, {c:?}]")),
        "[0-9 ,.\\-\\[\\]{}a-z=\"]{0,24}",
    ];
    let header = prop::sample::select(vec![
        "[camera]",
        "[render]",
        "[[lights]]",
        "[[spheres]]",
        "[[discs]]",
        "[[planes]]",
        "[[quads]]",
        "[materials.m]",
        "[lesson]",
        "[camera.x]",
        "[[camera]]",
    ]);
    prop_oneof![
        header.prop_map(str::to_string),
        (key, value).prop_map(|(k, v)| format!("{k} = {v}")),
    ]
}

/// Lines of OBJ files: vertices, normals, faces with every form of index (positive,
/// negative, zero, past the end, with texture and normal parts), objects, and junk.
fn obj_line() -> impl Strategy<Value = String> {
    let number = prop::sample::select(vec![
        "0", "1", "-1", "0.5", "1e9", "-2.5", "nan", "inf", "1e999", "x", "", "1e-300",
    ]);
    let index = prop::sample::select(vec![
        "1",
        "2",
        "3",
        "4",
        "-1",
        "-2",
        "0",
        "9",
        "99999999999",
        "1/1",
        "2//2",
        "3/1/1",
        "-1//-1",
        "1/",
        "/",
        "a",
    ]);
    prop_oneof![
        prop::collection::vec(number.clone(), 0..5).prop_map(|n| format!("v {}", n.join(" "))),
        prop::collection::vec(number, 0..4).prop_map(|n| format!("vn {}", n.join(" "))),
        prop::collection::vec(index, 0..6).prop_map(|i| format!("f {}", i.join(" "))),
        prop::sample::select(vec![
            "o a",
            "g b",
            "s 1",
            "mtllib x.mtl",
            "usemtl m",
            "#",
            "l 1 2",
            "p 1",
            "\u{1b}[31m"
        ])
        .prop_map(String::from),
    ]
}

/// A scene of one mesh, its OBJ text `obj`: it loads (and traces), or its error is at
/// the `file` key and names the OBJ file.
fn parse_mesh(obj: &str, smooth: bool) {
    let text = format!(
        "[camera]\neye = [0, 0, 5]\nlook_at = [0, 0, 0]\nwidth = 8\nheight = 6\n[[lights]]\nposition = [1, 2, 3]\n[[meshes]]\nfile = \"m.obj\"\nsmooth = {smooth}\nscale = [1, 2, -1]\nrotate = [10, 20, 30]\n"
    );
    let read = |_: &str| Ok(obj.as_bytes().to_vec().into());
    match Scene::parse_with_files("mesh.toml", &text, &[], &read) {
        Ok(scene) => trace_a_little(&scene),
        Err(SceneError::Invalid(at)) => {
            assert_eq!((at.line, at.column), (9, 8), "{}", at.message);
            assert!(
                at.message.starts_with("in mesh file \"m.obj\", line "),
                "{}",
                at.message
            );
        }
        Err(other) => panic!("a mesh can only be invalid, not {other}"),
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn arbitrary_obj_text_never_panics(lines in prop::collection::vec(obj_line(), 0..24), smooth in any::<bool>()) {
        parse_mesh(&lines.join("\n"), smooth);
    }

    #[test]
    fn arbitrary_obj_bytes_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..300)) {
        parse_mesh(&String::from_utf8_lossy(&bytes), false);
    }

    #[test]
    fn arbitrary_bytes_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..400)) {
        parse(&String::from_utf8_lossy(&bytes));
    }

    #[test]
    fn arbitrary_scene_like_text_never_panics(lines in prop::collection::vec(fragment(), 0..30)) {
        let mut text = String::from("[camera]\neye = [0, 0, 5]\nlook_at = [0, 0, 0]\nwidth = 8\nheight = 6\n");
        text += &lines.join("\n");
        if let Some(scene) = parse(&text) {
            trace_a_little(&scene);
        }
    }

    #[test]
    fn mutated_lessons_never_panic(
        which in 0..12usize,
        at in any::<prop::sample::Index>(),
        len in 0..40usize,
        insert in "[0-9 ,.\\-\\[\\]{}a-z=\"\n]{0,12}",
    ) {
        let lessons = lesson::all();
        let text = lessons[which % lessons.len()].text;
        // Replace a slice of the file (on character boundaries) with a few random characters.
        let mut start = at.index(text.len());
        while !text.is_char_boundary(start) {
            start -= 1;
        }
        let mut end = (start + len).min(text.len());
        while !text.is_char_boundary(end) {
            end += 1;
        }
        let mutated = format!("{}{insert}{}", &text[..start], &text[end..]);
        if let Some(scene) = parse(&mutated) {
            trace_a_little(&scene);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    /// Enough spheres for the bounding volume hierarchy, placed at random, clustered
    /// (powers of two) or coincident.
    #[test]
    fn large_scenes_through_the_hierarchy_never_panic(
        spheres in prop::collection::vec((-20i32..20, 0u32..60, 0u32..40, 0.001f64..3.0), 17..120),
    ) {
        let mut text = String::from("spheres = [\n");
        for (x, k, z, r) in &spheres {
            let cx = 0.5f64.powi(*k as i32) * f64::from(*x);
            text += &format!("{{ center = [{cx:e}, {}, {}], radius = {r} }},\n", f64::from(*z) * 0.25, -f64::from(*z));
        }
        text += "]\n[camera]\neye = [0, 2, 30]\nlook_at = [0, 0, 0]\nwidth = 8\nheight = 6\n[[lights]]\nposition = [3, 9, 9]\n";
        let scene = parse(&text).expect("the generated scene is valid");
        assert!(scene.objects.len() > 16);
        trace_a_little(&scene);
    }
}

#[test]
fn deeply_nested_text_is_an_error_not_a_crash() {
    // The deepest texts are over 256 KiB, so that the plain reader of large scenes
    // meets them first.
    for depth in [1_000, 200_000] {
        let text = format!("x = {}{}", "[".repeat(depth), "]".repeat(depth));
        assert!(parse(&text).is_none());
        let text = format!("x = {}1{}", "{ a = ".repeat(depth), " }".repeat(depth));
        assert!(parse(&text).is_none());
        let text = format!("[{}]\nx = 1", vec!["a"; depth].join("."));
        assert!(parse(&text).is_none());
    }
}

/// The error of `text`, which must be located.
fn located(text: &str) -> raytree::scene::Located {
    match Scene::parse("big.toml", text) {
        Err(SceneError::Invalid(at)) => at,
        other => panic!("expected a located error, found {other:?}"),
    }
}

const CAMERA: &str = "[camera]\neye = [0, 0, 5]\nlook_at = [0, 0, 0]\n";

#[test]
fn every_count_limit_is_refused_where_it_is_passed() {
    use raytree::scene::{MAX_EXERCISES, MAX_LIGHTS, MAX_PROBES, MAX_TABLES, MAX_TEXT_BYTES};
    // Tables: counted before the parser builds its document, so a file of millions of
    // tiny tables costs no memory; the error is at the first table past the limit.
    let text = format!(
        "{CAMERA}{}",
        "[[spheres]]\ncenter = [0, 0, 0]\nradius = 1\n".repeat(MAX_TABLES)
    );
    let at = located(&text);
    assert_eq!((at.line, at.column), (4 + 3 * (MAX_TABLES - 1), 1));
    assert!(at.message.contains(&format!("at most {MAX_TABLES} tables")));

    let light = "[[lights]]\nposition = [0, 0, 9]\n";
    let at = located(&format!("{CAMERA}{}", light.repeat(MAX_LIGHTS + 1)));
    assert_eq!(at.line, 4 + 2 * MAX_LIGHTS, "the light past the limit");
    assert!(
        at.message.contains("at most 10000 lights, found 10001"),
        "{}",
        at.message
    );
    assert!(Scene::parse("ok.toml", &format!("{CAMERA}{}", light.repeat(MAX_LIGHTS))).is_ok());

    let lesson = "[lesson]\nnumber = 1\ntitle = \"t\"\ntext = \"t\"\n";
    let probes = vec!["{ pixel = [1, 1], note = \"n\" }"; MAX_PROBES + 1].join(",\n");
    let at = located(&format!("{CAMERA}{lesson}probes = [\n{probes}\n]\n"));
    assert_eq!(at.line, 9 + MAX_PROBES, "the probe past the limit");
    assert!(at.message.contains("at most 100 probe pixels, found 101"));

    let exercises = vec!["\"e\""; MAX_EXERCISES + 1].join(",\n");
    let at = located(&format!("{CAMERA}{lesson}exercises = [\n{exercises}\n]\n"));
    assert_eq!(at.line, 9 + MAX_EXERCISES);
    assert!(at.message.contains("at most 100 exercises, found 101"));

    let long = "a".repeat(MAX_TEXT_BYTES + 1);
    let at = located(&format!(
        "{CAMERA}[lesson]\nnumber = 1\ntitle = \"t\"\ntext = \"{long}\"\n"
    ));
    assert_eq!((at.line, at.column), (7, 8));
    assert_eq!(at.message, "expected text of at most 64 KiB, found 65 KiB");
}

#[test]
fn the_toml_crates_terse_faults_are_said_plainly_where_they_are() {
    let twice = located(&format!("{CAMERA}eye = [0, 0, 2]\n"));
    assert_eq!((twice.line, twice.column), (4, 1));
    assert_eq!(
        twice.message,
        "\"eye\" is given twice: a key (or a [table]) may be given once"
    );
    let table = located(&format!("{CAMERA}[camera]\n"));
    assert_eq!((table.line, table.column), (4, 2));
    assert!(
        table.message.starts_with("\"camera\" is given twice"),
        "{}",
        table.message
    );
    // A unit after a number, and a word that is not quoted but starts as false does.
    let unit = located(&format!("{CAMERA}fov = 45 deg\n"));
    assert_eq!((unit.line, unit.column), (4, 7));
    assert_eq!(
        unit.message,
        "expected a value: `45` is a number followed by `deg`; write the number alone (a unit is not written, and a comment starts with #)"
    );
    for (text, column, unit) in [("45deg", 9, "deg"), ("45°", 7, "°")] {
        let at = located(&format!("{CAMERA}fov = {text}\n"));
        assert_eq!((at.line, at.column), (4, column), "{text}");
        assert!(at.message.contains(&format!("`{unit}`")), "{}", at.message);
        assert!(
            at.message.contains("write the number alone"),
            "{}",
            at.message
        );
    }
    // `inf` and `nan` start words, not numbers with a unit.
    let infrared = located(&format!("{CAMERA}fov = infrared\n"));
    assert!(
        infrared
            .message
            .starts_with("expected a value: a number (2"),
        "{}",
        infrared.message
    );
    let word = located(&format!("{CAMERA}fov = fortyfive\n"));
    assert!(
        word.message
            .starts_with("expected a value: a number (2, -0.5, 1e-3), a \"quoted string\""),
        "{}",
        word.message
    );
    let number = located(&format!("{CAMERA}fov = 0.0x3\n"));
    assert_eq!((number.line, number.column), (4, 10));
    assert_eq!(
        number.message,
        "expected a number such as 2, -0.5 or 1e-3 to end here"
    );
}
