//! `raytree quiz`: a lesson's questions answered by the tracer, a student's answers read
//! from standard input, the teacher's key, and the progress kept per user.

use std::io::Write;
use std::path::Path;
use std::process::{Command, Output, Stdio};

/// Run `raytree quiz ARGS` with `input` on standard input and its own data folder.
fn quiz(args: &[&str], input: impl AsRef<[u8]>, data: &Path) -> Output {
    quiz_in(Path::new("."), args, input, data)
}

/// [`quiz`], run in folder `dir`.
fn quiz_in(dir: &Path, args: &[&str], input: impl AsRef<[u8]>, data: &Path) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_raytree"))
        .arg("quiz")
        .args(args)
        .current_dir(dir)
        .env("XDG_DATA_HOME", data)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(input.as_ref())
        .unwrap();
    child.wait_with_output().unwrap()
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

#[test]
fn every_lessons_key_passes_its_own_quiz() {
    let data = tempfile::tempdir().unwrap();
    for lesson in raytree::lesson::all() {
        let n = lesson.number.to_string();
        let key = quiz(&[&n, "--key"], "", data.path());
        assert!(key.status.success(), "lesson {n}: {}", text(&key.stderr));
        let answers = text(&key.stdout);
        let count = lesson.scene().unwrap().lesson.unwrap().questions.len();
        assert!(count >= 3, "lesson {n} has {count} questions");
        assert_eq!(
            answers.lines().count(),
            count,
            "lesson {n}: one line a question"
        );
        // `--lesson N`, as every command takes it, is `N`.
        let run = quiz(&["--lesson", &n], &answers, data.path());
        let said = text(&run.stdout);
        assert!(
            run.status.success(),
            "lesson {n}: {said}{}",
            text(&run.stderr)
        );
        assert!(
            said.contains(&format!("{count} of {count} right")),
            "{said}"
        );
    }
}

#[test]
fn answers_saved_by_a_windows_editor_are_read_and_others_not_text_are_said_to_be() {
    let data = tempfile::tempdir().unwrap();
    let key = text(&quiz(&["2", "--key"], "", data.path()).stdout);
    let count = key.lines().count();
    // UTF-8 with a byte order mark, and CR LF line ends; comments, on lines of
    // their own and after answers.
    let windows = format!("\u{feff}{}", key.replace('\n', "  # checked\r\n# next\r\n"));
    let run = quiz(&["2"], &windows, data.path());
    let said = text(&run.stdout);
    assert!(run.status.success(), "{said}{}", text(&run.stderr));
    assert!(
        said.contains(&format!("{count} of {count} right")),
        "{said}"
    );
    // Not UTF-8 (UTF-16, or a Latin-1 byte): the answers cannot be read, and the
    // message says so, not that the output could not be written.
    let first = key.lines().next().unwrap();
    let latin = [first.as_bytes(), b"\n0,5\xb0\n"].concat();
    let run = quiz(&["2"], latin, data.path());
    assert_eq!(run.status.code(), Some(1));
    let err = text(&run.stderr);
    assert!(
        err.contains("error: cannot read the answers: line 2: ")
            && err.contains("expected text (UTF-8), an answer a line"),
        "{err}"
    );
}

#[test]
fn a_wrong_line_fails_the_quiz_and_says_which() {
    let data = tempfile::tempdir().unwrap();
    let key = text(&quiz(&["2", "--key"], "", data.path()).stdout);
    let mut lines: Vec<&str> = key.lines().collect();
    // The grazing discriminant, 9.6e-4, answered 0.5; the outcome answered in capitals.
    lines[1] = "0.5";
    lines[3] = "MISS";
    let run = quiz(&["2"], &(lines.join("\n") + "\n"), data.path());
    assert_eq!(run.status.code(), Some(1));
    let said = text(&run.stdout);
    assert!(said.contains("Question 2 of 4"), "{said}");
    assert!(
        said.contains("not quite: the tracer says 9.623e-4 (0.000962250400278), 0.4990 from your 0.5 (answers within 0.0005 count as right)"),
        "{said}"
    );
    assert!(said.contains("3 of 4 right"), "{said}");
    assert_eq!(text(&run.stderr), "error: 3 of 4 answers right\n");
    // Where the number comes from: the step of the computation.
    assert!(
        said.contains("from step 2 of the computation: test sphere ball"),
        "{said}"
    );
}

#[test]
fn a_question_asked_back_with_a_question_mark_shows_its_answer_and_counts_as_not_right() {
    let data = tempfile::tempdir().unwrap();
    let key = text(&quiz(&["1", "--key"], "", data.path()).stdout);
    let mut lines: Vec<&str> = key.lines().collect();
    lines[0] = " ? ";
    let run = quiz(&["1"], &(lines.join("\n") + "\n"), data.path());
    let said = text(&run.stdout);
    assert!(
        said.contains("? and Enter: the answer without a prediction"),
        "{said}"
    );
    // Lesson 1's first answer, t = 4.00003050277.
    assert!(
        said.contains("no prediction: the tracer says 4.000 (4.00003050277)"),
        "{said}"
    );
    let asked = lines.len();
    assert!(
        said.contains(&format!("{} of {asked} right", asked - 1)),
        "{said}"
    );
    assert_eq!(run.status.code(), Some(1));
}

#[test]
fn input_that_is_not_an_answer_is_said_so_without_a_panic() {
    let data = tempfile::tempdir().unwrap();
    // Not a number, a control character, then the input ends before the last questions.
    let run = quiz(&["2"], "abc\n\u{1b}[31m\n", data.path());
    assert_eq!(run.status.code(), Some(1));
    let said = text(&run.stdout);
    assert!(
        said.contains(
            "\"abc\" is not a number: type one, such as 0.25 (or 0,25); the tracer says 4.607"
        ),
        "{said}"
    );
    assert!(!said.contains('\u{1b}'), "escapes are not echoed: {said:?}");
    assert!(said.contains("no answer: the input ended"), "{said}");
    assert!(said.contains("0 of 4 right"), "{said}");
    // A lesson without questions, and one that does not exist.
    let none = tempfile::NamedTempFile::with_suffix(".toml").unwrap();
    std::fs::write(
        none.path(),
        "[camera]\neye = [0, 0, 5]\nlook_at = [0, 0, 0]\n",
    )
    .unwrap();
    let run = quiz(&[none.path().to_str().unwrap()], "", data.path());
    assert_eq!(run.status.code(), Some(2));
    assert!(
        text(&run.stderr).contains("has no questions"),
        "{}",
        text(&run.stderr)
    );
    let run = quiz(&["99"], "", data.path());
    assert_eq!(run.status.code(), Some(1));
    assert!(
        text(&run.stderr).contains("there is no lesson 99"),
        "{}",
        text(&run.stderr)
    );
}

#[test]
fn answers_from_a_file_keep_no_progress_and_reset_forgets_it() {
    // Answers from a file or pipe are homework being checked: the progress kept is that
    // of a student typing at a terminal (tests/terminal.rs), not the teacher's.
    let data = tempfile::tempdir().unwrap();
    let key = text(&quiz(&["3", "--key"], "", data.path()).stdout);
    let asked = key.lines().count();
    let run = quiz(&["3"], &key, data.path());
    let said = text(&run.stdout);
    assert!(
        said.contains(&format!(
            "{asked} of {asked} right in lesson 3; no progress kept"
        )),
        "{said}"
    );
    let file = data.path().join("raytree/progress.json");
    assert!(!file.exists(), "no progress written");
    // Some progress, as a terminal's quiz keeps it, is forgotten by --reset.
    std::fs::create_dir_all(file.parent().unwrap()).unwrap();
    let kept = r#"{"lessons": {"lesson 3": {"asked": 4, "right": 3}}}"#;
    std::fs::write(&file, kept).unwrap();
    let reset = quiz(&["--reset"], "", data.path());
    assert!(reset.status.success());
    assert_eq!(text(&reset.stdout), "progress forgotten\n");
    let kept: serde_json::Value = serde_json::from_slice(&std::fs::read(&file).unwrap()).unwrap();
    assert_eq!(kept["lessons"], serde_json::json!({}));
}

#[test]
fn blank_lines_between_answers_are_passed_over_and_answers_past_the_last_warned_of() {
    let data = tempfile::tempdir().unwrap();
    let key = text(&quiz(&["2", "--key"], "", data.path()).stdout);
    let lines: Vec<&str> = key.lines().collect();
    assert_eq!(lines.len(), 4);
    // A blank line first, two between answers, then two answers too many.
    let input = format!(
        "\n{}\n{}\n\n  \n{}\n{}\n0.5\n\n7\n",
        lines[0], lines[1], lines[2], lines[3]
    );
    let run = quiz(&["2"], &input, data.path());
    let said = text(&run.stdout);
    assert!(run.status.success(), "{said}");
    assert!(said.contains("4 of 4 right"), "{said}");
    // Each answer shown with the line it was read from.
    assert!(
        said.contains(&format!("> {}   (line 2)", lines[0])),
        "{said}"
    );
    assert!(
        said.contains(&format!("> {}   (line 6)", lines[2])),
        "{said}"
    );
    assert_eq!(
        text(&run.stderr),
        "warning: 2 more lines after the answers to the 4 questions, from line 8, not checked: are they this lesson's?\n"
    );
    // Answers in line: no warning.
    let run = quiz(&["2"], &key, data.path());
    assert_eq!(text(&run.stderr), "");
}

#[test]
fn a_closed_output_pipe_ends_the_report_but_not_the_grading() {
    let data = tempfile::tempdir().unwrap();
    let key = text(&quiz(&["2", "--key"], "", data.path()).stdout);
    let wrong = key.replacen(key.lines().next().unwrap(), "1000", 1);
    for (input, code) in [(&key, 0), (&wrong, 1)] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_raytree"))
            .args(["quiz", "2"])
            .env("XDG_DATA_HOME", data.path())
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        // The reader goes before anything is written (`| head -0`).
        drop(child.stdout.take());
        let mut stdin = child.stdin.take().unwrap();
        stdin.write_all(input.as_bytes()).unwrap();
        drop(stdin);
        let run = child.wait_with_output().unwrap();
        let errors = text(&run.stderr);
        assert!(!errors.contains("panicked"), "{errors}");
        assert_eq!(run.status.code(), Some(code), "{errors}");
    }
}

#[test]
fn a_question_the_tracer_cannot_answer_is_located_by_quiz_and_check() {
    let dir = tempfile::tempdir().unwrap();
    let lesson = std::fs::read_to_string("lessons/06-shadows.toml").unwrap();
    // The floor reflects nothing: its pixel's tree has no reflected ray.
    let bad = lesson.replacen(
        "ray = \"primary.shadow[right]\"",
        "ray = \"primary.reflected\"",
        1,
    );
    assert_ne!(bad, lesson);
    let line = bad
        .lines()
        .position(|l| l == "ray = \"primary.reflected\"")
        .unwrap()
        + 1;
    std::fs::write(dir.path().join("bad.toml"), &bad).unwrap();
    let run = quiz_in(dir.path(), &["bad.toml"], "", dir.path());
    assert_eq!(run.status.code(), Some(1));
    let said = text(&run.stderr);
    assert!(
        said.starts_with(&format!(
            "error: bad.toml:{line}:7: question 1 (pixel 212,87, ray primary.reflected, t) cannot be answered: the tree has no ray primary.reflected"
        )),
        "{said}"
    );
    assert_eq!(text(&run.stdout), "", "nothing asked");
    let check = Command::new(env!("CARGO_BIN_EXE_raytree"))
        .args(["check", "bad.toml"])
        .current_dir(dir.path())
        .output()
        .unwrap();
    let summary = text(&check.stdout);
    assert!(
        summary.contains("questions  3 of 4 answered by the tracer\n"),
        "{summary}"
    );
    assert!(
        summary.contains(&format!(
            "error: bad.toml:{line}:7: question 1 (pixel 212,87"
        )),
        "{summary}"
    );
    // The lesson is not fit to give: check fails, as the quiz would.
    assert_eq!(check.status.code(), Some(1));
    assert!(
        text(&check.stderr).contains(
            "error: 1 of the lesson's 4 questions cannot be answered by the tracer, so its quiz will not start"
        ),
        "{}",
        text(&check.stderr)
    );
    assert!(!summary.contains("\nok\n"), "{summary}");
}

#[test]
fn a_lesson_read_from_this_folders_edited_copy_is_said_to_be_by_quiz_and_check() {
    let dir = tempfile::tempdir().unwrap();
    let copy = dir.path().join("lessons/06-shadows.toml");
    std::fs::create_dir_all(copy.parent().unwrap()).unwrap();
    let lesson = std::fs::read_to_string("lessons/06-shadows.toml").unwrap();
    // The built-in lesson's copy as it is: nothing to say.
    std::fs::write(&copy, &lesson).unwrap();
    let key = quiz_in(dir.path(), &["6", "--key"], "", dir.path());
    assert!(key.status.success());
    assert_eq!(text(&key.stderr), "");
    let built_in = text(&key.stdout);
    // Edited (the blue ball moved): its key is another, and the note says where from.
    let moved = lesson.replacen(
        "center = [1.269, 0.7, -0.6418]",
        "center = [1.3, 0.7, -0.6418]",
        1,
    );
    assert_ne!(moved, lesson);
    std::fs::write(&copy, moved).unwrap();
    let key = quiz_in(dir.path(), &["6", "--key"], "", dir.path());
    assert_eq!(
        text(&key.stderr),
        "note: lesson 6 is read from lessons/06-shadows.toml, this folder's copy, which is not the built-in lesson\n"
    );
    assert_ne!(text(&key.stdout), built_in);
    // Homework checked against it says so on its score line too, which a grade sheet
    // keeps.
    let run = quiz_in(dir.path(), &["6"], &built_in, dir.path());
    assert!(
        text(&run.stdout).contains(
            " right in lesson 6 (lessons/06-shadows.toml, this folder's copy); no progress kept"
        ),
        "{}",
        text(&run.stdout)
    );
    // check says so too: the copy's numbers are what it checks.
    let check = Command::new(env!("CARGO_BIN_EXE_raytree"))
        .args(["check", "--lesson", "6"])
        .current_dir(dir.path())
        .output()
        .unwrap();
    assert!(
        text(&check.stderr).starts_with("note: lesson 6 is read from lessons/06-shadows.toml"),
        "{}",
        text(&check.stderr)
    );
}
