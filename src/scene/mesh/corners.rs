//! The indices a face's corners give (`v/vt/vn`), and the fault of one that names what
//! the file does not have, located at its line and column: `tobj` says that one does
//! (for a vertex, or a kind the file gives some of) but not where.

use super::obj_lines::{at_line, lines, words};

/// A kind of index a face's corner gives.
pub(super) struct Indexed {
    /// Its place in a corner's `v/vt/vn`.
    which: usize,
    /// The statement that gives one.
    prefix: &'static str,
    /// Its name, one and many.
    pub names: [&'static str; 2],
}

pub(super) const VERTICES: Indexed = Indexed {
    which: 0,
    prefix: "v",
    names: ["vertex", "vertices"],
};
pub(super) const TEXTURE_COORDINATES: Indexed = Indexed {
    which: 1,
    prefix: "vt",
    names: ["texture coordinate", "texture coordinates"],
};
pub(super) const NORMALS: Indexed = Indexed {
    which: 2,
    prefix: "vn",
    names: ["normal", "normals"],
};

/// The fault of the first face corner that names a `kind` the file does not have, if
/// one does; shown with its line of `shown`.
pub(super) fn out_of_bounds_fault(bytes: &[u8], shown: &[u8], kind: &Indexed) -> Option<String> {
    let bad = face_out_of_bounds(bytes, kind.which, kind.prefix)?;
    Some(format!(
        "{}, column {}: a face names a {} the file does not have: {} (OBJ indices count from 1, or back from -1 from the last given before the face)",
        at_line(shown, bad.line),
        bad.column,
        kind.names[0],
        out_of_bounds(&bad, kind.names)
    ))
}

/// The fault of a corner naming a texture coordinate or a normal in a file that gives
/// none of that kind at all: `tobj` checks their indices only against those there are,
/// and reads the file as if its faces named none. (An exporter that left out its
/// normals but not their indices would otherwise be shaded flat without a word.)
pub(super) fn names_none_given(
    models: &[tobj::Model],
    bytes: &[u8],
    shown: &[u8],
) -> Option<String> {
    let none = |given: fn(&tobj::Mesh) -> bool| !models.iter().any(|m| given(&m.mesh));
    [
        (&TEXTURE_COORDINATES, none(|m| !m.texcoords.is_empty())),
        (&NORMALS, none(|m| !m.normals.is_empty())),
    ]
    .into_iter()
    .filter(|&(kind, none)| none && may_name(bytes, kind.which))
    .find_map(|(kind, _)| out_of_bounds_fault(bytes, shown, kind))
}

/// What an index out of bounds names, against what the file has (`names`: the kind,
/// one and many).
fn out_of_bounds(bad: &BadIndex, [one, many]: [&str; 2]) -> String {
    let (index, total, before) = (bad.index, bad.total, bad.before);
    let count = |n: i64| format!("{n} {}", if n == 1 { one } else { many });
    if index == 0 {
        "`0`, which the counting from 1 does not have".to_string()
    } else if index > 0 {
        format!("`{index}`, and the file has {}", count(total))
    } else {
        format!(
            "`{index}`, {} back from the last {one} before the face, and {} given before it",
            index.unsigned_abs(),
            count(before) + if before == 1 { " is" } else { " are" }
        )
    }
}

/// A face's corner that names a vertex, texture coordinate or normal the file does not
/// have: where, and what it names.
struct BadIndex {
    /// The face's line, from 1, and the corner's column in it, from 1.
    line: usize,
    column: usize,
    /// The index written.
    index: i64,
    /// How many of the kind the file has, and how many are given before the face.
    total: i64,
    before: i64,
}

/// The first face corner naming a vertex, texture coordinate or normal (by `prefix`:
/// `v`, `vt`, `vn`; `which` is its place in `v/vt/vn`) the file does not have: a
/// positive index counts from the file's first (so it may name one given later), a
/// negative one back from the last given before it.
fn face_out_of_bounds(bytes: &[u8], which: usize, prefix: &str) -> Option<BadIndex> {
    let starts = |line: &str| line.split_whitespace().next() == Some(prefix);
    let total = lines(bytes).filter(|(_, line)| starts(line)).count() as i64;
    let mut before = 0i64;
    for (number, line) in lines(bytes) {
        // A face's comment (`f 1 2 3 # was 1/1/1`) names nothing.
        let mut words = words(&line);
        match words.next() {
            Some(p) if p == prefix => before += 1,
            Some("f") => {
                for corner in words {
                    let index = corner
                        .split('/')
                        .nth(which)
                        .filter(|s| !s.is_empty())
                        .and_then(|s| s.parse::<i64>().ok());
                    // Index 0 is a fault for a vertex; for a texture coordinate or a
                    // normal `tobj` reads it as none given.
                    let Some(index) =
                        index.filter(|&i| (i == 0 && which == 0) || i > total || i < -before)
                    else {
                        continue;
                    };
                    // The corner is a piece of the line: its place is the offset.
                    let offset = corner.as_ptr() as usize - line.as_ptr() as usize;
                    return Some(BadIndex {
                        line: number,
                        column: line[..offset].chars().count() + 1,
                        index,
                        total,
                        before,
                    });
                }
            }
            _ => {}
        }
    }
    None
}

/// Whether a face corner of the text may name a texture coordinate (`which` 1) or a
/// normal (`which` 2): an index after the corner's first or second `/`. A quick look
/// at the bytes around each `/`, before [`face_out_of_bounds`] reads the lines: it
/// says no only where no corner names one (a `/` of a name or a comment may say yes).
fn may_name(bytes: &[u8], which: usize) -> bool {
    let index = |b: u8| b.is_ascii_digit() | (b == b'-') | (b == b'+');
    if which == 1 {
        // An index after a `/` that follows no other: either the corner's second, or
        // its third after the second. A file of `v//vn` corners without texture
        // coordinates has a `/` in every few bytes: this is read in blocks, without a
        // branch a byte, which the compiler does several bytes at a time.
        const BLOCK: usize = 1 << 16;
        return (1..bytes.len().saturating_sub(1))
            .step_by(BLOCK)
            .any(|start| {
                let end = (start + BLOCK).min(bytes.len() - 1);
                let (before, at, after) = (
                    &bytes[start - 1..end - 1],
                    &bytes[start..end],
                    &bytes[start + 1..end + 1],
                );
                let found = (before.iter().zip(at).zip(after))
                    .fold(0u8, |found, ((&b, &a), &n)| {
                        found | u8::from((a == b'/') & (b != b'/') & index(n))
                    });
                found != 0
            });
    }
    /// Further back than this from a `/` a corner's start is not looked for: the `/`
    /// may name one.
    const LOOK_BACK: usize = 64;
    memchr::memchr_iter(b'/', bytes).any(|at| {
        // After `//` the index is the corner's third; after another byte, only the
        // corner's bytes before it tell its second `/` from its first.
        let back = &bytes[at.saturating_sub(LOOK_BACK)..at];
        bytes.get(at + 1).is_some_and(|&b| index(b))
            && (back.last() == Some(&b'/')
                || back
                    .iter()
                    .rposition(u8::is_ascii_whitespace)
                    .is_none_or(|start| back[start..].contains(&b'/')))
    })
}
