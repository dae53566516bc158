//! Numbers a lesson quotes, marked with the quantity they come from, so that a test (and
//! `raytree check`) recomputes each: `b² − 4ac = {7.7660|discriminant}` reads
//! `b² − 4ac = 7.7660` on screen.
//!
//! A mark is `{NUMBER|QUANTITY [of OBJECT] [light LIGHT] [at RAY] [pixel X,Y]}`: the
//! quantity of a question (docs/teaching.md), of the ray at the path RAY (default: the
//! primary ray), in the tree of pixel X,Y (default: the probe's own pixel, for a probe's
//! note). The number must be the tracer's value rounded to the digits written.

use super::{Value, answer_in};
use crate::scene::{Question, RayPathSpec, Scene};
use crate::tree::Recording;
use std::borrow::Cow;

/// One marked number.
#[derive(Clone, Debug, PartialEq)]
pub struct Quote {
    /// The number as written.
    pub written: String,
    /// The question whose answer it quotes.
    pub question: Question,
}

/// A quote that does not hold, or a mark that cannot be read.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("\"{mark}\": {why}")]
pub struct BadQuote {
    /// The mark as written.
    pub mark: String,
    /// What is wrong.
    pub why: String,
    /// The tracer's number, when it gives one the number written is not a rounding of.
    pub tracer: Option<f64>,
}

/// `text` as it is shown: each mark replaced by its number.
pub fn plain(text: &str) -> Cow<'_, str> {
    replace_marks(text, |mark| written(mark).to_string())
}

/// [`plain`], but each mark that quotes the tree of a pixel `kept` shows as
/// [`super::BLANK`]: a question about that pixel waits for its prediction, or is still to
/// come. `own` is a probe's pixel, which its note's marks quote unless they name
/// another.
pub fn plain_keeping<'t>(
    text: &'t str,
    own: Option<(u32, u32)>,
    kept: &[(u32, u32)],
) -> Cow<'t, str> {
    replace_marks(text, |mark| {
        let number = written(mark);
        if parse(mark, own).is_ok_and(|q| kept.contains(&q.question.pixel)) {
            super::BLANK.to_string()
        } else {
            number.to_string()
        }
    })
}

/// The number written in a mark's inside.
fn written(mark: &str) -> &str {
    mark.split('|').next().unwrap_or(mark).trim()
}

/// `text` with each mark replaced by what `shown` makes of its inside.
fn replace_marks(text: &str, shown: impl Fn(&str) -> String) -> Cow<'_, str> {
    if !text.contains('{') {
        return Cow::Borrowed(text);
    }
    let mut out = String::new();
    let mut rest = text;
    while let Some((before, mark, after)) = next_mark(rest) {
        out.push_str(before);
        out.push_str(&shown(mark));
        rest = after;
    }
    out.push_str(rest);
    Cow::Owned(out)
}

/// The text before the next `{...|...}` mark, the mark's inside, and the text after it.
fn next_mark(text: &str) -> Option<(&str, &str, &str)> {
    let mut from = 0;
    loop {
        let open = from + text[from..].find('{')?;
        let close = open + text[open..].find('}')?;
        let inside = &text[open + 1..close];
        if inside.contains('|') {
            return Some((&text[..open], inside, &text[close + 1..]));
        }
        from = open + 1;
    }
}

/// The marks of `text`; `pixel` is the probe's, for a note.
pub fn quotes(text: &str, pixel: Option<(u32, u32)>) -> Vec<Result<Quote, BadQuote>> {
    let mut out = Vec::new();
    let mut rest = text;
    while let Some((_, mark, after)) = next_mark(rest) {
        out.push(parse(mark, pixel).map_err(|why| BadQuote {
            mark: format!("{{{mark}}}"),
            why,
            tracer: None,
        }));
        rest = after;
    }
    out
}

fn parse(mark: &str, pixel: Option<(u32, u32)>) -> Result<Quote, String> {
    let (written, spec) = mark
        .split_once('|')
        .ok_or("expected {NUMBER|QUANTITY ...}")?;
    let written = written.trim();
    if written.parse::<f64>().is_err() {
        return Err(format!("expected a number before |, found \"{written}\""));
    }
    let mut words = spec.split_whitespace();
    let quantity = words.next().ok_or("expected a quantity after |")?.parse()?;
    let (mut object, mut light, mut ray, mut at) = (None, None, RayPathSpec(Vec::new()), pixel);
    while let Some(word) = words.next() {
        let value = words
            .next()
            .ok_or_else(|| format!("expected a value after \"{word}\""))?;
        match word {
            "of" => object = Some(value.to_string()),
            "light" => light = Some(value.to_string()),
            "at" => ray = value.parse()?,
            "pixel" => {
                let (x, y) = value
                    .split_once(',')
                    .and_then(|(x, y)| Some((x.parse().ok()?, y.parse().ok()?)))
                    .ok_or_else(|| format!("expected pixel X,Y, found \"{value}\""))?;
                at = Some((x, y));
            }
            _ => {
                return Err(format!(
                    "expected of OBJECT, light LIGHT, at RAY or pixel X,Y, found \"{word}\""
                ));
            }
        }
    }
    let pixel = at.ok_or("expected pixel X,Y: the text is not a probe's note")?;
    Ok(Quote {
        written: written.to_string(),
        question: Question {
            number: 0,
            ask: String::new(),
            pixel,
            ray,
            quantity,
            object,
            light,
            set: Vec::new(),
            tolerance: None,
            written: 0..0,
        },
    })
}

impl Quote {
    /// Whether the tracer, in `scene`, gives the number quoted (rounded to the digits
    /// written); what it gives otherwise.
    pub fn check(&self, scene: &Scene) -> Result<(), BadQuote> {
        let (x, y) = self.question.pixel;
        self.check_in(&Recording::of_pixel(scene, x, y))
    }

    /// [`Quote::check`] in `recording`, the tree of the quote's pixel (of its first
    /// sample, traced in full) already traced.
    pub fn check_in(&self, recording: &Recording) -> Result<(), BadQuote> {
        let fail = |why: String, tracer: Option<f64>| BadQuote {
            mark: self.written.clone(),
            why,
            tracer,
        };
        let value = answer_in(recording, &self.question)
            .map_err(|e| fail(e.to_string(), None))?
            .value;
        let Value::Number(x) = value else {
            return Err(fail(
                format!("the quantity is a word ({value}), not a number"),
                None,
            ));
        };
        if super::rounds_to(&self.written, x) {
            Ok(())
        } else {
            let (px, py) = self.question.pixel;
            Err(fail(
                format!(
                    "the tracer gives {x} for {} at pixel {px},{py}, ray {}",
                    self.question.quantity.name(),
                    self.question.ray
                ),
                Some(x),
            ))
        }
    }
}

/// The marks of `note`, a probe's note of the pixel whose tree `recording` is, that do
/// not hold in it: a note written for the lesson as it was, shown after the scene
/// changed. Marks of other pixels are left out (their trees are not at hand).
pub fn stale_in(note: &str, recording: &Recording) -> Vec<BadQuote> {
    let [x, y] = recording.tree.pixel;
    quotes(note, Some((x, y)))
        .into_iter()
        .filter_map(Result::ok)
        .filter(|q| q.question.pixel == (x, y))
        .filter_map(|q| q.check_in(recording).err())
        .collect()
}

/// Every quoted number of the scene's lesson (its text, probe notes, exercises and
/// questions) checked against the scene: how many were checked, and what is wrong with
/// the others, each naming where it is written.
pub fn check_lesson(scene: &Scene) -> (usize, Vec<String>) {
    let Some(lesson) = &scene.lesson else {
        return (0, Vec::new());
    };
    // Where each text is written, the text, and the pixel its marks default to.
    type Place<'a> = (String, &'a str, Option<(u32, u32)>);
    let mut texts: Vec<Place> = vec![("the lesson's text".into(), &lesson.text, None)];
    for probe in &lesson.probes {
        texts.push((
            format!("probe {}", probe.number),
            &probe.note,
            Some(probe.pixel),
        ));
    }
    for (i, exercise) in lesson.exercises.iter().enumerate() {
        texts.push((format!("exercise {}", i + 1), exercise, None));
    }
    for q in &lesson.questions {
        texts.push((format!("question {}", q.number), &q.ask, Some(q.pixel)));
    }
    let (mut checked, mut problems) = (0, Vec::new());
    for (place, text, pixel) in texts {
        for quote in quotes(text, pixel) {
            checked += 1;
            if let Err(e) = quote.and_then(|q| q.check(scene)) {
                problems.push(format!("lesson {}, {place}: {e}", lesson.number));
            }
        }
    }
    (checked, problems)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn marks_read_as_their_numbers_and_name_their_quantity() {
        let text = "b² − 4ac = {7.7660|discriminant of ball}, sin² θt = {1.1442|sin2_t at primary.refracted pixel 200,130}; {a set} stays";
        assert_eq!(
            plain(text),
            "b² − 4ac = 7.7660, sin² θt = 1.1442; {a set} stays"
        );
        let marks: Vec<Quote> = quotes(text, Some((1, 2)))
            .into_iter()
            .map(Result::unwrap)
            .collect();
        assert_eq!(marks.len(), 2);
        assert_eq!(marks[0].written, "7.7660");
        assert_eq!(marks[0].question.pixel, (1, 2));
        assert_eq!(marks[0].question.object.as_deref(), Some("ball"));
        assert_eq!(marks[1].question.pixel, (200, 130));
        assert_eq!(marks[1].question.ray.to_string(), "primary.refracted");
        let bad = quotes("{x|t} {1|colour} {1|t pixel 3} {1|t}", None);
        let why: Vec<String> = bad.into_iter().map(|q| q.unwrap_err().why).collect();
        assert!(why[0].contains("a number before |"), "{why:?}");
        assert!(why[1].contains("expected a quantity"), "{why:?}");
        assert!(why[2].contains("pixel X,Y"), "{why:?}");
        assert!(why[3].contains("not a probe's note"), "{why:?}");
    }

    #[test]
    fn the_marks_of_a_kept_pixel_show_as_blanks_of_their_width() {
        let text = "here {7.7660|discriminant}, at the rim {1.1442|sin2_t pixel 200,130}";
        // A note's marks quote its probe's pixel unless they name another.
        assert_eq!(
            plain_keeping(text, Some((1, 2)), &[(1, 2)]),
            "here ▒▒▒▒▒▒, at the rim 1.1442"
        );
        assert_eq!(
            plain_keeping(text, Some((1, 2)), &[(200, 130)]),
            "here 7.7660, at the rim ▒▒▒▒▒▒"
        );
        // A mark that names no pixel in a lesson's text quotes no tree to keep.
        assert_eq!(
            plain_keeping(text, None, &[(1, 2)]),
            "here 7.7660, at the rim 1.1442"
        );
    }
}
