//! Embeds every lesson file of `lessons/` in the binary, so that an installed raytree
//! has its course wherever it runs.

use std::fmt::Write;
use std::path::Path;

fn main() {
    println!("cargo::rerun-if-changed=lessons");
    let dir =
        Path::new(&std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets it")).join("lessons");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .expect("the lessons folder exists")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    let mut code = String::from(
        "/// (file name, text) of every lesson, in file-name order.\npub static EMBEDDED: &[(&str, &str)] = &[\n",
    );
    for path in &files {
        println!("cargo::rerun-if-changed={}", path.display());
        let name = path
            .file_name()
            .and_then(|n| n.to_str())
            .expect("lesson file names are UTF-8");
        // The number in the name is the lesson's number: a file without one would
        // silently drop out of the course.
        let numbered = name
            .split_once('-')
            .is_some_and(|(n, _)| n.len() == 2 && n.bytes().all(|b| b.is_ascii_digit()));
        assert!(
            numbered,
            "lessons/{name}: a lesson file is named NN-slug.toml, NN its two-digit number"
        );
        writeln!(
            code,
            "    ({name:?}, include_str!({:?})),",
            path.display().to_string()
        )
        .expect("writing to a String");
    }
    code.push_str("];\n");
    let out = Path::new(&std::env::var("OUT_DIR").expect("cargo sets it")).join("lessons.rs");
    std::fs::write(out, code).expect("OUT_DIR is writable");
}
