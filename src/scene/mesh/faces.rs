//! What `tobj` does not say about an OBJ file's faces: which name no normal at some
//! corner, and which line of the file a triangle comes from. `tobj` gives a corner
//! without a normal the normal of the corner before it (the object's first normal at its
//! first corner), so a smooth mesh would shade the face by another face's normal; the
//! face lines are read here again to find those faces.

use super::halves::{TWO_THREADS_MIN, before_comment, corner_normals, first_word, next_line};
use super::obj_lines::without_bom;

/// The file's triangles (each face of n corners makes n − 2, in order, as `tobj` cuts
/// it) whose face has a corner without a normal, in order. A large file is read in two
/// halves at once.
pub(super) fn without_normals(bytes: &[u8]) -> Vec<u32> {
    if bytes.len() < TWO_THREADS_MIN {
        return in_part(bytes).found;
    }
    let (head, tail) = bytes.split_at(next_line(bytes, bytes.len() / 2));
    joined(std::thread::scope(|scope| {
        let second = scope.spawn(|| in_part(tail));
        let first = in_part(head);
        (
            first,
            second
                .join()
                .unwrap_or_else(|p| std::panic::resume_unwind(p)),
        )
    }))
}

/// What a part of a file's lines says of its faces' normals.
pub(super) struct Unnamed {
    /// The triangles whose face has a corner without a normal, numbered from the part's
    /// first.
    pub found: Vec<u32>,
    /// The triangles the part makes.
    pub made: u32,
}

/// [`without_normals`] of a file from that of its first part and the rest.
pub(super) fn joined((first, rest): (Unnamed, Unnamed)) -> Vec<u32> {
    let mut found = first.found;
    found.extend(rest.found.into_iter().map(|t| t + first.made));
    found
}

/// The face of the file that a triangle comes from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FaceLine {
    /// The line, counted from 1.
    pub line: usize,
    /// Its text, as the file has it (print it through `printable::line`).
    pub text: String,
    /// Which of the face's triangles it is (from 0), and how many the face makes: `tobj`
    /// cuts a face of n corners into n − 2, each with the first corner.
    pub cut: (u32, u32),
}

/// The face line of each of the file's triangles `wanted` (numbered as `tobj` numbers
/// them, as a mesh's tree names them), or None for a number past the file's triangles;
/// in one pass that stops at the last one wanted.
pub fn face_lines(bytes: &[u8], wanted: &[u32]) -> Vec<Option<FaceLine>> {
    face_lines_from(without_bom(bytes), Place::default(), wanted)
}

/// A line's start in an OBJ file: its byte offset, its number (counted from 0) and the
/// triangles of the faces before it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(super) struct Place {
    pub offset: u64,
    pub line: usize,
    pub triangle: u32,
}

/// The triangles a line makes when it is a face: `tobj` cuts a face of n corners into
/// n − 2 (a face of fewer than three, which it leaves out, makes none; an `l` line, a
/// polyline, is no face: the reading makes it a comment before `tobj` sees it).
pub(super) fn triangles_made(line: &[u8]) -> Option<u32> {
    corners(line).map(|(corners, _)| corners.saturating_sub(2) as u32)
}

/// [`face_lines`] of the lines from `place` on (`bytes` starting at it).
pub(super) fn face_lines_from(bytes: &[u8], place: Place, wanted: &[u32]) -> Vec<Option<FaceLine>> {
    let mut found = vec![None; wanted.len()];
    // The wanted triangles in the order their faces come, met in turn.
    let mut order: Vec<usize> = (0..wanted.len()).collect();
    order.sort_by_key(|&at| wanted[at]);
    let mut order = order.into_iter().peekable();
    let mut first = place.triangle;
    for (index, line) in bytes.split(|&b| b == b'\n').enumerate() {
        let Some(made) = triangles_made(line) else {
            continue;
        };
        let end = first.saturating_add(made);
        while let Some(at) = order.next_if(|&at| wanted[at] < end) {
            let triangle = wanted[at];
            // One before the lines given is not found in them.
            if triangle >= first {
                found[at] = Some(FaceLine {
                    line: place.line + index + 1,
                    text: String::from_utf8_lossy(line.trim_ascii_end()).into_owned(),
                    cut: (triangle - first, made),
                });
            }
        }
        if order.peek().is_none() {
            break;
        }
        first = end;
    }
    found
}

/// [`without_normals`] of whole lines, numbering their triangles from 0; and how many
/// triangles they make.
pub(super) fn in_part(bytes: &[u8]) -> Unnamed {
    let mut found = Vec::new();
    let mut first = 0u32;
    for line in bytes.split(|&b| b == b'\n') {
        let Some((corners, all_named)) = corners(line) else {
            continue;
        };
        let made = corners.saturating_sub(2) as u32;
        if !all_named {
            found.extend(first..first + made);
        }
        first += made;
    }
    Unnamed { found, made: first }
}

/// A face line's corners, and whether every one names a normal; None for another line.
fn corners(line: &[u8]) -> Option<(usize, bool)> {
    if !line.is_ascii() {
        let line = before_comment(line);
        return (first_word(line) == b"f").then(|| {
            corner_normals(line).fold((0, true), |(n, all), named| (n + 1, all && named))
        });
    }
    // Nearly every line, by bytes in one pass: words split at white space as `tobj`
    // splits them (for ASCII, `char::is_whitespace`), a corner naming a normal when a
    // digit other than 0 follows its second `/` (before any third; see corner_normals),
    // up to a comment's `#`.
    let space = |b: u8| char::from(b).is_whitespace();
    let mut at = line.iter().position(|&b| !space(b))?;
    if line[at] != b'f' || line.get(at + 1).is_some_and(|&b| !space(b)) {
        return None;
    }
    at += 1;
    let (mut corners, mut all_named) = (0, true);
    while at < line.len() && line[at] != b'#' {
        if space(line[at]) {
            at += 1;
            continue;
        }
        let (mut slashes, mut normal) = (0, false);
        while at < line.len() && !space(line[at]) && line[at] != b'#' {
            match line[at] {
                b'/' => slashes += 1,
                b'1'..=b'9' if slashes == 2 => normal = true,
                _ => {}
            }
            at += 1;
        }
        corners += 1;
        all_named &= normal;
    }
    Some((corners, all_named))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn faces_are_counted_in_triangles_and_those_missing_a_normal_named() {
        let text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0 1\n\
                    f 1//1 2//1 3//1\n\
                    f 1 2 3 4\n\
                    l 1 2\n\
                    f 2/1/1 4/1/1 3/1/1\n\
                    g other\n\
                    f\t1//1 2 3//1\r\n\
                    l 1 2 3\n\
                    f 1 2 3\n";
        // Triangle 0; the quad's 1 and 2, without normals; a line, none; 3; then a face
        // with one corner without a normal, 4; a polyline of three corners, none; and 5.
        assert_eq!(without_normals(text.as_bytes()), vec![1, 2, 4, 5]);
    }

    #[test]
    fn a_large_file_read_in_halves_numbers_its_triangles_as_one_pass_does() {
        // Over 4 MiB of faces, every seventh a quad and every eleventh without normals.
        let mut text = String::from("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0 1\n");
        let faces: usize = 250_000;
        for i in 0..faces {
            text.push_str(match (i % 7 == 0, i % 11 == 0) {
                (true, true) => "f 1 2 4 3\n",
                (true, false) => "f 1//1 2//1 4//1 3//1\n",
                (false, true) => "f 1//1 2 3//1\n",
                (false, false) => "f 1//1 2//1 3//1\n",
            });
        }
        assert!(text.len() > 4 << 20);
        let Unnamed {
            found: one_pass,
            made,
        } = in_part(text.as_bytes());
        // A quad makes two triangles.
        assert_eq!(made as usize, faces + faces.div_ceil(7));
        assert!(one_pass.len() > faces / 11);
        assert_eq!(without_normals(text.as_bytes()), one_pass);
    }

    #[test]
    fn a_triangle_is_found_on_its_faces_line() {
        let text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n\
                    f 1 2 3\n\
                    # a quad\n\
                    f 1 2 4 3\r\n\
                    l 1 2\n\
                    f 2 4 3\n";
        let line = |line, text: &str, cut| {
            Some(FaceLine {
                line,
                text: text.to_string(),
                cut,
            })
        };
        assert_eq!(
            face_lines(text.as_bytes(), &[2, 0, 1, 3, 4]),
            vec![
                // The quad's second triangle, on line 7 (the \r is not shown).
                line(7, "f 1 2 4 3", (1, 2)),
                line(5, "f 1 2 3", (0, 1)),
                line(7, "f 1 2 4 3", (0, 2)),
                // The `l` line of two corners makes none.
                line(9, "f 2 4 3", (0, 1)),
                None,
            ]
        );
        assert_eq!(face_lines(text.as_bytes(), &[]), vec![]);
    }

    #[test]
    fn a_line_not_in_ascii_is_read_by_characters() {
        // A no-break space is white space to `tobj` (it splits at Unicode white space).
        let text = "f\u{a0}1//1 2//1 3\nf 1//1 2//1 3//1\n";
        assert_eq!(without_normals(text.as_bytes()), vec![0]);
    }
}
