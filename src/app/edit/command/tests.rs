use super::*;

const TEXT: &str = "[render]\nmax_depth = 3\n[materials.glass]\nior = 1.5\n[[spheres]]\nname = \"ball\"\nradius = 1\nmaterial = \"glass\"\n";

#[test]
fn lines_become_commands() {
    assert_eq!(
        Command::parse("set materials.glass.ior 1.3").unwrap(),
        Command::Edit(Edit::Set {
            key: "materials.glass.ior".into(),
            value: "1.3".into()
        })
    );
    assert_eq!(
        Command::parse("add sphere small center=[0, 1, 0] radius=0.5").unwrap(),
        Command::Edit(Edit::Add {
            kind: "sphere".into(),
            name: Some("small".into()),
            fields: vec![
                ("center".into(), "[0, 1, 0]".into()),
                ("radius".into(), "0.5".into())
            ],
        })
    );
    assert_eq!(
        Command::parse("w out.toml").unwrap(),
        Command::Write {
            path: Some("out.toml".into()),
            force: false
        }
    );
    assert_eq!(Command::parse("q!").unwrap(), Command::Quit { force: true });
    // KEY=VALUE, as --set writes it, is KEY VALUE.
    for line in [
        "set spheres.0.center=[0, 1, 0]",
        "set spheres.0.center= [0, 1, 0]",
        "set spheres.0.center [0, 1, 0]",
        "set spheres.0.center = [0, 1, 0]",
    ] {
        assert_eq!(
            Command::parse(line).unwrap(),
            Command::Edit(Edit::Set {
                key: "spheres.0.center".into(),
                value: "[0, 1, 0]".into()
            }),
            "{line}"
        );
    }
    assert_eq!(
        Command::parse("set radius").unwrap_err(),
        "set: expected a value for radius: set radius VALUE (or radius=VALUE)"
    );
    assert!(Command::parse("set radius=").is_err());
    assert!(
        Command::parse("add sphere small radius")
            .unwrap_err()
            .contains("expected KEY=VALUE")
    );
    assert!(
        Command::parse("fly")
            .unwrap_err()
            .contains("the commands are set, add")
    );
    assert!(Command::parse("undo now").is_err());
}

#[test]
fn the_last_word_completes() {
    let doc = SceneDocument::parse(TEXT).unwrap();
    assert_eq!(complete("re", &doc), ["redo", "remove", "reset"]);
    assert_eq!(
        complete("set sph", &doc),
        [
            "set spheres.0.material",
            "set spheres.0.name",
            "set spheres.0.radius"
        ]
    );
    assert!(complete("set render.", &doc).contains(&"set render.shadows".to_string()));
    assert_eq!(
        complete("set render.shadows o", &doc),
        ["set render.shadows off", "set render.shadows opaque"]
    );
    assert_eq!(
        complete("set spheres.0.material ", &doc),
        ["set spheres.0.material glass"]
    );
    assert_eq!(complete("remove ", &doc), ["remove ball", "remove glass"]);
    assert_eq!(complete("add sphere r", &doc), ["add sphere radius="]);
    assert_eq!(complete("add l", &doc), ["add light"]);
}

#[test]
fn pixel_takes_its_numbers_as_typed() {
    for line in [
        "pixel 250,60",
        "pixel 250, 60",
        "pixel 250 60",
        "p 250,60",
        "pixel (250, 60)",
        "pixel 250 , 60",
    ] {
        assert_eq!(
            Command::parse(line).unwrap(),
            Command::Pixel { x: 250, y: 60 },
            "{line}"
        );
    }
    assert!(
        Command::parse("pixel")
            .unwrap_err()
            .starts_with("pixel: expected X,Y")
    );
}

#[test]
fn a_name_with_spaces_is_removed_as_completion_writes_it() {
    let text = "[camera]\neye = [0, 0, 5]\nlook_at = [0, 0, 0]\n[[triangles]]\nname = \"left end\"\na = [0, 0, 0]\nb = [1, 0, 0]\nc = [0, 1, 0]\n[[triangles]]\nname = \"right end\"\na = [0, 0, 1]\nb = [1, 0, 1]\nc = [0, 1, 1]\n";
    let doc = SceneDocument::parse(text).unwrap();
    assert_eq!(complete("remove l", &doc), ["remove left end"]);
    assert_eq!(complete("rm right e", &doc), ["rm right end"]);
    assert_eq!(
        complete("remove triangles.", &doc),
        ["remove triangles.0", "remove triangles.1"]
    );
    let name = |line: &str| match Command::parse(line) {
        Ok(Command::Edit(Edit::Remove { name })) => name,
        other => panic!("{other:?}"),
    };
    assert_eq!(name("remove left end"), "left end");
    assert_eq!(name("remove \"left end\""), "left end");
    assert!(
        Command::parse("remove")
            .unwrap_err()
            .contains("expected a name")
    );
    // Each names the entry, as does its key.
    let mut doc = doc;
    assert_eq!(doc.find("left end").as_deref(), Some("triangles.0"));
    assert_eq!(doc.find("triangles.1").as_deref(), Some("triangles.1"));
    assert_eq!(doc.find("triangles.2"), None);
    assert_eq!(
        doc.find("triangles.left end").as_deref(),
        Some("triangles.0")
    );
    assert_eq!(doc.remove("triangles.1").as_deref(), Ok("triangles.1"));
    let refused = doc.remove("left  end").unwrap_err();
    assert!(
        refused.ends_with(
            "(name one as the scene does, such as left end, or by its key, such as triangles.0)"
        ),
        "{refused}"
    );
    // A material in use stays, and says who uses it.
    let text = "[camera]\neye = [0, 0, 5]\nlook_at = [0, 0, 0]\n[materials.red]\ndiffuse = 1\n[[spheres]]\nname = \"ball\"\ncenter = [0, 0, 0]\nradius = 1\nmaterial = \"red\"\n[[spheres]]\ncenter = [2, 0, 0]\nradius = 1\nmaterial = \"red\"\n";
    let mut doc = SceneDocument::parse(text).unwrap();
    assert_eq!(
        doc.remove("red").unwrap_err(),
        "material red is used by ball, sphere#2: give them another material first"
    );
    assert_eq!(doc.remove("ball").as_deref(), Ok("spheres.0"));
    assert_eq!(doc.remove("sphere#1").as_deref(), Ok("spheres.0"));
    assert_eq!(doc.remove("red").as_deref(), Ok("materials.red"));
    assert!(
        doc.remove("red")
            .unwrap_err()
            .ends_with("(the scene has none)")
    );
    // A name given twice is removed by its key.
    let twice = "[camera]\neye = [0, 0, 5]\nlook_at = [0, 0, 0]\n[[spheres]]\nname = \"ball\"\nradius = 1\n[[lights]]\nposition = [0, 5, 0]\n[[spheres]]\nname = \"ball\"\nradius = 2\n";
    let mut doc = SceneDocument::parse(twice).unwrap();
    assert_eq!(
        doc.remove("ball").unwrap_err(),
        "2 of the scene's entries are named ball: remove one by its key (spheres.0, spheres.1)"
    );
    assert_eq!(doc.remove("spheres.1").as_deref(), Ok("spheres.1"));
    assert_eq!(doc.remove("ball").as_deref(), Ok("spheres.0"));
}
