//! Where in an OBJ file a fault is: `tobj` says what is wrong but not where, so the line
//! is found here, from the bytes it had consumed when it stopped, or by a scan for the
//! line (a face index out of bounds: see `corners`).

use std::io::BufRead;

/// A reader that counts the lines `tobj` has taken, to say where it stopped.
pub(super) struct Counting<'b> {
    pub(super) rest: &'b [u8],
    pub(super) lines: usize,
    pub(super) ended_line: bool,
}

impl std::io::Read for Counting<'_> {
    fn read(&mut self, out: &mut [u8]) -> std::io::Result<usize> {
        let n = self.rest.len().min(out.len());
        out[..n].copy_from_slice(&self.rest[..n]);
        self.consume(n);
        Ok(n)
    }
}

impl BufRead for Counting<'_> {
    fn fill_buf(&mut self) -> std::io::Result<&[u8]> {
        Ok(self.rest)
    }

    fn consume(&mut self, n: usize) {
        let (taken, rest) = self.rest.split_at(n);
        self.lines += taken.iter().filter(|&&b| b == b'\n').count();
        if let Some(&last) = taken.last() {
            self.ended_line = last == b'\n';
        }
        self.rest = rest;
    }
}

impl Counting<'_> {
    /// The line being read: the last one taken whole, or the one taken in part.
    pub(super) fn line(&self) -> usize {
        if self.ended_line {
            self.lines
        } else {
            self.lines + 1
        }
    }
}

/// The lines of an OBJ file's bytes, numbered from 1, as text.
pub(super) fn lines(bytes: &[u8]) -> impl Iterator<Item = (usize, std::borrow::Cow<'_, str>)> {
    bytes
        .split(|&b| b == b'\n')
        .enumerate()
        .map(|(i, line)| (i + 1, String::from_utf8_lossy(line)))
}

/// The first vertex that gives a colour (`v x y z r g b`) where the first vertex gives
/// none, or none where it does: `tobj` keeps colours only when every vertex has one,
/// and refuses a face that names a vertex past the ones that did.
pub(super) fn vertex_colour_odd_one(bytes: &[u8]) -> Option<usize> {
    let mut first = None;
    lines(bytes).find_map(|(number, line)| {
        let mut words = words(&line);
        if words.next() != Some("v") {
            return None;
        }
        let coloured = words.count() >= 6;
        (*first.get_or_insert(coloured) != coloured).then_some(number)
    })
}

/// The first element line (a vertex, normal, texture coordinate, face, line or point)
/// that ends in `\\`: OBJ's way to go on with it on the next line, which `tobj` does not
/// read (it takes the `\\` for a corner or a number, or leaves the rest out).
pub(super) fn continued_line(bytes: &[u8]) -> Option<usize> {
    let element = |line: &[u8]| {
        matches!(
            super::halves::first_word(line),
            b"v" | b"vt" | b"vn" | b"f" | b"l" | b"p"
        )
    };
    memchr::memchr_iter(b'\\', bytes).find_map(|at| {
        let end = memchr::memchr(b'\n', &bytes[at..]).map_or(bytes.len(), |i| at + i);
        let start = memchr::memrchr(b'\n', &bytes[..at]).map_or(0, |i| i + 1);
        // A comment may end in one (`# C:\\models\\`).
        let before = &bytes[start..at];
        (bytes[at + 1..end].iter().all(u8::is_ascii_whitespace)
            && element(before)
            && !before.contains(&b'#'))
        .then(|| memchr::memchr_iter(b'\n', &bytes[..start]).count() + 1)
    })
}

/// The text after a UTF-8 byte order mark, if it starts with one (as some exporters
/// write): `tobj` would take the mark as part of the first line's first word, and a
/// vertex there would be left out without a word, every index after it shifted.
pub(super) fn without_bom(bytes: &[u8]) -> &[u8] {
    bytes.strip_prefix(b"\xef\xbb\xbf").unwrap_or(bytes)
}

/// The first face of fewer than three corners (a comment cut off), and its corners:
/// `tobj` refuses one of none (`f` alone) only when its object ends, lines later, and
/// takes one of one or two (`f 1 2`) as a point or a line, no surface.
pub(super) fn face_of_few_corners(bytes: &[u8]) -> Option<(usize, usize)> {
    lines(bytes).find_map(|(number, line)| {
        let mut words = words(&line);
        if words.next() != Some("f") {
            return None;
        }
        let corners = words.take(3).count();
        (corners < 3).then_some((number, corners))
    })
}

/// What a statement `tobj` refused should hold after its first word.
#[derive(Clone, Copy)]
pub(super) enum Holds {
    /// At least this many numbers (a vertex's x y z).
    Numbers(usize),
    /// Corners, each `v`, `v/vt`, `v//vn` or `v/vt/vn` in whole numbers.
    Corners,
}

/// Where the statement of `line` stops being what it `holds`: the column (from 1) and
/// what is found there (`` `one` ``, `2 numbers`); None when it looks whole (the fault
/// is one the words do not show).
pub(super) fn misread(line: &str, holds: Holds) -> Option<(usize, String)> {
    let line = line.split('#').next().unwrap_or_default();
    // Each word after the first, with its column, counted as the words go.
    let mut column = 0;
    let mut after_blank = true;
    let mut words = line
        .char_indices()
        .filter_map(|(at, c)| {
            column += 1;
            let starts = after_blank && !c.is_whitespace();
            after_blank = c.is_whitespace();
            starts.then(|| {
                (
                    column,
                    line[at..].split_whitespace().next().unwrap_or_default(),
                )
            })
        })
        .skip(1);
    let whole = |s: &str| s.parse::<i64>().is_ok();
    match holds {
        // Every word a number (a vertex may go on with w, or a colour), and enough.
        Holds::Numbers(needed) => {
            let mut found = 0;
            for (column, word) in words.by_ref() {
                if word.parse::<f64>().is_err() {
                    return Some((column, format!("`{word}`")));
                }
                found += 1;
            }
            (found < needed).then(|| {
                let numbers = if found == 1 { "number" } else { "numbers" };
                let end = line.trim_end().chars().count() + 1;
                (end, format!("{found} {numbers}"))
            })
        }
        Holds::Corners => words
            .find(|(_, corner)| {
                let parts: Vec<&str> = corner.split('/').collect();
                let rest_ok = parts[1..].iter().all(|p| p.is_empty() || whole(p));
                !(parts.len() <= 3 && whole(parts[0]) && rest_ok)
            })
            .map(|(column, corner)| (column, format!("`{corner}`"))),
    }
}

/// The first face of `bytes` with a corner that is no corner (`//1`, which names no
/// vertex): its line, the column and what is found there.
pub(super) fn misread_face(bytes: &[u8]) -> Option<(usize, (usize, String))> {
    lines(bytes)
        .filter(|(_, line)| words(line).next() == Some("f"))
        .find_map(|(number, line)| Some((number, misread(&line, Holds::Corners)?)))
}

/// Line `number` (from 1) of `bytes`.
pub(super) fn line_of(bytes: &[u8], number: usize) -> Option<String> {
    let (_, line) = lines(bytes).nth(number.checked_sub(1)?)?;
    Some(line.into_owned())
}

/// The words of a line before its comment.
pub(super) fn words(line: &str) -> std::str::SplitWhitespace<'_> {
    line.split('#')
        .next()
        .unwrap_or_default()
        .split_whitespace()
}

/// Whether a vertex coordinate is one a scene may hold: finite (tobj reads `nan`, `inf`
/// and `1e999` as numbers) and no larger than a scene's own numbers may be, so that
/// products of coordinates (a triangle's area, Möller–Trumbore's determinant) stay far
/// from overflow.
pub(super) fn coordinate_in_range(x: f64) -> bool {
    x.abs() <= crate::scene::MAX_MAGNITUDE
}

/// The first `v` line with a coordinate out of range (see [`coordinate_in_range`]), a
/// comment cut off (`v 0 0 inf# c`, read again without it).
pub(super) fn vertex_out_of_range(bytes: &[u8]) -> Option<usize> {
    lines(bytes).find_map(|(number, line)| {
        let mut words = words(&line);
        if words.next() != Some("v") {
            return None;
        }
        let numbers: Vec<f64> = words.map_while(|w| w.parse().ok()).collect();
        // A fourth number alone is w, which tobj divides the three by (`v 1000 0 0 1e-7`
        // is x = 1e10); three more are a colour.
        let w = match numbers.len() {
            4 => numbers[3],
            _ => 1.0,
        };
        numbers
            .iter()
            .take(3)
            .any(|x| !coordinate_in_range(x / w))
            .then_some(number)
    })
}

/// `line N (`TEXT`)`: where in the file, with the line as written (made printable, and
/// cut when long), so that a message shows what was read there.
pub(super) fn at_line(bytes: &[u8], number: usize) -> String {
    let text = line_of(bytes, number).unwrap_or_default();
    let shown = crate::printable::line(text.trim());
    let cut: String = shown.chars().take(60).collect();
    let more = if cut.len() < shown.len() { "…" } else { "" };
    format!("line {number} (`{cut}{more}`)")
}
