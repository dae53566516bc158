//! The TOML form of a scene, as serde reads it (documented in docs/scene-format.md).
//! Every number, name and text is checked while it is read (see `values`), so that a bad
//! value is reported at its own line and column; `build` turns the form into a `Scene`.

use super::ShadowPolicy;
use super::values::{
    Bounded, Direction, Exactly, Fraction, Name, NonNegative, Point, Positive, Rgb, Text, Title,
};
use crate::trace::ToneMap;
use glam::DVec3;
use serde::Deserialize;
use serde::de::{Deserializer, MapAccess, Visitor};
use std::collections::BTreeMap;
use std::fmt;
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
pub(super) struct SceneFile {
    pub camera: Spanned<CameraSpec>,
    #[serde(default)]
    pub render: RenderSpec,
    #[serde(default)]
    pub lights: Vec<Spanned<LightSpec>>,
    #[serde(default)]
    pub materials: BTreeMap<Name, MaterialSpec>,
    #[serde(default)]
    pub spheres: Vec<SphereSpec>,
    #[serde(default)]
    pub discs: Vec<DiscSpec>,
    #[serde(default)]
    pub planes: Vec<PlaneSpec>,
    #[serde(default)]
    pub quads: Vec<QuadSpec>,
    #[serde(default)]
    pub triangles: Vec<TriangleSpec>,
    #[serde(default)]
    pub meshes: Vec<MeshSpec>,
    pub lesson: Option<LessonSpec>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct CameraSpec {
    pub eye: Point,
    pub look_at: Point,
    #[serde(default = "default_up")]
    pub up: Spanned<Direction>,
    #[serde(default = "default_fov")]
    pub fov: FieldOfView,
    #[serde(default = "default_width")]
    pub width: Spanned<Bounded<1, MAX_SIDE>>,
    #[serde(default = "default_height")]
    pub height: Bounded<1, MAX_SIDE>,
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
pub(super) struct FieldOfView(pub f64);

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
pub(super) struct RenderSpec {
    #[serde(default = "default_depth")]
    pub max_depth: Bounded<1, MAX_DEPTH>,
    #[serde(default = "black")]
    pub background: Rgb,
    #[serde(default = "default_ambient")]
    pub ambient: Rgb,
    #[serde(default)]
    pub shadows: ShadowPolicy,
    #[serde(default = "default_epsilon")]
    pub epsilon: NonNegative,
    #[serde(default)]
    pub min_weight: Fraction,
    #[serde(default)]
    pub tone: ToneMap,
    #[serde(default = "one")]
    pub gamma: Positive,
    pub antialias: Option<Spanned<AntialiasSpec>>,
}

/// The most sub-pixels along a side of a grid: 256 rays a pixel.
pub const MAX_GRID: u32 = 16;
/// The most times adaptive anti-aliasing cuts a pixel in four: 17 × 17 points at most.
pub const MAX_LEVEL: u32 = 4;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct AntialiasSpec {
    pub mode: AntialiasMode,
    pub samples: Option<Bounded<1, MAX_GRID>>,
    pub threshold: Option<Fraction>,
    pub max_level: Option<Bounded<1, MAX_LEVEL>>,
}

/// `mode = "none" | "grid" | "adaptive"`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub(super) enum AntialiasMode {
    None,
    Grid,
    Adaptive,
}

impl Default for RenderSpec {
    fn default() -> Self {
        RenderSpec {
            max_depth: default_depth(),
            background: black(),
            ambient: default_ambient(),
            shadows: ShadowPolicy::default(),
            epsilon: default_epsilon(),
            min_weight: Fraction::default(),
            tone: ToneMap::default(),
            gamma: one(),
            antialias: None,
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
pub(super) struct LightSpec {
    pub name: Option<Spanned<Name>>,
    pub position: Point,
    #[serde(default = "white")]
    pub color: Rgb,
    #[serde(default = "one")]
    pub intensity: NonNegative,
    #[serde(default)]
    pub shape: LightShapeName,
    pub edge_u: Option<Direction>,
    pub edge_v: Option<Direction>,
    pub radius: Option<Positive>,
    pub samples: Option<Bounded<1, MAX_LIGHT_SAMPLES>>,
}

/// The most samples along a side of a distributed light: N × N = 256 shadow rays.
pub const MAX_LIGHT_SAMPLES: u32 = 16;

/// `shape = "point" | "rect" | "sphere"`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub(super) enum LightShapeName {
    #[default]
    Point,
    Rect,
    Sphere,
}

fn one<T: From<f64>>() -> T {
    T::from(1.0)
}

/// A material; an empty table takes every default (the default material).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct MaterialSpec {
    #[serde(default = "white")]
    pub color: Rgb,
    #[serde(default = "MaterialSpec::default_ambient")]
    pub ambient: NonNegative,
    #[serde(default = "MaterialSpec::default_diffuse")]
    pub diffuse: NonNegative,
    #[serde(default = "MaterialSpec::default_specular")]
    pub specular: NonNegative,
    #[serde(default = "MaterialSpec::default_shininess")]
    pub shininess: NonNegative,
    #[serde(default = "MaterialSpec::zero")]
    pub reflection: NonNegative,
    #[serde(default = "MaterialSpec::zero")]
    pub transmission: NonNegative,
    #[serde(default = "MaterialSpec::default_ior")]
    pub ior: Positive,
    #[serde(default)]
    pub fresnel: bool,
    pub checker: Option<CheckerSpec>,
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
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct CheckerSpec {
    pub colors: Exactly<Rgb, 2>,
    #[serde(default = "unit")]
    pub size: Positive,
}

fn unit() -> Positive {
    Positive(1.0)
}

/// `material = "name"` or an inline table `material = { color = [...], ... }`.
pub(super) enum MaterialRef {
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
pub(super) struct SphereSpec {
    pub name: Option<Spanned<Name>>,
    pub center: Point,
    pub radius: Positive,
    pub material: Option<Spanned<MaterialRef>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct DiscSpec {
    pub name: Option<Spanned<Name>>,
    pub center: Point,
    pub normal: Direction,
    pub radius: Positive,
    pub material: Option<Spanned<MaterialRef>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct PlaneSpec {
    pub name: Option<Spanned<Name>>,
    pub point: Point,
    pub normal: Direction,
    pub material: Option<Spanned<MaterialRef>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct QuadSpec {
    pub name: Option<Spanned<Name>>,
    pub corner: Point,
    pub edge_u: Direction,
    pub edge_v: Spanned<Direction>,
    pub material: Option<Spanned<MaterialRef>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct TriangleSpec {
    pub name: Option<Spanned<Name>>,
    pub a: Point,
    pub b: Point,
    pub c: Spanned<Point>,
    pub material: Option<Spanned<MaterialRef>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct MeshSpec {
    pub name: Option<Spanned<Name>>,
    /// The OBJ file, relative to the scene file.
    pub file: Spanned<String>,
    pub material: Option<Spanned<MaterialRef>>,
    pub translate: Option<Point>,
    /// A number or `[x, y, z]`, checked when the mesh is built.
    pub scale: Option<Spanned<toml::Value>>,
    /// Degrees about x, then y, then z.
    pub rotate: Option<Point>,
    #[serde(default)]
    pub smooth: bool,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct LessonSpec {
    pub number: Bounded<1, 99>,
    pub title: Title,
    pub text: Text,
    #[serde(default)]
    pub probes: Vec<ProbeSpec>,
    #[serde(default)]
    pub exercises: Vec<Spanned<Text>>,
    #[serde(default)]
    pub questions: Vec<Spanned<QuestionSpec>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct QuestionSpec {
    pub ask: Text,
    pub pixel: Spanned<Exactly<u32, 2>>,
    pub ray: Option<Spanned<String>>,
    pub quantity: Spanned<String>,
    pub object: Option<Spanned<Name>>,
    pub light: Option<Spanned<Name>>,
    #[serde(default)]
    pub set: Vec<Spanned<String>>,
    pub tolerance: Option<Positive>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct ProbeSpec {
    pub pixel: Spanned<Exactly<u32, 2>>,
    pub note: Text,
}
