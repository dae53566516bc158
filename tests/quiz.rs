//! `raytree quiz`: a lesson's questions answered by the tracer, a student's answers read
//! from standard input, the teacher's key, and the progress kept per user.

use std::io::Write;
use std::process::{Command, Output, Stdio};

/// Run `raytree quiz ARGS` with `input` on standard input and its own data folder.
fn quiz(args: &[&str], input: &str, data: &std::path::Path) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_raytree"))
        .arg("quiz")
        .args(args)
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
        .write_all(input.as_bytes())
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
        let run = quiz(&[&n], &answers, data.path());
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
        said.contains("not quite: the tracer says 9.623e-4 (0.0009622504002777532), 0.4990 from your 0.5 (right is within 5.000e-4)"),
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
fn input_that_is_not_an_answer_is_said_so_without_a_panic() {
    let data = tempfile::tempdir().unwrap();
    // Not a number, a control character, then the input ends before the last questions.
    let run = quiz(&["2"], "abc\n\u{1b}[31m\n", data.path());
    assert_eq!(run.status.code(), Some(1));
    let said = text(&run.stdout);
    assert!(
        said.contains("\"abc\" is not a number: the tracer says 4.607"),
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
fn progress_is_kept_per_user_and_can_be_reset() {
    let data = tempfile::tempdir().unwrap();
    let key = text(&quiz(&["3", "--key"], "", data.path()).stdout);
    let asked = key.lines().count();
    quiz(&["3"], &key, data.path());
    // A thousand is far from every answer of lesson 3 (colours and cosines).
    let second = quiz(&["3"], &"1000\n".repeat(asked), data.path());
    let said = text(&second.stdout);
    assert!(
        said.contains(&format!(
            "0 of {asked} right; so far in lesson 3: {asked} of {} right",
            2 * asked
        )),
        "{said}"
    );
    let file = data.path().join("raytree/progress.json");
    let kept: serde_json::Value = serde_json::from_slice(&std::fs::read(&file).unwrap()).unwrap();
    assert_eq!(kept["lessons"]["lesson 3"]["asked"], 2 * asked);
    assert_eq!(kept["lessons"]["lesson 3"]["right"], asked);
    let reset = quiz(&["--reset"], "", data.path());
    assert!(reset.status.success());
    let kept: serde_json::Value = serde_json::from_slice(&std::fs::read(&file).unwrap()).unwrap();
    assert_eq!(kept["lessons"], serde_json::json!({}));
}
