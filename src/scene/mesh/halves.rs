//! Reading a large OBJ file on two threads. `tobj` reads one line after another; a file
//! of a million triangles takes it most of a second. So the file is cut at a line about
//! halfway through its faces and `tobj` reads the two parts at once: the first part as
//! it is, the second after every line of the first but its faces (the vertices, normals,
//! objects and groups), so that each face's indices, absolute or relative, name what
//! they name in the whole file. The models of the two parts, in order, hold the file's
//! triangles in the file's order.
//!
//! A face of the first part that names a vertex given only after the cut makes that
//! part fail; the caller then reads the whole file on one thread, which also locates
//! any real error.

/// Below this many bytes a file is read on one thread: the second thread would not pay
/// for copying the lines it needs.
pub(super) const TWO_THREADS_MIN: usize = 4 << 20;

/// The first word of a line.
fn first_word(line: &[u8]) -> &[u8] {
    line.split(u8::is_ascii_whitespace)
        .find(|word| !word.is_empty())
        .unwrap_or_default()
}

/// Lines the second part does not take from the first: faces, and the lines and points
/// the meshes ignore.
fn is_element(line: &[u8]) -> bool {
    matches!(first_word(line), b"f" | b"l" | b"p")
}

/// The start of the line after the one `offset` is in (the file's length past its last).
fn next_line(bytes: &[u8], offset: usize) -> usize {
    bytes[offset..]
        .iter()
        .position(|&b| b == b'\n')
        .map_or(bytes.len(), |i| offset + i + 1)
}

/// Where to cut `bytes`: at the start of a line about halfway through the faces, or
/// None for a small file. The faces' start is found by bisection, as if the file gave
/// its vertices first and its faces after them, as exporters write them; in a file
/// that mixes them the cut is only less even.
pub(super) fn cut(bytes: &[u8]) -> Option<usize> {
    if bytes.len() < TWO_THREADS_MIN {
        return None;
    }
    let face_at = |offset: usize| {
        let start = next_line(bytes, offset);
        is_element(&bytes[start..next_line(bytes, start)])
    };
    let (mut before, mut after) = (0, bytes.len());
    while after - before > 4096 {
        let middle = before + (after - before) / 2;
        if face_at(middle) {
            after = middle;
        } else {
            before = middle;
        }
    }
    let at = next_line(bytes, after + (bytes.len() - after) / 2);
    (at < bytes.len()).then_some(at)
}

/// The text `tobj` reads the part after `at` from: every line before it but the
/// elements, then the rest of the file.
pub(super) fn second_part(bytes: &[u8], at: usize) -> Vec<u8> {
    let (head, tail) = bytes.split_at(at);
    let mut text = Vec::with_capacity(bytes.len() / 2);
    for line in head.split_inclusive(|&b| b == b'\n') {
        if !is_element(line) {
            text.extend_from_slice(line);
        }
    }
    text.extend_from_slice(tail);
    text
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_cut_falls_on_a_line_halfway_through_the_faces() {
        let mut text = String::new();
        for i in 0..200_000 {
            text.push_str(&format!("v {i} 0 0\n"));
        }
        let faces_from = text.len();
        for i in 1..200_000 {
            text.push_str(&format!("f {i} {} 1\n", i + 1));
        }
        let bytes = text.as_bytes();
        let at = cut(bytes).expect("a large file is cut");
        assert_eq!(bytes[at - 1], b'\n');
        let middle = faces_from + (bytes.len() - faces_from) / 2;
        assert!(
            at.abs_diff(middle) < 8192,
            "cut at {at}, faces' middle {middle}"
        );
        // The second part: every vertex, no face of the first part, then the rest.
        let second = second_part(bytes, at);
        let text = String::from_utf8(second).unwrap();
        assert_eq!(
            text.lines().filter(|l| l.starts_with("v ")).count(),
            200_000
        );
        assert!(text.ends_with(std::str::from_utf8(&bytes[at..]).unwrap()));
        assert_eq!(text.len(), faces_from + (bytes.len() - at));
    }

    /// The triangles of `tobj`'s models, each as its corners' positions and normals.
    fn corners(models: &[tobj::Model]) -> Vec<[f64; 18]> {
        let at = |list: &[f64], i: u32| {
            let i = 3 * i as usize;
            [list[i], list[i + 1], list[i + 2]]
        };
        let mut triangles = Vec::new();
        for mesh in models.iter().map(|m| &m.mesh) {
            for (p, n) in mesh
                .indices
                .chunks_exact(3)
                .zip(mesh.normal_indices.chunks_exact(3))
            {
                let corner = |k: usize| [at(&mesh.positions, p[k]), at(&mesh.normals, n[k])];
                triangles.push(
                    [corner(0), corner(1), corner(2)]
                        .concat()
                        .concat()
                        .try_into()
                        .unwrap(),
                );
            }
        }
        triangles
    }

    #[test]
    fn two_threads_read_the_triangles_one_thread_reads() {
        // A grid of quads in two objects, the second's faces by relative indices, the
        // first's normals given after its vertices and the second's between its faces.
        let mut text = String::new();
        let side = 300;
        for object in 0..2 {
            text.push_str(&format!("o part{object}\n"));
            for i in 0..side * side {
                let (x, y) = (i % side, i / side);
                text.push_str(&format!("v {x} {y} {}\nvn 0 {object} 1\n", (x * y) % 7));
            }
            for i in 0..side * (side - 1) {
                if i % side == side - 1 {
                    continue;
                }
                if object == 0 {
                    let (a, n) = (i + 1, i + 1);
                    let s = side;
                    text.push_str(&format!(
                        "f {a}//{n} {}//{} {}//{} {}//{}\n",
                        a + 1,
                        n + 1,
                        a + s + 1,
                        n + s + 1,
                        a + s,
                        n + s
                    ));
                } else {
                    // Relative to the last vertex: -1 is vertex side² - 1 of this object.
                    let back = |k: usize| k as i64 - (side * side) as i64;
                    let (a, b, c) = (back(i), back(i + 1), back(i + side));
                    text.push_str(&format!("f {a}//{a} {b}//{b} {c}//{c}\n"));
                }
            }
        }
        let bytes = text.as_bytes();
        assert!(cut(bytes).is_some(), "{} bytes are cut", bytes.len());
        let one = super::super::models_in_one(bytes).unwrap();
        let two = super::super::models(bytes).unwrap();
        let triangles = corners(&one);
        assert!(triangles.len() > 200_000);
        assert!(triangles == corners(&two));
        // Read in two parts (not again on one thread): the object the cut falls in is
        // in a model of each.
        assert!(two.len() > one.len(), "{} models, {}", two.len(), one.len());
    }

    #[test]
    fn a_face_naming_a_vertex_past_the_cut_is_read_on_one_thread() {
        // Every face names the last vertex, given at the end: the first part cannot
        // read its faces, and the whole file is read at once.
        let mut text = String::from("v 0 0 0\nv 1 0 0\n");
        let faces = 600_000;
        for _ in 0..faces {
            text.push_str("f 1 2 3\n");
        }
        text.push_str("v 0 1 0\n");
        let bytes = text.as_bytes();
        assert!(cut(bytes).is_some());
        let models = super::super::models(bytes).unwrap();
        let triangles: usize = models.iter().map(|m| m.mesh.indices.len() / 3).sum();
        assert_eq!(triangles, faces);
    }

    #[test]
    fn a_small_file_is_not_cut() {
        assert_eq!(cut(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), None);
    }
}
