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

/// Entry `part` of the list `at`: by its index, or by its name.
pub(super) fn index<'a>(at: &'a mut Item, part: &str) -> Result<&'a mut Item, String> {
    let i = position(at, part)?;
    Ok(at.get_mut(i).expect("checked against the length"))
}

/// Where entry `part` is in the list `at`: `part` is its index (`spheres.0`), or the
/// name of one entry (`spheres.big`), which still finds it when entries are put before
/// it in the file.
pub(super) fn position(at: &Item, part: &str) -> Result<usize, String> {
    // An index is found at once; only a name is looked for among the entries.
    let len = match at {
        Item::ArrayOfTables(entries) => entries.len(),
        Item::Value(Value::Array(entries)) => entries.len(),
        _ => return Err(not_a_table(part)),
    };
    if let Ok(i) = part.parse::<usize>() {
        if i >= len {
            let entries = if len == 1 { "entry" } else { "entries" };
            return Err(format!(
                "index {i} is past the end: the array has {len} {entries}"
            ));
        }
        return Ok(i);
    }
    let names: Vec<Option<&str>> = match at {
        Item::ArrayOfTables(entries) => entries
            .iter()
            .map(|t| t.get("name").and_then(Item::as_str))
            .collect(),
        Item::Value(Value::Array(entries)) => entries
            .iter()
            .map(|v| v.as_inline_table()?.get("name")?.as_str())
            .collect(),
        _ => return Err(not_a_table(part)),
    };
    let named: Vec<usize> = (0..len).filter(|&i| names[i] == Some(part)).collect();
    let part = printable::line(part);
    match named[..] {
        [i] => Ok(i),
        [] => {
            let given: Vec<_> = names.iter().flatten().map(|n| printable::line(n)).collect();
            let or_a_name = match given.len() {
                0 => String::new(),
                n if n <= 8 => format!(", or the name of one of them ({})", given.join(", ")),
                _ => format!(
                    ", or the name of one of them ({}, …)",
                    given[..8].join(", ")
                ),
            };
            Err(format!(
                "expected an index from 0 to {} into the array{or_a_name}, found \"{part}\"",
                len.saturating_sub(1)
            ))
        }
        [first, second, ..] => Err(format!(
            "entries {first} and {second} are both named \"{part}\": give the index of the one meant"
        )),
    }
}

/// A material the scene does not have is not made by setting one of its keys: a name
/// mistyped (`materials.mirorr.reflection`) would be a new material nothing uses.
/// `parts` are the key's parts, of which `at` holds the `i`th.
pub(super) fn known_material(parts: &[&str], i: usize, at: &Item) -> Result<(), String> {
    let (part, missing) = (parts[i], at.get(parts[i]).is_none());
    if i != 1 || parts[0] != "materials" || !missing {
        return Ok(());
    }
    let names: Vec<_> = at
        .as_table_like()
        .map(|t| {
            t.iter()
                .map(|(name, _)| printable::line(name).into_owned())
                .collect()
        })
        .unwrap_or_default();
    let known = match names.len() {
        0 => "it has none".to_string(),
        _ => format!("its materials are {}", names.join(", ")),
    };
    Err(format!(
        "the scene has no material named \"{}\": {known}",
        printable::line(part)
    ))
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
