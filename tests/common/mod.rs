//! What the inspector's tests share: an app driven by keys and clicks with the jobs it
//! asks for done in place (as its background would), and its screen as text, or as text
//! with a map of its styles.

// Each test crate uses some of these, none all.
#![allow(dead_code)]

use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::buffer::Buffer;
use ratatui::crossterm::event::{
    Event, KeyCode, KeyEvent, KeyModifiers, MouseButton, MouseEvent, MouseEventKind,
};
use ratatui::style::{Color, Modifier, Style};
use raytree::app::preview::ColorMode;
use raytree::app::source::SceneSource;
use raytree::app::tui::{App, Effect, FileWatch, Msg};
use std::path::{Path, PathBuf};

/// The inspector on `source` at `pixel` (None: the centre), its first tree traced.
pub fn app_on(source: SceneSource, pixel: Option<(u32, u32)>, mode: ColorMode) -> App {
    let scene = source.load().unwrap_or_else(|e| panic!("{e}"));
    let mut app = App::new(source, scene, pixel, mode);
    app.work_here();
    app
}

/// The inspector on a scene file, in 24-bit colour.
pub fn app_for(path: &Path) -> App {
    app_on(
        SceneSource::File(PathBuf::from(path)),
        None,
        ColorMode::TrueColor,
    )
}

/// Press keys; what the app asks for besides tracing.
pub fn press(app: &mut App, keys: &[KeyCode]) -> Vec<Effect> {
    let mut effects = Vec::new();
    for &code in keys {
        app.key(KeyEvent::new(code, KeyModifiers::NONE));
        effects.extend(app.work_here());
    }
    effects
}

/// Press a shifted letter `times` times.
pub fn shift(app: &mut App, c: char, times: usize) {
    for _ in 0..times {
        app.key(KeyEvent::new(KeyCode::Char(c), KeyModifiers::SHIFT));
        app.work_here();
    }
}

/// A left click at a cell of the screen.
pub fn click(app: &mut App, column: u16, row: u16) {
    mouse(app, MouseEventKind::Down(MouseButton::Left), column, row);
}

/// The wheel turned once over a cell of the screen.
pub fn wheel(app: &mut App, down: bool, column: u16, row: u16) {
    let kind = if down {
        MouseEventKind::ScrollDown
    } else {
        MouseEventKind::ScrollUp
    };
    mouse(app, kind, column, row);
}

fn mouse(app: &mut App, kind: MouseEventKind, column: u16, row: u16) {
    app.handle(Msg::Input(Event::Mouse(MouseEvent {
        kind,
        column,
        row,
        modifiers: KeyModifiers::NONE,
    })));
    app.work_here();
}

/// The app drawn on a `width` × `height` terminal, after the preview for that size.
pub fn draw(app: &mut App, width: u16, height: u16) -> Buffer {
    app.resize(width, height);
    app.work_here();
    let mut terminal = Terminal::new(TestBackend::new(width, height)).unwrap();
    terminal.draw(|frame| app.draw(frame)).unwrap();
    terminal.backend().buffer().clone()
}

/// The screen's text.
pub fn screen(app: &mut App, width: u16, height: u16) -> String {
    text(&draw(app, width, height))
}

/// A buffer's text, a quoted line per row (as ratatui's TestBackend shows it, so that
/// trailing blanks show).
pub fn text(buffer: &Buffer) -> String {
    let width = usize::from(buffer.area.width);
    let mut out = String::new();
    for row in buffer.content.chunks(width) {
        out.push('"');
        let mut skip = 0;
        for cell in row {
            // A wide character's second cell holds nothing of its own.
            if skip > 0 {
                skip -= 1;
                continue;
            }
            out.push_str(cell.symbol());
            skip = ratatui::text::Span::raw(cell.symbol())
                .width()
                .saturating_sub(1);
        }
        out.push_str("\"\n");
    }
    out
}

/// The screen's text, then a map of its styles: a letter for each style a cell has,
/// blank for the default and `#` for the picture's own colours (the preview's pixels,
/// the tree's swatches), then what each letter stands for. Focus, selection and the
/// absence of colour show in it.
pub fn styled(app: &mut App, width: u16, height: u16) -> String {
    styled_buffer(&draw(app, width, height))
}

/// [`styled`] of a buffer.
pub fn styled_buffer(buffer: &Buffer) -> String {
    let width = buffer.area.width;
    let mut letters: Vec<Style> = Vec::new();
    const NAMES: &str = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
    let mut map = String::new();
    for row in buffer.content.chunks(usize::from(width)) {
        map.push('"');
        for cell in row {
            let style = cell.style();
            let picture = |c: Option<Color>| matches!(c, Some(Color::Rgb(..) | Color::Indexed(_)));
            let mark = if picture(style.fg) || picture(style.bg) {
                '#'
            } else if describe(style).is_empty() {
                ' '
            } else {
                let at = letters.iter().position(|s| *s == style).unwrap_or_else(|| {
                    letters.push(style);
                    letters.len() - 1
                });
                NAMES.chars().nth(at).unwrap_or('?')
            };
            map.push(mark);
        }
        map.push_str("\"\n");
    }
    let mut legend = String::new();
    for (letter, style) in NAMES.chars().zip(&letters) {
        legend += &format!("{letter}: {}\n", describe(*style));
    }
    format!("{}\n{map}\n{legend}", text(buffer))
}

/// A style in words: `fg Yellow, bg Reset, bold reversed`.
fn describe(style: Style) -> String {
    let mut parts = Vec::new();
    if let Some(fg) = style.fg.filter(|c| *c != Color::Reset) {
        parts.push(format!("fg {fg:?}"));
    }
    if let Some(bg) = style.bg.filter(|c| *c != Color::Reset) {
        parts.push(format!("bg {bg:?}"));
    }
    let modifiers = style.add_modifier;
    for (flag, name) in [
        (Modifier::BOLD, "bold"),
        (Modifier::DIM, "dim"),
        (Modifier::ITALIC, "italic"),
        (Modifier::UNDERLINED, "underlined"),
        (Modifier::REVERSED, "reversed"),
    ] {
        if modifiers.contains(flag) {
            parts.push(name.to_string());
        }
    }
    parts.join(", ")
}

/// The part of `buffer` inside `area`, as a buffer of its own.
pub fn crop(buffer: &Buffer, area: ratatui::layout::Rect) -> Buffer {
    let mut out = Buffer::empty(ratatui::layout::Rect::new(0, 0, area.width, area.height));
    for y in 0..area.height {
        for x in 0..area.width {
            out[(x, y)] = buffer[(area.x + x, area.y + y)].clone();
        }
    }
    out
}

/// The line (counted from 1) and text of the face of tests/scenes/terrain.obj that makes
/// its triangle `k`: every face of that file is a triangle, so it is the file's face k + 1.
pub fn terrain_face(k: usize) -> (usize, String) {
    let obj = std::fs::read_to_string("tests/scenes/terrain.obj").unwrap();
    let (line, face) = obj
        .lines()
        .enumerate()
        .filter(|(_, l)| l.starts_with("f "))
        .nth(k)
        .expect("the terrain has that many triangles");
    (line + 1, face.to_string())
}

/// What the watch on `app`'s files reports now (it must see a change), handed to the
/// app, and the jobs it asks for done.
pub fn reload(app: &mut App, watch: &mut FileWatch) {
    let result = watch.poll().expect("a file changed");
    let source = app.state().source.clone();
    app.handle(Msg::Reloaded { source, result });
    app.work_here();
}
