//! A lesson's questions asked in the inspector: which one is asked, how many were right,
//! and the number kept out of sight until the student has predicted it.

use crate::quiz::{Answer, Judgement, Value, rounds_to};
use crate::scene::Question;
use crate::tree::number;
use std::borrow::Cow;

/// The questions of a lesson, being asked one after another.
#[derive(Clone, Debug, PartialEq)]
pub struct QuizRun {
    questions: Vec<Question>,
    answers: Vec<Answer>,
    /// The question asked now.
    pub at: usize,
    /// The answers that were right so far.
    pub right: usize,
    /// Whether the answer to the question asked now is shown.
    pub revealed: bool,
}

impl QuizRun {
    /// Questions and the tracer's answers to them, in the same order; the first asked.
    pub fn new(questions: Vec<Question>, answers: Vec<Answer>) -> QuizRun {
        QuizRun {
            questions,
            answers,
            at: 0,
            right: 0,
            revealed: false,
        }
    }

    /// The question asked now.
    pub fn question(&self) -> &Question {
        &self.questions[self.at]
    }

    /// How many questions there are.
    pub fn len(&self) -> usize {
        self.questions.len()
    }

    /// Whether there are none (a quiz is never started so).
    pub fn is_empty(&self) -> bool {
        self.questions.is_empty()
    }

    /// The question in a line: its number, pixel and ray, the changes, the words.
    pub fn prompt(&self) -> String {
        let q = self.question();
        let (x, y) = q.pixel;
        let changes: Vec<&str> = q.set.iter().map(|s| s.text.as_str()).collect();
        let with = if changes.is_empty() {
            String::new()
        } else {
            // The tree on screen is the scene's as it is: the change is for the student
            // to think through.
            format!(
                ", with --set {} (the tree shows the scene without it)",
                changes.join(" --set ")
            )
        };
        format!(
            "Question {} of {} (pixel {x},{y}, ray {}{with}): {} · type your prediction and Enter (Esc to look around first, then Q)",
            self.at + 1,
            self.len(),
            q.ray,
            q.ask
        )
    }

    /// `text` with the answer blanked out while it is not revealed: every number in it
    /// that is the answer at some rounding (4.607, 4.6069 and 4.606946 for t0 =
    /// 4.6069459...), or the word.
    pub fn hide<'a>(&self, text: &'a str) -> Cow<'a, str> {
        if self.revealed {
            return Cow::Borrowed(text);
        }
        match &self.answers[self.at].value {
            Value::Word(w) if text.contains(w.as_str()) => {
                Cow::Owned(text.replace(w.as_str(), &"▒".repeat(w.chars().count())))
            }
            Value::Word(_) => Cow::Borrowed(text),
            Value::Number(x) => blank_numbers(text, *x),
        }
    }

    /// Judge the student's prediction and reveal the answer: what to tell them, and the
    /// step (0-based) the answer comes from.
    pub fn judge(&mut self, guess: &str) -> (String, Option<usize>) {
        let (q, a) = (&self.questions[self.at], &self.answers[self.at]);
        let verdict = match a.judge(q, guess) {
            Judgement::Right => {
                self.right += 1;
                format!("right: the tracer says {}", a.shown())
            }
            Judgement::Wrong(Some(off)) => format!(
                "not quite: the tracer says {}, {} from your {guess} (right is within {})",
                a.shown(),
                number(off),
                number(a.tolerance(q))
            ),
            Judgement::Wrong(None) => format!("not quite: the tracer says {}", a.shown()),
            Judgement::NotANumber => {
                format!("\"{guess}\" is not a number: the tracer says {}", a.shown())
            }
        };
        self.revealed = true;
        let from = a.step.as_ref().map_or(String::new(), |(step, text)| {
            format!("; from step {step}: {text}")
        });
        let next = if self.at + 1 < self.len() {
            "Q for the next question"
        } else {
            "Q to finish"
        };
        (
            format!("{verdict}{from} · {next}"),
            a.step.as_ref().map(|(step, _)| step - 1),
        )
    }

    /// Go on to the next question; false when there is none.
    pub fn next(&mut self) -> bool {
        if self.at + 1 >= self.len() {
            return false;
        }
        self.at += 1;
        self.revealed = false;
        true
    }
}

/// `text` with each number that rounds to `x` blanked out: one printed to fewer digits
/// agrees with `x` to within half its last digit.
fn blank_numbers(text: &str, x: f64) -> Cow<'_, str> {
    let bytes = text.as_bytes();
    let mut out = String::new();
    let (mut copied, mut i) = (0, 0);
    while i < bytes.len() {
        let starts = bytes[i].is_ascii_digit()
            && (i == 0 || !(bytes[i - 1].is_ascii_alphanumeric() || bytes[i - 1] == b'.'));
        if !starts {
            i += 1;
            continue;
        }
        let begin = if i > 0 && bytes[i - 1] == b'-' {
            i - 1
        } else {
            i
        };
        let mut end = i;
        while end < bytes.len() && (bytes[end].is_ascii_digit() || bytes[end] == b'.') {
            end += 1;
        }
        // An exponent: e-4, e+10.
        if end + 1 < bytes.len() && bytes[end] == b'e' {
            let mut e = end + 1;
            if bytes[e] == b'-' || bytes[e] == b'+' {
                e += 1;
            }
            if e < bytes.len() && bytes[e].is_ascii_digit() {
                while e < bytes.len() && bytes[e].is_ascii_digit() {
                    e += 1;
                }
                end = e;
            }
        }
        let written = &text[begin..end];
        if rounds_to(written, x) {
            out.push_str(&text[copied..begin]);
            out.push_str(&"▒".repeat(end - begin));
            copied = end;
        }
        i = end;
    }
    if copied == 0 {
        return Cow::Borrowed(text);
    }
    out.push_str(&text[copied..]);
    Cow::Owned(out)
}

#[cfg(test)]
mod tests {
    use super::blank_numbers;

    #[test]
    fn every_rounding_of_the_answer_is_blanked_and_nothing_else() {
        let t0 = 4.606945976890913;
        assert_eq!(
            blank_numbers(
                "t0 = 4.607, note 4.6069, json 4.606945976890913, t1 = 7.394",
                t0
            ),
            "t0 = ▒▒▒▒▒, note ▒▒▒▒▒▒, json ▒▒▒▒▒▒▒▒▒▒▒▒▒▒▒▒▒, t1 = 7.394"
        );
        // 4.61 is 4.607 rounded to two decimals too; 4.5 is not.
        assert_eq!(
            blank_numbers("4.61 4.5 pixel 4,6", t0),
            "▒▒▒▒ 4.5 pixel 4,6"
        );
        let small = 0.0009622504002777532;
        assert_eq!(
            blank_numbers("Δ=9.623e-4 or 0.0010", small),
            "Δ=▒▒▒▒▒▒▒▒ or ▒▒▒▒▒▒"
        );
        assert_eq!(
            blank_numbers("-0.1891 and 0.1891", -0.18913891563094182),
            "▒▒▒▒▒▒▒ and 0.1891"
        );
        // Whole numbers only when exact: a pixel's 2 is not the answer 2.4.
        assert_eq!(blank_numbers("rays 27, depth 2", 27.0), "rays ▒▒, depth 2");
    }
}
