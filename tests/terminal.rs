//! The inspector in a real terminal: the binary runs inside tmux, keys are sent and the
//! screen is read back; after q the terminal must be as it was.

use std::process::Command;
use std::time::{Duration, Instant};

/// A tmux server of this test's own, so nothing else is touched.
struct Tmux {
    socket: String,
}

impl Tmux {
    /// `name` keeps the servers of tests that run side by side apart.
    fn start(name: &str, width: u16, height: u16) -> Tmux {
        let tmux = Tmux {
            socket: format!("raytree-test-{name}-{}", std::process::id()),
        };
        let ok = tmux
            .cmd(&[
                "new-session",
                "-d",
                "-x",
                &width.to_string(),
                "-y",
                &height.to_string(),
                "sh",
            ])
            .status()
            .expect("tmux is installed (.ci/run installs it)")
            .success();
        assert!(ok, "tmux started a session");
        tmux
    }

    fn cmd(&self, args: &[&str]) -> Command {
        let mut c = Command::new("tmux");
        c.args(["-L", &self.socket, "-f", "/dev/null"]).args(args);
        c
    }

    fn keys(&self, keys: &[&str]) {
        let mut args = vec!["send-keys", "-t", "0"];
        args.extend_from_slice(keys);
        assert!(self.cmd(&args).status().unwrap().success());
    }

    fn screen(&self) -> String {
        let out = self
            .cmd(&["capture-pane", "-p", "-t", "0"])
            .output()
            .unwrap();
        String::from_utf8_lossy(&out.stdout).into_owned()
    }

    fn flag(&self, name: &str) -> String {
        let format = format!("#{{{name}}}");
        let out = self
            .cmd(&["display-message", "-p", "-t", "0", &format])
            .output()
            .unwrap();
        String::from_utf8_lossy(&out.stdout).trim().to_string()
    }

    /// Wait until the pane's flag `name` reads `value`, for at most 20 s.
    fn wait_for_flag(&self, name: &str, value: &str) {
        let start = Instant::now();
        while self.flag(name) != value {
            assert!(
                start.elapsed() < Duration::from_secs(20),
                "{name} never became {value}"
            );
            std::thread::sleep(Duration::from_millis(50));
        }
    }

    /// Wait until the screen shows `text`, for at most 20 s (a cold debug binary is slow).
    fn wait_for(&self, text: &str) -> String {
        let start = Instant::now();
        loop {
            let screen = self.screen();
            if screen.contains(text) {
                return screen;
            }
            assert!(
                start.elapsed() < Duration::from_secs(20),
                "never saw {text:?}:\n{screen}"
            );
            std::thread::sleep(Duration::from_millis(100));
        }
    }
}

/// A tmux server with a shell that runs `raytree ARGS` and then says how it exited.
fn run_inspector(name: &str, env: &str, args: &str) -> Tmux {
    let tmux = Tmux::start(name, 100, 32);
    let command = format!(
        "{env} {} {args}; echo exited-$?",
        env!("CARGO_BIN_EXE_raytree")
    );
    tmux.keys(&[&command, "Enter"]);
    tmux
}

impl Drop for Tmux {
    fn drop(&mut self) {
        let _ = self.cmd(&["kill-server"]).status();
    }
}

#[test]
fn a_quiz_typed_at_a_terminal_keeps_the_students_progress() {
    let data = tempfile::tempdir().unwrap();
    let key = Command::new(env!("CARGO_BIN_EXE_raytree"))
        .args(["quiz", "3", "--key"])
        .output()
        .unwrap();
    let key = String::from_utf8(key.stdout).unwrap();
    let asked = key.lines().count();
    let env = format!("XDG_DATA_HOME={}", data.path().display());
    let tmux = run_inspector("quiz", &env, "quiz 3");
    // A blank Enter asks again, and so does a slip that is no number; then each
    // answer, the first one wrong.
    tmux.wait_for("Question 1 of");
    tmux.keys(&["Enter"]);
    tmux.keys(&["-l", "0.1.2"]);
    tmux.keys(&["Enter"]);
    tmux.wait_for("\"0.1.2\" is not a number: type one");
    for (i, answer) in key.lines().enumerate() {
        tmux.wait_for(&format!("Question {} of", i + 1));
        let answer = if i == 0 { "1000" } else { answer };
        tmux.keys(&["-l", answer]);
        tmux.keys(&["Enter"]);
    }
    // A round with a wrong answer is practice, not a failure, at the keyboard.
    let screen = tmux.wait_for("exited-0");
    assert!(!screen.contains("error:"), "{screen}");
    let right = asked - 1;
    assert!(
        screen.contains(&format!(
            "{right} of {asked} right; so far in lesson 3: {right} of {asked} right"
        )),
        "{screen}"
    );
    assert_eq!(
        screen.matches("not a number").count(),
        1,
        "the blank line is no answer, the slip is asked again: {screen}"
    );
    let file = data.path().join("raytree/progress.json");
    let kept: serde_json::Value = serde_json::from_slice(&std::fs::read(&file).unwrap()).unwrap();
    assert_eq!(kept["lessons"]["lesson 3"]["asked"], asked);
    assert_eq!(kept["lessons"]["lesson 3"]["right"], right);
}

#[test]
fn ctrl_d_at_a_quiz_question_stops_the_quiz_and_keeps_what_was_answered() {
    let data = tempfile::tempdir().unwrap();
    let key = Command::new(env!("CARGO_BIN_EXE_raytree"))
        .args(["quiz", "3", "--key"])
        .output()
        .unwrap();
    let first = String::from_utf8(key.stdout).unwrap();
    let first = first.lines().next().unwrap().to_string();
    let env = format!("XDG_DATA_HOME={}", data.path().display());
    let tmux = run_inspector("stop", &env, "quiz 3");
    tmux.wait_for("Question 1 of");
    tmux.keys(&["-l", &first]);
    tmux.keys(&["Enter"]);
    tmux.wait_for("Question 2 of");
    tmux.keys(&["C-d"]);
    let screen = tmux.wait_for("exited-0");
    assert!(
        screen.contains("the input ended: the quiz stops here"),
        "{screen}"
    );
    assert!(!screen.contains("Question 3 of"), "{screen}");
    assert!(
        screen.contains("1 of 1 right; so far in lesson 3: 1 of 1 right"),
        "{screen}"
    );
}

#[test]
fn inspector_shows_the_picked_pixels_tree_and_gives_the_terminal_back() {
    let tmux = run_inspector("keys", "", "inspect tests/scenes/whitted.toml");
    tmux.wait_for("Ray tree of pixel 200,150");
    assert_eq!(
        tmux.flag("alternate_on"),
        "1",
        "the inspector uses the alternate screen"
    );
    assert_eq!(
        tmux.flag("mouse_any_flag"),
        "1",
        "the inspector captures the mouse"
    );
    // Shift+L five times and Shift+J three times: the glass sphere at 250,180.
    tmux.keys(&["L", "L", "L", "L", "L", "J", "J", "J"]);
    let screen = tmux.wait_for("Ray tree of pixel 250,180");
    assert!(
        screen.contains("[0] primary d1: hit glass t=3.810"),
        "{screen}"
    );
    assert!(screen.contains("pixel 250,180 of 400x300"), "{screen}");
    tmux.keys(&["q"]);
    let screen = tmux.wait_for("exited-0");
    assert_eq!(tmux.flag("alternate_on"), "0", "back on the main screen");
    assert_eq!(
        tmux.flag("mouse_any_flag"),
        "0",
        "mouse capture is off again"
    );
    assert!(
        !screen.contains("Ray tree"),
        "the inspector is gone:\n{screen}"
    );
}

#[test]
fn the_inspector_can_start_on_a_given_pixel() {
    let tmux = run_inspector(
        "pixel",
        "",
        "inspect tests/scenes/whitted.toml --pixel 100,170",
    );
    // The title shows at once; the tree as soon as the worker has traced it.
    tmux.wait_for("Ray tree of pixel 100,170");
    tmux.wait_for("[1] shadow d1 → sun: blo");
    // Its details: the tree's second ray is the shadow ray the mirror blocks.
    tmux.keys(&["Tab", "Down"]);
    tmux.wait_for("blocks at t0 = 0.09878 (nearest root)");
    tmux.keys(&["q"]);
    tmux.wait_for("exited-0");
}

#[test]
fn settings_that_resize_the_image_start_on_its_centre() {
    let tmux = run_inspector(
        "resized",
        "",
        "inspect tests/scenes/whitted.toml --set camera.width=160 --set camera.height=120",
    );
    // The file's image is 400x300: its centre, 200,150, is outside the one the settings
    // make, and was clamped to its corner.
    tmux.wait_for("Ray tree of pixel 80,60");
    tmux.keys(&["q", "q"]);
    tmux.wait_for("exited-0");
}

#[test]
fn inspector_without_a_terminal_points_to_tree_and_preview() {
    let out = Command::new(env!("CARGO_BIN_EXE_raytree"))
        .args(["inspect", "tests/scenes/whitted.toml"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("the inspector needs a terminal"), "{err}");
    assert!(err.contains("raytree tree SCENE --pixel X,Y"), "{err}");
    assert!(err.contains("raytree preview SCENE"), "{err}");
}

#[test]
fn a_panic_in_the_inspector_gives_the_terminal_back_and_says_why() {
    let tmux = run_inspector(
        "panic",
        "RAYTREE_TEST_PANIC=1",
        "inspect tests/scenes/whitted.toml",
    );
    let screen = tmux.wait_for("exited-101");
    assert!(
        screen.contains("RAYTREE_TEST_PANIC is set"),
        "the panic message is readable:\n{screen}"
    );
    assert_eq!(tmux.flag("alternate_on"), "0", "back on the main screen");
    assert_eq!(
        tmux.flag("mouse_any_flag"),
        "0",
        "mouse capture is off again"
    );
    // Raw mode is off: the shell echoes what is typed and runs it on Enter.
    tmux.keys(&["echo cooked-$((6*7))", "Enter"]);
    tmux.wait_for("cooked-42");
}

#[test]
fn a_scene_file_named_with_an_escape_sequence_cannot_set_the_title() {
    let dir = tempfile::tempdir().unwrap();
    let evil = dir.path().join("evil\u{1b}]2;pwned\u{7}.toml");
    std::fs::copy("tests/scenes/whitted.toml", &evil).unwrap();
    // The shell's glob hands the inspector the file's name, escapes and all.
    let cd = format!("cd {} &&", dir.path().display());
    let tmux = run_inspector("title", &cd, "inspect *.toml");
    let screen = tmux.wait_for("Ray tree of pixel 200,150");
    assert!(
        screen.contains("evil\\u{1b}]2;pwned\\u{7}.toml"),
        "{screen}"
    );
    assert!(
        !tmux.flag("pane_title").contains("pwned"),
        "the title is untouched"
    );
    tmux.keys(&["q"]);
    tmux.wait_for("exited-0");
}

/// The process id of the inspector the tmux shell runs.
fn inspector_pid(tmux: &Tmux) -> String {
    let shell = tmux.flag("pane_pid");
    let out = Command::new("pgrep")
        .args(["-P", &shell])
        .output()
        .expect("pgrep is installed (procps)");
    String::from_utf8_lossy(&out.stdout).trim().to_string()
}

/// Send `signal` to the inspector and check that it ends with 128 + its number and gives
/// the terminal back: main screen, cursor shown, mouse capture off, typed input echoed.
fn signal_ends_the_inspector(signal: &str, code: i32) {
    let tmux = run_inspector(signal, "", "inspect tests/scenes/whitted.toml");
    tmux.wait_for("Ray tree of pixel 200,150");
    tmux.wait_for_flag("alternate_on", "1");
    // The cursor is hidden just after the first frame is drawn.
    tmux.wait_for_flag("cursor_flag", "0");
    let pid = inspector_pid(&tmux);
    let killed = Command::new("kill")
        .args([&format!("-{signal}"), &pid])
        .status()
        .unwrap();
    assert!(killed.success(), "kill -{signal} {pid}");
    tmux.wait_for(&format!("exited-{code}"));
    assert_eq!(
        tmux.flag("alternate_on"),
        "0",
        "{signal}: back on the main screen"
    );
    assert_eq!(tmux.flag("cursor_flag"), "1", "{signal}: the cursor shows");
    assert_eq!(
        tmux.flag("mouse_any_flag"),
        "0",
        "{signal}: mouse capture off"
    );
    tmux.keys(&["echo cooked-$((6*7))", "Enter"]);
    tmux.wait_for("cooked-42");
}

#[test]
fn a_signal_says_the_edits_it_left_unsaved() {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("edited.toml");
    std::fs::copy("tests/scenes/whitted.toml", &scene).unwrap();
    let text = std::fs::read_to_string(&scene).unwrap();
    let tmux = run_inspector("unsaved", "", &format!("inspect {}", scene.display()));
    tmux.wait_for("Ray tree of pixel 200,150");
    tmux.keys(&[":set spheres.0.radius 0.5", "Enter"]);
    tmux.wait_for("u undoes");
    let pid = inspector_pid(&tmux);
    assert!(
        Command::new("kill")
            .args(["-TERM", &pid])
            .status()
            .unwrap()
            .success()
    );
    tmux.wait_for("exited-143");
    let shown = tmux.screen().replace('\n', "");
    assert!(shown.contains("warning: 1 edit to "), "{shown}");
    assert!(
        shown.contains("edited.toml not written (:write saves it)"),
        "{shown}"
    );
    // The file is as it was.
    assert_eq!(std::fs::read_to_string(&scene).unwrap(), text);
}

#[test]
fn sigterm_ends_the_inspector_and_gives_the_terminal_back() {
    signal_ends_the_inspector("TERM", 143);
}

#[test]
fn sighup_ends_the_inspector_and_gives_the_terminal_back() {
    signal_ends_the_inspector("HUP", 129);
}

#[test]
fn sigint_ends_the_inspector_and_gives_the_terminal_back() {
    signal_ends_the_inspector("INT", 130);
}

#[test]
fn sigquit_ends_the_inspector_and_gives_the_terminal_back() {
    signal_ends_the_inspector("QUIT", 131);
}

#[test]
fn a_key_pressed_during_a_resize_storm_is_handled_at_once() {
    let tmux = run_inspector("storm", "", "inspect tests/scenes/whitted.toml");
    tmux.wait_for("Ray tree of pixel 200,150");
    // Each key arrives with a resize (one tmux command): the terminal reports both at
    // the same moment. crossterm's default input source, edge-triggered, could drop the
    // key's readiness when it returned the resize first, so that the key waited for the
    // next one; raytree reads through its level-triggered /dev/tty source instead.
    for i in 0..30 {
        let width = if i % 2 == 0 { "90" } else { "110" };
        let ok = tmux
            .cmd(&[
                "send-keys",
                "-t",
                "0",
                "l",
                ";",
                "resize-window",
                "-t",
                "0",
                "-x",
                width,
                "-y",
                "32",
            ])
            .status()
            .unwrap()
            .success();
        assert!(ok);
    }
    // No key comes after the last: it must have been handled on its own.
    tmux.wait_for("Ray tree of pixel 230,150");
    tmux.keys(&["q"]);
    tmux.wait_for("exited-0");
}

#[test]
fn a_pixel_that_would_take_minutes_draws_at_once_and_q_quits() {
    // Ten glass spheres inside one another, inside a mirror, at depth 16, with 200
    // lights: a pixel's whole tree would take minutes.
    let dir = tempfile::tempdir().unwrap();
    let mut text = String::from(
        "[camera]\neye = [0, 0, 0]\nlook_at = [0, 0, -1]\n[render]\nmax_depth = 16\n[materials.glass]\nreflection = 0.4\ntransmission = 0.6\nior = 1.2\n",
    );
    for r in 1..=10 {
        text += &format!("[[spheres]]\ncenter = [0, 0, 0]\nradius = {r}\nmaterial = \"glass\"\n");
    }
    text += "[[spheres]]\ncenter = [0, 0, 0]\nradius = 12\nmaterial = { reflection = 1.0 }\n";
    for i in 0..200 {
        let (x, y) = (f64::from(i % 20) * 0.05, f64::from(i / 20) * 0.05);
        text += &format!("[[lights]]\nposition = [{x}, {y}, 0.5]\n");
    }
    let path = dir.path().join("bomb.toml");
    std::fs::write(&path, text).unwrap();
    let tmux = run_inspector("bomb", "", &format!("inspect {}", path.display()));
    tmux.wait_for("Ray tree of pixel 200,150");
    // The whole tree, asked for: it runs on a worker, and the keys still answer.
    tmux.keys(&["F"]);
    tmux.wait_for("tracing pixel 200,150:");
    let asked = Instant::now();
    tmux.keys(&["q"]);
    tmux.wait_for("exited-0");
    assert!(
        asked.elapsed() < Duration::from_secs(2),
        "quit after {:?}",
        asked.elapsed()
    );
}

#[test]
fn esc_never_quits_the_inspector() {
    let tmux = run_inspector("esc", "", "inspect tests/scenes/whitted.toml");
    tmux.wait_for("Ray tree of pixel 200,150");
    // One key at a time, as a person types: an escape byte with the next key straight
    // after it reads as Alt and that key.
    for key in ["Escape", "2", "z", "Escape", "?"] {
        tmux.keys(&[key]);
        std::thread::sleep(Duration::from_millis(150));
    }
    // Still running, the zoom given back: the help opens over it, Esc closes that too.
    tmux.wait_for("Keys (");
    tmux.keys(&["Escape"]);
    let screen = tmux.wait_for("[1] Preview");
    assert!(
        screen.contains("Ray tree of pixel 200,150"),
        "not zoomed: {screen}"
    );
    assert!(!screen.contains("exited-"), "{screen}");
    tmux.keys(&["q"]);
    tmux.wait_for("exited-0");
}

#[test]
fn a_mouse_click_on_a_tree_row_selects_it() {
    let tmux = run_inspector(
        "click",
        "",
        "inspect tests/scenes/whitted.toml --pixel 250,180",
    );
    let screen = tmux.wait_for("[3] reflected d2");
    // Where the row is on the screen, 1-based for the terminal's mouse report.
    let (row, line) = screen
        .lines()
        .enumerate()
        .find(|(_, l)| l.contains("[3] reflected d2"))
        .unwrap();
    let column = line[..line.find("[3] reflected").unwrap()].chars().count() + 1;
    let (x, y) = (column + 2, row + 1);
    // A left press and release, as an xterm reports them in SGR mode.
    let click = format!("\x1b[<0;{x};{y}M\x1b[<0;{x};{y}m");
    assert!(
        tmux.cmd(&["send-keys", "-t", "0", "-l", &click])
            .status()
            .unwrap()
            .success()
    );
    tmux.wait_for("Details of [3] reflected ray");
    tmux.keys(&["q"]);
    tmux.wait_for("exited-0");
}

#[test]
fn without_colour_the_preview_is_a_brightness_ramp() {
    let tmux = run_inspector("nocolor", "NO_COLOR=1", "inspect tests/scenes/whitted.toml");
    // The preview comes from a worker: wait for it (the sky's `+` beside `=` of the
    // spheres' edges).
    let screen = tmux.wait_for("=+");
    // Half blocks need colour; without it each cell is a character of the ramp.
    assert!(!screen.contains('▀'), "{screen}");
    let ramp = |l: &&str| l.chars().filter(|c| " .:-=+*#%@".contains(*c)).count() > 40;
    assert!(screen.lines().filter(ramp).count() >= 10, "{screen}");
    tmux.keys(&["q"]);
    tmux.wait_for("exited-0");
}

#[test]
fn a_built_in_lesson_is_written_out_as_an_editable_copy() {
    let dir = tempfile::tempdir().unwrap();
    let here = format!("cd {} &&", dir.path().display());
    let tmux = run_inspector("write", &here, "lesson 1");
    tmux.wait_for("lesson 1 (built in)");
    for key in [":", "w", "Enter"] {
        tmux.keys(&[key]);
        std::thread::sleep(Duration::from_millis(150));
    }
    // The command line offers the copy's place; Enter writes it.
    tmux.wait_for(":write lessons/01-first-ray.toml");
    tmux.keys(&["Enter"]);
    // The title names the copy now, the lesson's file from here on.
    tmux.wait_for("Preview: lessons/01-first-ray.toml");
    let copy = dir.path().join("lessons/01-first-ray.toml");
    assert_eq!(
        std::fs::read_to_string(&copy).unwrap(),
        raytree::lesson::all()[0].text
    );
    // An edit refused from now on names the copy, not the built-in lesson.
    tmux.keys(&[":"]);
    tmux.keys(&["-l", "set render.max_depth 0"]);
    tmux.keys(&["Enter"]);
    tmux.wait_for("lessons/01-first-ray.toml (edited):12:13");
    tmux.keys(&["q"]);
    tmux.wait_for("exited-0");
}
