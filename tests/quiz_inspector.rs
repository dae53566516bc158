//! The lesson's questions in the inspector, on a test backend. Alone in its binary: it
//! points the data folder, where progress is kept, at a folder of its own.

mod common;

use common::{app_on, press, reload, screen};
use ratatui::crossterm::event::KeyCode::{Char, End, Enter, Esc};
use raytree::app::preview::ColorMode;
use raytree::app::source::SceneSource;
use raytree::app::tui::{Action, App, FileWatch};

/// Type `line` and Enter: a prediction, or a command after `:`.
fn type_line(app: &mut App, line: &str) {
    let keys: Vec<_> = line.chars().map(Char).chain([Enter]).collect();
    press(app, &keys);
}

/// Answer the next questions in turn: `Q`, then each guess.
fn answer(app: &mut App, guesses: &[&str]) {
    for guess in guesses {
        press(app, &[Char('Q')]);
        type_line(app, guess);
    }
}

/// In the inspector: `Q` picks the question's pixel and selects its ray, the answer is
/// blanked out of every panel until the prediction is typed, then shown with its step;
/// the score comes at the end.
#[test]
fn the_inspector_hides_the_answer_until_the_prediction_is_typed() {
    let data = tempfile::tempdir().unwrap();
    // SAFETY: this test is alone in its binary, so no other thread reads the environment.
    unsafe { std::env::set_var("XDG_DATA_HOME", data.path()) };
    let mut app = app_on(SceneSource::Lesson(2), None, ColorMode::TrueColor);
    press(&mut app, &[Char('Q')]);
    let asking = screen(&mut app, 160, 50);
    assert!(
        asking.contains("Question 1 of 4, ray primary, within 1%: "),
        "{asking}"
    );
    assert!(asking.contains("your prediction> "), "{asking}");
    // t0 = 4.607 is the answer: blanked in the details, where a, b and c, computed
    // before it, show.
    assert!(!asking.contains("4.607"), "{asking}");
    assert!(asking.contains("two roots: t0 = ▒▒▒▒▒▒ …"), "{asking}");
    assert!(asking.contains("c = |o − c|² − r² = 34.06"), "{asking}");
    // What the tracer computed from it would give it away (t1 with a and b, the hit
    // point's z, the ray's row): kept, as the pixel's colour is, in numbers and in bytes.
    for derived in ["7.394", "0.3931", "hit ball", "(0.2000, 0.7500, 0.3000)"] {
        assert!(!asking.contains(derived), "{derived}: {asking}");
    }
    assert!(asking.contains("[0] primary d1: ▒▒▒ "), "{asking}");
    assert!(asking.contains("▒▒▒ (until you predict)"), "{asking}");
    // The scene is not changed while the question waits: the changed tree would show
    // the answer. Looking around, the question is still said to wait.
    press(&mut app, &[Esc]);
    type_line(&mut app, ":set camera.eye=[0,0,3]");
    let refused = screen(&mut app, 160, 50);
    assert!(refused.contains("question 1 waits: Q"), "{refused}");
    assert!(
        refused.contains("a question waits for your prediction"),
        "{refused}"
    );
    assert_eq!(
        app.state().scene.camera.eye,
        glam::DVec3::new(0.0, 0.0, 5.0)
    );
    press(&mut app, &[Char('Q')]);
    assert!(asking.contains("colour ▒▒▒ = rgb ▒▒▒ "), "{asking}");
    // A slip is asked again, the answer still hidden; a decimal comma is a point.
    type_line(&mut app, "4.6.1");
    let slipped = screen(&mut app, 160, 50);
    assert!(
        slipped.contains("\"4.6.1\" is not a number: type one, such as 0.25 (or 0,25)"),
        "{slipped}"
    );
    assert!(slipped.contains("your prediction> "), "{slipped}");
    assert!(!slipped.contains("4.607"), "{slipped}");
    // The question is said again after the slip, and after a blank line alone.
    assert!(
        slipped.contains("(or 0,25) · Question 1 of 4, ray primary, within 1%:"),
        "{slipped}"
    );
    press(&mut app, &[Enter]);
    let blank = screen(&mut app, 160, 50);
    assert!(!blank.contains("is not a number"), "{blank}");
    assert!(
        blank.contains("Question 1 of 4, ray primary, within 1%: "),
        "{blank}"
    );
    assert!(blank.contains("your prediction> "), "{blank}");
    type_line(&mut app, "4,6");
    let revealed = screen(&mut app, 160, 50);
    assert!(
        revealed.contains("right: the tracer says 4.607"),
        "{revealed}"
    );
    // What to do next comes first, where a narrow status line still shows it. (The
    // status line's rows joined: it wraps.)
    let rows: Vec<&str> = revealed
        .lines()
        .map(|l| l.trim_matches('"').trim_end())
        .collect();
    let joined = rows.join(" ");
    assert!(
        joined.contains(
            "4.607 (4.60694597689) · Q for the next question; from step 2: test sphere ball"
        ),
        "{revealed}"
    );
    assert!(revealed.contains("t0 = 4.607"), "{revealed}");
    assert!(revealed.contains("t1 = 7.394"), "{revealed}");
    assert!(!revealed.contains("▒"), "{revealed}");
    assert!(
        revealed.contains("Step 2/"),
        "the step it comes from is shown: {revealed}"
    );
    // The next question moves to its pixel; a wrong guess is said so.
    press(&mut app, &[Char('Q')]);
    let second = screen(&mut app, 160, 50);
    assert!(second.contains("Question 2 of 4, ray primary"), "{second}");
    assert!(second.contains("Ray tree of pixel 316,92"), "{second}");
    // The lesson panel: the note of the question's probe pixel is about the numbers
    // kept (it compares them with the centre's), and every number the lesson quotes
    // from that pixel's tree is blanked; the other probes' notes show.
    press(&mut app, &[Esc, Char('5'), Char('z'), End]);
    let lesson = screen(&mut app, 160, 50);
    assert!(
        lesson.contains("2. 316,92: ▒▒▒ (until you predict)"),
        "{lesson}"
    );
    assert!(!lesson.contains("0.01% of the centre's"), "{lesson}");
    assert!(
        lesson.contains("the grazing probe's ▒▒▒▒▒▒ with"),
        "{lesson}"
    );
    // The first probe is the fourth question's pixel, its note the answer: kept too.
    assert!(
        lesson.contains("1. 40,250: ▒▒▒ (until you predict)"),
        "{lesson}"
    );
    assert!(
        lesson.contains("3. 245,226: the other side of the edge: b² − 4ac = -0.0003"),
        "{lesson}"
    );
    // Back to the question.
    press(&mut app, &[Char('z'), Char('Q')]);
    assert!(screen(&mut app, 160, 50).contains("your prediction> "));
    type_line(&mut app, "0.5");
    assert!(screen(&mut app, 160, 50).contains("not quite: the tracer says 9.623e-4"));
    for guess in ["32.3", "miss"] {
        press(&mut app, &[Char('Q')]);
        if guess == "miss" {
            // An outcome is decided by the ray's tests: only where the ray starts and
            // goes shows, not the discriminant's sign.
            let outcome = screen(&mut app, 160, 50);
            assert!(outcome.contains("origin (0, 0, 5.000)"), "{outcome}");
            assert!(!outcome.contains("-42.74"), "{outcome}");
        }
        type_line(&mut app, guess);
    }
    press(&mut app, &[Char('Q')]);
    let done = screen(&mut app, 160, 50);
    assert!(
        done.contains("quiz done: 3 of 4 right; so far in lesson 2: 3 of 4 right"),
        "{done}"
    );
    // A question about a child ray, lesson 9's first: the path weight of the second
    // reflected ray. Its row names it with its weight; the ray above it shows its steps
    // as far as the asked ray's making, not the colour it returns; the scene is not
    // changed (nor an edit undone) while the question waits.
    let mut app = app_on(SceneSource::Lesson(9), None, ColorMode::TrueColor);
    press(&mut app, &[Char('Q')]);
    let asking = screen(&mut app, 160, 50);
    assert!(asking.contains("[3] reflected d3 w0.8000: ▒▒▒"), "{asking}");
    // The blanked columns are said to be kept.
    assert!(
        asking.contains("▒▒ colours, ▒▒▒▒ shares: kept until you predict"),
        "{asking}"
    );
    press(&mut app, &[Esc, Char('P')]);
    let above = screen(&mut app, 160, 50);
    assert!(above.contains(" Details of [2] reflected ray "), "{above}");
    assert!(above.contains("nearest: small at t = 0.4755"), "{above}");
    assert!(above.contains("▒▒▒ (until you predict)"), "{above}");
    assert!(!above.contains("colour returned"), "{above}");
    press(&mut app, &[Char('u')]);
    assert!(
        screen(&mut app, 160, 50).contains("a question waits for your prediction"),
        "undo waits too"
    );
    // Nor does another pixel show (the next one's t is the answer, nearly), nor a debug
    // view (its scale gives the nearest t).
    app.act(Action::Pick(197, 146));
    assert_eq!(app.state().cursor, (196, 146));
    let said = |app: &App| app.state().message.clone().unwrap_or_default();
    assert!(said(&app).ends_with("other pixels show once it is answered"));
    press(&mut app, &[Char('v')]);
    assert!(said(&app).ends_with("the debug views show once it is answered"));
    // Stuck, the student asks for the answer: it is shown, and counts as not right.
    press(&mut app, &[Char('Q')]);
    assert!(said(&app).contains("? for the answer"), "{}", said(&app));
    type_line(&mut app, "?");
    let shown = screen(&mut app, 160, 50);
    assert!(
        shown.contains("no prediction: the tracer says 0.64"),
        "{shown}"
    );
    assert!(
        shown.contains("[3] reflected d3 w0.8000: hit big"),
        "{shown}"
    );
    // The third question is of the same pixel: the probe's note, which says its answer,
    // is kept.
    assert!(
        shown.contains("probe 3/3: ▒▒▒ (until you predict)"),
        "{shown}"
    );
    assert_eq!(app.state().quiz.as_ref().map(|q| q.right), Some(0));
    // A later question's answer does not show while an earlier one is asked: lesson
    // 17's first question is of (40, 30), its second and fourth of the edge pixel
    // (62, 30), whose probe's note gives both answers.
    let mut app = app_on(SceneSource::Lesson(17), None, ColorMode::TrueColor);
    press(&mut app, &[Char('Q'), Esc]);
    // Looking around, the question stays said, without the prediction line's keys.
    assert!(said(&app).starts_with("Question 1 of 4, ray primary, exactly: Inside the ball"));
    assert!(said(&app).ends_with("counts here too)?"), "{}", said(&app));
    let status = screen(&mut app, 160, 50);
    assert!(
        status.contains("question 1 waits: Q │ Question 1 of 4"),
        "{status}"
    );
    press(&mut app, &[Char('5'), Char('z'), End]);
    let lesson = screen(&mut app, 160, 50);
    for kept in [
        "1. 62,30: ▒▒▒ (until you predict)",
        "2. 40,30: ▒▒▒ (until you predict)",
    ] {
        assert!(lesson.contains(kept), "{lesson}");
    }
    assert!(lesson.contains("3. 10,10: background"), "{lesson}");
    // The second question answered, the edge pixel's tree shows; the weight of its
    // first ray, the fourth question's answer, is kept on the status line.
    press(&mut app, &[Char('z')]);
    answer(&mut app, &["4", "18"]);
    let second = screen(&mut app, 160, 50);
    assert!(second.contains("right: the tracer says"), "{second}");
    assert!(
        second.contains("ray 1 of 18 at (0, 0), weight ▒▒▒▒▒▒ "),
        "{second}"
    );
    assert!(!second.contains("0.06250"), "{second}");
    // The scene edited before the quiz: its tree's steps are not those the question was
    // answered in, so all of it is kept.
    let mut app = app_on(SceneSource::Lesson(2), None, ColorMode::TrueColor);
    type_line(&mut app, ":set spheres.0.radius 2");
    press(&mut app, &[Char('Q')]);
    let edited = screen(&mut app, 160, 50);
    assert!(edited.contains("▒▒▒ (until you predict)"), "{edited}");
    assert!(!edited.contains("test sphere ball"), "{edited}");
    // A question with --set is about the tree of its change, not the one shown: nothing
    // of that is kept (lesson 1's fourth question, fov = 90).
    let mut app = app_on(SceneSource::Lesson(1), None, ColorMode::TrueColor);
    // The first asks what the primary ray met: the edit panel does not offer the ball
    // (for an outcome, that would say it hit), until the answer; not even when it was
    // chosen there before the question.
    press(&mut app, &[Char('e'), Char('+')]);
    assert!(screen(&mut app, 160, 50).contains("Edit sphere ball"));
    press(&mut app, &[Char('Q'), Esc, Char('e')]);
    let edit = screen(&mut app, 160, 50);
    assert!(edit.contains("Edit render settings"), "{edit}");
    assert!(!edit.contains("Edit sphere ball"), "{edit}");
    // It says so, hit or miss, so that the settings it offers tell neither.
    assert!(
        edit.contains("the object the primary ray met: kept until you predict"),
        "{edit}"
    );
    press(&mut app, &[Char('Q')]);
    type_line(&mut app, "4");
    press(&mut app, &[Char('e')]);
    assert!(screen(&mut app, 160, 50).contains("Edit sphere ball"));
    answer(&mut app, &["0.1", "miss"]);
    press(&mut app, &[Char('Q')]);
    let set = screen(&mut app, 160, 50);
    assert!(set.contains("with --set camera.fov=90"), "{set}");
    assert!(!set.contains("until you predict"), "{set}");
    assert!(set.contains("test sphere ball"), "{set}");
    // A question with --set is answered in another tree than the one shown: its step is
    // named as of that tree, and the steps panel is not moved to the shown tree's step
    // of that number. Lesson 6's third question sets render.epsilon=0.
    let mut app = app_on(SceneSource::Lesson(6), None, ColorMode::TrueColor);
    answer(&mut app, &["0.5", "0.5"]);
    press(&mut app, &[Char('Q')]);
    type_line(&mut app, "blocked");
    let revealed = screen(&mut app, 160, 50);
    assert!(
        revealed.contains("blocked · Q for the next question; from step 12 of the tree"),
        "{revealed}"
    );
    assert!(
        !revealed.contains("Step 12/"),
        "the steps panel stays: {revealed}"
    );
    // A distributed light's shadow rays are traced after its N·L: a question about
    // N·L leaves their row out of the tree (lesson 8 with one more question).
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("08-soft-shadows.toml");
    let lesson = std::fs::read_to_string("lessons/08-soft-shadows.toml").unwrap();
    let asked = "\n[[lesson.questions]]\nask = \"Predict N·L for the tube.\"\npixel = [230, 200]\nquantity = \"n_dot_l\"\nlight = \"tube\"\n";
    std::fs::write(&path, lesson + asked).unwrap();
    let mut app = app_on(SceneSource::File(path), None, ColorMode::TrueColor);
    answer(&mut app, &["0.5", "0.5", "0.5", "17"]);
    press(&mut app, &[Char('Q')]);
    let asking = screen(&mut app, 160, 50);
    assert!(asking.contains("Question 5 of 5"), "{asking}");
    assert!(!asking.contains("shadow d1 → tube"), "{asking}");
    assert!(
        asking.contains("▒▒▒ (until you predict): rays traced after it"),
        "{asking}"
    );
    // The question's pixel stays only while it is in the image: a reload that makes the
    // image smaller lets the student pick again.
    let path = dir.path().join("09-reflection.toml");
    let lesson = std::fs::read_to_string("lessons/09-reflection.toml").unwrap();
    std::fs::write(&path, &lesson).unwrap();
    let mut app = app_on(SceneSource::File(path.clone()), None, ColorMode::TrueColor);
    let mut watch = FileWatch::new(app.state().source.clone());
    press(&mut app, &[Char('Q'), Esc]);
    app.act(Action::Pick(10, 10));
    assert_eq!(app.state().cursor, (196, 146));
    let smaller = lesson.replace("width = 400\nheight = 300", "width = 160\nheight = 120");
    assert_ne!(smaller, lesson);
    std::fs::write(&path, smaller).unwrap();
    reload(&mut app, &mut watch);
    app.act(Action::Pick(10, 10));
    assert_eq!(app.state().cursor, (10, 10));
}
