//! Whitted's recursive ray tracer: the paper's `RT_trace` and `RT_shade`.
//!
//! Both functions are generic over a [`Recorder`]; the comments name the pseudo-code's
//! steps (see NOTES.md of the source paper) in the order the recorder hears of them.

mod optics;
mod recorder;
mod survey;

pub use optics::{Snell, reflect, refract};
pub use recorder::{NoRecord, RayCounter, Recorder};
pub use survey::Survey;

use crate::geometry::{Ray, Roots, ShapeTest, Span};
use crate::scene::{Scene, ShadowPolicy};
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
    /// The object hit, an index into the scene's objects.
    pub object: usize,
    /// The ray's parameter at the hit.
    pub t: f64,
    /// The point hit: origin + t direction.
    pub point: DVec3,
    /// Unit normal turned to face the incoming ray.
    pub normal: DVec3,
    /// True when the ray meets the outside (front) of the surface.
    pub entering: bool,
    /// Surface coordinates, computed only for a patterned (checker) material.
    pub uv: Option<(f64, f64)>,
}

/// An object between a point and a light.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Blocker {
    /// The object, an index into the scene's objects.
    pub object: usize,
    /// Where the shadow ray meets it: 0 < t < 1 between point and light.
    pub t: f64,
    /// The share of light it lets through under the shadow policy.
    pub transmission: f64,
}

/// One light's contribution at a hit point.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LightTerm {
    /// The light, an index into the scene's lights.
    pub light: usize,
    /// N·L with L the unit direction to the light.
    pub n_dot_l: f64,
    /// What the shadow ray let through: 1 clear, 0 blocked, between: attenuated.
    pub visibility: f64,
    /// R·V, with R the mirror of L and V the unit direction to the viewer.
    pub r_dot_v: f64,
    /// kd (N·L) visibility · surface colour · light colour.
    pub diffuse: DVec3,
    /// ks (R·V)^shininess visibility · light colour.
    pub specular: DVec3,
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
}

/// Quantise a traced colour for an 8-bit image: each channel clamped to [0, 1] and
/// rounded. The renderer's PNG holds exactly these bytes.
#[inline]
pub fn to_rgb8(color: DVec3) -> [u8; 3] {
    // Adding 0.5 and truncating rounds the clamped, non-negative value to nearest.
    let c = color.clamp(DVec3::ZERO, DVec3::ONE) * 255.0 + 0.5;
    [c.x as u8, c.y as u8, c.z as u8]
}

/// The colour of pixel (x, y): `pixel = RT_trace(ray, 1)`.
#[inline]
pub fn trace_pixel<R: Recorder>(scene: &Scene, x: u32, y: u32, rec: &mut R) -> DVec3 {
    trace(
        scene,
        &scene.camera.primary_ray(x, y),
        RayKind::Primary,
        1,
        1.0,
        rec,
    )
}

/// RT_trace: the colour seen along `ray` at `depth` of the ray tree.
pub fn trace<R: Recorder>(
    scene: &Scene,
    ray: &Ray,
    kind: RayKind,
    depth: u32,
    weight: f64,
    rec: &mut R,
) -> DVec3 {
    rec.begin_ray(kind, depth, ray, weight);
    // Find the nearest intersection of the ray with an object
    let hit = nearest_hit(scene, ray, rec);
    rec.nearest(hit.as_ref());
    let color = match hit {
        Some(hit) => shade(scene, ray, &hit, depth, rec),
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
            let (test, kept) = scene.objects[index].shape.test(ray, span);
            rec.object_test(index, &test);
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
    nearest.map(|(object, t, tangent)| {
        let shape = &scene.objects[object].shape;
        let point = ray.at(t);
        let normal = shape.normal_at(point);
        // A ray that touches a sphere (discriminant 0) never goes in: it meets the
        // outside, whichever way rounding tips d·n.
        let entering = tangent || ray.direction.dot(normal) < 0.0;
        Hit {
            object,
            t,
            point,
            normal: if entering { normal } else { -normal },
            entering,
            uv: scene.objects[object]
                .patterned(scene)
                .then(|| shape.surface_coordinates(point)),
        }
    })
}

/// RT_shade: ambient, then each light through its shadow ray, then the reflected and
/// refracted rays while depth < max depth.
fn shade<R: Recorder>(scene: &Scene, ray: &Ray, hit: &Hit, depth: u32, rec: &mut R) -> DVec3 {
    let material = scene.material(&scene.objects[hit.object]);
    let surface = material.color_at(hit.uv.unwrap_or_default());
    let view = -ray.direction.normalize();

    // color = the global ambient term
    let ambient = scene.settings.ambient * material.ambient * surface;
    rec.ambient(ambient);
    let mut color = ambient;

    for (index, light) in scene.lights.iter().enumerate() {
        if !rec.keep_going() {
            return color;
        }
        let to_light = light.position - hit.point;
        // A light exactly at the point lights nothing: it has no direction.
        let l = to_light.try_normalize().unwrap_or(DVec3::ZERO);
        let n_dot_l = hit.normal.dot(l);
        rec.light_start(index, n_dot_l);
        if n_dot_l <= 0.0 {
            continue;
        }
        // sRay = ray from point to the light; how much of the light gets through?
        let visibility = shadow_ray(scene, hit.point, to_light, depth, index, rec);
        let reflected_light = reflect(-l, hit.normal);
        let r_dot_v = reflected_light.dot(view);
        let diffuse = material.diffuse * n_dot_l * visibility * surface * light.color;
        // No highlight where the mirror direction points away from the viewer, even for
        // shininess 0 (where 0^0 would give one), and none to compute for a matte surface.
        let highlight = if r_dot_v > 0.0 && material.specular > 0.0 {
            phong(r_dot_v, material.shininess)
        } else {
            0.0
        };
        let specular = material.specular * highlight * visibility * light.color;
        rec.light(&LightTerm {
            light: index,
            n_dot_l,
            visibility,
            r_dot_v,
            diffuse,
            specular,
        });
        color += diffuse + specular;
    }

    let transparent = material.transmission > 0.0;
    let d = ray.direction.normalize();
    // Snell's law first: under total internal reflection the transmitted share of the
    // light has to come from the reflected ray instead (also for rays the depth limit cuts,
    // so that the tree shows the rays that would have been traced).
    let bend = transparent.then(|| {
        let (n1, n2) = if hit.entering {
            (1.0, material.ior)
        } else {
            (material.ior, 1.0)
        };
        let snell = refract(d, hit.normal, n1, n2);
        rec.refraction(&Refraction {
            n1,
            n2,
            cos_i: snell.cos_i,
            sin2_t: snell.sin2_t,
            total_internal_reflection: snell.direction.is_none(),
        });
        snell
    });
    let tir = bend.is_some_and(|b| b.direction.is_none());
    let reflection_weight = material.reflection + if tir { material.transmission } else { 0.0 };

    if depth >= scene.settings.max_depth {
        if reflection_weight > 0.0 {
            rec.cut(RayKind::Reflected, depth + 1, reflection_weight);
        }
        if transparent && !tir {
            rec.cut(RayKind::Refracted, depth + 1, material.transmission);
        }
        return color;
    }

    if !rec.keep_going() {
        return color;
    }
    if reflection_weight > 0.0 {
        // rRay = ray from point in the reflection direction
        let r_ray = Ray::new(hit.point, reflect(d, hit.normal));
        let r_color = trace(
            scene,
            &r_ray,
            RayKind::Reflected,
            depth + 1,
            reflection_weight,
            rec,
        );
        color += reflection_weight * r_color;
    }
    if let Some(direction) = bend.and_then(|b| b.direction)
        && rec.keep_going()
    {
        // tRay = ray from point in the refraction direction
        let t_ray = Ray::new(hit.point, direction);
        let t_color = trace(
            scene,
            &t_ray,
            RayKind::Refracted,
            depth + 1,
            material.transmission,
            rec,
        );
        color += material.transmission * t_color;
    }
    color
}

/// (R·V)^shininess. Whole exponents, the usual case, by repeated squaring, which is
/// several times faster than the general power and agrees with it to rounding.
#[inline]
fn phong(r_dot_v: f64, shininess: f64) -> f64 {
    if shininess.fract() == 0.0 && shininess <= f64::from(i32::MAX) {
        r_dot_v.powi(shininess as i32)
    } else {
        r_dot_v.powf(shininess)
    }
}

/// Trace the shadow ray from `point` to a light at `point + to_light`: blockers lie at
/// epsilon < t < 1. Returns the share of the light that arrives.
fn shadow_ray<R: Recorder>(
    scene: &Scene,
    point: DVec3,
    to_light: DVec3,
    depth: u32,
    light: usize,
    rec: &mut R,
) -> f64 {
    let color = scene.lights[light].color;
    let policy = scene.settings.shadows;
    if policy == ShadowPolicy::Off {
        return 1.0;
    }
    let ray = Ray::new(point, to_light);
    rec.begin_ray(RayKind::Shadow, depth, &ray, 1.0);
    let span = Span::segment(scene.settings.epsilon);
    let mut visibility = 1.0;
    let boxes = scene.accel.visit(
        &ray,
        span,
        #[inline(always)]
        |index| {
            let object = &scene.objects[index];
            let (test, kept) = object.shape.test(&ray, span);
            rec.object_test(index, &test);
            let Some(t) = kept else {
                return Some(span.max);
            };
            let transmission = match policy {
                ShadowPolicy::Attenuate => scene.material(object).transmission.min(1.0),
                _ => 0.0,
            };
            rec.blocker(&Blocker {
                object: index,
                t,
                transmission,
            });
            visibility *= transmission;
            // Nothing more can be taken from a light that is fully blocked
            (visibility > 0.0).then_some(span.max)
        },
    );
    if let Some(boxes) = boxes {
        rec.boxes(boxes);
    }
    rec.end_ray(visibility * color);
    visibility
}

#[cfg(test)]
mod tests {
    use super::phong;

    #[test]
    fn phong_agrees_with_the_general_power() {
        for shininess in [0.0, 1.0, 10.0, 50.0, 125.0, 1425.0, 2.5, 32.7] {
            for x in [0.01, 0.5, 0.9, 0.999, 1.0] {
                let (fast, general) = (phong(x, shininess), f64::powf(x, shininess));
                assert!(
                    (fast - general).abs() <= 1e-12 * general.max(1e-300),
                    "{x}^{shininess}"
                );
            }
        }
    }
}
