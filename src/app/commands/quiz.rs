//! `raytree quiz`: a lesson's questions in a plain terminal. The student predicts each
//! number; the tracer computes it then, and says how close the guess came and which step
//! of the computation gave it. Answers are read from standard input one a line, so that
//! homework can be checked by a script.

use super::CommandError;
use crate::app::progress::Progress;
use crate::app::source::{LoadError, SceneSource, SceneText};
use crate::printable;
use crate::quiz::{self, Answer, Judgement};
use crate::scene::{Question, Scene};
use crate::tree::number;
use std::io::{BufRead, IsTerminal, Write};
use std::path::PathBuf;

/// Ask a lesson's questions: predict each number, then see the tracer's.
#[derive(clap::Args, Debug)]
pub struct Quiz {
    /// The lesson's number, or a lesson file.
    #[arg(value_name = "N|FILE", required_unless_present = "reset")]
    lesson: Option<String>,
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
        if self.reset {
            Progress::reset()?;
            println!("progress forgotten");
            return Ok(());
        }
        let what = self.lesson.unwrap_or_default();
        let source = match what.parse::<u32>() {
            Ok(number) => SceneSource::Lesson(number),
            Err(_) => SceneSource::File(PathBuf::from(&what)),
        };
        let text = source.read()?;
        let scene = text.parse(&[]).map_err(LoadError::from)?;
        let questions = scene
            .lesson
            .as_ref()
            .map(|l| l.questions.clone())
            .unwrap_or_default();
        if questions.is_empty() {
            return Err(CommandError::Usage(format!(
                "{}: has no questions ([[lesson.questions]]; docs/teaching.md)",
                text.name
            )));
        }
        // Every answer first: a question the tracer cannot answer is the file's fault,
        // found before the student is asked anything.
        let answers = questions
            .iter()
            .map(|q| answer(&text, q))
            .collect::<Result<Vec<_>, _>>()?;
        if self.key {
            let key: Vec<String> = answers.iter().map(|a| a.value.to_string()).collect();
            return super::print(&(key.join("\n") + "\n"));
        }
        let stdin = std::io::stdin();
        let right = ask(&scene, &questions, &answers, &mut stdin.lock())?;
        let asked = questions.len();
        let name = match &source {
            SceneSource::Lesson(n) => format!("lesson {n}"),
            SceneSource::File(path) => path.display().to_string(),
        };
        let summary = format!("{right} of {asked} right");
        match Progress::record(&name, asked as u64, right as u64) {
            Ok(tally) => println!(
                "{summary}; so far in {}: {} of {} right",
                printable::line(&name),
                tally.right,
                tally.asked
            ),
            Err(e) => println!("{summary} (progress not kept: {e})"),
        }
        if right == asked {
            Ok(())
        } else {
            Err(CommandError::Quiz { right, asked })
        }
    }
}

/// The tracer's answer to a question, in the scene with the question's changes made.
fn answer(text: &SceneText, question: &Question) -> Result<Answer, CommandError> {
    let scene = text.parse(&question.set).map_err(LoadError::from)?;
    quiz::answer(&scene, question).map_err(|e| CommandError::Usage(format!("{}: {e}", text.name)))
}

/// Ask each question, read a line for each, say how it went; the number right.
fn ask(
    scene: &Scene,
    questions: &[Question],
    answers: &[Answer],
    input: &mut impl BufRead,
) -> Result<usize, CommandError> {
    let mut out = std::io::stdout().lock();
    let title = scene.lesson.as_ref().map_or("", |l| l.title.as_str());
    writeln!(
        out,
        "{}: {} questions. Predict each number, then press Enter.",
        printable::line(title),
        questions.len()
    )?;
    let mut right = 0;
    let mut line = String::new();
    for (i, (q, a)) in questions.iter().zip(answers).enumerate() {
        let (x, y) = q.pixel;
        let changes: Vec<&str> = q.set.iter().map(|s| s.text.as_str()).collect();
        let with = if changes.is_empty() {
            String::new()
        } else {
            format!(", with --set {}", changes.join(" --set "))
        };
        writeln!(
            out,
            "\nQuestion {} of {} (pixel {x},{y}, ray {}{with}):\n  {}",
            i + 1,
            questions.len(),
            q.ray,
            printable::line(&q.ask)
        )?;
        write!(out, "> ")?;
        out.flush()?;
        line.clear();
        let read = input.read_line(&mut line)?;
        let guess = line.trim();
        // A script's answers do not show as they are typed: show them.
        if !std::io::stdin().is_terminal() && read > 0 {
            writeln!(out, "{}", printable::line(guess))?;
        }
        if read == 0 {
            writeln!(
                out,
                "\n  no answer: the input ended. The tracer says {}",
                a.shown()
            )?;
            continue;
        }
        let verdict = match a.judge(q, guess) {
            Judgement::Right => {
                right += 1;
                format!("right: the tracer says {}", a.shown())
            }
            Judgement::Wrong(Some(off)) => format!(
                "not quite: the tracer says {}, {} from your {} (right is within {})",
                a.shown(),
                number(off),
                printable::line(guess),
                number(a.tolerance(q))
            ),
            Judgement::Wrong(None) => format!(
                "not quite: the tracer says {}, not {}",
                a.shown(),
                printable::line(guess)
            ),
            Judgement::NotANumber => format!(
                "\"{}\" is not a number: the tracer says {}",
                printable::line(guess),
                a.shown()
            ),
        };
        writeln!(out, "  {verdict}")?;
        if let Some((step, text)) = &a.step {
            writeln!(
                out,
                "  from step {step} of the computation: {}",
                printable::line(text)
            )?;
        }
    }
    writeln!(out)?;
    Ok(right)
}
