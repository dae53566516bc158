//! Where in an OBJ file a fault is: `tobj` says what is wrong but not where, so the line
//! is found here, from the bytes it had consumed when it stopped or, for a face index
//! out of bounds (found only when a whole object is read), by a scan for the face.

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
fn lines(bytes: &[u8]) -> impl Iterator<Item = (usize, std::borrow::Cow<'_, str>)> {
    bytes
        .split(|&b| b == b'\n')
        .enumerate()
        .map(|(i, line)| (i + 1, String::from_utf8_lossy(line)))
}

/// The first face line naming a vertex, texture coordinate or normal (by `prefix`: `v`,
/// `vt`, `vn`) the file does not have: a positive index counts from the file's first
/// (so it may name one given later), a negative one back from the last given before it.
pub(super) fn face_out_of_bounds(bytes: &[u8], which: usize, prefix: &str) -> Option<usize> {
    let starts = |line: &str| line.split_whitespace().next() == Some(prefix);
    let total = lines(bytes).filter(|(_, line)| starts(line)).count() as i64;
    let mut given = 0i64;
    for (number, line) in lines(bytes) {
        let mut words = line.split_whitespace();
        match words.next() {
            Some(p) if p == prefix => given += 1,
            Some("f") => {
                let bad = words.any(|corner| {
                    corner
                        .split('/')
                        .nth(which)
                        .filter(|s| !s.is_empty())
                        .and_then(|s| s.parse::<i64>().ok())
                        // Index 0 is a fault for a vertex; for a texture coordinate or a
                        // normal `tobj` reads it as none given.
                        .is_some_and(|i| (i == 0 && which == 0) || i > total || -i > given)
                });
                if bad {
                    return Some(number);
                }
            }
            _ => {}
        }
    }
    None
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

/// The words of a line before its comment.
fn words(line: &str) -> std::str::SplitWhitespace<'_> {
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
        (words.next() == Some("v")
            && words
                .take(3)
                .any(|w| w.parse::<f64>().is_ok_and(|x| !coordinate_in_range(x))))
        .then_some(number)
    })
}

/// `line N (`TEXT`)`: where in the file, with the line as written (made printable, and
/// cut when long), so that a message shows what was read there.
pub(super) fn at_line(bytes: &[u8], number: usize) -> String {
    let text = lines(bytes)
        .nth(number - 1)
        .map_or_else(String::new, |(_, line)| line.trim().to_string());
    let shown = crate::printable::line(&text);
    let cut: String = shown.chars().take(60).collect();
    let more = if cut.len() < shown.len() { "…" } else { "" };
    format!("line {number} (`{cut}{more}`)")
}
