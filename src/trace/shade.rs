//! RT_shade: the colour of a hit, from its ambient term, each light through its shadow
//! ray, and the reflected and refracted rays.

use super::{
    Blocker, Cutoff, Hit, LightTerm, Lineage, RayKind, Recorder, Refraction, light_point, reflect,
    refract, schlick, trace,
};
use crate::geometry::{Ray, Span};
use crate::scene::{LightShape, Scene, ShadowPolicy};
use glam::DVec3;

/// RT_shade: ambient, then each light through its shadow ray, then the reflected and
/// refracted rays while depth < max depth.
pub(super) fn shade<R: Recorder>(
    scene: &Scene,
    ray: &Ray,
    hit: &Hit,
    lineage: &Lineage,
    rec: &mut R,
) -> DVec3 {
    let depth = lineage.depth;
    let material = &scene.materials[scene.material_index(hit.object)];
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
        // Only recorders take it (the image needs none of it).
        let face_n_dot_l = hit.face_normal.map(|n| n.dot(l));
        rec.light_start(index, n_dot_l, face_n_dot_l);
        if n_dot_l <= 0.0 {
            continue;
        }
        // sRay = ray from point to the light; how much of the light gets through? A
        // distributed light: the mean over shadow rays to points of its surface.
        let samples = light.shadow_rays();
        let visibility = match (light.shape, scene.settings.shadows) {
            (_, ShadowPolicy::Off) => 1.0,
            (LightShape::Point, _) => shadow_ray(scene, hit.point, to_light, depth, index, rec),
            _ => {
                let mut sum = 0.0;
                for sample in 0..samples {
                    if !rec.keep_going() {
                        return color;
                    }
                    let target = light_point(light, index, sample, hit.point);
                    sum += shadow_ray(scene, hit.point, target - hit.point, depth, index, rec);
                }
                sum / f64::from(samples)
            }
        };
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
            face_n_dot_l,
            visibility,
            samples,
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
        let crossing = lineage.media.cross(scene, hit.object, hit.entering);
        let (n1, n2) = (crossing.n1, crossing.n2);
        let snell = refract(d, hit.normal, n1, n2);
        let reflectance = material
            .fresnel
            .then(|| schlick(n1, n2, snell.cos_i, snell.sin2_t).reflectance);
        rec.refraction(
            &Refraction {
                n1,
                n2,
                cos_i: snell.cos_i,
                sin2_t: snell.sin2_t,
                total_internal_reflection: snell.direction.is_none(),
                reflectance,
            },
            lineage.media.objects(),
        );
        (snell, reflectance, crossing.beyond)
    });
    // The share of the transmitted light the surface reflects instead: Schlick's R with
    // Fresnel, else none, and all of it under total internal reflection.
    let reflected_share = bend.map_or(0.0, |(snell, reflectance, _)| match snell.direction {
        None => 1.0,
        Some(_) => reflectance.unwrap_or(0.0),
    });
    let transmission = material.transmission;
    let children = [
        (
            RayKind::Reflected,
            material.reflection + reflected_share * transmission,
        ),
        (RayKind::Refracted, (1.0 - reflected_share) * transmission),
    ];
    for (kind, weight) in children {
        // The way each child goes, made only for a child of some weight: the media are
        // a list to copy.
        let way = (weight > 0.0).then(|| match kind {
            RayKind::Refracted => bend
                .as_ref()
                .and_then(|(snell, _, beyond)| Some((snell.direction?, beyond))),
            _ => Some((reflect(d, hit.normal), &lineage.media)),
        });
        let Some(Some((direction, media))) = way else {
            continue;
        };
        let child = lineage.child(kind, weight, *media);
        let cutoff = if depth >= scene.settings.max_depth {
            Some(Cutoff::Depth)
        } else if child.path_weight < scene.settings.min_weight {
            Some(Cutoff::Weight)
        } else {
            None
        };
        if let Some(cutoff) = cutoff {
            rec.cut(kind, child.depth, weight, cutoff);
            continue;
        }
        if !rec.keep_going() {
            return color;
        }
        // rRay = ray from point in the reflection direction, or
        // tRay = ray from point in the refraction direction
        color += weight * trace(scene, &Ray::new(hit.point, direction), &child, rec);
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

/// Whether two crossings of a shadow ray, at t and s, are at one point, up to the
/// rounding by which two triangles' tests of their shared edge differ.
fn same_point(s: f64, t: f64) -> bool {
    (s - t).abs() <= 1e-9 * s.max(t)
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
    let ray = Ray::new(point, to_light);
    rec.begin_ray(RayKind::Shadow, depth, &ray, 1.0);
    let span = Span::segment(scene.settings.epsilon);
    let mut visibility = 1.0;
    // The mesh crossings counted so far (object, t, blocker index), to know a repeat:
    // only a crossing the ray goes on past is kept, so an opaque blocker, which ends
    // the ray, allocates nothing.
    let mut crossings: Vec<(usize, f64, usize)> = Vec::new();
    let mut blockers = 0;
    let boxes = scene.accel.visit(
        &ray,
        span,
        #[inline(always)]
        |index| {
            let primitive = &scene.primitives[index];
            let object = primitive.object as usize;
            let (test, kept) = primitive.shape.test(&ray, span);
            let triangle = scene.triangle(primitive);
            rec.object_test(object, triangle, &test);
            let Some(t) = kept else {
                return Some(span.max);
            };
            let repeats = triangle.and_then(|_| {
                crossings
                    .iter()
                    .find(|&&(o, s, _)| o == object && same_point(s, t))
                    .map(|&(_, _, index)| index)
            });
            let transmission = match (repeats, policy) {
                (Some(_), _) => 1.0,
                (None, ShadowPolicy::Attenuate) => scene.materials[scene.material_index(object)]
                    .transmission
                    .min(1.0),
                (None, _) => 0.0,
            };
            rec.blocker(&Blocker {
                object,
                triangle,
                t,
                transmission,
                repeats,
            });
            visibility *= transmission;
            // Nothing more can be taken from a light that is fully blocked
            let goes_on = visibility > 0.0;
            if goes_on && triangle.is_some() && repeats.is_none() {
                crossings.push((object, t, blockers));
            }
            blockers += 1;
            goes_on.then_some(span.max)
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
    use super::{phong, same_point};

    #[test]
    fn two_crossings_are_one_point_up_to_rounding_only() {
        let t: f64 = 0.2;
        // Two triangles' tests of their shared edge differ in the last bits.
        assert!(same_point(t, t) && same_point(t, t + 4.0 * f64::EPSILON));
        assert!(same_point(t + 4.0 * f64::EPSILON, t));
        // A face a millionth of the way further on is another crossing.
        assert!(!same_point(t, t + 1e-6) && !same_point(t + 1e-6, t));
    }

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
