//! The `raytree` binary as a user runs it: exit codes, messages and files.

mod common;

use std::path::Path;
use std::process::{Command, Output};

fn raytree(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_raytree"))
        .args(args)
        .env("NO_COLOR", "1")
        .output()
        .expect("the binary runs")
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

fn stdout(out: &Output) -> String {
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// A fresh folder for one test's files, removed when the test ends.
fn scratch() -> tempfile::TempDir {
    tempfile::tempdir().unwrap()
}

const GOOD: &str = r#"[camera]
eye = [0, 0, 5]
look_at = [0, 0, 0]
width = 40
height = 30

[[lights]]
position = [2, 3, 4]

[materials.red]
color = [1, 0, 0]

[[spheres]]
center = [0, 0, 0]
radius = 1
material = "red"
"#;

/// Write `GOOD` with one line replaced, check it, and return the error text.
fn check_with(dir: &Path, from: &str, to: &str) -> String {
    assert!(GOOD.contains(from), "{from}");
    let path = dir.join("bad.toml");
    std::fs::write(&path, GOOD.replacen(from, to, 1)).unwrap();
    let out = raytree(&["check", path.to_str().unwrap()]);
    assert!(!out.status.success(), "{from} -> {to} was accepted");
    assert!(stdout(&out).is_empty());
    stderr(&out)
}

#[test]
fn bad_scenes_name_file_line_column_and_expectation() {
    let scratch = scratch();
    let dir = scratch.path();
    let file = dir.join("bad.toml").display().to_string();
    let cases = [
        (
            "radius = 1",
            "radius = -2",
            "15:10",
            "expected a number > 0, found -2",
        ),
        ("radius = 1", "raduis = 1", "15:1", "unknown field `raduis`"),
        (
            "radius = 1",
            "radius = \"big\"",
            "15:10",
            "expected a number, found the text \"big\"",
        ),
        (
            "material = \"red\"",
            "material = \"blue\"",
            "16:12",
            "unknown material \"blue\"; expected one of the [materials] tables: red",
        ),
        (
            "color = [1, 0, 0]",
            "color = [1, 0, -1]",
            "11:9",
            "expected colour channels >= 0",
        ),
        (
            "width = 40",
            "width = 0",
            "4:9",
            "expected a whole number from 1 to 16384, found 0",
        ),
        (
            "width = 40\nheight = 30",
            "width = 16384\nheight = 16384",
            "4:9",
            "the image 16384x16384 has more than 40000000 pixels",
        ),
        (
            "look_at = [0, 0, 0]",
            "look_at = [0, 0, 0]\nup = [0, 0, 1]",
            "4:6",
            "expected up not parallel to the view direction",
        ),
        ("[camera]", "[camera", "1:8", "unclosed table, expected `]`"),
        (
            "position = [2, 3, 4]",
            "position = [2, nan, 4]",
            "8:12",
            "expected a number, found NaN",
        ),
        (
            "[[spheres]]",
            "[render]\nmax_depth = 99\n[[spheres]]",
            "14:13",
            "expected a whole number from 1 to 16, found 99",
        ),
    ];
    for (from, to, at, message) in cases {
        let err = check_with(dir, from, to);
        assert!(
            err.starts_with(&format!("error: {file}:{at}: {message}")),
            "{from} -> {to}:\n{err}"
        );
    }
}

#[test]
fn error_shows_the_line_and_a_caret() {
    let scratch = scratch();
    let dir = scratch.path();
    let err = check_with(dir, "radius = 1", "radius = 0");
    assert!(err.contains("15 | radius = 0\n   |          ^"), "{err}");
}

#[test]
fn unreadable_scenes_get_a_clear_error() {
    let scratch = scratch();
    let dir = scratch.path();
    let out = raytree(&["check", dir.to_str().unwrap()]);
    assert!(stderr(&out).contains("is a directory, not a regular file; expected a scene file"));
    let missing = dir.join("nope.toml");
    let out = raytree(&["check", missing.to_str().unwrap()]);
    assert!(!out.status.success());
    assert!(stderr(&out).contains("nope.toml: cannot read the scene"));
    let binary = dir.join("binary.toml");
    std::fs::write(&binary, [b'a', 0xff, 0xfe]).unwrap();
    let out = raytree(&["check", binary.to_str().unwrap()]);
    assert!(
        stderr(&out).contains("is not UTF-8 text"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn check_prints_a_summary() {
    let scratch = scratch();
    let dir = scratch.path();
    let path = dir.join("good.toml");
    std::fs::write(&path, GOOD).unwrap();
    let out = raytree(&["check", path.to_str().unwrap()]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = stdout(&out);
    assert!(text.contains("image      40x30\n"), "{text}");
    assert!(text.contains("objects    1 (1 sphere)\n"));
    assert!(text.contains("lights     1\n"));
    assert!(text.contains("shadows    attenuate\n"));
    // Two of a kind are counted in the plural, meshes too.
    std::fs::write(dir.join("t.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    let mesh = "\n[[meshes]]\nfile = \"t.obj\"\n";
    std::fs::write(&path, format!("{GOOD}{mesh}{mesh}")).unwrap();
    let text = stdout(&raytree(&["check", path.to_str().unwrap()]));
    assert!(
        text.contains("objects    3 (1 sphere, 2 meshes)\n"),
        "{text}"
    );
    assert!(
        text.contains("mesh       mesh#1: 1 triangle from t.obj\n"),
        "{text}"
    );
    // The file's triangles, and those of no area left out.
    std::fs::write(
        dir.join("t.obj"),
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 1\n",
    )
    .unwrap();
    let text = stdout(&raytree(&["check", path.to_str().unwrap()]));
    assert!(
        text.contains("mesh       mesh#1: 2 triangles from t.obj, 1 of no area left out\n"),
        "{text}"
    );
}

#[test]
fn render_writes_a_png_of_the_requested_size() {
    let scratch = scratch();
    let dir = scratch.path();
    let scene = dir.join("good.toml");
    std::fs::write(&scene, GOOD).unwrap();
    let png = dir.join("out.png");
    let out = raytree(&[
        "render",
        scene.to_str().unwrap(),
        "-o",
        png.to_str().unwrap(),
        "--width",
        "20",
        "--height",
        "10",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    // IHDR: width and height, big-endian, at bytes 16..24.
    assert_eq!(&bytes[16..24], &[0, 0, 0, 20, 0, 0, 0, 10]);
    assert!(stderr(&out).contains("rendered 20x10"), "{}", stderr(&out));
    assert!(stderr(&out).contains("200 primary"), "{}", stderr(&out));
    // Nothing but the image is left in the folder.
    let names: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names.len(), 2, "{names:?}");
}

#[test]
fn render_into_a_missing_folder_fails_and_keeps_the_old_output() {
    let scratch = scratch();
    let dir = scratch.path();
    let scene = dir.join("good.toml");
    std::fs::write(&scene, GOOD).unwrap();
    let old = dir.join("old.png");
    std::fs::write(&old, b"previous image").unwrap();
    let out = raytree(&[
        "render",
        scene.to_str().unwrap(),
        "-o",
        dir.join("no/such/x.png").to_str().unwrap(),
    ]);
    assert!(!out.status.success());
    assert!(stderr(&out).contains("does not exist"), "{}", stderr(&out));
    // A broken scene leaves an existing output as it was.
    std::fs::write(&scene, "[camera]\n").unwrap();
    let out = raytree(&[
        "render",
        scene.to_str().unwrap(),
        "-o",
        old.to_str().unwrap(),
    ]);
    assert!(!out.status.success());
    assert_eq!(std::fs::read(&old).unwrap(), b"previous image");
    let out = raytree(&[
        "render",
        scene.to_str().unwrap(),
        "-o",
        dir.join("x.jpg").to_str().unwrap(),
    ]);
    assert!(!out.status.success());
}

#[test]
fn render_refuses_paths_that_are_not_png_files() {
    let scratch = scratch();
    let dir = scratch.path();
    let scene = dir.join("good.toml");
    std::fs::write(&scene, GOOD).unwrap();
    let out = raytree(&[
        "render",
        scene.to_str().unwrap(),
        "-o",
        dir.join("x.jpg").to_str().unwrap(),
    ]);
    assert!(stderr(&out).contains("expected an output file name ending in .png"));
    let folder = dir.join("folder.png");
    std::fs::create_dir(&folder).unwrap();
    let out = raytree(&[
        "render",
        scene.to_str().unwrap(),
        "-o",
        folder.to_str().unwrap(),
    ]);
    assert!(stderr(&out).contains("is a directory"), "{}", stderr(&out));
}

#[test]
fn tree_of_a_pixel_outside_the_image_is_an_error() {
    let scratch = scratch();
    let dir = scratch.path();
    let scene = dir.join("good.toml");
    std::fs::write(&scene, GOOD).unwrap();
    let out = raytree(&["tree", scene.to_str().unwrap(), "--pixel", "40,0"]);
    assert!(!out.status.success());
    assert!(
        stderr(&out).contains("pixel 40,0 is outside the 40x30 image"),
        "{}",
        stderr(&out)
    );
    let out = raytree(&["tree", scene.to_str().unwrap(), "--pixel", "4;5"]);
    assert!(stderr(&out).contains("expected X,Y"), "{}", stderr(&out));
}

#[test]
fn tree_formats_describe_the_same_ray() {
    let scratch = scratch();
    let dir = scratch.path();
    let scene = dir.join("good.toml");
    std::fs::write(&scene, GOOD).unwrap();
    let s = scene.to_str().unwrap();
    let text = stdout(&raytree(&["tree", s, "--pixel", "20,15"]));
    assert!(
        text.starts_with("pixel 20,15 of 40x30 (max depth 5)"),
        "{text}"
    );
    assert!(text.contains("[0] primary d1: hit sphere#1 t="), "{text}");
    assert!(text.contains("[1] shadow d1 → light#1: clear"), "{text}");
    let json: serde_json::Value = serde_json::from_slice(
        &raytree(&["tree", s, "--pixel", "20,15", "--format", "json"]).stdout,
    )
    .unwrap();
    assert_eq!(json["root"]["kind"], "primary");
    assert_eq!(json["root"]["shadows"][0]["kind"], "shadow");
    let dot = stdout(&raytree(&[
        "tree", s, "--pixel", "20,15", "--format", "dot",
    ]));
    assert!(dot.starts_with("digraph raytree {"));
    assert!(
        dot.contains("n0 -> n1 [style=dashed, label=\"S\"]"),
        "{dot}"
    );
}

#[test]
fn preview_fits_the_requested_columns() {
    let scratch = scratch();
    let dir = scratch.path();
    let scene = dir.join("good.toml");
    std::fs::write(&scene, GOOD).unwrap();
    let text = stdout(&raytree(&[
        "preview",
        scene.to_str().unwrap(),
        "--cols",
        "24",
    ]));
    let lines: Vec<&str> = text.lines().collect();
    // 24 columns of a 4:3 image: 18 pixel rows, 9 lines of cells; NO_COLOR gives plain text.
    assert_eq!(lines.len(), 9, "{text}");
    assert!(lines.iter().all(|l| l.chars().count() == 24));
    assert!(
        lines[4].trim().len() > 4,
        "the lit sphere is in the middle: {text}"
    );
    assert!(lines[0].trim().is_empty(), "background above it: {text}");
}

/// Start a long render over an existing output, send `signal` once it says it has begun
/// (its handlers are installed by then), and check that it stops with 128 + the signal,
/// leaves the old output as it was and no temporary file behind.
fn interrupt_render(signal: &str, code: i32) {
    use std::io::{BufRead, BufReader};
    let scratch = scratch();
    let dir = scratch.path();
    let old = dir.join("out.png");
    std::fs::write(&old, b"the previous image").unwrap();
    // The largest image there may be, of the benchmark scene: seconds of work on any
    // machine, against the milliseconds the signal takes to arrive.
    let mut child = Command::new(env!("CARGO_BIN_EXE_raytree"))
        .args([
            "render",
            "benches/scenes/classic.toml",
            "--width",
            "8000",
            "--height",
            "5000",
            "-o",
        ])
        .arg(&old)
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let mut stderr = BufReader::new(child.stderr.take().unwrap());
    let mut first = String::new();
    stderr.read_line(&mut first).unwrap();
    assert!(first.starts_with("rendering 8000x5000"), "{first}");
    let killed = Command::new("kill")
        .args([&format!("-{signal}"), &child.id().to_string()])
        .status()
        .unwrap();
    assert!(killed.success());
    let mut rest = String::new();
    std::io::Read::read_to_string(&mut stderr, &mut rest).unwrap();
    let status = child.wait().unwrap();
    assert_eq!(status.code(), Some(code), "{rest}");
    assert!(
        rest.contains(&format!("interrupted by SIG{signal}: nothing was written")),
        "{rest}"
    );
    assert_eq!(std::fs::read(&old).unwrap(), b"the previous image");
    let names: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names, ["out.png"], "no temporary file is left");
}

#[test]
fn sigterm_during_render_keeps_the_old_output() {
    interrupt_render("TERM", 143);
}

#[test]
fn ctrl_c_during_render_keeps_the_old_output() {
    interrupt_render("INT", 130);
}

#[test]
fn sighup_during_render_keeps_the_old_output() {
    interrupt_render("HUP", 129);
}

#[test]
fn sigquit_during_render_keeps_the_old_output() {
    interrupt_render("QUIT", 131);
}

#[cfg(unix)]
#[test]
fn outputs_keep_an_old_files_mode_and_give_a_new_one_the_umasks() {
    use std::os::unix::fs::PermissionsExt;
    let scratch = scratch();
    let dir = scratch.path();
    let mode = |name: &str| {
        std::fs::metadata(dir.join(name))
            .unwrap()
            .permissions()
            .mode()
            & 0o777
    };
    // A new file under umask 077 is private; under 022 readable by all.
    for (umask, expected) in [("077", 0o600), ("022", 0o644)] {
        let name = format!("new-{umask}.png");
        let script = format!(
            "umask {umask}; exec {} render --lesson 1 --width 8 --height 6 -o {name}",
            env!("CARGO_BIN_EXE_raytree")
        );
        let out = Command::new("sh")
            .args(["-c", &script])
            .current_dir(dir)
            .output()
            .unwrap();
        assert!(out.status.success(), "{}", stderr(&out));
        assert_eq!(mode(&name), expected, "umask {umask}");
    }
    // An existing file keeps its mode (and a hard link to it keeps the old bytes).
    let old = dir.join("old.png");
    std::fs::write(&old, b"old").unwrap();
    std::fs::set_permissions(&old, std::fs::Permissions::from_mode(0o640)).unwrap();
    std::fs::hard_link(&old, dir.join("other-name.png")).unwrap();
    let out = raytree(&[
        "render",
        "--lesson",
        "1",
        "--width",
        "8",
        "--height",
        "6",
        "-o",
        old.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert_eq!(mode("old.png"), 0o640);
    assert_eq!(&std::fs::read(&old).unwrap()[..4], b"\x89PNG");
    assert_eq!(std::fs::read(dir.join("other-name.png")).unwrap(), b"old");
}

#[test]
fn one_thread_and_two_threads_paint_the_same_png() {
    let scratch = scratch();
    let dir = scratch.path();
    // Lesson 20, a smooth mesh through the hierarchy, and distributed lights whose
    // samples must not depend on the thread, with a grid of rays a pixel and with
    // adaptive subdivision.
    let scenes: [&[&str]; 4] = [
        &["--lesson", "20", "--width", "160", "--height", "120"],
        &["tests/scenes/mesh.toml"],
        &["tests/scenes/soft-shadow.toml", "--samples", "2"],
        &[
            "tests/scenes/soft-shadow.toml",
            "--set",
            "render.antialias.mode=\"adaptive\"",
        ],
    ];
    for (i, scene) in scenes.iter().enumerate() {
        let mut images = Vec::new();
        for threads in ["1", "2"] {
            let png = dir.join(format!("s{i}-t{threads}.png"));
            let out = Command::new(env!("CARGO_BIN_EXE_raytree"))
                .arg("render")
                .args(*scene)
                .arg("-o")
                .arg(&png)
                .env("RAYON_NUM_THREADS", threads)
                .output()
                .unwrap();
            assert!(out.status.success(), "{}", stderr(&out));
            images.push(std::fs::read(&png).unwrap());
        }
        assert_eq!(images[0], images[1], "{scene:?}");
    }
}

#[test]
fn output_in_a_folder_that_cannot_be_written_is_a_clean_error() {
    // /proc accepts no new files, even from root.
    let out = raytree(&[
        "render",
        "--lesson",
        "1",
        "--width",
        "8",
        "--height",
        "6",
        "-o",
        "/proc/raytree-test.png",
    ]);
    assert!(!out.status.success());
    assert!(
        stderr(&out).contains("/proc/raytree-test.png: cannot write"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn a_path_through_a_file_is_unreadable() {
    let scratch = scratch();
    let dir = scratch.path();
    let file = dir.join("plain.toml");
    std::fs::write(&file, GOOD).unwrap();
    let out = raytree(&["check", file.join("inside.toml").to_str().unwrap()]);
    assert!(!out.status.success());
    assert!(
        stderr(&out).contains("inside.toml: cannot read the scene"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn a_huge_scene_file_is_refused_before_it_is_read() {
    let scratch = scratch();
    let dir = scratch.path();
    let file = dir.join("huge.toml");
    let f = std::fs::File::create(&file).unwrap();
    f.set_len(raytree::app::source::MAX_FILE_BYTES + 1).unwrap();
    let out = raytree(&["check", file.to_str().unwrap()]);
    assert!(!out.status.success());
    assert!(
        stderr(&out).contains("is larger than 16 MiB"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn inspect_checks_its_starting_pixel() {
    let out = raytree(&["inspect", "--lesson", "1", "--pixel", "400,0"]);
    assert!(!out.status.success());
    assert!(
        stderr(&out).contains("pixel 400,0 is outside the 400x300 image"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn the_text_tree_gives_the_obj_line_of_each_mesh_triangle_hit() {
    let text = stdout(&raytree(&[
        "tree",
        "tests/scenes/mesh.toml",
        "--pixel",
        "60,80",
    ]));
    let k: usize = text
        .split_once("hit terrain[")
        .and_then(|(_, rest)| rest.split_once(']'))
        .and_then(|(k, _)| k.parse().ok())
        .expect("pixel 60,80 sees the terrain");
    let (line, face) = common::terrain_face(k);
    let expected = format!("terrain[{k}]: terrain.obj line {line}: {face}\n");
    assert!(
        text.ends_with(&format!(
            "Mesh triangles met, from their files:\n  {expected}"
        )),
        "{text}"
    );
    // A scene without meshes has no such part.
    let lesson = stdout(&raytree(&["tree", "--lesson", "1", "--pixel", "200,150"]));
    assert!(!lesson.contains("Mesh triangles"), "{lesson}");
}

#[test]
fn a_ray_through_a_meshs_hole_gives_the_lines_of_the_triangles_it_missed() {
    let scratch = scratch();
    let dir = scratch.path();
    // A square of which the upper left triangle (1 3 4) is missing; the centre pixel's
    // ray goes through the hole at (−0.5, 0.5), the shadow ray of the floor behind it
    // too.
    std::fs::write(
        dir.join("holed.obj"),
        "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nf 1 2 3\n",
    )
    .unwrap();
    let scene = "[camera]\neye = [-0.5, 0.5, 5]\nlook_at = [-0.5, 0.5, 0]\nwidth = 21\nheight = 21\n\n\
                 [[lights]]\nposition = [-0.5, 0.5, 10]\n\n[[meshes]]\nname = \"m\"\nfile = \"holed.obj\"\n\n\
                 [[planes]]\npoint = [0, 0, -1]\nnormal = [0, 0, 1]\n";
    let path = dir.join("holed.toml");
    std::fs::write(&path, scene).unwrap();
    let path = path.to_str().unwrap();
    let text = stdout(&raytree(&["tree", path, "--pixel", "10,10"]));
    assert!(text.starts_with("pixel 10,10"), "{text}");
    assert!(
        text.ends_with(
            "Mesh triangles tested and missed by rays that hit none (through a hole or a gap, or past the edge), from their files:\n  m[0]: holed.obj line 5: f 1 2 3\n"
        ),
        "{text}"
    );
    assert!(!text.contains("Mesh triangles met"), "{text}");
    let json = stdout(&raytree(&[
        "tree", path, "--pixel", "10,10", "--format", "json",
    ]));
    let tree: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(tree["mesh_faces_missed"][0]["line"], 5, "{json}");
    assert!(tree.get("mesh_faces").is_none(), "{json}");
}

#[test]
fn the_json_tree_gives_the_obj_line_of_each_mesh_triangle_met() {
    let args = [
        "tree",
        "tests/scenes/canopy.toml",
        "--pixel",
        "80,64",
        "--format",
        "json",
    ];
    let tree: serde_json::Value = serde_json::from_str(&stdout(&raytree(&args))).unwrap();
    // The floor's shadow ray is blocked by a triangle of the canopy.
    let blocker = &tree["root"]["shadows"][0]["blockers"][0];
    let k = blocker["triangle"].as_u64().expect("a mesh blocker") as usize;
    let (line, face) = common::terrain_face(k);
    let faces = tree["mesh_faces"].as_array().expect("the faces met");
    assert_eq!(faces.len(), 1, "{faces:?}");
    let expected = serde_json::json!({
        "object": blocker["object"], "triangle": k, "file": "terrain.obj",
        "line": line, "text": face, "cut": [0, 1],
    });
    assert_eq!(faces[0], expected);
    // A scene without meshes has no such part.
    let lesson = stdout(&raytree(&[
        "tree", "--lesson", "1", "--pixel", "200,150", "--format", "json",
    ]));
    assert!(!lesson.contains("mesh_faces"), "{lesson}");
}

#[test]
fn a_face_lines_tabs_show_as_spaces() {
    let scratch = scratch();
    let dir = scratch.path();
    std::fs::write(
        dir.join("tab.obj"),
        "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf\t1\t2 3\n",
    )
    .unwrap();
    let scene = dir.join("tab.toml");
    let text = "[camera]\neye = [0, 0, 5]\nlook_at = [0, 0, 0]\nwidth = 40\nheight = 30\n\
                [[meshes]]\nfile = \"tab.obj\"\nmaterial = { color = [1, 0, 0] }\n";
    std::fs::write(&scene, text).unwrap();
    let text = stdout(&raytree(&[
        "tree",
        scene.to_str().unwrap(),
        "--pixel",
        "20,15",
    ]));
    assert!(text.ends_with(": tab.obj line 4: f 1 2 3\n"), "{text}");
}

#[test]
fn the_image_commands_say_what_a_mesh_file_holds_that_draws_nothing() {
    let scratch = scratch();
    let dir = scratch.path();
    // Vertices and no face: an export that lost its faces.
    std::fs::write(dir.join("bare.obj"), "v -1 -1 0\nv 1 -1 0\nv 0 1 0\n").unwrap();
    let scene = dir.join("bare.toml");
    let text = "[camera]\neye = [0, 0, 5]\nlook_at = [0, 0, 0]\nwidth = 40\nheight = 30\n\
                [[lights]]\nposition = [0, 5, 5]\n\
                [[meshes]]\nname = \"thing\"\nfile = \"bare.obj\"\n";
    std::fs::write(&scene, text).unwrap();
    let said = "warning: mesh thing: bare.obj holds no triangles: the mesh draws nothing\n";
    let png = dir.join("out.png");
    let (scene, png) = (scene.to_str().unwrap(), png.to_str().unwrap());
    // Each command runs and says the warning once; what it said on stderr.
    let says_once = |args: &[&str], said: &str| {
        let out = raytree(args);
        assert!(out.status.success(), "{args:?}: {}", stderr(&out));
        let text = stderr(&out);
        assert_eq!(text.matches(said).count(), 1, "{args:?}: {text}");
        text
    };
    for args in [
        &["render", scene, "-o", png][..],
        &["tree", scene, "--pixel", "20,15"],
        &["preview", scene],
    ] {
        says_once(args, said);
    }
    assert!(std::fs::metadata(png).unwrap().len() > 0);
    // diff says the second scene's too, once, naming the scene: through a file or
    // through --set.
    let said = "mesh thing: bare.obj holds no triangles: the mesh draws nothing\n";
    let good = dir.join("good.toml");
    std::fs::write(&good, text.replace("bare.obj", "good.obj")).unwrap();
    std::fs::write(
        dir.join("good.obj"),
        "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n",
    )
    .unwrap();
    let good = good.to_str().unwrap();
    for args in [
        &["diff", good, scene, "--pixel", "20,15"][..],
        &[
            "diff",
            good,
            "--pixel",
            "20,15",
            "--set",
            "meshes.0.file=bare.obj",
        ],
        &["diff", scene, scene, "--pixel", "20,15"],
    ] {
        let text = says_once(args, said);
        let named = [
            "bare.toml: mesh thing",
            "meshes.0.file=bare.obj: mesh thing",
        ];
        assert!(named.iter().any(|n| text.contains(n)), "{text}");
    }
    // A scene file's own oddities stay `check`'s: lesson 1 has no lights, meant so.
    let out = raytree(&["render", "lessons/01-first-ray.toml", "-o", png]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(!stderr(&out).contains("warning"), "{}", stderr(&out));
    let out = raytree(&["check", "lessons/01-first-ray.toml"]);
    assert!(
        stdout(&out).contains("warning: the scene has no lights"),
        "{}",
        stdout(&out)
    );
}

/// Run `raytree ARGS` for at most ten seconds.
fn raytree_within_seconds(args: &[&str]) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_raytree"))
        .args(args)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let start = std::time::Instant::now();
    while child.try_wait().unwrap().is_none() {
        if start.elapsed() > std::time::Duration::from_secs(10) {
            child.kill().unwrap();
            panic!("raytree {args:?} blocked");
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    child.wait_with_output().unwrap()
}

#[test]
fn only_regular_files_are_read_as_scenes() {
    let scratch = scratch();
    let fifo = scratch.path().join("scene.toml");
    let made = Command::new("mkfifo").arg(&fifo).status().unwrap();
    assert!(made.success());
    // Nothing writes to the FIFO: opening it the plain way would wait for ever.
    let out = raytree_within_seconds(&["check", fifo.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        stderr(&out).contains(
            "scene.toml: is a FIFO (named pipe), not a regular file; expected a scene file"
        ),
        "{}",
        stderr(&out)
    );
    let out = raytree_within_seconds(&["tree", "/dev/null", "--pixel", "0,0"]);
    assert!(
        stderr(&out).contains("/dev/null: is a device, not a regular file; expected a scene file"),
        "{}",
        stderr(&out)
    );
    // A link to nothing is named as one, not as a missing file.
    let link = scratch.path().join("link.toml");
    std::os::unix::fs::symlink("gone.toml", &link).unwrap();
    let out = raytree(&["check", link.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        stderr(&out).contains(
            "link.toml: is a symbolic link to gone.toml, which does not exist; expected a scene file"
        ),
        "{}",
        stderr(&out)
    );
}

#[test]
fn a_direction_too_short_to_normalise_is_named_as_such() {
    let scratch = scratch();
    let err = check_with(
        scratch.path(),
        "look_at = [0, 0, 0]",
        "look_at = [0, 0, 0]\nup = [1e-300, 0, 0]",
    );
    assert!(
        err.contains("expected a direction, found [1e-300, 0.0, 0.0], too short to normalise"),
        "{err}"
    );
}

#[test]
fn a_set_key_past_the_limits_is_refused() {
    let key = vec!["a"; 20_000].join(".");
    let out = raytree(&[
        "diff",
        "--lesson",
        "1",
        "--pixel",
        "1,1",
        "--set",
        &format!("{key}=1"),
    ]);
    assert_eq!(out.status.code(), Some(2), "a usage error, not a crash");
    assert!(
        stderr(&out).contains("expected a key of at most 8 dotted parts"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn render_writes_a_debug_view_with_its_legend() {
    let scratch = scratch();
    let dir = scratch.path();
    let scene = dir.join("good.toml");
    std::fs::write(&scene, GOOD).unwrap();
    let render = |view: &str| {
        let png = dir.join(format!("{view}.png"));
        let out = raytree(&[
            "render",
            scene.to_str().unwrap(),
            "--view",
            view,
            "-o",
            png.to_str().unwrap(),
        ]);
        assert!(out.status.success(), "{}", stderr(&out));
        (std::fs::read(&png).unwrap(), stderr(&out))
    };
    let (shaded, said) = render("shaded");
    assert!(!said.contains("normals:"), "{said}");
    let (normals, said) = render("normals");
    assert!(said.contains("rendering the normals view, 40x30"), "{said}");
    assert!(
        said.contains("normals: the primary hit's normal, x y z as red green blue"),
        "{said}"
    );
    assert_ne!(shaded, normals);
    let (_, said) = render("rays");
    assert!(
        said.contains("rays per pixel, shadow rays included: 1 black"),
        "{said}"
    );
    // An unknown view is a usage error that lists the views.
    let out = raytree(&[
        "render",
        scene.to_str().unwrap(),
        "--view",
        "x",
        "-o",
        "x.png",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("shaded, normals, depth, rays, shadows"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn a_reference_image_must_be_a_png_of_the_scenes_size() {
    let scratch = scratch();
    let dir = scratch.path();
    let scene = dir.join("good.toml");
    std::fs::write(&scene, GOOD).unwrap();
    let inspect = |reference: &Path| {
        raytree(&[
            "inspect",
            scene.to_str().unwrap(),
            "--reference",
            reference.to_str().unwrap(),
        ])
    };
    let missing = dir.join("missing.png");
    let out = inspect(&missing);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        stderr(&out).contains("missing.png: cannot read the reference image"),
        "{}",
        stderr(&out)
    );
    let text = dir.join("text.png");
    std::fs::write(&text, "not an image").unwrap();
    let out = inspect(&text);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        stderr(&out).contains("text.png: is not a PNG image raytree can read"),
        "{}",
        stderr(&out)
    );
    // A render of another size.
    let small = dir.join("small.png");
    let out = raytree(&[
        "render",
        scene.to_str().unwrap(),
        "--width",
        "20",
        "--height",
        "10",
        "-o",
        small.to_str().unwrap(),
    ]);
    assert!(out.status.success());
    let out = inspect(&small);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("small.png is 20x10 but the scene renders 40x30"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn every_command_that_reads_a_scene_takes_set() {
    let scratch = scratch();
    let dir = scratch.path();
    let scene = dir.join("good.toml");
    std::fs::write(&scene, GOOD).unwrap();
    let scene = scene.to_str().unwrap();
    // The image changes where it should: a bigger sphere covers more of it.
    let png = |name: &str, extra: &[&str]| {
        let path = dir.join(name);
        let mut args = vec!["render", scene, "-o", path.to_str().unwrap()];
        args.extend_from_slice(extra);
        let out = raytree(&args);
        assert!(out.status.success(), "{}", stderr(&out));
        std::fs::read(&path).unwrap()
    };
    assert_ne!(
        png("a.png", &[]),
        png("b.png", &["--set", "spheres.0.radius=1.5"])
    );
    let out = raytree(&[
        "tree",
        scene,
        "--pixel",
        "20,15",
        "--set",
        "spheres.0.radius=0.25",
        "--set",
        "render.max_depth=2",
    ]);
    assert!(stdout(&out).contains("(max depth 2)"), "{}", stdout(&out));
    let out = raytree(&["check", scene, "--set", "render.max_depth=2"]);
    assert!(stdout(&out).contains("max depth  2"), "{}", stdout(&out));
    let wide = raytree(&["preview", scene, "--set", "camera.width=80"]);
    assert!(wide.status.success(), "{}", stderr(&wide));
    let out = raytree(&[
        "diagram",
        scene,
        "--pixel",
        "20,15",
        "--set",
        "spheres.0.radius=0.5",
        "-o",
        dir.join("d.svg").to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    // A bad key or value is refused with its name, before anything is done.
    let out = raytree(&["check", scene, "--set", "spheres.3.radius=1"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        stderr(&out).contains("--set spheres.3.radius=1"),
        "{}",
        stderr(&out)
    );
    assert!(
        stderr(&out).contains("index 3 is past the end"),
        "{}",
        stderr(&out)
    );
    let out = raytree(&["inspect", scene, "--set", "spheres.0.radius=-1"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        stderr(&out).contains("expected a number > 0, found -1"),
        "{}",
        stderr(&out)
    );
    assert!(
        stderr(&out).contains("(with --set spheres.0.radius=-1):"),
        "{}",
        stderr(&out)
    );
    // A setting mends a scene that does not load as written; one that does not mend
    // it says the fault stands with it.
    let broken = dir.join("broken.toml");
    let text = std::fs::read_to_string(scene).unwrap();
    std::fs::write(&broken, text.replacen("radius = ", "radius = -", 1)).unwrap();
    let broken = broken.to_str().unwrap();
    let out = raytree(&["check", broken, "--set", "spheres.0.radius=1"]);
    assert!(out.status.success(), "{}", stderr(&out));
    // A setting that cannot be applied is refused as such, though the file has a
    // fault of its own.
    let out = raytree(&["check", broken, "--set", "spheres.9.radius=1"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        stderr(&out).contains("--set spheres.9.radius=1")
            && !stderr(&out).contains("expected a number > 0"),
        "{}",
        stderr(&out)
    );
    let out = raytree(&["check", broken, "--set", "render.max_depth=2"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        stderr(&out).contains("broken.toml (with --set render.max_depth=2):")
            && stderr(&out).contains("expected a number > 0"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn lessons_export_writes_the_course_and_replaces_nothing_unasked() {
    let scratch = scratch();
    let folder = scratch.path().join("course");
    let out = raytree(&["lessons", "--export", folder.to_str().unwrap()]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(
        stdout(&out).contains(&format!(
            "wrote {} lessons to",
            raytree::lesson::all().len()
        )),
        "{}",
        stdout(&out)
    );
    let written = std::fs::read_to_string(folder.join("06-shadows.toml")).unwrap();
    assert_eq!(written, raytree::lesson::find(6).unwrap().text);
    assert_eq!(
        std::fs::read_dir(&folder).unwrap().count(),
        raytree::lesson::all().len()
    );
    // Into a folder that holds one of them: refused, nothing written.
    std::fs::write(folder.join("06-shadows.toml"), "# mine\n").unwrap();
    std::fs::remove_file(folder.join("01-first-ray.toml")).unwrap();
    let out = raytree(&["lessons", "--export", folder.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("already holds lesson files"),
        "{}",
        stderr(&out)
    );
    assert!(
        stderr(&out).contains("--force replaces them"),
        "{}",
        stderr(&out)
    );
    assert!(
        !folder.join("01-first-ray.toml").exists(),
        "nothing was written"
    );
    assert_eq!(
        std::fs::read_to_string(folder.join("06-shadows.toml")).unwrap(),
        "# mine\n"
    );
    let out = raytree(&["lessons", "--export", folder.to_str().unwrap(), "--force"]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert_eq!(
        std::fs::read_to_string(folder.join("06-shadows.toml")).unwrap(),
        written
    );
}

#[test]
fn lessons_export_into_a_read_only_folder_is_a_clean_error() {
    use std::os::unix::fs::PermissionsExt;
    let scratch = scratch();
    let locked = scratch.path().join("locked");
    std::fs::create_dir(&locked).unwrap();
    std::fs::set_permissions(&locked, std::fs::Permissions::from_mode(0o555)).unwrap();
    // Root writes into any folder of its own: then /proc, which takes no new files
    // from anyone, stands in for it.
    let root = std::fs::write(locked.join("probe"), "").is_ok();
    let folder = if root {
        std::path::PathBuf::from("/proc/raytree-lessons")
    } else {
        locked.clone()
    };
    let out = raytree(&["lessons", "--export", folder.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        stderr(&out).contains(folder.to_str().unwrap()),
        "{}",
        stderr(&out)
    );
    assert!(
        !folder.join("01-first-ray.toml").exists(),
        "nothing half-written"
    );
}

#[test]
fn tree_gives_every_primary_ray_of_an_antialiased_pixel_or_the_one_asked_for() {
    let grid = [
        "--set",
        "render.antialias.mode=\"grid\"",
        "--set",
        "render.antialias.samples=2",
    ];
    let args = |extra: &[&str]| {
        let mut all = vec!["tree", "--lesson", "1", "--pixel", "200,150"];
        all.extend(grid);
        all.extend(extra);
        all.into_iter().map(String::from).collect::<Vec<_>>()
    };
    let run = |extra: &[&str]| {
        let args = args(extra);
        raytree(&args.iter().map(String::as_str).collect::<Vec<_>>())
    };
    let all = run(&[]);
    assert!(all.status.success(), "{}", stderr(&all));
    let text = String::from_utf8(all.stdout).unwrap();
    for k in 1..=4 {
        assert!(
            text.contains(&format!("(primary ray {k} of the pixel's 4, through")),
            "{text}"
        );
    }
    let json = run(&["--format", "json"]);
    let trees: serde_json::Value = serde_json::from_slice(&json.stdout).unwrap();
    let trees = trees.as_array().expect("an array of the pixel's trees");
    assert_eq!(trees.len(), 4);
    assert_eq!(
        trees[3]["sample"]["position"],
        serde_json::json!([0.75, 0.75])
    );
    assert_eq!(trees[3]["sample"]["weight"], serde_json::json!(0.25));
    // --json is --format json.
    assert_eq!(run(&["--json"]).stdout, json.stdout);
    let one = run(&["--format", "json", "--sample", "2"]);
    let tree: serde_json::Value = serde_json::from_slice(&one.stdout).unwrap();
    assert_eq!(tree["sample"]["index"], serde_json::json!(2));
    let beyond = run(&["--sample", "4"]);
    assert_eq!(beyond.status.code(), Some(2));
    assert!(
        stderr(&beyond).contains("has 4 primary rays (0 to 3)"),
        "{}",
        stderr(&beyond)
    );
}

#[test]
fn check_and_render_tell_of_area_lights_antialiasing_and_pruning() {
    let out = raytree(&[
        "check",
        "tests/scenes/soft-shadow.toml",
        "--set",
        "render.antialias.mode=\"adaptive\"",
        "--set",
        "render.min_weight=0.05",
    ]);
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("area       tube rect, 4x4 rays; lamp sphere, 3x3 rays\n"),
        "{text}"
    );
    assert!(
        text.contains("antialias  adaptive, threshold 0.1, at most 2 cuts\n"),
        "{text}"
    );
    assert!(text.contains("min weight 0.05\n"), "{text}");
    let scratch = scratch();
    let png = scratch.path().join("pruned.png");
    let out = Command::new(env!("CARGO_BIN_EXE_raytree"))
        .args([
            "render",
            "--lesson",
            "15",
            "--set",
            "render.min_weight=0.05",
            "-o",
        ])
        .arg(&png)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", stderr(&out));
    let said = stderr(&out);
    let line = said
        .lines()
        .find(|l| l.starts_with("min_weight cut "))
        .unwrap_or_else(|| panic!("{said}"));
    let cut: u64 = line.split(' ').nth(2).unwrap().parse().unwrap();
    assert!(cut > 1000, "{line}");
}

#[test]
fn diff_compares_every_primary_ray_of_an_anti_aliased_pixel() {
    // Lesson 17's pixel 62,30 on the ball's edge: 18 rays, of which some see the ball.
    let diff = |more: &[&str]| {
        let head = ["diff", "--lesson", "17", "--pixel", "62,30", "--set"];
        raytree(&[&head[..], more].concat())
    };
    let run = diff(&["render.background=[0,0,0]"]);
    assert!(run.status.success(), "{}", stderr(&run));
    let said = stdout(&run);
    assert_eq!(
        said.matches("A: lessons/17-antialiasing.toml").count(),
        1,
        "{said}"
    );
    // Each ray is compared: those whose trees differ in full, the others on one line.
    let same_line = said
        .lines()
        .find(|l| l.starts_with("the trees of its primary rays "))
        .expect("some rays see the ball, whatever the background");
    let same: Vec<usize> = same_line["the trees of its primary rays ".len()..]
        .split(" of 18")
        .next()
        .unwrap()
        .split(", ")
        .map(|k| k.parse().unwrap())
        .collect();
    for k in 1..=18 {
        let shown = said.contains(&format!(
            "the trees are of its primary ray {k} of 18 (--sample {};",
            k - 1
        ));
        assert!(shown != same.contains(&k), "ray {k}: {said}");
    }
    assert!(said.matches("first difference").count() == 18 - same.len());
    // The colours are the pixel's (its rays' weighted sum), not the first ray's.
    let tree = stdout(&raytree(&[
        "tree", "--lesson", "17", "--pixel", "62,30", "--sample", "0",
    ]));
    assert!(
        tree.contains("the pixel's colour is (0.5027, 0.08899, 0.07391)"),
        "{tree}"
    );
    assert!(
        said.contains("A colour (0.5027, 0.08899, 0.07391)"),
        "{said}"
    );
    // One of them, or one it does not have.
    let one = diff(&["render.max_depth=2", "--sample", "3"]);
    assert!(stdout(&one).contains("primary ray 4 of 18") && !stdout(&one).contains("ray 1 of 18"));
    let past = diff(&["render.max_depth=2", "--sample", "18"]);
    assert_eq!(past.status.code(), Some(2));
    assert!(
        stderr(&past).contains("--sample 18: pixel 62,30 has 18 primary rays (0 to 17)"),
        "{}",
        stderr(&past)
    );
}

#[test]
fn a_built_in_lesson_is_named_so_where_no_copy_of_it_is() {
    let scratch = scratch();
    let run = |args: &[&str]| {
        Command::new(env!("CARGO_BIN_EXE_raytree"))
            .args(args)
            .current_dir(scratch.path())
            .output()
            .unwrap()
    };
    let diff = run(&[
        "diff",
        "--lesson",
        "6",
        "--pixel",
        "212,87",
        "--set",
        "render.epsilon=0",
    ]);
    assert!(
        stdout(&diff)
            .starts_with("A: lesson 6 (built in)\nB: lesson 6 (built in) --set render.epsilon=0\n"),
        "{}",
        stdout(&diff)
    );
    let err = run(&[
        "tree",
        "--lesson",
        "6",
        "--pixel",
        "1,1",
        "--set",
        "render.max_depth=x",
    ]);
    assert!(
        stderr(&err)
            .starts_with("error: lesson 6 (built in) (with --set render.max_depth=x):11:13: "),
        "{}",
        stderr(&err)
    );
}

#[test]
fn diff_compares_a_lesson_with_a_file_given_after_it() {
    // A student's copy of lesson 6 with the shadows off, against the lesson itself.
    let dir = scratch();
    let homework = dir.path().join("homework.toml");
    let lesson = raytree::lesson::all()[5].text;
    std::fs::write(
        &homework,
        lesson.replace("shadows = \"attenuate\"", "shadows = \"off\""),
    )
    .unwrap();
    let homework = homework.to_str().unwrap();
    let run = raytree(&["diff", "--lesson", "6", homework, "--pixel", "250,60"]);
    assert!(run.status.success(), "{}", stderr(&run));
    let said = stdout(&run);
    assert!(said.contains("A: lessons/06-shadows.toml"), "{said}");
    assert!(said.contains(&format!("B: {homework}")), "{said}");
    assert!(said.contains("first difference"), "{said}");
    // A lesson and two files are one scene too many.
    let run = raytree(&[
        "diff", "--lesson", "6", homework, homework, "--pixel", "1,1",
    ]);
    assert_eq!(run.status.code(), Some(2));
    assert_eq!(
        stderr(&run),
        "error: with --lesson N, give one scene file at most: the one to compare with the lesson\n"
    );
}

#[test]
fn a_lessons_path_where_there_is_no_copy_points_to_the_built_in_lesson() {
    let dir = scratch();
    let out = Command::new(env!("CARGO_BIN_EXE_raytree"))
        .args(["tree", "lessons/01-first-ray.toml", "--pixel", "1,1"])
        .current_dir(dir.path())
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert_eq!(
        stderr(&out),
        "error: lessons/01-first-ray.toml: no such file here, but lesson 1 is built in: give --lesson 1 instead of the path (raytree lessons --export DIR writes every lesson's file)\n"
    );
    // Another missing file is said as before.
    let out = raytree(&["tree", "lessons/nothing.toml", "--pixel", "1,1"]);
    assert!(
        stderr(&out).contains("cannot read the scene"),
        "{}",
        stderr(&out)
    );
}
