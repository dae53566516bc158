use super::*;

const TEXT: &str = "# The scene.\n[render]\nmax_depth = 3 # deep enough\n\n[materials.glass]\nior = 1.5\n\n[[spheres]]\nname = \"ball\"\nradius = 1 # the big one\n\n[[spheres]]\nradius = 2\n\n[lesson]\ntitle = \"x\"\n";

fn doc() -> SceneDocument {
    SceneDocument::parse(TEXT).unwrap()
}

#[test]
fn a_set_value_changes_only_itself() {
    let mut d = doc();
    d.set("spheres.0.radius", "0.5").unwrap();
    d.set("render.max_depth", "5").unwrap();
    d.set("render.shadows", "opaque").unwrap();
    let text = d.text();
    assert!(text.contains("radius = 0.5 # the big one\n"), "{text}");
    assert!(text.contains("max_depth = 5 # deep enough\n"), "{text}");
    assert!(text.contains("shadows = \"opaque\"\n"), "{text}");
    assert!(text.starts_with("# The scene.\n[render]\n"), "{text}");
    assert_eq!(d.get("spheres.1.radius").as_deref(), Some("2"));
    assert_eq!(d.get("materials.glass.ior").as_deref(), Some("1.5"));
    // A table that is missing is made.
    d.set("camera.fov", "45").unwrap();
    assert!(d.text().contains("[camera]\nfov = 45\n"), "{}", d.text());
}

#[test]
fn bad_keys_are_refused_with_the_reason() {
    let mut d = doc();
    let err = d.set("spheres.7.radius", "1").unwrap_err();
    assert_eq!(err, "index 7 is past the end: the array has 2 entries");
    let err = d.set("spheres.x.radius", "1").unwrap_err();
    assert!(err.contains("expected an index from 0 to 1"), "{err}");
    let err = d.set("render.max_depth.x", "1").unwrap_err();
    assert!(
        err.contains("\"x\" is inside a value that is not a table"),
        "{err}"
    );
    assert!(d.set("render..x", "1").is_err());
    // An entry of a list in a list is reached; an entry of a list the scene does
    // not have is not.
    let mut nested =
        SceneDocument::parse("[materials.floor]\ncolors = [[0.9, 0.9], [0.4, 0.4]]\n").unwrap();
    nested.set("materials.floor.colors.1.0", "0.5").unwrap();
    assert!(
        nested.text().contains("[[0.9, 0.9], [0.5, 0.4]]"),
        "{}",
        nested.text()
    );
    assert_eq!(
        d.set("discs.0.radius", "0.5").unwrap_err(),
        "the scene has no discs: discs.0 would be an entry of a list of [[discs]] tables, which it does not have"
    );
    // A table holds keys: a value in its place would drop it from the file.
    assert_eq!(
        d.set("spheres.0", "5").unwrap_err(),
        "spheres.0 is a table, not a value: set one of its keys, such as spheres.0.name"
    );
    assert_eq!(
        d.set("spheres", "{ radius = 1 }").unwrap_err(),
        "spheres is a list of tables, not a value: set a key of one of its entries, such as spheres.0.name"
    );
    assert!(
        d.set("render", "5")
            .unwrap_err()
            .starts_with("render is a table")
    );
    assert_eq!(d.text(), TEXT, "a refused setting changes nothing");
}

#[test]
fn entries_are_added_after_their_kind_and_removed_by_name() {
    let mut d = doc();
    let key = d
        .add(
            "sphere",
            &[
                ("radius".into(), "0.25".into()),
                ("material".into(), "glass".into()),
            ],
        )
        .unwrap();
    assert_eq!(key, "spheres.2");
    let text = d.text();
    let added = text.find("radius = 0.25").unwrap();
    assert!(
        added < text.find("[lesson]").unwrap(),
        "after the spheres: {text}"
    );
    assert_eq!(d.get("spheres.2.material").as_deref(), Some("\"glass\""));
    assert_eq!(d.find("sphere#2").as_deref(), Some("spheres.1"));
    assert_eq!(d.find("ball").as_deref(), Some("spheres.0"));
    assert_eq!(
        d.add_material("mirror", &[("reflection".into(), "0.9".into())])
            .unwrap(),
        "materials.mirror"
    );
    assert!(
        d.add_material("glass", &[])
            .unwrap_err()
            .contains("already")
    );
    assert_eq!(
        d.names(),
        ["ball", "sphere#2", "sphere#3", "glass", "mirror"]
    );
    assert_eq!(d.remove("ball").unwrap(), "spheres.0");
    // A material in use stays until nothing uses it.
    assert_eq!(
        d.remove("glass").unwrap_err(),
        "material glass is used by sphere#2: give them another material first"
    );
    assert_eq!(d.remove("sphere#2").unwrap(), "spheres.1");
    assert_eq!(d.remove("glass").unwrap(), "materials.glass");
    assert!(
        d.remove("nothing")
            .unwrap_err()
            .contains("no object, light or material")
    );
    assert_eq!(d.names(), ["sphere#1", "mirror"]);
    assert!(
        d.add("cube", &[])
            .unwrap_err()
            .contains("expected one of sphere, disc")
    );
}

#[test]
fn keys_list_every_value() {
    let keys = doc().keys();
    assert_eq!(
        keys,
        [
            "render.max_depth",
            "materials.glass.ior",
            "spheres.0.name",
            "spheres.0.radius",
            "spheres.1.radius",
            "lesson.title"
        ]
    );
}

#[test]
fn an_entry_of_a_list_is_found_by_its_name_too() {
    let mut d = doc();
    d.set("spheres.ball.radius", "3").unwrap();
    assert_eq!(d.get("spheres.0.radius").as_deref(), Some("3"));
    assert_eq!(d.get("spheres.ball.radius").as_deref(), Some("3"));
    assert_eq!(
        d.set("spheres.bal.radius", "3").unwrap_err(),
        "expected an index from 0 to 1 into the array, or the name of one of them (ball), found \"bal\""
    );
    // The second sphere has no name: it keeps its index.
    assert_eq!(d.named_key("spheres.0.radius"), "spheres.ball.radius");
    assert_eq!(d.named_key("spheres.1.radius"), "spheres.1.radius");
    assert_eq!(d.named_key("render.max_depth"), "render.max_depth");
    // Two entries of one name: by index only.
    let mut twice =
        SceneDocument::parse("[[spheres]]\nname = \"a\"\n[[spheres]]\nname = \"a\"\n").unwrap();
    assert_eq!(twice.named_key("spheres.1.radius"), "spheres.1.radius");
    assert!(
        twice
            .set("spheres.a.radius", "1")
            .unwrap_err()
            .contains("entries 0 and 1 are both named \"a\"")
    );
    // A mistyped material is not made.
    assert_eq!(
        d.set("materials.glas.ior", "1.3").unwrap_err(),
        "the scene has no material named \"glas\": its materials are glass"
    );
}

#[test]
fn the_changes_of_a_file_read_again_are_its_values_that_differ() {
    let before = doc();
    let after = SceneDocument::parse(
        &TEXT
            .replace("radius = 1 #", "radius = 1.5 #")
            .replace("[materials.glass]\nior = 1.5\n", "")
            .replace("max_depth = 3", "max_depth = 3\ngamma = 2.2"),
    )
    .unwrap();
    let value = |key: &str, was: Option<&str>, now: Option<&str>| Change::Value {
        key: key.into(),
        was: was.map(String::from),
        now: now.map(String::from),
    };
    assert_eq!(
        before.changes(&after),
        [
            value("render.gamma", None, Some("2.2")),
            value("spheres.ball.radius", Some("1"), Some("1.5")),
            value("materials.glass.ior", Some("1.5"), None),
        ]
    );
    assert!(before.changes(&doc()).is_empty());
    // A named sphere put first is one entry added, the others unchanged.
    let first = TEXT.replace(
        "[[spheres]]\nname = \"ball\"",
        "[[spheres]]\nname = \"new\"\nradius = 3\n\n[[spheres]]\nname = \"ball\"",
    );
    let first = SceneDocument::parse(&first).unwrap();
    let entry = |key: &str, added| Change::Entry {
        key: key.into(),
        added,
    };
    // The sphere of no name, second before and third now, is known by its place only.
    assert_eq!(
        before.changes(&first),
        [
            entry("spheres.new", true),
            entry("spheres.2", true),
            entry("spheres.1", false)
        ]
    );
    assert!(
        first
            .changes(&before)
            .contains(&entry("spheres.new", false))
    );
}
