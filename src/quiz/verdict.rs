//! What a student is told of their guess, the same in the inspector and `raytree quiz`.

use super::{Answer, Judgement, NO_PREDICTION, Value};
use crate::printable;
use crate::scene::Question;
use crate::tree::{Outcome, number};
use std::borrow::Cow;

impl Answer {
    /// How close a number must come to count as right, said before the student
    /// predicts (`, within 0.001`); nothing for a word. A tolerance the question does
    /// not set is said as the share of the answer it is: as a number it would tell the
    /// answer's size.
    pub fn within(&self, question: &Question) -> String {
        match (&self.value, question.tolerance) {
            (Value::Number(_), Some(t)) => format!(", within {}", brief(t)),
            (Value::Number(_), None) if question.quantity.counts() => ", exactly".to_string(),
            (Value::Number(_), None) => format!(", within {}%", DEFAULT_SHARE * 100.0),
            (Value::Word(_), _) => String::new(),
        }
    }

    /// Compare a student's guess (a line of text) with the answer.
    pub fn judge(&self, question: &Question, guess: &str) -> Judgement {
        let guess = guess.trim();
        if guess == NO_PREDICTION {
            return Judgement::NoPrediction;
        }
        match &self.value {
            Value::Word(word) => match self::word(guess) {
                Some(said) if said == *word => Judgement::Right,
                // A word the question does not offer is a slip, asked again.
                Some(said) if !offered(question, word).contains(&said) => Judgement::NotAWord,
                Some(_) => Judgement::Wrong(None),
                None => Judgement::NotAWord,
            },
            Value::Number(x) => match number_guessed(guess) {
                Some(g) if g.is_finite() => {
                    let off = (g - x).abs();
                    if off <= self.tolerance(question) {
                        Judgement::Right
                    } else {
                        Judgement::Wrong(Some(off))
                    }
                }
                _ => Judgement::NotANumber,
            },
        }
    }

    /// What to tell the student of a `guess` judged `judgement`; for a slip, a guess that
    /// is no answer at all (`abc` for a number, `a miss` for an outcome), the error says
    /// so, and the guess is asked for again where it is typed, so that a slip does not
    /// give the answer away.
    pub fn verdict(
        &self,
        question: &Question,
        guess: &str,
        judgement: &Judgement,
    ) -> Result<String, String> {
        let guess = printable::line(guess.trim());
        match judgement {
            Judgement::Right => Ok(format!("right: the tracer says {}", self.shown())),
            Judgement::NoPrediction => {
                Ok(format!("no prediction: the tracer says {}", self.shown()))
            }
            Judgement::Wrong(Some(off)) => {
                let right = match self.tolerance(question) {
                    0.0 => "only the number itself counts as right".to_string(),
                    t => format!("answers within {} count as right", brief(t)),
                };
                Ok(format!(
                    "not quite: the tracer says {}, {} from your {guess} ({right})",
                    self.shown(),
                    brief(*off)
                ))
            }
            Judgement::Wrong(None) => Ok(format!(
                "not quite: the tracer says {}, not {guess}",
                self.shown()
            )),
            Judgement::NotANumber => Err(format!(
                "\"{guess}\" is not a number: type one, such as 0.25 (or 0,25)"
            )),
            Judgement::NotAWord => {
                let answer = match &self.value {
                    Value::Word(word) => word.as_str(),
                    Value::Number(_) => "",
                };
                Err(format!(
                    "\"{guess}\" is not one of the words asked for: {}",
                    offered(question, answer).join(", ")
                ))
            }
        }
    }
}

/// A word guessed, as an outcome's name (in any case, a full stop or such after it, as
/// a verb: `misses`, `it hits`), or None when it is none. The name may come first in the
/// tree's own words for the ray (`cut by max depth`, `blocked by orange`): the words
/// after it are not judged, but for a cut by weight (`cut by weight`, `cut by pruning`),
/// which the tree calls pruned.
pub(super) fn word(guess: &str) -> Option<&'static str> {
    let said = guess.to_lowercase();
    let words: Vec<&str> = said
        .split_whitespace()
        .map(|w| w.trim_end_matches(['.', '!', '?', ',', ';', ':']))
        .skip_while(|w| {
            let filler = ["it", "it's", "its", "the", "ray", "is", "was", "a", "an"];
            filler.contains(w)
        })
        .collect();
    let (first, rest) = words.split_first()?;
    let by_weight = rest
        .iter()
        .any(|w| w.starts_with("weight") || w.starts_with("prun"));
    if *first == "cut" && by_weight {
        return Some(Outcome::Pruned.name());
    }
    // The word's stem (`misses`, `missed` → miss; `blocks` → block, `attenuates` →
    // attenuate), and the outcome's name made of it (blocked, attenuated, pruned).
    let stems = [
        Some(*first),
        first.strip_suffix("es"),
        first.strip_suffix('s'),
        first.strip_suffix("ed"),
    ];
    let said = |n: &&str| {
        stems.iter().flatten().any(|stem| {
            *n == *stem || n.strip_suffix("ed") == Some(stem) || n.strip_suffix('d') == Some(stem)
        })
    };
    Outcome::ALL.iter().map(|o| o.name()).find(said)
}

/// A guess as a number is read: the minus sign the questions print (`−1.33`), a `~`
/// before it and a full stop or comma after it (`~0.54.`) are taken as typed, and a
/// decimal comma (`0,09`, as many write it) as the point, when the guess has no point
/// and one comma only. A comma before three digits after a whole number (`1,023`) may
/// as well part the thousands: that guess is no number, and is asked for again.
pub(super) fn number_guessed(guess: &str) -> Option<f64> {
    let typed = guess.replace('\u{2212}', "-");
    let typed = typed.trim_start_matches(['~', '≈']).trim_start();
    let read = |text: &str| decimal(text).parse().ok();
    read(typed).or_else(|| read(typed.strip_suffix(['.', ',', ';', '!', '?'])?))
}

/// The outcome words a question offers (`hit or miss?`); every outcome's when it names
/// none, or names some but not its answer (`is it blocked?`, clear), which a list of
/// the words named would give away.
pub(super) fn offered(question: &Question, answer: &str) -> Vec<&'static str> {
    let ask = super::plain(&question.ask).to_lowercase();
    let asked: Vec<&str> = ask.split(|c: char| !c.is_alphabetic()).collect();
    let all = Outcome::ALL.iter().map(|o| o.name());
    let named: Vec<&str> = all.clone().filter(|w| asked.contains(w)).collect();
    if named.contains(&answer) {
        named
    } else {
        all.collect()
    }
}

fn decimal(guess: &str) -> Cow<'_, str> {
    let Some((whole, fraction)) = guess.split_once(',') else {
        return Cow::Borrowed(guess);
    };
    let thousands = fraction.len() == 3
        && fraction.bytes().all(|b| b.is_ascii_digit())
        && !whole
            .trim_start_matches('-')
            .trim_start_matches('0')
            .is_empty();
    if guess.contains('.') || fraction.contains(',') || thousands {
        Cow::Borrowed(guess)
    } else {
        Cow::Owned(format!("{whole}.{fraction}"))
    }
}

/// The share of a number answer that a guess may be off by, for a question that sets
/// no tolerance of its own.
pub(super) const DEFAULT_SHARE: f64 = 0.01;

/// `x` as the tree prints it ([`number`], four significant digits), or in its fewest
/// digits where those four give it exactly and only pad it with zeros or write an
/// exponent: a tolerance of 0.04, not 0.04000; 0.0005, not 5.000e-4.
pub(super) fn brief(x: f64) -> String {
    exact(x).unwrap_or_else(|| number(x))
}

/// `x` written whole, where [`number`]'s four digits give it exactly: in its fewest
/// digits (`x.to_string()`, which writes every digit without an exponent) for a number
/// of a few of them, else as [`number`] writes it. None where four digits round it.
pub(super) fn exact(x: f64) -> Option<String> {
    let shown = number(x);
    if shown.parse() != Ok(x) {
        return None;
    }
    Some(if x == 0.0 || (1e-6..1e6).contains(&x.abs()) {
        x.to_string()
    } else {
        shown
    })
}

#[cfg(test)]
mod tests {
    use super::super::{Answer, Judgement, Value};
    use crate::scene::{Quantity, Question, RayPathSpec};

    #[test]
    fn a_number_four_digits_give_exactly_is_written_in_its_fewest() {
        assert_eq!(super::brief(4.0), "4");
        assert_eq!(super::brief(0.04), "0.04");
        assert_eq!(super::brief(0.0625), "0.0625");
        // Rounded to four digits, it stays as the tree prints it.
        assert_eq!(super::brief(4.00003), "4.000");
        assert_eq!(super::brief(5e-4), "0.0005");
        assert_eq!(super::brief(0.0009622504002777532), "9.623e-4");
        assert_eq!(super::brief(9.0), "9");
        let count = Answer {
            value: Value::Number(18.0),
            step: None,
        };
        assert_eq!(count.shown(), "18");
        let t = Answer {
            value: Value::Number(4.000030502771),
            step: None,
        };
        assert_eq!(t.shown(), "4.000 (4.00003050277)");
    }

    /// A question of the primary ray's t, to within 0.001.
    fn t_question() -> Question {
        Question {
            number: 1,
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
    fn a_count_is_right_only_exactly_and_says_so_before_and_after() {
        let question = Question {
            quantity: Quantity::Samples,
            tolerance: None,
            ..t_question()
        };
        let answer = Answer {
            value: Value::Number(18.0),
            step: None,
        };
        assert_eq!(answer.within(&question), ", exactly");
        assert_eq!(answer.judge(&question, "18"), Judgement::Right);
        let judged = answer.judge(&question, "17.9");
        assert_eq!(
            answer.verdict(&question, "17.9", &judged).unwrap(),
            "not quite: the tracer says 18, 0.1000 from your 17.9 (only the number itself counts as right)"
        );
        // Another quantity without a tolerance of its own: 1% of the answer.
        let t = Question {
            tolerance: None,
            ..t_question()
        };
        assert_eq!(answer.within(&t), ", within 1%");
        assert_eq!(answer.judge(&t, "17.9"), Judgement::Right);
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
        assert_eq!(
            answer.judge(&question, "0,091"),
            Judgement::Right,
            "0 before the comma"
        );
        for guess in ["abc", "0,09,1", "0.1,2", "", "1,023"] {
            let judged = answer.judge(&question, guess);
            assert_eq!(judged, Judgement::NotANumber, "{guess}");
            let slip = answer.verdict(&question, guess, &judged).unwrap_err();
            assert!(slip.contains("is not a number"), "{slip}");
        }
        // The minus sign the questions print, and a full stop after the number.
        let below = Answer {
            value: Value::Number(-1.33),
            step: None,
        };
        for guess in [
            "\u{2212}1.33",
            "-1.33.",
            "\u{2212}1,33",
            "~-1.33",
            "-1.33,",
            "≈ −1.33",
        ] {
            assert_eq!(below.judge(&question, guess), Judgement::Right, "{guess}");
        }
        let wrong = answer.judge(&question, "0,2");
        assert_eq!(
            answer.verdict(&question, "0,2", &wrong).unwrap(),
            "not quite: the tracer says 0.0908, 0.1092 from your 0,2 (answers within 0.001 count as right)"
        );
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
        for right in ["miss", " Miss. ", "MISS!", "miss: the background"] {
            assert_eq!(answer.judge(&question, right), Judgement::Right, "{right}");
        }
        assert_eq!(answer.judge(&question, "hit"), Judgement::Wrong(None));
        assert_eq!(
            answer.judge(&question, "hit the floor"),
            Judgement::Wrong(None)
        );
        // The tree's own words for a ray the depth limit stops.
        let cut = Answer {
            value: Value::Word("cut".into()),
            step: None,
        };
        assert_eq!(cut.judge(&question, "cut by max depth"), Judgement::Right);
        // The tree's words for a ray cut by weight are pruned's.
        let pruned = Answer {
            value: Value::Word("pruned".into()),
            step: None,
        };
        for guess in ["cut by weight", "Cut by pruning.", "pruned"] {
            assert_eq!(
                cut.judge(&question, guess),
                Judgement::Wrong(None),
                "{guess}"
            );
            assert_eq!(pruned.judge(&question, guess), Judgement::Right, "{guess}");
        }
        // As a verb, after "it" or "the ray", and asked back.
        for right in [
            "misses",
            "it misses.",
            "The ray misses",
            "missed",
            "a miss",
            "it's a miss",
            "miss?",
        ] {
            assert_eq!(answer.judge(&question, right), Judgement::Right, "{right}");
        }
        assert_eq!(answer.judge(&question, "it hits"), Judgement::Wrong(None));
        // The verbs of the outcomes named as past participles.
        for (said, outcome) in [
            ("it blocks", "blocked"),
            ("attenuates", "attenuated"),
            ("prunes", "pruned"),
        ] {
            assert_eq!(super::word(said), Some(outcome), "{said}");
        }
        for guess in ["1", "", "mis", "a"] {
            let judged = answer.judge(&question, guess);
            assert_eq!(judged, Judgement::NotAWord, "{guess}");
            assert_eq!(
                answer.verdict(&question, guess, &judged).unwrap_err(),
                format!(
                    "\"{}\" is not one of the words asked for: hit, miss, cut, pruned, clear, blocked, attenuated",
                    guess.trim()
                )
            );
        }
        // A question that offers its words is answered with them.
        let offered = Question {
            ask: "Does the primary ray hit or miss?".into(),
            ..question
        };
        let judged = answer.judge(&offered, "maybe");
        assert_eq!(
            answer.verdict(&offered, "maybe", &judged).unwrap_err(),
            "\"maybe\" is not one of the words asked for: hit, miss"
        );
        // Another outcome's word is a slip there too, asked again, not a wrong answer.
        assert_eq!(answer.judge(&offered, "blocked!"), Judgement::NotAWord);
        assert_eq!(answer.judge(&offered, "hit?"), Judgement::Wrong(None));
        // A question whose words leave its answer out offers them all: a list of
        // those named would give the answer away.
        let cut = Answer {
            value: Value::Word("cut".into()),
            step: None,
        };
        assert_eq!(cut.judge(&offered, "cut"), Judgement::Right);
        assert_eq!(
            super::offered(&offered, "cut").len(),
            crate::tree::Outcome::ALL.len()
        );
    }
}
