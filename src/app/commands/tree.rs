//! `raytree tree`: one pixel's ray tree as text, JSON, Graphviz or SVG.

use super::{
    CommandError, SceneArgs, SettingsArgs, SizeArgs, checked_sample, parse_pixel, pixel_samples,
    print,
};
use crate::app::faces::{FaceHit, faces_hit, faces_missed};
use crate::app::svg::tree_svg;
use crate::scene::Scene;
use crate::tree::{RayTree, to_dot, to_text};
use serde::Serialize;
use serde_json::ser::{Formatter, PrettyFormatter};
use std::collections::BTreeSet;
use std::io;
use std::path::Path;

/// Print one pixel's binary ray tree.
#[derive(clap::Args, Debug)]
pub struct Tree {
    #[command(flatten)]
    scene: SceneArgs,
    /// The pixel, in full-resolution image coordinates (0,0 is the top left).
    #[arg(long, value_name = "X,Y", value_parser = parse_pixel, allow_hyphen_values = true)]
    pixel: (u32, u32),
    /// How to write the tree.
    #[arg(long, value_enum, default_value_t = TreeFormat::Text)]
    format: TreeFormat,
    /// The same as --format json.
    #[arg(long, conflicts_with = "format")]
    json: bool,
    /// With anti-aliasing, only the tree of this primary ray of the pixel (0 first);
    /// without it, text and JSON give every ray's tree, Graphviz and SVG the first's.
    #[arg(long, value_name = "K")]
    sample: Option<usize>,
    #[command(flatten)]
    size: SizeArgs,
    #[command(flatten)]
    settings: SettingsArgs,
}

/// The forms of a tree `raytree tree` writes.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum TreeFormat {
    /// Indented text with every number and formula.
    Text,
    /// Every field at full precision (docs/tree-json.md).
    Json,
    /// A Graphviz graph like the paper's Figure 7.
    Dot,
    /// The tree drawn as an SVG figure.
    Svg,
}

impl Tree {
    /// Run the command.
    pub fn run(self) -> Result<(), CommandError> {
        let source = self.scene.source();
        let scene = self.size.load(&source, self.settings.settings())?;
        let pixel = pixel_samples(&scene, self.pixel)?;
        let mut trees: Vec<RayTree> = pixel.samples.into_iter().map(|r| r.tree).collect();
        if let Some(k) = self.sample {
            let k = checked_sample(trees.len(), k, self.pixel)?;
            trees = vec![trees.swap_remove(k)];
        }
        let format = if self.json {
            TreeFormat::Json
        } else {
            self.format
        };
        let text = match (format, trees.as_slice()) {
            (TreeFormat::Text, _) => {
                let texts: Vec<String> = trees.iter().map(to_text).collect();
                texts.join("\n") + &faces_text(&scene, &source.folder(), &trees)
            }
            (TreeFormat::Json, _) => {
                let met = faces_hit(&scene, &source.folder(), &trees);
                let missed = faces_missed(&scene, &source.folder(), &trees);
                let with_faces: Vec<TreeWithFaces> = trees
                    .iter()
                    .map(|tree| TreeWithFaces::of(tree, &met, &missed))
                    .collect();
                let json = match with_faces.as_slice() {
                    [tree] => to_json(tree)?,
                    all => to_json(&all)?,
                };
                json + "\n"
            }
            (TreeFormat::Dot, [first, ..]) => to_dot(first),
            (TreeFormat::Svg, [first, ..]) => tree_svg(first),
            (_, []) => unreachable!("a pixel has at least one primary ray"),
        };
        print(&text)
    }
}

/// The lines of their OBJ files that the mesh triangles the trees' rays met (hit, or
/// found in a shadow ray's way) come from, under a heading, and those of the triangles
/// tested by rays that met none (the most [`MISSED_SHOWN`]: a hole's neighbours); empty
/// when no ray met or was tested against a mesh.
fn faces_text(scene: &Scene, folder: &Path, trees: &[RayTree]) -> String {
    let lines = |faces: &[FaceHit]| -> Vec<String> {
        faces
            .iter()
            .map(|face| {
                let name = trees[0].part_name(face.object, Some(face.triangle));
                let (Ok(from) | Err(from)) = face.from();
                format!("  {name}: {from}")
            })
            .collect()
    };
    let mut out = String::new();
    let met = faces_hit(scene, folder, trees);
    if !met.is_empty() {
        out += &format!(
            "\nMesh triangles met, from their files:\n{}\n",
            lines(&met).join("\n")
        );
    }
    let missed = faces_missed(scene, folder, trees);
    if !missed.is_empty() {
        let shown = &missed[..missed.len().min(MISSED_SHOWN)];
        let more = match missed.len() - shown.len() {
            0 => String::new(),
            n => format!("\n  … and {n} more (--format json lists them all)"),
        };
        out += &format!(
            "\nMesh triangles tested and missed by rays that hit none (through a hole or a gap, or past the edge), from their files:\n{}{more}\n",
            lines(shown).join("\n")
        );
    }
    out
}

/// The most triangles tested and missed the text lists.
const MISSED_SHOWN: usize = 12;

/// A tree as `raytree tree` writes it in JSON: with the face lines of the mesh
/// triangles its rays met, when they met any.
#[derive(Serialize)]
struct TreeWithFaces<'a> {
    #[serde(flatten)]
    tree: &'a RayTree,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    mesh_faces: Vec<MeshFace<'a>>,
    /// The mesh triangles tested by its rays that met none.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    mesh_faces_missed: Vec<MeshFace<'a>>,
}

/// A mesh triangle's face line, in JSON.
#[derive(Serialize)]
struct MeshFace<'a> {
    object: usize,
    triangle: u32,
    file: &'a str,
    /// The line, counted from 1, and its text as the file has it.
    #[serde(skip_serializing_if = "Option::is_none")]
    line: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    text: Option<&'a str>,
    /// Which of the face's triangles it is (from 0) and how many the face makes.
    #[serde(skip_serializing_if = "Option::is_none")]
    cut: Option<(u32, u32)>,
    /// Why the line is not known.
    #[serde(skip_serializing_if = "Option::is_none")]
    unknown: Option<&'a str>,
}

impl<'a> TreeWithFaces<'a> {
    /// `tree` with those of `met` and `missed` (the faces of all the pixel's trees) that
    /// are its own.
    fn of(tree: &'a RayTree, met: &'a [FaceHit], missed: &'a [FaceHit]) -> Self {
        let own = |faces: &'a [FaceHit], parts: BTreeSet<(usize, u32)>| -> Vec<MeshFace<'a>> {
            faces
                .iter()
                .filter(|f| parts.contains(&(f.object, f.triangle)))
                .map(|f| {
                    let face = f.face.as_ref().ok();
                    MeshFace {
                        object: f.object,
                        triangle: f.triangle,
                        file: &f.file,
                        line: face.map(|face| face.line),
                        text: face.map(|face| face.text.as_str()),
                        cut: face.map(|face| face.cut),
                        unknown: f.face.as_ref().err().map(String::as_str),
                    }
                })
                .collect()
        };
        let nodes = tree.nodes();
        TreeWithFaces {
            tree,
            mesh_faces: own(met, nodes.iter().flat_map(|n| n.mesh_triangles()).collect()),
            mesh_faces_missed: own(
                missed,
                nodes
                    .iter()
                    .flat_map(|n| n.mesh_triangles_missed())
                    .collect(),
            ),
        }
    }
}

/// The tree as indented JSON, every number at full precision. JSON obliges a writer to
/// escape only the C0 control characters; DEL and the C1 codes are escaped here too, so
/// that the output is as safe to print as the other forms.
pub fn to_json(tree: &impl Serialize) -> Result<String, serde_json::Error> {
    let mut out = Vec::new();
    let mut serializer =
        serde_json::Serializer::with_formatter(&mut out, TerminalSafe(PrettyFormatter::new()));
    tree.serialize(&mut serializer)?;
    // The serializer writes UTF-8: strings come from `&str`, the rest is ASCII.
    Ok(String::from_utf8(out).expect("serde_json writes UTF-8"))
}

/// serde_json's pretty layout, with DEL and C1 written as `\u` escapes.
struct TerminalSafe<'a>(PrettyFormatter<'a>);

impl Formatter for TerminalSafe<'_> {
    fn write_string_fragment<W: ?Sized + io::Write>(
        &mut self,
        writer: &mut W,
        fragment: &str,
    ) -> io::Result<()> {
        let mut rest = fragment;
        while let Some(at) = rest.find(|c: char| ('\u{7f}'..='\u{9f}').contains(&c)) {
            writer.write_all(&rest.as_bytes()[..at])?;
            let c = rest[at..].chars().next().expect("found at a char boundary");
            write!(writer, "\\u{:04x}", u32::from(c))?;
            rest = &rest[at + c.len_utf8()..];
        }
        writer.write_all(rest.as_bytes())
    }

    fn begin_array<W: ?Sized + io::Write>(&mut self, w: &mut W) -> io::Result<()> {
        self.0.begin_array(w)
    }
    fn end_array<W: ?Sized + io::Write>(&mut self, w: &mut W) -> io::Result<()> {
        self.0.end_array(w)
    }
    fn begin_array_value<W: ?Sized + io::Write>(
        &mut self,
        w: &mut W,
        first: bool,
    ) -> io::Result<()> {
        self.0.begin_array_value(w, first)
    }
    fn end_array_value<W: ?Sized + io::Write>(&mut self, w: &mut W) -> io::Result<()> {
        self.0.end_array_value(w)
    }
    fn begin_object<W: ?Sized + io::Write>(&mut self, w: &mut W) -> io::Result<()> {
        self.0.begin_object(w)
    }
    fn end_object<W: ?Sized + io::Write>(&mut self, w: &mut W) -> io::Result<()> {
        self.0.end_object(w)
    }
    fn begin_object_key<W: ?Sized + io::Write>(
        &mut self,
        w: &mut W,
        first: bool,
    ) -> io::Result<()> {
        self.0.begin_object_key(w, first)
    }
    fn begin_object_value<W: ?Sized + io::Write>(&mut self, w: &mut W) -> io::Result<()> {
        self.0.begin_object_value(w)
    }
    fn end_object_value<W: ?Sized + io::Write>(&mut self, w: &mut W) -> io::Result<()> {
        self.0.end_object_value(w)
    }
}
