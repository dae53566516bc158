//! What the tracer reports while it works. Every method is a no-op by default, so the
//! renderer's [`NoRecord`] compiles to nothing and the one tracer serves both the image
//! and its explanation.

use super::{Blocker, Cutoff, Hit, LightTerm, RayKind, Refraction};
use crate::geometry::{Ray, ShapeTest};
use glam::DVec3;

/// Receives the tracer's computation, in the order it happens.
#[allow(unused_variables)]
pub trait Recorder {
    /// A ray is about to be traced. `weight` is the coefficient its parent will scale
    /// its colour by (1 for primary and shadow rays).
    #[inline(always)]
    fn begin_ray(&mut self, kind: RayKind, depth: u32, ray: &Ray, weight: f64) {}

    /// The ray was tested against an object, or against triangle `triangle` (its index
    /// in the file) of a mesh (the object index of a mesh counts after the objects).
    #[inline(always)]
    fn object_test(&mut self, object: usize, triangle: Option<u32>, test: &ShapeTest) {}

    /// The bounding volume hierarchy tested this many boxes for the current ray (large
    /// scenes only; small ones test every object).
    #[inline(always)]
    fn boxes(&mut self, count: u32) {}

    /// RT_trace found the nearest hit, or nothing (then the ray returns the background).
    #[inline(always)]
    fn nearest(&mut self, hit: Option<&Hit>) {}

    /// RT_shade's first term: the global ambient light times the surface's ambient colour.
    #[inline(always)]
    fn ambient(&mut self, term: DVec3) {}

    /// RT_shade turns to a light; `n_dot_l` decides whether a shadow ray is cast.
    /// `face_n_dot_l`: on a smooth mesh, N·L with the face's own normal.
    #[inline(always)]
    fn light_start(&mut self, light: usize, n_dot_l: f64, face_n_dot_l: Option<f64>) {}

    /// A blocker on the current shadow ray, and the transmission it lets through.
    #[inline(always)]
    fn blocker(&mut self, blocker: &Blocker) {}

    /// The light's diffuse and specular terms, scaled by what its shadow ray let through.
    #[inline(always)]
    fn light(&mut self, term: &LightTerm) {}

    /// Snell's law at a transparent surface, computed before the reflected ray so that
    /// total internal reflection (and Fresnel) can pass the transmitted share to it.
    /// `inside` lists the transparent objects the ray travelled inside, outermost first.
    #[inline(always)]
    fn refraction(&mut self, bend: &Refraction, inside: &[usize]) {}

    /// A reflected or refracted ray that the depth limit or the weight limit stops from
    /// being traced.
    #[inline(always)]
    fn cut(&mut self, kind: RayKind, depth: u32, weight: f64, cutoff: Cutoff) {}

    /// The ray begun last is done and returns `color` (a shadow ray returns the light's
    /// colour scaled by its visibility).
    #[inline(always)]
    fn end_ray(&mut self, color: DVec3) {}

    /// Asked before each further ray (a light's shadow ray, a reflected or refracted
    /// ray): false stops the tracer, which then returns what it has so far. A recorder
    /// on a work budget, or whose work was called off, says so; the renderer's never.
    #[inline(always)]
    fn keep_going(&mut self) -> bool {
        true
    }
}

/// Records nothing: the renderer's recorder.
pub struct NoRecord;

impl Recorder for NoRecord {}

/// Counts the rays traced, by kind: the renderer's statistics, at the cost of an add.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RayCounter {
    /// Rays traced, indexed by `RayKind as usize`.
    pub counts: [u64; 4],
    /// Reflected and refracted rays not traced because their path weight fell below
    /// `min_weight` (each would have brought a subtree of its own).
    pub pruned: u64,
}

impl RayCounter {
    /// The rays of one kind.
    pub fn get(&self, kind: RayKind) -> u64 {
        self.counts[kind as usize]
    }

    /// Every ray.
    pub fn total(&self) -> u64 {
        self.counts.iter().sum()
    }

    /// Add another counter's counts (of another part of the image).
    pub fn add(&mut self, other: &RayCounter) {
        for (mine, theirs) in self.counts.iter_mut().zip(other.counts) {
            *mine += theirs;
        }
        self.pruned += other.pruned;
    }
}

impl Recorder for RayCounter {
    #[inline(always)]
    fn begin_ray(&mut self, kind: RayKind, _: u32, _: &Ray, _: f64) {
        self.counts[kind as usize] += 1;
    }

    #[inline(always)]
    fn cut(&mut self, _: RayKind, _: u32, _: f64, cutoff: Cutoff) {
        self.pruned += u64::from(cutoff == Cutoff::Weight);
    }
}
