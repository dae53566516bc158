//! Text that fits its panel without being cut silently: a line of numbers too long for
//! its room wraps between formulas, never inside one; a row that cannot wrap ends in an
//! ellipsis.

use ratatui::text::Span;
use std::borrow::Cow;

/// The width of `text` in terminal columns.
pub fn width(text: &str) -> usize {
    Span::raw(text).width()
}

/// `text` cut to `room` columns, its last column an ellipsis when it had to be cut.
pub fn clip(text: &str, room: usize) -> Cow<'_, str> {
    if width(text) <= room {
        return Cow::Borrowed(text);
    }
    let mut out = String::new();
    let mut used = 0;
    for c in text.chars() {
        let mut bytes = [0; 4];
        let w = width(c.encode_utf8(&mut bytes));
        if used + w + 1 > room {
            break;
        }
        out.push(c);
        used += w;
    }
    if room > 0 {
        out.push('…');
    }
    Cow::Owned(out)
}

/// `words` in lines of at most `room` columns, joined by single spaces, each whole where
/// a line holds it (continuation lines hang two cells in); a word wider than a line is
/// wrapped as a line of details is.
pub fn pack(words: &[&str], room: usize) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    let mut current = String::new();
    for word in words {
        let joined = if current.is_empty() {
            word.to_string()
        } else {
            format!("{current} {word}")
        };
        if width(&joined) <= room {
            current = joined;
            continue;
        }
        if !current.is_empty() {
            out.push(std::mem::take(&mut current));
        }
        let lead = if out.is_empty() { "" } else { "  " };
        let mut wrapped = wrap(&format!("{lead}{word}"), room);
        current = wrapped.pop().unwrap_or_default();
        out.extend(wrapped);
    }
    if !current.is_empty() {
        out.push(current);
    }
    out
}

/// `text` quoted as it is, its runs of spaces kept, in lines of at most `room` columns
/// indented by `indent`: each broken after a space in its second half where it has
/// one, else where the room ends.
pub fn quote(text: &str, room: usize, indent: usize) -> Vec<String> {
    let pad = " ".repeat(indent.min(room.saturating_sub(1)));
    let room = room.saturating_sub(pad.len()).max(1);
    let mut out = Vec::new();
    let mut rest = text;
    while !rest.is_empty() {
        // The longest head that fits, a character at least.
        let ends = rest.char_indices().map(|(i, c)| i + c.len_utf8());
        let first = ends.clone().next().unwrap_or(rest.len());
        let fits = ends
            .take_while(|&end| width(&rest[..end]) <= room)
            .last()
            .unwrap_or(first);
        let at = if fits == rest.len() {
            fits
        } else {
            rest[..fits]
                .rfind(' ')
                .map(|i| i + 1)
                .filter(|&at| at > fits / 2)
                .unwrap_or(fits)
        };
        out.push(format!("{pad}{}", &rest[..at]));
        rest = &rest[at..];
    }
    out
}

/// `line` as it is, its runs of spaces kept, in lines of at most `room` columns: broken
/// after a space as [`quote`] does, each line after the first two columns under the
/// first's indent (pseudo-code, a comparison's row).
pub fn hang(line: &str, room: usize) -> Vec<String> {
    let text = line.trim_start();
    let indent = line.len() - text.len();
    // The first line has the room its own indent leaves; the lines after it two less.
    let Some(first) = quote(text, room, indent).into_iter().next() else {
        return Vec::new();
    };
    let head = &first[indent.min(room.saturating_sub(1))..];
    let mut lines = vec![format!("{}{head}", &line[..indent])];
    lines.extend(quote(&text[head.len()..], room, indent + 2));
    lines
}

/// `line` wrapped to `room` columns between its formulas: at the two spaces that separate
/// them, before an arrow, after a comma, semicolon or colon. A formula longer than the room alone breaks
/// before an `=`, then at a space. Continuation lines are indented under the first.
pub fn wrap(line: &str, room: usize) -> Vec<String> {
    if width(line) <= room {
        return vec![line.to_string()];
    }
    let indent = line.len() - line.trim_start().len();
    // Continuation lines hang two cells in, as far as the room allows.
    let hang = " ".repeat((indent + 2).min(room.saturating_sub(1)));
    let mut out: Vec<String> = Vec::new();
    let mut current = line[..indent].to_string();
    for (gap, piece) in pieces(&line[indent..]) {
        let fresh = current.trim().is_empty();
        let joined = if fresh {
            format!("{current}{piece}")
        } else {
            format!("{current}{gap}{piece}")
        };
        if width(&joined) <= room {
            current = joined;
            continue;
        }
        current = if fresh {
            joined
        } else {
            out.push(current);
            format!("{hang}{piece}")
        };
        // A piece wider than a whole line breaks inside, at its weakest points.
        while width(&current) > room {
            let (head, tail) = split_inside(&current, room, hang.len());
            let next = format!("{hang}{tail}");
            // Every split must shorten the line; one that cannot stays whole.
            if next.len() >= current.len() {
                break;
            }
            out.push(head);
            current = next;
        }
    }
    out.push(current);
    out
}

/// The formulas of a line of details, each with the gap before it: split at two spaces,
/// before `→`, after `, `, `; ` and `: ` (not inside parentheses: a vector stays whole).
fn pieces(text: &str) -> Vec<(&'static str, String)> {
    let mut out = Vec::new();
    for formula in text.split("  ").filter(|f| !f.trim().is_empty()) {
        let formula = formula.trim();
        let mut gap = "  ";
        let (mut start, mut depth) = (0, 0usize);
        for (i, c) in formula.char_indices() {
            match c {
                '(' | '[' => depth += 1,
                ')' | ']' => depth = depth.saturating_sub(1),
                _ => {}
            }
            let rest = &formula[i..];
            let end = if depth > 0 {
                None
            } else if rest.starts_with(" → ") {
                Some(i)
            } else if rest.starts_with(", ") || rest.starts_with("; ") || rest.starts_with(": ") {
                Some(i + 1)
            } else {
                None
            };
            if let Some(end) = end.filter(|&e| e > start) {
                out.push((gap, formula[start..end].trim().to_string()));
                start = end;
                gap = " ";
            }
        }
        out.push((gap, formula[start..].trim().to_string()));
    }
    out
}

/// `line` (wider than `room`) in two: the head as long as fits, ending before an
/// operator if one is past the middle, else at a space (outside parentheses if there is
/// one), else anywhere.
fn split_inside(line: &str, room: usize, indent: usize) -> (String, String) {
    const OPERATORS: [&str; 7] = [" = ", " · ", " + ", " − ", " > ", " < ", " ≤ "];
    let fits: usize = line
        .char_indices()
        .map(|(i, c)| i + c.len_utf8())
        .take_while(|&end| width(&line[..end]) <= room)
        .last()
        .unwrap_or(0);
    let head = &line[..fits];
    // Where a break may go: spaces outside parentheses, so that a vector stays whole.
    let mut depth = 0usize;
    let mut outside = Vec::new();
    for (i, c) in head.char_indices() {
        match c {
            '(' | '[' => depth += 1,
            ')' | ']' => depth = depth.saturating_sub(1),
            ' ' if depth == 0 && i > indent => outside.push(i),
            _ => {}
        }
    }
    let middle = indent + room.saturating_sub(indent) / 2;
    let operator = outside
        .iter()
        .copied()
        .filter(|&i| i >= middle && OPERATORS.iter().any(|op| head[i..].starts_with(op)))
        .max();
    let space = outside
        .last()
        .copied()
        .or_else(|| head.rfind(' ').filter(|&i| i > indent));
    // No space at all: cut where the room ends (a character at least, on its boundary).
    let anywhere = || {
        if fits > indent {
            fits
        } else {
            line.char_indices()
                .map(|(i, c)| i + c.len_utf8())
                .find(|&end| end > indent)
                .unwrap_or(line.len())
        }
    };
    let at = operator.or(space).unwrap_or_else(anywhere);
    (
        line[..at].trim_end().to_string(),
        line[at..].trim_start().to_string(),
    )
}

#[cfg(test)]
mod tests {
    use super::{clip, hang, pack, quote, wrap};

    #[test]
    fn a_hung_line_fills_its_first_line_and_hangs_the_rest_two_in() {
        let line = "    for each light Li: shade the point";
        assert_eq!(
            hang(line, 24),
            ["    for each light Li: ", "      shade the point"]
        );
        assert_eq!(hang(line, 80), [line]);
        assert!(hang("", 10).is_empty());
    }

    #[test]
    fn packed_words_stay_whole_where_a_line_holds_them() {
        let words = ["canopy[88]", "from terrain.obj", "line 251:"];
        assert_eq!(pack(&words, 40), ["canopy[88] from terrain.obj line 251:"]);
        assert_eq!(
            pack(&words, 30),
            ["canopy[88] from terrain.obj", "  line 251:"]
        );
        assert_eq!(
            pack(&words, 18),
            ["canopy[88]", "  from terrain.obj", "  line 251:"]
        );
        // A word wider than a line wraps, the rest following it where there is room.
        assert_eq!(
            pack(&["from a/very/long/path/terrain.obj", "line 2:"], 20),
            ["from", "  a/very/long/path/t", "  errain.obj line 2:"]
        );
    }

    #[test]
    fn a_quoted_line_keeps_its_spaces_and_breaks_after_one() {
        assert_eq!(quote("f   1 2  3", 40, 2), ["  f   1 2  3"]);
        assert_eq!(
            quote("f 191125//191125   191126//191126 191127//191127", 24, 2),
            [
                "  f 191125//191125   ",
                "  191126//191126 ",
                "  191127//191127"
            ]
        );
        // No space in the second half: broken where the room ends.
        assert_eq!(quote("abcdefghij", 6, 2), ["  abcd", "  efgh", "  ij"]);
        // However narrow, every line holds a character.
        assert_eq!(quote("ab", 1, 2), ["a", "b"]);
        // Put back together, the text is whole.
        let text = "f 1//1  2//2\t3//3 # a comment with  two spaces and ümlauts";
        assert_eq!(
            quote(text, 11, 2)
                .iter()
                .map(|l| &l[2..])
                .collect::<String>(),
            text
        );
    }

    #[test]
    fn details_wrap_between_formulas() {
        let line = "  a = d·d = 1.023  b = 2 d·(o − c) = -9.264  c = |o − c|² − r² = 20.33";
        assert_eq!(
            wrap(line, 44),
            [
                "  a = d·d = 1.023  b = 2 d·(o − c) = -9.264",
                "    c = |o − c|² − r² = 20.33"
            ]
        );
        assert_eq!(
            wrap(
                "  b² − 4ac = 2.583 > 0 → two roots: t0 = 3.740, t1 = 5.311",
                40
            ),
            [
                "  b² − 4ac = 2.583 > 0 → two roots:",
                "    t0 = 3.740, t1 = 5.311"
            ]
        );
        assert_eq!(wrap("short", 40), ["short"]);
        assert_eq!(
            wrap(
                "origin (0, 1.600, 6.000)  direction (0.001381, -0.1335, -0.9910)",
                44
            ),
            [
                "origin (0, 1.600, 6.000)",
                "  direction (0.001381, -0.1335, -0.9910)"
            ]
        );
    }

    #[test]
    fn a_formula_wider_than_the_room_breaks_before_an_equals_sign() {
        let lines = wrap("specular = ks (R·V)^n vis · light, R·V = -0.2625", 24);
        assert_eq!(
            lines,
            ["specular = ks (R·V)^n", "  vis · light,", "  R·V = -0.2625"]
        );
        for line in wrap("a_very_long_name_without_any_space_at_all = 1", 12) {
            assert!(super::width(&line) <= 12, "{line}");
        }
        // Rooms narrower than the indent still make progress, a character at a time.
        assert_eq!(wrap("  →→→", 2).concat().replace(' ', ""), "→→→");
    }

    #[test]
    fn a_long_line_ends_in_an_ellipsis_and_a_short_one_is_kept() {
        assert_eq!(clip("hit floor t=2.310", 30), "hit floor t=2.310");
        assert_eq!(clip("hit floor t=2.310", 9), "hit floo…");
        assert_eq!(clip("hit floor t=2.310", 17), "hit floor t=2.310");
        assert_eq!(clip("d·n → Δ", 4), "d·n…");
        assert_eq!(clip("abc", 0), "");
    }

    #[test]
    fn every_lesson_detail_wraps_within_its_room_and_keeps_its_words() {
        use crate::tree::{RayTree, node_details};
        let words = |text: &str| {
            text.split_whitespace()
                .map(str::to_string)
                .collect::<Vec<_>>()
        };
        let mut lines = 0;
        for lesson in crate::lesson::all() {
            let scene = lesson.scene().unwrap();
            for probe in &scene.lesson.as_ref().unwrap().probes {
                let tree = RayTree::of_pixel(&scene, probe.pixel.0, probe.pixel.1);
                for node in tree.nodes() {
                    for line in node_details(&tree, node) {
                        for room in [28, 44, 60] {
                            let wrapped = wrap(&line, room);
                            for part in &wrapped {
                                assert!(super::width(part) <= room, "{room}: {part:?} of {line:?}");
                            }
                            assert_eq!(words(&wrapped.join(" ")), words(&line), "{line:?}");
                        }
                        lines += 1;
                    }
                }
            }
        }
        assert!(lines > 1000, "{lines} lines");
    }

    proptest::proptest! {
        /// Whatever the text and the room, wrapping keeps every character but the
        /// blanks it breaks at, and no line is wider than the room unless one character
        /// alone is.
        #[test]
        fn wrapping_keeps_every_character(
            text in "[ a-c(),=·→²]{0,60}",
            room in 1usize..50,
        ) {
            let lines = wrap(&text, room);
            let ink = |t: &str| t.chars().filter(|c| *c != ' ').collect::<String>();
            proptest::prop_assert_eq!(ink(&lines.concat()), ink(&text));
            for line in &lines {
                proptest::prop_assert!(
                    super::width(line) <= room || line.trim().chars().count() <= 1,
                    "{:?} at {}: {:?}", text, room, lines
                );
            }
        }
    }
}
