//! `--set key=value`: change one value of a scene file before it is checked, e.g.
//! `render.epsilon=0`, `render.shadows=opaque` or `spheres.0.radius=2`.

use super::SceneError;
use crate::printable;
use std::str::FromStr;
use toml::{Table, Value};

/// The most dotted parts a `--set` key may have.
pub const MAX_KEY_PARTS: usize = 8;
/// The longest `--set` key, in bytes.
pub const MAX_KEY_LENGTH: usize = 256;

/// One `key=value` setting: a dotted path into the scene file and a TOML value.
#[derive(Clone, Debug, PartialEq)]
pub struct Override {
    /// The dotted path into the scene file: `materials.glass.ior`, `spheres.0.radius`.
    pub key: String,
    /// The value to put there.
    pub value: Value,
    /// As the user wrote it, for messages and labels.
    pub text: String,
}

impl FromStr for Override {
    type Err = String;

    fn from_str(text: &str) -> Result<Override, String> {
        let (key, raw) = text.split_once('=').ok_or_else(|| {
            format!("expected KEY=VALUE, such as render.epsilon=0, found \"{text}\"")
        })?;
        let key = key.trim();
        if key.is_empty() || key.split('.').any(str::is_empty) {
            return Err(format!(
                "expected a dotted key such as render.epsilon, found \"{}\"",
                printable::line(key)
            ));
        }
        // No scene key is deeper than four parts (materials.glass.checker.size); the
        // limits keep a mistaken key from building a deep table.
        let parts = key.split('.').count();
        if parts > MAX_KEY_PARTS || key.len() > MAX_KEY_LENGTH {
            return Err(format!(
                "expected a key of at most {MAX_KEY_PARTS} dotted parts and {MAX_KEY_LENGTH} characters, found {parts} parts and {} characters",
                key.len()
            ));
        }
        // A TOML value if it reads as one; otherwise the text itself, so that
        // `render.shadows=opaque` needs no quotes.
        let value = toml::from_str::<Table>(&format!("v = {raw}"))
            .ok()
            .and_then(|mut t| t.remove("v"))
            .unwrap_or_else(|| Value::String(raw.trim().to_string()));
        Ok(Override {
            key: key.to_string(),
            value,
            text: text.to_string(),
        })
    }
}

/// The scene text with the settings applied. The result is checked like any scene file.
pub fn apply(text: &str, overrides: &[Override]) -> Result<String, SceneError> {
    let fault = |o: &Override, reason: String| SceneError::Override {
        setting: o.text.clone(),
        reason,
    };
    let table: Table = toml::from_str(text).map_err(|e| SceneError::Override {
        setting: overrides
            .first()
            .map_or_else(String::new, |o| o.text.clone()),
        reason: format!("the scene must be valid TOML first: {}", e.message()),
    })?;
    let mut root = Value::Table(table);
    for o in overrides {
        let parts: Vec<&str> = o.key.split('.').collect();
        let (last, path) = parts.split_last().expect("keys are checked non-empty");
        // Walk down, making tables where there are none (render.epsilon in a file
        // without [render]).
        let mut at = &mut root;
        for part in path {
            at = step(at, part).map_err(|reason| fault(o, reason))?;
        }
        match at {
            Value::Table(t) => {
                t.insert((*last).to_string(), o.value.clone());
            }
            Value::Array(items) => {
                let slot = index(items, last).map_err(|reason| fault(o, reason))?;
                *slot = o.value.clone();
            }
            _ => {
                return Err(fault(
                    o,
                    format!("\"{last}\" is inside a value that is not a table"),
                ));
            }
        }
    }
    toml::to_string(&root).map_err(|e| SceneError::Override {
        setting: String::new(),
        reason: e.to_string(),
    })
}

fn step<'v>(at: &'v mut Value, part: &str) -> Result<&'v mut Value, String> {
    match at {
        Value::Table(t) => Ok(t
            .entry(part.to_string())
            .or_insert_with(|| Value::Table(Table::new()))),
        Value::Array(items) => index(items, part),
        _ => Err(format!("\"{part}\" is inside a value that is not a table")),
    }
}

fn index<'v>(items: &'v mut [Value], part: &str) -> Result<&'v mut Value, String> {
    let len = items.len();
    let i: usize = part.parse().map_err(|_| {
        format!(
            "expected an index from 0 to {} into the array, found \"{part}\"",
            len.saturating_sub(1)
        )
    })?;
    items
        .get_mut(i)
        .ok_or_else(|| format!("index {i} is past the end: the array has {len} entries"))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn set(text: &str, setting: &str) -> String {
        apply(text, &[setting.parse().unwrap()]).unwrap()
    }

    #[test]
    fn values_are_toml_or_plain_words() {
        let o: Override = "render.epsilon=0".parse().unwrap();
        assert_eq!(o.value, Value::Integer(0));
        let o: Override = "render.shadows=opaque".parse().unwrap();
        assert_eq!(o.value, Value::String("opaque".into()));
        let o: Override = "lights.0.position=[1, 2, 3]".parse().unwrap();
        assert!(matches!(o.value, Value::Array(_)));
        assert!("epsilon".parse::<Override>().is_err());
        assert!("render..x=1".parse::<Override>().is_err());
        let deep = format!("{}=1", vec!["a"; 20_000].join("."));
        let err = deep.parse::<Override>().unwrap_err();
        assert!(err.contains("at most 8 dotted parts"), "{err}");
        assert!(err.contains("found 20000 parts"), "{err}");
        assert!("a.b.c.d.e.f.g.h=1".parse::<Override>().is_ok());
        let long = format!("{}=1", "k".repeat(300));
        assert!(
            long.parse::<Override>()
                .unwrap_err()
                .contains("256 characters")
        );
    }

    #[test]
    fn settings_reach_tables_and_array_entries() {
        let text = "[render]\nmax_depth = 3\n[[spheres]]\nradius = 1\n[[spheres]]\nradius = 2\n";
        let out: Table = toml::from_str(&set(text, "spheres.1.radius=5")).unwrap();
        assert_eq!(out["spheres"][1]["radius"].as_integer(), Some(5));
        assert_eq!(out["spheres"][0]["radius"].as_integer(), Some(1));
        let out: Table = toml::from_str(&set("", "render.epsilon=0.5")).unwrap();
        assert_eq!(out["render"]["epsilon"].as_float(), Some(0.5));
        let err = apply(text, &["spheres.7.radius=1".parse().unwrap()]).unwrap_err();
        assert!(
            err.to_string()
                .contains("index 7 is past the end: the array has 2 entries")
        );
    }
}
