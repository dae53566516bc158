//! Embeds every lesson file of `lessons/` in the library, so that an installed raytree
//! (and a teacher's crate that depends on it) has the course wherever it runs.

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
        "/// Every lesson, in file-name order (which is the order of their numbers).\npub static LESSONS: &[LessonFile] = &[\n",
    );
    for path in &files {
        println!("cargo::rerun-if-changed={}", path.display());
        let name = path
            .file_name()
            .and_then(|n| n.to_str())
            .expect("lesson file names are UTF-8");
        // The number in the name is the lesson's number: a file without one would
        // silently drop out of the course.
        let number = name
            .split_once('-')
            .filter(|(n, _)| n.len() == 2 && n.bytes().all(|b| b.is_ascii_digit()))
            .and_then(|(n, _)| n.parse::<u32>().ok())
            .unwrap_or_else(|| {
                panic!(
                    "lessons/{name}: a lesson file is named NN-slug.toml, NN its two-digit number"
                )
            });
        writeln!(
            code,
            "    LessonFile {{ number: {number}, file_name: {name:?}, text: include_str!({:?}) }},",
            path.display().to_string()
        )
        .expect("writing to a String");
    }
    code.push_str("];\n");
    let out = Path::new(&std::env::var("OUT_DIR").expect("cargo sets it")).join("lessons.rs");
    std::fs::write(out, code).expect("OUT_DIR is writable");
}
