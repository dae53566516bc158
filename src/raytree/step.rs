//! The step-through: the tracer's computation of one pixel as a sequence of steps, each
//! tied to a line of the paper's pseudo-code and to the ray it concerns.

use serde::{Deserialize, Serialize};

/// The paper's pseudo-code (Foley et al.), as the step-through shows it.
pub const PSEUDO_CODE: [&str; 25] = [
    "for each pixel: pixel = RT_trace(ray, 1)",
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
    "    if dot(normal, direction to light) > 0:",
    "      compute how much light is blocked on sRay by opaque and transparent surfaces",
    "      and use it to scale the diffuse and specular terms before adding them to color",
    "  if depth < maxDepth:",
    "    if object is reflective:",
    "      rRay = ray from point in the reflection direction",
    "      rColor = RT_trace(rRay, depth + 1)",
    "      color += rColor scaled by the specular (reflection) coefficient",
    "    if object is transparent:",
    "      tRay = ray from point in the refraction direction",
    "      tColor = RT_trace(tRay, depth + 1)",
    "      color += tColor scaled by the transmission coefficient",
    "  return color",
];

/// Lines of [`PSEUDO_CODE`] that steps point at.
pub(super) mod line {
    pub const PIXEL: usize = 0;
    pub const TRACE: usize = 1;
    pub const NEAREST: usize = 2;
    pub const NORMAL: usize = 4;
    pub const BACKGROUND: usize = 7;
    pub const AMBIENT: usize = 9;
    pub const SHADOW_RAY: usize = 11;
    pub const FACING: usize = 12;
    pub const BLOCKED: usize = 13;
    pub const LIGHT_TERMS: usize = 14;
    pub const DEPTH_LIMIT: usize = 15;
    pub const REFLECTED_RAY: usize = 17;
    pub const ADD_REFLECTED: usize = 19;
    pub const TRANSPARENT: usize = 20;
    pub const REFRACTED_RAY: usize = 21;
    pub const ADD_REFRACTED: usize = 23;
    pub const RETURN: usize = 24;
}

/// One step of the computation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Step {
    /// The id of the ray the step concerns.
    pub node: usize,
    /// Index into [`PSEUDO_CODE`].
    pub line: usize,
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
    Ambient,
    /// `lighting[i]`: N·L decides whether the light faces the point.
    Facing(usize),
    /// `blockers[i]` stood on the shadow ray.
    Blocker(usize),
    /// `lighting[i]`: diffuse and specular, scaled by visibility.
    LightTerms(usize),
    /// `refraction`: Snell's law, and whether it is total internal reflection.
    Snell,
    /// The ray was not traced: depth limit.
    Cut,
    /// The ray returns its colour.
    Return,
    /// The parent adds this ray's weighted colour.
    Accumulate,
    /// The root's colour becomes the pixel.
    Pixel,
}
