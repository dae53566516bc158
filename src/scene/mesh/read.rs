//! Reading an OBJ file with `tobj`: a large one on two threads (see `halves`), and again
//! on one when that fails, so that an error is located in the file as a whole; and a
//! file refused that has comments, again without them (`models`).

use super::corners::{
    NORMALS, TEXTURE_COORDINATES, VERTICES, names_none_given, out_of_bounds_fault,
};
use super::faces;
use super::halves::{self, before_comment, first_word};
use super::obj_lines::{
    Counting, Holds, at_line, continued_line, face_of_few_corners, line_of, misread, misread_face,
    vertex_colour_odd_one,
};

/// What `tobj` is asked for: triangles. A face of one corner or two it makes a triangle
/// of repeated corners, so that it is found (see [`few_corners`]) rather than left out
/// without a word; the file's polylines (`l`) are not given to it.
const OPTIONS: tobj::LoadOptions = tobj::LoadOptions {
    triangulate: true,
    ignore_points: false,
    ignore_lines: false,
    single_index: false,
};

/// `tobj`'s reading of OBJ text. The mesh takes the scene's material: the file's own
/// materials are not read.
fn load(text: &mut impl std::io::BufRead) -> Result<Vec<tobj::Model>, tobj::LoadError> {
    tobj::load_obj_buf(text, &OPTIONS, |_| Ok((Vec::new(), Default::default())))
        .map(|(models, _)| models)
}

/// `tobj`'s models of an OBJ file. `tobj` takes comments only on lines of their own, and
/// only in UTF-8; a file it refuses that has comments is read again with each cut off
/// at its `#` (so that every line keeps its number), for a face line that ends in one
/// (`f 1 2 3 # roof`) or a comment in another encoding. An error is then the first one
/// past the comments, shown with its line as written.
///
/// With `unnamed`, a file read on two threads also has its faces without a normal at
/// some corner found there (see [`Models::unnamed`]).
pub(super) fn models(bytes: &[u8], unnamed: bool) -> Result<Models, String> {
    if let Some(line) = continued_line(bytes) {
        return Err(format!(
            "{}: a line that ends in `\\` goes on on the next one, which raytree does not read: join the two lines",
            at_line(bytes, line)
        ));
    }
    let shown = bytes;
    let masked = without_polylines(bytes);
    let bytes = masked.as_deref().unwrap_or(bytes);
    let read = match models_of(bytes, shown, unnamed) {
        Err(_) if bytes.contains(&b'#') => models_of(&without_comments(bytes), shown, unnamed),
        read => read,
    }?;
    let fault =
        few_corners(&read.models, shown).or_else(|| names_none_given(&read.models, bytes, shown));
    match fault {
        Some(fault) => Err(fault),
        None => Ok(read),
    }
}

/// An OBJ file's models as `tobj` read them.
pub(super) struct Models {
    pub models: Vec<tobj::Model>,
    /// The triangles whose faces name no normal at some corner
    /// ([`faces::without_normals`]), when they were asked for and the file was read on
    /// two threads: each finds those of its part once it has read it, in the time the
    /// other still reads (some 90 ms of a million triangles' load after it).
    pub unnamed: Option<Vec<u32>>,
}

/// The fault of a face of one corner or two (`f 1 2`), which is no surface. Only a
/// file with a triangle of a repeated corner is searched for one: such a triangle is
/// also what `f 1 1 2` gives, and is kept.
fn few_corners(models: &[tobj::Model], shown: &[u8]) -> Option<String> {
    let repeats = |t: &[u32]| t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
    if !models
        .iter()
        .any(|m| m.mesh.indices.chunks_exact(3).any(repeats))
    {
        return None;
    }
    let (line, corners) = face_of_few_corners(shown)?;
    Some(few_corners_fault(shown, line, corners))
}

/// What a face of fewer than three corners lacks.
fn few_corners_fault(shown: &[u8], line: usize, corners: usize) -> String {
    let at = at_line(shown, line);
    match corners {
        0 => format!("{at}: expected corners after it, each a vertex index"),
        _ => format!("{at}: a face needs three corners or more (vertex indices), found {corners}"),
    }
}

/// The text with its `l` lines (polylines) made comments, the same length, when it has
/// any: `tobj` reads an `l` line of three corners or more as a face, which it fills,
/// but a polyline is no surface. An OBJ file's numbers hold no `l`, so the few there
/// are (in `mtllib`, `usemtl`, comments) are found at once.
fn without_polylines(bytes: &[u8]) -> Option<Vec<u8>> {
    let mut polylines = Vec::new();
    let mut next = 0;
    for at in memchr::memchr_iter(b'l', bytes) {
        if at < next {
            continue;
        }
        let start = memchr::memrchr(b'\n', &bytes[..at]).map_or(0, |i| i + 1);
        let end = memchr::memchr(b'\n', &bytes[at..]).map_or(bytes.len(), |i| at + i);
        // The line's first `l` is its first word's only if it is the line's first one.
        if first_word(&bytes[start..end]) == b"l" && !bytes[start..at].contains(&b'l') {
            polylines.push(at);
        }
        next = end;
    }
    if polylines.is_empty() {
        return None;
    }
    let mut masked = bytes.to_vec();
    for at in polylines {
        masked[at] = b'#';
    }
    Some(masked)
}

/// The text with the comments cut off its lines, the line ends kept: lines that are a
/// comment, and the comment after an element (a vertex, normal, texture coordinate,
/// face, line or point). A name may hold a `#` (`usemtl #2`), so other statements stay
/// as written.
fn without_comments(bytes: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(bytes.len());
    for line in bytes.split_inclusive(|&b| b == b'\n') {
        let comment = line.iter().find(|b| !b.is_ascii_whitespace()) == Some(&b'#');
        let element = matches!(first_word(line), b"v" | b"vt" | b"vn" | b"f" | b"l" | b"p");
        let kept = if comment || element {
            before_comment(line)
        } else {
            line
        };
        out.extend_from_slice(kept);
        if kept.len() < line.len() && line.ends_with(b"\n") {
            out.push(b'\n');
        }
    }
    out
}

/// `tobj`'s models of OBJ text, a large one read on two threads (see [`super::halves`]),
/// with the faces without normals found when `unnamed` (see [`Models::unnamed`]); an
/// error is shown with its line of `shown`, the file as written (the same lines).
fn models_of(bytes: &[u8], shown: &[u8], unnamed: bool) -> Result<Models, String> {
    let in_one = || {
        models_in_one(bytes, shown).map(|models| Models {
            models,
            unnamed: None,
        })
    };
    let Some(at) = halves::cut(bytes) else {
        return in_one();
    };
    let (head, tail) = bytes.split_at(at);
    // Only a part that names normals needs its faces without them (a part that does
    // not leaves them to be found after, if at all).
    let unnamed_in = |part: &[u8], models: &[tobj::Model]| {
        let normals = models.iter().any(|m| !m.mesh.normal_indices.is_empty());
        (unnamed && normals).then(|| faces::in_part(part))
    };
    let (first, second) = std::thread::scope(|scope| {
        let second = scope.spawn(|| {
            let part = halves::second_part(bytes, at);
            load(&mut part.reader()).map(|models| {
                let found = unnamed_in(tail, &models);
                (models, part, found)
            })
        });
        let first = load(&mut &head[..]).map(|models| {
            let found = unnamed_in(head, &models);
            (models, found)
        });
        (first, second.join())
    });
    match (first, second) {
        (Ok((mut models, head_unnamed)), Ok(Ok((rest, part, tail_unnamed))))
            if halves::agree((bytes, at), &models, (&rest, &part)) =>
        {
            models.extend(rest);
            Ok(Models {
                models,
                unnamed: head_unnamed.zip(tail_unnamed).map(faces::joined),
            })
        }
        // A part that failed, or one that read what the other did not: the whole file
        // on one thread says why, and where.
        _ => in_one(),
    }
}

/// `tobj`'s models of OBJ text read on one thread, or its error located (and shown
/// with its line of `shown`).
fn models_in_one(bytes: &[u8], shown: &[u8]) -> Result<Vec<tobj::Model>, String> {
    let mut reader = Counting {
        rest: bytes,
        lines: 0,
        ended_line: true,
    };
    match load(&mut reader) {
        Ok(models) => Ok(models),
        Err(error) => {
            let bounds = match error {
                tobj::LoadError::FaceVertexOutOfBounds => Some(&VERTICES),
                tobj::LoadError::FaceTexCoordOutOfBounds => Some(&TEXTURE_COORDINATES),
                tobj::LoadError::FaceNormalOutOfBounds => Some(&NORMALS),
                _ => None,
            };
            Err(match bounds {
                Some(kind) => out_of_bounds_fault(bytes, shown, kind).unwrap_or_else(|| {
                    // A corner of no index at all (`//1`), which `tobj` finds only when
                    // the whole object is read.
                    match misread_face(shown) {
                        Some((line, found)) => placed(shown, line, found, FACE),
                        None => format!(
                            "{}: a face names a {} the file does not have",
                            at_line(shown, reader.line()),
                            kind.names[0]
                        ),
                    }
                }),
                None if error == tobj::LoadError::InvalidPolygon => {
                    let (line, corners) = face_of_few_corners(shown).unwrap_or((reader.line(), 0));
                    few_corners_fault(shown, line, corners)
                }
                None if error == tobj::LoadError::FaceColorOutOfBounds => format!(
                    "{}: some vertices give a colour (v x y z r g b) and others do not: expected every vertex or none to give one (raytree does not read them)",
                    at_line(shown, vertex_colour_odd_one(bytes).unwrap_or(reader.line()))
                ),
                // tobj reads lines of text: a byte that is not UTF-8 ends the reading.
                None if error == tobj::LoadError::ReadError => format!(
                    "line {}: not UTF-8 text; expected an OBJ file, which is text",
                    reader.line()
                ),
                None => {
                    let line = reader.line();
                    let statement = line_of(shown, line).unwrap_or_default();
                    match holds(&error).and_then(|holds| misread(&statement, holds)) {
                        Some(found) => placed(shown, line, found, &expected(&error)),
                        None => format!("{}: {}", at_line(shown, line), expected(&error)),
                    }
                }
            })
        }
    }
}

/// What a face line should have been.
const FACE: &str = "expected a face: f and its corners, each a vertex index (v, v/vt, v//vn or v/vt/vn, whole numbers)";

/// What the line should have been, for the faults of a line's reading; tobj's own
/// words ("position parse error") for the others.
fn expected(error: &tobj::LoadError) -> String {
    use tobj::LoadError::*;
    match error {
        PositionParseError => "expected a vertex: v and three numbers, x y z",
        NormalParseError => "expected a normal: vn and three numbers",
        TexcoordParseError => "expected texture coordinates: vt and two numbers, u v",
        FaceParseError => FACE,
        _ => return error.to_string(),
    }
    .to_string()
}

/// What the statement `tobj` refused with `error` should hold, to find where it does not.
fn holds(error: &tobj::LoadError) -> Option<Holds> {
    use tobj::LoadError::*;
    match error {
        PositionParseError | NormalParseError => Some(Holds::Numbers(3)),
        TexcoordParseError => Some(Holds::Numbers(2)),
        FaceParseError => Some(Holds::Corners),
        _ => None,
    }
}

/// The fault at a column of line `line`: what was expected, and what was `found` there.
fn placed(shown: &[u8], line: usize, (column, found): (usize, String), expected: &str) -> String {
    format!(
        "{}, column {column}: {expected}, found {}",
        at_line(shown, line),
        crate::printable::line(&found)
    )
}

#[cfg(test)]
mod tests {
    use super::super::halves::tests::obj;
    use super::*;

    /// The triangles of `tobj`'s models: each corner's position and normal (if any).
    fn corners(models: &[tobj::Model]) -> Vec<[Option<[f64; 3]>; 6]> {
        let at = |list: &[f64], i: u32| {
            let i = 3 * i as usize;
            [list[i], list[i + 1], list[i + 2]]
        };
        let mut triangles = Vec::new();
        for mesh in models.iter().map(|m| &m.mesh) {
            for (k, p) in mesh.indices.chunks_exact(3).enumerate() {
                let n = mesh.normal_indices.get(3 * k..3 * k + 3);
                let normal = |j: usize| n.map(|n| at(&mesh.normals, n[j]));
                triangles.push([
                    Some(at(&mesh.positions, p[0])),
                    Some(at(&mesh.positions, p[1])),
                    Some(at(&mesh.positions, p[2])),
                    normal(0),
                    normal(1),
                    normal(2),
                ]);
            }
        }
        triangles
    }

    /// The file read on two threads, checked against one thread's reading; and the faces
    /// without normals its two threads found (if it was not read again on one), against
    /// one pass over it.
    fn read_both_ways(text: &str) -> (Vec<tobj::Model>, Vec<tobj::Model>) {
        let bytes = text.as_bytes();
        assert!(
            halves::cut(bytes).is_some(),
            "{} bytes are cut",
            bytes.len()
        );
        let one = models_in_one(bytes, bytes).unwrap();
        let two = models(bytes, true).unwrap();
        assert!(corners(&one) == corners(&two.models));
        assert!(corners(&one).len() > 10_000);
        let unnamed = faces::in_part(bytes).found;
        assert!(two.unnamed.is_none_or(|found| found == unnamed));
        assert_eq!(models(bytes, false).unwrap().unnamed, None);
        (one, two.models)
    }

    #[test]
    fn two_threads_read_the_triangles_one_thread_reads() {
        // Faces by absolute and by relative indices, some corners without normals (they
        // take the normal of the corner before them), in two objects.
        let mut text = String::from("o first\n");
        text.push_str(&obj(100_000, |i| match i % 3 {
            0 => format!("f {i}//{i} {}//1 {}//2\n", i + 1, i + 2),
            1 => format!("f {i} {} {}//7\n", i + 1, i + 2),
            _ => "f -3//-1 -2 -1\n".to_string(),
        }));
        text.push_str("o second\nf 1//1 2//2 3//3\n");
        let (one, two) = read_both_ways(&text);
        // The faces without normals were found by the two threads.
        let unnamed = models(text.as_bytes(), true).unwrap().unnamed.unwrap();
        assert_eq!(unnamed.len(), 100_000 / 3 * 2);
        // Read in two parts, not again on one thread: the object the cut falls in has a
        // model in each.
        assert!(two.len() > one.len(), "{} models, {}", two.len(), one.len());
    }

    #[test]
    fn faces_without_normals_are_read_on_two_threads() {
        // Normals given, none named: every corner takes the first, in both readings.
        let (one, two) = read_both_ways(&obj(200_000, |i| format!("f {i} {} {}\n", i + 1, i + 2)));
        assert!(two.len() > one.len());
    }

    #[test]
    fn a_cut_after_faces_with_normals_before_one_without_goes_to_one_thread() {
        // Faces name normals only in the first tenth: the face after the cut would take
        // the first normal where the whole file gives it the last one named before.
        let (one, two) = read_both_ways(&obj(200_000, |i| {
            if i < 20_000 {
                format!("f {i}//{i} {}//{} {}//{}\n", i + 1, i + 1, i + 2, i + 2)
            } else {
                format!("f {i} {} {}\n", i + 1, i + 2)
            }
        }));
        assert_eq!(one.len(), two.len());
    }

    #[test]
    fn normals_given_only_after_the_cut_send_the_file_to_one_thread() {
        // tobj checks a face's normals only once it has read some: the first part, which
        // has none, reads its faces without them.
        let mut text = String::new();
        for i in 0..150_000 {
            text.push_str(&format!("v {i} 0 {}\n", i % 5));
        }
        for i in 1..149_999 {
            text.push_str(&format!("f {i}//1 {}//1 {}//1\n", i + 1, i + 2));
        }
        text.push_str("vn 0 0 1\n");
        let (one, two) = read_both_ways(&text);
        assert_eq!(one.len(), two.len());
    }

    #[test]
    fn a_face_naming_a_vertex_past_the_cut_sends_the_file_to_one_thread() {
        // Every face names the last vertex, given at the end.
        let mut text = String::from("v 0 0 0\nv 1 0 0\nvn 0 0 1\n");
        for _ in 0..400_000 {
            text.push_str("f 1//1 2//1 3//1\n");
        }
        text.push_str("v 0 1 0\n");
        let (one, two) = read_both_ways(&text);
        assert_eq!(one.len(), two.len());
    }
}
