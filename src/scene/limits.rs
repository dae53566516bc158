//! What a scene file may hold, and the count that is made before it is parsed.
//!
//! A TOML parser builds a document in memory before anything can be checked: some two
//! kilobytes for every table, so a 16 MiB file of tiny `[[lights]]` tables would cost over
//! a gigabyte. Counting the tables first, with a scan that only tells strings and comments
//! from the rest, refuses such a file at the first table past the limit, in the time it
//! takes to read it. (The plain reader of large files counts them as it reads, in a tree
//! a fraction of the size, and leaves a text past the limit to this scan.)

/// The most tables a scene file may open: `[headers]`, `[[headers]]` and inline `{ }`
/// tables (every object, light and named or inline material is one). The parsed document
/// of this many tiny tables peaks at about 600 MB (docs/robustness.md).
pub const MAX_TABLES: usize = 250_000;
/// The most lights: each costs a shadow ray at every point shaded.
pub const MAX_LIGHTS: usize = 10_000;
/// The most probe pixels a lesson may have.
pub const MAX_PROBES: usize = 100;
/// The most exercises a lesson may have.
pub const MAX_EXERCISES: usize = 100;
/// The most questions a lesson may have.
pub const MAX_QUESTIONS: usize = 100;
/// The longest lesson text, probe note or exercise, in bytes.
pub const MAX_TEXT_BYTES: usize = 64 * 1024;

/// The byte offset of the first table past [`MAX_TABLES`], if the text opens more.
pub(super) fn too_many_tables(text: &str) -> Option<usize> {
    let bytes = text.as_bytes();
    let mut tables = 0;
    // Nesting of arrays and inline tables: a `[` at depth 0 that starts a line is a header.
    let mut depth = 0usize;
    let mut line_start = true;
    let mut i = 0;
    while i < bytes.len() {
        let b = bytes[i];
        match b {
            b'\n' => line_start = true,
            b' ' | b'\t' | b'\r' => {}
            b'#' => i = end_of_line(bytes, i),
            b'"' | b'\'' => {
                i = end_of_string(bytes, i);
                line_start = false;
            }
            b'[' if depth == 0 && line_start => {
                tables += 1;
                if tables > MAX_TABLES {
                    return Some(i);
                }
                // The rest of the line is the header (a quoted key may hold brackets).
                i = end_of_line(bytes, i);
            }
            b'{' => {
                tables += 1;
                if tables > MAX_TABLES {
                    return Some(i);
                }
                depth += 1;
                line_start = false;
            }
            b'[' => {
                depth += 1;
                line_start = false;
            }
            b']' | b'}' => {
                depth = depth.saturating_sub(1);
                line_start = false;
            }
            _ => line_start = false,
        }
        i += 1;
    }
    None
}

/// The index of the line feed that ends the line holding `i` (or the text's end), so that
/// the scan's next step is that line feed.
fn end_of_line(bytes: &[u8], i: usize) -> usize {
    bytes[i..]
        .iter()
        .position(|&b| b == b'\n')
        .map_or(bytes.len(), |n| i + n)
        .saturating_sub(1)
}

/// The index of the last byte of the string that starts at `i`: basic or literal, on one
/// line or on many (a malformed string ends the scan; the parser reports it).
fn end_of_string(bytes: &[u8], i: usize) -> usize {
    let quote = bytes[i];
    let triple = bytes.get(i..i + 3) == Some(&[quote; 3]);
    let mut j = if triple { i + 3 } else { i + 1 };
    while j < bytes.len() {
        let b = bytes[j];
        if b == b'\\' && quote == b'"' {
            j += 2;
            continue;
        }
        if !triple && b == b'\n' {
            return j;
        }
        if b == quote && (!triple || bytes.get(j..j + 3) == Some(&[quote; 3])) {
            // A closing triple may be followed by up to two more quotes of the content.
            let mut end = if triple { j + 2 } else { j };
            while triple && bytes.get(end + 1) == Some(&quote) && end < j + 4 {
                end += 1;
            }
            return end;
        }
        j += 1;
    }
    bytes.len()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn headers_and_inline_tables_count_and_strings_and_comments_do_not() {
        // Three tables a copy: [camera], [[spheres]] and the inline material.
        let text = "[camera]\neye = [0, 0, 0]\n[[spheres]]\nmaterial = { color = [1, 0, 0] }\n# [not] {a table}\nname = \"[x] {y}\"\ntext = '''\n[z]\n{w}\n'''\n";
        let copies = MAX_TABLES / 3 + 1;
        assert!(too_many_tables(&text.repeat(MAX_TABLES / 3)).is_none());
        // Table MAX_TABLES + 1 is the second of the copy past MAX_TABLES / 3 whole ones.
        let at = too_many_tables(&text.repeat(copies)).expect("past the limit");
        assert_eq!(
            at,
            (MAX_TABLES / 3) * text.len() + text.find("[[spheres]]").unwrap()
        );
    }

    #[test]
    fn arrays_of_arrays_on_their_own_lines_are_not_headers() {
        let text = "colors = [\n  [0.9, 0.85, 0.2],\n  [0.8, 0.1, 0.1],\n]\n";
        assert!(too_many_tables(&text.repeat(MAX_TABLES)).is_none());
    }
}
