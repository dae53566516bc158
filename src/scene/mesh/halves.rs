//! Reading a large OBJ file on two threads. `tobj` reads one line after another; a file
//! of a million triangles takes it most of a second. So the file is cut at a line about
//! halfway through its faces and `tobj` reads the two parts at once: the first part as
//! it is, the second after every line of the first but its elements (the vertices,
//! normals, objects and groups, without the faces), so that a face's vertex indices,
//! absolute or relative, name what they name in the whole file. The models of the two
//! parts, in order, hold the file's triangles in the file's order.
//!
//! Where the two parts could read a face otherwise than the whole file does, the caller
//! reads the whole file on one thread instead (which also locates any real error):
//! - a face of the first part naming a vertex given only after the cut makes that part
//!   fail;
//! - a face of the first part naming a normal or texture coordinate when the file gives
//!   them only after the cut is not checked by `tobj` there: [`agree`] sees that the
//!   first part read none and the second some;
//! - a face corner without a normal takes, in `tobj`, the normal of the corner before
//!   it in its object (the first normal for the object's first corner), so the second
//!   part's first corner would take another than in the whole file if it names none
//!   while a face before the cut names one: the cut is made before a face whose first
//!   corner names a normal where there is one near the middle, and [`agree`] checks the
//!   rest.

/// Below this many bytes a file is read on one thread (by `tobj`, and its face lines
/// again by faces.rs): a second thread would not pay for itself.
pub(super) const TWO_THREADS_MIN: usize = 4 << 20;

/// How far past the middle of the faces the cut may move to find a face whose first
/// corner names a normal.
const CUT_WINDOW: usize = 64 << 10;

/// The first word of a line, split as `tobj` splits it (at Unicode white space); a line
/// that is not UTF-8 has none (and fails `tobj`'s reading of the part it is in).
pub(super) fn first_word(line: &[u8]) -> &[u8] {
    let space = |b: &u8| b.is_ascii() && char::from(*b).is_whitespace();
    // Read by bytes while they are ASCII, which they nearly always are; by characters
    // from the first that is not.
    let start = line.iter().position(|b| !space(b)).unwrap_or(line.len());
    let end = line[start..]
        .iter()
        .position(|b| space(b) || !b.is_ascii())
        .map_or(line.len(), |i| start + i);
    if line[..end].is_ascii() && line.get(end).is_none_or(u8::is_ascii) {
        return &line[start..end];
    }
    std::str::from_utf8(line)
        .ok()
        .and_then(|line| line.split_whitespace().next())
        .unwrap_or_default()
        .as_bytes()
}

/// A line without its comment: OBJ's comments run from `#` to the end of the line.
pub(super) fn before_comment(line: &[u8]) -> &[u8] {
    line.split(|&b| b == b'#').next().unwrap_or(line)
}

/// Lines the second part does not take from the first: the elements (faces, and the
/// lines and points `tobj` is told to leave out).
fn is_element(line: &[u8]) -> bool {
    matches!(first_word(line), b"f" | b"l" | b"p")
}

/// The corners of a face line that name a normal (`a//n` or `a/t/n`), in order; none
/// for any other line. Normal 0, which OBJ's counting from 1 does not have, names none:
/// `tobj` reads it as no normal at all.
pub(super) fn corner_normals(line: &[u8]) -> impl Iterator<Item = bool> + '_ {
    let line = before_comment(line);
    let words = std::str::from_utf8(line)
        .ok()
        .filter(|_| first_word(line) == b"f")
        .map(|line| line.split_whitespace().skip(1));
    words.into_iter().flatten().map(|corner| {
        corner
            .split('/')
            .nth(2)
            .is_some_and(|normal| normal.bytes().any(|b| matches!(b, b'1'..=b'9')))
    })
}

/// A face whose first corner names a normal.
fn face_with_normal(line: &[u8]) -> bool {
    corner_normals(line).next() == Some(true)
}

/// A face with a corner that names a normal. (Most faces of a file without normals have
/// no `/` at all, which is quicker to see.)
fn names_a_normal(line: &[u8]) -> bool {
    line.contains(&b'/') && corner_normals(line).any(|normal| normal)
}

/// The lines of `bytes`, each with its `\n` (the last without one when the text does
/// not end in one), as `split_inclusive` gives them, but found by `memchr`: a byte at a
/// time, finding the lines was most of a pass over a large file.
fn lines(bytes: &[u8]) -> impl Iterator<Item = &[u8]> {
    let mut ends = memchr::memchr_iter(b'\n', bytes);
    let mut start = 0;
    std::iter::from_fn(move || {
        let end = ends.next().map_or(bytes.len(), |i| i + 1);
        let line = &bytes[start..end];
        start = end;
        (!line.is_empty()).then_some(line)
    })
}

/// The start of the line after the one `offset` is in (the file's length past its last).
pub(super) fn next_line(bytes: &[u8], offset: usize) -> usize {
    bytes[offset..]
        .iter()
        .position(|&b| b == b'\n')
        .map_or(bytes.len(), |i| offset + i + 1)
}

/// Where to cut `bytes`: at the start of a face line about halfway through the faces (one
/// whose first corner names a normal if there is one near), or None for a small file or
/// one without faces after the middle. The faces' start is found
/// by bisection (to within a few lines: 4 KiB), as if the file gave its vertices first
/// and its faces after them, as exporters write them; in a file that mixes them the cut
/// is only less even.
pub(super) fn cut(bytes: &[u8]) -> Option<usize> {
    if bytes.len() < TWO_THREADS_MIN {
        return None;
    }
    let line_at = |start: usize| &bytes[start..next_line(bytes, start)];
    let face_at = |offset: usize| is_element(line_at(next_line(bytes, offset)));
    let (mut before, mut after) = (0, bytes.len());
    while after - before > 4096 {
        let middle = before + (after - before) / 2;
        if face_at(middle) {
            after = middle;
        } else {
            before = middle;
        }
    }
    let middle = next_line(bytes, after + (bytes.len() - after) / 2);
    let mut at = middle;
    while at < bytes.len() && !is_element(line_at(at)) {
        at = next_line(bytes, at);
    }
    let mut near = at;
    let last = (at + CUT_WINDOW).min(bytes.len());
    while near < last && !face_with_normal(line_at(near)) {
        near = next_line(bytes, near);
    }
    let at = if near < last { near } else { at };
    (at < bytes.len()).then_some(at)
}

/// The text `tobj` reads the part after a cut from.
pub(super) struct SecondPart<'b> {
    /// Every line before the cut but the elements, then the rest of the file: runs of
    /// the file's lines, read one after another rather than copied together (half the
    /// file, some 50 MB for a million triangles).
    runs: Vec<&'b [u8]>,
    /// Whether a face before the cut names a normal.
    normals_before: bool,
}

/// The second part of `bytes` cut at `at`.
pub(super) fn second_part(bytes: &[u8], at: usize) -> SecondPart<'_> {
    let (head, tail) = bytes.split_at(at);
    let mut runs = Vec::new();
    let mut normals_before = false;
    // The run of lines being kept: where it starts, and where the line read starts.
    let (mut run, mut line_start) = (0, 0);
    for line in lines(head) {
        if is_element(line) {
            runs.push(&head[run..line_start]);
            run = line_start + line.len();
            normals_before = normals_before || names_a_normal(line);
        }
        line_start += line.len();
    }
    runs.extend([&head[run..], tail]);
    runs.retain(|run| !run.is_empty());
    SecondPart {
        runs,
        normals_before,
    }
}

impl SecondPart<'_> {
    /// A reader of the part's text.
    pub(super) fn reader(&self) -> Runs<'_> {
        Runs {
            runs: &self.runs,
            current: &[],
        }
    }
}

/// A reader of runs of bytes, one after another.
pub(super) struct Runs<'r> {
    /// The runs not begun.
    runs: &'r [&'r [u8]],
    /// What is left of the run being read.
    current: &'r [u8],
}

impl std::io::Read for Runs<'_> {
    fn read(&mut self, out: &mut [u8]) -> std::io::Result<usize> {
        let n = std::io::BufRead::fill_buf(self)?.read(out)?;
        std::io::BufRead::consume(self, n);
        Ok(n)
    }
}

impl std::io::BufRead for Runs<'_> {
    fn fill_buf(&mut self) -> std::io::Result<&[u8]> {
        if let ([next, rest @ ..], true) = (self.runs, self.current.is_empty()) {
            (self.current, self.runs) = (next, rest);
        }
        Ok(self.current)
    }

    fn consume(&mut self, n: usize) {
        self.current = &self.current[n..];
    }
}

/// Whether the two parts' models, of `bytes` cut at `at`, can stand for the whole file's:
/// not when the face after the cut names no normal at its first corner and a face before
/// it names one (see the module's comment); not when the first part's faces have no
/// normals (texture coordinates, vertex colours) and the second's have some, which means
/// the file gives them only after the cut, where `tobj` could not see them for the first
/// part.
pub(super) fn agree(
    (bytes, at): (&[u8], usize),
    first: &[tobj::Model],
    (second, part): (&[tobj::Model], &SecondPart<'_>),
) -> bool {
    if part.normals_before && !face_with_normal(&bytes[at..next_line(bytes, at)]) {
        return false;
    }
    let has = |models: &[tobj::Model], data: fn(&tobj::Mesh) -> bool| {
        models.iter().any(|m| data(&m.mesh))
    };
    let faces = has(first, |m| !m.indices.is_empty());
    let kinds: [fn(&tobj::Mesh) -> bool; 3] = [
        |m| !m.normal_indices.is_empty(),
        |m| !m.texcoord_indices.is_empty(),
        |m| !m.vertex_color.is_empty(),
    ];
    !faces
        || kinds
            .iter()
            .all(|&kind| has(first, kind) || !has(second, kind))
}

#[cfg(test)]
pub(super) mod tests {
    use super::*;

    /// `count` vertices and normals, then the faces `face(i)` makes for i in 1..count.
    pub(in crate::scene::mesh) fn obj(count: usize, face: impl Fn(usize) -> String) -> String {
        let mut text = String::new();
        for i in 0..count {
            text.push_str(&format!("v {i} {} 0\nvn 0 {} 1\n", i % 7, i % 3));
        }
        for i in 1..count - 1 {
            text.push_str(&face(i));
        }
        text
    }

    #[test]
    fn the_cut_falls_on_a_face_with_a_normal_halfway_through_the_faces() {
        let text = obj(100_000, |i| {
            if i % 2 == 0 {
                format!("f {i}//{i} {}//1 {}//2\n", i + 1, i + 2)
            } else {
                format!("f {i} {} {}\n", i + 1, i + 2)
            }
        });
        let bytes = text.as_bytes();
        let faces_from = text.find("\nf ").unwrap() + 1;
        let at = cut(bytes).expect("a large file is cut");
        assert_eq!(bytes[at - 1], b'\n');
        assert!(face_with_normal(&bytes[at..next_line(bytes, at)]));
        let middle = faces_from + (bytes.len() - faces_from) / 2;
        assert!(
            at.abs_diff(middle) < 8192,
            "cut at {at}, faces' middle {middle}"
        );
        // The second part: every vertex and normal, no face of the first part, the rest.
        let part = second_part(bytes, at);
        assert!(part.normals_before);
        let mut text = String::new();
        std::io::Read::read_to_string(&mut part.reader(), &mut text).unwrap();
        assert_eq!(
            text.lines().filter(|l| l.starts_with("v ")).count(),
            100_000
        );
        assert_eq!(
            text.lines().filter(|l| l.starts_with("vn ")).count(),
            100_000
        );
        assert!(text.ends_with(std::str::from_utf8(&bytes[at..]).unwrap()));
        assert_eq!(text.len(), faces_from + (bytes.len() - at));
    }

    #[test]
    fn a_file_without_faces_naming_normals_is_cut_at_its_middle_face() {
        let text = obj(200_000, |i| format!("f {i} {} {}\n", i + 1, i + 2));
        let bytes = text.as_bytes();
        let at = cut(bytes).expect("a large file is cut");
        assert!(is_element(&bytes[at..next_line(bytes, at)]));
        assert!(!second_part(bytes, at).normals_before);
    }

    #[test]
    fn words_are_split_as_tobj_splits_them() {
        // A no-break space and a vertical tab are white space to tobj: these are faces.
        assert!(is_element("f\u{a0}1 2 3\n".as_bytes()));
        assert!(is_element(b"\x0bf 1 2 3\n"));
        assert!(is_element(b"  f 1 2 3\r\n"));
        assert!(!is_element(b"vn 0 0 1\n"));
        assert!(!is_element("fé 1 2 3\n".as_bytes()));
        assert!(face_with_normal(b"f 1//4 2 3"));
        assert!(face_with_normal(b"f 1/2/4 2 3"));
        assert!(!face_with_normal(b"f 1/2 2//4 3"));
        assert!(names_a_normal(b"f 1/2 2//4 3"));
        assert!(!names_a_normal(b"f 1/2 2/3 3/1"));
        assert!(!names_a_normal(b"vn 0/0 0 1"));
    }

    #[test]
    fn a_small_file_is_not_cut() {
        assert_eq!(cut(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), None);
    }
}
