//! Whole inspector screens on ratatui's TestBackend, driven by key events.

use insta::assert_snapshot;
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::crossterm::event::{
    Event, KeyCode, KeyEvent, KeyModifiers, MouseButton, MouseEvent, MouseEventKind,
};
use raytree::app::preview::ColorMode;
use raytree::app::source::SceneSource;
use raytree::app::tui::{App, Effect, FileWatch, Focus, Msg, inner};
use std::path::{Path, PathBuf};

const SCENE: &str = "tests/scenes/whitted.toml";

fn app_for(path: &Path) -> App {
    let source = SceneSource::File(PathBuf::from(path));
    let scene = source.load().unwrap_or_else(|e| panic!("{e}"));
    App::new(source, scene, None, ColorMode::TrueColor)
}

fn press(app: &mut App, keys: &[KeyCode]) {
    for &code in keys {
        app.key(KeyEvent::new(code, KeyModifiers::NONE));
    }
}

fn shift(app: &mut App, c: char, times: usize) {
    for _ in 0..times {
        app.key(KeyEvent::new(KeyCode::Char(c), KeyModifiers::SHIFT));
    }
}

fn screen(app: &mut App, width: u16, height: u16) -> String {
    app.resize(width, height);
    let mut terminal = Terminal::new(TestBackend::new(width, height)).unwrap();
    terminal.draw(|frame| app.draw(frame)).unwrap();
    terminal.backend().to_string()
}

fn click(app: &mut App, column: u16, row: u16) {
    app.handle(Msg::Input(Event::Mouse(MouseEvent {
        kind: MouseEventKind::Down(MouseButton::Left),
        column,
        row,
        modifiers: KeyModifiers::NONE,
    })));
}

use KeyCode::{Char, Down, Enter, Tab};

#[test]
fn start_screen() {
    let mut app = app_for(Path::new(SCENE));
    assert_snapshot!("start_80x24", screen(&mut app, 80, 24));
    assert_snapshot!("start_120x40", screen(&mut app, 120, 40));
}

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
    let mut seen = vec![app.focus()];
    for _ in 0..4 {
        press(&mut app, &[Tab]);
        seen.push(app.focus());
    }
    assert_eq!(
        seen,
        [
            Focus::Preview,
            Focus::Tree,
            Focus::Notes,
            Focus::Steps,
            Focus::Preview
        ]
    );
    app.key(KeyEvent::new(KeyCode::BackTab, KeyModifiers::SHIFT));
    assert_eq!(app.focus(), Focus::Steps);
}

#[test]
fn blocked_shadow_details() {
    let mut app = app_for(Path::new(SCENE));
    // To the floor in the mirror's shadow, (100,170).
    shift(&mut app, 'H', 10);
    shift(&mut app, 'J', 2);
    assert_eq!(app.state().cursor, (100, 170));
    press(&mut app, &[Tab, Down]);
    let tree = &app.state().recording.tree;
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
    let step = app.state().recording.steps[12];
    assert_eq!(
        app.selected_ray(),
        step.node,
        "stepping selects the step's ray"
    );
    assert_snapshot!("steps_midway_120x40", screen(&mut app, 120, 40));
    press(&mut app, &[Char('p'), Char('p')]);
    assert_eq!(app.step(), 10);
    press(&mut app, &[KeyCode::End]);
    assert_eq!(app.step(), app.state().recording.steps.len() - 1);
    assert_snapshot!("steps_end_80x24", screen(&mut app, 80, 24));
}

#[test]
fn help_lists_the_keys() {
    let mut app = app_for(Path::new(SCENE));
    press(&mut app, &[Char('?')]);
    assert!(app.help_open());
    assert_snapshot!("help_80x24", screen(&mut app, 80, 24));
    // It scrolls to the keys that do not fit.
    press(&mut app, &[KeyCode::PageDown, KeyCode::PageDown]);
    assert!(app.help_open());
    assert!(screen(&mut app, 80, 24).contains("select the ray under the pointer"));
    press(&mut app, &[Char('x')]);
    assert!(!app.help_open(), "any key closes help");
    assert!(app.take_effects().is_empty(), "and does not quit");
    press(&mut app, &[Char('q')]);
    assert_eq!(app.take_effects(), [Effect::Quit]);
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

/// What the watch on `app`'s file reports now, handed to the app.
fn reload(app: &mut App, watch: &mut FileWatch) {
    let result = watch.poll().expect("the file changed");
    let source = app.state().source.clone();
    app.handle(Msg::Reloaded { source, result });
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
    let before = app.state().recording.tree.clone();
    std::fs::write(&path, good.replace("radius = 0.8", "radius = -0.8")).unwrap();
    reload(&mut app, &mut watch);
    assert!(app.state().reload_error.is_some());
    assert_eq!(
        app.state().recording.tree,
        before,
        "the last good scene stays"
    );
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
    assert_ne!(
        app.state().recording.tree,
        before,
        "the new scene is traced"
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
    assert_eq!(app.state().recording.tree.pixel, [198, 0]);
}

#[test]
fn a_click_picks_the_pixel_under_it_and_a_second_click_its_other_half() {
    let mut app = app_for(Path::new(SCENE));
    screen(&mut app, 120, 40);
    let preview = inner(app.areas().unwrap().preview);
    let pixels = app.state().preview.as_ref().unwrap();
    // A 4:3 image in a 58×19-cell panel: 51×38 preview pixels.
    assert_eq!((pixels.width, pixels.height), (51, 38));
    let (col, row) = (preview.x + 10, preview.y + 5);
    click(&mut app, col, row);
    assert_eq!(
        app.state().cursor,
        (82, 82),
        "the centre of preview pixel (10, 10)"
    );
    click(&mut app, col, row);
    assert_eq!(
        app.state().cursor,
        (82, 90),
        "the bottom half: preview pixel (10, 11)"
    );
    click(&mut app, col, row);
    assert_eq!(app.state().cursor, (82, 82), "and back to the top half");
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
fn drawing_traces_nothing() {
    // The preview is traced when the size is known (a resize), not when a frame is drawn.
    let mut app = app_for(Path::new(SCENE));
    assert!(app.state().preview.is_none());
    let mut terminal = Terminal::new(TestBackend::new(120, 40)).unwrap();
    terminal.draw(|frame| app.draw(frame)).unwrap();
    assert!(
        app.state().preview.is_none(),
        "draw took &self and traced nothing"
    );
    app.resize(120, 40);
    assert!(app.state().preview.is_some());
}
