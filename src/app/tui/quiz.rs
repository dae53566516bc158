//! A lesson's questions asked in the inspector: which one is asked, how many were right,
//! and the number kept out of sight until the student has predicted it.

use crate::quiz::{Answer, BLANK, Judgement, Value, rounds_to};
use crate::scene::Question;
use std::borrow::Cow;

/// What a question waiting for its prediction keeps of the tree of its pixel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct KeptBack<'q> {
    /// The question's pixel.
    pub pixel: (u32, u32),
    /// The step (0-based) its answer comes from.
    pub step: usize,
    /// What that step said, in the tree it was answered in.
    pub text: &'q str,
    /// The answer is a word, an outcome, which the ray's first tests already decide.
    pub word: bool,
}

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

    /// The question in a line, and the keys of its prediction line: Esc, and `?` for
    /// the answer.
    pub fn prompt(&self) -> String {
        format!(
            "{} · Esc to look around, {} for the answer",
            self.question_line(),
            crate::quiz::NO_PREDICTION
        )
    }

    /// The question in a line: its number and ray, the changes and the words (the
    /// status line it is said on names the pixel, which the question picks).
    pub fn question_line(&self) -> String {
        let q = self.question();
        let changes: Vec<&str> = q.set.iter().map(|s| s.text.as_str()).collect();
        let with = if changes.is_empty() {
            String::new()
        } else {
            // The tree on screen is the scene's as it is: the change is for the student
            // to think through.
            format!(
                " with --set {} (not in the tree shown)",
                changes.join(" --set ")
            )
        };
        format!(
            "Question {} of {}, ray {}{with}{}: {}",
            self.at + 1,
            self.len(),
            q.ray,
            self.answers[self.at].within(q),
            crate::quiz::plain(&q.ask)
        )
    }

    /// `text` with the answer blanked out while it is not revealed: every number in it
    /// that is the answer at some rounding (4.607, 4.6069 and 4.606946 for t0 =
    /// 4.6069459...), or the word.
    pub fn hide<'a>(&self, text: &'a str) -> Cow<'a, str> {
        self.blank_answers(text, self.asked())
    }

    /// `text` of the tree of `pixel` as the panels show it: [`QuizRun::hide`], and
    /// [`QuizRun::hide_later`].
    pub fn hide_at<'a>(&self, text: &'a str, pixel: (u32, u32)) -> Cow<'a, str> {
        self.blank_answers(text, self.asked().chain(self.later(pixel)))
    }

    /// `text` with the answers of the questions after this one about `pixel` blanked out
    /// (but those with --set, answered in another tree): text of that pixel's tree, or
    /// an earlier answer's step, would give theirs away.
    pub fn hide_later<'a>(&self, text: &'a str, pixel: (u32, u32)) -> Cow<'a, str> {
        self.blank_answers(text, self.later(pixel))
    }

    /// The question asked, while its answer is not revealed.
    fn asked(&self) -> impl Iterator<Item = usize> {
        (!self.revealed).then_some(self.at).into_iter()
    }

    /// The questions after this one about `pixel`, but those with --set.
    fn later(&self, pixel: (u32, u32)) -> impl Iterator<Item = usize> + '_ {
        (self.at + 1..self.len())
            .filter(move |&i| self.questions[i].set.is_empty() && self.questions[i].pixel == pixel)
    }

    /// `text` with the answers of `questions` blanked out.
    fn blank_answers<'a>(
        &self,
        text: &'a str,
        questions: impl Iterator<Item = usize>,
    ) -> Cow<'a, str> {
        questions.fold(Cow::Borrowed(text), |text, i| {
            match blank(&text, &self.answers[i].value) {
                Cow::Owned(blanked) => Cow::Owned(blanked),
                Cow::Borrowed(_) => text,
            }
        })
    }

    /// The pixels of the questions still to be answered (this one until it is, and
    /// those after it), but those with --set, whose trees are not shown: the lesson
    /// panel keeps what it quotes of them, or a later question's answer would show
    /// while an earlier one is asked.
    pub fn pixels_to_come(&self) -> Vec<(u32, u32)> {
        let from = self.at + usize::from(self.revealed);
        let to_come = self.questions[from..].iter().filter(|q| q.set.is_empty());
        to_come.map(|q| q.pixel).collect()
    }

    /// Whether the answer to the question asked now is kept out of sight.
    pub fn hiding(&self) -> bool {
        !self.revealed
    }

    /// While the question waits for its prediction: what of its pixel's tree the answer
    /// comes from. What the tracer computed from there on is kept out of sight too, for
    /// it gives the answer away: t1 with a and b gives t0, the hit point gives t. None
    /// for a question with --set, answered in a tree that is not shown.
    pub fn kept_back(&self) -> Option<KeptBack<'_>> {
        let (q, a) = (self.question(), &self.answers[self.at]);
        if self.revealed || !q.set.is_empty() {
            return None;
        }
        let (step, text) = a.step.as_ref()?;
        Some(KeptBack {
            pixel: q.pixel,
            step: step.checked_sub(1)?,
            text,
            word: matches!(a.value, Value::Word(_)),
        })
    }

    /// Judge the student's prediction and reveal the answer: what to tell them, and the
    /// step (0-based) of the tree on screen the answer comes from. A guess that is not
    /// a number reveals nothing: what to say of it is the error.
    pub fn judge(&mut self, guess: &str) -> Result<(String, Option<usize>), String> {
        let (q, a) = (&self.questions[self.at], &self.answers[self.at]);
        let judged = a.judge(q, guess);
        let verdict = a.verdict(q, guess, &judged)?;
        self.right += usize::from(judged == Judgement::Right);
        self.revealed = true;
        // A question with --set is answered in a tree that is not the one on screen,
        // whose steps are other steps.
        let shown = q.set.is_empty();
        // The step's text may say a later question's answer about the same pixel (lesson
        // 17's second, the weight its fourth asks for): kept, wherever the message goes.
        let from = a.step.as_ref().map_or(String::new(), |(step, text)| {
            let of = if shown { "" } else { " of the tree with --set" };
            let text = self.hide_later(text, q.pixel);
            format!("; from step {step}{of}: {text}")
        });
        let next = if self.at + 1 < self.len() {
            "Q for the next question"
        } else {
            "Q to finish"
        };
        Ok((
            // What to do next first: a narrow status line cuts the end.
            format!("{verdict} · {next}{from}"),
            a.step.as_ref().filter(|_| shown).map(|(step, _)| step - 1),
        ))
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

/// `text` with the answer `value` blanked out.
fn blank<'a>(text: &'a str, value: &Value) -> Cow<'a, str> {
    match value {
        Value::Word(w) => blank_words(text, w),
        Value::Number(x) => blank_numbers(text, *x),
    }
}

/// `text` with each number that rounds to `x` blanked out: one printed to fewer digits
/// agrees with `x` to within half its last digit.
fn blank_numbers(text: &str, x: f64) -> Cow<'_, str> {
    let bytes = text.as_bytes();
    let mut out = String::new();
    let (mut copied, mut i) = (0, 0);
    while i < bytes.len() {
        // A number starts a word, or follows the `w` of a tree row's weight (`w0.8000`).
        let weight = i > 0 && bytes[i - 1] == b'w' && (i == 1 || bytes[i - 2] == b' ');
        let starts = bytes[i].is_ascii_digit()
            && (i == 0
                || weight
                || !(bytes[i - 1].is_ascii_alphanumeric() || bytes[i - 1] == b'.'));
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
        // A number run into letters is a term of a formula (`4ac`), not a value shown;
        // one in brackets is a ray's id (`[2]`, `[1–16]`); and a 0 written as such is
        // every zero of every vector: blanked, they would show an answer of 0.
        let term = bytes.get(end).is_some_and(u8::is_ascii_alphabetic);
        let id = begin > 0 && bytes[begin - 1] == b'[';
        let zero = written == "0";
        if !(term || id || zero) && rounds_to(written, x) {
            out.push_str(&text[copied..begin]);
            out.push_str(BLANK);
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

/// The words beside an outcome in the tree and the details that say it as well as the
/// word would (`cut by max depth`, `nearest: none → background colour`).
const TELLING: [(&str, &[&str]); 3] = [
    (
        "miss",
        &["none → background colour", "no object hit → background"],
    ),
    (
        "cut",
        &["by max depth", "= max depth", "depth limit", "not traced"],
    ),
    // A pruned row reads `cut by weight`: its `cut` would tell it from a cut one.
    ("pruned", &["cut by weight", "weight limit", "not traced"]),
];

/// `text` with every word that begins with `answer` (in any case) blanked whole: the
/// word, and the words made of it (`misses`, `Missed` for miss), which would give it
/// away as much, or by the letters left; and the words that say it otherwise.
fn blank_words<'a>(text: &'a str, answer: &str) -> Cow<'a, str> {
    let answer = answer.to_lowercase();
    let telling = TELLING.iter().find(|(word, _)| *word == answer);
    if let Some((_, phrases)) = telling.filter(|(_, p)| p.iter().any(|p| text.contains(p))) {
        let mut told = text.to_string();
        for phrase in *phrases {
            told = told.replace(phrase, BLANK);
        }
        return Cow::Owned(blank_words(&told, &answer).into_owned());
    }
    let mut out = String::new();
    let mut copied = 0;
    let mut words = text.char_indices().peekable();
    while let Some((start, c)) = words.next() {
        if !c.is_alphanumeric() {
            continue;
        }
        let mut end = start + c.len_utf8();
        while let Some(&(at, c)) = words.peek().filter(|(_, c)| c.is_alphanumeric()) {
            end = at + c.len_utf8();
            words.next();
        }
        let word = &text[start..end];
        if word.to_lowercase().starts_with(&answer) {
            out.push_str(&text[copied..start]);
            out.push_str(BLANK);
            copied = end;
        }
    }
    if copied == 0 {
        return Cow::Borrowed(text);
    }
    out.push_str(&text[copied..]);
    Cow::Owned(out)
}

#[cfg(test)]
mod tests {
    use super::{blank_numbers, blank_words};

    #[test]
    fn the_word_answered_is_blanked_whole_with_the_words_made_of_it() {
        assert_eq!(
            blank_words("passes just outside the sphere and misses: a miss", "miss"),
            "passes just outside the sphere and ▒▒▒▒▒▒: a ▒▒▒▒▒▒"
        );
        // At a sentence's start, and not inside another word (white holds hit).
        assert_eq!(
            blank_words("Hits the white ball: hit", "hit"),
            "▒▒▒▒▒▒ the white ball: ▒▒▒▒▒▒"
        );
        assert_eq!(blank_words("clear of it", "blocked"), "clear of it");
        // The words that say it otherwise.
        assert_eq!(
            blank_words("[5] reflected d4 w0.8000: cut by max depth", "cut"),
            "[5] reflected d4 w0.8000: ▒▒▒▒▒▒ ▒▒▒▒▒▒"
        );
        assert_eq!(
            blank_words("nearest: none → background colour", "miss"),
            "nearest: ▒▒▒▒▒▒"
        );
        assert_eq!(
            blank_words(
                "[7] refracted d4 w0.0010: cut by weight (9.766e-4 < 0.001000)",
                "pruned"
            ),
            "[7] refracted d4 w0.0010: ▒▒▒▒▒▒ (9.766e-4 < 0.001000)"
        );
    }

    #[test]
    fn every_rounding_of_the_answer_is_blanked_and_nothing_else() {
        // Each as one blank of one width, whatever the number's: its length would tell
        // the answer's size.
        let t0 = 4.606945976890913;
        assert_eq!(
            blank_numbers(
                "t0 = 4.607, note 4.6069, json 4.606945976890913, t1 = 7.394",
                t0
            ),
            "t0 = ▒▒▒▒▒▒, note ▒▒▒▒▒▒, json ▒▒▒▒▒▒, t1 = 7.394"
        );
        // 4.61 is 4.607 rounded to two decimals too; 4.5 is not.
        assert_eq!(
            blank_numbers("4.61 4.5 pixel 4,6", t0),
            "▒▒▒▒▒▒ 4.5 pixel 4,6"
        );
        let small = 0.0009622504002777532;
        assert_eq!(
            blank_numbers("Δ=9.623e-4 or 0.0010", small),
            "Δ=▒▒▒▒▒▒ or ▒▒▒▒▒▒"
        );
        assert_eq!(
            blank_numbers("-0.1891 and 0.1891", -0.18913891563094182),
            "▒▒▒▒▒▒ and 0.1891"
        );
        // Whole numbers only when exact: a pixel's 2 is not the answer 2.4.
        assert_eq!(
            blank_numbers("rays 27, depth 2", 27.0),
            "rays ▒▒▒▒▒▒, depth 2"
        );
        // A tree row's weight, and not a number inside a word.
        assert_eq!(
            blank_numbers("[2] reflected d2 w0.8000: miss, w0.8", 0.8),
            "[2] reflected d2 w▒▒▒▒▒▒: miss, w▒▒▒▒▒▒"
        );
        assert_eq!(blank_numbers("draw0.8 x0.8", 0.8), "draw0.8 x0.8");
        assert_eq!(blank_numbers("b² − 4ac = 4", 4.0), "b² − 4ac = ▒▒▒▒▒▒");
        assert_eq!(
            blank_numbers("[2] reflected, 2 rays", 2.0),
            "[2] reflected, ▒▒▒▒▒▒ rays"
        );
        assert_eq!(
            blank_numbers("origin (0, 3.500, 6.000) vis 0.0000", 0.0),
            "origin (0, 3.500, 6.000) vis ▒▒▒▒▒▒"
        );
    }
}
