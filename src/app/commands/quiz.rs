//! `raytree quiz`: a lesson's questions in a plain terminal. The student predicts each
//! number; the tracer computes it then, and says how close the guess came and which step
//! of the computation gave it. Answers are read from standard input one a line, so that
//! homework can be checked by a script.

use super::{CommandError, Stdout, lesson_copy, note_lesson_copy};
use crate::app::progress::Progress;
use crate::app::source::{LoadError, SceneSource, SceneText};
use crate::app::tui::fit;
use crate::printable;
use crate::quiz::{self, Answer, Judgement};
use crate::scene::{Located, Override, Question, Scene, SceneError};
use std::io::{BufRead, IsTerminal, Write};
use std::path::PathBuf;

/// Ask a lesson's questions: predict each number, then see the tracer's.
#[derive(clap::Args, Debug)]
pub struct Quiz {
    /// The lesson's number, or a lesson file.
    #[arg(value_name = "N|FILE", required_unless_present_any = ["reset", "lesson"])]
    what: Option<String>,
    /// Lesson N, as the other commands take it (the same as `raytree quiz N`).
    #[arg(long, value_name = "N", conflicts_with = "what")]
    lesson: Option<u32>,
    /// Print the answers, one a line in question order (for the teacher):
    /// `raytree quiz N --key | raytree quiz N` passes.
    #[arg(long, conflicts_with = "reset")]
    key: bool,
    /// Forget the progress kept for this user, and ask nothing.
    #[arg(long)]
    reset: bool,
}

impl Quiz {
    /// Run the command.
    pub fn run(self) -> Result<(), CommandError> {
        let mut out = Stdout::default();
        if self.reset {
            Progress::reset()?;
            writeln!(out, "progress forgotten")?;
            return Ok(());
        }
        let what = self.what.unwrap_or_default();
        let source = match self.lesson.or_else(|| what.parse::<u32>().ok()) {
            Some(number) => SceneSource::Lesson(number),
            None => SceneSource::File(PathBuf::from(&what)),
        };
        let text = source.read()?;
        note_lesson_copy(&source, &text);
        let scene = text.parse(&[]).map_err(LoadError::from)?;
        let questions = scene
            .lesson
            .as_ref()
            .map(|l| l.questions.clone())
            .unwrap_or_default();
        if questions.is_empty() {
            let why = scene.no_questions();
            return Err(CommandError::Usage(format!("{}: {why}", text.name)));
        }
        // Every answer first: a question the tracer cannot answer is the file's fault,
        // found before the student is asked anything.
        let answers = questions
            .iter()
            .map(|q| answer(&text, &[], q))
            .collect::<Result<Vec<_>, _>>()
            .map_err(LoadError::from)?;
        if self.key {
            let key: Vec<String> = answers.iter().map(|a| a.value.to_string()).collect();
            return super::print(&(key.join("\n") + "\n"));
        }
        let stdin = std::io::stdin();
        let typed = stdin.is_terminal();
        let mut input = Answers::new(stdin.lock());
        let (right, asked) = ask(&scene, &questions, &answers, &mut input, typed, &mut out)?;
        if !typed {
            input.warn_of_more(questions.len())?;
        }
        let name = match &source {
            SceneSource::Lesson(n) => format!("lesson {n}"),
            SceneSource::File(path) => path.display().to_string(),
        };
        let summary = format!("{right} of {asked} right");
        // Only a student at the keyboard is kept count of: answers from a file are
        // homework being checked, by a teacher whose own progress they are not. Its
        // line names what was checked against, for a grade sheet: the lesson, and this
        // folder's copy of it when that is not the built-in one.
        if !typed {
            let copy = lesson_copy(&source, &text).map_or_else(String::new, |copy| {
                format!(" ({}, this folder's copy)", printable::line(copy))
            });
            writeln!(
                out,
                "{summary} in {}{copy}; no progress kept",
                printable::line(&name)
            )?;
        } else if asked == 0 {
            writeln!(out, "no question answered")?;
        } else {
            match Progress::record(&name, asked as u64, right as u64) {
                Ok(tally) => writeln!(
                    out,
                    "{summary}; so far in {}: {} of {} right",
                    printable::line(&name),
                    tally.right,
                    tally.asked
                )?,
                Err(e) => writeln!(out, "{summary} (progress not kept: {e})")?,
            }
        }
        out.flush()?;
        // The exit status is for checking homework; a student at the keyboard has read
        // the score, and a practice round with a wrong answer is no failure.
        if right == asked || typed {
            Ok(())
        } else {
            Err(CommandError::Quiz { right, asked })
        }
    }
}

/// The tracer's answer to `question`, in the scene with `settings` and the
/// question's changes made; a question it cannot answer is an error at the question's
/// place in the file.
pub(super) fn answer(
    text: &SceneText,
    settings: &[Override],
    question: &Question,
) -> Result<Answer, SceneError> {
    let settings: Vec<Override> = settings.iter().chain(&question.set).cloned().collect();
    let scene = text.parse(&settings)?;
    quiz::answer(&scene, question).map_err(|e| {
        let message = format!(
            "question {} (pixel {},{}, ray {}, {}) cannot be answered: {}",
            question.number, e.x, e.y, e.ray, e.quantity, e.why
        );
        let place = Located::new(&text.name, &text.text, question.written.clone(), message);
        SceneError::Invalid(place)
    })
}

/// The answers read from standard input: one a line, blank lines (and comments)
/// between them passed over, each with its line's number.
struct Answers<R> {
    input: R,
    line: usize,
    text: String,
}

impl<R: BufRead> Answers<R> {
    fn new(input: R) -> Answers<R> {
        Answers {
            input,
            line: 0,
            text: String::new(),
        }
    }

    /// The next line and its number (blank or not), or None when the input ends.
    fn next(&mut self) -> Result<Option<(usize, &str)>, CommandError> {
        self.text.clear();
        let read = self.input.read_line(&mut self.text).map_err(|e| {
            CommandError::Answers(format!(
                "line {}: {e}; expected text (UTF-8), an answer a line",
                self.line + 1
            ))
        })?;
        if read == 0 {
            return Ok(None);
        }
        self.line += 1;
        // A file saved with a byte order mark (Notepad's UTF-8) starts with one; a `#`
        // starts a comment (`0.115  # t of the shadow ray`), which no answer holds.
        let text = if self.line == 1 {
            self.text.trim_start_matches('\u{feff}')
        } else {
            &self.text
        };
        let text = text.split('#').next().unwrap_or_default().trim();
        Ok(Some((self.line, text)))
    }

    /// Warn of answers past the last of `asked` questions: a file of another version of
    /// the lesson, or answers out of line with its questions.
    fn warn_of_more(&mut self, asked: usize) -> Result<(), CommandError> {
        let (mut more, mut first) = (0, None);
        while let Some((line, text)) = self.next()? {
            if !text.is_empty() {
                more += 1;
                first.get_or_insert(line);
            }
        }
        if let Some(line) = first {
            eprintln!(
                "warning: {more} more {} after the answers to the {asked} questions, from line {line}, not checked: are they this lesson's?",
                if more == 1 { "line" } else { "lines" }
            );
        }
        Ok(())
    }
}

/// Ask each question, read an answer for each, say how it went; the number right and
/// the number asked. Answers `typed` at a terminal are asked for again after a blank
/// line, and the input ended there (Ctrl-D) stops the quiz; those of a file or pipe are
/// shown with their lines' numbers, and a question after their end is unanswered.
fn ask(
    scene: &Scene,
    questions: &[Question],
    answers: &[Answer],
    input: &mut Answers<impl BufRead>,
    typed: bool,
    out: &mut impl Write,
) -> Result<(usize, usize), CommandError> {
    let title = scene.lesson.as_ref().map_or("", |l| l.title.as_str());
    writeln!(
        out,
        "{}",
        to_terminal(&format!(
            "{}: {} questions. Predict each number, then press Enter ({} and Enter: the answer without a prediction).",
            printable::line(title),
            questions.len(),
            quiz::NO_PREDICTION
        ))
    )?;
    let mut right = 0;
    for (i, (q, a)) in questions.iter().zip(answers).enumerate() {
        let (x, y) = q.pixel;
        let changes: Vec<&str> = q.set.iter().map(|s| s.text.as_str()).collect();
        let with = if changes.is_empty() {
            String::new()
        } else {
            format!(", with --set {}", changes.join(" --set "))
        };
        let ask = to_terminal(&format!("  {}", printable::line(&quiz::plain(&q.ask))));
        writeln!(
            out,
            "\nQuestion {} of {} (pixel {x},{y}, ray {}{with}{}):\n{ask}",
            i + 1,
            questions.len(),
            q.ray,
            a.within(q),
        )?;
        let guess = loop {
            if typed {
                write!(out, "> ")?;
                out.flush()?;
            }
            match input.next()? {
                Some((_, "")) => continue,
                Some((line, guess)) => {
                    // A slip at the keyboard is asked again; a script's next line is the
                    // next question's answer, so its slip stands.
                    match a.verdict(q, guess, &a.judge(q, guess)).err() {
                        Some(said) if typed => {
                            writeln!(out, "{}", to_terminal(&format!("  {said}")))?
                        }
                        _ if typed => break Some(guess),
                        // A script's answers do not show as they are typed: show them.
                        _ => {
                            writeln!(out, "> {}   (line {line})", printable::line(guess))?;
                            break Some(guess);
                        }
                    }
                }
                None => break None,
            }
        };
        let Some(guess) = guess else {
            if typed {
                // After the prompt, where the input ended.
                writeln!(out, "\n  the input ended: the quiz stops here\n")?;
                return Ok((right, i));
            }
            writeln!(
                out,
                "  no answer: the input ended. The tracer says {}",
                a.shown()
            )?;
            continue;
        };
        let judged = a.judge(q, guess);
        right += usize::from(judged == Judgement::Right);
        let verdict = a
            .verdict(q, guess, &judged)
            .unwrap_or_else(|slip| format!("{slip}; the tracer says {}", a.shown()));
        writeln!(out, "{}", to_terminal(&format!("  {verdict}")))?;
        if let Some((step, text)) = &a.step {
            let from = format!(
                "  from step {step} of the computation: {}",
                printable::line(text)
            );
            writeln!(out, "{}", to_terminal(&from))?;
        }
    }
    writeln!(out)?;
    Ok((right, questions.len()))
}

/// `text` in lines as wide as the terminal it is written to, broken between words (the
/// terminal would cut words) and each indented as it is; as it is when written to a file.
fn to_terminal(text: &str) -> String {
    let columns = match crossterm::terminal::size() {
        Ok((columns, _)) if std::io::stdout().is_terminal() => usize::from(columns.max(20) - 1),
        _ => return text.to_string(),
    };
    let indent = &text[..text.len() - text.trim_start().len()];
    let words: Vec<&str> = text.split_whitespace().collect();
    let lines = fit::pack(&words, columns.saturating_sub(indent.len()).max(10));
    let lines: Vec<String> = lines.iter().map(|l| format!("{indent}{l}")).collect();
    lines.join("\n")
}
