//! Faces of four corners or more that do not survive being cut into triangles. `tobj`
//! fans a face from its first corner; where the face dents in at a corner that the fan's
//! diagonals pass outside of, a triangle of the fan faces the other way and covers what
//! is not the face (a face that dents in at its first corner is cut well). Two triangles
//! of one face facing opposite ways is also what a badly bent face gives.

use super::faces::face_lines;
use super::obj_lines::at_line;
use glam::DVec3;

/// The faces of a file whose triangles, as `tobj` cut them, face opposite ways.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Folded {
    /// How many faces.
    pub faces: usize,
    /// The first of them: `line N (`f …`)`.
    pub first: String,
}

/// The folded faces of the file of `bytes` (without a byte-order mark) that `models`
/// were read from, if any. Triangles are compared in pairs that follow each other and
/// share the first corner and an edge, as a fan's do; only when some such pair faces
/// opposite ways are the face lines read, to tell a face of the file (folded) from two
/// triangles written as such (which are as the file says).
pub(super) fn folded(models: &[tobj::Model], bytes: &[u8]) -> Option<Folded> {
    let mut second_of_pair = Vec::new();
    let mut first = 0u32;
    for model in models {
        let mesh = &model.mesh;
        let vertex = |i: u32| {
            let p = &mesh.positions[3 * i as usize..3 * i as usize + 3];
            DVec3::new(p[0], p[1], p[2])
        };
        // A triangle's normal, or None for a sliver (its corners within a millionth of
        // a line): the way a sliver faces is rounding's, and it covers next to nothing.
        let normal = |t: &[u32]| {
            let a = vertex(t[0]);
            let (e1, e2) = (vertex(t[1]) - a, vertex(t[2]) - a);
            let n = e1.cross(e2);
            (n.length() > 1e-6 * e1.length() * e2.length()).then_some(n)
        };
        let triangles = mesh.indices.len() / 3;
        for k in 1..triangles {
            let (t, u) = (
                &mesh.indices[3 * k - 3..3 * k],
                &mesh.indices[3 * k..3 * k + 3],
            );
            if u[0] != t[0] || u[1] != t[2] {
                continue;
            }
            if let (Some(nt), Some(nu)) = (normal(t), normal(u))
                && nt.dot(nu) < -0.5 * nt.length() * nu.length()
            {
                second_of_pair.push(first + k as u32);
            }
        }
        first += triangles as u32;
    }
    if second_of_pair.is_empty() {
        return None;
    }
    // A pair is of one face when its second triangle is not its face's first.
    let mut lines: Vec<usize> = face_lines(bytes, &second_of_pair)
        .into_iter()
        .flatten()
        .filter(|face| face.cut.0 > 0)
        .map(|face| face.line)
        .collect();
    lines.dedup();
    Some(Folded {
        faces: lines.len(),
        first: at_line(bytes, *lines.first()?),
    })
}
