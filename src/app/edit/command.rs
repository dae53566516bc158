//! The inspector's command line (`:`): what a line asks for, and what its last word may
//! be completed to.

use super::Edit;
use crate::scene::{LISTS, SceneDocument};
use std::path::PathBuf;

/// What a command line asks for.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Command {
    /// Change the scene.
    Edit(Edit),
    /// Undo the last edit.
    Undo,
    /// Redo the last edit undone.
    Redo,
    /// Write the scene to its file, or to another.
    Write {
        /// Another file than the scene's own.
        path: Option<PathBuf>,
        /// `w!`: even over a scene file changed on disk since it was read.
        force: bool,
    },
    /// Drop every edit: the file as saved.
    Reset,
    /// Leave the inspector (`force`: even with edits unsaved).
    Quit {
        /// `q!`: without asking about unsaved edits.
        force: bool,
    },
    /// Pick a pixel, in full-resolution image coordinates.
    Pixel {
        /// Its column, from 0 at the left.
        x: u32,
        /// Its row, from 0 at the top.
        y: u32,
    },
    /// The commands, in the help.
    Help,
}

/// Every command, with how it is written, for completion and the help.
pub const COMMANDS: [(&str, &str); 9] = [
    (
        "set",
        "set KEY VALUE: change a value (set materials.glass.ior 1.3, or KEY=VALUE)",
    ),
    (
        "add",
        "add KIND [NAME] KEY=VALUE…: add a sphere, disc, plane, quad, triangle, mesh, light or material",
    ),
    ("remove", "remove NAME: remove an object, light or material"),
    ("undo", "undo: the last edit undone (also u)"),
    ("redo", "redo: the last undone edit again (also Ctrl-R)"),
    (
        "write",
        "write [PATH]: save the scene to its file, or to PATH (write!: over a file changed on disk)",
    ),
    ("reset", "reset: drop every edit, back to the file as saved"),
    (
        "pixel",
        "pixel X,Y: pick the pixel a lesson or question names (pixel 250,60)",
    ),
    ("quit", "quit (q!: without saving)"),
];

/// The keys of each kind an `add` takes.
const FIELDS: [(&str, &[&str]); 8] = [
    ("sphere", &["center", "radius", "material"]),
    ("disc", &["center", "normal", "radius", "material"]),
    ("plane", &["point", "normal", "material"]),
    ("quad", &["corner", "edge_u", "edge_v", "material"]),
    ("triangle", &["a", "b", "c", "material"]),
    (
        "mesh",
        &["file", "material", "translate", "scale", "rotate", "smooth"],
    ),
    (
        "light",
        &[
            "position",
            "color",
            "intensity",
            "shape",
            "edge_u",
            "edge_v",
            "radius",
            "samples",
        ],
    ),
    (
        "material",
        &[
            "color",
            "ambient",
            "diffuse",
            "specular",
            "shininess",
            "reflection",
            "transmission",
            "ior",
            "fresnel",
        ],
    ),
];

/// Keys a file may not have yet, which `set` completes too.
const SETTINGS: [&str; 18] = [
    "camera.eye",
    "camera.look_at",
    "camera.up",
    "camera.fov",
    "camera.width",
    "camera.height",
    "render.max_depth",
    "render.background",
    "render.ambient",
    "render.shadows",
    "render.epsilon",
    "render.min_weight",
    "render.tone",
    "render.gamma",
    "render.antialias.mode",
    "render.antialias.samples",
    "render.antialias.threshold",
    "render.antialias.max_level",
];

impl Command {
    /// The command a line asks for (without its `:`).
    pub fn parse(line: &str) -> Result<Command, String> {
        let words = words(line);
        let Some((first, rest)) = words.split_first() else {
            return Err(usage());
        };
        let arguments = |n: usize| -> Result<(), String> {
            if rest.len() == n {
                Ok(())
            } else {
                Err(format!(
                    "{first}: expected {n} argument{}, found {}",
                    if n == 1 { "" } else { "s" },
                    rest.len()
                ))
            }
        };
        Ok(match first.as_str() {
            "set" => {
                let [key, value @ ..] = rest else {
                    return Err("set: expected KEY VALUE, such as set spheres.0.radius 0.5".into());
                };
                // `set KEY=VALUE`, as --set and the lessons' exercises write it, and
                // `set KEY = VALUE`, as TOML does.
                let value = match value {
                    [eq, rest @ ..] if eq == "=" => rest,
                    _ => value,
                };
                let (key, value) = match key.split_once('=') {
                    Some((key, first)) if !key.is_empty() => {
                        let first = [first.to_string()];
                        let words = first.iter().chain(value).filter(|w| !w.is_empty());
                        (
                            key.to_string(),
                            words.cloned().collect::<Vec<_>>().join(" "),
                        )
                    }
                    _ => (key.clone(), value.join(" ")),
                };
                if value.is_empty() {
                    return Err(format!(
                        "set: expected a value for {key}: set {key} VALUE (or {key}=VALUE)"
                    ));
                }
                Command::Edit(Edit::Set { key, value })
            }
            "add" => {
                let [kind, more @ ..] = rest else {
                    return Err(
                        "add: expected a kind: sphere, disc, plane, quad, triangle, mesh, light or material"
                            .into(),
                    );
                };
                let (name, pairs) = match more.split_first() {
                    Some((name, pairs)) if !name.contains('=') => (Some(name.clone()), pairs),
                    _ => (None, more),
                };
                let fields = pairs
                    .iter()
                    .map(|pair| {
                        pair.split_once('=')
                            .map(|(k, v)| (k.trim().to_string(), v.trim().to_string()))
                            .filter(|(k, v)| !k.is_empty() && !v.is_empty())
                            .ok_or_else(|| format!("add: expected KEY=VALUE, found \"{pair}\""))
                    })
                    .collect::<Result<_, _>>()?;
                Command::Edit(Edit::Add {
                    kind: kind.clone(),
                    name,
                    fields,
                })
            }
            "remove" | "rm" => {
                // A name may hold spaces (`left end`), and may be quoted as TOML writes it.
                let name = rest.join(" ");
                let name = match name.strip_prefix('"').and_then(|n| n.strip_suffix('"')) {
                    Some(inner) => inner.to_string(),
                    None => name,
                };
                if name.is_empty() {
                    return Err("remove: expected a name, such as remove sphere#2".into());
                }
                Command::Edit(Edit::Remove { name })
            }
            "undo" | "u" => {
                arguments(0)?;
                Command::Undo
            }
            "redo" => {
                arguments(0)?;
                Command::Redo
            }
            "write" | "w" | "write!" | "w!" => Command::Write {
                path: match rest {
                    [] => None,
                    [path] => Some(PathBuf::from(path)),
                    _ => return Err("write: expected at most one path".into()),
                },
                force: first.ends_with('!'),
            },
            "reset" => {
                arguments(0)?;
                Command::Reset
            }
            "pixel" | "p" => {
                // `pixel 250,60`, or `pixel 250, 60`, `pixel 250 60` and `(250, 60)`, as
                // the questions write it.
                let typed = rest.join(" ");
                let numbers: Vec<&str> = typed
                    .trim_matches(['(', ')', '[', ']'])
                    .split([' ', ','])
                    .filter(|n| !n.is_empty())
                    .collect();
                let (x, y) = crate::app::commands::parse_pixel(&numbers.join(","))
                    .map_err(|e| format!("pixel: {e}"))?;
                Command::Pixel { x, y }
            }
            "quit" | "q" => Command::Quit { force: false },
            "quit!" | "q!" => Command::Quit { force: true },
            "help" | "h" => Command::Help,
            other => {
                return Err(format!(
                    "unknown command \"{}\"; {}",
                    crate::printable::line(other),
                    usage()
                ));
            }
        })
    }
}

fn usage() -> String {
    let names: Vec<&str> = COMMANDS.iter().map(|(name, _)| *name).collect();
    format!("the commands are {} (help lists them)", names.join(", "))
}

/// The words of a line, split at spaces outside brackets, braces and quotes, so that
/// `center=[0, 1, 0]` is one word.
pub fn words(line: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut word = String::new();
    let (mut depth, mut quoted) = (0usize, false);
    for c in line.chars() {
        match c {
            '"' => quoted = !quoted,
            '[' | '{' if !quoted => depth += 1,
            ']' | '}' if !quoted => depth = depth.saturating_sub(1),
            c if c.is_whitespace() && depth == 0 && !quoted => {
                if !word.is_empty() {
                    out.push(std::mem::take(&mut word));
                }
                continue;
            }
            _ => {}
        }
        word.push(c);
    }
    if !word.is_empty() {
        out.push(word);
    }
    out
}

/// What the last word of `line` (for `remove`, the rest of it) may become: the whole
/// lines, sorted, that completing it gives (the commands, the document's keys and
/// names, the kinds and their keys).
pub fn complete(line: &str, doc: &SceneDocument) -> Vec<String> {
    // A name to remove is the rest of the line, spaces and all (`remove left e`); or a
    // key, once a dot is typed (`remove spheres.`), as a name may hold one too.
    if let Some((remove, typed)) = line.split_once(' ')
        && (remove == "remove" || remove == "rm")
    {
        let typed = typed.trim_start();
        let mut named = doc.names();
        if typed.contains('.') {
            named.extend(doc.entry_keys());
        }
        let mut out: Vec<String> = (named.into_iter())
            .filter(|name| name.starts_with(typed))
            .map(|name| format!("{remove} {name}"))
            .collect();
        out.sort();
        out.dedup();
        return out;
    }
    let ends_in_space = line.ends_with(char::is_whitespace);
    let mut words = words(line);
    let last = if ends_in_space || words.is_empty() {
        String::new()
    } else {
        words.pop().unwrap_or_default()
    };
    let stem = if words.is_empty() {
        String::new()
    } else {
        format!("{} ", words.join(" "))
    };
    let candidates: Vec<String> = match words.as_slice() {
        [] => COMMANDS.iter().map(|(name, _)| name.to_string()).collect(),
        [set] if set == "set" => {
            let mut keys = doc.keys();
            keys.extend(SETTINGS.iter().map(|k| k.to_string()));
            keys
        }
        [set, key] if set == "set" => values_for(key, doc),
        [add] if add == "add" => FIELDS.iter().map(|(kind, _)| kind.to_string()).collect(),
        [add, kind, ..] if add == "add" => FIELDS
            .iter()
            .find(|(k, _)| k == kind)
            .map(|(_, fields)| fields.iter().map(|f| format!("{f}=")).collect())
            .unwrap_or_default(),
        _ => Vec::new(),
    };
    let mut out: Vec<String> = candidates
        .into_iter()
        .filter(|c| c.starts_with(&last))
        .map(|c| format!("{stem}{c}"))
        .collect();
    out.sort();
    out.dedup();
    out
}

/// The values a key may well take, for completion.
fn values_for(key: &str, doc: &SceneDocument) -> Vec<String> {
    if key == "render.shadows" {
        return ["attenuate", "opaque", "off"].map(String::from).to_vec();
    }
    if key.ends_with(".material") {
        let lists: Vec<&str> = LISTS.iter().map(|(_, kind)| *kind).collect();
        return doc
            .names()
            .into_iter()
            .filter(|n| doc.find(n).is_some_and(|k| k.starts_with("materials.")))
            .filter(|n| !lists.iter().any(|kind| n.starts_with(&format!("{kind}#"))))
            .collect();
    }
    doc.get(key).into_iter().collect()
}

#[cfg(test)]
mod tests;
