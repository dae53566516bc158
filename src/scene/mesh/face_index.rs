//! Where in an OBJ file to look for a triangle's face line without reading all of it:
//! the inspector looks the lines up with every tree it traces, and a million triangles'
//! 77 MB took some 120 ms to read through, which the cursor would wait for. A
//! [`FaceIndex`] is made in one pass over the file and names the start of a line about
//! every 64 KB; a lookup reads the piece between two of them.

use super::faces::{FaceLine, Place, face_lines_from, triangles_made};
use std::io::{self, Read, Seek, SeekFrom};

/// About how far apart the places an index keeps are, in bytes: a lookup reads this
/// much for each piece its triangles are in (a few hundred microseconds), and the index
/// of a million triangles' file keeps some 1,200 places.
const PLACE_BYTES: u64 = 64 * 1024;

/// How much of the file is read at once while the index is made.
const PIECE_BYTES: usize = 1 << 20;

/// The starts of lines of an OBJ file, each with the triangles of the faces before it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FaceIndex {
    /// In the file's order; the first is the start of the file (after a byte order mark).
    places: Vec<Place>,
    /// Where the line after those read starts.
    next: Place,
}

impl FaceIndex {
    /// The index of the OBJ file `file` reads, in one pass.
    pub fn read(file: impl Read) -> io::Result<FaceIndex> {
        FaceIndex::read_in_pieces(file, PIECE_BYTES)
    }

    fn read_in_pieces(mut file: impl Read, piece: usize) -> io::Result<FaceIndex> {
        let mut index = FaceIndex {
            places: Vec::new(),
            next: Place::default(),
        };
        let mut buffer = vec![0; piece];
        // The bytes at the front of the buffer: a line begun in the piece before.
        let mut begun = 0;
        loop {
            if begun == buffer.len() {
                // A line longer than the buffer.
                buffer.resize(2 * buffer.len(), 0);
            }
            let read = match file.read(&mut buffer[begun..]) {
                Ok(read) => read,
                Err(e) if e.kind() == io::ErrorKind::Interrupted => continue,
                Err(e) => return Err(e),
            };
            if read == 0 {
                index.take(&buffer[..begun]);
                return Ok(index);
            }
            let filled = begun + read;
            let whole = buffer[..filled]
                .iter()
                .rposition(|&b| b == b'\n')
                .map_or(0, |at| at + 1);
            if whole > 0 {
                index.take(&buffer[..whole]);
            }
            buffer.copy_within(whole..filled, 0);
            begun = filled - whole;
        }
    }

    /// Takes whole lines, those after the lines taken before.
    fn take(&mut self, mut lines: &[u8]) {
        if self.places.is_empty() {
            if let Some(rest) = lines.strip_prefix(b"\xef\xbb\xbf") {
                lines = rest;
                self.next.offset = 3;
            }
            self.places.push(self.next);
        }
        for line in lines.split_inclusive(|&b| b == b'\n') {
            if self.next.offset >= self.places[self.places.len() - 1].offset + PLACE_BYTES {
                self.places.push(self.next);
            }
            let text = line.strip_suffix(b"\n").unwrap_or(line);
            if let Some(made) = triangles_made(text) {
                self.next.triangle = self.next.triangle.saturating_add(made);
            }
            self.next.offset += line.len() as u64;
            self.next.line += 1;
        }
    }

    /// The face line of each of triangles `wanted` (as [`super::face_lines`] gives them
    /// from the whole file), reading from `file` (the file indexed) only the pieces they
    /// are in.
    pub fn face_lines(
        &self,
        mut file: impl Read + Seek,
        wanted: &[u32],
    ) -> io::Result<Vec<Option<FaceLine>>> {
        let mut found = vec![None; wanted.len()];
        let mut order: Vec<usize> = (0..wanted.len()).collect();
        order.sort_by_key(|&at| wanted[at]);
        // The triangles in one piece are looked up together.
        for in_piece in
            order.chunk_by(|&a, &b| self.piece_of(wanted[a]) == self.piece_of(wanted[b]))
        {
            let piece = self.piece_of(wanted[in_piece[0]]);
            let place = self.places[piece];
            let mut bytes = Vec::new();
            file.seek(SeekFrom::Start(place.offset))?;
            // Up to the next place, or the end of the lines indexed (not what a file
            // grown since holds after them).
            let end = self.places.get(piece + 1).unwrap_or(&self.next).offset;
            (&mut file)
                .take(end - place.offset)
                .read_to_end(&mut bytes)?;
            let triangles: Vec<u32> = in_piece.iter().map(|&at| wanted[at]).collect();
            let lines = face_lines_from(&bytes, place, &triangles);
            for (&at, line) in in_piece.iter().zip(lines) {
                found[at] = line;
            }
        }
        Ok(found)
    }

    /// The piece triangle `k`'s face line is in: after the last place with no more
    /// triangles before it than `k` (a face's line lies between two places, as each is a
    /// line's start), or the last piece for a triangle past the file's.
    fn piece_of(&self, k: u32) -> usize {
        self.places
            .partition_point(|p| p.triangle <= k)
            .saturating_sub(1)
    }

    /// The triangles of the file's faces.
    pub fn triangles(&self) -> u32 {
        self.next.triangle
    }
}

#[cfg(test)]
mod tests {
    use super::super::face_lines;
    use super::*;
    use std::io::Cursor;

    /// An OBJ file of over 1 MB: vertices, then faces of three to five corners between
    /// comments and groups, with a byte order mark and a line of CR LF.
    fn file() -> Vec<u8> {
        let mut text = String::from("\u{feff}# a terrain\r\n");
        for i in 0..20_000 {
            text.push_str(&format!("v {i} 0 {}\n", i % 7));
        }
        for i in 1..40_000 {
            let a = i % 19_990 + 1;
            text.push_str(&match i % 5 {
                0 => format!("f {a} {} {} {}\n", a + 1, a + 2, a + 3),
                1 => format!("f {a} {} {} {} {} # pentagon\n", a + 1, a + 2, a + 3, a + 4),
                2 => format!("g part{i}\nf {a} {} {}\n", a + 1, a + 2),
                _ => format!("f {a} {} {}\n", a + 1, a + 2),
            });
        }
        text.into_bytes()
    }

    #[test]
    fn every_triangle_is_found_on_the_line_the_whole_file_gives() {
        let bytes = file();
        assert!(bytes.len() as u64 > 16 * PLACE_BYTES);
        let index = FaceIndex::read(&bytes[..]).unwrap();
        assert!(index.places.len() > 16, "{} places", index.places.len());
        let all: Vec<u32> = (0..index.triangles() + 2).collect();
        let whole = face_lines(&bytes, &all);
        // Past the file's triangles, none.
        assert!(whole[..all.len() - 2].iter().all(Option::is_some));
        assert_eq!(whole[all.len() - 2..], [None, None]);
        assert_eq!(index.face_lines(Cursor::new(&bytes), &all).unwrap(), whole);
        // A few, in any order, one twice.
        let some = [70_001, 3, 41_234, 3, 0];
        let expected: Vec<_> = some
            .iter()
            .map(|&k| whole.get(k as usize).cloned().flatten())
            .collect();
        assert_eq!(
            index.face_lines(Cursor::new(&bytes), &some).unwrap(),
            expected
        );
        assert_eq!(expected[4].as_ref().unwrap().line, 20_002);
    }

    #[test]
    fn lines_across_the_pieces_read_are_counted_once() {
        // Pieces shorter than a line, and of a few lines: the index the same.
        let bytes = file();
        let index = FaceIndex::read(&bytes[..]).unwrap();
        for piece in [5, 4096] {
            assert_eq!(FaceIndex::read_in_pieces(&bytes[..], piece).unwrap(), index);
        }
        // A file without a line end at its end.
        let short = b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 3 2 1";
        let index = FaceIndex::read_in_pieces(&short[..], 3).unwrap();
        assert_eq!(index.triangles(), 2);
        let lines = index.face_lines(Cursor::new(&short), &[1]).unwrap();
        assert_eq!(
            lines[0].as_ref().map(|f| (f.line, &f.text[..])),
            Some((5, "f 3 2 1"))
        );
        // A face the file has gained since it was indexed is not found in it.
        let grown = [&short[..], b"\nf 1 2 3\n"].concat();
        let lines = index.face_lines(Cursor::new(&grown), &[1, 2]).unwrap();
        assert!(lines[0].is_some() && lines[1].is_none(), "{lines:?}");
    }
}
