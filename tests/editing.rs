//! Changing the scene from the inspector: the command line, the edit panel, undo and
//! redo, a refused value, writing the file back with its comments, and edits that
//! survive a change of the file on disk.

mod common;

use common::{app_on, click, press, reload, screen};
use ratatui::crossterm::event::KeyCode::{self, Char, Down, Enter, Esc, Tab};
use ratatui::crossterm::event::{KeyEvent, KeyModifiers};
use ratatui::{Terminal, backend::TestBackend};
use raytree::app::preview::ColorMode;
use raytree::app::source::SceneSource;
use raytree::app::tui::{App, Effect, FileWatch, Msg, Tab as Shown};
use raytree::geometry::Shape;
use raytree::scene::Scene;
use std::path::{Path, PathBuf};

/// The test scene copied into a scratch folder, and the inspector on its glass sphere.
fn scratch_app() -> (tempfile::TempDir, PathBuf, App) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("scene.toml");
    std::fs::copy("tests/scenes/whitted.toml", &path).unwrap();
    let app = app_on(
        SceneSource::File(path.clone()),
        Some((250, 180)),
        ColorMode::TrueColor,
    );
    (dir, path, app)
}

/// Type a command line and run it.
fn command(app: &mut App, line: &str) -> Vec<Effect> {
    let mut keys = vec![Char(':')];
    keys.extend(line.chars().map(Char));
    keys.push(Enter);
    press(app, &keys)
}

fn radius(scene: &Scene, name: &str) -> f64 {
    let object = scene.objects.iter().find(|o| o.name == name).unwrap();
    match &object.shape {
        Shape::Sphere(s) => s.radius,
        other => panic!("{other:?}"),
    }
}

fn message(app: &App) -> String {
    app.state().message.clone().unwrap_or_default()
}

/// What the primary ray of the picked pixel hit.
fn root_hit(app: &App) -> raytree::trace::Hit {
    app.state()
        .recording
        .as_ref()
        .unwrap()
        .tree
        .root
        .hit
        .unwrap()
}

#[test]
fn set_undo_and_redo_from_the_command_line() {
    let (_dir, _, mut app) = scratch_app();
    let before = app.state().recording.clone().unwrap();
    command(&mut app, "set spheres.0.radius 0.5");
    assert_eq!(radius(&app.state().scene, "glass"), 0.5);
    let shown = screen(&mut app, 120, 40);
    assert!(shown.contains("[1] Preview, edited: "), "{shown}");
    // The tree of the same pixel follows, and the one before is pinned to compare.
    let after = app.state().recording.clone().unwrap();
    assert_eq!(after.tree.pixel, [250, 180]);
    assert_ne!(after.tree, before.tree);
    assert_eq!(
        app.state().pinned.as_ref().map(|p| &p.tree),
        Some(&before.tree)
    );
    assert_eq!(
        app.tab(),
        Shown::Compare,
        "the comparison shows what changed"
    );
    assert!(message(&app).contains(":write saves"), "{}", message(&app));
    press(&mut app, &[Char('u')]);
    assert_eq!(radius(&app.state().scene, "glass"), 0.8);
    // Every edit undone: nothing to save, and the status line says so. The edit was
    // kept by the sphere's name.
    assert_eq!(
        message(&app),
        "undid set spheres.glass.radius 0.5 · as in the file again, Ctrl-R redoes"
    );
    app.key(KeyEvent::new(Char('r'), KeyModifiers::CONTROL));
    app.work_here();
    assert_eq!(radius(&app.state().scene, "glass"), 0.5);
    press(&mut app, &[Char('u'), Char('u')]);
    assert_eq!(message(&app), "nothing to undo");
}

#[test]
fn a_refused_value_names_its_key_and_changes_nothing() {
    let (_dir, _, mut app) = scratch_app();
    let scene = app.state().scene.clone();
    command(&mut app, "set spheres.0.radius -1");
    let said = message(&app);
    assert!(
        said.starts_with("refused: set spheres.0.radius -1: "),
        "{said}"
    );
    assert!(said.contains("expected a number > 0, found -1"), "{said}");
    // The status line holds the located first line; the messages keep the quoted line.
    assert!(
        !said.contains('\n') && said.ends_with("(m shows where)"),
        "{said}"
    );
    let logged = app.state().log.back().unwrap();
    assert!(logged.contains("radius = -1\n"), "{logged}");
    assert_eq!(app.state().scene, scene);
    command(&mut app, "set spheres.9.radius 1");
    assert!(
        message(&app).contains("index 9 is past the end"),
        "{}",
        message(&app)
    );
    command(&mut app, "fly away");
    assert!(message(&app).contains("unknown command \"fly\""));
    assert_eq!(app.state().scene, scene);
}

#[test]
fn objects_and_materials_are_added_and_removed() {
    let (_dir, _, mut app) = scratch_app();
    let count = app.state().scene.objects.len();
    command(&mut app, "add material red color=[1, 0, 0] diffuse=0.9");
    command(
        &mut app,
        "add sphere ball center=[-1, 0.4, 2] radius=0.4 material=red",
    );
    let scene = &app.state().scene;
    assert_eq!(scene.objects.len(), count + 1);
    assert_eq!(radius(scene, "ball"), 0.4);
    command(&mut app, "remove ball");
    assert_eq!(app.state().scene.objects.len(), count);
    // "glass" names a sphere and a material: the message says which went.
    command(&mut app, "remove glass");
    assert!(
        message(&app).starts_with("remove glass (spheres.0)"),
        "{}",
        message(&app)
    );
    assert_eq!(app.state().scene.objects.len(), count - 1);
    command(&mut app, "remove nothing");
    assert!(message(&app).contains("no object, light or material named \"nothing\""));
}

#[test]
fn the_edit_panel_steps_the_value_the_pixel_shows() {
    let (_dir, _, mut app) = scratch_app();
    // The glass sphere: center x y z, then radius.
    press(&mut app, &[Char('e')]);
    assert_eq!(app.tab(), Shown::Edit);
    let shown = screen(&mut app, 120, 40);
    assert!(shown.contains("Edit sphere glass (spheres.0)"), "{shown}");
    press(&mut app, &[Down, Down, Down, Char('+')]);
    assert!((radius(&app.state().scene, "glass") - 0.9).abs() < 1e-12);
    press(&mut app, &[Char('>')]);
    assert!((radius(&app.state().scene, "glass") - 1.9).abs() < 1e-12);
    // Many steps of one value are one edit: one undo goes back to the start.
    press(&mut app, &[Char('u')]);
    assert_eq!(radius(&app.state().scene, "glass"), 0.8);
    // → goes on to the sphere's material; Enter types a value on the command line.
    press(&mut app, &[KeyCode::Right]);
    assert!(screen(&mut app, 120, 40).contains("Edit material glass (materials.glass)"));
    press(&mut app, &[Enter]);
    let line = app.state().command.as_ref().unwrap().text.clone();
    assert_eq!(line, "set materials.glass.color [1, 1, 1]");
    press(&mut app, &[Esc]);
    assert!(app.state().command.is_none());
}

#[test]
fn the_edit_panel_steps_an_inline_material() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("scene.toml");
    let scene = "[camera]\neye = [0, 0, 5]\nlook_at = [0, 0, 0]\nwidth = 40\nheight = 30\n\n\
                 [[lights]]\nposition = [0, 5, 5]\n\n[[spheres]]\nname = \"orb\"\n\
                 center = [0, 0, 0]\nradius = 1\nmaterial = { color = [0.5, 0.5, 0.5] }\n";
    std::fs::write(&path, scene).unwrap();
    let mut app = app_on(
        SceneSource::File(path),
        Some((20, 15)),
        ColorMode::TrueColor,
    );
    press(&mut app, &[Char('e'), KeyCode::Right]);
    let shown = screen(&mut app, 120, 40);
    assert!(
        shown.contains("Edit material orb.material (spheres.0.material)"),
        "{shown}"
    );
    // The first row, red, stepped: the sphere's own table changes.
    press(&mut app, &[Char('+')]);
    let material = &app.state().scene.materials[app.state().scene.objects[0].material];
    assert!(
        material.color.x > 0.5,
        "{}: {}",
        material.color,
        message(&app)
    );
    assert_eq!(material.color.y, 0.5);
}

#[test]
fn the_edit_panel_stays_on_a_sphere_stepped_off_its_pixel() {
    let (_dir, _, mut app) = scratch_app();
    let center_y = |app: &App| match app.state().scene.objects[0].shape {
        Shape::Sphere(s) => s.center.y,
        ref other => panic!("{other:?}"),
    };
    // Two times ten steps of center y lift the glass sphere (radius 0.8) off the pixel.
    press(&mut app, &[Char('e'), Down, Char('>'), Char('>')]);
    assert!((center_y(&app) - 3.0).abs() < 1e-12);
    assert_ne!(
        root_hit(&app).object,
        0,
        "the pixel shows something else now"
    );
    assert!(screen(&mut app, 120, 40).contains("Edit sphere glass (spheres.0)"));
    // The row stays too, also when the panel is opened again with 7.
    press(&mut app, &[Char('7'), Char('+')]);
    assert!((center_y(&app) - 3.1).abs() < 1e-12);
    // Another pixel picked: the panel follows what it shows.
    let preview = app.areas().unwrap().preview;
    click(&mut app, preview.x + 2, preview.y + 2);
    assert_ne!(app.state().cursor, (250, 180));
    assert!(!screen(&mut app, 120, 40).contains("Edit sphere glass"));
}

#[test]
fn a_puts_a_sphere_on_the_surface_the_pixel_shows() {
    // The floor below the spheres.
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("scene.toml");
    std::fs::copy("tests/scenes/whitted.toml", &path).unwrap();
    let mut app = app_on(
        SceneSource::File(path),
        Some((200, 280)),
        ColorMode::TrueColor,
    );
    let hit = root_hit(&app);
    let spheres = |app: &App| {
        app.state()
            .scene
            .objects
            .iter()
            .filter(|o| matches!(o.shape, Shape::Sphere(_)))
            .count()
    };
    let before = spheres(&app);
    press(&mut app, &[Char('a')]);
    assert_eq!(spheres(&app), before + 1);
    let added = app
        .state()
        .scene
        .objects
        .iter()
        .find(|o| o.name == format!("sphere#{}", before + 1))
        .unwrap();
    let Shape::Sphere(sphere) = &added.shape else {
        unreachable!()
    };
    // Resting on the floor: its centre a radius above the hit point, along the normal.
    let gap = (sphere.center - hit.point).dot(hit.normal) - sphere.radius;
    assert!(gap.abs() < 1e-2, "{gap}");
    assert_eq!(app.tab(), Shown::Edit, "and it is open to edit");
}

#[test]
fn write_keeps_the_files_comments_and_only_changes_the_edited_values() {
    let (_dir, path, mut app) = scratch_app();
    let original = std::fs::read_to_string(&path).unwrap();
    // Nothing edited: nothing to write, and no editor (nor its tab) is begun for it.
    command(&mut app, "write");
    assert!(
        message(&app).starts_with("nothing to write: no edits, and "),
        "{}",
        message(&app)
    );
    assert!(!screen(&mut app, 120, 40).contains("7 edit"));
    command(&mut app, "set materials.glass.ior 1.3");
    assert!(screen(&mut app, 120, 40).contains("7 edit"));
    command(&mut app, "w");
    command(&mut app, "w");
    assert!(
        message(&app).starts_with("nothing to write"),
        "{}",
        message(&app)
    );
    let written = std::fs::read_to_string(&path).unwrap();
    assert_eq!(written, original.replace("ior = 1.5", "ior = 1.3"));
    assert!(written.starts_with("# The inspector tests' scene"));
    let reread = Scene::parse("scene.toml", &written).unwrap();
    assert_eq!(reread.materials, app.state().scene.materials);
    assert!(!screen(&mut app, 120, 40).contains("edited:"));
    // To another file: the scene's own keeps its text.
    let other = path.with_file_name("copy.toml");
    command(&mut app, "set render.max_depth 2");
    command(&mut app, &format!("write {}", other.display()));
    assert!(
        std::fs::read_to_string(&other)
            .unwrap()
            .contains("max_depth = 2")
    );
    assert!(
        !std::fs::read_to_string(&path)
            .unwrap()
            .contains("max_depth = 2")
    );
    command(&mut app, "reset");
    assert_eq!(app.state().scene.settings.max_depth, 5);
}

#[test]
fn quitting_with_edits_unsaved_asks_once() {
    let (_dir, _, mut app) = scratch_app();
    command(&mut app, "set render.max_depth 3");
    assert!(press(&mut app, &[Char('q')]).is_empty());
    assert!(
        message(&app).contains("edits not saved"),
        "{}",
        message(&app)
    );
    assert_eq!(press(&mut app, &[Char('q')]), [Effect::Quit]);
    let (_dir, _, mut app) = scratch_app();
    command(&mut app, "set render.max_depth 3");
    assert_eq!(command(&mut app, "q!"), [Effect::Quit]);
}

#[test]
fn a_comment_added_to_the_file_changes_nothing_to_show() {
    let (_dir, path, mut app) = scratch_app();
    let mut watch = FileWatch::new(app.state().source.clone());
    let before = app.state().scene.clone();
    let text = std::fs::read_to_string(&path).unwrap();
    std::fs::write(&path, format!("# the class's copy\n{text}")).unwrap();
    reload(&mut app, &mut watch);
    assert_eq!(
        message(&app),
        format!(
            "{}: only comments or layout changed; the scene is the same",
            path.display()
        )
    );
    // No comparison of two equal trees.
    assert!(app.state().comparison.is_none());
    assert_eq!(app.state().scene.settings, before.settings);
    // A lesson's scene holds where its questions and probes are written, which the
    // comment moves: still no value changed.
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("lesson.toml");
    std::fs::copy("lessons/01-first-ray.toml", &path).unwrap();
    let mut app = app_on(SceneSource::File(path.clone()), None, ColorMode::TrueColor);
    let mut watch = FileWatch::new(app.state().source.clone());
    let before = app.state().scene.clone();
    let text = std::fs::read_to_string(&path).unwrap();
    std::fs::write(&path, format!("# the class's copy\n{text}")).unwrap();
    reload(&mut app, &mut watch);
    assert!(*app.state().scene != *before);
    assert!(message(&app).ends_with("only comments or layout changed; the scene is the same"));
    assert!(app.state().comparison.is_none());
}

#[test]
fn edits_are_applied_again_when_the_file_changes_on_disk() {
    let (_dir, path, mut app) = scratch_app();
    let mut watch = FileWatch::new(app.state().source.clone());
    command(&mut app, "set spheres.0.radius 0.5");
    let text = std::fs::read_to_string(&path).unwrap();
    std::fs::write(&path, text.replace("max_depth = 5", "max_depth = 2")).unwrap();
    reload(&mut app, &mut watch);
    let scene = &app.state().scene;
    assert_eq!((scene.settings.max_depth, radius(scene, "glass")), (2, 0.5));
    assert!(
        message(&app).contains("your edit applied to it again"),
        "{}",
        message(&app)
    );
    // The status line says what the file's new text changed.
    assert!(
        message(&app).starts_with(&format!(
            "reloaded {}: render.max_depth 5 → 2",
            path.display()
        )),
        "{}",
        message(&app)
    );
    let text = std::fs::read_to_string(&path).unwrap();
    let more = text.replace("max_depth = 2", "max_depth = 3").replace(
        "[render]",
        "[render]\ngamma = 2.2\nmin_weight = 0.01\nepsilon = 1e-5",
    );
    std::fs::write(&path, more).unwrap();
    reload(&mut app, &mut watch);
    assert!(
        message(&app)
            .contains(": render.gamma = 2.2 (new), render.min_weight = 0.01 (new), render.epsilon"),
        "{}",
        message(&app)
    );
    assert!(message(&app).contains("(4 changes)"), "{}", message(&app));
}

#[test]
fn write_does_not_replace_a_file_changed_on_disk_that_does_not_load() {
    let (_dir, path, mut app) = scratch_app();
    let mut watch = FileWatch::new(app.state().source.clone());
    command(&mut app, "set spheres.0.radius 0.5");
    // Changed on disk, broken: the reload fails, the edit stays on the text before.
    let text = std::fs::read_to_string(&path).unwrap();
    let broken = text.replace("max_depth = 5", "max_depth = 5x\nadded = 1");
    assert_ne!(broken, text);
    std::fs::write(&path, &broken).unwrap();
    reload(&mut app, &mut watch);
    assert!(app.state().reload_error.is_some());
    command(&mut app, "write");
    assert!(
        message(&app).starts_with("not written: ")
            && message(&app).contains("changed on disk since it was read, and does not load"),
        "{}",
        message(&app)
    );
    assert_eq!(std::fs::read_to_string(&path).unwrap(), broken, "kept");
    assert!(app.state().editor.as_ref().unwrap().unsaved());
    // Fixed there, it loads with the edit applied again, and writes.
    std::fs::write(&path, broken.replace("5x\nadded = 1", "4")).unwrap();
    reload(&mut app, &mut watch);
    command(&mut app, "write");
    let written = std::fs::read_to_string(&path).unwrap();
    assert!(
        written.contains("max_depth = 4") && written.contains("radius = 0.5"),
        "{written}"
    );
    // Broken again: w! replaces it with the scene shown.
    std::fs::write(&path, "not toml [").unwrap();
    reload(&mut app, &mut watch);
    command(&mut app, "set spheres.0.radius 0.6");
    command(&mut app, "w!");
    let written = std::fs::read_to_string(&path).unwrap();
    assert!(written.contains("radius = 0.6"), "{written}");
}

#[test]
fn the_command_line_completes_and_recalls() {
    let (_dir, _, mut app) = scratch_app();
    press(&mut app, &[Char(':'), Char('s'), Char('e'), Tab]);
    assert_eq!(app.state().command.as_ref().unwrap().text, "set");
    press(&mut app, &[Char(' '), Char('m'), Char('a'), Char('t'), Tab]);
    let text = app.state().command.as_ref().unwrap().text.clone();
    assert_eq!(text, "set materials.");
    press(&mut app, &[Esc]);
    command(&mut app, "set render.max_depth 4");
    press(&mut app, &[Char(':'), KeyCode::Up]);
    assert_eq!(
        app.state().command.as_ref().unwrap().text,
        "set render.max_depth 4"
    );
    press(&mut app, &[Esc]);
}

#[test]
fn the_edit_panel_turns_a_mesh_and_the_tree_follows() {
    // The mesh's OBJ file is read from the scene's folder, for every edit too.
    let mut app = app_on(
        SceneSource::File("tests/scenes/mesh.toml".into()),
        Some((60, 80)),
        ColorMode::TrueColor,
    );
    let hit = root_hit;
    assert_eq!(hit(&app).triangle, Some(68));
    press(&mut app, &[Char('e')]);
    let shown = screen(&mut app, 120, 40);
    assert!(shown.contains("Edit mesh terrain (meshes.0)"), "{shown}");
    // Eleven rows (scale, rotate and translate by axis, smooth, material) in nine: the
    // rows out of sight are counted.
    assert!(shown.contains("key meshes.0.scale  (↓ 2 more)"), "{shown}");
    // scale x y z, rotate x, rotate y: one step turns the terrain by 5° more.
    press(&mut app, &[Down, Down, Down, Down, Char('+')]);
    assert!(screen(&mut app, 120, 40).contains("rotate y       35"));
    assert_eq!(hit(&app).triangle, Some(53));
    press(&mut app, &[Char('u')]);
    assert_eq!(hit(&app).triangle, Some(68));
}

/// The mesh scene and its OBJ file copied into a scratch folder, the inspector on the
/// terrain at the centre.
fn scratch_mesh_app() -> (tempfile::TempDir, PathBuf, App) {
    let dir = tempfile::tempdir().unwrap();
    for file in ["mesh.toml", "terrain.obj"] {
        std::fs::copy(format!("tests/scenes/{file}"), dir.path().join(file)).unwrap();
    }
    let app = app_on(
        SceneSource::File(dir.path().join("mesh.toml")),
        None,
        ColorMode::TrueColor,
    );
    let obj = dir.path().join("terrain.obj");
    (dir, obj, app)
}

/// The line the inspector gives for the triangle the picked pixel's primary ray hit.
fn face_line_shown(app: &App) -> String {
    let faces = &app.state().faces;
    assert_eq!(faces.len(), 1, "{faces:?}");
    faces[0].from().unwrap()
}

#[test]
fn a_mesh_file_that_draws_nothing_is_said_on_start_reload_and_edit() {
    let said = |file: &str| {
        format!("warning: mesh terrain: {file} holds no triangles: the mesh draws nothing")
    };
    // An edit to a file of vertices only: said once, not again with the next edit.
    let (dir, _, mut app) = scratch_mesh_app();
    let bare = "v -1 -1 0\nv 1 -1 0\nv 0 1 0\n";
    std::fs::write(dir.path().join("bare.obj"), bare).unwrap();
    assert!(app.state().message.is_none());
    command(&mut app, "set meshes.0.file \"bare.obj\"");
    assert_eq!(message(&app), said("bare.obj"));
    command(&mut app, "set materials.rock.specular 0.5");
    assert!(!message(&app).contains("warning"), "{}", message(&app));
    // Two at once: the first on the status line, both in the log.
    let half = "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nv 2 -1 0\nf 1 2 3\nf 1 2 4\n";
    std::fs::write(dir.path().join("half.obj"), half).unwrap();
    command(&mut app, "set meshes.0.file \"half.obj\"");
    let first =
        "warning: mesh terrain: 1 of its 2 triangles in half.obj has no area and is left out";
    assert_eq!(message(&app), format!("{first} (and 1 more: m lists them)"));
    let log: Vec<&String> = app.state().log.iter().rev().take(2).collect();
    assert_eq!(log[1], first);
    assert!(
        log[0].contains("smooth = true, but half.obj has no vertex normals"),
        "{log:?}"
    );
    // Started on it: said.
    let scene = std::fs::read_to_string(dir.path().join("mesh.toml")).unwrap();
    let edited = scene.replace("\"terrain.obj\"", "\"bare.obj\"");
    std::fs::write(dir.path().join("bare.toml"), edited).unwrap();
    let source = SceneSource::File(dir.path().join("bare.toml"));
    let started = app_on(source, None, ColorMode::TrueColor);
    assert_eq!(started.state().message.as_deref(), Some(&*said("bare.obj")));
    // Reloaded after the mesh file lost its faces: said after the reload's own line.
    let (_dir, obj, mut app) = scratch_mesh_app();
    let mut watch = FileWatch::new(app.state().source.clone());
    std::fs::write(&obj, bare).unwrap();
    reload(&mut app, &mut watch);
    assert_eq!(message(&app), said("terrain.obj"));
    let log: Vec<&String> = app.state().log.iter().rev().take(2).collect();
    assert!(
        log[1].ends_with("mesh.toml (terrain.obj changed)"),
        "{log:?}"
    );
    assert!(log[1].starts_with("reloaded "), "{log:?}");
}

#[test]
fn a_mesh_file_only_an_edit_names_is_watched() {
    let (dir, obj, mut app) = scratch_mesh_app();
    let other = dir.path().join("other.obj");
    std::fs::copy(&obj, &other).unwrap();
    let mut watch = FileWatch::new(app.state().source.clone());
    let effects = command(&mut app, "set meshes.0.file \"other.obj\"");
    // The app hands the watch the files the edited scene read.
    let files = effects.into_iter().find_map(|e| match e {
        Effect::WatchMeshes(files) => Some(files),
        _ => None,
    });
    let files = files.expect("the mesh files to watch");
    assert!(
        files.iter().any(|(f, _)| f.ends_with("other.obj")),
        "{files:?}"
    );
    watch.also_watch(files);
    assert!(watch.poll().is_none());
    // other.obj changes on disk: the scene is read again, the edit applied again.
    let text = std::fs::read_to_string(&other).unwrap();
    std::fs::write(&other, format!("# moved\n{text}")).unwrap();
    reload(&mut app, &mut watch);
    assert!(
        message(&app).contains("other.obj changed"),
        "{}",
        message(&app)
    );
    assert_eq!(app.state().scene.meshes[0].file, "other.obj");
}

#[test]
fn each_set_typed_is_an_edit_of_its_own() {
    let (_dir, _, mut app) = scratch_app();
    command(&mut app, "set spheres.0.radius 0.6");
    command(&mut app, "set spheres.0.radius 0.7");
    assert_eq!(radius(&app.state().scene, "glass"), 0.7);
    press(&mut app, &[Char('u')]);
    assert_eq!(radius(&app.state().scene, "glass"), 0.6);
}

#[test]
fn a_lesson_drawn_too_small_for_its_probes_says_so_at_g() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("lesson.toml");
    let text = std::fs::read_to_string("lessons/06-shadows.toml").unwrap();
    let small =
        text.replacen("width = 400", "width = 100", 1)
            .replacen("height = 300", "height = 75", 1);
    std::fs::write(&path, small).unwrap();
    let mut app = app_on(SceneSource::File(path), None, ColorMode::TrueColor);
    let lesson = app.state().scene.lesson.clone().unwrap();
    assert!(lesson.probes.is_empty() && lesson.left_out.len() > 1);
    press(&mut app, &[Char('g')]);
    let probes = lesson.left_out.len() - lesson.questions_left_out;
    assert_eq!(
        message(&app),
        format!(
            "this lesson's {probes} probe pixels are outside the 100x75 image, and left out (check says where)"
        )
    );
}

#[test]
fn a_reload_that_shrinks_the_image_past_the_pixel_says_where_it_went() {
    let (_dir, path, mut app) = scratch_app();
    let mut watch = FileWatch::new(app.state().source.clone());
    assert_eq!(app.state().cursor, (250, 180));
    let text = std::fs::read_to_string(&path).unwrap();
    let small =
        text.replacen("width = 400", "width = 200", 1)
            .replacen("height = 300", "height = 150", 1);
    std::fs::write(&path, small).unwrap();
    reload(&mut app, &mut watch);
    assert_eq!(app.state().cursor, (199, 149));
    assert!(
        message(&app).ends_with("; pixel 250,180 is outside the image now: 199,149 picked"),
        "{}",
        message(&app)
    );
}

#[test]
fn a_save_that_mends_a_fault_says_so() {
    let (_dir, path, mut app) = scratch_app();
    let mut watch = FileWatch::new(app.state().source.clone());
    let text = std::fs::read_to_string(&path).unwrap();
    std::fs::write(&path, text.replacen("[camera]", "[camera", 1)).unwrap();
    reload(&mut app, &mut watch);
    assert!(app.state().reload_error.is_some());
    // Saved as it was: the scene is the one shown all along.
    std::fs::write(&path, &text).unwrap();
    reload(&mut app, &mut watch);
    assert!(app.state().reload_error.is_none());
    assert_eq!(
        message(&app),
        format!(
            "{} reads again: the scene is as it was before the fault",
            path.display()
        )
    );
}

#[test]
fn a_reload_shows_the_comparison_in_the_steps_place_only() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("lesson.toml");
    std::fs::copy("lessons/01-first-ray.toml", &path).unwrap();
    let mut app = app_on(SceneSource::File(path.clone()), None, ColorMode::TrueColor);
    let mut watch = FileWatch::new(app.state().source.clone());
    let mut save = |app: &mut App, was: &str, radius: &str| {
        let text = std::fs::read_to_string(&path).unwrap();
        let at = text.find("\nradius = ").unwrap() + 1;
        let end = at + text[at..].find('\n').unwrap();
        let text = format!("{}radius = {radius}{}", &text[..at], &text[end..]);
        std::fs::write(&path, text).unwrap();
        reload(app, &mut watch);
        assert!(
            message(app).contains(&format!("radius {was} → {radius}")),
            "{}",
            message(app)
        );
    };
    // The lesson on the projector stays while the file is saved.
    press(&mut app, &[Char('5')]);
    assert_eq!(app.tab(), Shown::Lesson);
    save(&mut app, "1", "1.2");
    assert_eq!(app.tab(), Shown::Lesson);
    assert!(app.state().pinned.is_some());
    // The steps give the comparison their place.
    press(&mut app, &[Char('4')]);
    save(&mut app, "1.2", "1.1");
    assert_eq!(app.tab(), Shown::Compare);
}

#[test]
fn a_file_saved_without_the_object_the_edit_panel_shows_is_drawn_before_its_tree() {
    let (_dir, path, mut app) = scratch_app();
    let mut watch = FileWatch::new(app.state().source.clone());
    // The mirror, the scene's second sphere, in the edit panel.
    press(&mut app, &[Char(':')]);
    let keys: Vec<_> = "pixel 100,100".chars().map(Char).chain([Enter]).collect();
    press(&mut app, &keys);
    press(&mut app, &[Char('e')]);
    let drawn = screen(&mut app, 120, 40);
    assert!(drawn.contains("sphere mirror"), "{drawn}");
    // Saved without its spheres: the panels are drawn with the tree of the scene
    // before until the pixel is traced again, which names an object no longer there.
    let text = std::fs::read_to_string(&path).unwrap();
    let spheres = text.find("[[spheres]]").unwrap();
    let after = text.find("[[quads]]").unwrap();
    std::fs::write(&path, format!("{}{}", &text[..spheres], &text[after..])).unwrap();
    let result = watch.poll().expect("a file changed");
    let source = app.state().source.clone();
    app.handle(Msg::Reloaded { source, result });
    assert!(app.state().scene.objects.len() == 1);
    let mut terminal = Terminal::new(TestBackend::new(120, 40)).unwrap();
    terminal.draw(|frame| app.draw(frame)).unwrap();
    let drawn = screen(&mut app, 120, 40);
    assert!(!drawn.contains("sphere mirror"), "{drawn}");
}

#[test]
fn an_edit_refused_while_a_reload_failed_is_said_beside_it() {
    let (_dir, _, mut app) = scratch_mesh_app();
    let result = Err(raytree::app::source::LoadError::Unfit {
        file: "terrain.obj".into(),
        reason: "is a directory, not a regular file".into(),
    });
    let source = app.state().source.clone();
    app.handle(Msg::Reloaded { source, result });
    command(&mut app, "set lights.0.intensity -1");
    let shown = screen(&mut app, 160, 40);
    let status: String = shown.lines().rev().take(4).collect();
    assert!(status.contains("reload failed"), "{shown}");
    assert!(
        status.contains("refused: set lights.0.intensity -1"),
        "{shown}"
    );
}

#[test]
fn a_reload_that_fails_the_same_way_again_is_logged_once() {
    let (dir, obj, mut app) = scratch_mesh_app();
    let failed = |app: &mut App| {
        let result = Err(raytree::app::source::LoadError::Unfit {
            file: obj.clone(),
            reason: "is a directory, not a regular file".into(),
        });
        let source = app.state().source.clone();
        app.handle(Msg::Reloaded { source, result });
    };
    let before = app.state().log.len();
    failed(&mut app);
    failed(&mut app);
    assert_eq!(app.state().log.len(), before + 1, "{:?}", app.state().log);
    assert!(app.state().reload_error.is_some());
    drop(dir);
}

/// What the status line says when a mesh file changed but the scene read from it did not.
const SAME_SCENE: &str =
    "terrain.obj changed; the scene is the same (its OBJ lines looked up again)";

#[test]
fn a_comment_added_to_a_mesh_file_moves_the_obj_line_shown() {
    let (_dir, obj, mut app) = scratch_mesh_app();
    let mut watch = FileWatch::new(app.state().source.clone());
    let before = face_line_shown(&app);
    let text = std::fs::read_to_string(&obj).unwrap();
    std::fs::write(&obj, format!("# a comment\n{text}")).unwrap();
    reload(&mut app, &mut watch);
    // The same triangles, so the same tree; its face is one line further down.
    let line = |from: &str| -> usize {
        let at = from.split(" line ").nth(1).unwrap();
        at.split(':').next().unwrap().parse().unwrap()
    };
    let after = face_line_shown(&app);
    assert_eq!(line(&after), line(&before) + 1, "{before} → {after}");
    // Said, though nothing else on screen changes.
    assert_eq!(app.state().message.as_deref(), Some(SAME_SCENE));
}

#[test]
fn a_mesh_file_changed_while_the_scene_is_edited_is_shown() {
    let (_dir, obj, mut app) = scratch_mesh_app();
    let mut watch = FileWatch::new(app.state().source.clone());
    // An edit unsaved, or saved (the scene file is then the editor's text): either way the
    // mesh file's change is taken.
    for save in [false, true] {
        mesh_file_changed_while_edited(&mut app, &mut watch, &obj, save);
    }
}

fn mesh_file_changed_while_edited(app: &mut App, watch: &mut FileWatch, obj: &Path, save: bool) {
    command(app, "set render.max_depth 3");
    if save {
        command(app, "w");
        // The write is the app's own: the watch sees it, and there is nothing to take.
        reload(app, watch);
    }
    let before = root_hit(app).t;
    // The whole terrain 0.1 lower: the centre's ray meets it further away.
    let text = std::fs::read_to_string(obj).unwrap();
    let lowered: Vec<String> = text
        .lines()
        .map(|l| match l.strip_prefix("v ") {
            Some(xyz) => {
                let v: Vec<f64> = xyz.split_whitespace().map(|n| n.parse().unwrap()).collect();
                format!("v {} {} {}", v[0], v[1] - 0.1, v[2])
            }
            None => l.to_string(),
        })
        .collect();
    std::fs::write(obj, lowered.join("\n") + "\n").unwrap();
    reload(app, watch);
    let after = root_hit(app).t;
    assert!(after > before, "saved {save}: {before} → {after}");
    // The file that changed is named.
    let said = app.state().message.clone().unwrap_or_default();
    assert!(
        said.starts_with("reloaded ") && said.contains("mesh.toml (terrain.obj changed)"),
        "{said}"
    );
    // And the edit stays.
    assert_eq!(app.state().scene.settings.max_depth, 3);
}

#[test]
fn no_obj_line_is_looked_up_in_a_mesh_file_that_does_not_load() {
    let (_dir, obj, mut app) = scratch_mesh_app();
    let mut watch = FileWatch::new(app.state().source.clone());
    let before = face_line_shown(&app);
    let text = std::fs::read_to_string(&obj).unwrap();
    // Ten faces fewer and a vertex that does not read: the last good scene stays, and
    // its triangles' lines are not those of the file now.
    let first_faces = text.find("\nf ").unwrap() + 1;
    let tenth_face_ends = first_faces + text[first_faces..].match_indices('\n').nth(9).unwrap().0;
    let broken = format!("{}{}", &text[..first_faces], &text[tenth_face_ends + 1..]);
    std::fs::write(&obj, broken + "v 1 nope 0\n").unwrap();
    reload(&mut app, &mut watch);
    assert!(app.state().reload_error.is_some());
    // Looked up again at once, not only when the pixel moves.
    let why = |app: &App| {
        let faces = &app.state().faces;
        assert_eq!(faces.len(), 1, "{faces:?}");
        faces[0].from().unwrap_err()
    };
    let changed = "its line is not looked up now: terrain.obj changed on disk since the scene was read from it";
    assert_eq!(why(&app), changed);
    press(&mut app, &[Char('l'), Char('h')]);
    assert_eq!(why(&app), changed);
    // Mended, the lines are looked up again.
    std::fs::write(&obj, &text).unwrap();
    reload(&mut app, &mut watch);
    assert!(app.state().reload_error.is_none());
    assert_eq!(face_line_shown(&app), before);
}

#[test]
fn a_mesh_file_changed_while_the_scene_file_was_broken_is_named_once_it_loads() {
    let (dir, obj, mut app) = scratch_mesh_app();
    let mut watch = FileWatch::new(app.state().source.clone());
    let path = dir.path().join("mesh.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    std::fs::write(&path, format!("{text}\nbogus = \n")).unwrap();
    reload(&mut app, &mut watch);
    assert!(app.state().reload_error.is_some());
    let mesh = std::fs::read_to_string(&obj).unwrap();
    std::fs::write(&obj, format!("# a comment\n{mesh}")).unwrap();
    std::fs::write(&path, &text).unwrap();
    reload(&mut app, &mut watch);
    assert!(app.state().reload_error.is_none());
    assert_eq!(app.state().message.as_deref(), Some(SAME_SCENE));
}

#[test]
fn obj_lines_are_looked_up_while_only_the_scene_file_does_not_load() {
    let (dir, _obj, mut app) = scratch_mesh_app();
    let mut watch = FileWatch::new(app.state().source.clone());
    let before = face_line_shown(&app);
    let path = dir.path().join("mesh.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    std::fs::write(&path, format!("{text}\n[[spheres]]\nradius = \"big\"\n")).unwrap();
    reload(&mut app, &mut watch);
    assert!(app.state().reload_error.is_some());
    // The mesh file is the one the scene shown was read from.
    assert_eq!(face_line_shown(&app), before);
    press(&mut app, &[Char('l'), Char('h')]);
    assert_eq!(face_line_shown(&app), before);
}

/// A probe's note is written for the lesson as it is: after an edit moves what it speaks
/// of, the status line says which of its numbers this scene's tree no longer gives.
#[test]
fn a_probe_note_whose_numbers_an_edit_changed_says_so() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("06-shadows.toml");
    std::fs::copy("lessons/06-shadows.toml", &path).unwrap();
    let mut app = app_on(SceneSource::File(path), None, ColorMode::TrueColor);
    press(&mut app, &[Char('g')]);
    let flat = |app: &mut App| {
        let shown = screen(app, 120, 40);
        let lines: Vec<&str> = shown.lines().map(|l| l.trim_matches('"').trim()).collect();
        lines.join(" ")
    };
    let before = flat(&mut app);
    assert!(before.contains("blocked by blue at t = 0.1149"), "{before}");
    assert!(!before.contains("written for the lesson"), "{before}");
    command(&mut app, "set spheres.1.center [1.4, 0.7, -0.6418]");
    let after = flat(&mut app);
    assert!(
        after.contains("(written for the lesson as it was: 0.1149 is 0.1249 here)"),
        "{after}"
    );
    // Moved out of the shadow ray's way: the blocker's t is not in the tree at all.
    command(&mut app, "set spheres.1.center [3, 0.7, -0.6418]");
    let after = flat(&mut app);
    assert!(
        after.contains("(written for the lesson as it was: 0.1149 is not in this tree)"),
        "{after}"
    );
    // Undone, the note holds again.
    press(&mut app, &[Char('u'), Char('u')]);
    assert!(!flat(&mut app).contains("written for the lesson"));
}

/// Every probe of every lesson as written holds on screen: no note is said to be stale.
#[test]
fn no_lessons_probe_note_is_said_to_be_stale() {
    for lesson in raytree::lesson::all() {
        let probes = lesson.scene().unwrap().lesson.unwrap().probes;
        let mut app = app_on(
            SceneSource::Lesson(lesson.number),
            None,
            ColorMode::TrueColor,
        );
        for i in 0..probes.len() {
            press(&mut app, &[Char('g')]);
            let shown = screen(&mut app, 160, 50);
            assert!(
                !shown.contains("written for the lesson"),
                "lesson {} probe {}:\n{shown}",
                lesson.number,
                i + 1
            );
        }
    }
}

#[test]
fn the_command_line_picks_a_pixel_by_its_numbers() {
    let (_dir, _path, mut app) = scratch_app();
    command(&mut app, "pixel 120,45");
    assert_eq!(app.state().cursor, (120, 45));
    command(&mut app, "pixel 7, 8");
    assert_eq!(app.state().cursor, (7, 8));
    // Outside the image (the scene's is 400x300), or no numbers: said, the pixel kept.
    command(&mut app, "pixel 400,10");
    assert_eq!(app.state().cursor, (7, 8));
    assert_eq!(
        message(&app),
        "pixel 400,10 is outside the 400x300 image: x must be below 400 and y below 300"
    );
    command(&mut app, "pixel left");
    assert!(
        message(&app).starts_with("pixel: expected X,Y"),
        "{}",
        message(&app)
    );
    // A pixel picked then leaves the refusal behind.
    command(&mut app, "pixel (140, 105)");
    assert_eq!(app.state().cursor, (140, 105));
    assert_eq!(app.state().message, None);
}

#[test]
fn an_edit_that_brings_a_warning_is_told_of_it() {
    let (_dir, _path, mut app) = scratch_app();
    command(&mut app, "set materials.mirror.reflection 1.5");
    assert_eq!(
        message(&app),
        "warning: material mirror: reflection + transmission = 1.5 > 1 adds light"
    );
    // A step that keeps the warning it had does not say it again.
    command(&mut app, "set materials.mirror.specular 0.7");
    assert!(
        message(&app).starts_with("set materials.mirror.specular 0.7 ·"),
        "{}",
        message(&app)
    );
}

#[test]
fn a_narrow_comparison_puts_b_under_a() {
    let mut app = app_on(
        SceneSource::Lesson(6),
        Some((212, 87)),
        ColorMode::TrueColor,
    );
    command(&mut app, "set render.shadows off");
    press(&mut app, &[Char('6'), Char('z')]);
    let wide = screen(&mut app, 80, 24);
    // Zoomed, 78 columns hold A beside B.
    assert!(
        wide.contains("▶ [0] primary d1: hit floor t=9.742     ≈  [0] primary"),
        "{wide}"
    );
    press(&mut app, &[Char('z')]);
    let narrow = screen(&mut app, 80, 24);
    // In the 34 columns beside the preview each line is wrapped under its indent, and
    // each ray is a line of its own (B's is not written again where it reads the same).
    assert!(
        narrow.contains("┃pixel 212,87: A colour (0.3939,   ┃"),
        "{narrow}"
    );
    assert!(
        narrow.contains("┃  0.3939, 0.3693), B colour       ┃"),
        "{narrow}"
    );
    assert!(
        narrow.contains("┃▶ ≈ A [0] primary d1: hit floor   ┃"),
        "{narrow}"
    );
}

#[test]
fn a_deleted_scene_file_is_said_and_write_puts_it_back() {
    let (_dir, path, mut app) = scratch_app();
    let text = std::fs::read_to_string(&path).unwrap();
    let mut watch = FileWatch::new(app.state().source.clone());
    std::fs::remove_file(&path).unwrap();
    assert!(watch.poll().is_none(), "one look: perhaps an editor saving");
    reload(&mut app, &mut watch);
    let error = app.state().reload_error.clone().unwrap_or_default();
    assert!(error.contains("is not there any more"), "{error}");
    // The scene shown stays, and is what :write writes, with no edit made.
    assert_eq!(radius(&app.state().scene, "mirror"), 1.1);
    command(&mut app, "write");
    assert!(message(&app).starts_with("wrote "), "{}", message(&app));
    assert_eq!(std::fs::read_to_string(&path).unwrap(), text);
    reload(&mut app, &mut watch);
    assert_eq!(app.state().reload_error, None, "the file is back");
}

#[test]
fn a_reload_is_compared_with_the_tree_before_it() {
    let (_dir, path, mut app) = scratch_app();
    let mut watch = FileWatch::new(app.state().source.clone());
    let text = std::fs::read_to_string(&path).unwrap();
    let edit = |from: &str, to: &str| {
        let now = std::fs::read_to_string(&path).unwrap();
        std::fs::write(&path, now.replace(from, to)).unwrap();
    };
    assert_eq!(app.state().pinned, None);
    let before = app.state().recording.clone();
    edit("max_depth = 5", "max_depth = 2");
    reload(&mut app, &mut watch);
    assert_eq!(
        app.state().pinned,
        before,
        "the tree before the first reload"
    );
    assert!(app.state().comparison.is_some());
    // Another: compared with the tree of the one before, not of the file as first read.
    let middle = app.state().recording.clone();
    assert_ne!(middle, before);
    edit("max_depth = 2", "max_depth = 3");
    reload(&mut app, &mut watch);
    assert_eq!(app.state().pinned, middle);
    // A tree the user pinned stays pinned.
    press(&mut app, &[Char('c')]);
    press(&mut app, &[Char('c')]);
    let pinned = app.state().pinned.clone();
    assert!(pinned.is_some());
    std::fs::write(&path, &text).unwrap();
    reload(&mut app, &mut watch);
    assert_eq!(app.state().pinned, pinned);
}

#[test]
fn a_deleted_lessons_file_is_edited_and_written_back_from_the_scene_shown() {
    // Named as lesson 6 is: its reading, when gone, points to the built-in lesson.
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("06-shadows.toml");
    let text = raytree::lesson::find(6)
        .unwrap()
        .text
        .replace("max_depth = 3", "max_depth = 4");
    assert!(text.contains("max_depth = 4"));
    std::fs::write(&path, &text).unwrap();
    let mut app = app_on(SceneSource::File(path.clone()), None, ColorMode::TrueColor);
    std::fs::remove_file(&path).unwrap();
    command(&mut app, "set render.epsilon 1e-5");
    assert!(!message(&app).contains("refused"), "{}", message(&app));
    command(&mut app, "write");
    let written = std::fs::read_to_string(&path).unwrap();
    assert!(
        written.contains("max_depth = 4"),
        "the copy shown, not the built-in lesson"
    );
    assert!(written.contains("epsilon = 1e-5"), "{written}");
}
