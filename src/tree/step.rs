//! The step-through: the tracer's computation of one pixel as a sequence of steps, each
//! tied to a line of the paper's pseudo-code and to the ray it concerns.

use super::details::{test_lines, tie};
use super::format::{number, vector};
use super::light::light_lines;
use super::shadow::blocker_line;
use super::{Outcome, RayNode, RayTree};
use crate::scene::ShadowPolicy;
use crate::trace::RayKind;
use serde::{Deserialize, Serialize};

/// The paper's pseudo-code (Foley et al.), as the step-through shows it.
/// Four lines are raytree's additions to it: anti-aliasing (Whitted 1980), distributed
/// lights (the paper's), the weight limit (Hall and Greenberg's adaptive depth control)
/// and where n1, n2 and Fresnel's share come from.
pub const PSEUDO_CODE: [&str; 29] = [
    "for each pixel: pixel = RT_trace(ray, 1)",
    "  (anti-aliased: pixel = Σ weight × RT_trace(ray of each sample, 1))",
    "RT_trace(ray, depth):",
    "  find the nearest intersection of ray with an object",
    "  if there is one:",
    "    compute the surface normal at the intersection",
    "    return RT_shade(nearest object, ray, intersection, normal, depth)",
    "  else:",
    "    return the background colour",
    "RT_shade(object, ray, point, normal, depth):",
    "  color = the global ambient term",
    "  for each light:",
    "    sRay = ray from point to the light",
    "    (a distributed light: N × N sRays to points of it; visibility their mean)",
    "    if dot(normal, direction to light) > 0:",
    "      compute how much light is blocked on sRay by opaque and transparent surfaces",
    "      and use it to scale the diffuse and specular terms before adding them to color",
    "  if depth < maxDepth:",
    "    (a child weighing less than min_weight is not traced)",
    "    if object is reflective:",
    "      rRay = ray from point in the reflection direction",
    "      rColor = RT_trace(rRay, depth + 1)",
    "      color += rColor scaled by the reflection coefficient",
    "    if object is transparent:",
    "      n1, n2 from what the ray is inside (Fresnel: R reflects)",
    "      tRay = ray from point in the refraction direction",
    "      tColor = RT_trace(tRay, depth + 1)",
    "      color += tColor scaled by the transmission coefficient",
    "  return color",
];

/// A parent adding child `c`'s share of its colour: `color += weight × colour of [2]
/// reflected = share`.
pub(super) fn added(c: &RayNode) -> String {
    format!(
        "color += {} × {} of [{}] {} = {}",
        number(c.weight),
        vector(c.color),
        c.id,
        c.kind.name(),
        vector(c.weight * c.color)
    )
}

/// Lines of [`PSEUDO_CODE`] that steps point at.
pub(super) mod line {
    pub const PIXEL: usize = 0;
    pub const SAMPLES: usize = 1;
    pub const TRACE: usize = 2;
    pub const NEAREST: usize = 3;
    pub const NORMAL: usize = 5;
    pub const BACKGROUND: usize = 8;
    pub const AMBIENT: usize = 10;
    pub const SHADOW_RAY: usize = 12;
    pub const LIGHT_SAMPLES: usize = 13;
    pub const FACING: usize = 14;
    pub const BLOCKED: usize = 15;
    pub const LIGHT_TERMS: usize = 16;
    pub const DEPTH_LIMIT: usize = 17;
    pub const WEIGHT_LIMIT: usize = 18;
    pub const REFLECTED_RAY: usize = 20;
    pub const ADD_REFLECTED: usize = 22;
    pub const SNELL: usize = 24;
    pub const REFRACTED_RAY: usize = 25;
    pub const ADD_REFRACTED: usize = 27;
    pub const RETURN: usize = 28;
}

/// One step of the computation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Step {
    /// The id of the ray the step concerns.
    pub node: usize,
    /// Index into [`PSEUDO_CODE`].
    pub line: usize,
    /// What happened.
    pub event: StepEvent,
}

/// What happened at a step; the numbers are read from the node it names.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StepEvent {
    /// A reflected or refracted ray is built from the parent's hit.
    Spawn,
    /// RT_trace (or, for a shadow ray, the segment to the light) starts.
    Begin,
    /// The ray was tested against the object of `tests[i]`.
    Test(usize),
    /// The nearest hit was chosen (or there was none).
    Nearest,
    /// The ambient term.
    Ambient,
    /// `lighting[i]`: the ray from the point to the light (the pseudo-code's sRay).
    LightRay(usize),
    /// `lighting[i]`: N·L decides whether the light faces the point.
    Facing(usize),
    /// `blockers[i]` stood on the shadow ray.
    Blocker(usize),
    /// `lighting[i]`: diffuse and specular, scaled by visibility.
    LightTerms(usize),
    /// `refraction`: Snell's law, and whether it is total internal reflection.
    Snell,
    /// The ray was not traced: depth or weight limit.
    Cut,
    /// The ray returns its colour.
    Return,
    /// The ray adds the weighted colour of its child, the ray with this id.
    Accumulate(usize),
    /// The root's colour becomes the pixel.
    Pixel,
}

/// What one step of the step-through did, in a line.
pub fn step_text(tree: &RayTree, step: &Step) -> String {
    let Some(node) = tree.node(step.node) else {
        return String::new();
    };
    let shadow = node.kind == RayKind::Shadow;
    match step.event {
        StepEvent::Spawn => format!(
            "{} ray from the hit point, weight {}",
            node.kind.name(),
            number(node.weight)
        ),
        StepEvent::Begin => format!(
            "{} ray, depth {}: origin {} direction {}",
            node.kind.name(),
            node.depth,
            vector(node.origin.unwrap_or_default()),
            vector(node.direction.unwrap_or_default())
        ),
        StepEvent::Test(i) => node.tests.get(i).map_or_else(String::new, |t| {
            format!(
                "test {} {}: {}",
                t.test.kind(),
                tree.part_name(t.object, t.triangle),
                test_lines(&t.test, shadow).join("; ")
            )
        }),
        StepEvent::Nearest => match &node.hit {
            Some(hit) => format!(
                "nearest: {} at t = {}, point {}, normal {}{}",
                tree.part_name(hit.object, hit.triangle),
                number(hit.t),
                vector(hit.point),
                vector(hit.normal),
                tie(tree, node).map_or_else(String::new, |tie| format!(" ({tie})"))
            ),
            None => "no object hit → background".to_string(),
        },
        StepEvent::Ambient => format!("ambient {}", vector(node.ambient.unwrap_or_default())),
        StepEvent::LightRay(i) => node.lighting.get(i).map_or_else(String::new, |t| {
            let name = tree.light_name(t.light);
            let shadow = node.shadows.iter().find(|s| s.light == Some(t.light));
            match shadow.and_then(|s| Some((s.origin?, s.direction?))) {
                Some(_) if t.samples > 1 => format!(
                    "sRays to light {name}: {} shadow rays, one to a point in each cell of a grid over its surface",
                    t.samples
                ),
                Some((origin, direction)) => format!(
                    "sRay to light {name}: origin {} direction {} (t = 1 at the light)",
                    vector(origin),
                    vector(direction)
                ),
                None if tree.shadows == ShadowPolicy::Off => {
                    format!("light {name}: shadows are off, so no sRay is traced")
                }
                None => format!("sRay to light {name}: from the point towards the light"),
            }
        }),
        StepEvent::Facing(i) => node.lighting.get(i).map_or_else(String::new, |t| {
            format!(
                "light {}: N·L = {}{}",
                tree.light_name(t.light),
                number(t.n_dot_l),
                if t.n_dot_l > 0.0 {
                    " > 0"
                } else {
                    " ≤ 0: skipped"
                }
            )
        }),
        StepEvent::Blocker(i) => node
            .blockers
            .get(i)
            .map_or_else(String::new, |b| blocker_line(tree, node, b, false)),
        StepEvent::LightTerms(i) => node.lighting.get(i).map_or_else(String::new, |t| {
            let lines: Vec<String> = light_lines(tree, node, t)
                .iter()
                .map(|l| l.trim().to_string())
                .collect();
            lines.join("; ")
        }),
        StepEvent::Snell => node.refraction.map_or_else(String::new, |r| {
            format!(
                "Snell: n1 = {}, n2 = {}, cos θi = {}, sin² θt = {}{}{}",
                number(r.n1),
                number(r.n2),
                number(r.cos_i),
                number(r.sin2_t),
                if r.total_internal_reflection {
                    " > 1: total internal reflection"
                } else {
                    ""
                },
                r.reflectance
                    .map_or_else(String::new, |r| format!("; Fresnel R = {}", number(r)))
            )
        }),
        StepEvent::Cut if node.outcome == Outcome::Pruned => format!(
            "weight limit: {} ray not traced, its path weight {} < min_weight {}",
            node.kind.name(),
            number(node.path_weight),
            number(tree.min_weight)
        ),
        StepEvent::Cut => format!("depth limit: {} ray not traced", node.kind.name()),
        StepEvent::Return => format!("return {}", vector(node.color)),
        StepEvent::Accumulate(child) => tree.node(child).map_or_else(String::new, added),
        StepEvent::Pixel => match &tree.sample {
            Some(s) => format!(
                "ray {} of {} brings weight {} × {}; pixel = Σ weight × colour = {}",
                s.index + 1,
                s.count,
                number(s.place.weight),
                vector(node.color),
                vector(s.pixel_color)
            ),
            None => format!("pixel = {}", vector(node.color)),
        },
    }
}
