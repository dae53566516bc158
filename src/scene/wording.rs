//! The toml crate's and serde's messages about a scene's text, in words a scene's author
//! reads more easily where theirs are terse or speak of Rust's types (`expected f64`).

use crate::printable;
use std::ops::Range;

/// `message` (the toml crate's, about `span` of `text`) in plainer words.
pub(super) fn plainer(message: &str, text: &str, span: Range<usize>) -> String {
    let at = text.get(span.clone()).unwrap_or("");
    let line_start = text
        .get(..span.start)
        .map(|before| before.trim_end_matches([' ', '\t']))
        .is_some_and(|before| before.is_empty() || before.ends_with('\n'));
    match message {
        "duplicate key" => format!(
            "\"{}\" is given twice: a key (or a [table]) may be given once",
            printable::line(at)
        ),
        // A unit written against its number (`45deg`): the number ends where it starts.
        "invalid float, expected nothing" => match unit_at(text, span.start) {
            Some(unit) => format!(
                "expected the number to end here: `{}` is no part of it; write the number alone (a unit is not written)",
                printable::line(unit)
            ),
            None => "expected a number such as 2, -0.5 or 1e-3 to end here".to_string(),
        },
        // At a line's start, the array was left open on a line before.
        "missing comma between array elements, expected `,`" if line_start => {
            "expected `,` and another value, or `]` to close the array: is the `]` of the line before missing?"
                .to_string()
        }
        "missing comma between array elements, expected `,`" => {
            "expected `,` between the array's values, or `]` to close it".to_string()
        }
        // A number with a unit after it (`fov = 45 deg`), which the toml crate reads as
        // text that is not quoted.
        "string values must be quoted, expected literal string"
            if number_then_words(at).is_some() =>
        {
            let (number, rest) = number_then_words(at).unwrap_or_default();
            format!(
                "expected a value: `{}` is a number followed by `{}`; write the number alone (a unit is not written, and a comment starts with #)",
                printable::line(number),
                printable::line(rest)
            )
        }
        // A word that is not quoted starting as true, false, inf or nan does (`fortyfive`,
        // `infrared`) is read as a boolean or a number gone wrong.
        "string values must be quoted, expected literal string"
        | "invalid boolean, expected `false`"
        | "invalid boolean, expected `true`"
        | "invalid float, expected `inf`"
        | "invalid float, expected `nan`" => {
            "expected a value: a number (2, -0.5, 1e-3), a \"quoted string\", an [array], an { inline = \"table\" } or true or false (a name or other text must be quoted)"
                .to_string()
        }
        "extra `=`, expected nothing" => "expected a value after `=`, found another `=`".to_string(),
        // A decimal comma (`radius = 0,75`): the number ended at the comma.
        "unexpected key or value, expected newline, `#`" if decimal_comma(text, span.start).is_some() => {
            format!(
                "expected the line to end after the number: a decimal is written with a point ({}), not a comma",
                decimal_comma(text, span.start).unwrap_or_default()
            )
        }
        // Nothing but comments (or nothing at all): the first table a scene needs is
        // missing, but the file is the thing to say.
        "missing field `camera`" if is_empty(text) => {
            "the scene is empty: expected at least its [camera] table (docs/scene-format.md)"
                .to_string()
        }
        "invalid basic string, expected `\"`" => {
            "expected `\"` to close the string opened on this line".to_string()
        }
        // A header starts its line; `[[1, 1, 1]]` after `colors =` is a value.
        _ => (line_start.then(|| header_plainer(message, at)).flatten())
            .or_else(|| serde_plainer(message))
            .unwrap_or_else(|| message.to_string()),
    }
}

/// The number written around a `,` at `at` of `text` that stands between two digits,
/// with a point for the comma: `0,75` is `0.75`.
fn decimal_comma(text: &str, at: usize) -> Option<String> {
    let (before, after) = (text.get(..at)?, text.get(at + 1..)?);
    let whole = before.len() - before.trim_end_matches(|c: char| c.is_ascii_digit()).len();
    let part = after.len() - after.trim_start_matches(|c: char| c.is_ascii_digit()).len();
    (text.get(at..=at) == Some(",") && whole > 0 && part > 0)
        .then(|| format!("{}.{}", &before[at - whole..], &after[..part]))
}

/// The word at `start` of `text` when it holds no digit and begins with a letter (or a
/// sign such as °): a unit after a number.
fn unit_at(text: &str, start: usize) -> Option<&str> {
    let rest = text.get(start..)?;
    let word = rest
        .split(|c: char| c.is_whitespace() || matches!(c, ',' | ']' | '}' | '#'))
        .next()?;
    let first = word.chars().next()?;
    let unit = !word.chars().any(|c| c.is_ascii_digit()) && !matches!(first, '.' | '-' | '+' | '_');
    unit.then_some(word)
}

/// A number and the words after it on its line: `45 deg` and `45°` are ("45", "deg")
/// and ("45", "°"): the longest start of the line that is a number, and what follows.
fn number_then_words(at: &str) -> Option<(&str, &str)> {
    let line = at.lines().next()?.trim();
    // A number starts with a digit, or a sign or point and a digit (`inf` and `nan`,
    // which Rust reads as numbers, start words such as `infrared`).
    let digit = line
        .trim_start_matches(['+', '-', '.'])
        .starts_with(|c: char| c.is_ascii_digit());
    if !digit {
        return None;
    }
    let ends = line
        .char_indices()
        .map(|(i, _)| i)
        .skip(1)
        .collect::<Vec<_>>();
    let end = ends
        .into_iter()
        .rev()
        .find(|&end| line[..end].trim_end().parse::<f64>().is_ok())?;
    let (number, rest) = (line[..end].trim_end(), line[end..].trim());
    (!rest.is_empty() && !rest.starts_with('#')).then_some((number, rest))
}

/// A table written as a list of tables (`[[materials]]`) or a list as one table
/// (`[lights]`): the header's brackets are the thing to change, so they are named.
fn header_plainer(message: &str, at: &str) -> Option<String> {
    let header = at.lines().next()?.trim();
    let name = |brackets: usize| {
        let inner = header.get(brackets..header.len().checked_sub(brackets)?)?;
        Some(printable::line(inner.trim()))
    };
    if header.starts_with("[[") && header.ends_with("]]") {
        let name = name(2)?;
        // serde reads a list as a struct's fields in order, so a struct's table written
        // as a list fails at its first field, in words of that field's type.
        return match message {
            "invalid type: sequence, expected a map" => Some(format!(
                "`{name}` is a table of named entries, not a list: write [{name}.NAME] for each one, not [[{name}]]"
            )),
            _ if message.starts_with("invalid type: ")
                || message.starts_with("invalid length ") =>
            {
                Some(format!(
                    "`{name}` is one table, not a list: write [{name}], not [[{name}]]"
                ))
            }
            _ => None,
        };
    }
    if header.starts_with('[')
        && header.ends_with(']')
        && message == "invalid type: map, expected a sequence"
    {
        // `[spheres.0]` for the first sphere: the list is `spheres`.
        let written = name(1)?;
        let list = written.split('.').next().unwrap_or_default();
        return Some(format!(
            "`{list}` is a list of tables: write [[{list}]] for each one, not [{written}]"
        ));
    }
    None
}

/// Whether `text` holds nothing but blank lines, comments and a byte order mark.
fn is_empty(text: &str) -> bool {
    text.trim_start_matches('\u{feff}')
        .lines()
        .all(|l| l.trim().is_empty() || l.trim_start().starts_with('#'))
}

/// serde's messages of a value of the wrong type or length, or a missing key.
fn serde_plainer(message: &str) -> Option<String> {
    if let Some(rest) = message.strip_prefix("invalid type: ") {
        let (found, expected) = rest.rsplit_once(", expected ")?;
        return Some(format!(
            "expected {}, found {}",
            expected_words(expected),
            found_words(found)
        ));
    }
    if let Some(rest) = message.strip_prefix("invalid length ") {
        let (length, expected) = rest.split_once(", expected ")?;
        let n: usize = length.parse().ok()?;
        let values = if n == 1 { "value" } else { "values" };
        return Some(format!("expected {expected}, found {n} {values}"));
    }
    // A lesson's own key written at the top (`[[questions]]`): its table is named.
    if let Some(rest) = message.strip_prefix("unknown field `") {
        let (field, expected) = rest.split_once("`, expected ")?;
        let lessons = ["probes", "exercises", "questions"];
        return (lessons.contains(&field) && expected.contains("`lesson`")).then(|| {
            format!("{message}; `{field}` belong to the lesson: write them in [lesson] (or as [[lesson.{field}]] tables)")
        });
    }
    let field = message.strip_prefix("missing field `")?.strip_suffix('`')?;
    Some(format!("`{field}` is missing, and has no default"))
}

/// What serde says was expected, without Rust's type names.
fn expected_words(expected: &str) -> &str {
    match expected {
        "f64" | "f32" => "a number",
        "u8" | "u16" | "u32" | "u64" | "usize" => "a whole number, 0 or more",
        "i8" | "i16" | "i32" | "i64" | "isize" => "a whole number",
        "a sequence" => "an array",
        other => other,
    }
}

/// What serde says was found, in TOML's words (an array, not a sequence).
fn found_words(found: &str) -> String {
    let kinds = [
        ("string ", "the text "),
        ("floating point ", "the number "),
        ("integer ", "the whole number "),
        ("boolean ", ""),
    ];
    for (serde, toml) in kinds {
        if let Some(value) = found.strip_prefix(serde) {
            return format!("{toml}{}", printable::line(value.trim_matches('`')));
        }
    }
    match found {
        "sequence" => "an array".to_string(),
        "map" => "a table".to_string(),
        other => other.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::plainer;

    #[test]
    fn a_decimal_comma_is_said_to_be_one() {
        let comma = "unexpected key or value, expected newline, `#`";
        let text = "radius = 12,5\n";
        assert_eq!(
            plainer(comma, text, 11..12),
            "expected the line to end after the number: a decimal is written with a point (12.5), not a comma"
        );
        // A comma that is no decimal's keeps the toml crate's words.
        assert_eq!(plainer(comma, "x = 1, y = 2\n", 5..6), comma);
    }

    #[test]
    fn a_lessons_questions_written_at_the_top_are_said_to_be_the_lessons() {
        let top = "unknown field `questions`, expected one of `camera`, `lesson`";
        assert_eq!(
            plainer(top, "", 0..0),
            format!(
                "{top}; `questions` belong to the lesson: write them in [lesson] (or as [[lesson.questions]] tables)"
            )
        );
        let sphere = "unknown field `questions`, expected one of `center`, `radius`";
        assert_eq!(plainer(sphere, "", 0..0), sphere);
    }

    #[test]
    fn serde_speaks_of_numbers_arrays_and_tables_not_rust_types() {
        let cases = [
            (
                "invalid type: string \"big\", expected f64",
                "expected a number, found the text \"big\"",
            ),
            (
                "invalid type: sequence, expected f64",
                "expected a number, found an array",
            ),
            (
                "invalid type: floating point `1.5`, expected u32",
                "expected a whole number, 0 or more, found the number 1.5",
            ),
            (
                "invalid type: boolean `true`, expected a string",
                "expected a string, found true",
            ),
            (
                "invalid type: map, expected a sequence",
                "expected an array, found a table",
            ),
            (
                "invalid length 2, expected an array of length 3",
                "expected an array of length 3, found 2 values",
            ),
            (
                "invalid length 1, expected an array of length 3",
                "expected an array of length 3, found 1 value",
            ),
            (
                "missing field `center`",
                "`center` is missing, and has no default",
            ),
            // What it does not know stays as it is.
            (
                "unknown field `raduis`, expected one of `center`, `radius`",
                "unknown field `raduis`, expected one of `center`, `radius`",
            ),
        ];
        for (message, plain) in cases {
            assert_eq!(plainer(message, "", 0..0), plain, "{message}");
        }
    }

    #[test]
    fn a_table_written_as_a_list_and_a_list_as_a_table_are_named() {
        let cases = [
            (
                "invalid type: sequence, expected a map",
                "[[materials]]\nname = \"m\"\n",
                "`materials` is a table of named entries, not a list: write [materials.NAME] for each one, not [[materials]]",
            ),
            (
                "invalid type: map, expected an array of length 3",
                "[[camera]]\neye = [0, 0, 0]\n",
                "`camera` is one table, not a list: write [camera], not [[camera]]",
            ),
            (
                "invalid type: map, expected a sequence",
                "[lights]\nposition = [0, 1, 0]\n",
                "`lights` is a list of tables: write [[lights]] for each one, not [lights]",
            ),
            (
                "invalid type: map, expected a sequence",
                "[spheres.0]\nradius = 1\n",
                "`spheres` is a list of tables: write [[spheres]] for each one, not [spheres.0]",
            ),
            // An inline value of the wrong kind is not a header.
            (
                "invalid type: map, expected a sequence",
                "{ x = 1 }",
                "expected an array, found a table",
            ),
        ];
        for (message, text, plain) in cases {
            assert_eq!(plainer(message, text, 0..text.len()), plain, "{text}");
        }
    }

    #[test]
    fn an_indented_header_is_a_header() {
        let text = "  [[camera]]\neye = [0, 0, 0]\n";
        assert_eq!(
            plainer(
                "invalid type: map, expected an array of length 3",
                text,
                2..text.len()
            ),
            "`camera` is one table, not a list: write [camera], not [[camera]]"
        );
    }

    #[test]
    fn a_list_of_arrays_after_a_key_is_not_a_header() {
        let text = "colors = [[1, 1, 1]]\n";
        let message = "invalid length 1, expected an array of length 2";
        assert_eq!(
            plainer(message, text, 9..20),
            "expected an array of length 2, found 1 value"
        );
    }

    #[test]
    fn an_empty_scene_is_said_to_be() {
        let missing = "missing field `camera`";
        for text in ["", "\u{feff}", "# notes\n\n  # more\n"] {
            assert_eq!(
                plainer(missing, text, 0..0),
                "the scene is empty: expected at least its [camera] table (docs/scene-format.md)"
            );
        }
        assert_eq!(
            plainer(missing, "[render]\nmax_depth = 2\n", 0..0),
            "`camera` is missing, and has no default"
        );
        assert_eq!(
            plainer("extra `=`, expected nothing", "r = = 1", 4..5),
            "expected a value after `=`, found another `=`"
        );
    }

    #[test]
    fn a_missing_bracket_or_quote_is_named() {
        let missing = "missing comma between array elements, expected `,`";
        let text = "center = [1, 2, 3\nradius = 1\n";
        let next_line = text.find("radius").unwrap();
        assert_eq!(
            plainer(missing, text, next_line..next_line + 1),
            "expected `,` and another value, or `]` to close the array: is the `]` of the line before missing?"
        );
        let text = "center = [1, 2 3]\n";
        let at = text.find(" 3").unwrap() + 1;
        assert_eq!(
            plainer(missing, text, at..at + 1),
            "expected `,` between the array's values, or `]` to close it"
        );
        assert_eq!(
            plainer(
                "invalid basic string, expected `\"`",
                "name = \"orange\n",
                14..14
            ),
            "expected `\"` to close the string opened on this line"
        );
        assert!(
            plainer(
                "string values must be quoted, expected literal string",
                "r = \n",
                4..4
            )
            .starts_with("expected a value: a number (2, -0.5, 1e-3), a \"quoted string\"")
        );
    }
}
