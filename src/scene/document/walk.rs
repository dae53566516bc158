//! Walking a scene document by dotted keys: into tables, inline tables and lists, making
//! the tables on the way that are missing; and values read from what the user typed.

use crate::printable;
use toml_edit::{InlineTable, Item, Table, Value};

/// The item a key's part names inside `at`, made (as a table) if it is missing.
pub(super) fn step<'a>(at: &'a mut Item, part: &str) -> Result<&'a mut Item, String> {
    match at {
        Item::Table(table) => Ok(table.entry(part).or_insert_with(|| {
            let mut table = Table::new();
            table.set_implicit(true);
            Item::Table(table)
        })),
        Item::Value(Value::InlineTable(table)) => {
            if table.get(part).is_none() {
                table.insert(part, Value::InlineTable(InlineTable::new()));
            }
            // Inline tables hold their values as items: reach them through the item.
            at.get_mut(part).ok_or_else(|| not_a_table(part))
        }
        Item::Value(Value::Array(_)) | Item::ArrayOfTables(_) => index(at, part),
        _ => Err(not_a_table(part)),
    }
}

/// Entry `part` (a number) of the list `at`.
pub(super) fn index<'a>(at: &'a mut Item, part: &str) -> Result<&'a mut Item, String> {
    let len = match &*at {
        Item::ArrayOfTables(entries) => entries.len(),
        Item::Value(Value::Array(entries)) => entries.len(),
        _ => return Err(not_a_table(part)),
    };
    let i: usize = part.parse().map_err(|_| {
        format!(
            "expected an index from 0 to {} into the array, found \"{}\"",
            len.saturating_sub(1),
            printable::line(part)
        )
    })?;
    if i >= len {
        let entries = if len == 1 { "entry" } else { "entries" };
        return Err(format!(
            "index {i} is past the end: the array has {len} {entries}"
        ));
    }
    Ok(at.get_mut(i).expect("checked against the length"))
}

/// A key inside the table (or the first entry of the list of tables) at `key`, for a
/// message: `spheres.0.radius`.
pub(super) fn example_key(key: &str, item: &Item) -> String {
    let (prefix, table) = match item {
        Item::ArrayOfTables(entries) => (format!("{key}.0"), entries.get(0)),
        Item::Table(table) => (key.to_string(), Some(table)),
        _ => (key.to_string(), None),
    };
    let first = table.and_then(|t| t.iter().find(|(_, v)| v.is_value()).map(|(k, _)| k));
    format!("{prefix}.{}", printable::line(first.unwrap_or("KEY")))
}

pub(super) fn not_a_table(part: &str) -> String {
    format!(
        "\"{}\" is inside a value that is not a table",
        printable::line(part)
    )
}

/// A value as TOML if it reads as such, else the text as a string.
pub(super) fn parse_value(text: &str) -> Value {
    let text = text.trim();
    text.parse::<Value>()
        .unwrap_or_else(|_| Value::from(text))
        .decorated(" ", "")
}

/// The new value keeps the spaces and the comment around the old one.
pub(super) fn keep_decor(old: &Value, new: &mut Value) {
    *new.decor_mut() = old.decor().clone();
}

pub(super) fn collect(item: &Item, prefix: String, out: &mut Vec<String>) {
    let join = |key: &str| {
        if prefix.is_empty() {
            key.to_string()
        } else {
            format!("{prefix}.{key}")
        }
    };
    match item {
        Item::Table(table) => {
            for (key, item) in table.iter() {
                collect(item, join(key), out);
            }
        }
        Item::ArrayOfTables(entries) => {
            for (i, table) in entries.iter().enumerate() {
                for (key, item) in table.iter() {
                    collect(item, format!("{prefix}.{i}.{key}"), out);
                }
            }
        }
        Item::Value(Value::InlineTable(table)) => {
            for (key, value) in table.iter() {
                collect(&Item::Value(value.clone()), join(key), out);
            }
        }
        Item::Value(_) => out.push(prefix),
        Item::None => {}
    }
}
