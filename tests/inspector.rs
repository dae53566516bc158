//! Whole inspector screens on ratatui's TestBackend, driven by key events.

use insta::assert_snapshot;
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
use raytree::lesson::SceneSource;
use raytree::preview::ColorMode;
use raytree::scene::Scene;
use raytree::tui::{App, Focus};
use std::path::{Path, PathBuf};

const SCENE: &str = "tests/scenes/whitted.toml";

fn app_for(path: &str) -> App {
    let scene = Scene::load(Path::new(path)).unwrap_or_else(|e| panic!("{e}"));
    App::new(
        SceneSource::File(PathBuf::from(path)),
        scene,
        ColorMode::TrueColor,
    )
}

fn press(app: &mut App, keys: &[KeyCode]) {
    for &code in keys {
        app.on_key(KeyEvent::new(code, KeyModifiers::NONE));
    }
}

fn shift(app: &mut App, c: char, times: usize) {
    for _ in 0..times {
        app.on_key(KeyEvent::new(KeyCode::Char(c), KeyModifiers::SHIFT));
    }
}

fn screen(app: &mut App, width: u16, height: u16) -> String {
    let mut terminal = Terminal::new(TestBackend::new(width, height)).unwrap();
    terminal.draw(|frame| app.draw(frame)).unwrap();
    terminal.backend().to_string()
}

use KeyCode::{Char, Down, Enter, Tab};

#[test]
fn start_screen() {
    let mut app = app_for(SCENE);
    assert_snapshot!("start_80x24", screen(&mut app, 80, 24));
    assert_snapshot!("start_120x40", screen(&mut app, 120, 40));
}

/// From the centre (200,150) to the glass sphere at (250,180) with Shift+L and Shift+J.
fn pick_glass(app: &mut App) {
    shift(app, 'L', 5);
    shift(app, 'J', 3);
    assert_eq!(app.cursor, (250, 180));
}

#[test]
fn reflected_and_refracted_children_expanded() {
    let mut app = app_for(SCENE);
    pick_glass(&mut app);
    press(&mut app, &[Tab]);
    assert_eq!(app.focus, Focus::Tree);
    // Rows: [0] primary, [1] [2] shadows, [3] reflected, [6] refracted.
    press(
        &mut app,
        &[Down, Down, Down, Enter, Down, Down, Down, Enter],
    );
    assert_eq!(app.tree_view.selected, 6);
    assert_snapshot!("glass_expanded_120x40", screen(&mut app, 120, 40));
}

#[test]
fn blocked_shadow_details() {
    let mut app = app_for(SCENE);
    // To the floor in the mirror's shadow, (100,170).
    shift(&mut app, 'H', 10);
    shift(&mut app, 'J', 2);
    assert_eq!(app.cursor, (100, 170));
    press(&mut app, &[Tab, Down]);
    let node = app.recording.tree.node(app.tree_view.selected).unwrap();
    assert_eq!(node.outcome, raytree::raytree::Outcome::Blocked);
    assert_snapshot!("blocked_shadow_120x40", screen(&mut app, 120, 40));
    assert_snapshot!("blocked_shadow_80x24", screen(&mut app, 80, 24));
}

#[test]
fn midway_through_the_steps() {
    let mut app = app_for(SCENE);
    pick_glass(&mut app);
    press(&mut app, &[Char('n'); 12]);
    assert_eq!(app.step, 12);
    let step = app.recording.steps[12];
    assert_eq!(
        app.tree_view.selected, step.node,
        "stepping selects the step's ray"
    );
    assert_snapshot!("steps_midway_120x40", screen(&mut app, 120, 40));
    press(&mut app, &[Char('p'), Char('p')]);
    assert_eq!(app.step, 10);
    press(&mut app, &[KeyCode::End]);
    assert_eq!(app.step, app.recording.steps.len() - 1);
    assert_snapshot!("steps_end_80x24", screen(&mut app, 80, 24));
}

#[test]
fn help_lists_the_keys() {
    let mut app = app_for(SCENE);
    press(&mut app, &[Char('?')]);
    assert!(app.help);
    assert_snapshot!("help_80x24", screen(&mut app, 80, 24));
    press(&mut app, &[Char('x')]);
    assert!(!app.help && !app.quit, "any key closes help");
}

#[test]
fn too_small_asks_for_room() {
    let mut app = app_for(SCENE);
    assert_snapshot!("too_small_50x12", screen(&mut app, 50, 12));
}

#[test]
fn broken_edit_keeps_the_last_good_scene_and_shows_the_error() {
    let dir = Path::new("target/inspector-test");
    std::fs::create_dir_all(dir).unwrap();
    let path = dir.join("reload.toml");
    let good = std::fs::read_to_string(SCENE).unwrap();
    std::fs::write(&path, &good).unwrap();
    let mut app = app_for(path.to_str().unwrap());
    pick_glass(&mut app);
    let before = app.recording.tree.clone();
    std::fs::write(&path, good.replace("radius = 0.8", "radius = -0.8")).unwrap();
    app.poll_file();
    assert!(app.reload_error.is_some());
    assert_eq!(app.recording.tree, before, "the last good scene stays");
    assert_eq!(app.cursor, (250, 180));
    assert_snapshot!("reload_error_80x24", screen(&mut app, 80, 24));
    // Fixing the file clears the error and keeps the picked pixel.
    std::fs::write(&path, good.replace("radius = 0.8", "radius = 0.7")).unwrap();
    app.poll_file();
    assert!(app.reload_error.is_none());
    assert_eq!(app.cursor, (250, 180));
    assert_ne!(app.recording.tree, before, "the new scene is traced");
}

#[test]
fn arrows_move_the_cursor_and_stop_at_the_edge() {
    let mut app = app_for(SCENE);
    press(&mut app, &[KeyCode::Left, Char('h'), KeyCode::Up]);
    assert_eq!(app.cursor, (198, 149));
    shift(&mut app, 'K', 100);
    assert_eq!(app.cursor, (198, 0));
    // The tree always belongs to the picked pixel.
    assert_eq!(app.recording.tree.pixel, [198, 0]);
}

#[test]
fn a_click_picks_the_pixel_under_it_and_a_second_click_its_other_half() {
    use ratatui::crossterm::event::{MouseButton, MouseEvent, MouseEventKind};
    use ratatui::layout::Rect;
    use raytree::tui::{Panels, inner};
    let mut app = app_for(SCENE);
    screen(&mut app, 120, 40);
    let preview = inner(Panels::of(Rect::new(0, 0, 120, 40)).unwrap().preview);
    let pixels = app.preview.as_ref().unwrap();
    // A 4:3 image in a 58×19-cell panel: 51×38 preview pixels.
    assert_eq!((pixels.width, pixels.height), (51, 38));
    let click = MouseEvent {
        kind: MouseEventKind::Down(MouseButton::Left),
        column: preview.x + 10,
        row: preview.y + 5,
        modifiers: KeyModifiers::NONE,
    };
    app.on_mouse(click, preview);
    assert_eq!(app.cursor, (82, 82), "the centre of preview pixel (10, 10)");
    app.on_mouse(click, preview);
    assert_eq!(
        app.cursor,
        (82, 90),
        "the bottom half: preview pixel (10, 11)"
    );
    app.on_mouse(click, preview);
    assert_eq!(app.cursor, (82, 82), "and back to the top half");
}

#[test]
fn the_picked_pixel_is_painted_in_its_opposite_colour() {
    use ratatui::style::Color;
    let mut app = app_for(SCENE);
    let mut terminal = Terminal::new(TestBackend::new(120, 40)).unwrap();
    terminal.draw(|frame| app.draw(frame)).unwrap();
    let pixels = app.preview.as_ref().unwrap();
    let (px, py) = app.cursor_in_preview(pixels);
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
