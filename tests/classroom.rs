//! The inspector as a class sees it: where the panels go at 80×24 and 160×50, a focus
//! that shows with and without colour, the numbers in view, messages that are never cut,
//! the whole-image debug views and a renderer's reference image. The snapshots here
//! record style as well as text (see `common::styled`).

mod common;

use common::{
    app_for, app_on, click, crop, draw, press, reload, screen, styled, styled_buffer, text, wheel,
};
use insta::assert_snapshot;
use ratatui::buffer::Buffer;
use ratatui::crossterm::event::KeyCode::{self, Char, Down, Enter, Esc, Tab};
use ratatui::layout::Rect;
use ratatui::style::Color;
use raytree::app::output::OutputPath;
use raytree::app::preview::ColorMode;
use raytree::app::reference::ReferenceImage;
use raytree::app::render::{render, write_png};
use raytree::app::source::SceneSource;
use raytree::app::tui::{App, Effect, Focus, Shows, Tab as Shown};
use raytree::app::view::View;
use std::path::Path;

const SCENE: &str = "tests/scenes/whitted.toml";

/// Lesson 20 on its first probe pixel, the glass sphere, its whole tree open.
fn whitted_probe() -> App {
    let mut app = app_on(SceneSource::Lesson(20), None, ColorMode::TrueColor);
    press(&mut app, &[Char('g')]);
    assert_eq!(app.state().cursor, (255, 150));
    app
}

#[test]
fn start_screens() {
    let mut app = app_for(Path::new(SCENE));
    assert_snapshot!("start_80x24", styled(&mut app, 80, 24));
    assert_snapshot!("start_160x50", styled(&mut app, 160, 50));
}

#[test]
fn the_preview_fills_its_panel_at_the_images_aspect() {
    let mut app = app_for(Path::new(SCENE));
    draw(&mut app, 120, 40);
    let inside = raytree::app::tui::inner(app.areas().unwrap().preview);
    let pixels = app.state().preview.as_ref().unwrap();
    // 4:3 at 120×40: as wide as the panel, every cell two preview pixels.
    assert_eq!(u32::from(inside.width), pixels.width);
    assert!(pixels.width >= 60, "{}", pixels.width);
    assert_eq!(
        pixels.height,
        (f64::from(pixels.width) * 0.75).round() as u32
    );
    assert!(pixels.height.div_ceil(2) <= u32::from(inside.height));
    assert!(
        pixels.facts.iter().all(|f| f.samples == 9),
        "3 × 3 samples each"
    );
}

#[test]
fn a_picked_pixel_with_its_numbers_in_view() {
    let mut app = whitted_probe();
    let shown = styled(&mut app, 160, 50);
    // The tree's rows carry their key numbers, the details the quadratic.
    assert!(
        shown.contains("[0] primary d1: hit glass t=3.740 Δ=2.587 n=1.000→1.500"),
        "{shown}"
    );
    assert!(shown.contains("b² − 4ac = 2.587 > 0"), "{shown}");
    assert!(
        shown.contains("probe 1/4: the hollow"),
        "the probe's note, while on it: {shown}"
    );
    assert_snapshot!("probe_160x50", shown);
}

#[test]
fn everything_expanded() {
    let mut app = whitted_probe();
    press(&mut app, &[Char('2'), Char('-'), Char('*')]);
    assert_snapshot!("expanded_80x24", styled(&mut app, 80, 24));
}

/// For each panel focused in turn (by its number key): the rows of the screen that hold
/// panels' top borders, where the focused one is marked, and the key bar.
fn focus_rows(app: &mut App, width: u16, height: u16, keys: &[char]) -> String {
    let mut out = String::new();
    for &key in keys {
        press(app, &[Char(key)]);
        let buffer = draw(app, width, height);
        let tops: Vec<u16> = (0..height)
            .filter(|&y| (0..width).any(|x| matches!(buffer[(x, y)].symbol(), "┌" | "┏")))
            .chain([height - 1])
            .collect();
        let mut rows = Buffer::empty(Rect::new(0, 0, width, tops.len() as u16));
        for (i, &y) in tops.iter().enumerate() {
            let row = crop(&buffer, Rect::new(0, y, width, 1));
            for x in 0..width {
                rows[(x, i as u16)] = row[(x, 0)].clone();
            }
        }
        out += &format!(
            "focus after `{key}`: {:?}\n{}\n",
            app.focus(),
            styled_buffer(&rows)
        );
    }
    out
}

#[test]
fn the_focused_panel_and_its_keys() {
    let mut app = whitted_probe();
    let small = focus_rows(&mut app, 80, 24, &['1', '2', '3', '4', '5']);
    assert_snapshot!("focus_80x24", small);
    let large = focus_rows(&mut app, 160, 50, &['1', '2', '3', '4', '5']);
    assert_snapshot!("focus_160x50", large);
}

#[test]
fn without_colour() {
    let mut app = app_on(
        SceneSource::File(SCENE.into()),
        Some((250, 180)),
        ColorMode::Plain,
    );
    press(&mut app, &[Tab, Down]);
    let buffer = draw(&mut app, 80, 24);
    let colours = |c: Color| c != Color::Reset;
    assert!(
        !buffer
            .content
            .iter()
            .any(|c| colours(c.fg) || colours(c.bg)),
        "no colour at all"
    );
    assert_snapshot!("no_color_80x24", styled(&mut app, 80, 24));
}

/// A pinned tree, compared after an edit of the scene file, in the full width.
#[test]
fn the_comparison_takes_the_full_width() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("pin.toml");
    let text = std::fs::read_to_string("lessons/06-shadows.toml").unwrap();
    std::fs::write(&path, &text).unwrap();
    let source = SceneSource::File(path.clone());
    let mut watch = raytree::app::tui::FileWatch::new(source.clone());
    let mut app = app_on(source.clone(), Some((250, 60)), ColorMode::TrueColor);
    press(&mut app, &[Char('c')]);
    let said = app.state().message.clone().unwrap_or_default();
    assert!(
        said.starts_with(
            "pinned the tree of pixel 250,60: a change of the scene (an edit, or its file saved)"
        ),
        "{said}"
    );
    std::fs::write(&path, text.replace("[render]\n", "[render]\nepsilon = 0\n")).unwrap();
    reload(&mut app, &mut watch);
    assert_eq!(app.tab(), Shown::Compare);
    assert!(app.state().reload_error.is_none());
    let comparison = app.state().comparison.as_ref().map(|c| c.text());
    let comparison = comparison.unwrap_or_default();
    assert!(
        comparison.contains("first difference: step 11"),
        "{comparison}"
    );
    draw(&mut app, 160, 50);
    let areas = app.areas().unwrap();
    assert_eq!(areas.tabs.width, 160, "the comparison has the whole width");
    let shown = styled(&mut app, 160, 50).replace(&*dir.path().to_string_lossy(), "TMP");
    assert_snapshot!("compare_160x50", shown);
}

#[test]
fn a_long_message_wraps_instead_of_being_cut() {
    let mut app = app_for(Path::new(SCENE));
    press(&mut app, &[Char('w')]);
    let message = app.state().message.clone().unwrap();
    assert!(message.len() > 80, "{message}");
    let shown = styled(&mut app, 80, 24);
    // The status line takes three rows for it, the key bar still below.
    let rows: Vec<&str> = shown.lines().skip(20).take(4).collect();
    assert!(rows[0].contains("│ w  "), "{shown}");
    assert!(rows[2].contains("SCENE --reference THEIRS.png"), "{shown}");
    assert!(rows[3].contains("hjkl  pixel"), "{shown}");
    // The preview's bottom border is under it: the column's tick is on the row above.
    assert!(rows[..3].iter().all(|r| !r.contains('▲')), "{shown}");
    assert!(shown.lines().nth(19).unwrap().contains('▲'), "{shown}");
    assert_snapshot!("message_80x24", shown);
    // And `m` lists it among the recent messages.
    press(&mut app, &[Char('m')]);
    assert!(screen(&mut app, 80, 24).contains("Recent messages"));
}

/// A reference image: raytree's own render of the scene with two pixels changed, the
/// red of (123, 45) by 40 and the green of (300, 200) by 10.
fn reference_image(dir: &Path) -> ReferenceImage {
    let scene = SceneSource::File(SCENE.into()).load().unwrap();
    let mut image = render(&scene, &|| {});
    let at = |x: usize, y: usize| (y * 400 + x) * 3;
    let by = |v: u8, d: u8| if v > 255 - d { v - d } else { v + d };
    image.rgb[at(123, 45)] = by(image.rgb[at(123, 45)], 40);
    image.rgb[at(300, 200) + 1] = by(image.rgb[at(300, 200) + 1], 10);
    let path = dir.join("theirs.png");
    write_png(&image, &OutputPath::new(&path, "png").unwrap()).unwrap();
    ReferenceImage::load(&path).unwrap()
}

#[test]
fn the_debug_views_and_the_reference() {
    let dir = tempfile::tempdir().unwrap();
    let mut app = app_on(SceneSource::File(SCENE.into()), None, ColorMode::Plain);
    app.compare_with(reference_image(dir.path()));
    app.work_here();
    let Some(Ok(difference)) = &app.state().difference else {
        panic!("compared: {:?}", app.state().difference);
    };
    assert_eq!(difference.differing, 2);
    assert_eq!(difference.worst.map(|w| w.at), Some((123, 45)));
    // The status line says so from the start.
    let said = app.state().message.clone().unwrap_or_default();
    assert!(said.contains("2 pixels differ, most at 123,45"), "{said}");
    // Every view in turn, the preview's panel as text (its ramp) with its legend.
    let mut shown = String::new();
    for _ in 0..6 {
        press(&mut app, &[Char('v')]);
        let buffer = draw(&mut app, 80, 24);
        let preview = crop(&buffer, app.areas().unwrap().preview);
        shown += &format!("{}:\n{}\n", app.state().shows.name(), text(&preview));
    }
    assert_eq!(app.state().shows, Shows::Reference);
    assert_snapshot!("views_80x24", shown);
    // `w` picks the pixel that differs most.
    press(&mut app, &[Char('w')]);
    assert_eq!(app.state().cursor, (123, 45));
    assert_eq!(recording_pixel(&app), [123, 45]);
    // An edit's answer stays on the status line when the comparison is made again.
    let keys: Vec<_> = ":set materials.glass.ior 1.3"
        .chars()
        .map(Char)
        .chain([Enter])
        .collect();
    press(&mut app, &keys);
    app.work_here();
    let said = app.state().message.clone().unwrap_or_default();
    assert!(said.starts_with("set materials.glass.ior 1.3"), "{said}");
    // A view's legend on the preview's bottom border keeps clear of the column's tick,
    // wherever the tick is.
    press(&mut app, &[Esc]);
    for moves in [Char('H'), Char('L'), Char('L')] {
        press(&mut app, &[moves; 20]);
        let buffer = draw(&mut app, 120, 40);
        let area = app.areas().unwrap().preview;
        let border = text(&crop(
            &buffer,
            Rect {
                y: area.bottom() - 1,
                height: 1,
                ..area
            },
        ));
        let legend = &app.state().picture.as_ref().unwrap().legend;
        let start: String = legend.chars().take(12).collect();
        let chars: Vec<char> = border.chars().collect();
        let tick = chars.iter().position(|&c| c == '▲').expect("the tick");
        let beside = [chars[tick - 1], chars[tick + 1]];
        assert!(
            border.contains(&start) && !beside.iter().any(|c| c.is_alphanumeric()),
            "{border}"
        );
    }
}

fn recording_pixel(app: &App) -> [u32; 2] {
    app.state().recording.as_ref().unwrap().tree.pixel
}

#[test]
fn a_view_renders_at_full_resolution_as_the_preview_paints_it() {
    // The normals of the whole image and of the preview come from the same facts.
    let scene = SceneSource::File(SCENE.into()).load().unwrap();
    let stop = std::sync::atomic::AtomicBool::new(false);
    let (image, legend) =
        raytree::app::render::render_view(&scene, View::Normals, &|| {}, &stop).unwrap();
    assert!(legend.starts_with("normals:"));
    // The top left corner is sky: no hit, black; the floor's normal is +y: green.
    assert_eq!(image.rgb[..3], [0, 0, 0]);
    let at = (290 * 400 + 200) * 3;
    assert_eq!(image.rgb[at..at + 3], [128, 255, 128]);
}

#[test]
fn esc_closes_and_never_quits() {
    let mut app = app_for(Path::new(SCENE));
    draw(&mut app, 120, 40);
    assert!(
        press(&mut app, &[Esc]).is_empty(),
        "nothing open: Esc does nothing"
    );
    press(&mut app, &[Char('2'), Char('z')]);
    assert!(app.zoomed());
    assert_eq!(
        app.areas().unwrap().tree.width,
        120,
        "the tree takes the screen"
    );
    assert!(press(&mut app, &[Esc]).is_empty());
    assert!(!app.zoomed(), "Esc gives the screen back");
    press(&mut app, &[Char('?')]);
    assert!(press(&mut app, &[Esc]).is_empty());
    assert!(!app.help_open(), "Esc closes the help");
    assert_eq!(press(&mut app, &[Char('q')]), [Effect::Quit]);
}

#[test]
fn a_click_focuses_a_panel_and_the_wheel_scrolls_what_it_is_over() {
    let mut app = whitted_probe();
    draw(&mut app, 120, 40);
    let areas = app.areas().unwrap();
    // A click on the details focuses them.
    click(&mut app, areas.details.x + 3, areas.details.y + 3);
    assert_eq!(app.focus(), Focus::Details);
    // The wheel over the tree moves its selection, and the focus stays.
    let before = app.selected_ray();
    wheel(&mut app, true, areas.tree.x + 5, areas.tree.y + 3);
    assert_eq!(app.selected_ray(), before + 1);
    assert_eq!(app.focus(), Focus::Details);
    // A click on a tree row selects that row's ray.
    click(&mut app, areas.tree.x + 12, areas.tree.y + 4);
    assert_eq!(app.focus(), Focus::Tree);
    assert_eq!(app.selected_ray(), 3, "the fourth row: [3] reflected");
}

#[test]
fn home_and_end_scroll_the_lesson_to_its_top_and_end() {
    let mut app = app_on(SceneSource::Lesson(8), None, ColorMode::TrueColor);
    press(&mut app, &[Char('5'), KeyCode::End]);
    let end = screen(&mut app, 80, 24);
    // The last exercise ends the text, and the page holds its last line.
    assert!(
        end.contains("each N.") && end.contains("Home End  top/end"),
        "{end}"
    );
    assert!(!end.contains("The paper names two kinds"), "{end}");
    // Down past the end stays there; Home goes back to the top.
    press(&mut app, &[Down, Down]);
    assert_eq!(screen(&mut app, 80, 24), end);
    press(&mut app, &[KeyCode::Home]);
    assert!(screen(&mut app, 80, 24).contains("The paper names two kinds"));
}

#[test]
fn the_lessons_pseudo_code_keeps_its_indent_on_a_narrow_panel() {
    let mut app = app_on(SceneSource::Lesson(9), None, ColorMode::TrueColor);
    press(&mut app, &[Char('5'), Down, Down, Down, Down, Down, Down]);
    let shown = screen(&mut app, 80, 24);
    // The line goes on two columns under its indent, and `rRay   =` keeps its spaces.
    assert!(
        shown.contains("┃    if depth < maxDepth and the   ┃"),
        "{shown}"
    );
    assert!(
        shown.contains("┃      object is reflective:       ┃"),
        "{shown}"
    );
    assert!(
        shown.contains("┃        rRay   = ray from point   ┃"),
        "{shown}"
    );
}

#[test]
fn number_keys_go_to_panels_and_tabs() {
    let mut app = whitted_probe();
    draw(&mut app, 80, 24);
    let go = |app: &mut App, key: char| {
        press(app, &[Char(key)]);
        (app.focus(), app.tab())
    };
    assert_eq!(go(&mut app, '2'), (Focus::Tree, Shown::Lesson));
    // At 80×24 the details are a tab.
    assert_eq!(go(&mut app, '3'), (Focus::Tabs, Shown::Details));
    assert_eq!(go(&mut app, '4'), (Focus::Tabs, Shown::Steps));
    assert_eq!(go(&mut app, '5'), (Focus::Tabs, Shown::Lesson));
    // Nothing pinned: 6 says so and stays.
    assert_eq!(go(&mut app, '6'), (Focus::Tabs, Shown::Lesson));
    assert!(
        app.state()
            .message
            .as_deref()
            .unwrap()
            .contains("nothing is pinned")
    );
    assert_eq!(go(&mut app, '1'), (Focus::Preview, Shown::Lesson));
}

/// Every question of every lesson, asked in the inspector at 80×24, shows whole on the
/// status line, its last words and the keys after them (the panels of text end above
/// it). No quiz is finished, so no progress is kept.
#[test]
fn every_lessons_questions_show_whole_at_80x24() {
    for lesson in raytree::lesson::all() {
        let questions = lesson.scene().unwrap().lesson.unwrap().questions;
        let mut app = app_on(
            SceneSource::Lesson(lesson.number),
            None,
            ColorMode::TrueColor,
        );
        press(&mut app, &[Char('Q')]);
        for (i, q) in questions.iter().enumerate() {
            let shown = screen(&mut app, 80, 24);
            // The status line's rows: those under the panels' bottom borders.
            let lines: Vec<&str> = shown.lines().collect();
            let panels_end = lines
                .iter()
                .rposition(|l| l.contains('┘') || l.contains('┛'));
            // (Each line of `screen` is quoted.)
            let status: Vec<&str> = lines[panels_end.unwrap() + 1..]
                .iter()
                .map(|l| l.trim_matches('"'))
                .collect();
            let status = status.join(" ");
            let status = status.split_whitespace().collect::<Vec<_>>().join(" ");
            // The prompt's last words, blanked as the panels are; then the keys.
            let ask = raytree::quiz::plain(&q.ask);
            let last: Vec<&str> = ask.split_whitespace().rev().take(2).collect();
            let words_shown = last
                .iter()
                .all(|w| w.chars().any(|c| c.is_ascii_digit()) || shown.contains(w));
            // Its number whole too: no later answer of the same pixel blanks a word of it.
            let number = format!("Question {} of {}", i + 1, questions.len());
            assert!(
                words_shown
                    && status.contains(&number)
                    && status.contains("? for the answer")
                    && !status.contains('…'),
                "lesson {} question {}:\n{shown}",
                lesson.number,
                i + 1
            );
            // Nor does the status line show the answer (a sample's weight, a colour).
            let scene = SceneSource::Lesson(lesson.number)
                .load_with(&q.set)
                .unwrap();
            let answer = raytree::quiz::answer(&scene, q);
            if let Ok(raytree::quiz::Answer {
                value: raytree::quiz::Value::Number(x),
                ..
            }) = answer
            {
                let shown_as = raytree::tree::number(x);
                assert!(
                    !status.contains(&format!(" {shown_as} ")),
                    "lesson {} question {} shows its answer {shown_as}: {status}",
                    lesson.number,
                    i + 1
                );
            }
            if i + 1 < questions.len() {
                // An answer of the kind asked for (another is asked for again): for a
                // word, the right one, as a question may offer only some.
                let guess = match &answer {
                    Ok(raytree::quiz::Answer {
                        value: raytree::quiz::Value::Word(word),
                        ..
                    }) => word.as_str(),
                    _ => "0",
                };
                let mut keys: Vec<_> = guess.chars().map(Char).collect();
                keys.extend([Enter, Char('Q')]);
                press(&mut app, &keys);
            }
        }
    }
}
