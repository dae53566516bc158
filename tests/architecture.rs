//! The shape of the source, as the design asks for it: no import circle among the
//! inspector's modules, and no source file grown past what a reader holds in their head.
//! (That the core library needs no application crate is checked by the compiler: CI
//! builds it with `--no-default-features`, and builds a teacher's crate on it.)

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// The `.rs` files under `dir`, with their paths relative to it.
fn sources(dir: &Path) -> Vec<(String, String)> {
    let mut out = Vec::new();
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            let name = path.file_name().unwrap().to_string_lossy().into_owned();
            for (inner, text) in sources(&path) {
                out.push((format!("{name}/{inner}"), text));
            }
        } else if path.extension().is_some_and(|e| e == "rs") {
            let name = path.file_name().unwrap().to_string_lossy().into_owned();
            out.push((name, std::fs::read_to_string(&path).unwrap()));
        }
    }
    out.sort();
    out
}

/// The module a file of the inspector is (`app.rs` → `app`, `panels/tree.rs` →
/// `panels::tree`, `panels/mod.rs` → `panels`).
fn module(file: &str) -> String {
    let stem = file.trim_end_matches(".rs").trim_end_matches("/mod");
    stem.replace('/', "::")
}

/// The inspector's modules a file's own `use` lines name (`super::x` and
/// `crate::app::tui::x`, groups included), among the `known` ones.
fn imports(file: &str, text: &str, known: &BTreeSet<String>) -> BTreeSet<String> {
    let this = module(file);
    // What `super` is: tui for a top-level file, the parent module for a nested one.
    let parent = match this.rsplit_once("::") {
        Some((parent, _)) if !file.ends_with("mod.rs") => format!("{parent}::"),
        _ => String::new(),
    };
    let mut out = BTreeSet::new();
    // Unindented `use` lines only: a test module's `use super::*` means the file itself.
    for line in text.lines() {
        let Some(path) = line.strip_prefix("use ") else {
            continue;
        };
        let path = path.trim_end_matches(';');
        let target = if let Some(rest) = path.strip_prefix("crate::app::tui::") {
            rest.to_string()
        } else if let Some(rest) = path.strip_prefix("super::") {
            format!("{parent}{rest}")
        } else {
            continue;
        };
        let (base, group) = match target.split_once("::{") {
            Some((base, group)) => (base.to_string(), Some(group.trim_end_matches('}'))),
            None => (target.clone(), None),
        };
        // `a::b::Item` names module `a::b`; `a::b` may name module `a::b` or item `b`.
        let mut candidates = vec![base.clone()];
        if let Some((module, _)) = base.rsplit_once("::") {
            candidates.push(module.to_string());
        }
        for item in group.into_iter().flat_map(|g| g.split(',')).map(str::trim) {
            candidates.push(format!("{base}::{item}"));
        }
        let found: Vec<String> = candidates
            .into_iter()
            .filter(|m| known.contains(m) && *m != this)
            .collect();
        // The deepest module named, and no shallower one on the same path.
        for m in &found {
            if !found
                .iter()
                .any(|other| other.starts_with(&format!("{m}::")))
            {
                out.insert(m.clone());
            }
        }
    }
    out
}

#[test]
fn the_inspectors_modules_import_each_other_without_a_circle() {
    let files = sources(Path::new("src/app/tui"));
    let known: BTreeSet<String> = files.iter().map(|(file, _)| module(file)).collect();
    let graph: BTreeMap<String, BTreeSet<String>> = files
        .iter()
        .map(|(file, text)| (module(file), imports(file, text, &known)))
        .collect();
    // The parser sees what the files say.
    assert!(graph["app"].contains("panels::notes"), "{graph:?}");
    assert!(graph["app::input"].contains("app"), "{graph:?}");
    assert!(graph["screen"].contains("panels::overlay"), "{graph:?}");
    assert!(graph["panels::tree"].contains("tree_list"), "{graph:?}");
    assert!(graph["component"].contains("theme"), "{graph:?}");
    // A module may import its parent's items (a panel the panels module's `Scroll`); a
    // circle is a path back to where it started through other modules' imports.
    fn visit(
        graph: &BTreeMap<String, BTreeSet<String>>,
        at: &str,
        path: &mut Vec<String>,
        done: &mut BTreeSet<String>,
    ) {
        if let Some(start) = path.iter().position(|m| m == at) {
            panic!("import circle: {} → {at}", path[start..].join(" → "));
        }
        if !done.insert(at.to_string()) {
            return;
        }
        path.push(at.to_string());
        for next in graph.get(at).into_iter().flatten() {
            visit(graph, next, path, done);
        }
        path.pop();
    }
    let mut done = BTreeSet::new();
    for module in graph.keys() {
        visit(&graph, module, &mut Vec::new(), &mut done);
    }
}

#[test]
fn no_source_file_is_over_about_four_hundred_lines() {
    let long: Vec<String> = sources(Path::new("src"))
        .into_iter()
        .filter(|(_, text)| text.lines().count() > 420)
        .map(|(file, text)| format!("src/{file}: {} lines", text.lines().count()))
        .collect();
    assert!(long.is_empty(), "split these by concept: {long:?}");
}
