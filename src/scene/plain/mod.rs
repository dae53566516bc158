//! A fast reader for the plain TOML that large generated scenes are written in.
//!
//! The `toml` crate builds a document of every token, event and value before serde sees
//! any of it: about a quarter of a second and 260 MB for a file of 100,000 spheres. This
//! reader takes the plain subset of TOML (bare keys, `[headers]` and `[[headers]]`,
//! decimal numbers, strings without escapes, arrays, one-line inline tables, comments) in
//! one pass into a small tree and hands it to the same serde types. It is an
//! optimisation only: on anything outside the subset, and on any fault at all, it gives
//! up and the `toml` crate reads the text, so a fault in reading is reported as before;
//! the faults found after reading are located by its spans, which are the `toml` crate's
//! (tests.rs holds every value's span to them).

mod de;
mod parse;
mod tables;

use serde::Deserialize;

/// Texts at least this long are tried with the plain reader first; shorter ones (every
/// lesson) take the `toml` crate straight away, where its cost is too small to matter.
pub(super) const PLAIN_FROM: usize = 256 * 1024;

/// The text read as a `T`, if it is plain TOML that serde accepts as one.
pub(super) fn read<'t, T: Deserialize<'t>>(text: &'t str) -> Option<T> {
    let entries = parse::document(text)?;
    let root = parse::Node {
        span: 0..0,
        value: parse::Value::Table {
            entries,
            header: true,
        },
    };
    T::deserialize(root).ok()
}

#[cfg(test)]
mod tests;
