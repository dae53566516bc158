//! Whitted's recursive ray tracer: the paper's `RT_trace` and `RT_shade`.
//!
//! Both functions are generic over a [`Recorder`]; the comments name the pseudo-code's
//! steps (see NOTES.md of the source paper) in the order the recorder hears of them.

mod antialias;
mod media;
mod optics;
mod recorder;
mod sampling;
mod shade;
mod survey;
mod tone;

pub use antialias::{SubPixel, sample_pixel};
pub use media::{Crossing, Media};
pub use optics::{Schlick, Snell, reflect, refract, schlick};
pub use recorder::{NoRecord, RayCounter, Recorder};
pub use sampling::light_point;
pub use survey::Survey;
pub use tone::{Tone, ToneMap};

use crate::geometry::{Ray, Roots, ShapeTest, Span};
use crate::scene::Scene;
use glam::DVec3;
use serde::{Deserialize, Serialize};

/// The four kinds of ray in a binary ray tree.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RayKind {
    /// From the eye through a pixel.
    Primary = 0,
    /// From a hit point to a light.
    Shadow = 1,
    /// In the mirror direction.
    Reflected = 2,
    /// Through a transparent surface, bent by Snell's law.
    Refracted = 3,
}

impl RayKind {
    /// Every kind, in the order of their numbers.
    pub const ALL: [RayKind; 4] = [
        RayKind::Primary,
        RayKind::Shadow,
        RayKind::Reflected,
        RayKind::Refracted,
    ];

    /// The kind in words.
    pub fn name(self) -> &'static str {
        match self {
            RayKind::Primary => "primary",
            RayKind::Shadow => "shadow",
            RayKind::Reflected => "reflected",
            RayKind::Refracted => "refracted",
        }
    }
}

/// The nearest intersection RT_trace found, with the normal RT_shade uses.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Hit {
    /// The object hit, an index into the scene's objects (a mesh counts after them).
    pub object: usize,
    /// For a mesh: the triangle hit, by its index among the file's triangles.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub triangle: Option<u32>,
    /// The ray's parameter at the hit.
    pub t: f64,
    /// The point hit: origin + t direction.
    pub point: DVec3,
    /// Unit normal turned to face the incoming ray: the one shading uses.
    pub normal: DVec3,
    /// On a smooth mesh, whose `normal` is its vertex normals interpolated: the face's
    /// own normal, turned the same way.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub face_normal: Option<DVec3>,
    /// On a smooth mesh: the vertex normals, weighted, pointed to the back of the face
    /// (against its winding), and were turned round to its side.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub smooth_turned: bool,
    /// True when the ray meets the outside (front) of the surface.
    pub entering: bool,
    /// Surface coordinates, computed only for a patterned (checker) material.
    pub uv: Option<(f64, f64)>,
}

/// An object between a point and a light.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Blocker {
    /// The object, an index into the scene's objects (a mesh counts after them).
    pub object: usize,
    /// For a mesh: the triangle in the way, by its index among the file's triangles.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub triangle: Option<u32>,
    /// Where the shadow ray meets it: 0 < t < 1 between point and light.
    pub t: f64,
    /// The share of light it lets through under the shadow policy (1 for a repeat).
    pub transmission: f64,
    /// For a triangle of a mesh met at the point of an earlier blocker of that mesh (the
    /// ray crosses an edge or corner the triangles share, or two faces lying on each
    /// other): that blocker's index. It is one crossing of the surface, so its light is
    /// taken once.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub repeats: Option<usize>,
}

/// One light's contribution at a hit point.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LightTerm {
    /// The light, an index into the scene's lights.
    pub light: usize,
    /// N·L with L the unit direction to the light.
    pub n_dot_l: f64,
    /// On a smooth mesh, whose N is its vertex normals interpolated: N·L with the face's
    /// own normal. Of the other sign than `n_dot_l`, the light is on the other side of
    /// the flat face than N says: a shadow ray sets off into the surface (smooth
    /// shading's shadow terminator), or a light the face itself faces is not taken.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub face_n_dot_l: Option<f64>,
    /// What the shadow ray let through: 1 clear, 0 blocked, between: attenuated. For a
    /// distributed light, the mean over its shadow rays.
    pub visibility: f64,
    /// The shadow rays the light asks for: N × N for a distributed light, 1 for a point
    /// (none are cast when the light faces away or shadows are off).
    #[serde(default = "one")]
    pub samples: u32,
    /// R·V, with R the mirror of L and V the unit direction to the viewer.
    pub r_dot_v: f64,
    /// kd (N·L) visibility · surface colour · light colour.
    pub diffuse: DVec3,
    /// ks (R·V)^shininess visibility · light colour.
    pub specular: DVec3,
}

fn one() -> u32 {
    1
}

/// Snell's law at a transparent hit, as RT_shade computed it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Refraction {
    /// The index of refraction the ray comes from.
    pub n1: f64,
    /// The index it goes into.
    pub n2: f64,
    /// cos θi = −d·n.
    pub cos_i: f64,
    /// sin² θt = (n1/n2)² (1 − cos² θi).
    pub sin2_t: f64,
    /// Total internal reflection: no refracted ray; its share goes to the reflected ray.
    pub total_internal_reflection: bool,
    /// Schlick's reflectance R for a material with `fresnel = true` (None without): the
    /// share of the transmitted light that goes to the reflected ray instead (1 under
    /// total internal reflection).
    pub reflectance: Option<f64>,
}

/// Why a reflected or refracted ray was not traced.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Cutoff {
    /// Its parent was at the scene's maximum depth.
    Depth,
    /// Its path weight (the product of the weights from the root) fell below the scene's
    /// `min_weight`: Hall and Greenberg's adaptive depth control.
    Weight,
}

/// The colour of pixel (x, y): `pixel = RT_trace(ray, 1)`, or with anti-aliasing the
/// weighted mean of its primary rays' colours, all heard by `rec`.
#[inline]
pub fn trace_pixel<R: Recorder>(scene: &Scene, x: u32, y: u32, rec: &mut R) -> DVec3 {
    sample_pixel(scene, (x, y), None, None, |ray| trace_ray(scene, ray, rec))
}

/// [`trace_pixel`] under adaptive anti-aliasing, the pixel's corners already traced
/// (with [`trace_corner`]): top left, top right, bottom left, bottom right.
#[inline]
pub fn trace_pixel_from_corners<R: Recorder>(
    scene: &Scene,
    (x, y): (u32, u32),
    corners: [DVec3; 4],
    rec: &mut R,
) -> DVec3 {
    sample_pixel(scene, (x, y), Some(corners), None, |ray| {
        trace_ray(scene, ray, rec)
    })
}

/// The colour at corner (x, y) of the pixel grid (pixel (x, y)'s top left corner), as
/// adaptive anti-aliasing traces it.
#[inline]
pub fn trace_corner<R: Recorder>(scene: &Scene, x: u32, y: u32, rec: &mut R) -> DVec3 {
    let ray = scene.camera.primary_ray_at(f64::from(x), f64::from(y));
    trace_ray(scene, &ray, rec)
}

/// RT_trace(ray, 1) for any ray, as a primary ray from the eye (in air): for
/// experiments and tests that start a ray where no pixel does.
#[inline]
pub fn trace_ray<R: Recorder>(scene: &Scene, ray: &Ray, rec: &mut R) -> DVec3 {
    let root = Lineage {
        kind: RayKind::Primary,
        depth: 1,
        weight: 1.0,
        path_weight: 1.0,
        media: Media::AIR,
    };
    trace(scene, ray, &root, rec)
}

/// What a ray inherits from the rays above it in the tree.
#[derive(Clone, Copy, Debug)]
struct Lineage {
    kind: RayKind,
    /// 1 for the primary ray.
    depth: u32,
    /// The coefficient the parent scales this ray's colour by.
    weight: f64,
    /// The product of the weights from the root: what the ray's colour counts for in
    /// the pixel.
    path_weight: f64,
    /// The transparent objects the ray travels inside.
    media: Media,
}

impl Lineage {
    /// A child of this ray's hit, of `kind` and `weight`, inside `media`.
    fn child(&self, kind: RayKind, weight: f64, media: Media) -> Lineage {
        Lineage {
            kind,
            depth: self.depth + 1,
            weight,
            path_weight: self.path_weight * weight,
            media,
        }
    }
}

/// RT_trace: the colour seen along `ray`.
fn trace<R: Recorder>(scene: &Scene, ray: &Ray, lineage: &Lineage, rec: &mut R) -> DVec3 {
    rec.begin_ray(lineage.kind, lineage.depth, ray, lineage.weight);
    // Find the nearest intersection of the ray with an object
    let hit = nearest_hit(scene, ray, rec);
    rec.nearest(hit.as_ref());
    let color = match hit {
        Some(hit) => shade::shade(scene, ray, &hit, lineage, rec),
        None => scene.settings.background,
    };
    rec.end_ray(color);
    color
}

fn nearest_hit<R: Recorder>(scene: &Scene, ray: &Ray, rec: &mut R) -> Option<Hit> {
    let span = Span::open(scene.settings.epsilon);
    // The nearest (object, t) so far, and whether the ray only touches it.
    let mut nearest: Option<(usize, f64, bool)> = None;
    let boxes = scene.accel.visit(
        ray,
        span,
        #[inline(always)]
        |index| {
            let primitive = &scene.primitives[index];
            let (test, kept) = primitive.shape.test(ray, span);
            rec.object_test(primitive.object as usize, scene.triangle(primitive), &test);
            if let Some(t) = kept
                && nearest.is_none_or(|(_, best, _)| t < best)
            {
                let tangent = matches!(test, ShapeTest::Sphere(s) if s.outcome == Roots::Tangent);
                nearest = Some((index, t, tangent));
            }
            Some(nearest.map_or(span.max, |(_, t, _)| t))
        },
    );
    if let Some(boxes) = boxes {
        rec.boxes(boxes);
    }
    // Compute the surface normal at the intersection, turned towards the ray
    nearest.map(|(index, t, tangent)| {
        let primitive = &scene.primitives[index];
        let object = primitive.object as usize;
        let point = ray.at(t);
        let normal = primitive.shape.normal_at(point);
        // A ray that touches a sphere (discriminant 0) never goes in: it meets the
        // outside, whichever way rounding tips d·n.
        let entering = tangent || ray.direction.dot(normal) < 0.0;
        // A smooth mesh shades by its interpolated normal, on the side the ray meets.
        let smooth = scene.smooth_normal(index, point);
        let smooth_turned = smooth.is_some_and(|n| n.dot(normal) < 0.0);
        let smooth = smooth.map(|n| if smooth_turned { -n } else { n });
        let shading = smooth.unwrap_or(normal);
        let facing = if entering { 1.0 } else { -1.0 };
        Hit {
            object,
            triangle: scene.triangle(primitive),
            t,
            point,
            normal: shading * facing,
            face_normal: smooth.map(|_| normal * facing),
            smooth_turned,
            entering,
            uv: scene
                .patterned(object)
                .then(|| primitive.shape.surface_coordinates(point)),
        }
    })
}
