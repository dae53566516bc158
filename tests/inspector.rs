//! Whole inspector screens on ratatui's TestBackend, driven by key events.

mod common;

use common::{app_for, click, press, reload, screen, shift};
use insta::assert_snapshot;
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
use raytree::app::preview::ColorMode;
use raytree::app::source::SceneSource;
use raytree::app::tui::{App, Effect, FileWatch, Focus, Msg, Progress, TREE_BUDGET, inner};
use raytree::tree::Recording;
use std::path::{Path, PathBuf};

const SCENE: &str = "tests/scenes/whitted.toml";

/// The tree and steps on screen.
fn recording(app: &App) -> &Recording {
    app.state().recording.as_ref().expect("a tree is traced")
}

use KeyCode::{Char, Down, Enter, Left, Right, Tab};

/// From the centre (200,150) to the glass sphere at (250,180) with Shift+L and Shift+J.
fn pick_glass(app: &mut App) {
    shift(app, 'L', 5);
    shift(app, 'J', 3);
    assert_eq!(app.state().cursor, (250, 180));
}

#[test]
fn reflected_and_refracted_children_expanded() {
    let mut app = app_for(Path::new(SCENE));
    pick_glass(&mut app);
    press(&mut app, &[Tab]);
    assert_eq!(app.focus(), Focus::Tree);
    // Rows: [0] primary, [1] [2] shadows, [3] reflected, [6] refracted.
    press(
        &mut app,
        &[Down, Down, Down, Enter, Down, Down, Down, Enter],
    );
    assert_eq!(app.selected_ray(), 6);
    assert_snapshot!("glass_expanded_120x40", screen(&mut app, 120, 40));
}

#[test]
fn tab_visits_the_panels_in_reading_order() {
    let mut app = app_for(Path::new(SCENE));
    let order = |app: &mut App, width, height, count| {
        screen(app, width, height);
        let mut seen = vec![app.focus()];
        for _ in 0..count {
            press(app, &[Tab]);
            seen.push(app.focus());
        }
        seen
    };
    assert_eq!(
        order(&mut app, 120, 40, 4),
        [
            Focus::Preview,
            Focus::Tree,
            Focus::Details,
            Focus::Tabs,
            Focus::Preview
        ]
    );
    app.key(KeyEvent::new(KeyCode::BackTab, KeyModifiers::SHIFT));
    assert_eq!(app.focus(), Focus::Tabs);
    press(&mut app, &[Tab]);
    // At 80×24 the details are a tab, and Tab skips them.
    assert_eq!(
        order(&mut app, 80, 24, 3),
        [Focus::Preview, Focus::Tree, Focus::Tabs, Focus::Preview]
    );
}

#[test]
fn enter_in_the_preview_goes_to_the_picked_pixels_tree() {
    let mut app = app_for(Path::new(SCENE));
    screen(&mut app, 120, 40);
    assert_eq!(app.focus(), Focus::Preview);
    pick_glass(&mut app);
    press(&mut app, &[Enter]);
    assert_eq!(app.focus(), Focus::Tree);
    // The pixel stays picked, and the tree's keys now move through its rays.
    assert_eq!(app.state().cursor, (250, 180));
    press(&mut app, &[Down]);
    assert_eq!(app.selected_ray(), 1);
}

#[test]
fn the_details_of_a_mesh_hit_give_the_obj_line_of_its_triangle() {
    let mut app = app_for(Path::new("tests/scenes/mesh.toml"));
    let hit = recording(&app)
        .tree
        .root
        .hit
        .expect("the centre sees the terrain");
    let k = hit.triangle.expect("a mesh triangle") as usize;
    let (line, face) = common::terrain_face(k);
    let shown = screen(&mut app, 120, 40);
    // Under the summary, wrapped to the panel: the line's number, then its text.
    let from = format!("from terrain.obj line {line}:");
    let rows: Vec<&str> = shown.lines().collect();
    let at = rows.iter().position(|r| r.contains(&from));
    assert!(
        at.is_some_and(|at| rows[at - 1].contains(&format!("hit terrain[{k}]"))
            && rows[at + 1].contains(&face)),
        "{from} {face}\n{shown}"
    );
    // A shadow ray hits nothing: no line.
    press(&mut app, &[Tab, Down]);
    assert!(!screen(&mut app, 120, 40).contains("from terrain.obj"));
}

#[test]
fn a_face_line_shows_as_its_file_has_it_under_where_it_is() {
    // The terrain's face the centre sees, with runs of spaces between its corners.
    let dir = tempfile::tempdir().unwrap();
    std::fs::copy("tests/scenes/mesh.toml", dir.path().join("mesh.toml")).unwrap();
    let app = app_for(Path::new("tests/scenes/mesh.toml"));
    let k = recording(&app).tree.root.hit.unwrap().triangle.unwrap() as usize;
    let (line, face) = common::terrain_face(k);
    let spaced = face.replacen(' ', "   ", 1).replace(' ', "  ");
    let obj = std::fs::read_to_string("tests/scenes/terrain.obj").unwrap();
    let mut lines: Vec<&str> = obj.lines().collect();
    lines[line - 1] = &spaced;
    std::fs::write(dir.path().join("terrain.obj"), lines.join("\n")).unwrap();
    let source = SceneSource::File(dir.path().join("mesh.toml"));
    let mut app = common::app_on(source, None, ColorMode::TrueColor);
    assert_eq!(
        recording(&app).tree.root.hit.unwrap().triangle,
        Some(k as u32)
    );
    // At 80 × 24 the details are a tab (3): where the line is, whole, then the line.
    screen(&mut app, 80, 24);
    press(&mut app, &[Char('3')]);
    let shown = screen(&mut app, 80, 24);
    let rows: Vec<&str> = shown.lines().collect();
    let from = format!("from terrain.obj line {line}:");
    let at = rows.iter().position(|r| r.contains(&from));
    assert!(
        at.is_some_and(|at| rows[at + 1].contains(&format!("  {spaced}"))),
        "{spaced}\n{shown}"
    );
}

#[test]
fn the_details_of_a_shadow_ray_give_the_obj_line_of_the_triangle_in_its_way() {
    let source = SceneSource::File(PathBuf::from("tests/scenes/canopy.toml"));
    let mut app = common::app_on(source, Some((80, 64)), ColorMode::TrueColor);
    press(&mut app, &[Tab, Down]);
    let tree = &recording(&app).tree;
    let node = tree.node(app.selected_ray()).unwrap();
    let k = node.blockers[0].triangle.expect("the canopy's triangle") as usize;
    let (line, face) = common::terrain_face(k);
    let shown = screen(&mut app, 120, 40);
    // Named, as a shadow ray may meet several, then the line's number and its text.
    let from = format!("canopy[{k}] from terrain.obj line {line}:");
    let rows: Vec<&str> = shown.lines().collect();
    let at = rows.iter().position(|r| r.contains(&from));
    assert!(
        at.is_some_and(
            |at| rows[at - 1].contains(&format!("blocked by canopy[{k}] t="))
                && rows[at + 1].contains(&face)
        ),
        "{from} {face}\n{shown}"
    );
    // At 80 × 24, where the details are a tab, "line" and its number stay together.
    screen(&mut app, 80, 24);
    press(&mut app, &[Char('3')]);
    let shown = screen(&mut app, 80, 24);
    assert!(shown.contains(" Details of "), "{shown}");
    assert!(shown.contains(&format!("line {line}:")), "{shown}");
}

#[test]
fn the_details_of_a_distributed_lights_row_give_the_obj_lines_of_all_its_rays() {
    // The canopy's lamp made a 3 × 3 rect light: nine shadow rays from a point under it.
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string("tests/scenes/canopy.toml").unwrap();
    let lamp = "position = [0.5, 6, 1]\n";
    assert!(text.contains(lamp));
    let rect = "shape = \"rect\"\nedge_u = [1.5, 0, 0]\nedge_v = [0, 0, 1.5]\nsamples = 3\n";
    let text = text.replace(lamp, &format!("{lamp}{rect}"));
    std::fs::write(dir.path().join("soft.toml"), text).unwrap();
    std::fs::copy("tests/scenes/terrain.obj", dir.path().join("terrain.obj")).unwrap();
    let source = SceneSource::File(dir.path().join("soft.toml"));
    let mut app = common::app_on(source, Some((80, 64)), ColorMode::TrueColor);
    // The lamp's row, which stands for its nine rays.
    press(&mut app, &[Tab, Down]);
    let tree = recording(&app).tree.clone();
    let first = tree.node(app.selected_ray()).unwrap();
    assert_eq!(first.sample, Some(0));
    let id = first.id;
    let ids = format!("[{id}–{}]", id + 8);
    let mut met: Vec<u32> = tree
        .root
        .shadows
        .iter()
        .flat_map(|s| &s.blockers)
        .filter_map(|b| b.triangle)
        .collect();
    met.sort();
    met.dedup();
    let own = first.blockers.iter().filter_map(|b| b.triangle).count();
    assert!(
        met.len() > own,
        "the other rays meet triangles the first does not: {met:?}"
    );
    let shown = screen(&mut app, 120, 40);
    assert!(
        shown.contains(&format!(" Details of {ids} shadow rays to lamp ")),
        "{shown}"
    );
    assert!(
        shown.contains(&format!("▸ {ids} shadow d1 → lamp: 0 of 9")),
        "the tree's row: {shown}"
    );
    assert!(
        shown.contains("shadow d1 → lamp: 0 of 9 reach → visibility 0"),
        "{shown}"
    );
    assert!(
        shown.contains("in the way of any of them, by triangle:"),
        "{shown}"
    );
    // Each triangle's line, in the order of their indices (`met` is sorted).
    let rows: Vec<&str> = shown.lines().collect();
    let mut last = 0;
    for k in met {
        let (line, face) = common::terrain_face(k as usize);
        let from = format!("canopy[{k}] from terrain.obj line {line}:");
        let at = rows.iter().position(|r| r.contains(&from));
        assert!(
            at.is_some_and(|at| at > last && rows[at + 1].contains(&face)),
            "{from} {face} after row {last}\n{shown}"
        );
        last = at.unwrap();
    }
    // Below them, each ray's summary, its first too (on a taller screen).
    let shown = screen(&mut app, 120, 90);
    let rows: Vec<&str> = shown.lines().collect();
    let faces = rows.iter().position(|r| r.contains("in the way of any"));
    let listed = rows.iter().position(|r| r.contains("its rays"));
    assert!(listed > faces && faces.is_some(), "{shown}");
    let mut at = listed.unwrap();
    for ray in &tree.root.shadows {
        let head = format!("[{}] shadow d1 → lamp #{}:", ray.id, ray.sample.unwrap());
        let found = rows[at + 1..].iter().position(|r| r.contains(&head));
        assert!(found.is_some(), "{head} after row {at}\n{shown}");
        at += 1 + found.unwrap();
    }
    // Opened, the first of its rows is its first ray, with its own numbers.
    press(&mut app, &[Right, Right]);
    assert_eq!(app.selected_ray(), id);
    let shown = screen(&mut app, 120, 40);
    assert!(
        shown.contains(&format!(" Details of [{id}] shadow ray ")),
        "{shown}"
    );
    // Up again is the group's row.
    press(&mut app, &[Left]);
    let shown = screen(&mut app, 120, 40);
    assert!(
        shown.contains(&format!(" Details of {ids} shadow rays")),
        "{shown}"
    );
    // In the order the rays were traced, the first ray comes next (N), the primary ray
    // before (P).
    press(&mut app, &[Char('N')]);
    assert_eq!(app.selected_ray(), id);
    let shown = screen(&mut app, 120, 40);
    assert!(
        shown.contains(&format!(" Details of [{id}] shadow ray ")),
        "{shown}"
    );
    press(&mut app, &[Char('N')]);
    assert_eq!(app.selected_ray(), id + 1);
    press(&mut app, &[Left, Char('P')]);
    assert_eq!(app.selected_ray(), 0);
}

#[test]
fn blocked_shadow_details() {
    let mut app = app_for(Path::new(SCENE));
    // To the floor in the mirror's shadow, (100,170).
    shift(&mut app, 'H', 10);
    shift(&mut app, 'J', 2);
    assert_eq!(app.state().cursor, (100, 170));
    press(&mut app, &[Tab, Down]);
    let tree = &recording(&app).tree;
    let node = tree.node(app.selected_ray()).unwrap();
    assert_eq!(node.outcome, raytree::Outcome::Blocked);
    assert_snapshot!("blocked_shadow_120x40", screen(&mut app, 120, 40));
    assert_snapshot!("blocked_shadow_80x24", screen(&mut app, 80, 24));
}

#[test]
fn midway_through_the_steps() {
    let mut app = app_for(Path::new(SCENE));
    pick_glass(&mut app);
    press(&mut app, &[Char('n'); 12]);
    assert_eq!(app.step(), 12);
    let step = recording(&app).steps[12];
    assert_eq!(
        app.selected_ray(),
        step.node,
        "stepping selects the step's ray"
    );
    assert_snapshot!("steps_midway_120x40", screen(&mut app, 120, 40));
    press(&mut app, &[Char('p'), Char('p')]);
    assert_eq!(app.step(), 10);
    press(&mut app, &[KeyCode::End]);
    assert_eq!(app.step(), recording(&app).steps.len() - 1);
    assert_snapshot!("steps_end_80x24", screen(&mut app, 80, 24));
}

#[test]
fn help_lists_the_keys() {
    let mut app = app_for(Path::new(SCENE));
    press(&mut app, &[Char('?')]);
    assert!(app.help_open());
    assert_snapshot!("help_80x24", screen(&mut app, 80, 24));
    // It scrolls to the keys that do not fit.
    press(&mut app, &[KeyCode::PageDown; 6]);
    assert!(app.help_open());
    let end = screen(&mut app, 80, 24);
    assert!(
        end.contains("pick the pixel a lesson or question names"),
        "{end}"
    );
    assert!(end.contains("quit (q!: without saving)"), "{end}");
    let effects = press(&mut app, &[Char('x')]);
    assert!(!app.help_open(), "any key closes help");
    assert!(effects.is_empty(), "and does not quit");
    press(&mut app, &[Char('?')]);
    assert!(
        press(&mut app, &[Char('q')]).is_empty(),
        "q closes the help, not the inspector"
    );
    assert!(!app.help_open());
    assert_eq!(press(&mut app, &[Char('q')]), [Effect::Quit]);
}

#[test]
fn the_key_bar_shows_the_focused_panels_keys() {
    let mut app = app_for(Path::new(SCENE));
    let bar = |app: &mut App| screen(app, 120, 40).lines().last().unwrap().to_string();
    assert!(bar(&mut app).contains("hjkl  pixel"), "{}", bar(&mut app));
    press(&mut app, &[Tab]);
    assert!(bar(&mut app).contains("⏎  expand"), "{}", bar(&mut app));
    press(&mut app, &[Char('d'), Tab, Tab, Tab]);
    assert_eq!(app.focus(), Focus::Preview);
    assert!(bar(&mut app).contains("+ -  zoom"), "{}", bar(&mut app));
}

#[test]
fn too_small_asks_for_room() {
    let mut app = app_for(Path::new(SCENE));
    assert_snapshot!("too_small_50x12", screen(&mut app, 50, 12));
}

#[test]
fn broken_edit_keeps_the_last_good_scene_and_shows_the_error() {
    // In target/, so that the screen shows a short relative path.
    let dir = tempfile::Builder::new()
        .prefix("reload-")
        .tempdir_in("target")
        .unwrap();
    let here = std::env::current_dir().unwrap();
    let folder = dir.path().strip_prefix(here).unwrap().to_path_buf();
    let path = folder.join("reload.toml");
    let good = std::fs::read_to_string(SCENE).unwrap();
    std::fs::write(&path, &good).unwrap();
    let mut app = app_for(&path);
    let mut watch = FileWatch::new(app.state().source.clone());
    pick_glass(&mut app);
    let before = recording(&app).tree.clone();
    std::fs::write(&path, good.replace("radius = 0.8", "radius = -0.8")).unwrap();
    reload(&mut app, &mut watch);
    assert!(app.state().reload_error.is_some());
    assert_eq!(recording(&app).tree, before, "the last good scene stays");
    assert_eq!(app.state().cursor, (250, 180));
    // The screen names the scratch folder, random in its last six letters.
    let shown =
        screen(&mut app, 80, 24).replace(&*folder.to_string_lossy(), "target/reload-XXXXXX");
    assert_snapshot!("reload_error_80x24", shown);
    // Fixing the file clears the error and keeps the picked pixel.
    std::fs::write(&path, good.replace("radius = 0.8", "radius = 0.7")).unwrap();
    reload(&mut app, &mut watch);
    assert!(app.state().reload_error.is_none());
    assert_eq!(app.state().cursor, (250, 180));
    assert_ne!(recording(&app).tree, before, "the new scene is traced");
}

#[test]
fn the_status_line_says_while_the_scene_is_read_again() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("s.toml");
    let good = std::fs::read_to_string(SCENE).unwrap();
    std::fs::write(&path, &good).unwrap();
    let mut app = app_for(&path);
    let mut watch = FileWatch::new(app.state().source.clone());
    let reading = "changed on disk: reading it again…";
    assert!(!screen(&mut app, 120, 40).contains(reading));
    std::fs::write(&path, good.replace("radius = 0.8", "radius = 0.7")).unwrap();
    // What the watch's thread says once it sees the change, before it reads the scene.
    let mut said = Vec::new();
    let result = watch.poll_with(|| {
        said.push(Msg::Rereading {
            source: app.state().source.clone(),
        })
    });
    assert_eq!(said.len(), 1);
    for msg in said {
        app.handle(msg);
    }
    let shown = screen(&mut app, 120, 40);
    assert!(shown.contains(reading), "{shown}");
    let source = app.state().source.clone();
    app.handle(Msg::Reloaded {
        source,
        result: result.expect("the file changed"),
    });
    let shown = screen(&mut app, 120, 40);
    assert!(
        !shown.contains(reading) && shown.contains("reloaded "),
        "{shown}"
    );
}

#[test]
fn a_reload_of_a_lesson_left_since_is_ignored() {
    let mut app = app_for(Path::new(SCENE));
    let other = SceneSource::Lesson(3);
    let result = other.load().map(Box::new);
    app.handle(Msg::Reloaded {
        source: other,
        result,
    });
    assert_eq!(
        app.state().scene.objects.len(),
        3,
        "still the Whitted scene"
    );
    assert!(app.state().message.is_none());
}

#[test]
fn arrows_move_the_cursor_and_stop_at_the_edge() {
    let mut app = app_for(Path::new(SCENE));
    press(&mut app, &[KeyCode::Left, Char('h'), KeyCode::Up]);
    assert_eq!(app.state().cursor, (198, 149));
    shift(&mut app, 'K', 100);
    assert_eq!(app.state().cursor, (198, 0));
    // The tree always belongs to the picked pixel.
    assert_eq!(recording(&app).tree.pixel, [198, 0]);
}

#[test]
fn a_click_picks_the_pixel_under_it_and_a_second_click_its_other_half() {
    let mut app = app_for(Path::new(SCENE));
    screen(&mut app, 120, 40);
    let preview = inner(app.areas().unwrap().preview);
    let pixels = app.state().preview.as_ref().unwrap();
    // A 4:3 image in a 64-cell-wide panel: 64×48 preview pixels.
    assert_eq!((pixels.width, pixels.height), (64, 48));
    let (col, row) = (preview.x + 10, preview.y + 5);
    click(&mut app, col, row);
    // The centre of preview pixel (10, 10): ((10 + ½) 400/64, (10 + ½) 300/48) = 65.63.
    assert_eq!(app.state().cursor, (65, 65));
    click(&mut app, col, row);
    // The bottom half, preview pixel (10, 11): (11 + ½) 300/48 = 71.88.
    assert_eq!(app.state().cursor, (65, 71));
    click(&mut app, col, row);
    assert_eq!(app.state().cursor, (65, 65), "and back to the top half");
}

#[test]
fn a_click_in_the_tree_selects_the_row_and_a_second_click_expands_it() {
    let mut app = app_for(Path::new(SCENE));
    pick_glass(&mut app);
    screen(&mut app, 120, 40);
    let tree = inner(app.areas().unwrap().tree);
    // Rows: [0] primary, [1] [2] shadows, [3] reflected.
    click(&mut app, tree.x + 6, tree.y + 3);
    assert_eq!((app.focus(), app.selected_ray()), (Focus::Tree, 3));
    let rows = |app: &mut App| screen(app, 120, 40).matches("] shadow").count();
    let before = rows(&mut app);
    click(&mut app, tree.x + 6, tree.y + 3);
    assert!(
        rows(&mut app) > before,
        "the reflected ray's shadow rays show"
    );
}

#[test]
fn the_picked_pixel_is_painted_in_its_opposite_colour() {
    use ratatui::style::Color;
    let mut app = app_for(Path::new(SCENE));
    app.resize(120, 40);
    app.work_here();
    let mut terminal = Terminal::new(TestBackend::new(120, 40)).unwrap();
    terminal.draw(|frame| app.draw(frame)).unwrap();
    let pixels = app.state().preview.as_ref().unwrap();
    let (px, py) = app.state().cursor_in_preview(pixels);
    let [r, g, b] = pixels.get(px, py);
    let opposite = |c: u8| if c > 127 { 0 } else { 255 };
    let cell = &terminal.backend().buffer()[(1 + px as u16, 1 + (py / 2) as u16)];
    let painted = if py % 2 == 0 { cell.fg } else { cell.bg };
    assert_eq!(painted, Color::Rgb(opposite(r), opposite(g), opposite(b)));
    // Its neighbour keeps the traced colour.
    let [r, g, b] = pixels.get(px + 1, py);
    let next = &terminal.backend().buffer()[(2 + px as u16, 1 + (py / 2) as u16)];
    assert_eq!(
        if py % 2 == 0 { next.fg } else { next.bg },
        Color::Rgb(r, g, b)
    );
}

#[test]
fn the_ui_computes_nothing_events_ask_for_jobs() {
    // Opening the inspector, picking a pixel and resizing only ask for work; the workers
    // (here: `work_here`) do it, and the app takes their answers.
    let source = SceneSource::File(PathBuf::from(SCENE));
    let scene = source.load().unwrap();
    let mut app = App::new(source, scene, None, ColorMode::TrueColor);
    assert!(app.state().recording.is_none(), "nothing traced yet");
    app.resize(120, 40);
    let mut terminal = Terminal::new(TestBackend::new(120, 40)).unwrap();
    terminal.draw(|frame| app.draw(frame)).unwrap();
    assert!(
        terminal
            .backend()
            .to_string()
            .contains("tracing pixel 200,150…")
    );
    let effects = app.take_effects();
    let jobs: Vec<&str> = effects
        .iter()
        .map(|e| match e {
            Effect::Tree(job) => {
                assert_eq!((job.pixel, job.budget), ((200, 150), Some(TREE_BUDGET)));
                "tree"
            }
            Effect::Preview(_) => "preview",
            _ => "other",
        })
        .collect();
    assert_eq!(jobs, ["tree", "preview"]);
    assert!(app.state().recording.is_none() && app.state().preview.is_none());
    // An answer to a job that is no longer the newest is dropped.
    let Effect::Tree(first) = &effects[0] else {
        unreachable!()
    };
    let stale = Msg::tree(first, first.run(&Progress::default()));
    press(&mut app, &[KeyCode::Right]);
    assert_eq!(recording(&app).tree.pixel, [201, 150]);
    app.handle(stale);
    assert_eq!(
        recording(&app).tree.pixel,
        [201, 150],
        "the stale tree is ignored"
    );
}

#[test]
fn a_pixel_past_the_work_budget_stops_and_says_so_and_f_traces_it_all() {
    // Glass inside glass inside a mirror, at the deepest max depth, with many lights.
    let mut text = String::from(
        "[camera]\neye = [0, 0, 0]\nlook_at = [0, 0, -1]\nwidth = 8\nheight = 6\n[render]\nmax_depth = 16\n[materials.glass]\nreflection = 0.4\ntransmission = 0.6\nior = 1.0\n",
    );
    for r in [3, 4, 5, 6, 7] {
        text += &format!("[[spheres]]\ncenter = [0, 0, 0]\nradius = {r}\nmaterial = \"glass\"\n");
    }
    text += "[[spheres]]\ncenter = [0, 0, 0]\nradius = 10\nmaterial = { reflection = 1.0 }\n";
    for i in 0..100 {
        text += &format!("[[lights]]\nposition = [{}, 1, 1]\n", f64::from(i) * 0.1);
    }
    let scene = raytree::Scene::parse("bomb.toml", &text).unwrap();
    let source = SceneSource::File(PathBuf::from("bomb.toml"));
    let mut app = App::new(source, scene, Some((4, 3)), ColorMode::TrueColor);
    app.work_here();
    let tree = &recording(&app).tree;
    assert!(tree.unfinished, "the budget stopped it");
    // Drawn without its preview, which is not the point here (and costs a while).
    app.resize(120, 40);
    app.take_effects();
    let mut terminal = Terminal::new(TestBackend::new(120, 40)).unwrap();
    terminal.draw(|frame| app.draw(frame)).unwrap();
    let text = terminal.backend().to_string();
    assert!(
        text.contains("cut by the work budget: F traces all of it"),
        "{text}"
    );
    assert!(
        text.contains("(stopped at the work budget, not the image's)"),
        "{text}"
    );
    app.key(KeyEvent::new(Char('F'), KeyModifiers::SHIFT));
    let effects = app.take_effects();
    let Some(Effect::Tree(job)) = effects.first() else {
        panic!("F asks for a tree: {effects:?}")
    };
    assert_eq!(job.budget, None, "the full computation");
    // Calling it off stops it at once (the worker does so when another pixel is asked for).
    let progress = Progress::default();
    progress
        .cancel
        .store(true, std::sync::atomic::Ordering::Relaxed);
    let recording = &job.run(&progress).samples[0];
    assert!(recording.tree.unfinished && recording.tree.nodes().len() < 10);
}

#[test]
fn f_says_when_the_whole_tree_is_traced_and_a_tree_listing_its_first_rays_says_so() {
    let mut app = app_for(Path::new(SCENE));
    app.key(KeyEvent::new(Char('F'), KeyModifiers::SHIFT));
    let effects = app.take_effects();
    let Some(Effect::Tree(job)) = effects.first() else {
        panic!("F asks for a tree: {effects:?}")
    };
    let (x, y) = app.state().cursor;
    assert!(
        app.state()
            .message
            .as_deref()
            .unwrap()
            .starts_with("tracing all of pixel")
    );
    let mut traced = job.run(&Progress::default());
    let rays = traced.samples[0].tree.nodes().len();
    // Its answer (the same tree as before: a whole one) ends the message.
    app.handle(Msg::TreeTraced {
        id: job.id,
        recording: Box::new(traced.clone()),
        faces: Vec::new(),
    });
    assert_eq!(
        app.state().message.as_deref(),
        Some(format!("traced all of pixel {x},{y}: {rays} rays").as_str())
    );
    // A tree past the most rays a tree keeps says the rest are not listed.
    traced.samples[0].tree.truncated = true;
    app.key(KeyEvent::new(Char('F'), KeyModifiers::SHIFT));
    let Some(Effect::Tree(job)) = app.take_effects().into_iter().next() else {
        panic!("a tree job")
    };
    app.handle(Msg::TreeTraced {
        id: job.id,
        recording: Box::new(traced),
        faces: Vec::new(),
    });
    let shown = screen(&mut app, 120, 40);
    assert!(
        shown.contains("only the first 20000 rays (and 200000 object")
            && shown.contains("are listed: the rest were traced"),
        "{shown}"
    );
}

#[test]
fn the_next_lesson_is_opened_off_the_ui_thread_and_switched_to() {
    let source = SceneSource::Lesson(4);
    let scene = source.load().unwrap();
    let mut app = App::new(source, scene, None, ColorMode::TrueColor);
    app.work_here();
    app.key(KeyEvent::new(Char(']'), KeyModifiers::NONE));
    // The key asks for the lesson; the scene is the old one until it is loaded.
    assert_eq!(app.state().scene.lesson.as_ref().unwrap().number, 4);
    let effects = app.take_effects();
    assert_eq!(effects, [Effect::Open(SceneSource::Lesson(5))]);
    let result = SceneSource::Lesson(5).load().map(Box::new);
    app.handle(Msg::Opened {
        source: SceneSource::Lesson(5),
        result,
    });
    let others = app.work_here();
    assert_eq!(others, [Effect::Watch(SceneSource::Lesson(5))]);
    assert_eq!(app.state().scene.lesson.as_ref().unwrap().number, 5);
    assert_eq!(recording(&app).tree.pixel, [200, 150]);
}

#[test]
fn the_steps_follow_the_selected_ray_and_the_tree_stays_open_from_pixel_to_pixel() {
    let mut app = app_for(Path::new(SCENE));
    pick_glass(&mut app);
    press(&mut app, &[Tab]);
    // Select the refracted ray: the step-through jumps to its first step.
    let refracted = recording(&app).tree.root.refracted.as_deref().unwrap().id;
    app.act(raytree::app::tui::Action::SelectRay(refracted));
    let step = recording(&app).steps[app.step()];
    assert_eq!(step.node, refracted);
    assert_eq!(
        app.step(),
        recording(&app)
            .steps
            .iter()
            .position(|s| s.node == refracted)
            .unwrap()
    );
    // Stepping moves the selection to the step's ray.
    press(&mut app, &[Char('n'), Char('n'), Char('n')]);
    let stepped = recording(&app).steps[app.step()].node;
    assert_eq!(app.selected_ray(), stepped);
    // N and P walk the rays in the order traced.
    app.act(raytree::app::tui::Action::SelectRay(refracted));
    app.key(KeyEvent::new(Char('N'), KeyModifiers::SHIFT));
    assert_eq!(app.selected_ray(), refracted + 1);
    app.key(KeyEvent::new(Char('P'), KeyModifiers::SHIFT));
    assert_eq!(app.selected_ray(), refracted);
    // At the last step, the root's colour returned, no ray begins later: N leaves the
    // step-through there, where the ray after the root by number would take it back.
    let last = recording(&app).steps.len() - 1;
    app.act(raytree::app::tui::Action::GoToStep(last));
    assert_eq!(app.selected_ray(), 0);
    app.key(KeyEvent::new(Char('N'), KeyModifiers::SHIFT));
    assert_eq!((app.step(), app.selected_ray()), (last, 0));
    // Within a ray, N goes to the next ray to begin after the step shown.
    let child = recording(&app)
        .steps
        .iter()
        .position(|s| s.node == 1)
        .unwrap();
    app.act(raytree::app::tui::Action::GoToStep(child + 1));
    let shown = recording(&app).steps[child + 1].node;
    app.key(KeyEvent::new(Char('N'), KeyModifiers::SHIFT));
    let next = app.selected_ray();
    let begins = recording(&app)
        .steps
        .iter()
        .position(|s| s.node == next)
        .unwrap();
    assert!(next > shown && begins > child + 1, "{next} at {begins}");
    app.act(raytree::app::tui::Action::SelectRay(refracted));
    // Everything open, then the next pixel: still everything open, the same ray selected.
    app.key(KeyEvent::new(Char('*'), KeyModifiers::SHIFT));
    let all = |app: &mut App| screen(app, 120, 80).matches("] ").count();
    let open_here = all(&mut app);
    press(&mut app, &[Tab, Tab, Tab, KeyCode::Right]);
    assert_eq!(app.state().cursor, (251, 180));
    let path = |app: &App| recording(app).tree.path_of(app.selected_ray());
    assert_eq!(
        path(&app),
        Some(raytree::tree::RayPath(vec![
            raytree::tree::Branch::Refracted
        ]))
    );
    assert!(all(&mut app) >= open_here - 2, "the tree stayed open");
    // `-` closes it to the primary ray.
    press(&mut app, &[Tab, Char('-')]);
    assert_eq!(app.selected_ray(), 0);
    let text = screen(&mut app, 120, 40);
    assert!(text.contains("▸ [0] primary"), "{text}");
    assert!(!text.contains("[1] shadow d1"), "{text}");
}

#[test]
fn a_probe_pixel_says_its_note_in_place_of_the_last_message() {
    let mut app = common::app_on(SceneSource::Lesson(8), None, ColorMode::TrueColor);
    app.say("a long message about the pixel left behind, which would take the status line's rows");
    press(&mut app, &[Char('g'), Char('g')]);
    assert_eq!(app.state().cursor, (230, 200));
    assert_eq!(app.state().message, None);
    // At 80 × 24 the whole note shows, to its end.
    let shown = screen(&mut app, 80, 24);
    let flat: String = shown
        .lines()
        .map(|l| l.trim_matches('"').trim_end())
        .collect::<Vec<_>>()
        .join(" ");
    assert!(flat.contains("probe 2/4: in the penumbra"), "{shown}");
    assert!(flat.contains("share of the unshadowed one"), "{shown}");
}

#[test]
fn g_goes_on_from_the_probe_the_cursor_is_on_and_capital_g_back() {
    // Lesson 18 opens on its first probe's pixel: the first g goes to the second.
    let source = SceneSource::Lesson(18);
    let probes = source.load().unwrap().lesson.unwrap().probes;
    let mut app = common::app_on(source.clone(), None, ColorMode::TrueColor);
    assert_eq!(app.state().cursor, probes[0].pixel);
    press(&mut app, &[Char('g')]);
    assert_eq!(app.state().cursor, probes[1].pixel);
    // Opened on the last probe's pixel, g goes round to the first.
    let last = probes.last().unwrap().pixel;
    let mut app = common::app_on(source, Some(last), ColorMode::TrueColor);
    press(&mut app, &[Char('g')]);
    assert_eq!(app.state().cursor, probes[0].pixel);
    // G goes back, round to the last from the first.
    press(&mut app, &[Char('G')]);
    assert_eq!(app.state().cursor, last);
    press(&mut app, &[Char('G')]);
    assert_eq!(app.state().cursor, probes[probes.len() - 2].pixel);
}

#[test]
fn a_status_line_wrapped_by_words_gets_the_rows_it_needs() {
    // Messages of words that leave the ends of rows empty: counted by characters they
    // would fit a row fewer than they take, and their last word would be cut.
    for n in 8..20 {
        let mut app = app_for(Path::new(SCENE));
        let words: Vec<String> = (0..n)
            .map(|i| format!("word{i}-{}", "x".repeat(i % 9)))
            .collect();
        app.say(format!("{} finis", words.join(" ")));
        let shown = screen(&mut app, 80, 24);
        assert!(shown.contains("finis"), "{n} words\n{shown}");
    }
}

#[test]
fn a_probe_opens_its_whole_tree() {
    let source = SceneSource::Lesson(20);
    let scene = source.load().unwrap();
    let mut app = App::new(source, scene, None, ColorMode::TrueColor);
    app.work_here();
    press(&mut app, &[Char('g')]);
    let rays = recording(&app).tree.nodes().len();
    let shown = screen(&mut app, 160, 200);
    let rows = shown.matches("] ").count();
    assert!(rows >= rays.min(150), "{rows} of {rays} rays shown");
}
