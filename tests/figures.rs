//! Seeing the rays: the inspector's ray diagram, comparing trees, and SVG figures.

mod common;

use common::{press, screen};
use insta::assert_snapshot;
use ratatui::crossterm::event::{
    Event, KeyCode, KeyModifiers, MouseButton, MouseEvent, MouseEventKind,
};
use raytree::app::preview::ColorMode;
use raytree::app::source::SceneSource;
use raytree::app::svg;
use raytree::app::tui::{Action, App, DiagramLayout, Msg, inner};
use raytree::diagram::{self, Figure, Section, View};
use raytree::scene::{Override, Scene};
use raytree::tree::{RayTree, Recording, TreeDiff, diff_recordings};
use std::process::Command;

fn lesson(n: u32) -> Scene {
    SceneSource::Lesson(n).load().unwrap()
}

/// The inspector on lesson `n` at `pixel`, 120×40, with the diagram shown.
fn diagram_app(n: u32, pixel: (u32, u32)) -> App {
    let mut app = App::new(
        SceneSource::Lesson(n),
        lesson(n),
        Some(pixel),
        ColorMode::TrueColor,
    );
    app.resize(120, 40);
    key(&mut app, KeyCode::Char('d'));
    assert!(app.diagram_shown());
    app
}

/// A key, and the jobs it asks for done here (as the background would).
fn key(app: &mut App, code: KeyCode) {
    press(app, &[code]);
}

#[test]
fn diagram_of_a_reflection() {
    // Lesson 9, probe 3: big mirror ball, small one, and back.
    let mut app = diagram_app(9, (196, 146));
    assert_snapshot!("diagram_reflection_120x40", screen(&mut app, 120, 40));
}

#[test]
fn diagram_of_a_refraction_with_total_internal_reflection() {
    let mut app = diagram_app(11, (200, 130));
    // Select the ray that is totally reflected inside the prism: it is highlighted and
    // labelled in full.
    let tir = app
        .state()
        .recording
        .as_ref()
        .unwrap()
        .tree
        .nodes()
        .into_iter()
        .find(|n| n.refraction.is_some_and(|r| r.total_internal_reflection))
        .and_then(|n| n.reflected.as_deref())
        .map(|n| n.id)
        .unwrap();
    app.act(Action::SelectRay(tir));
    let text = screen(&mut app, 120, 40);
    // Only the diagram (the left half of the top panel) labels it in full.
    let diagram: String = text
        .lines()
        .take(21)
        .map(|l| l.chars().take(60).collect::<String>())
        .collect();
    assert!(diagram.contains(&format!("[{tir}] refl")), "{text}");
    assert_snapshot!("diagram_tir_120x40", text);
}

#[test]
fn diagram_of_a_blocked_shadow_ray() {
    let mut app = diagram_app(6, (212, 87));
    assert_snapshot!("diagram_blocked_shadow_100x30", screen(&mut app, 100, 30));
}

#[test]
fn a_click_on_a_ray_in_the_diagram_selects_it() {
    let mut app = diagram_app(6, (212, 87));
    let panel = inner(app.areas().unwrap().preview);
    let layout = app.diagram_layout().unwrap();
    // The middle of the primary ray, in cells.
    let primary = layout
        .figures
        .iter()
        .find_map(|f| match f {
            Figure::Ray(r) if r.node == 0 => Some(r.from.lerp(r.to, 0.5)),
            _ => None,
        })
        .unwrap();
    let col = panel.x as f64
        + (primary.x - layout.x[0]) / (layout.x[1] - layout.x[0]) * panel.width as f64;
    let row = panel.y as f64
        + (layout.y[1] - primary.y) / (layout.y[1] - layout.y[0]) * panel.height as f64;
    app.act(Action::SelectRay(2));
    assert_eq!(app.selected_ray(), 2);
    app.handle(Msg::Input(Event::Mouse(MouseEvent {
        kind: MouseEventKind::Down(MouseButton::Left),
        column: col as u16,
        row: row as u16,
        modifiers: KeyModifiers::NONE,
    })));
    assert_eq!(app.selected_ray(), 0);
}

#[test]
fn zoom_pan_and_view_keys_change_the_diagram() {
    let mut app = diagram_app(6, (212, 87));
    let layout = |app: &App| app.diagram_layout().unwrap();
    let fitted = layout(&app);
    key(&mut app, KeyCode::Char('+'));
    let zoomed = layout(&app);
    let width = |l: &DiagramLayout| l.x[1] - l.x[0];
    assert!((width(&fitted) / width(&zoomed) - 1.25).abs() < 1e-9);
    key(&mut app, KeyCode::Right);
    assert!(layout(&app).x[0] > zoomed.x[0]);
    key(&mut app, KeyCode::Char('0'));
    assert_eq!(layout(&app).x, fitted.x);
    key(&mut app, KeyCode::Char('s'));
    assert_eq!(app.diagram().view, View::Top);
    // The cursor stays put while the diagram takes the arrows.
    assert_eq!(app.state().cursor, (212, 87));
}

#[test]
fn every_ray_of_a_tree_is_drawn() {
    let scene = lesson(15);
    let tree = RayTree::of_pixel(&scene, 160, 150);
    let section = Section::through(&scene, &tree, View::Side);
    let figures = diagram::figures(&scene, &tree, &section);
    let drawn: Vec<usize> = figures
        .iter()
        .filter_map(|f| match f {
            Figure::Ray(r) => Some(r.node),
            _ => None,
        })
        .collect();
    let traced: Vec<usize> = tree
        .nodes()
        .iter()
        .filter(|n| n.origin.is_some())
        .map(|n| n.id)
        .collect();
    assert_eq!(drawn, traced, "every traced ray, none of the cut ones");
}

fn recording(scene: &Scene, pixel: (u32, u32)) -> Recording {
    Recording::of_pixel(scene, pixel.0, pixel.1)
}

/// The diff of a pixel of `scene`, a lesson's, against the same with `set` made.
fn diff_with(scene: Scene, pixel: (u32, u32), set: &str) -> TreeDiff {
    let number = scene.lesson.as_ref().unwrap().number;
    let set: Override = set.parse().unwrap();
    let changed = SceneSource::Lesson(number).load_with(&[set]).unwrap();
    diff_recordings(
        &recording(&scene, pixel),
        "A",
        &recording(&changed, pixel),
        "B",
    )
}

#[test]
fn diff_finds_shadow_acne_as_a_self_hit_at_a_tiny_t() {
    let diff = diff_with(lesson(6), (250, 60), "render.epsilon=0");
    let (_, node) = diff.first.unwrap();
    assert_eq!(node, 1, "the first shadow ray");
    // The self-hit's t is rounding noise, and its digits show it for what it is.
    assert!(
        diff.text().contains("blocks at t1 = 1.356e-15"),
        "{}",
        diff.text()
    );
    assert_snapshot!("diff_acne", diff.text());
}

#[test]
fn diff_of_an_ior_change_is_a_different_refraction() {
    let diff = diff_with(lesson(10), (135, 150), "materials.glass.ior=1.0");
    assert!(
        diff.text().contains("Snell: n1 = 1.000, n2 = 1.500"),
        "{}",
        diff.text()
    );
    assert!(
        diff.text().contains("Snell: n1 = 1.000, n2 = 1.000"),
        "{}",
        diff.text()
    );
}

#[test]
fn a_narrow_comparison_gives_each_tree_half_its_width() {
    // The inspector's comparison at 80 columns: B's rays show beside A's, each cut.
    let diff = diff_with(lesson(10), (135, 150), "materials.glass.ior=1.3");
    let text = diff.text_within(80);
    let rows: Vec<&str> = text.lines().filter(|l| l.contains("] primary")).collect();
    assert_eq!(rows.len(), 1, "{text}");
    // Pointer and space, A's column of 37, two spaces, the sign, two spaces, then B.
    let chars: Vec<char> = rows[0].chars().collect();
    assert_eq!(chars[2 + 37 + 2], '≠', "{text}");
    let b_column: String = chars[2 + 37 + 5..].iter().collect();
    assert!(b_column.starts_with("[0] primary d1: hit"), "{text}");
    // Its lines, which the layout gives the comparison, whatever the width.
    assert_eq!(diff.line_count(), text.lines().count());
    assert_eq!(diff.line_count(), diff.text().lines().count());
    // raytree diff's text keeps A's column up to 72 wide.
    assert!(
        diff.text().lines().any(|l| l.chars().count() > 100),
        "{}",
        diff.text()
    );
}

#[test]
fn diff_pairs_rays_by_their_path_not_their_order() {
    use raytree::tree::{Mark, pair_rays};
    // Lesson 20's glass pixel with shadows off: every shadow ray goes, and with them the
    // ids of every later ray; the reflected and refracted rays are still the same rays.
    let a = recording(&lesson(20), (255, 150));
    let set: Override = "render.shadows=off".parse().unwrap();
    let b = recording(
        &SceneSource::Lesson(20).load_with(&[set]).unwrap(),
        (255, 150),
    );
    let rows = pair_rays(&a.tree, &b.tree);
    for row in &rows {
        let shadow = row
            .path
            .0
            .last()
            .is_some_and(|b| matches!(b, raytree::tree::Branch::Shadow(..)));
        if shadow {
            assert_eq!(row.mark, Mark::OnlyA, "{:?}", row.path);
            assert!(row.a.is_some() && row.b.is_none());
        } else {
            let (x, y) = (row.a.unwrap(), row.b.unwrap());
            assert_eq!(a.tree.path_of(x.id), b.tree.path_of(y.id), "paired by path");
            assert!(matches!(row.mark, Mark::Same | Mark::Below | Mark::Differs));
        }
    }
    // The primary ray computed the same numbers (its lights were unblocked either way),
    // so it is marked as the same ray with differences below, not as different.
    assert_eq!(rows[0].mark, Mark::Below);
    assert!(rows.iter().any(|r| r.mark == Mark::OnlyA));
    let text = diff_recordings(&a, "A", &b, "B").text();
    let primary = text.lines().find(|l| l.contains("[0] primary")).unwrap();
    assert!(primary.contains("  ↓  [0] primary"), "{primary}");
    assert!(
        text.contains("< only in A"),
        "the legend says what the marks mean"
    );
    assert!(
        rows.iter().all(|r| r.mark != Mark::OnlyB),
        "B has no ray A lacks"
    );
}

#[test]
fn the_same_scene_twice_has_no_difference() {
    let a = lesson(20);
    let r = recording(&a, (255, 150));
    let diff = diff_recordings(&r, "A", &r, "A again");
    assert!(diff.first.is_none());
    // Lesson 20 is anti-aliased: the recording is of the pixel's first primary ray.
    assert!(
        diff.text().ends_with("this ray's trees are the same\n"),
        "{}",
        diff.text()
    );
}

#[test]
fn svg_figures() {
    let scene = lesson(6);
    let tree = RayTree::of_pixel(&scene, 212, 87);
    assert_snapshot!("tree_svg", svg::tree_svg(&tree));
    let scene = lesson(11);
    let tree = RayTree::of_pixel(&scene, 200, 130);
    let figure = svg::diagram_svg(&scene, &tree, View::Side);
    assert!(figure.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\""));
    assert_eq!(
        figure.matches("<text").count(),
        figure.matches("</text>").count()
    );
    assert_everything_inside(&figure);
    assert!(
        figure.contains("sun (off the plane, beyond the view)"),
        "{figure}"
    );
    // The sun's mark lies on the shadow ray drawn to it, where it leaves the view.
    let mark = figure
        .lines()
        .find(|l| l.contains("r=\"5\" fill=\"#e6b800\""))
        .unwrap();
    let (x, y) = (
        attribute(mark, "cx").unwrap(),
        attribute(mark, "cy").unwrap(),
    );
    let on_a_ray = figure.lines().filter(|l| l.starts_with("<line")).any(|l| {
        let [x1, y1, x2, y2] = ["x1", "y1", "x2", "y2"].map(|a| attribute(l, a).unwrap());
        let (dx, dy) = (x2 - x1, y2 - y1);
        // The distance of the mark from the line's segment, in SVG pixels.
        let t = (((x - x1) * dx + (y - y1) * dy) / (dx * dx + dy * dy)).clamp(0.0, 1.0);
        (x1 + t * dx - x).hypot(y1 + t * dy - y) < 1.0
    });
    assert!(on_a_ray, "{mark}");
    assert_snapshot!("diagram_svg", figure);
    // Every lesson's probes: nothing is drawn outside the viewBox, whatever the scene.
    for lesson in raytree::lesson::all() {
        let scene = lesson.scene().unwrap();
        for probe in &scene.lesson.as_ref().unwrap().probes {
            let tree = RayTree::of_pixel(&scene, probe.pixel.0, probe.pixel.1);
            for view in [View::Side, View::Top] {
                assert_everything_inside(&svg::diagram_svg(&scene, &tree, view));
            }
        }
    }
}

/// The number after `name="` in an SVG element.
fn attribute(element: &str, name: &str) -> Option<f64> {
    let start = element.find(&format!(" {name}=\""))? + name.len() + 3;
    let end = start + element[start..].find('"')?;
    element[start..end].parse().ok()
}

/// Every line, mark and label of a diagram SVG lies inside its viewBox (a label's width
/// taken at 7.5 px a character); circles of objects may reach past it, and are clipped.
fn assert_everything_inside(svg: &str) {
    let first = svg.lines().next().unwrap();
    let width = attribute(first, "width").unwrap();
    let height = attribute(first, "height").unwrap();
    let inside = |x: f64, y: f64| (0.0..=width).contains(&x) && (0.0..=height).contains(&y);
    for element in svg.lines().skip(1) {
        if element.starts_with("<line") {
            for (x, y) in [("x1", "y1"), ("x2", "y2")] {
                let (x, y) = (
                    attribute(element, x).unwrap(),
                    attribute(element, y).unwrap(),
                );
                assert!(inside(x, y), "{element}");
            }
        } else if element.starts_with("<circle") && attribute(element, "r") == Some(5.0) {
            let (x, y) = (
                attribute(element, "cx").unwrap(),
                attribute(element, "cy").unwrap(),
            );
            assert!(inside(x, y), "{element}");
        } else if element.starts_with("<text") {
            let (x, y) = (
                attribute(element, "x").unwrap(),
                attribute(element, "y").unwrap(),
            );
            let text = &element[element.find('>').unwrap() + 1..element.rfind("</text>").unwrap()];
            let right = x + 7.5 * text.chars().count() as f64;
            assert!(inside(x, y) && right <= width + 1e-9, "{element}");
        }
    }
}

fn raytree(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_raytree"))
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn diff_and_diagram_commands() {
    let out = raytree(&[
        "diff",
        "--lesson",
        "14",
        "--pixel",
        "105,192",
        "--set",
        "render.shadows=opaque",
    ]);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("B: lessons/14-transparent-shadows.toml --set render.shadows=opaque"),
        "{text}"
    );
    assert!(
        text.contains("blocked by glass at t = 0.06195, lets through 0"),
        "{text}"
    );
    let out = raytree(&["diff", "--lesson", "14", "--pixel", "105,192"]);
    assert!(!out.status.success());
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("needs a second scene or at least one --set")
    );
    let out = raytree(&[
        "diff",
        "--lesson",
        "14",
        "--pixel",
        "1,1",
        "--set",
        "spheres.9.radius=1",
    ]);
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("index 9 is past the end"),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );

    let dir = tempfile::tempdir().unwrap();
    let svg_path = dir.path().join("fig.svg");
    let out = raytree(&[
        "diagram",
        "--lesson",
        "11",
        "--pixel",
        "200,130",
        "-o",
        svg_path.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        std::fs::read_to_string(&svg_path)
            .unwrap()
            .contains("[0] primary")
    );
    let out = raytree(&[
        "diagram",
        "--lesson",
        "11",
        "--pixel",
        "200,130",
        "-o",
        dir.path().join("fig.png").to_str().unwrap(),
    ]);
    assert!(
        String::from_utf8_lossy(&out.stderr)
            .contains("expected an output file name ending in .svg")
    );
    let out = raytree(&[
        "tree", "--lesson", "6", "--pixel", "212,87", "--format", "svg",
    ]);
    assert!(String::from_utf8_lossy(&out.stdout).contains("[2] shadow d1 → right"));
}

/// A distributed light is drawn as its surface, and its many shadow rays carry one label.
#[test]
fn distributed_lights_are_outlined_and_their_rays_labelled_once() {
    let scene = SceneSource::File("tests/scenes/soft-shadow.toml".into())
        .load()
        .unwrap();
    let tree = RayTree::of_pixel(&scene, 100, 100);
    let section = Section::through(&scene, &tree, View::Side);
    let figures = diagram::figures(&scene, &tree, &section);
    let outlines: Vec<(String, usize)> = figures
        .iter()
        .filter_map(|f| match f {
            Figure::Light { name, outline, .. } => Some((name.clone(), outline.len())),
            _ => None,
        })
        .collect();
    assert_eq!(
        outlines,
        [("tube".to_string(), 4), ("lamp".to_string(), 24)]
    );
    let shadow_rays: Vec<_> = figures
        .iter()
        .filter_map(|f| match f {
            Figure::Ray(r) if r.kind == raytree::trace::RayKind::Shadow => Some(r),
            _ => None,
        })
        .collect();
    let labelled = shadow_rays.iter().filter(|r| !r.grouped).count();
    // 16 rays to the tube and 9 to the lamp from the primary hit: one label each.
    assert!(shadow_rays.len() >= 25, "{}", shadow_rays.len());
    assert_eq!(
        labelled * 25,
        shadow_rays.len() * 2,
        "two labels per 25 rays"
    );
    let svg = svg::diagram_svg(&scene, &tree, View::Side);
    assert_eq!(svg.matches("<polygon").count(), 2, "{svg}");
}
