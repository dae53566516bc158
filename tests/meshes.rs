//! Triangle meshes from OBJ files: the transform, located errors, smooth normals, the
//! tree's names for a mesh's triangles, and the one code path from tree to image.

mod common;

use glam::DVec3;
use raytree::app::render::render;
use raytree::app::source::SceneSource;
use raytree::geometry::Shape;
use raytree::scene::Reuse;
use raytree::trace::{NoRecord, trace_pixel};
use raytree::tree::{PixelRecording, Work};
use raytree::{RayTree, Recording, Scene, SceneError};
use std::path::{Path, PathBuf};

/// A scene of one mesh `file` (given by `obj`) with `keys`, under a lamp.
fn scene_text(keys: &str) -> String {
    format!(
        "[camera]\neye = [0, 0, 5]\nlook_at = [0, 0, 0]\nwidth = 40\nheight = 30\n\n\
         [[lights]]\nposition = [0, 0, 10]\n\n[[meshes]]\nname = \"m\"\nfile = \"m.obj\"\n{keys}"
    )
}

/// The scene parsed with `obj` as the text of its mesh file.
fn with_obj(keys: &str, obj: &str) -> Result<Scene, SceneError> {
    let read = |file: &str| {
        assert_eq!(file, "m.obj");
        Ok(obj.as_bytes().to_vec().into())
    };
    Scene::parse_with_files("mesh.toml", &scene_text(keys), &[], &read)
}

fn triangle(scene: &Scene, k: usize) -> [DVec3; 3] {
    match &scene.primitives[scene.objects.len() + k].shape {
        Shape::Triangle(t) => t.vertices,
        other => panic!("expected a triangle, found {other:?}"),
    }
}

const ONE: &str = "v 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n";

#[test]
fn a_vertex_lands_where_the_transform_says() {
    // (1, 0, 0) scaled by 2 is (2, 0, 0); 90° about z takes it to (0, 2, 0); +x by 1.
    let scene = with_obj(
        "scale = 2\nrotate = [0, 0, 90]\ntranslate = [1, 0, 0]\n",
        ONE,
    )
    .unwrap();
    let [a, b, c] = triangle(&scene, 0);
    assert!((a - DVec3::new(1.0, 2.0, 0.0)).length() < 1e-12, "{a}");
    // (0, 1, 0) → (0, 2, 0) → (−2, 0, 0) → (−1, 0, 0); (0, 0, 1) → (0, 0, 2) → (1, 0, 2).
    assert!((b - DVec3::new(-1.0, 0.0, 0.0)).length() < 1e-12, "{b}");
    assert!((c - DVec3::new(1.0, 0.0, 2.0)).length() < 1e-12, "{c}");
    // Per axis, and rotations about x before y: (1, 0, 0) scaled (1, 2, 3) stays on x;
    // 90° about y takes x to −z.
    let scene = with_obj("scale = [1, 2, 3]\nrotate = [90, 90, 0]\n", ONE).unwrap();
    let [a, ..] = triangle(&scene, 0);
    assert!((a - DVec3::new(0.0, 0.0, -1.0)).length() < 1e-12, "{a}");
}

#[test]
fn a_mirrored_mesh_keeps_its_front_outside() {
    // ONE's front is towards (1, 1, 1); mirrored in x it is towards (−1, 1, 1), which the
    // corners a, c, b give (a, b, c would face (1, −1, −1), inwards).
    let obj = format!("{ONE}vn 1 0 0\nvn 0 1 0\nvn 0 0 1\nf 1//1 2//2 3//3\n");
    let scene = with_obj("scale = [-1, 1, 1]\nsmooth = true\n", &obj).unwrap();
    let [a, b, c] = triangle(&scene, 0);
    let mirrored = |x: f64, y: f64, z: f64| DVec3::new(-x, y, z);
    assert_eq!(
        [a, b, c],
        [
            mirrored(1.0, 0.0, 0.0),
            mirrored(0.0, 0.0, 1.0),
            mirrored(0.0, 1.0, 0.0)
        ]
    );
    let normal = (b - a).cross(c - a).normalize();
    assert!(
        (normal - DVec3::new(-1.0, 1.0, 1.0) / 3f64.sqrt()).length() < 1e-12,
        "{normal}"
    );
    // The corners' normals go with their corners (of the second face, which names them).
    let mesh = scene.objects.len();
    let normals = scene.corner_normals(mesh, 1).unwrap();
    assert_eq!(normals, [-DVec3::X, DVec3::Z, DVec3::Y]);
    // Mirrored twice is no mirror.
    let scene = with_obj("scale = [-1, -1, 1]\n", ONE).unwrap();
    let [_, b, _] = triangle(&scene, 0);
    assert_eq!(b, DVec3::new(0.0, -1.0, 0.0));
}

#[test]
fn obj_errors_name_the_scene_key_the_obj_file_and_its_line() {
    let bad_number = "v 0 0 0\nv 1 0 0\nv 0 one 0\nf 1 2 3\n";
    let err = with_obj("", bad_number).unwrap_err().to_string();
    // The `file` key is on line 12 of the scene, its value at column 8.
    assert!(err.starts_with("mesh.toml:12:8: "), "{err}");
    assert!(
        err.contains("in mesh file \"m.obj\", line 3 (`v 0 one 0`), column 5: expected a vertex: v and three numbers, x y z, found `one`"),
        "{err}"
    );
    let past_the_end = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\no second\nf 1 2 9\n";
    let err = with_obj("", past_the_end).unwrap_err().to_string();
    assert!(
        err.contains(
            "in mesh file \"m.obj\", line 6 (`f 1 2 9`), column 7: a face names a vertex the file does not have: `9`, and the file has 3 vertices"
        ),
        "{err}"
    );
    // A line continued on the next with `\`, which is not read; a comment may end in one.
    let obj = "# C:\\models\\\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 \\\r\n3\n";
    let err = with_obj("", obj).unwrap_err().to_string();
    assert!(
        err.contains("line 5 (`f 1 2 \\`): a line that ends in `\\` goes on on the next one, which raytree does not read: join the two lines"),
        "{err}"
    );
    // A comment may end in `\`; a w of 1e-7 takes x past 1e9, said at its line; an
    // index past i64's range says so too.
    let obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3 # C:\\models\\\n";
    assert_eq!(with_obj("", obj).unwrap().meshes[0].triangles, 1);
    let obj = "v 0 0 0\nv 1000 0 0 1e-7\nv 0 1 0\nf 1 2 3\n";
    let err = with_obj("", obj).unwrap_err().to_string();
    assert!(
        err.contains("line 2 (`v 1000 0 0 1e-7`): expected a vertex"),
        "{err}"
    );
    let obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -9223372036854775808\n";
    assert!(with_obj("", obj).is_err());
    // Colours at some vertices only.
    let obj = "v 0 0 0\nv 1 0 0\nv 0 1 0 1 0.5 0\nf 1 2 3\n";
    let err = with_obj("", obj).unwrap_err().to_string();
    assert!(
        err.contains("line 3 (`v 0 1 0 1 0.5 0`): some vertices give a colour (v x y z r g b) and others do not"),
        "{err}"
    );
    // Index 0, and one counting back past the first vertex.
    for (face, named) in [
        (
            "f 1 0 2",
            "column 5: a face names a vertex the file does not have: `0`, which the counting from 1 does not have",
        ),
        (
            "f 1 2 -4",
            "column 7: a face names a vertex the file does not have: `-4`, 4 back from the last vertex before the face, and 3 vertices are given before it",
        ),
    ] {
        let obj = format!("v 0 0 0\nv 1 0 0\nv 0 1 0\n{face}\n");
        let err = with_obj("", &obj).unwrap_err().to_string();
        assert!(
            err.contains(&format!("line 4 (`{face}`), {named}")),
            "{err}"
        );
    }
    // A face of no corners, which tobj refuses only where its object ends.
    let empty = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf\nf 1 2 3\n# end\n";
    let err = with_obj("", empty).unwrap_err().to_string();
    assert!(
        err.contains(
            "in mesh file \"m.obj\", line 5 (`f`): expected corners after it, each a vertex index"
        ),
        "{err}"
    );
    // A face of one corner or two is no surface; a triangle of a repeated corner is
    // kept.
    for (face, corners) in [("f 3 1", 2), ("f 2 # a point", 1)] {
        let obj = format!("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n{face}\nf 1 2 3\n");
        let err = with_obj("", &obj).unwrap_err().to_string();
        assert!(
            err.contains(&format!("in mesh file \"m.obj\", line 5 (`{face}`): a face needs three corners or more (vertex indices), found {corners}")),
            "{err}"
        );
    }
    let obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 1 2\n";
    assert_eq!(with_obj("", obj).unwrap().meshes[0].triangles, 2);
    // A polyline of no corners is no fault: polylines are not read.
    let obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//0 2//1 3//1\nl\n";
    assert_eq!(with_obj("", obj).unwrap().meshes[0].triangles, 1);
    // Normal 0 is no normal, not the fault.
    let obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//0 2//1 3//1\nf 1//9 2//1 3//1\n";
    let err = with_obj("", obj).unwrap_err().to_string();
    assert!(
        err.contains("line 6 (`f 1//9 2//1 3//1`), column 3: a face names a normal the file does not have: `9`, and the file has 1 normal"),
        "{err}"
    );
    // A statement tobj refuses is placed at the word that is not what it should be.
    for (line, at) in [
        (
            "f 1//1 //1 3//1",
            "column 8: expected a face: f and its corners, each a vertex index (v, v/vt, v//vn or v/vt/vn, whole numbers), found `//1`",
        ),
        (
            "f 1 2 3.5",
            "column 7: expected a face: f and its corners, each a vertex index (v, v/vt, v//vn or v/vt/vn, whole numbers), found `3.5`",
        ),
        (
            "v 0 one 0",
            "column 5: expected a vertex: v and three numbers, x y z, found `one`",
        ),
        (
            "v 0 1",
            "column 6: expected a vertex: v and three numbers, x y z, found 2 numbers",
        ),
        (
            "vn 0 0",
            "column 7: expected a normal: vn and three numbers, found 2 numbers",
        ),
        (
            "v 0 0 0 x",
            "column 9: expected a vertex: v and three numbers, x y z, found `x`",
        ),
    ] {
        let obj = format!("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\n{line}\nf 1 2 3\n");
        let err = with_obj("", &obj).unwrap_err().to_string();
        assert!(err.contains(&format!("line 5 (`{line}`), {at}")), "{err}");
    }
    // A file that gives no normals (or texture coordinates) at all is held to its
    // indices as one that gives some.
    for (corners, kind) in [
        ("1//2 2//2 3//2", "normal"),
        ("1/5 2/5 3/5", "texture coordinate"),
    ] {
        let obj = format!("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf {corners}\n");
        let err = with_obj("", &obj).unwrap_err().to_string();
        assert!(
            err.contains(&format!(
                "line 5 (`f {corners}`), column 3: a face names a {kind} the file does not have"
            )) && err.contains("and the file has 0 "),
            "{err}"
        );
    }
    // Its slashes elsewhere (a comment after a face too) and normal 0 (none) are no
    // fault.
    let obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3 # was 1/1/1\n";
    assert_eq!(with_obj("", obj).unwrap().meshes[0].triangles, 1);
    let obj = "mtllib a/1.mtl\n# 1/2 of it\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1//0 2//0 3//0\n";
    assert_eq!(with_obj("", obj).unwrap().meshes[0].triangles, 2);
    for scale in ["0", "[1, 1e10, 1]", "[1, nan, 1]", "\"big\""] {
        let err = with_obj(&format!("scale = {scale}\n"), ONE)
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("mesh.toml:13:9: expected a scale: a number, or [x, y, z], finite, not 0 and of magnitude at most 1e9"),
            "{scale}: {err}"
        );
    }
    // Without a way to read files (a scene given as text alone) the file key says so.
    let err = Scene::parse("mesh.toml", &scene_text(""))
        .unwrap_err()
        .to_string();
    assert!(err.contains("cannot read mesh file \"m.obj\""), "{err}");
}

#[test]
fn a_missing_mesh_file_is_named_relative_to_the_scene() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("scene.toml");
    std::fs::write(&path, scene_text("")).unwrap();
    let err = SceneSource::File(path).load().unwrap_err().to_string();
    // Said as the other faults of a mesh file are, with where it was looked for.
    let looked_at = dir.path().join("m.obj").display().to_string();
    assert!(
        err.contains(&format!(
            "scene.toml:12:8: in mesh file \"m.obj\": cannot read {looked_at}: No such file"
        )),
        "{err}"
    );
    // A directory of that name is refused for what it is.
    std::fs::create_dir(dir.path().join("m.obj")).unwrap();
    let err = SceneSource::File(dir.path().join("scene.toml"))
        .load()
        .unwrap_err();
    assert!(
        err.to_string().contains(&format!(
            "in mesh file \"m.obj\": {looked_at}: is a directory, not a regular file; expected a mesh file (.obj)"
        )),
        "{err}"
    );
    // A link to a file that is gone says where it points.
    std::fs::remove_dir(dir.path().join("m.obj")).unwrap();
    std::os::unix::fs::symlink("exported/m.obj", dir.path().join("m.obj")).unwrap();
    let err = SceneSource::File(dir.path().join("scene.toml"))
        .load()
        .unwrap_err();
    assert!(
        err.to_string().contains(&format!(
            "in mesh file \"m.obj\": {looked_at}: is a symbolic link to exported/m.obj, which does not exist"
        )),
        "{err}"
    );
}

/// Two triangles of the square [−1, 1]² in z = 0 sharing the diagonal, with vertex normals
/// leaning out to ±x on the left and right edges.
const LEANING: &str = "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n\
vn -0.6 0 0.8\nvn 0.6 0 0.8\n\
f 1//1 2//2 3//2\nf 1//1 3//2 4//1\n";

#[test]
fn a_light_on_the_other_side_of_the_flat_face_than_the_smooth_normal_is_said() {
    // At (0.5, −0.5) the smooth normal leans to +x: a light far off to +x a little
    // below the face's plane is in front of the normal and behind the face, one to −x
    // a little above it the other way round.
    let lights = "smooth = true\n\n[[lights]]\nposition = [10, 0, -0.1]\n\n[[lights]]\nposition = [-10, 0, 0.1]\n";
    let scene = with_obj(lights, LEANING).unwrap();
    let ray = raytree::Ray::new(DVec3::new(0.5, -0.5, 5.0), DVec3::NEG_Z);
    let tree = Recording::of_ray(&scene, &ray).tree;
    let hit = tree.root.hit.unwrap();
    let face: Vec<Option<f64>> = (tree.root.lighting.iter())
        .map(|l| l.face_n_dot_l)
        .collect();
    let to = |p: DVec3| (p - hit.point).normalize().z;
    assert_eq!(
        face,
        [
            DVec3::new(0.0, 0.0, 10.0),
            DVec3::new(10.0, 0.0, -0.1),
            DVec3::new(-10.0, 0.0, 0.1)
        ]
        .map(|p| Some(to(p)))
    );
    let text = raytree::to_text(&tree);
    let behind = format!(
        "(the face's own N·L = {} ≤ 0: the light is behind the flat face",
        raytree::tree::number(to(DVec3::new(10.0, 0.0, -0.1)))
    );
    assert!(text.contains(&behind), "{text}");
    assert!(
        text.contains(
            "> 0: the light faces the flat face, but the smooth normal turns away from it)"
        ),
        "{text}"
    );
    // The light overhead is on the same side of both: nothing to say.
    assert_eq!(text.matches("the face's own N·L").count(), 2, "{text}");
    // Flat, there is no other normal.
    let flat = with_obj(&lights.replace("smooth = true", ""), LEANING).unwrap();
    let tree = Recording::of_ray(&flat, &ray).tree;
    assert!(tree.root.lighting.iter().all(|l| l.face_n_dot_l.is_none()));
}

#[test]
fn a_tie_for_the_nearest_is_said() {
    // The same face twice: both triangles keep the very same t, and the first wins.
    let scene = with_obj("", "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\nf 1 2 3\n").unwrap();
    let ray = raytree::Ray::new(DVec3::new(0.1, 0.0, 5.0), DVec3::NEG_Z);
    let tree = Recording::of_ray(&scene, &ray).tree;
    assert_eq!(tree.root.hit.unwrap().triangle, Some(0));
    let text = raytree::to_text(&tree);
    assert!(
        text.contains("(a tie: m[1] kept the same t, and the one tested first is the nearest"),
        "{text}"
    );
    // One face: no tie.
    let scene = with_obj("", "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    assert!(!raytree::to_text(&Recording::of_ray(&scene, &ray).tree).contains("a tie"));
}

#[test]
fn smooth_normals_are_the_corners_normals_weighted_by_u_and_v() {
    let smooth = with_obj("smooth = true\n", LEANING).unwrap();
    let ray = raytree::Ray::new(DVec3::new(0.5, -0.5, 5.0), DVec3::NEG_Z);
    let tree = Recording::of_ray(&smooth, &ray).tree;
    let hit = tree.root.hit.unwrap();
    // On triangle 0 (a = (−1, −1), b = (1, −1), c = (1, 1)) the point (0.5, −0.5) has
    // u = 0.5, v = 0.25: the normal is 0.25·na + 0.75·nb, normalised.
    assert_eq!(hit.triangle, Some(0));
    let expected =
        (DVec3::new(-0.6, 0.0, 0.8) * 0.25 + DVec3::new(0.6, 0.0, 0.8) * 0.75).normalize();
    assert!((hit.normal - expected).length() < 1e-12, "{}", hit.normal);
    // The tree keeps the face's own normal beside it, and says which is which, and the
    // corners' normals the shading normal interpolates (the file's 1, 2, 2).
    assert_eq!(hit.face_normal, Some(DVec3::Z));
    let text = raytree::to_text(&tree);
    assert!(text.contains("the face's own is (0, 0, 1.000)"));
    let (left, right) = (DVec3::new(-0.6, 0.0, 0.8), DVec3::new(0.6, 0.0, 0.8));
    assert_eq!(tree.root.corner_normals, Some([left, right, right]));
    assert!(
        text.contains(
            "na = (-0.6000, 0, 0.8000)  nb = (0.6000, 0, 0.8000)  nc = (0.6000, 0, 0.8000)"
        ),
        "{text}"
    );
    // Flat, the same hit is shaded by the triangle's own normal.
    let flat = with_obj("", LEANING).unwrap();
    let root = Recording::of_ray(&flat, &ray).tree.root;
    let hit = root.hit.unwrap();
    assert_eq!((hit.normal, hit.face_normal), (DVec3::Z, None));
    assert_eq!(root.corner_normals, None);
    assert!(
        !root.shaded_flat,
        "a flat mesh is not said to be shaded flat"
    );
    assert!(flat.warnings().is_empty());
    // Asked to be smooth, a file without normals is shaded flat, and its trees say so.
    let bare = "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nf 1 2 3\nf 1 3 4\n";
    let without = with_obj("smooth = true\n", bare).unwrap();
    let root = Recording::of_ray(&without, &ray).tree.root;
    assert!(root.shaded_flat && root.hit.unwrap().face_normal.is_none());
    let without = with_obj("smooth = true\n", ONE).unwrap();
    assert!(
        without.warnings()[0].contains("has no vertex normals"),
        "{:?}",
        without.warnings()
    );
}

#[test]
fn normals_against_the_winding_are_turned_round_and_said_to_be() {
    // LEANING with its normals reversed: they point to −z, the faces' fronts to +z.
    let reversed = LEANING.replace(
        "vn -0.6 0 0.8\nvn 0.6 0 0.8",
        "vn 0.6 0 -0.8\nvn -0.6 0 -0.8",
    );
    let scene = with_obj("smooth = true\n", &reversed).unwrap();
    assert_eq!(
        scene.warnings(),
        [
            "mesh m: the vertex normals of both its triangles in m.obj point to the back of their face (its front is where its corners run counter-clockwise): they are turned round for shading; are the file's normals, or its winding, reversed?"
        ]
    );
    let ray = raytree::Ray::new(DVec3::new(0.5, -0.5, 5.0), DVec3::NEG_Z);
    let tree = Recording::of_ray(&scene, &ray).tree;
    // Shaded by the normal of the file as it was meant, and the tree says it is turned.
    let meant = Recording::of_ray(&with_obj("smooth = true\n", LEANING).unwrap(), &ray).tree;
    assert_eq!(
        tree.root.hit.unwrap().normal,
        meant.root.hit.unwrap().normal
    );
    assert!(tree.root.hit.unwrap().smooth_turned);
    let text = raytree::to_text(&tree);
    assert!(
        text.contains(
            "(turned round: the weighted normals point to the face's back, against its winding)"
        ),
        "{text}"
    );
    assert!(!raytree::to_text(&meant).contains("turned round"));
    // From behind, the ray meets the back: the face's normal turned to it, and the
    // normals, which point its way, are not said to be turned.
    let behind = raytree::Ray::new(DVec3::new(0.5, -0.5, -5.0), DVec3::Z);
    assert!(!raytree::to_text(&Recording::of_ray(&scene, &behind).tree).contains("turned round"));
}

#[test]
fn a_face_that_dents_in_where_its_fan_goes_outside_is_warned_of() {
    // A dart (4, 0), (1, 1), (0, 4), (0, 0), anticlockwise, dented in at (1, 1). Fanned
    // from (4, 0), its diagonal to (0, 4) runs outside it: the triangle (4, 0) (1, 1)
    // (0, 4) turns clockwise, the other anticlockwise.
    let dart = "v 4 0 0\nv 1 1 0\nv 0 4 0\nv 0 0 0\n";
    let warned = |faces: &str| with_obj("", &format!("{dart}{faces}")).unwrap().warnings();
    assert_eq!(
        warned("f 1 2 3 4\n"),
        [
            "mesh m: the face at line 5 (`f 1 2 3 4`) of m.obj is cut into triangles that face opposite ways: raytree fans a face from its first corner, which covers what is not the face where it dents in at another corner; cut it into triangles in the file, or start it at the corner where it dents in"
        ]
    );
    // Fanned from the corner where it dents in, it is cut into the dart's two halves.
    assert!(warned("f 2 3 4 1\n").is_empty());
    // The same two triangles written as such are what the file says.
    assert!(warned("f 1 2 3\nf 1 3 4\n").is_empty());
    // A face with a corner all but on the line of two others is no fold: its sliver
    // faces whichever way rounding says.
    let sliver = "v 0 0 0\nv 1 0 0\nv 2 -1e-9 0\nv 0 1 0\nf 1 2 3 4\n";
    assert!(
        with_obj("", sliver)
            .unwrap()
            .warnings()
            .iter()
            .all(|w| !w.contains("opposite ways"))
    );
    // Two such faces are counted, and the first named.
    let two = warned("f 1 2 3\nf 1 2 3 4\nf 1 2 3 4\n");
    assert!(
        two[0].starts_with("mesh m: 2 faces of m.obj, the first at line 6 (`f 1 2 3 4`), are cut"),
        "{two:?}"
    );
}

#[test]
fn a_face_naming_no_normal_in_a_smooth_mesh_is_shaded_flat_and_warned_of() {
    // LEANING's second face, (−1, −1), (1, 1), (−1, 1), given without normals: tobj would
    // give its corners the normal of the corner before (0.6, 0, 0.8).
    let obj = LEANING.replace("f 1//1 3//2 4//1", "f 1 3 4");
    let scene = with_obj("smooth = true\n", &obj).unwrap();
    let ray = raytree::Ray::new(DVec3::new(-0.5, 0.5, 5.0), DVec3::NEG_Z);
    let root = Recording::of_ray(&scene, &ray).tree.root;
    let hit = root.hit.unwrap();
    assert_eq!(hit.triangle, Some(1));
    // Shaded as in a flat mesh, by its own normal, and the tree says why.
    assert_eq!((hit.normal, hit.face_normal), (DVec3::Z, None));
    assert_eq!(root.corner_normals, None);
    assert!(root.shaded_flat);
    let text = raytree::to_text(&Recording::of_ray(&scene, &ray).tree);
    assert!(
        text.contains("(shaded flat, by the face's own normal, though the mesh is smooth: the file gives no usable normal at some corner of its face)"),
        "{text}"
    );
    assert!(
        !text.contains("(smooth: ") && !text.contains("na = "),
        "{text}"
    );
    // The face that names its normals is still smooth.
    let ray = raytree::Ray::new(DVec3::new(0.5, -0.5, 5.0), DVec3::NEG_Z);
    let root = Recording::of_ray(&scene, &ray).tree.root;
    let hit = root.hit.unwrap();
    assert_eq!(hit.triangle, Some(0));
    assert!(hit.normal.x > 0.1, "{}", hit.normal);
    assert!(root.corner_normals.is_some() && !root.shaded_flat);
    assert_eq!(
        scene.warnings(),
        [
            "mesh m: smooth = true, but 1 of its 2 triangles has a corner without a usable normal in m.obj (line 8 (`f 1 3 4`) names no normal at a corner): it is shaded flat"
        ]
    );
    // A normal that cannot be normalised: the warning points at the first face naming
    // one, and says what is wrong with it.
    for normal in ["vn 0 0 0", "vn 0 nan 0.8"] {
        let obj = LEANING.replace("vn 0.6 0 0.8", normal);
        let scene = with_obj("smooth = true\n", &obj).unwrap();
        assert_eq!(
            scene.warnings(),
            [
                "mesh m: smooth = true, but both its triangles have a corner without a usable normal in m.obj (the first: line 7 (`f 1//1 2//2 3//2`) names a normal of length 0 or not a number): they are shaded flat"
            ],
            "{normal}"
        );
    }
    // Normal 0, which OBJ's counting from 1 does not have, is no normal either (tobj
    // would give that corner the one before), in an ASCII line or not (a no-break space,
    // which tobj splits at too).
    for face in ["f 1//1 3//2 4//0", "f 1//1\u{a0}3//2 4//0"] {
        let obj = LEANING.replace("f 1//1 3//2 4//1", face);
        let scene = with_obj("smooth = true\n", &obj).unwrap();
        let ray = raytree::Ray::new(DVec3::new(-0.5, 0.5, 5.0), DVec3::NEG_Z);
        let root = Recording::of_ray(&scene, &ray).tree.root;
        assert!(root.shaded_flat && root.hit.unwrap().face_normal.is_none());
        let warned = scene.warnings();
        assert!(
            warned.len() == 1
                && warned[0].contains("1 of its 2 triangles has a corner without a usable normal"),
            "{warned:?}"
        );
    }
    // One corner without a normal is enough; a quad of two triangles counts as two.
    let quad = "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvn 0 0 1\n\
                f 1//1 2//1 3\nf 1 2 3 4\nf 1//1 2//1 3//1\n";
    let scene = with_obj("smooth = true\n", quad).unwrap();
    assert!(
        scene.warnings()[0].contains("3 of its 4 triangles have a corner"),
        "{:?}",
        scene.warnings()
    );
}

#[test]
fn a_mesh_that_draws_nothing_or_drops_triangles_is_warned_of() {
    let warned = |keys: &str, obj: &str| with_obj(keys, obj).unwrap().warnings();
    // An empty file, or one of no faces (bytes tobj skips), is allowed but drawn as nothing.
    for obj in ["", "\0\0\0\n", "v 0 0 0\n"] {
        assert_eq!(
            warned("smooth = true\n", obj),
            ["mesh m: m.obj holds no triangles: the mesh draws nothing"],
            "{obj:?}"
        );
    }
    let flat = "v 0 0 0\nv 1 0 0\nv 2 0 0\n";
    assert_eq!(
        warned("", &format!("{flat}f 1 2 3\n")),
        ["mesh m: its one triangle in m.obj has no area: the mesh draws nothing"]
    );
    assert_eq!(
        warned("", &format!("{flat}f 1 2 3\nf 3 2 1\n")),
        ["mesh m: both its triangles in m.obj have no area: the mesh draws nothing"]
    );
    // Smooth without normals too: drawing nothing is all that is said.
    assert_eq!(
        warned("smooth = true\n", &format!("{flat}f 1 2 3\nf 3 2 1\n")),
        ["mesh m: both its triangles in m.obj have no area: the mesh draws nothing"]
    );
    let one_flat = format!("{flat}v 0 1 0\nf 1 2 3\nf 1 2 4\n");
    assert_eq!(
        warned("", &one_flat),
        ["mesh m: 1 of its 2 triangles in m.obj has no area and is left out"]
    );
}

#[test]
fn a_polyline_is_no_surface() {
    // tobj reads `l 1 2 3` as a face of three corners; a polyline is left out, however
    // it is written, and the triangles after it keep their lines.
    for polyline in ["l 1 2 3", "  l\t1 2 3 4", "l 1/1 2/1 3/1 # an edge"] {
        let obj = format!("v -1 -1 0\nv 1 -1 0\nv 0 1 0\nv 0 2 0\nvt 0 0\n{polyline}\nf 1 2 3\n");
        let scene = with_obj("", &obj).unwrap();
        assert_eq!(scene.meshes[0].triangles, 1, "{polyline}");
        assert_eq!(triangle(&scene, 0)[2], DVec3::new(0.0, 1.0, 0.0));
        let line = raytree::scene::face_lines(obj.as_bytes(), &[0])
            .remove(0)
            .unwrap();
        assert_eq!((line.line, line.text.as_str()), (7, "f 1 2 3"));
    }
    // Only polylines: nothing drawn, and said.
    let obj = "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nl 1 2 3\n";
    assert_eq!(
        with_obj("", obj).unwrap().warnings(),
        ["mesh m: m.obj holds no triangles: the mesh draws nothing"]
    );
    // A name with an l in it is no polyline.
    let obj = "mtllib l.mtl\nv -1 -1 0\nv 1 -1 0\nv 0 1 0\nusemtl l\nf 1 2 3\n";
    assert_eq!(with_obj("", obj).unwrap().meshes[0].triangles, 1);
}

#[test]
fn a_scene_read_from_files_gives_its_mesh_and_hierarchy_to_the_next_reading() {
    use raytree::app::source::parse_scene;
    // The inspector's editor starts from the scene shown.
    let dir = tempfile::tempdir().unwrap();
    for file in ["mesh.toml", "terrain.obj"] {
        std::fs::copy(format!("tests/scenes/{file}"), dir.path().join(file)).unwrap();
    }
    let text = std::fs::read_to_string(dir.path().join("mesh.toml")).unwrap();
    let shown = SceneSource::File(dir.path().join("mesh.toml"))
        .load()
        .unwrap();
    let read =
        |reuse: &Reuse| parse_scene("mesh.toml", &text, &[], dir.path(), Some(reuse)).unwrap();
    let reuse = Reuse::of(&shown);
    assert_eq!(read(&reuse), shown);
    assert_eq!(reuse.taken(), 2, "the mesh and the hierarchy");
    // A file changed since (a comment added) is read again, and the hierarchy built
    // again: it is known by what its shapes are made from (the file's version), not by
    // every number of a million triangles.
    let obj = std::fs::read_to_string(dir.path().join("terrain.obj")).unwrap();
    std::fs::write(dir.path().join("terrain.obj"), format!("{obj}# later\n")).unwrap();
    let reuse = Reuse::of(&shown);
    assert_eq!(read(&reuse), shown);
    assert_eq!(reuse.taken(), 0, "nothing");
}

#[test]
fn a_scene_read_again_takes_its_unchanged_mesh_and_hierarchy_again() {
    let reuse = Reuse::default();
    let (obj, other) = (LEANING.to_string(), format!("{LEANING}v 5 5 5\n"));
    let read_with = |keys: &str, obj: &str| {
        let read = |_: &str| Ok(obj.as_bytes().to_vec().into());
        let text = scene_text(keys);
        let reused = Scene::parse_reusing("mesh.toml", &text, &[], &read, &reuse).unwrap();
        // Whatever is taken again, the scene is the one read afresh.
        assert_eq!(reused, with_obj(keys, obj).unwrap(), "{keys}");
    };
    read_with("smooth = true\n", &obj);
    assert_eq!(reuse.taken(), 0, "nothing read before");
    // Another light: the mesh and the hierarchy over the same shapes are taken again.
    read_with("smooth = true\n[[lights]]\nposition = [1, 2, 3]\n", &obj);
    assert_eq!(reuse.taken(), 2);
    // Turned: the file's triangles as read are transformed again, and a hierarchy over
    // the other shapes built anew.
    read_with("smooth = true\nrotate = [0, 10, 0]\n", &obj);
    assert_eq!(reuse.taken(), 3, "the file's triangles");
    read_with("rotate = [0, 10, 0]\n", &obj);
    assert_eq!(
        reuse.taken(),
        5,
        "the same triangles, read flat: the file's triangles and their hierarchy"
    );
    read_with("rotate = [0, 10, 0]\n", &other);
    assert_eq!(
        reuse.taken(),
        5,
        "other bytes (a vertex no face uses): all of it anew"
    );
    read_with("rotate = [0, 10, 0]\n", &other);
    assert_eq!(reuse.taken(), 7);
}

#[test]
fn a_mesh_taken_again_is_not_read_again() {
    use raytree::scene::{FileVersion, MeshFile};
    use std::sync::Arc;
    use std::sync::atomic::{AtomicUsize, Ordering::SeqCst};
    let reads = Arc::new(AtomicUsize::new(0));
    let version = AtomicUsize::new(7);
    let files = |_: &str| {
        let reads = reads.clone();
        let version = FileVersion(Some(version.load(SeqCst) as u64));
        Ok(MeshFile::later(version, move || {
            reads.fetch_add(1, SeqCst);
            Ok(LEANING.as_bytes().to_vec())
        }))
    };
    let reuse = Reuse::default();
    let read = |keys: &str| {
        let text = scene_text(keys);
        Scene::parse_reusing("mesh.toml", &text, &[], &files, &reuse).unwrap()
    };
    let first = read("smooth = true\n");
    assert_eq!(reads.load(SeqCst), 1);
    // Another light: the mesh of the same version is taken again, its file not read.
    let again = read("smooth = true\n[[lights]]\nposition = [1, 2, 3]\n");
    assert_eq!((reads.load(SeqCst), reuse.taken()), (1, 2));
    assert_eq!(again.primitives, first.primitives);
    // Turned: the file's triangles as read are transformed again, not read again, and
    // come out as a reading without anything kept makes them.
    let fresh = |keys: &str| {
        let text = scene_text(keys);
        Scene::parse_with_files("mesh.toml", &text, &[], &files).unwrap()
    };
    let turned = "smooth = true\nrotate = [0, 10, 0]\nscale = 2\n";
    let edited = read(turned);
    assert_eq!((reads.load(SeqCst), reuse.taken()), (1, 3));
    assert_eq!(edited, fresh(turned));
    assert_ne!(edited.primitives, first.primitives);
    // Another version of the file: read again.
    version.store(8, SeqCst);
    read("smooth = true\n");
    assert_eq!(reads.load(SeqCst), 3);
    // Read flat, then made smooth: the faces that name no normal are found in the file,
    // which is read for them (once).
    let reuse = Reuse::default();
    let read = |keys: &str| {
        let text = scene_text(keys);
        Scene::parse_reusing("mesh.toml", &text, &[], &files, &reuse).unwrap()
    };
    read("");
    assert_eq!(reads.load(SeqCst), 4);
    let smooth = read("smooth = true\n");
    assert_eq!(
        (reads.load(SeqCst), reuse.taken()),
        (5, 2),
        "the file's triangles and their hierarchy taken, the file read"
    );
    assert_eq!(smooth, fresh("smooth = true\n"));
    read("smooth = true\nrotate = [0, 0, 5]\n");
    assert_eq!(
        (reads.load(SeqCst), reuse.taken()),
        (6, 3),
        "the faces without normals known: not read again"
    );
}

fn mesh_scene() -> Scene {
    SceneSource::File(PathBuf::from("tests/scenes/mesh.toml"))
        .load()
        .unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn the_tree_names_the_mesh_and_the_triangle() {
    let scene = mesh_scene();
    assert_eq!(scene.meshes[0].triangles, 128);
    let tree = RayTree::of_pixel(&scene, 60, 80);
    let hit = tree.root.hit.expect("pixel 60,80 sees the terrain");
    assert_eq!(tree.object_name(hit.object), "terrain");
    let k = hit.triangle.expect("a mesh hit names its triangle");
    let text = raytree::to_text(&tree);
    assert!(text.contains(&format!("hit terrain[{k}] t=")), "{text}");
    assert!(text.contains("test triangle terrain["), "{text}");
    // The terrain has 128 triangles, more than the paper's loop takes: the hierarchy
    // offers only a few of them.
    assert!(tree.root.boxes.is_some());
    assert!(tree.root.tests.len() < 20, "{}", tree.root.tests.len());
}

#[test]
fn every_pixel_of_the_mesh_scene_is_its_trees_colour() {
    let scene = mesh_scene();
    let image = render(&scene, &|| {});
    let (w, h) = (scene.camera.width, scene.camera.height);
    for y in 0..h {
        for x in 0..w {
            let pixel = PixelRecording::of_pixel(&scene, x, y, Work::default());
            assert_eq!(pixel.color, trace_pixel(&scene, x, y, &mut NoRecord));
            let at = (y * w + x) as usize * 3;
            assert_eq!(
                scene.settings.tone.to_rgb8(pixel.color),
                image.rgb[at..at + 3],
                "pixel {x},{y}"
            );
        }
    }
}

#[test]
fn the_face_lines_of_a_large_mesh_file_are_its_lines_again_after_it_changes() {
    use raytree::app::faces::faces_hit;
    use raytree::scene::face_lines;
    // A grid of 120 by 120 vertices in quads, some 500 KB: the lookups read pieces of it.
    let n = 120;
    let mut obj = String::from("o grid\n");
    for i in 0..n * n {
        obj.push_str(&format!("v {} 0 {}\n", i % n, i / n));
    }
    for row in 0..n - 1 {
        for col in 1..n {
            let a = row * n + col;
            obj.push_str(&format!("f {a} {} {} {}\n", a + n, a + n + 1, a + 1));
        }
    }
    assert!(obj.len() > 400_000);
    let dir = tempfile::tempdir().unwrap();
    let scene = "[camera]\neye = [60, 90, -30]\nlook_at = [60, 0, 60]\nfov = 50\n\
                 width = 40\nheight = 30\n\n[[lights]]\nposition = [60, 100, 60]\n\n\
                 [[meshes]]\nname = \"grid\"\nfile = \"grid.obj\"\n\
                 material = { color = [0.5, 0.5, 0.5] }\n";
    std::fs::write(dir.path().join("grid.toml"), scene).unwrap();
    std::fs::write(dir.path().join("grid.obj"), &obj).unwrap();
    let load = || {
        SceneSource::File(dir.path().join("grid.toml"))
            .load()
            .unwrap_or_else(|e| panic!("{e}"))
    };
    let pixels = [(20, 8), (10, 20), (20, 15), (0, 29), (39, 29)];
    let trees_of = |scene: &Scene| -> Vec<RayTree> {
        pixels
            .iter()
            .map(|&(x, y)| RayTree::of_pixel(scene, x, y))
            .collect()
    };
    // Each triangle's line, as the whole file gives it.
    let lines_in = |scene: &Scene, obj: &str| {
        let trees = trees_of(scene);
        let faces = faces_hit(scene, dir.path(), &trees);
        assert_eq!(faces.len(), trees.len(), "{faces:?}");
        for hit in &faces {
            let whole = face_lines(obj.as_bytes(), &[hit.triangle]).remove(0);
            assert_eq!(hit.face.as_ref().ok(), whole.as_ref());
        }
        let lines: Vec<usize> = faces
            .iter()
            .map(|f| f.face.as_ref().unwrap().line)
            .collect();
        lines
    };
    let scene = load();
    let before = lines_in(&scene, &obj);
    // Far apart in the file: in different pieces of it.
    assert!(before.iter().max().unwrap() - before.iter().min().unwrap() > 5_000);
    // A comment at the top: the scene read before is not looked up in the file now...
    let obj = format!("# moved\n{obj}");
    std::fs::write(dir.path().join("grid.obj"), &obj).unwrap();
    let trees = trees_of(&scene);
    let faces = faces_hit(&scene, dir.path(), &trees);
    assert_eq!(faces.len(), trees.len(), "{faces:?}");
    for hit in faces {
        let why = hit.face.unwrap_err();
        assert!(
            why.contains("grid.obj changed on disk since the scene was read"),
            "{why}"
        );
    }
    // ... and the scene read again has the same triangles, each a line further down.
    let after = lines_in(&load(), &obj);
    assert_eq!(after, before.iter().map(|l| l + 1).collect::<Vec<_>>());
}

#[test]
fn the_face_lines_of_a_mesh_given_from_memory_are_looked_up_in_its_file() {
    use raytree::app::faces::faces_hit;
    // A version of the file is not known: its lines are those of the file there.
    let text = std::fs::read_to_string("tests/scenes/mesh.toml").unwrap();
    let obj = std::fs::read("tests/scenes/terrain.obj").unwrap();
    let read = |_: &str| Ok(obj.clone().into());
    let scene = Scene::parse_with_files("mesh.toml", &text, &[], &read).unwrap();
    let tree = RayTree::of_pixel(&scene, 60, 80);
    let k = tree.root.hit.and_then(|h| h.triangle).expect("the terrain");
    let faces = faces_hit(&scene, Path::new("tests/scenes"), [&tree]);
    let (line, face) = common::terrain_face(k as usize);
    assert_eq!(
        faces[0].from(),
        Ok(format!("terrain.obj line {line}: {face}"))
    );
}

#[test]
fn a_shadow_ray_names_the_mesh_triangle_in_its_way_and_its_obj_line() {
    use raytree::app::faces::faces_hit;
    let scene = SceneSource::File(PathBuf::from("tests/scenes/canopy.toml"))
        .load()
        .unwrap_or_else(|e| panic!("{e}"));
    // The floor under the canopy, in its shadow.
    let tree = RayTree::of_pixel(&scene, 80, 64);
    let hit = tree.root.hit.expect("pixel 80,64 sees the floor");
    assert_eq!(tree.object_name(hit.object), "floor");
    let shadow = &tree.root.shadows[0];
    let [blocker] = shadow.blockers[..] else {
        panic!("one blocker: {:?}", shadow.blockers);
    };
    assert_eq!(tree.object_name(blocker.object), "canopy");
    let k = blocker.triangle.expect("a mesh blocker names its triangle");
    assert!(shadow.tests.iter().any(|t| t.triangle == Some(k)));
    let text = raytree::to_text(&tree);
    assert!(
        text.contains(&format!("blocked by canopy[{k}] t=")),
        "{text}"
    );
    // Its face line, as the text tree and the inspector give it.
    let (line, face) = common::terrain_face(k as usize);
    let faces = faces_hit(&scene, Path::new("tests/scenes"), [&tree]);
    assert_eq!(faces.len(), 1, "{faces:?}");
    let found = &faces[0];
    assert_eq!((found.object, found.triangle), (blocker.object, k));
    let from = format!("terrain.obj line {line}: {face}");
    assert_eq!(found.from(), Ok(from));
}

#[test]
fn comments_after_a_face_or_in_another_encoding_are_read_past() {
    // tobj refuses both: a comment at the end of a face line, and one in Latin-1.
    // A name's `#` is no comment (`usemtl #2`).
    let obj: &[u8] = b"# caf\xe9\nv 0 0 0\nv 1 0 0 # x\nv 0 1 0\nvn 0 0 1\nusemtl #2\n\
                       f 1//1 2//1 3//1 # roof\r\nf 1 3 2#\n";
    let parse = |bytes: Vec<u8>| {
        let read = move |_: &str| Ok(bytes.clone().into());
        Scene::parse_with_files("mesh.toml", &scene_text("smooth = true\n"), &[], &read)
    };
    let scene = parse(obj.to_vec()).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(scene.meshes[0].triangles, 2);
    // The comment names no normal: the first face is smooth, the second shaded flat.
    let warned = scene.warnings();
    assert!(
        warned.len() == 1
            && warned[0].contains("1 of its 2 triangles has a corner without a usable normal"),
        "{warned:?}"
    );
    let object = scene.objects.len();
    assert!(scene.corner_normals(object, 0).is_some() && scene.shaded_flat(object, 1));
    // The face lines, as written, at their lines.
    let faces = raytree::scene::face_lines(obj, &[0, 1]);
    let at = |k: usize| faces[k].as_ref().map(|f| (f.line, f.text.clone(), f.cut));
    assert_eq!(
        at(0),
        Some((7, "f 1//1 2//1 3//1 # roof".to_string(), (0, 1)))
    );
    assert_eq!(at(1), Some((8, "f 1 3 2#".to_string(), (0, 1))));
    // An error after them is at its own line, shown as written.
    let faults: [(&[u8], &str); 3] = [
        (
            b"v 0 nope 0\n",
            "line 9 (`v 0 nope 0`), column 5: expected a vertex",
        ),
        (
            b"v 0 0 inf# far\nf 1 2 4\n",
            "line 9 (`v 0 0 inf# far`): expected a vertex",
        ),
        (
            b"f 1 2 9 # past the end\n",
            "line 9 (`f 1 2 9 # past the end`), column 7: a face names a vertex",
        ),
    ];
    for (fault, expected) in faults {
        let err = parse([obj, fault].concat()).unwrap_err().to_string();
        assert!(err.contains(expected), "{err}");
    }
}

#[test]
fn a_shadow_ray_through_an_edge_two_triangles_share_crosses_the_surface_once() {
    // A square pane (one quad: two triangles sharing the diagonal from (−1, 1, −1) to
    // (1, 1, 1)) that lets half the light through, over a floor, the lamp above the
    // diagonal's line.
    let pane = "v -1 1 -1\nv 1 1 -1\nv 1 1 1\nv -1 1 1\nf 1 2 3 4\n";
    let keys = "material = { transmission = 0.5 }\n\n[[planes]]\npoint = [0, 0, 0]\n\
                normal = [0, 1, 0]\n";
    let text = scene_text(keys).replace("position = [0, 0, 10]", "position = [0.5, 5, 0.5]");
    let read = |_: &str| Ok(pane.as_bytes().to_vec().into());
    let scene = Scene::parse_with_files("mesh.toml", &text, &[], &read).unwrap();
    // Down to the floor at x = z: the shadow ray to the lamp crosses the diagonal.
    let down = |x: f64, z: f64| raytree::Ray::new(DVec3::new(x, 0.5, z), DVec3::NEG_Y);
    let shadow =
        |x: f64, z: f64| Recording::of_ray(&scene, &down(x, z)).tree.root.shadows[0].clone();
    let on_edge = shadow(0.3, 0.3);
    let met: Vec<_> = on_edge
        .blockers
        .iter()
        .map(|b| (b.triangle, b.repeats))
        .collect();
    assert_eq!(
        met.len(),
        2,
        "both triangles meet it: {:?}",
        on_edge.blockers
    );
    assert_eq!(
        met[1].1,
        Some(0),
        "the second is the first's crossing again"
    );
    assert_ne!(met[0].0, met[1].0);
    // The light through it is the pane's once, as beside the edge.
    assert_eq!(on_edge.visibility(), 0.5);
    assert_eq!(shadow(0.3, 0.31).visibility(), 0.5);
    let text = raytree::to_text(&Recording::of_ray(&scene, &down(0.3, 0.3)).tree);
    assert!(text.contains("(same crossing) vis=0.5000"), "{text}");
    assert!(text.contains("so its light is taken once"), "{text}");
}

#[test]
fn a_byte_order_mark_before_the_first_vertex_leaves_it_in() {
    // tobj would read the mark as part of the first word: `\u{feff}v`, no vertex, and
    // every index after it would name the next vertex along.
    let obj = "\u{feff}v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\n";
    let scene = with_obj("", obj).unwrap_or_else(|e| panic!("{e}"));
    match scene.primitives[0].shape {
        Shape::Triangle(t) => assert_eq!(t.vertices, [DVec3::ZERO, DVec3::X, DVec3::Y]),
        ref other => panic!("{other:?}"),
    }
    let faces = raytree::scene::face_lines(obj.as_bytes(), &[0]);
    assert_eq!(faces[0].as_ref().map(|f| f.line), Some(5));
    // A face on the first line is found after the mark too.
    let first = "\u{feff}f 1 2 3\n";
    let faces = raytree::scene::face_lines(first.as_bytes(), &[0]);
    assert_eq!(faces[0].as_ref().map(|f| f.line), Some(1));
}
