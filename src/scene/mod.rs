//! The scene: camera, render settings, lights, materials and objects, parsed from the
//! text of a TOML scene file. Reading the file is the caller's business: a scene is
//! parsed from text and a name for its errors.

mod antialias;
mod build;
mod camera;
mod document;
mod error;
mod faults;
mod light;
mod limits;
mod mesh;
mod overrides;
mod plain;
mod question;
mod read;
mod reuse;
mod spec;
mod values;
mod warnings;
mod wording;

pub use antialias::Antialias;
pub use camera::Camera;
pub use document::{Change, LISTS, SceneDocument};
pub use error::{Located, SceneError};
pub use faults::MAX_FAULTS;
pub use light::{Light, LightShape};
pub use limits::{
    MAX_EXERCISES, MAX_LIGHTS, MAX_PROBES, MAX_QUESTIONS, MAX_TABLES, MAX_TEXT_BYTES,
};
pub use mesh::{
    FaceIndex, FaceLine, FileVersion, FlatFace, MAX_MESH_TRIANGLES, Mesh, MeshFile, MeshFiles,
    SmoothNormals, face_lines,
};
pub use overrides::{MAX_KEY_LENGTH, MAX_KEY_PARTS, Override, check_key};
pub use question::{PathStep, Quantity, Question, RayPathSpec};
pub use reuse::Reuse;
pub use spec::{MAX_DEPTH, MAX_GRID, MAX_LEVEL, MAX_LIGHT_SAMPLES, MAX_PIXELS, MAX_SIDE};
pub use values::MAX_MAGNITUDE;

use crate::geometry::{Accel, Shape};
use crate::trace::Tone;
use glam::DVec3;
use serde::{Deserialize, Serialize};

/// Everything the tracer needs, checked.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// The eye and the image.
    pub camera: Camera,
    /// The `[render]` settings.
    pub settings: Settings,
    /// The point lights, in file order.
    pub lights: Vec<Light>,
    /// The materials: the named ones, then inline ones and the default, as used.
    pub materials: Vec<Material>,
    /// The objects: spheres, discs, planes, quads, triangles, each kind in file order.
    pub objects: Vec<Object>,
    /// The triangle meshes. Trees and questions count them after the objects: the
    /// object index `objects.len() + m` is mesh m.
    pub meshes: Vec<Mesh>,
    /// What the tracer tests: each object, then every triangle of every mesh.
    pub primitives: Vec<Primitive>,
    /// Finds the primitives a ray may hit: all of them for small scenes, a BVH for large.
    pub accel: Accel,
    /// The `[lesson]` part of a lesson file.
    pub lesson: Option<Lesson>,
    /// Warnings, at their lines, of a name given to two objects or two lights.
    pub names_twice: Vec<String>,
}

/// The `[render]` settings.
#[derive(Clone, Debug, PartialEq)]
pub struct Settings {
    /// The paper's threshold: a ray at this depth spawns no reflected or refracted ray.
    pub max_depth: u32,
    /// The colour of rays that hit nothing.
    pub background: DVec3,
    /// The global ambient light.
    pub ambient: DVec3,
    /// What a blocker on a shadow ray does.
    pub shadows: ShadowPolicy,
    /// Roots at or below this t are self-intersections and are not kept.
    pub epsilon: f64,
    /// A reflected or refracted ray whose path weight (the product of the weights from
    /// the root) is below this is not traced; 0 traces every ray the depth allows.
    pub min_weight: f64,
    /// How traced colours become an image's bytes.
    pub tone: Tone,
    /// How many primary rays a pixel's colour is made of.
    pub antialias: Antialias,
}

/// What a blocker on a shadow ray does to the light.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ShadowPolicy {
    /// The paper's rule: each blocker scales the light by its transmission coefficient.
    #[default]
    Attenuate,
    /// Any blocker cuts the light off.
    Opaque,
    /// No shadow rays: every light reaches every point facing it.
    Off,
}

impl ShadowPolicy {
    /// The policy as scene files write it.
    pub fn name(self) -> &'static str {
        match self {
            ShadowPolicy::Attenuate => "attenuate",
            ShadowPolicy::Opaque => "opaque",
            ShadowPolicy::Off => "off",
        }
    }
}

/// How a surface shades (docs/scene-format.md gives the defaults).
#[derive(Clone, Debug, PartialEq)]
pub struct Material {
    /// Its name: the `[materials.NAME]` key, `OBJECT.material` for an inline one, or
    /// `(default)`.
    pub name: String,
    /// The surface colour (unless a checker replaces it).
    pub color: DVec3,
    /// The share of the global ambient light reflected.
    pub ambient: f64,
    /// Lambert's coefficient kd.
    pub diffuse: f64,
    /// Phong's coefficient ks.
    pub specular: f64,
    /// Phong's exponent.
    pub shininess: f64,
    /// The paper's specular (reflection) coefficient for the reflected ray.
    pub reflection: f64,
    /// The weight of the refracted ray, and the share of light a shadow ray keeps
    /// through this object (capped at 1) under the `attenuate` policy.
    pub transmission: f64,
    /// The index of refraction.
    pub ior: f64,
    /// Whether Schlick's reflectance R divides the transmitted light between the
    /// reflected ray (R) and the refracted ray (1 − R).
    pub fresnel: bool,
    /// A checker pattern in place of the colour.
    pub checker: Option<Checker>,
}

/// Squares of two colours over the surface coordinates.
#[derive(Clone, Debug, PartialEq)]
pub struct Checker {
    /// The two colours.
    pub colors: [DVec3; 2],
    /// A square's side, in scene units.
    pub size: f64,
}

impl Material {
    /// The surface colour at surface coordinates `uv`.
    pub fn color_at(&self, uv: (f64, f64)) -> DVec3 {
        match &self.checker {
            None => self.color,
            Some(checker) => {
                let square = (uv.0 / checker.size).floor() + (uv.1 / checker.size).floor();
                checker.colors[usize::from(square.rem_euclid(2.0) >= 1.0)]
            }
        }
    }
}

/// One shape the tracer tests: an object, or a triangle of a mesh.
#[derive(Clone, Debug, PartialEq)]
pub struct Primitive {
    /// Its geometry.
    pub shape: Shape,
    /// The object (or mesh, counted after the objects) it belongs to.
    pub object: u32,
    /// A mesh triangle's index among the file's triangles (0 for an object).
    pub part: u32,
}

/// An object of the scene.
#[derive(Clone, Debug, PartialEq)]
pub struct Object {
    /// Its name, or the kind and position: `sphere#2`.
    pub name: String,
    /// Its geometry.
    pub shape: Shape,
    /// Index into `Scene::materials`.
    pub material: usize,
}

/// The teaching part of a lesson file.
#[derive(Clone, Debug, PartialEq)]
pub struct Lesson {
    /// The lesson's number.
    pub number: u32,
    /// Its title, one line.
    pub title: String,
    /// The explanation, in paragraphs.
    pub text: String,
    /// Pixels worth picking.
    pub probes: Vec<Probe>,
    /// Things to try.
    pub exercises: Vec<String>,
    /// Predict-then-reveal questions, answered by the tracer.
    pub questions: Vec<Question>,
    /// The probes and questions left out, their pixels outside the image: where, and why.
    pub left_out: Vec<String>,
    /// How many of them are questions.
    pub questions_left_out: usize,
}

impl Scene {
    /// Why the scene has no probe pixels to go to (when it has none): it is no lesson,
    /// the lesson has none, or each is outside the image.
    pub fn no_probes(&self) -> String {
        let Some(lesson) = &self.lesson else {
            return "this scene is not a lesson: it has no probe pixels".to_string();
        };
        let (width, height) = (self.camera.width, self.camera.height);
        match lesson.left_out.len() - lesson.questions_left_out {
            0 => "this lesson has no probe pixels".to_string(),
            1 => format!(
                "this lesson's probe pixel is outside the {width}x{height} image, and left out (check says where)"
            ),
            n => format!(
                "this lesson's {n} probe pixels are outside the {width}x{height} image, and left out (check says where)"
            ),
        }
    }

    /// Why a quiz of the scene has nothing to ask (when it has not): it has no
    /// questions, or each is of a pixel outside the image.
    pub fn no_questions(&self) -> String {
        match self.lesson.as_ref().map_or(0, |l| l.questions_left_out) {
            0 => "has no questions ([[lesson.questions]]; docs/teaching.md)".to_string(),
            n => format!(
                "has no questions to ask: its {n} are of pixels outside the image, and left out (check says where)"
            ),
        }
    }
}

/// A pixel worth looking at, in full-resolution image coordinates.
#[derive(Clone, Debug, PartialEq)]
pub struct Probe {
    /// Its number among the lesson's probes as written, from 1 (one left out counts).
    pub number: usize,
    /// The pixel.
    pub pixel: (u32, u32),
    /// What to look for in its tree.
    pub note: String,
}

impl Scene {
    /// The scene with its image at another size (the camera's field of view is kept).
    pub fn resized(&self, width: u32, height: u32) -> Scene {
        Scene {
            camera: self.camera.resized(width, height),
            ..self.clone()
        }
    }

    /// The material of an object of this scene.
    pub fn material(&self, object: &Object) -> &Material {
        &self.materials[object.material]
    }

    /// The objects and the meshes: the count of the indices trees give objects by.
    pub fn object_count(&self) -> usize {
        self.objects.len() + self.meshes.len()
    }

    /// The name of object `index` (an object, or a mesh counted after the objects), if
    /// the scene has one there (an index from a tree of the scene before an edit may
    /// be past its end).
    pub fn name_of(&self, index: usize) -> Option<&str> {
        match self.objects.get(index) {
            Some(object) => Some(&object.name),
            None => (self.meshes.get(index - self.objects.len())).map(|m| m.name.as_str()),
        }
    }

    /// The name of object `index` (an object, or a mesh counted after the objects); "?"
    /// for none, as a tree says it.
    pub fn object_name(&self, index: usize) -> &str {
        self.name_of(index).unwrap_or("?")
    }

    /// The index into `materials` of object `index` (an object or a mesh).
    pub fn material_index(&self, index: usize) -> usize {
        match self.objects.get(index) {
            Some(object) => object.material,
            None => self.meshes[index - self.objects.len()].material,
        }
    }

    /// For a mesh triangle: its index among its file's triangles.
    #[inline(always)]
    pub fn triangle(&self, primitive: &Primitive) -> Option<u32> {
        ((primitive.object as usize) >= self.objects.len()).then_some(primitive.part)
    }

    /// The normal to shade by at `point` of primitive `index` when it is a triangle of a
    /// smooth mesh (its vertex normals interpolated); None otherwise.
    #[inline]
    pub fn smooth_normal(&self, index: usize, point: DVec3) -> Option<DVec3> {
        let primitive = &self.primitives[index];
        let mesh = self.mesh(primitive.object as usize)?;
        let Shape::Triangle(triangle) = primitive.shape else {
            return None;
        };
        mesh.smooth_normal(index - mesh.primitives.start, triangle.barycentric(point))
    }

    /// The normals at the corners of triangle `triangle` (its index among the file's
    /// triangles) of the smooth mesh that is object `object`: what its shading normal
    /// interpolates. None for a flat mesh, another object, a triangle left out or one
    /// shaded flat.
    pub fn corner_normals(&self, object: usize, triangle: u32) -> Option<[DVec3; 3]> {
        let (normals, k) = self.smooth_triangle(object, triangle)?;
        normals.at(k)
    }

    /// Whether triangle `triangle` of a mesh asked to be smooth, object `object`, is
    /// shaded flat by its own normal: the file gives no usable normal at some corner of
    /// its face (or none at all).
    pub fn shaded_flat(&self, object: usize, triangle: u32) -> bool {
        self.mesh(object)
            .is_some_and(|mesh| mesh.smooth_without_normals)
            || self
                .smooth_triangle(object, triangle)
                .is_some_and(|(normals, k)| normals.at(k).is_none())
    }

    /// The mesh that is object `object` (meshes count after the objects); None for
    /// another object.
    #[inline]
    fn mesh(&self, object: usize) -> Option<&Mesh> {
        self.meshes.get(object.checked_sub(self.objects.len())?)
    }

    /// The normals of the smooth mesh that is object `object`, and which of its kept
    /// triangles is the file's triangle `triangle`.
    fn smooth_triangle(&self, object: usize, triangle: u32) -> Option<(&SmoothNormals, usize)> {
        let mesh = self.mesh(object)?;
        let normals = mesh.normals.as_ref()?;
        let kept = &self.primitives[mesh.primitives.clone()];
        // The mesh's primitives are its kept triangles in the file's order.
        let k = kept.binary_search_by_key(&triangle, |p| p.part).ok()?;
        Some((normals, k))
    }

    /// Whether the surface colour of object `index` depends on where the ray hits.
    #[inline]
    pub fn patterned(&self, index: usize) -> bool {
        self.materials[self.material_index(index)].checker.is_some()
    }
}
