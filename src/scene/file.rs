//! The TOML form of a scene (documented in docs/scene-format.md) and its checks.

use super::values::{Bounded, Direction, NonNegative, Point, Positive, Rgb};
use super::{
    Camera, Checker, Lesson, Light, Located, MAX_FILE_BYTES, Material, Object, Probe, Scene,
    SceneError, Settings, ShadowPolicy,
};
use crate::geometry::{Accel, Disc, Plane, Quad, Shape, Sphere};
use glam::DVec3;
use serde::Deserialize;
use serde::de::{Deserializer, MapAccess, Visitor};
use std::collections::BTreeMap;
use std::fmt;
use std::io::Read;
use std::ops::Range;
use std::path::Path;
use toml::Spanned;

/// The deepest recursion a scene may ask for (a pixel's tree has at most
/// 2^(depth+1) rays besides shadow rays).
pub const MAX_DEPTH: u32 = 16;
/// The widest or tallest image.
pub const MAX_SIDE: u32 = 16384;
/// The most pixels an image may have: 40 million, 120 MB of RGB.
pub const MAX_PIXELS: u64 = 40_000_000;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SceneFile {
    camera: Spanned<CameraSpec>,
    #[serde(default)]
    render: RenderSpec,
    #[serde(default)]
    lights: Vec<LightSpec>,
    #[serde(default)]
    materials: BTreeMap<String, MaterialSpec>,
    #[serde(default)]
    spheres: Vec<SphereSpec>,
    #[serde(default)]
    discs: Vec<DiscSpec>,
    #[serde(default)]
    planes: Vec<PlaneSpec>,
    #[serde(default)]
    quads: Vec<QuadSpec>,
    lesson: Option<LessonSpec>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct CameraSpec {
    eye: Point,
    look_at: Point,
    #[serde(default = "default_up")]
    up: Spanned<Direction>,
    #[serde(default = "default_fov")]
    fov: FieldOfView,
    #[serde(default = "default_width")]
    width: Spanned<Bounded<1, MAX_SIDE>>,
    #[serde(default = "default_height")]
    height: Bounded<1, MAX_SIDE>,
}

fn default_up() -> Spanned<Direction> {
    Spanned::new(0..0, Direction(DVec3::Y))
}
fn default_fov() -> FieldOfView {
    FieldOfView(45.0)
}
fn default_width() -> Spanned<Bounded<1, MAX_SIDE>> {
    Spanned::new(0..0, Bounded(400))
}
fn default_height() -> Bounded<1, MAX_SIDE> {
    Bounded(300)
}

/// A vertical field of view strictly between 0 and 180 degrees.
struct FieldOfView(f64);

impl<'de> Deserialize<'de> for FieldOfView {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let Positive(fov) = Positive::deserialize(d)?;
        if fov >= 180.0 {
            return Err(serde::de::Error::custom(format!(
                "expected a field of view below 180 degrees, found {fov}"
            )));
        }
        Ok(FieldOfView(fov))
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RenderSpec {
    #[serde(default = "default_depth")]
    max_depth: Bounded<1, MAX_DEPTH>,
    #[serde(default = "black")]
    background: Rgb,
    #[serde(default = "default_ambient")]
    ambient: Rgb,
    #[serde(default)]
    shadows: ShadowPolicy,
    #[serde(default = "default_epsilon")]
    epsilon: NonNegative,
}

impl Default for RenderSpec {
    fn default() -> Self {
        RenderSpec {
            max_depth: default_depth(),
            background: black(),
            ambient: default_ambient(),
            shadows: ShadowPolicy::default(),
            epsilon: default_epsilon(),
        }
    }
}

fn default_depth() -> Bounded<1, MAX_DEPTH> {
    Bounded(5)
}
fn black() -> Rgb {
    Rgb(DVec3::ZERO)
}
fn white() -> Rgb {
    Rgb(DVec3::ONE)
}
fn default_ambient() -> Rgb {
    Rgb(DVec3::splat(0.1))
}
fn default_epsilon() -> NonNegative {
    NonNegative(1e-6)
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct LightSpec {
    name: Option<String>,
    position: Point,
    #[serde(default = "white")]
    color: Rgb,
    #[serde(default = "one")]
    intensity: NonNegative,
}

fn one() -> NonNegative {
    NonNegative(1.0)
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct MaterialSpec {
    #[serde(default = "white")]
    color: Rgb,
    #[serde(default = "MaterialSpec::default_ambient")]
    ambient: NonNegative,
    #[serde(default = "MaterialSpec::default_diffuse")]
    diffuse: NonNegative,
    #[serde(default = "MaterialSpec::default_specular")]
    specular: NonNegative,
    #[serde(default = "MaterialSpec::default_shininess")]
    shininess: NonNegative,
    #[serde(default = "MaterialSpec::zero")]
    reflection: NonNegative,
    #[serde(default = "MaterialSpec::zero")]
    transmission: NonNegative,
    #[serde(default = "MaterialSpec::default_ior")]
    ior: Positive,
    checker: Option<CheckerSpec>,
}

impl MaterialSpec {
    fn default_ambient() -> NonNegative {
        NonNegative(1.0)
    }
    fn default_diffuse() -> NonNegative {
        NonNegative(0.7)
    }
    fn default_specular() -> NonNegative {
        NonNegative(0.3)
    }
    fn default_shininess() -> NonNegative {
        NonNegative(32.0)
    }
    fn zero() -> NonNegative {
        NonNegative(0.0)
    }
    fn default_ior() -> Positive {
        Positive(1.0)
    }

    fn build(&self, name: String) -> Material {
        Material {
            name,
            color: self.color.0,
            ambient: self.ambient.0,
            diffuse: self.diffuse.0,
            specular: self.specular.0,
            shininess: self.shininess.0,
            reflection: self.reflection.0,
            transmission: self.transmission.0,
            ior: self.ior.0,
            checker: self.checker.as_ref().map(|c| Checker {
                colors: [c.colors[0].0, c.colors[1].0],
                size: c.size.0,
            }),
        }
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct CheckerSpec {
    colors: [Rgb; 2],
    #[serde(default = "unit")]
    size: Positive,
}

fn unit() -> Positive {
    Positive(1.0)
}

/// `material = "name"` or an inline table `material = { color = [...], ... }`.
enum MaterialRef {
    Named(String),
    Inline(Box<MaterialSpec>),
}

impl<'de> Deserialize<'de> for MaterialRef {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct RefVisitor;
        impl<'de> Visitor<'de> for RefVisitor {
            type Value = MaterialRef;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a material name or an inline material table")
            }
            fn visit_str<E: serde::de::Error>(self, name: &str) -> Result<MaterialRef, E> {
                Ok(MaterialRef::Named(name.to_string()))
            }
            fn visit_map<M: MapAccess<'de>>(self, map: M) -> Result<MaterialRef, M::Error> {
                MaterialSpec::deserialize(serde::de::value::MapAccessDeserializer::new(map))
                    .map(|m| MaterialRef::Inline(Box::new(m)))
            }
        }
        d.deserialize_any(RefVisitor)
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SphereSpec {
    name: Option<String>,
    center: Point,
    radius: Positive,
    material: Option<Spanned<MaterialRef>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct DiscSpec {
    name: Option<String>,
    center: Point,
    normal: Direction,
    radius: Positive,
    material: Option<Spanned<MaterialRef>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PlaneSpec {
    name: Option<String>,
    point: Point,
    normal: Direction,
    material: Option<Spanned<MaterialRef>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct QuadSpec {
    name: Option<String>,
    corner: Point,
    edge_u: Direction,
    edge_v: Spanned<Direction>,
    material: Option<Spanned<MaterialRef>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct LessonSpec {
    number: Bounded<1, 99>,
    title: String,
    text: String,
    #[serde(default)]
    probes: Vec<ProbeSpec>,
    #[serde(default)]
    exercises: Vec<String>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ProbeSpec {
    pixel: Spanned<[u32; 2]>,
    note: String,
}

/// Read a scene file's text, refusing directories, huge files and non-UTF-8 bytes.
pub(super) fn read(path: &Path) -> Result<String, SceneError> {
    let read_error = |source| SceneError::Read {
        file: path.to_path_buf(),
        source,
    };
    let fault = |reason: String| SceneError::File {
        file: path.to_path_buf(),
        reason,
    };
    let meta = std::fs::metadata(path).map_err(read_error)?;
    if meta.is_dir() {
        return Err(fault(
            "is a directory; expected a scene file (.toml)".into(),
        ));
    }
    let too_large = || {
        fault(format!(
            "is larger than {} MiB; a scene file is expected to be small text",
            MAX_FILE_BYTES / (1024 * 1024)
        ))
    };
    // Refuse a large file before reading any of it.
    if meta.len() > MAX_FILE_BYTES {
        return Err(too_large());
    }
    let mut bytes = Vec::new();
    // Read one byte past the limit to tell "at the limit" from "over it", even for
    // files whose size the metadata does not know (pipes, /proc).
    std::fs::File::open(path)
        .and_then(|f| f.take(MAX_FILE_BYTES + 1).read_to_end(&mut bytes))
        .map_err(read_error)?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(too_large());
    }
    String::from_utf8(bytes).map_err(|e| {
        fault(format!(
            "is not UTF-8 text (invalid byte at offset {}); expected a TOML scene file",
            e.utf8_error().valid_up_to()
        ))
    })
}

pub(super) fn parse(path: &Path, text: &str) -> Result<Scene, SceneError> {
    let at = |span: Range<usize>, message: String| {
        SceneError::Invalid(Located::new(path, text, span, message))
    };
    let file: SceneFile =
        toml::from_str(text).map_err(|e| at(e.span().unwrap_or(0..0), e.message().to_string()))?;

    let camera_span = file.camera.span();
    let spec = file.camera.into_inner();
    let (width, height) = (spec.width.get_ref().0, spec.height.0);
    if u64::from(width) * u64::from(height) > MAX_PIXELS {
        let span = if spec.width.span().is_empty() {
            camera_span.clone()
        } else {
            spec.width.span()
        };
        return Err(at(
            span,
            format!("the image {width}x{height} has more than {MAX_PIXELS} pixels"),
        ));
    }
    let camera = Camera::new(
        spec.eye.0,
        spec.look_at.0,
        spec.up.get_ref().0,
        spec.fov.0,
        width,
        height,
    )
    .ok_or_else(|| {
        let span = if spec.up.span().is_empty() {
            camera_span
        } else {
            spec.up.span()
        };
        at(
            span,
            "expected up not parallel to the view direction look_at - eye, and look_at apart from eye".into(),
        )
    })?;

    let settings = Settings {
        max_depth: file.render.max_depth.0,
        background: file.render.background.0,
        ambient: file.render.ambient.0,
        shadows: file.render.shadows,
        epsilon: file.render.epsilon.0,
    };

    let lights = file
        .lights
        .iter()
        .enumerate()
        .map(|(i, l)| Light {
            name: l.name.clone().unwrap_or_else(|| format!("light#{}", i + 1)),
            position: l.position.0,
            color: l.color.0 * l.intensity.0,
        })
        .collect();

    let mut materials: Vec<Material> = file
        .materials
        .iter()
        .map(|(name, spec)| spec.build(name.clone()))
        .collect();
    let mut objects = Vec::new();
    let mut default_slot = None;
    let mut resolve = |kind: &str, index: usize, material: &Option<Spanned<MaterialRef>>| {
        let object_name = format!("{kind}#{}", index + 1);
        match material.as_ref().map(|m| (m.get_ref(), m.span())) {
            None => Ok(default_material(&mut materials, &mut default_slot)),
            Some((MaterialRef::Named(name), span)) => file
                .materials
                .keys()
                .position(|k| k == name)
                .ok_or_else(|| {
                    let known: Vec<&str> = file.materials.keys().map(String::as_str).collect();
                    at(
                        span,
                        format!(
                            "unknown material \"{name}\"; expected one of the [materials] tables{}",
                            if known.is_empty() {
                                " (there are none)".to_string()
                            } else {
                                format!(": {}", known.join(", "))
                            }
                        ),
                    )
                }),
            Some((MaterialRef::Inline(spec), _)) => {
                materials.push(spec.build(format!("{object_name}.material")));
                Ok(materials.len() - 1)
            }
        }
    };

    let add = |objects: &mut Vec<Object>,
               name: &Option<String>,
               kind: &str,
               index: usize,
               shape: Shape,
               material: usize| {
        objects.push(Object {
            name: name
                .clone()
                .unwrap_or_else(|| format!("{kind}#{}", index + 1)),
            shape,
            material,
        });
    };
    for (i, s) in file.spheres.iter().enumerate() {
        let material = resolve("sphere", i, &s.material)?;
        let shape = Shape::Sphere(Sphere {
            center: s.center.0,
            radius: s.radius.0,
        });
        add(&mut objects, &s.name, "sphere", i, shape, material);
    }
    for (i, d) in file.discs.iter().enumerate() {
        let material = resolve("disc", i, &d.material)?;
        let shape = Shape::Disc(Disc {
            center: d.center.0,
            normal: d.normal.0.normalize(),
            radius: d.radius.0,
        });
        add(&mut objects, &d.name, "disc", i, shape, material);
    }
    for (i, p) in file.planes.iter().enumerate() {
        let material = resolve("plane", i, &p.material)?;
        let shape = Shape::Plane(Plane {
            point: p.point.0,
            normal: p.normal.0.normalize(),
        });
        add(&mut objects, &p.name, "plane", i, shape, material);
    }
    for (i, q) in file.quads.iter().enumerate() {
        let (u, v) = (q.edge_u.0, q.edge_v.get_ref().0);
        if u.cross(v).length() <= 1e-12 * u.length() * v.length() {
            return Err(at(
                q.edge_v.span(),
                "expected edge_v not parallel to edge_u (the quad would be a line)".into(),
            ));
        }
        let material = resolve("quad", i, &q.material)?;
        let shape = Shape::Quad(Quad {
            corner: q.corner.0,
            edge_u: u,
            edge_v: v,
        });
        add(&mut objects, &q.name, "quad", i, shape, material);
    }

    let lesson = match file.lesson {
        None => None,
        Some(spec) => {
            let mut probes = Vec::new();
            for probe in &spec.probes {
                let [x, y] = *probe.pixel.get_ref();
                if x >= width || y >= height {
                    return Err(at(
                        probe.pixel.span(),
                        format!("probe pixel {x},{y} is outside the {width}x{height} image"),
                    ));
                }
                probes.push(Probe {
                    pixel: (x, y),
                    note: probe.note.clone(),
                });
            }
            Some(Lesson {
                number: spec.number.0,
                title: spec.title,
                text: spec.text,
                probes,
                exercises: spec.exercises,
            })
        }
    };

    let shapes: Vec<Shape> = objects.iter().map(|o| o.shape).collect();
    Ok(Scene {
        camera,
        settings,
        lights,
        materials,
        accel: Accel::build(&shapes),
        objects,
        lesson,
    })
}

/// The material of objects that name none: matte white. Added once, on first use; its
/// index is kept in `slot` (a user's material may have any name, "(default)" too).
fn default_material(materials: &mut Vec<Material>, slot: &mut Option<usize>) -> usize {
    *slot.get_or_insert_with(|| {
        let spec: MaterialSpec =
            toml::from_str("").expect("an empty material table takes every default");
        materials.push(spec.build("(default)".to_string()));
        materials.len() - 1
    })
}
