use super::parse::{Value, document, document_halved_from};
use crate::scene::read::read_and_build;
use crate::scene::reuse::Outside;
use crate::scene::spec::SceneFile;
use serde::de::{Deserialize, Deserializer, MapAccess, SeqAccess, Visitor};
use std::collections::BTreeMap;
use std::fmt;
use std::ops::Range;
use std::path::Path;
use toml::Spanned;

/// Any TOML value with the span of every value inside it (`Spanned` compares its values
/// only), to hold the two readers' spans against each other.
#[derive(Debug, PartialEq)]
enum Any {
    Scalar(String),
    List(Vec<(Range<usize>, Any)>),
    Table(BTreeMap<String, (Range<usize>, Any)>),
}

impl<'de> Deserialize<'de> for Any {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Any, D::Error> {
        d.deserialize_any(AnyVisitor)
    }
}

struct AnyVisitor;

fn spanned(value: Spanned<Any>) -> (Range<usize>, Any) {
    (value.span(), value.into_inner())
}

impl<'de> Visitor<'de> for AnyVisitor {
    type Value = Any;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("any value")
    }

    fn visit_bool<E>(self, v: bool) -> Result<Any, E> {
        Ok(Any::Scalar(format!("boolean {v}")))
    }

    fn visit_i64<E>(self, v: i64) -> Result<Any, E> {
        Ok(Any::Scalar(format!("integer {v}")))
    }

    fn visit_f64<E>(self, v: f64) -> Result<Any, E> {
        Ok(Any::Scalar(format!("float {v} ({:#x})", v.to_bits())))
    }

    fn visit_str<E>(self, v: &str) -> Result<Any, E> {
        Ok(Any::Scalar(format!("string {v:?}")))
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Any, A::Error> {
        let mut items = Vec::new();
        while let Some(item) = seq.next_element()? {
            items.push(spanned(item));
        }
        Ok(Any::List(items))
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Any, A::Error> {
        let mut entries = BTreeMap::new();
        while let Some((key, value)) = map.next_entry::<String, Spanned<Any>>()? {
            entries.insert(key, spanned(value));
        }
        Ok(Any::Table(entries))
    }
}

/// When the plain reader reads `text`, it reads what the toml crate does, with the same
/// spans; returns whether it did.
fn same_values(text: &str) -> bool {
    // Read in halves wherever an array may be, it is read the same.
    assert_eq!(document_halved_from(text, 16), document(text), "{text}");
    let Some(plain) = super::read::<Any>(text) else {
        return false;
    };
    let full = toml::from_str::<Any>(text);
    assert_eq!(full.as_ref().ok(), Some(&plain), "{text}");
    true
}

/// The value of `x` in a one-line document, or None where the plain reader gives up.
fn value(text: &str) -> Option<Value<'_>> {
    let mut root = document(text)?;
    assert_eq!(root.len(), 1, "{text}");
    Some(root.pop().unwrap().1.value)
}

#[test]
fn numbers_are_read_as_toml_reads_them() {
    for (text, expected) in [
        ("x = 0", Value::Int(0)),
        ("x = -0", Value::Int(0)),
        ("x = +17", Value::Int(17)),
        ("x = -9223372036854775808", Value::Int(i64::MIN)),
        ("x = 1.5", Value::Float(1.5)),
        ("x = -0.0", Value::Float(-0.0)),
        ("x = 1e3", Value::Float(1000.0)),
        ("x = 2.5E-3", Value::Float(0.0025)),
        ("x = 1e+05", Value::Float(1e5)),
        (
            "x = 0.1000000000000000055511151231257827",
            Value::Float(0.1),
        ),
        ("x = true", Value::Bool(true)),
        ("x = false # no", Value::Bool(false)),
    ] {
        assert_eq!(value(text), Some(expected), "{text}");
        // The same as the toml crate, to the bit.
        let full: toml::Table = toml::from_str(text).unwrap();
        match (value(text).unwrap(), &full["x"]) {
            (Value::Float(a), toml::Value::Float(b)) => assert_eq!(a.to_bits(), b.to_bits()),
            (Value::Int(a), toml::Value::Integer(b)) => assert_eq!(a, *b),
            (Value::Bool(a), toml::Value::Boolean(b)) => assert_eq!(a, *b),
            (a, b) => panic!("{text}: {a:?} against {b:?}"),
        }
    }
}

#[test]
fn anything_but_plain_toml_is_left_to_the_full_reader() {
    let keys = |n: usize| (0..n).map(|i| format!("k{i} = {i}\n")).collect::<String>();
    assert_eq!(document(&keys(64)).map(|root| root.len()), Some(64));
    for text in [
        // Numbers TOML writes otherwise, and faults.
        "x = 1_000",
        "x = 0x10",
        "x = inf",
        "x = nan",
        "x = 1979-05-27",
        "x = 07",
        "x = 1.",
        "x = .5",
        "x = 1e",
        "x = 9223372036854775808",
        "x = 1e999",
        "x = --1",
        "x = +",
        "x = 00.5",
        "x = 1.5e",
        "x = 1e+",
        "x = 1e5.5",
        "x = 1.2.3",
        // Strings with escapes, multi-line or unclosed ones, control characters.
        "x = \"a\\nb\"",
        "x = \"\"\"a\"\"\"",
        "x = '''a'''",
        "x = \"open",
        "x = \"a\u{1}b\"",
        // Keys that are quoted or dotted, given twice; a value with no key or no end.
        "\"x\" = 1",
        "x.y = 1",
        "x = 1\nx = 2",
        "= 1",
        "x = 1 2",
        "x =",
        // Inline tables over lines, with a trailing comma, or a key twice.
        "x = {a = 1,\nb = 2}",
        "x = {a = 1,}",
        "x = {a = 1, a = 2}",
        // Arrays without a separator or with an empty slot.
        "x = [1 2]",
        "x = [1,,2]",
        "x = [,]",
        // Tables defined twice, or extended in ways TOML allows but the subset does not.
        "[a]\n[a]",
        "[a.b]\n[a]",
        "[[a]]\n[a.b]",
        "a = {}\n[a.b]",
        "a = []\n[[a]]",
        "[a]\n[[a]]",
        "[a\n",
        "[]",
        // A lone carriage return, a control character in a comment, a byte order mark.
        "x = 1\r",
        "# a\u{7f}",
        "\u{feff}x = 1",
        // A header of more keys than any scene's.
        "[a.a.a.a.a.a.a.a.a]",
        // More keys in a table than any scene's (64 are read, below).
        &keys(65),
        // Nesting deeper than any scene's (eight levels are read, below).
        "x = [[[[[[[[[1]]]]]]]]]",
        "x = [[[[[[[[{a = 1}]]]]]]]]",
    ] {
        assert!(document(text).is_none(), "read as plain: {text:?}");
    }
}

#[test]
fn values_nest_eight_deep() {
    let mut value = value("x = [[[[[[{a = [1]}]]]]]]").unwrap();
    for _ in 0..6 {
        let Value::Array { mut items, .. } = value else {
            panic!("an array")
        };
        value = items.pop().unwrap().value;
    }
    let Value::Table { mut entries, .. } = value else {
        panic!("a table")
    };
    let Value::Array { items, .. } = entries.pop().unwrap().1.value else {
        panic!("an array")
    };
    assert_eq!(items[0].value, Value::Int(1));
}

#[test]
fn tables_past_the_scene_limit_are_left_to_the_full_reader() {
    use crate::scene::MAX_TABLES;
    // Headers and inline tables count alike: the scan before the full reader (which
    // locates the table past the limit) counts both.
    let pair = "[[spheres]]\nmaterial = {}\n";
    let at_limit = pair.repeat(MAX_TABLES / 2);
    assert!(document(&at_limit).is_some());
    assert!(document(&format!("{at_limit}[[spheres]]\n")).is_none());
    assert!(document(&format!("{at_limit}x = [{{}}]\n")).is_none());
}

#[test]
fn tables_nest_as_their_headers_say() {
    let text = "top = 1\n[a.b]\nc = 'd'\n[[e]]\nf = [1, 2,]\n[[e]]\n[a.g]\n";
    let root = document(text).unwrap();
    let keys: Vec<&str> = root.iter().map(|(k, _)| *k).collect();
    assert_eq!(keys, ["top", "a", "e"]);
    let Value::Table { entries, .. } = &root[1].1.value else {
        panic!("a is a table")
    };
    let keys: Vec<&str> = entries.iter().map(|(k, _)| *k).collect();
    assert_eq!(keys, ["b", "g"]);
    let Value::Array {
        items,
        tables: true,
    } = &root[2].1.value
    else {
        panic!("e is an array of tables")
    };
    assert_eq!(items.len(), 2);
    // A header table is spanned by its header, as the toml crate spans it (the
    // readers' spans are compared in `same_values`).
    assert_eq!(&text[items[1].bytes()], "[[e]]");
    // An implicit table is spanned by its key, in the first header that names it.
    assert_eq!(root[1].1.span, 9..10);
    assert_eq!(&text[entries[0].1.bytes()], "[a.b]");
    let Value::Table { entries, .. } = &entries[0].1.value else {
        panic!("b is a table")
    };
    assert_eq!(entries[0].1.value, Value::Str("d"));
    assert_eq!(&text[entries[0].1.bytes()], "'d'");
}

/// Every scene of the project, as text.
fn scenes() -> Vec<(String, String)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut out = Vec::new();
    for dir in ["lessons", "tests/scenes", "benches/scenes"] {
        for entry in std::fs::read_dir(root.join(dir)).unwrap() {
            let path = entry.unwrap().path();
            if path.extension().is_some_and(|e| e == "toml") {
                let text = std::fs::read_to_string(&path).unwrap();
                // A lesson's text is in multi-line strings, which are not plain TOML:
                // its scene without the lesson is.
                if let Some(at) = text.find("\n[lesson]") {
                    out.push((
                        format!("{} without its lesson", path.display()),
                        text[..at].into(),
                    ));
                }
                out.push((path.display().to_string(), text));
            }
        }
    }
    out
}

/// What each reader makes of `text`: the full reader's scene or error, and the plain
/// reader's (None where it gives the text to the full reader).
fn both(name: &str, text: &str) -> (String, Option<String>) {
    let full = format!(
        "{:?}",
        read_and_build(name, text, Outside::default(), false)
    );
    let plain = super::read::<SceneFile>(text)
        .is_some()
        .then(|| format!("{:?}", read_and_build(name, text, Outside::default(), true)));
    (full, plain)
}

#[test]
fn the_plain_reader_makes_the_scenes_the_full_one_makes() {
    let mut plain = 0;
    for (name, text) in scenes() {
        let (full, fast) = both(&name, &text);
        if let Some(fast) = fast {
            assert_eq!(fast, full, "{name}");
            assert!(same_values(&text), "{name}");
            plain += 1;
        }
    }
    // Every scene is plain but for the lessons' text.
    assert!(plain >= 24, "only {plain} scenes read as plain");
}

#[test]
fn faults_found_after_reading_are_located_the_same() {
    let base = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/benches/scenes/classic.toml"
    ))
    .unwrap();
    for (old, new) in [
        ("material = \"glass\"", "material = \"gl4ss\""),
        (
            "width = 1920\nheight = 1080",
            "width = 16000\nheight = 16000",
        ),
        ("look_at = [0, 0, -1]", "look_at = [0, 0, 0]"),
        ("edge_v = [0, 0, -20]", "edge_v = [40, 0, 0]"),
        (
            "[[lights]]\nposition = [-20, 20, 20]",
            "[[lights]]\nposition = [-20, 20, 20]\nshape = \"rect\"",
        ),
    ] {
        assert!(base.contains(old), "{old}");
        let text = base.replacen(old, new, 1);
        let (full, plain) = both("classic.toml", &text);
        assert!(full.starts_with("Err("), "{new}: {full}");
        assert_eq!(plain.as_deref(), Some(full.as_str()), "{new}");
    }
}

/// A small generator of pseudo-random numbers, so that the test is the same every run.
fn next(state: &mut u64) -> u64 {
    *state ^= *state << 13;
    *state ^= *state >> 7;
    *state ^= *state << 17;
    *state
}

#[test]
fn a_mangled_scene_is_read_the_same_or_left_to_the_full_reader() {
    let base = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/benches/scenes/classic.toml"
    ))
    .unwrap();
    let pieces = [
        "", " ", "\n", "\r\n", "#", "\"", "'", "[", "]", "{", "}", ",", "=", ".", "-", "+", "e",
        "0", "1", "_", "x", "\\", "\t", "é", "[[", "]]",
    ];
    let (mut state, mut plain, mut read_as_values) = (0x2545_f491_4f6c_dd1d_u64, 0, 0);
    for _ in 0..10_000 {
        let mut text = base.clone();
        for _ in 0..1 + next(&mut state) % 3 {
            let mut at = (next(&mut state) % text.len() as u64) as usize;
            while !text.is_char_boundary(at) {
                at -= 1;
            }
            let cut = (next(&mut state) % 3) as usize;
            let end = (at..=text.len().min(at + cut))
                .rev()
                .find(|&e| text.is_char_boundary(e))
                .unwrap();
            let piece = pieces[(next(&mut state) % pieces.len() as u64) as usize];
            text.replace_range(at..end, piece);
        }
        // The values and spans first: a scene's unknown keys would hide a difference.
        read_as_values += usize::from(same_values(&text));
        let (full, fast) = both("mangled.toml", &text);
        if let Some(fast) = fast {
            assert_eq!(fast, full, "{text}");
            plain += 1;
        }
    }
    // Many small changes leave plain TOML, which both must read alike.
    assert!(plain > 1000, "only {plain} mangled scenes read as plain");
    assert!(read_as_values > plain, "{read_as_values} of {plain}");
}

#[test]
fn a_generated_list_of_spheres_is_read_the_same() {
    // The form scripts/gen-spheres.py writes: one array of one-line inline tables.
    let mut text = String::from("spheres = [\n");
    let mut state = 0x9e37_79b9_7f4a_7c15_u64;
    for i in 0..500 {
        let mut coordinate = || (next(&mut state) % 20_000) as f64 / 1000.0 - 10.0;
        let (x, z) = (coordinate(), coordinate());
        let material = ["mirror", "matte"][i % 2];
        text += &format!("{{center=[{x:.4},0.2,{z:.4}],radius=0.2,material=\"{material}\"}},\n");
    }
    text += "]\n[camera]\neye = [0, 9, 16]\nlook_at = [0, 0, 0]\n";
    text += "[materials.mirror]\nreflection = 0.9\n[materials.matte]\ndiffuse = 0.8\n";
    let (full, plain) = both("spheres.toml", &text);
    assert!(full.contains("Sphere { center: DVec3("), "{full}");
    assert_eq!(plain.as_deref(), Some(full.as_str()));
}
