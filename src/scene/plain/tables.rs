//! The tables of a document as its headers and inline tables make them: where a
//! finished `[header]`'s table goes, and keys added to a table.

use super::parse::{Entries, Node, Value, span};
use std::ops::Range;

/// A `[a.b]` or `[[a.b]]` line: its keys and span.
pub(super) struct Header<'t> {
    /// Its keys, each with its span.
    pub path: Vec<(&'t str, Range<usize>)>,
    pub span: Range<usize>,
    pub array: bool,
}

/// Put a finished header's table where its path says.
pub(super) fn close<'t>(
    root: &mut Entries<'t>,
    header: Header<'t>,
    entries: Entries<'t>,
) -> Option<()> {
    let ((last, _), parents) = header.path.split_last()?;
    let mut at = root;
    for (key, key_span) in parents {
        if !at.iter().any(|(k, _)| k == key) {
            // An implicit table (`materials` of `[materials.glass]`), spanned by its key
            // as the toml crate spans it: later headers may not define it, which TOML
            // would allow; such files take the full reader.
            let implicit = Node {
                span: span(key_span.clone()),
                value: Value::Table {
                    entries: Entries::new(),
                    header: true,
                },
            };
            insert(at, key, implicit)?;
        }
        at = match &mut at.iter_mut().find(|(k, _)| k == key)?.1.value {
            Value::Table {
                entries,
                header: true,
            } => entries,
            _ => return None,
        };
    }
    let table = Node {
        span: span(header.span.clone()),
        value: Value::Table {
            entries,
            header: true,
        },
    };
    if !header.array {
        return insert(at, last, table);
    }
    match at.iter_mut().find(|(k, _)| k == last) {
        Some((
            _,
            Node {
                value:
                    Value::Array {
                        items,
                        tables: true,
                    },
                ..
            },
        )) => items.push(table),
        Some(_) => return None,
        None => {
            let array = Node {
                span: span(header.span),
                value: Value::Array {
                    items: vec![table],
                    tables: true,
                },
            };
            return insert(at, last, array);
        }
    }
    Some(())
}

/// The most keys a table may have in plain TOML: a scene's tables have a few dozen at
/// most, and the search for a key given twice goes through the table's keys.
const MAX_KEYS: usize = 64;

/// Add a key to a table; a key given twice is TOML's error.
pub(super) fn insert<'t>(entries: &mut Entries<'t>, key: &'t str, node: Node<'t>) -> Option<()> {
    if entries.len() == MAX_KEYS || entries.iter().any(|(k, _)| *k == key) {
        return None;
    }
    entries.push((key, node));
    Some(())
}
