//! What a scene file read again changed: its values, and the entries of its lists
//! known by their names, for the inspector's status line after a reload.

use super::{LISTS, SceneDocument};
use std::collections::{HashMap, HashSet};

impl SceneDocument {
    /// What `other` (the file read again) changed, in the order of `other` and then of
    /// what it lost: entries of the lists by their names ([`Self::named_key`]), so that
    /// a sphere put before the others is one added, not each after it changed.
    pub fn changes(&self, other: &SceneDocument) -> Vec<Change> {
        let values = |doc: &SceneDocument| -> Vec<(String, Option<String>)> {
            let names = doc.key_names();
            let keys = doc.keys().into_iter();
            keys.map(|k| (with_names(&k, &names), doc.get(&k)))
                .collect()
        };
        let (before, after) = (values(self), values(other));
        let entries = |values: &[(String, Option<String>)]| -> HashSet<String> {
            values.iter().filter_map(|(k, _)| entry_of(k)).collect()
        };
        let (had, has) = (entries(&before), entries(&after));
        let was: HashMap<&str, &Option<String>> =
            before.iter().map(|(k, v)| (k.as_str(), v)).collect();
        let now: HashSet<&str> = after.iter().map(|(k, _)| k.as_str()).collect();
        let (mut out, mut said) = (Vec::new(), HashSet::new());
        let mut entry = |key: String, added: bool, out: &mut Vec<Change>| {
            if said.insert((key.clone(), added)) {
                out.push(Change::Entry { key, added });
            }
        };
        for (key, value) in &after {
            match entry_of(key).filter(|e| !had.contains(e)) {
                Some(new) => entry(new, true, &mut out),
                None => {
                    let old = was.get(key.as_str()).copied().cloned().flatten();
                    if old != *value {
                        out.push(Change::Value {
                            key: key.clone(),
                            was: old,
                            now: value.clone(),
                        });
                    }
                }
            }
        }
        for (key, value) in before.iter().filter(|(k, _)| !now.contains(k.as_str())) {
            match entry_of(key).filter(|e| !has.contains(e)) {
                Some(gone) => entry(gone, false, &mut out),
                None => out.push(Change::Value {
                    key: key.clone(),
                    was: value.clone(),
                    now: None,
                }),
            }
        }
        out
    }

    /// For each list, each entry's own name where a key can hold it (a word, not a
    /// number, and no other entry's), else None: made once for the many keys of
    /// [`Self::changes`].
    pub(super) fn key_names(&self) -> HashMap<&'static str, Vec<Option<String>>> {
        let mut out = HashMap::new();
        for (list, _) in LISTS {
            let Some(entries) = self.doc.get(list) else {
                continue;
            };
            let names: Vec<Option<&str>> = (0..)
                .map_while(|i| entries.get(i))
                .map(|e| e.get("name").and_then(|n| n.as_str()))
                .collect();
            let mut count: HashMap<&str, usize> = HashMap::new();
            for name in names.iter().flatten() {
                *count.entry(name).or_default() += 1;
            }
            let word = |n: &&str| {
                !n.is_empty()
                    && n.parse::<usize>().is_err()
                    && n.chars()
                        .all(|c| c.is_alphanumeric() || c == '_' || c == '-')
                    && count.get(n) == Some(&1)
            };
            let usable = names.iter().map(|n| n.filter(word).map(String::from));
            out.insert(list, usable.collect());
        }
        out
    }
}

/// One difference between a scene file and the same file read again.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Change {
    /// A value changed, was added (`was` None) or taken out (`now` None).
    Value {
        /// Its dotted key.
        key: String,
        /// The value before.
        was: Option<String>,
        /// The value now.
        now: Option<String>,
    },
    /// An entry of a list (`spheres.newone`) added or taken out, its values with it.
    Entry {
        /// Its dotted key.
        key: String,
        /// Added, or taken out.
        added: bool,
    },
}

/// `key` with its list's entry named as `names` (of [`SceneDocument::key_names`]) has it.
pub(super) fn with_names(key: &str, names: &HashMap<&'static str, Vec<Option<String>>>) -> String {
    let mut parts: Vec<&str> = key.split('.').collect();
    let name = parts
        .get(1)
        .and_then(|p| p.parse::<usize>().ok())
        .and_then(|i| names.get(parts[0])?.get(i)?.as_deref());
    match name {
        Some(name) => {
            parts[1] = name;
            parts.join(".")
        }
        None => key.to_string(),
    }
}

/// The entry of a list a key is inside: `spheres.big` of `spheres.big.radius`.
fn entry_of(key: &str) -> Option<String> {
    let mut parts = key.splitn(3, '.');
    let (list, entry) = (parts.next()?, parts.next()?);
    LISTS
        .iter()
        .any(|(l, _)| *l == list)
        .then(|| format!("{list}.{entry}"))
}
