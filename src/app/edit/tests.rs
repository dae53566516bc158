use super::*;

const TEXT: &str = "# A test scene.\n[camera]\neye = [0, 0, 5]\nlook_at = [0, 0, 0]\nwidth = 8\nheight = 6\n\n[[lights]]\nposition = [2, 3, 4]\n\n[[spheres]]\nname = \"ball\" # the only one\ncenter = [0, 0, 0]\nradius = 1\n";

fn set(key: &str, value: &str) -> Edit {
    Edit::Set {
        key: key.into(),
        value: value.into(),
    }
}

fn radius(scene: &Scene) -> f64 {
    match &scene.objects[0].shape {
        crate::geometry::Shape::Sphere(s) => s.radius,
        _ => unreachable!(),
    }
}

#[test]
fn edits_apply_undo_and_redo() {
    let mut editor = Editor::new("t.toml", TEXT, Path::new("."), Reuse::default()).unwrap();
    assert!(!editor.unsaved());
    let scene = editor.apply(set("spheres.0.radius", "0.5"), false).unwrap();
    assert_eq!(radius(&scene), 0.5);
    // Stepping the same value again is the same edit; typing it again is another.
    editor.apply(set("spheres.0.radius", "0.6"), true).unwrap();
    editor.apply(set("render.max_depth", "2"), false).unwrap();
    assert_eq!(editor.edits().len(), 2);
    editor.apply(set("render.max_depth", "3"), false).unwrap();
    assert_eq!(editor.edits().len(), 3);
    assert_eq!(editor.undo().unwrap().settings.max_depth, 2);
    let scene = editor.undo().unwrap();
    assert_eq!((radius(&scene), scene.settings.max_depth), (0.6, 5));
    let scene = editor.undo().unwrap();
    assert_eq!(radius(&scene), 1.0);
    assert!(editor.undo().is_none());
    let scene = editor.redo().unwrap().unwrap();
    assert_eq!(radius(&scene), 0.6);
    assert!(editor.text().contains("name = \"ball\" # the only one\n"));
    assert!(editor.text().starts_with("# A test scene.\n"));
}

#[test]
fn a_value_the_loader_refuses_is_not_applied_and_named() {
    let mut editor = Editor::new("t.toml", TEXT, Path::new("."), Reuse::default()).unwrap();
    let refused = editor
        .apply(set("spheres.0.radius", "-1"), false)
        .unwrap_err();
    let message = refused.to_string();
    assert!(
        message.starts_with(
            "set spheres.0.radius -1: t.toml (edited):14:10: expected a number > 0, found -1"
        ),
        "{message}"
    );
    let refused = editor
        .apply(set("spheres.3.radius", "1"), false)
        .unwrap_err();
    assert_eq!(
        refused.to_string(),
        "set spheres.3.radius 1: index 3 is past the end: the array has 1 entry"
    );
    // A material's name holding `[` reads on to the next `]`, as an array does: what
    // was read is said, not that no name was given.
    let unnamed = Edit::Add {
        kind: "material".into(),
        name: None,
        fields: vec![("evil\u{1b}[31m color".into(), "[1,0,0]".into())],
    };
    assert_eq!(
        editor.apply(unnamed, false).unwrap_err().to_string(),
        "add material evil\u{1b}[31m color=[1,0,0]: a material needs a name before its KEY=VALUE pairs: add material NAME key=value …, found \"evil\\u{1b}[31m color=[1,0,0]\""
    );
    assert!(!editor.unsaved(), "nothing was applied");
    assert_eq!(editor.text(), TEXT);
}

#[test]
fn objects_and_materials_are_added_and_removed() {
    let mut editor = Editor::new("t.toml", TEXT, Path::new("."), Reuse::default()).unwrap();
    let add = Edit::Add {
        kind: "sphere".into(),
        name: Some("small".into()),
        fields: vec![
            ("center".into(), "[1, 0, 0]".into()),
            ("radius".into(), "0.25".into()),
            ("material".into(), "glass".into()),
        ],
    };
    // No material named glass yet: the loader refuses it.
    let refused = editor.apply(add.clone(), false).unwrap_err().to_string();
    assert!(refused.contains("glass"), "{refused}");
    let glass = Edit::Add {
        kind: "material".into(),
        name: Some("glass".into()),
        fields: vec![
            ("transmission".into(), "0.9".into()),
            ("ior".into(), "1.5".into()),
        ],
    };
    editor.apply(glass, false).unwrap();
    let scene = editor.apply(add, false).unwrap();
    assert_eq!(scene.objects.len(), 2);
    assert_eq!(scene.objects[1].name, "small");
    let scene = editor
        .apply(
            Edit::Remove {
                name: "ball".into(),
            },
            false,
        )
        .unwrap();
    assert_eq!(scene.objects.len(), 1);
    assert_eq!(editor.edits().len(), 3);
    let scene = editor.reset();
    assert_eq!(scene.objects[0].name, "ball");
}

#[test]
fn edits_are_applied_again_to_a_changed_file() {
    let mut editor = Editor::new("t.toml", TEXT, Path::new("."), Reuse::default()).unwrap();
    editor.apply(set("spheres.0.radius", "0.5"), false).unwrap();
    editor
        .apply(set("lights.0.color", "[1, 0, 0]"), false)
        .unwrap();
    // The file gains a line and loses its light.
    let changed = TEXT.replace(
        "[[lights]]\nposition = [2, 3, 4]\n",
        "[render]\nmax_depth = 2\n",
    );
    let (scene, dropped) = editor.rebase(&changed, Reuse::default()).unwrap();
    assert_eq!((radius(&scene), scene.settings.max_depth), (0.5, 2));
    assert_eq!(dropped.len(), 1, "the light's edit no longer applies");
    assert!(dropped[0].to_string().starts_with("set lights.0.color"));
    // Written back: the text is the base, nothing is unsaved.
    editor.saved();
    assert!(!editor.unsaved());
    assert!(editor.holds(&changed.replace("radius = 1", "radius = 0.5")));
}

#[test]
fn an_edit_stays_with_its_named_object_when_the_file_puts_another_before_it() {
    let mut editor = Editor::new("t.toml", TEXT, Path::new("."), Reuse::default()).unwrap();
    editor.apply(set("spheres.0.radius", "0.5"), false).unwrap();
    // Kept by the sphere's name; stepping it by its index is still the same edit.
    assert_eq!(editor.edits(), [set("spheres.ball.radius", "0.5")]);
    editor.apply(set("spheres.0.radius", "0.6"), true).unwrap();
    assert_eq!(editor.edits(), [set("spheres.ball.radius", "0.6")]);
    let changed = TEXT.replace(
        "[[spheres]]\nname = \"ball\"",
        "[[spheres]]\nname = \"extra\"\ncenter = [3, 0, 0]\nradius = 2\n\n[[spheres]]\nname = \"ball\"",
    );
    let (scene, dropped) = editor.rebase(&changed, Reuse::default()).unwrap();
    assert!(dropped.is_empty());
    let radii: Vec<(String, f64)> = scene
        .objects
        .iter()
        .map(|o| match o.shape {
            crate::geometry::Shape::Sphere(s) => (o.name.clone(), s.radius),
            _ => unreachable!(),
        })
        .collect();
    assert_eq!(radii, [("extra".into(), 2.0), ("ball".into(), 0.6)]);
    // A material the scene does not have is refused, not made.
    let refused = editor
        .apply(set("materials.glas.ior", "1.3"), false)
        .unwrap_err();
    assert_eq!(
        refused.to_string(),
        "set materials.glas.ior 1.3: the scene has no material named \"glas\": it has none"
    );
}
