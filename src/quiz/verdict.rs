//! What a student is told of their guess, the same in the inspector and `raytree quiz`.

use super::{Answer, Judgement};
use crate::printable;
use crate::scene::Question;
use crate::tree::number;
use std::borrow::Cow;

impl Answer {
    /// What to tell the student of a `guess` judged `judgement`; None for one that is
    /// not a number, which they are asked for again where they type, so that a slip
    /// (`abc`, `0.1.2`) does not give the answer away.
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
            Judgement::NotANumber => return None,
        })
    }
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

/// What to say of a guess that is not a number, which is asked for again.
pub fn not_a_number(guess: &str) -> String {
    format!(
        "\"{}\" is not a number: type one, such as 0.25 (or 0,25)",
        printable::line(guess.trim())
    )
}

#[cfg(test)]
mod tests {
    use super::super::{Answer, Judgement, Value};
    use crate::scene::{Quantity, Question, RayPathSpec};

    #[test]
    fn a_decimal_comma_is_read_as_the_point_and_a_slip_is_no_answer() {
        let question = Question {
            ask: "t?".into(),
            pixel: (1, 2),
            ray: RayPathSpec(Vec::new()),
            quantity: Quantity::T,
            object: None,
            light: None,
            set: Vec::new(),
            tolerance: Some(0.001),
            written: 0..0,
        };
        let answer = Answer {
            value: Value::Number(0.0908),
            step: None,
        };
        assert_eq!(answer.judge(&question, " 0,0908 "), Judgement::Right);
        assert_eq!(answer.judge(&question, "0.0908"), Judgement::Right);
        for slip in ["abc", "0,09,1", "0.1,2", ""] {
            let judged = answer.judge(&question, slip);
            assert_eq!(judged, Judgement::NotANumber, "{slip}");
            assert_eq!(answer.verdict(&question, slip, &judged), None);
        }
        let wrong = answer.judge(&question, "0,2");
        assert_eq!(
            answer.verdict(&question, "0,2", &wrong).unwrap(),
            "not quite: the tracer says 0.09080 (0.0908), 0.1092 from your 0,2 (answers within 0.001000 count as right)"
        );
    }
}
