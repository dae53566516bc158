//! No terminal escape from a scene file: a control character in any string a scene holds
//! is refused at load with a located error, and wherever text from a file is echoed (an
//! error, a tree in any form, a figure, the course list, the inspector) it arrives as a
//! visible escape, never raw. JSON stays valid JSON.

use raytree::app::preview::ColorMode;
use raytree::app::source::SceneSource;
use raytree::app::svg;
use raytree::app::tui::{App, FileWatch, Msg};
use raytree::diagram::View;
use raytree::tree::{Recording, diff_recordings, to_dot};
use raytree::{RayTree, Scene, to_text};
use std::process::{Command, Output};

/// The payloads: (kind, the characters, the same as a TOML escape).
const PAYLOADS: [(&str, &str, &str); 6] = [
    ("ESC", "\u{1b}", "\\u001B"),
    (
        "OSC 52",
        "\u{1b}]52;c;cHduZWQ=\u{7}",
        "\\u001B]52;c;cHduZWQ=\\u0007",
    ),
    ("BEL", "\u{7}", "\\u0007"),
    ("CSI", "\u{1b}[2J", "\\u001B[2J"),
    ("C1 CSI", "\u{9b}2J", "\\u009B2J"),
    ("C1 OSC", "\u{9d}0;pwned\u{9c}", "\\u009D0;pwned\\u009C"),
];

/// A scene with a hole for a string, in each field a scene file has strings in.
const FIELDS: [(&str, &str); 8] = [
    (
        "object name",
        "[[spheres]]\nname = \"{}\"\ncenter = [0, 0, 0]\nradius = 1\n",
    ),
    (
        "light name",
        "[[lights]]\nname = \"{}\"\nposition = [2, 3, 4]\n",
    ),
    (
        "material name",
        "[materials.\"{}\"]\ncolor = [1, 0, 0]\n[[spheres]]\ncenter = [0, 0, 0]\nradius = 1\n",
    ),
    (
        "material reference",
        "[[spheres]]\ncenter = [0, 0, 0]\nradius = 1\nmaterial = \"{}\"\n",
    ),
    (
        "lesson title",
        "[lesson]\nnumber = 1\ntitle = \"{}\"\ntext = \"t\"\n",
    ),
    (
        "lesson text",
        "[lesson]\nnumber = 1\ntitle = \"t\"\ntext = \"a{}b\"\n",
    ),
    (
        "probe note",
        "[lesson]\nnumber = 1\ntitle = \"t\"\ntext = \"t\"\nprobes = [{ pixel = [1, 1], note = \"{}\" }]\n",
    ),
    (
        "exercise",
        "[lesson]\nnumber = 1\ntitle = \"t\"\ntext = \"t\"\nexercises = [\"{}\"]\n",
    ),
];

const CAMERA: &str = "[camera]\neye = [0, 0, 5]\nlook_at = [0, 0, 0]\nwidth = 8\nheight = 6\n";

/// No control character but line feeds.
fn assert_printable(what: &str, text: &str) {
    let raw: Vec<char> = text
        .chars()
        .filter(|&c| c.is_control() && c != '\n')
        .collect();
    assert!(
        raw.is_empty(),
        "{what}: {raw:?} reached the output:\n{text}"
    );
}

fn raytree(args: &[&str], dir: &std::path::Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_raytree"))
        .args(args)
        .current_dir(dir)
        .env("NO_COLOR", "1")
        .output()
        .unwrap()
}

#[test]
fn every_string_field_refuses_every_payload_where_it_is_written() {
    for (kind, raw, escaped) in PAYLOADS {
        for (field, template) in FIELDS {
            let text = format!("{CAMERA}{}", template.replace("{}", escaped));
            let err = Scene::parse("evil.toml", &text).unwrap_err().to_string();
            let what = format!("{kind} in the {field}");
            assert_printable(&what, &err);
            assert!(!err.contains(raw), "{what}");
            // The error points at the string, on its line.
            let line = text.lines().position(|l| l.contains(escaped)).unwrap() + 1;
            assert!(
                err.starts_with(&format!("evil.toml:{line}:")),
                "{what}: {err}"
            );
            let expected = if field == "material reference" {
                "unknown material"
            } else {
                "without control characters"
            };
            assert!(err.contains(expected), "{what}: {err}");
            assert!(err.contains("\\u{"), "{what}: shown as an escape: {err}");
        }
    }
}

#[test]
fn check_echoes_a_refused_scene_without_its_payload() {
    let dir = tempfile::tempdir().unwrap();
    for (kind, _, escaped) in PAYLOADS {
        for (field, template) in FIELDS {
            let path = dir.path().join("evil.toml");
            std::fs::write(
                &path,
                format!("{CAMERA}{}", template.replace("{}", escaped)),
            )
            .unwrap();
            let out = raytree(&["check", "evil.toml"], dir.path());
            assert_eq!(out.status.code(), Some(1), "{kind} in the {field}");
            let err = String::from_utf8(out.stderr).unwrap();
            assert_printable(&format!("check, {kind} in the {field}"), &err);
            assert!(err.starts_with("error: evil.toml:"), "{err}");
        }
    }
}

#[test]
fn a_lesson_copy_with_a_payload_in_its_title_is_listed_escaped() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("lessons")).unwrap();
    let lesson = raytree::lesson::find(6).unwrap();
    for (kind, _, escaped) in PAYLOADS {
        let evil = lesson
            .text
            .replacen("title = \"", &format!("title = \"{escaped}"), 1);
        assert_ne!(evil, lesson.text);
        std::fs::write(dir.path().join(lesson.name()), evil).unwrap();
        let out = raytree(&["lessons"], dir.path());
        assert!(out.status.success(), "{kind}");
        let text = String::from_utf8(out.stdout).unwrap();
        assert_printable(&format!("lessons, {kind}"), &text);
        let line = text.lines().find(|l| l.starts_with(" 6 ")).unwrap();
        assert!(
            line.contains("(does not load: lessons/06-shadows.toml:"),
            "{line}"
        );
        assert!(
            text.lines().any(|l| l.starts_with(" 6  ")),
            "the others are listed"
        );
    }
}

/// A scene whose names hold `raw`: not from a file (which refuses them) but built by a
/// program that uses the library, as a teacher's test might.
fn named(raw: &str) -> Scene {
    let mut scene = Scene::parse(
        "named.toml",
        &format!(
            "{CAMERA}[[lights]]\nposition = [2, 3, 4]\n[[spheres]]\ncenter = [0, 0, 0]\nradius = 1\n"
        ),
    )
    .unwrap();
    scene.objects[0].name = format!("ball{raw}");
    scene.lights[0].name = format!("lamp{raw}");
    scene
}

#[test]
fn every_text_form_of_a_tree_escapes_names() {
    for (kind, raw, _) in PAYLOADS {
        let scene = named(raw);
        let recording = Recording::of_pixel(&scene, 4, 3);
        let tree = &recording.tree;
        assert!(tree.root.hit.is_some() && !tree.root.shadows.is_empty());
        let forms = [
            ("text", to_text(tree)),
            ("dot", to_dot(tree)),
            ("svg tree", svg::tree_svg(tree)),
            ("svg diagram", svg::diagram_svg(&scene, tree, View::Side)),
            (
                "diff",
                diff_recordings(&recording, "A", &Recording::of_pixel(&named(""), 4, 3), "B")
                    .text(),
            ),
        ];
        for (form, text) in forms {
            let what = format!("{form}, {kind}");
            assert_printable(&what, &text);
            // DOT writes the escape's backslash doubled, and shows one.
            let shown = if form == "dot" {
                "ball\\\\u{"
            } else {
                "ball\\u{"
            };
            assert!(text.contains(shown), "{what}:\n{text}");
            // SVG is XML: no control character may appear in it, not even as a reference.
            assert!(
                !text.contains("&#x1b;") && !text.contains("&#27;"),
                "{what}"
            );
        }
        // `tree --format json` keeps the name exactly, as valid JSON escapes.
        let json = raytree::app::commands::to_json(tree).unwrap();
        assert_printable(&format!("json, {kind}"), &json);
        let back: RayTree = serde_json::from_str(&json).unwrap();
        assert_eq!(back.objects[0], format!("ball{raw}"));
    }
}

#[test]
fn the_inspector_shows_a_broken_reload_escaped() {
    use ratatui::Terminal;
    use ratatui::backend::TestBackend;
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("s.toml");
    let good = format!("{CAMERA}[[spheres]]\nname = \"ball\"\ncenter = [0, 0, 0]\nradius = 1\n");
    std::fs::write(&path, &good).unwrap();
    let source = SceneSource::File(path.clone());
    let mut watch = FileWatch::new(source.clone());
    let mut app = App::new(
        source.clone(),
        source.load().unwrap(),
        None,
        ColorMode::Plain,
    );
    for (kind, _, escaped) in PAYLOADS {
        std::fs::write(&path, good.replace("ball", escaped)).unwrap();
        let result = watch.poll().expect("the file changed");
        app.handle(Msg::Reloaded {
            source: source.clone(),
            result,
        });
        let error = app
            .state()
            .reload_error
            .clone()
            .expect("the edit is refused");
        assert_printable(kind, &error);
        app.resize(100, 30);
        let mut terminal = Terminal::new(TestBackend::new(100, 30)).unwrap();
        terminal.draw(|frame| app.draw(frame)).unwrap();
        let screen = terminal.backend().to_string();
        assert!(
            screen.contains("without control characters"),
            "{kind}:\n{screen}"
        );
        assert!(
            screen.contains("\\u{"),
            "{kind}: the escape shows:\n{screen}"
        );
    }
}
