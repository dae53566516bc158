//! Every fault of a scene's values at once. A homework file with three mistakes should
//! say all three in one `check`, not one a run: after the first fault, the table that
//! holds it is set aside (the sphere, the question, the material made plain, the camera
//! replaced) and the text's tables read again, until they read or [`MAX_FAULTS`] are
//! found. A fault of the syntax is said alone: what follows it is not read as written.
//!
//! A table set aside hides its own later faults, and the checks made after reading (a
//! material's name, a probe inside the image) wait until every value reads: fixing
//! these may show more.

use super::read::Locator;
use super::spec::SceneFile;
use super::{Located, SceneError, wording};
use serde::Deserialize;
use std::ops::Range;
use toml::de::{DeArray, DeTable, DeValue, Deserializer};

/// The most faults said at once.
pub const MAX_FAULTS: usize = 10;

/// A camera that reads, put for one that does not, so that the rest is read.
const PLAIN_CAMERA: &str = "eye = [0, 0, 1]\nlook_at = [0, 0, 0]\n";

/// The faults of `text`, whose reading gave `first`: that one and those after it, in
/// the order of the text.
pub(super) fn of(here: &Locator, text: &str, first: toml::de::Error) -> SceneError {
    let mut faults = vec![(span(&first), plainer(&first, text))];
    let (mut doc, syntax) = DeTable::parse_recoverable(text);
    let whole = doc.span();
    if syntax.is_empty() {
        // One more than is said, to know whether there are more.
        while faults.len() <= MAX_FAULTS {
            let (at, _) = faults.last().expect("the first at least");
            // A fault of the whole file (a table missing) has no table to set aside.
            if *at == whole || !set_aside(doc.get_mut(), at.start) {
                break;
            }
            let Err(fault) = SceneFile::deserialize(Deserializer::from(doc.clone())) else {
                break;
            };
            let fault = (span(&fault), plainer(&fault, text));
            // Said already: setting aside did not get past it.
            if faults.contains(&fault) {
                break;
            }
            faults.push(fault);
        }
    }
    // Found in the order of the file's tables (a list's entries where it starts): the
    // first MAX_FAULTS are said, in the order of its lines.
    let more = faults.len() > MAX_FAULTS;
    faults.truncate(MAX_FAULTS);
    let mut faults: Vec<Located> = (faults.into_iter())
        .map(|(span, message)| here.located(span, message))
        .collect();
    faults.sort_by_key(|f| (f.line, f.column));
    match faults.len() {
        1 => SceneError::Invalid(faults.remove(0)),
        _ => SceneError::Several { faults, more },
    }
}

fn span(fault: &toml::de::Error) -> Range<usize> {
    fault.span().unwrap_or(0..0)
}

fn plainer(fault: &toml::de::Error, text: &str) -> String {
    wording::plainer(fault.message(), text, span(fault))
}

fn holds(span: Range<usize>, at: usize) -> bool {
    span.contains(&at) || span.start == at
}

/// A step from a table to what it holds.
#[derive(Clone, Debug, PartialEq)]
enum Step {
    Key(String),
    Index(usize),
}

/// What a table or list holds: each with the step to it and its span (a key's with its
/// value's).
type Held<'v, 'i> = Vec<(Step, Range<usize>, &'v DeValue<'i>)>;

fn in_table<'v, 'i>(table: &'v DeTable<'i>) -> Held<'v, 'i> {
    let key = |k: &toml::Spanned<_>, v: &toml::Spanned<_>| {
        let (k, v): (Range<usize>, Range<usize>) = (k.span(), v.span());
        k.start.min(v.start)..k.end.max(v.end)
    };
    (table.iter())
        .map(|(k, v)| (Step::Key(k.get_ref().to_string()), key(k, v), v.get_ref()))
        .collect()
}

/// The way to the innermost key or value of `held` whose span holds byte `at` (a
/// table's own span may be its header only, so the search goes inside each).
fn path_to(held: Held, at: usize) -> Option<Vec<Step>> {
    let mut found = None;
    for (step, span, value) in held {
        let inside = match value {
            DeValue::Table(table) => in_table(table),
            DeValue::Array(list) => (list.iter().enumerate())
                .map(|(i, v)| (Step::Index(i), v.span(), v.get_ref()))
                .collect(),
            _ => Vec::new(),
        };
        if let Some(mut path) = path_to(inside, at) {
            path.insert(0, step);
            return Some(path);
        }
        if found.is_none() && holds(span, at) {
            found = Some(vec![step]);
        }
    }
    found
}

/// Set aside the table of `doc` that holds byte `at`: the innermost entry of a list of
/// tables (a sphere, a light, a question); else the top-level table that holds it, made
/// plain (a material emptied, so that its name still reads; the camera replaced by one
/// that reads) or taken out. False when nothing holds it, so that the reading stops.
fn set_aside(doc: &mut DeTable, at: usize) -> bool {
    let Some(path) = path_to(in_table(doc), at) else {
        return false;
    };
    // The innermost list entry that is a table, and the list.
    let entry = (0..path.len()).rev().find(|&n| {
        matches!(path[n], Step::Index(_))
            && matches!(get_mut(doc, &path[..=n]), Some(DeValue::Table(_)))
    });
    if let Some(n) = entry {
        let Step::Index(i) = path[n] else {
            unreachable!("found as an index")
        };
        if let Some(DeValue::Array(list)) = get_mut(doc, &path[..n]) {
            let all = std::mem::replace(list, DeArray::new()).into_iter();
            *list = all
                .enumerate()
                .filter(|&(j, _)| j != i)
                .map(|(_, e)| e)
                .collect();
        }
        return true;
    }
    let Step::Key(key) = &path[0] else {
        return false;
    };
    match key.as_str() {
        "camera" => {
            let plain = DeTable::parse(PLAIN_CAMERA).expect("a camera that reads");
            if let Some(camera) = get_mut(doc, &path[..1]) {
                *camera = DeValue::Table(plain.into_inner());
            }
        }
        "materials" if path.len() > 1 => {
            let Some(DeValue::Table(materials)) = get_mut(doc, &path[..1]) else {
                return false;
            };
            let Step::Key(name) = &path[1] else {
                return false;
            };
            // A fault of the name itself (`[materials.""]`) is not mended by emptying.
            let of_name =
                (materials.iter()).any(|(k, _)| k.get_ref() == name && holds(k.span(), at));
            if of_name {
                materials.remove(name.as_str());
            } else if let Some(material) = materials.get_mut(name.as_str()) {
                *material.get_mut() = DeValue::Table(DeTable::new());
            }
        }
        _ => {
            doc.remove(key.as_str());
        }
    }
    true
}

fn get_mut<'d, 'i>(doc: &'d mut DeTable<'i>, path: &[Step]) -> Option<&'d mut DeValue<'i>> {
    let (Step::Key(first), rest) = path.split_first()? else {
        return None;
    };
    let mut value = doc.get_mut(first.as_str())?.get_mut();
    for step in rest {
        value = match (step, value) {
            (Step::Key(k), DeValue::Table(t)) => t.get_mut(k.as_str())?.get_mut(),
            (Step::Index(i), DeValue::Array(list)) => list.as_mut().get_mut(*i)?.get_mut(),
            _ => return None,
        };
    }
    Some(value)
}

#[cfg(test)]
mod tests {
    use crate::scene::{Scene, SceneError};

    const CAMERA: &str = "[camera]\neye = [0, 1, 6]\nlook_at = [0, 0, 0]\n";

    /// The lines and messages of the faults of `text`.
    fn faults(text: &str) -> Vec<(usize, String)> {
        match Scene::parse("hw.toml", text) {
            Err(e) => (e.places().iter())
                .map(|at| (at.line, at.message.clone()))
                .collect(),
            Ok(_) => Vec::new(),
        }
    }

    #[test]
    fn every_table_with_a_fault_is_said_in_the_order_of_the_text() {
        let text = "[camera]\neye = [0, 1, 6]\nlook_at = [0, 0, 0]\nfov = \"wide\"\n\
            [[lights]]\nposition = [0, 5, 5]\nintensity = -1\n\
            [materials.red]\ncolor = [1, 0, 0]\nshine = 20\n\
            [[spheres]]\ncenter = [0, 0, 0]\nradius = -1\nmaterial = \"red\"\n\
            [[spheres]]\ncenter = [1, 0]\nradius = 1\n\
            [[spheres]]\nradius = 0.5\ncolour = [1, 1, 1]\nmaterial = \"red\"\n";
        let lines: Vec<usize> = faults(text).into_iter().map(|(line, _)| line).collect();
        // The material with a fault still names a material: no fault of the sphere's
        // `material = "red"`; the last sphere's missing centre is hidden by its unknown
        // `colour`.
        assert_eq!(lines, [4, 7, 10, 13, 16, 20]);
        let error = Scene::parse("hw.toml", text).unwrap_err();
        assert!(matches!(error, SceneError::Several { more: false, .. }));
        assert!(
            error.to_string().ends_with(
                "\n\n6 errors; fixing them may show more: a table with an error is not read further"
            ),
            "{error}"
        );
        assert_eq!(
            error.brief(),
            "hw.toml:4:7: expected a number, found the text \"wide\" (and 5 more)"
        );
    }

    #[test]
    fn one_fault_is_an_invalid_value_as_before() {
        let text = format!("{CAMERA}[[spheres]]\ncenter = [0, 0, 0]\nradius = -1\n");
        let error = Scene::parse("hw.toml", &text).unwrap_err();
        assert!(
            matches!(error, SceneError::Invalid(ref at) if at.line == 6),
            "{error}"
        );
    }

    #[test]
    fn a_fault_of_a_materials_name_does_not_hide_the_faults_after_it() {
        let text = format!(
            "{CAMERA}[materials.\"\"]\ndiffuse = 1\n[[spheres]]\ncenter = [0, 0, 0]\nradius = -1\n"
        );
        let lines: Vec<usize> = faults(&text).into_iter().map(|(line, _)| line).collect();
        assert_eq!(lines, [4, 8]);
    }

    #[test]
    fn a_syntax_fault_is_said_alone() {
        let text = format!("{CAMERA}[[spheres]]\ncenter = [0, 0, \nradius = -1\n[[lights\n");
        assert_eq!(faults(&text).len(), 1, "{:?}", faults(&text));
    }

    #[test]
    fn a_fault_of_the_whole_file_ends_the_search() {
        // No camera: said once, whatever else is wrong after it.
        let text = "[[spheres]]\ncenter = [0, 0, 0]\nradius = -1\n[render]\nmax_depth = -2\n";
        let said = faults(text);
        assert!(said.len() <= 3, "{said:?}");
        let missing = said.iter().filter(|(_, m)| m.contains("camera")).count();
        assert_eq!(missing, 1, "{said:?}");
        // A broken camera is replaced by one that reads: no "missing camera" after it.
        let text = "[camera]\neye = 5\n[render]\nmax_depth = -2\n";
        let said = faults(text);
        assert_eq!(
            said.iter().map(|(l, _)| *l).collect::<Vec<_>>(),
            [2, 4],
            "{said:?}"
        );
    }

    #[test]
    fn at_most_max_faults_are_said_the_first_of_the_file_and_more_said_to_be() {
        let sphere = "[[spheres]]\ncenter = [0, 0, 0]\nradius = -1\n";
        let text = format!("{CAMERA}{}", sphere.repeat(25));
        let said = faults(&text);
        assert_eq!(said.len(), super::MAX_FAULTS);
        let lines: Vec<usize> = said.iter().map(|(line, _)| *line).collect();
        assert_eq!(lines, (0..10).map(|i| 6 + 3 * i).collect::<Vec<_>>());
        let error = Scene::parse("hw.toml", &text).unwrap_err();
        assert!(
            error
                .to_string()
                .ends_with("\n\nthe first 10 errors; there are more, said once these are fixed"),
            "{error}"
        );
        // Exactly ten: no more said.
        let text = format!("{CAMERA}{}", sphere.repeat(10));
        let error = Scene::parse("hw.toml", &text).unwrap_err();
        assert!(
            matches!(error, SceneError::Several { more: false, .. }),
            "{error}"
        );
    }

    #[test]
    fn the_first_fault_of_a_table_is_the_first_written() {
        // Read in the order of the file, not of the keys' names: radius before center.
        let text = format!("{CAMERA}[[spheres]]\nradius = -1\ncenter = [1, 2]\n");
        assert_eq!(faults(&text)[0].0, 5);
        let text = format!("{CAMERA}[render]\nshadows = \"soft\"\nmax_depth = 0\n");
        assert_eq!(faults(&text)[0].0, 5);
    }
}
