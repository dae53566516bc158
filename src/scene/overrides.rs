//! `--set key=value`: change one value of a scene file before it is checked, e.g.
//! `render.epsilon=0`, `render.shadows=opaque` or `spheres.0.radius=2`.

use super::{SceneDocument, SceneError};
use crate::printable;
use std::str::FromStr;

/// The most dotted parts a `--set` key may have.
pub const MAX_KEY_PARTS: usize = 8;
/// The longest `--set` key, in bytes.
pub const MAX_KEY_LENGTH: usize = 256;

/// One `key=value` setting: a dotted path into the scene file and a TOML value.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Override {
    /// The dotted path into the scene file: `materials.glass.ior`, `spheres.0.radius`.
    pub key: String,
    /// The value to put there: TOML (`0`, `[1, 2, 3]`), or a word taken as a string
    /// (`opaque`).
    pub value: String,
    /// As the user wrote it, for messages and labels.
    pub text: String,
}

impl FromStr for Override {
    type Err = String;

    fn from_str(text: &str) -> Result<Override, String> {
        let (key, raw) = text.split_once('=').ok_or_else(|| {
            format!(
                "expected KEY=VALUE, such as render.epsilon=0, found \"{}\"",
                printable::line(text)
            )
        })?;
        let key = key.trim();
        check_key(key)?;
        Ok(Override {
            key: key.to_string(),
            value: raw.trim().to_string(),
            text: text.to_string(),
        })
    }
}

/// A dotted key fit to set: no empty part, and within the limits, which keep a mistaken
/// key from building a deep table (no scene key is deeper than four parts,
/// `materials.glass.checker.size`).
pub fn check_key(key: &str) -> Result<(), String> {
    if key.is_empty() || key.split('.').any(str::is_empty) {
        return Err(format!(
            "expected a dotted key such as render.epsilon, found \"{}\"",
            printable::line(key)
        ));
    }
    let parts = key.split('.').count();
    if parts > MAX_KEY_PARTS || key.len() > MAX_KEY_LENGTH {
        return Err(format!(
            "expected a key of at most {MAX_KEY_PARTS} dotted parts and {MAX_KEY_LENGTH} characters, found {parts} parts and {} characters",
            key.len()
        ));
    }
    Ok(())
}

/// The scene text with the settings applied, the rest of it as written. The result is
/// checked like any scene file.
pub fn apply(text: &str, overrides: &[Override]) -> Result<String, SceneError> {
    let fault = |o: Option<&Override>, reason: String| SceneError::Override {
        setting: o.map_or_else(String::new, |o| o.text.clone()),
        reason,
    };
    let mut doc = SceneDocument::parse(text).map_err(|reason| fault(overrides.first(), reason))?;
    for o in overrides {
        doc.set(&o.key, &o.value)
            .map_err(|reason| fault(Some(o), reason))?;
    }
    Ok(doc.text())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn set(text: &str, setting: &str) -> String {
        apply(text, &[setting.parse().unwrap()]).unwrap()
    }

    #[test]
    fn keys_are_checked_and_values_kept_as_written() {
        let o: Override = "render.shadows=opaque".parse().unwrap();
        assert_eq!(
            (o.key.as_str(), o.value.as_str()),
            ("render.shadows", "opaque")
        );
        let o: Override = "lights.0.position = [1, 2, 3]".parse().unwrap();
        assert_eq!(o.value, "[1, 2, 3]");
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
    fn settings_reach_tables_and_array_entries_and_keep_the_rest() {
        let text =
            "[render]\nmax_depth = 3 # enough\n[[spheres]]\nradius = 1\n[[spheres]]\nradius = 2\n";
        let out = set(text, "spheres.1.radius=5");
        assert_eq!(out, text.replace("radius = 2", "radius = 5"));
        let out = set("", "render.epsilon=0.5");
        assert_eq!(out, "[render]\nepsilon = 0.5\n");
        let out = set(text, "render.shadows=opaque");
        assert!(
            out.contains("max_depth = 3 # enough\nshadows = \"opaque\"\n"),
            "{out}"
        );
        let err = apply(text, &["spheres.7.radius=1".parse().unwrap()]).unwrap_err();
        assert!(
            err.to_string()
                .contains("index 7 is past the end: the array has 2 entries")
        );
    }
}
