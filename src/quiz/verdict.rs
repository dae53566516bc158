//! What a student is told of their guess, the same in the inspector and `raytree quiz`.

use super::{Answer, Judgement};
use crate::printable;
use crate::scene::Question;
use crate::tree::{Outcome, number};
use std::borrow::Cow;

impl Answer {
    /// What to tell the student of a `guess` judged `judgement`; None for a slip (see
    /// [`slip`]), which they are asked for again where they type, so that it does not
    /// give the answer away.
    pub fn verdict(
        &self,
        question: &Question,
        guess: &str,
        judgement: &Judgement,
    ) -> Option<String> {
        let guess = printable::line(guess.trim());
        Some(match judgement {
            Judgement::Right => format!("right: the tracer says {}", self.shown()),
            Judgement::Wrong(Some(off)) => format!(
                "not quite: the tracer says {}, {} from your {guess} (answers within {} count as right)",
                self.shown(),
                number(*off),
                number(self.tolerance(question))
            ),
            Judgement::Wrong(None) => {
                format!("not quite: the tracer says {}, not {guess}", self.shown())
            }
            Judgement::NotANumber | Judgement::NotAWord => return None,
        })
    }
}

/// What to say of a guess judged `judgement` that is no answer at all (`abc` for a
/// number, `misses` for an outcome): a slip, asked for again; None for an answer.
pub fn slip(guess: &str, judgement: &Judgement) -> Option<String> {
    let guess = printable::line(guess.trim());
    match judgement {
        Judgement::NotANumber => Some(format!(
            "\"{guess}\" is not a number: type one, such as 0.25 (or 0,25)"
        )),
        Judgement::NotAWord => {
            let words: Vec<&str> = Outcome::ALL.iter().map(|o| o.name()).collect();
            Some(format!(
                "\"{guess}\" is not one of the words asked for: {}",
                words.join(", ")
            ))
        }
        _ => None,
    }
}

/// A word guessed, as an outcome's name (in any case, a full stop or such after it), or
/// None when it is none.
pub(super) fn word(guess: &str) -> Option<&'static str> {
    let said = guess
        .trim()
        .trim_end_matches(['.', '!', ',', ';', ':'])
        .trim()
        .to_lowercase();
    Outcome::ALL.iter().map(|o| o.name()).find(|n| *n == said)
}

/// A guess as a number is read: a decimal comma (`0,09`, as many write it) is taken as
/// the point, when the guess has no point and one comma only.
pub(super) fn decimal(guess: &str) -> Cow<'_, str> {
    if !guess.contains('.') && guess.matches(',').count() == 1 {
        Cow::Owned(guess.replace(',', "."))
    } else {
        Cow::Borrowed(guess)
    }
}

#[cfg(test)]
mod tests {
    use super::super::{Answer, Judgement, Value};
    use super::slip;
    use crate::scene::{Quantity, Question, RayPathSpec};

    /// A question of the primary ray's t, to within 0.001.
    fn t_question() -> Question {
        Question {
            ask: "t?".into(),
            pixel: (1, 2),
            ray: RayPathSpec(Vec::new()),
            quantity: Quantity::T,
            object: None,
            light: None,
            set: Vec::new(),
            tolerance: Some(0.001),
            written: 0..0,
        }
    }

    #[test]
    fn a_decimal_comma_is_read_as_the_point_and_a_slip_is_no_answer() {
        let question = t_question();
        let answer = Answer {
            value: Value::Number(0.0908),
            step: None,
        };
        assert_eq!(answer.judge(&question, " 0,0908 "), Judgement::Right);
        assert_eq!(answer.judge(&question, "0.0908"), Judgement::Right);
        for guess in ["abc", "0,09,1", "0.1,2", ""] {
            let judged = answer.judge(&question, guess);
            assert_eq!(judged, Judgement::NotANumber, "{guess}");
            assert_eq!(answer.verdict(&question, guess, &judged), None);
            assert!(slip(guess, &judged).unwrap().contains("is not a number"));
        }
        let wrong = answer.judge(&question, "0,2");
        assert_eq!(
            answer.verdict(&question, "0,2", &wrong).unwrap(),
            "not quite: the tracer says 0.09080 (0.0908), 0.1092 from your 0,2 (answers within 0.001000 count as right)"
        );
        assert_eq!(slip("0,2", &wrong), None);
    }

    #[test]
    fn a_word_is_an_outcomes_name_in_any_case_and_any_other_is_a_slip() {
        let question = Question {
            quantity: Quantity::Outcome,
            tolerance: None,
            ..t_question()
        };
        let answer = Answer {
            value: Value::Word("miss".into()),
            step: None,
        };
        for right in ["miss", " Miss. ", "MISS!"] {
            assert_eq!(answer.judge(&question, right), Judgement::Right, "{right}");
        }
        assert_eq!(answer.judge(&question, "hit"), Judgement::Wrong(None));
        for guess in ["misses", "a miss", "1", ""] {
            let judged = answer.judge(&question, guess);
            assert_eq!(judged, Judgement::NotAWord, "{guess}");
            assert_eq!(
                slip(guess, &judged).unwrap(),
                format!(
                    "\"{}\" is not one of the words asked for: hit, miss, cut, pruned, clear, blocked, attenuated",
                    guess.trim()
                )
            );
        }
    }
}
