//! The scene: camera, render settings, lights, materials and objects, loaded from TOML.

mod camera;
mod error;
mod file;
mod overrides;
mod values;

pub use camera::Camera;
pub use error::{Located, SceneError};
pub use file::{MAX_DEPTH, MAX_PIXELS, MAX_SIDE};
pub use overrides::Override;
pub use values::MAX_MAGNITUDE;

use crate::geometry::{Accel, Shape};
use glam::DVec3;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The largest scene file read, so a mistaken path to a huge file fails at once.
pub const MAX_FILE_BYTES: u64 = 16 * 1024 * 1024;

#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    pub camera: Camera,
    pub settings: Settings,
    pub lights: Vec<Light>,
    pub materials: Vec<Material>,
    pub objects: Vec<Object>,
    /// Finds the objects a ray may hit: every object for small scenes, a BVH for large.
    pub accel: Accel,
    /// The `[lesson]` part of a lesson file.
    pub lesson: Option<Lesson>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Settings {
    /// The paper's threshold: a ray at this depth spawns no reflected or refracted ray.
    pub max_depth: u32,
    pub background: DVec3,
    /// The global ambient light.
    pub ambient: DVec3,
    pub shadows: ShadowPolicy,
    /// Roots at or below this t are self-intersections and are not kept.
    pub epsilon: f64,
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
    pub fn name(self) -> &'static str {
        match self {
            ShadowPolicy::Attenuate => "attenuate",
            ShadowPolicy::Opaque => "opaque",
            ShadowPolicy::Off => "off",
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Light {
    pub name: String,
    pub position: DVec3,
    /// Colour times intensity.
    pub color: DVec3,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Material {
    pub name: String,
    pub color: DVec3,
    pub ambient: f64,
    pub diffuse: f64,
    pub specular: f64,
    pub shininess: f64,
    /// The paper's specular (reflection) coefficient for the reflected ray.
    pub reflection: f64,
    pub transmission: f64,
    pub ior: f64,
    pub checker: Option<Checker>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Checker {
    pub colors: [DVec3; 2],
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

#[derive(Clone, Debug, PartialEq)]
pub struct Object {
    pub name: String,
    pub shape: Shape,
    /// Index into `Scene::materials`.
    pub material: usize,
}

impl Object {
    /// Whether the surface colour depends on where the ray hits (a checker).
    #[inline]
    pub fn patterned(&self, scene: &Scene) -> bool {
        scene.materials[self.material].checker.is_some()
    }
}

/// The teaching part of a lesson file.
#[derive(Clone, Debug, PartialEq)]
pub struct Lesson {
    pub number: u32,
    pub title: String,
    pub text: String,
    pub probes: Vec<Probe>,
    pub exercises: Vec<String>,
}

/// A pixel worth looking at, in full-resolution image coordinates.
#[derive(Clone, Debug, PartialEq)]
pub struct Probe {
    pub pixel: (u32, u32),
    pub note: String,
}

impl Scene {
    /// Read and check a scene file.
    pub fn load(path: &Path) -> Result<Scene, SceneError> {
        Scene::load_with(path, &[])
    }

    /// Read a scene file with `--set` settings applied.
    pub fn load_with(path: &Path, settings: &[Override]) -> Result<Scene, SceneError> {
        Scene::parse_with(path, &file::read(path)?, settings)
    }

    /// Check the text of a scene file with `--set` settings applied first.
    pub fn parse_with(path: &Path, text: &str, settings: &[Override]) -> Result<Scene, SceneError> {
        // The file itself first, so that its own faults point into the text as written.
        let scene = Scene::parse(path, text)?;
        if settings.is_empty() {
            return Ok(scene);
        }
        // The changed text is the file rewritten; name it so, so that a fault the change
        // brings is not read as a line of the original.
        let changes: Vec<&str> = settings.iter().map(|s| s.text.as_str()).collect();
        let label = format!("{} with --set {}", path.display(), changes.join(" --set "));
        Scene::parse(Path::new(&label), &overrides::apply(text, settings)?)
    }

    /// Check the text of a scene file; `path` names it in errors.
    pub fn parse(path: &Path, text: &str) -> Result<Scene, SceneError> {
        file::parse(path, text)
    }

    /// The scene with its image at another size (the camera's field of view is kept).
    pub fn resized(&self, width: u32, height: u32) -> Scene {
        Scene {
            camera: self.camera.resized(width, height),
            ..self.clone()
        }
    }

    pub fn material(&self, object: &Object) -> &Material {
        &self.materials[object.material]
    }

    /// Things that are allowed but probably not meant, for `check`.
    pub fn warnings(&self) -> Vec<String> {
        let mut warnings = Vec::new();
        if self.objects.is_empty() {
            warnings.push("the scene has no objects: every pixel is background".to_string());
        }
        if self.lights.is_empty() {
            warnings.push("the scene has no lights: surfaces get only ambient light".to_string());
        }
        for light in &self.lights {
            for object in &self.objects {
                if let Shape::Sphere(s) = object.shape
                    && (light.position - s.center).length() < s.radius
                {
                    warnings.push(format!(
                        "light {} is inside sphere {}: shadow rays from outside are blocked",
                        light.name, object.name
                    ));
                }
            }
        }
        for m in &self.materials {
            if m.reflection + m.transmission > 1.0 {
                warnings.push(format!(
                    "material {}: reflection + transmission = {} > 1 adds light",
                    m.name,
                    m.reflection + m.transmission
                ));
            }
        }
        warnings
    }
}
