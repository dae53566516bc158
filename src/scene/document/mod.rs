//! A scene file as text to edit: a value set by its dotted key, an object, light or
//! material added or removed, and the rest of the text (comments, order, layout) kept as
//! written. `--set` and the inspector's edits go through here; what comes out is text,
//! checked as any scene file is.

mod changes;
mod walk;

use crate::printable;
pub use changes::Change;
use changes::with_names;

use toml_edit::{ArrayOfTables, DocumentMut, Item, Table, Value};
use walk::{
    collect, example_key, index, keep_decor, known_material, not_a_table, parse_value, position,
    step,
};

/// The lists a scene file holds, each with the kind of its entries (their default name
/// is the kind and the 1-based position: `sphere#2`).
pub const LISTS: [(&str, &str); 7] = [
    ("spheres", "sphere"),
    ("discs", "disc"),
    ("planes", "plane"),
    ("quads", "quad"),
    ("triangles", "triangle"),
    ("meshes", "mesh"),
    ("lights", "light"),
];

/// A scene file's text, parsed for editing.
#[derive(Clone, Debug)]
pub struct SceneDocument {
    doc: DocumentMut,
}

impl SceneDocument {
    /// The text, which must be TOML (the scene's own checks come after, on the text).
    pub fn parse(text: &str) -> Result<SceneDocument, String> {
        let doc = text
            .parse::<DocumentMut>()
            .map_err(|e| format!("the scene must be valid TOML first: {}", e.message()))?;
        Ok(SceneDocument { doc })
    }

    /// The text as it is now: the file as written, with the edits.
    pub fn text(&self) -> String {
        self.doc.to_string()
    }

    /// Set the value at a dotted key (`materials.glass.ior`, `spheres.0.radius`), making
    /// the tables on the way that are missing (`render.epsilon` in a file without
    /// `[render]`). `value` is TOML (`0.5`, `[0, 1, 0]`, `"glass"`) or, if it does not read
    /// as TOML, a word taken as a string (`opaque`). A comment after the old value stays.
    pub fn set(&mut self, key: &str, value: &str) -> Result<(), String> {
        let parts: Vec<&str> = key.split('.').collect();
        let (last, path) = parts
            .split_last()
            .filter(|_| parts.iter().all(|p| !p.is_empty()))
            .ok_or_else(|| {
                format!(
                    "expected a dotted key such as render.epsilon, found \"{}\"",
                    printable::line(key)
                )
            })?;
        let mut at = self.doc.as_item_mut();
        for (i, part) in path.iter().enumerate() {
            // A number after a key the document lacks names an entry of a list that is
            // not there: the table made for it (`[spheres.0]`) would not be one.
            let next = parts[i + 1];
            let in_a_table = at.is_table() || at.is_inline_table();
            if in_a_table && next.parse::<usize>().is_ok() && at.get(part).is_none() {
                let so_far = parts[..=i].join(".");
                return Err(format!(
                    "the scene has no {so_far}: {so_far}.{next} would be an entry of a list of [[{so_far}]] tables, which it does not have",
                    so_far = printable::line(&so_far),
                    next = printable::line(next),
                ));
            }
            known_material(&parts, i, at)?;
            at = step(at, part)?;
        }
        let mut value = parse_value(value);
        let slot: &mut Item = match at {
            Item::Table(table) => table.entry(last).or_insert(Item::None),
            Item::Value(Value::InlineTable(table)) => {
                match table.get_mut(last) {
                    Some(old) => {
                        keep_decor(old, &mut value);
                        *old = value;
                    }
                    None => {
                        table.insert(*last, value);
                    }
                }
                return Ok(());
            }
            Item::Value(Value::Array(_)) | Item::ArrayOfTables(_) => index(at, last)?,
            _ => return Err(not_a_table(last)),
        };
        // A table (an entry of [[spheres]], or [render]) holds keys, not one value: the
        // value would take its place, and the file would lose it.
        if let Some(kind) = match slot {
            Item::Table(_) => Some("a table, not a value: set one of its keys"),
            Item::ArrayOfTables(_) => {
                Some("a list of tables, not a value: set a key of one of its entries")
            }
            _ => None,
        } {
            return Err(format!(
                "{} is {kind}, such as {}",
                printable::line(key),
                example_key(key, slot)
            ));
        }
        if let Item::Value(old) = slot {
            keep_decor(old, &mut value);
        }
        *slot = Item::Value(value);
        Ok(())
    }

    /// The value at a dotted key, as TOML text; None if there is none.
    pub fn get(&self, key: &str) -> Option<String> {
        let mut at = self.doc.as_item();
        for part in key.split('.') {
            at = if at.is_array_of_tables() || at.is_array() {
                at.get(position(at, part).ok()?)?
            } else {
                at.get(part)?
            };
        }
        // The value alone, without the spaces and the comment around it.
        at.as_value()
            .map(|v| v.clone().decorated("", "").to_string())
    }

    /// Add an entry to one of the lists (`sphere`, `disc`, `plane`, `quad`, `triangle`,
    /// `light`), its keys set from `fields` (TOML values or words, as for [`SceneDocument::set`]); its
    /// dotted key (`spheres.3`) comes back.
    pub fn add(&mut self, kind: &str, fields: &[(String, String)]) -> Result<String, String> {
        let (list, _) = LISTS
            .iter()
            .find(|(_, k)| *k == kind)
            .ok_or_else(|| unknown_kind(kind))?;
        let mut entry = Table::new();
        for (key, value) in fields {
            entry.insert(key, Item::Value(parse_value(value)));
        }
        let root = self.doc.as_table_mut();
        let slot = root
            .entry(list)
            .or_insert(Item::ArrayOfTables(ArrayOfTables::new()));
        let count = match slot {
            Item::ArrayOfTables(entries) => {
                entries.push(entry);
                entries.len()
            }
            // A list written inline (`spheres = [{ ... }]`) takes an inline entry.
            Item::Value(Value::Array(entries)) => {
                entries.push(Value::InlineTable(entry.into_inline_table()));
                entries.len()
            }
            _ => return Err(format!("\"{list}\" in the scene is not a list")),
        };
        Ok(format!("{list}.{}", count - 1))
    }

    /// Add a material named `name`, its keys set from `fields`.
    pub fn add_material(
        &mut self,
        name: &str,
        fields: &[(String, String)],
    ) -> Result<String, String> {
        let root = self.doc.as_table_mut();
        let materials = root.entry("materials").or_insert_with(|| {
            let mut table = Table::new();
            table.set_implicit(true);
            Item::Table(table)
        });
        let exists = materials.get(name).is_some();
        let Some(table) = materials.as_table_like_mut().filter(|_| !exists) else {
            return Err(if exists {
                format!(
                    "there is a material named \"{}\" already",
                    printable::line(name)
                )
            } else {
                "\"materials\" in the scene is not a table".to_string()
            });
        };
        let mut entry = Table::new();
        for (key, value) in fields {
            entry.insert(key, Item::Value(parse_value(value)));
        }
        table.insert(name, Item::Table(entry));
        Ok(format!("materials.{name}"))
    }

    /// The dotted key of the object, light or material called `name`: `spheres.2`,
    /// `lights.0`, `materials.glass`. An entry without a name of its own is called by its
    /// kind and position, `sphere#3`, as the scene calls it. Its dotted key names it too,
    /// by place or by name (`spheres.0`, `spheres.big`).
    pub fn find(&self, name: &str) -> Option<String> {
        if let Some((list, entry)) = name.split_once('.')
            && (list == "materials" || LISTS.iter().any(|(l, _)| *l == list))
            && let Some(entries) = self.doc.get(list)
        {
            let key = match entry.parse::<usize>() {
                Ok(i) => entries.get(i).map(|_| name.to_string()),
                Err(_) if list == "materials" => entries.get(entry).map(|_| name.to_string()),
                // `spheres.big`, as the keys of edits name an entry by its own name.
                Err(_) => (self.entries())
                    .find(|(key, own, _)| own == entry && key.split('.').next() == Some(list))
                    .map(|(key, ..)| key),
            };
            // Else the name itself may hold a dot (an object named `lights.left`).
            if key.is_some() {
                return key;
            }
        }
        if let Some((key, ..)) = self.entries().find(|(_, own, _)| own == name) {
            return Some(key);
        }
        let materials = self.doc.get("materials")?;
        materials.get(name).map(|_| format!("materials.{name}"))
    }

    /// `key` with an entry of a list named by its own name where it has one that a key
    /// can hold (a word, no number, no other entry's too): `spheres.0.radius` becomes
    /// `spheres.big.radius`, which names the same sphere when the file puts others
    /// before it.
    pub fn named_key(&self, key: &str) -> String {
        with_names(key, &self.key_names())
    }

    /// Remove the object, light or material called `name`; its dotted key comes back.
    pub fn remove(&mut self, name: &str) -> Result<String, String> {
        let key = self.find(name).ok_or_else(|| {
            // How to name one, from the scene's first entry (or material).
            let material = || {
                let name = self.material_names().next()?;
                Some((name.to_string(), format!("materials.{name}")))
            };
            let first = self.entries().next().map(|(key, name, _)| (name, key));
            let how = match first.or_else(material) {
                Some((first, key)) => format!(
                    " (name one as the scene does, such as {}, or by its key, such as {key})",
                    printable::line(&first)
                ),
                None => " (the scene has none)".to_string(),
            };
            format!(
                "there is no object, light or material named \"{}\"{how}",
                printable::line(name)
            )
        })?;
        // A name given to two objects or lights names either: the key says which (an
        // object named as a material is the object, as `find` has it).
        let keys: Vec<String> = (self.entries())
            .filter(|(_, own, _)| own == name)
            .map(|(key, ..)| key)
            .collect();
        if keys.len() > 1 {
            return Err(format!(
                "{} of the scene's entries are named {}: remove one by its key ({})",
                keys.len(),
                printable::line(name),
                keys.join(", ")
            ));
        }
        let (list, rest) = key.split_once('.').expect("found keys are dotted");
        // A material in use stays: its objects would name a material there is not.
        let users = (list == "materials").then(|| self.users_of(rest));
        if let Some(users) = users.filter(|u| !u.is_empty()) {
            return Err(format!(
                "material {} is used by {}: give them another material first",
                printable::line(rest),
                printable::line(&users.join(", "))
            ));
        }
        let root = self.doc.as_table_mut();
        match (root.get_mut(list), rest.parse::<usize>()) {
            (Some(Item::ArrayOfTables(entries)), Ok(i)) => {
                entries.remove(i);
            }
            (Some(Item::Value(Value::Array(entries))), Ok(i)) => {
                entries.remove(i);
            }
            (Some(materials), _) => {
                if let Some(table) = materials.as_table_like_mut() {
                    table.remove(rest);
                }
            }
            (None, _) => unreachable!("found above"),
        }
        Ok(key)
    }

    /// The dotted key of each of [`SceneDocument::names`], in its order: `spheres.0`,
    /// `lights.1`, `materials.glass`.
    pub fn entry_keys(&self) -> Vec<String> {
        let keys = self.entries().map(|(key, ..)| key);
        let materials = self
            .material_names()
            .map(|name| format!("materials.{name}"));
        keys.chain(materials).collect()
    }

    /// The objects (by their names, as the scene gives them) whose `material` names
    /// `material`.
    fn users_of(&self, material: &str) -> Vec<String> {
        (self.entries())
            .filter(|(.., entry)| entry.get("material").and_then(|m| m.as_str()) == Some(material))
            .map(|(_, name, _)| name)
            .collect()
    }

    /// Every dotted key that holds a value, in the order of the file (for completion).
    pub fn keys(&self) -> Vec<String> {
        let mut out = Vec::new();
        collect(self.doc.as_item(), String::new(), &mut out);
        out
    }

    /// The names of the objects and lights (their own, or kind and position) and of the
    /// materials, for completion.
    pub fn names(&self) -> Vec<String> {
        let names = self.entries().map(|(_, name, _)| name);
        names
            .chain(self.material_names().map(str::to_string))
            .collect()
    }

    /// Every entry of the lists, in their order: its key (`spheres.2`), its name (its
    /// own, or its kind and position, `sphere#3`, as the scene calls it) and its table.
    /// The one walk of the lists that `find`, `names`, `entry_keys` and `users_of` share,
    /// so that their orders agree.
    fn entries(&self) -> impl Iterator<Item = (String, String, &Item)> {
        let lists = LISTS
            .iter()
            .filter_map(|(list, kind)| Some((list, kind, self.doc.get(list)?)));
        lists.flat_map(|(list, kind, entries)| {
            (0..).map_while(move |i| {
                let entry = entries.get(i)?;
                let name = entry.get("name").and_then(|n| n.as_str());
                let name = name.map_or_else(|| format!("{kind}#{}", i + 1), str::to_string);
                Some((format!("{list}.{i}"), name, entry))
            })
        })
    }

    /// The materials' names, in the order of the file.
    fn material_names(&self) -> impl Iterator<Item = &str> {
        let materials = self.doc.get("materials").and_then(|m| m.as_table_like());
        materials
            .into_iter()
            .flat_map(|m| m.iter().map(|(name, _)| name))
    }
}

fn unknown_kind(kind: &str) -> String {
    let kinds: Vec<&str> = LISTS.iter().map(|(_, k)| *k).collect();
    format!(
        "expected one of {}, or material, found \"{}\"",
        kinds.join(", "),
        printable::line(kind)
    )
}

#[cfg(test)]
mod tests;
