//! What one pixel's computation met, counted as the tracer goes: the numbers the
//! whole-image debug views show (the primary hit's depth and normal, the rays in the
//! pixel's tree, the lights that reach the primary hit). The same tracer paints the
//! image; this recorder only counts.

use super::{Cutoff, Hit, LightTerm, RayCounter, RayKind, Recorder};
use crate::geometry::Ray;
use glam::DVec3;

/// The survey of one pixel's tree.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Survey {
    /// Rays traced by kind, shadow rays included: the size of the pixel's tree, less
    /// the rays the depth limit cut.
    pub rays: RayCounter,
    /// The primary ray's nearest hit: its t and its unit normal (facing the eye).
    pub hit: Option<(f64, DVec3)>,
    /// Lights in front of the primary hit (N·L > 0): those RT_shade casts a shadow ray to.
    pub lights_facing: u32,
    /// Of those, the lights whose shadow ray lets some of their light through.
    pub lights_reaching: u32,
    /// Whether the primary hit's shading is over (a reflected or refracted ray began, or
    /// the pixel's next primary ray): later hits and lights belong to other rays.
    past_primary: bool,
}

impl Recorder for Survey {
    #[inline]
    fn begin_ray(&mut self, kind: RayKind, depth: u32, ray: &Ray, weight: f64) {
        // A pixel's next primary ray (anti-aliasing) ends the first one's shading too.
        let next_primary = kind == RayKind::Primary && self.rays.total() > 0;
        self.rays.begin_ray(kind, depth, ray, weight);
        if next_primary || matches!(kind, RayKind::Reflected | RayKind::Refracted) {
            self.past_primary = true;
        }
    }

    #[inline]
    fn cut(&mut self, kind: RayKind, depth: u32, weight: f64, cutoff: Cutoff) {
        self.rays.cut(kind, depth, weight, cutoff);
    }

    #[inline]
    fn nearest(&mut self, hit: Option<&Hit>) {
        // The primary ray's is the first: RT_trace finds it before any other ray begins.
        if self.rays.total() == 1 {
            self.hit = hit.map(|h| (h.t, h.normal));
        }
    }

    #[inline]
    fn light(&mut self, term: &LightTerm) {
        if !self.past_primary {
            self.lights_facing += 1;
            self.lights_reaching += u32::from(term.visibility > 0.0);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Survey;
    use crate::trace::trace_pixel;
    use crate::tree::{PixelRecording, Work};

    /// The survey agrees with the ray trees of the same pixel (one per primary ray), for
    /// every probe of every lesson.
    #[test]
    fn a_survey_counts_what_the_tree_records() {
        let mut checked = 0;
        for lesson in crate::lesson::all() {
            let scene = lesson.scene().unwrap();
            for probe in &scene.lesson.as_ref().unwrap().probes {
                let (x, y) = probe.pixel;
                let mut survey = Survey::default();
                let color = trace_pixel(&scene, x, y, &mut survey);
                let pixel = PixelRecording::of_pixel(&scene, x, y, Work::default());
                let tree = &pixel.samples[0].tree;
                assert_eq!(color, pixel.color);
                // The trees also list the rays the depth limit cut, which were not traced.
                let traced: usize = pixel
                    .samples
                    .iter()
                    .map(|s| s.tree.nodes().iter().filter(|n| n.outcome.traced()).count())
                    .sum();
                assert_eq!(survey.rays.total(), traced as u64, "{x},{y}");
                let root = &tree.root;
                assert_eq!(survey.hit, root.hit.map(|h| (h.t, h.normal)));
                // A light is faced when its shadow rays were cast (a distributed light
                // casts several), and reaches when any of them let light through.
                let lights: Vec<_> = root
                    .lighting
                    .iter()
                    .filter(|t| root.shadows.iter().any(|s| s.light == Some(t.light)))
                    .collect();
                let facing = lights.len() as u32;
                let reaching = lights.iter().filter(|t| t.visibility > 0.0).count() as u32;
                assert_eq!(
                    (survey.lights_facing, survey.lights_reaching),
                    (facing, reaching)
                );
                checked += 1;
            }
        }
        assert!(checked > 40);
    }
}
