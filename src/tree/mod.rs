//! The binary ray tree of one pixel (the paper's Figure 7), built by [`TreeRecorder`]
//! from the tracer's own computation, and its text and Graphviz forms (the tree derives
//! serde's traits for JSON), the step-through of its computation and the comparison of
//! two trees.

mod details;
mod diff;
mod dot;
mod format;
mod light;
mod path;
mod pixel;
mod recorder;
mod shadow;
mod share;
mod step;
mod text;

pub use details::node_details;
pub use diff::{Mark, PairedRay, SIDE_BY_SIDE, TreeDiff, diff_recordings, pair_rays};
pub use dot::to_dot;
pub use format::{number, precise, vector};
pub use path::{Branch, RayPath};
pub use pixel::{PixelRecording, PixelSample};
pub use recorder::{MAX_NODES, MAX_TESTS, TreeRecorder, Work};
pub use step::{PSEUDO_CODE, Step, StepEvent, step_text};
pub use text::{light_group_summary, node_summary, node_summary_without_depth, ray_label, to_text};

use crate::geometry::Ray;
use crate::geometry::ShapeTest;
use crate::printable;
use crate::scene::{Scene, ShadowPolicy};
use crate::trace::{Blocker, Hit, LightTerm, RayKind, Refraction, trace_ray};
use glam::DVec3;
use serde::{Deserialize, Serialize};
use std::borrow::Cow;

/// One pixel's ray tree.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RayTree {
    /// The pixel, in full-resolution image coordinates.
    pub pixel: [u32; 2],
    /// The image size the pixel belongs to.
    pub image: [u32; 2],
    /// Object names, indexed by the `object` fields below.
    pub objects: Vec<String>,
    /// Light names, indexed by the `light` fields below.
    pub lights: Vec<String>,
    /// The scene's recursion limit.
    pub max_depth: u32,
    /// The scene's weight limit: rays whose path weight falls below it are not traced.
    #[serde(default)]
    pub min_weight: f64,
    /// The scene's shadow policy: with `off` no shadow rays are cast.
    pub shadows: ShadowPolicy,
    /// True when the tree reached [`MAX_NODES`] rays or [`MAX_TESTS`] object tests: the
    /// tracer went on (the colour is exact) but later rays or tests are not listed.
    pub truncated: bool,
    /// True when the tracer stopped before the pixel's computation ended, because the
    /// recording's work budget was spent (see [`Work`]): later rays were not traced and
    /// the colour is not the image's.
    #[serde(default)]
    pub unfinished: bool,
    /// With anti-aliasing, which of the pixel's primary rays this tree is of; None for
    /// a pixel of one ray.
    #[serde(default)]
    pub sample: Option<PixelSample>,
    /// The primary ray.
    pub root: RayNode,
}

/// A ray of the tree and everything the tracer did with it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RayNode {
    /// Position in the order the tracer began its rays (a pre-order walk of the tree).
    pub id: usize,
    /// Primary, shadow, reflected or refracted.
    pub kind: RayKind,
    /// 1 for the primary ray; a child is one deeper (shadow rays share their parent's).
    pub depth: u32,
    /// The coefficient the parent scales this ray's colour by.
    pub weight: f64,
    /// The product of the weights from the root: what this ray's colour counts for in
    /// the pixel (the weight limit compares it with `min_weight`).
    #[serde(default = "one")]
    pub path_weight: f64,
    /// None for a ray cut by the depth limit: it was never built.
    pub origin: Option<DVec3>,
    /// The direction as traced (not normalised for primary and shadow rays).
    pub direction: Option<DVec3>,
    /// For a shadow ray, the light it runs to.
    pub light: Option<usize>,
    /// For a shadow ray to a distributed light, which of its N × N rays this is (0 first).
    #[serde(default)]
    pub sample: Option<u32>,
    /// Every object test, in the order the tracer made them.
    pub tests: Vec<ObjectTest>,
    /// Boxes of the bounding volume hierarchy tested (large scenes only).
    pub boxes: Option<u32>,
    /// What became of the ray.
    pub outcome: Outcome,
    /// The nearest hit, for a ray that hit.
    pub hit: Option<Hit>,
    /// For a hit on a triangle of a smooth mesh: the normals at its corners a, b and c,
    /// which the normal it is shaded by interpolates.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub corner_normals: Option<[DVec3; 3]>,
    /// For a hit on a triangle of a smooth mesh that is shaded flat, by its own normal:
    /// the file gives no usable normal at some corner of its face (or none at all).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub shaded_flat: bool,
    /// RT_shade's ambient term, for a ray that hit.
    pub ambient: Option<DVec3>,
    /// Each light's terms, for a ray that hit, in the order of the scene's lights.
    pub lighting: Vec<LightTerm>,
    /// The shadow rays cast from this ray's hit point.
    pub shadows: Vec<RayNode>,
    /// For a shadow ray, what stood between the point and the light.
    pub blockers: Vec<Blocker>,
    /// Snell's law at this ray's hit, when the surface transmits.
    pub refraction: Option<Refraction>,
    /// At a transparent hit: the transparent objects the ray travelled inside, outermost
    /// first, which gave n1 (empty: air).
    #[serde(default)]
    pub inside: Vec<usize>,
    /// The reflected child.
    pub reflected: Option<Box<RayNode>>,
    /// The refracted child.
    pub refracted: Option<Box<RayNode>>,
    /// The colour returned to the parent (before the weight). For a shadow ray: the
    /// light's colour times the share that got through.
    pub color: DVec3,
}

/// One object test of a ray.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ObjectTest {
    /// The object, an index into the tree's `objects`.
    pub object: usize,
    /// For a mesh: the triangle tested, by its index among the file's triangles.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub triangle: Option<u32>,
    /// Every number the test computed.
    pub test: ShapeTest,
}

/// What became of a ray.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Outcome {
    /// The ray hit an object.
    Hit,
    /// Nothing was hit: the ray returns the background.
    Miss,
    /// Not traced: the parent was at the maximum depth.
    Cut,
    /// Not traced: its path weight was below the scene's `min_weight`.
    Pruned,
    /// A shadow ray that reached its light.
    Clear,
    /// A shadow ray stopped entirely.
    Blocked,
    /// A shadow ray through transparent blockers: some light arrives.
    Attenuated,
}

impl Outcome {
    /// Every outcome, as the quiz takes their names for answers: one added to the enum
    /// is to be added here, or its rays' outcome could not be answered.
    pub const ALL: [Outcome; 7] = [
        Outcome::Hit,
        Outcome::Miss,
        Outcome::Cut,
        Outcome::Pruned,
        Outcome::Clear,
        Outcome::Blocked,
        Outcome::Attenuated,
    ];

    /// Whether the ray was traced (not cut by the depth or the weight limit).
    pub fn traced(self) -> bool {
        !matches!(self, Outcome::Cut | Outcome::Pruned)
    }

    /// The outcome's one-word name, as the JSON form writes it.
    pub fn name(self) -> &'static str {
        match self {
            Outcome::Hit => "hit",
            Outcome::Miss => "miss",
            Outcome::Cut => "cut",
            Outcome::Pruned => "pruned",
            Outcome::Clear => "clear",
            Outcome::Blocked => "blocked",
            Outcome::Attenuated => "attenuated",
        }
    }

    /// The outcome in words.
    pub fn describe(self) -> &'static str {
        match self {
            Outcome::Hit => "hit",
            Outcome::Miss => "miss",
            Outcome::Cut => "cut by max depth",
            Outcome::Pruned => "cut by weight",
            Outcome::Clear => "clear",
            Outcome::Blocked => "blocked",
            Outcome::Attenuated => "attenuated",
        }
    }
}

fn one() -> f64 {
    1.0
}

/// A pixel's tree and the steps that built it, in order.
#[derive(Clone, Debug, PartialEq)]
pub struct Recording {
    /// The tree.
    pub tree: RayTree,
    /// The steps of its computation, in order.
    pub steps: Vec<Step>,
    /// What each ray brings to the pixel, by ray id ([`RayTree::shares`]).
    pub shares: Vec<DVec3>,
}

impl Recording {
    /// Trace pixel (x, y) of the scene's image with the tree recorder: its tree, or
    /// with anti-aliasing the tree of its first primary ray ([`PixelRecording`] has
    /// them all).
    pub fn of_pixel(scene: &Scene, x: u32, y: u32) -> Recording {
        Recording::of_pixel_within(scene, x, y, Work::default())
    }

    /// [`Recording::of_pixel`] within the limits of `work`.
    pub fn of_pixel_within(scene: &Scene, x: u32, y: u32, work: Work) -> Recording {
        let mut pixel = PixelRecording::of_pixel(scene, x, y, work);
        pixel.samples.swap_remove(0)
    }

    /// Trace any ray as if it were a primary ray (depth 1), for experiments and tests
    /// that start a ray where no pixel does; the tree's pixel is reported as 0,0.
    pub fn of_ray(scene: &Scene, ray: &Ray) -> Recording {
        let mut recorder = TreeRecorder::new(scene);
        trace_ray(scene, ray, &mut recorder);
        recorder.finish([0, 0])
    }
}

impl RayTree {
    /// The tree of pixel (x, y) of the scene's image.
    pub fn of_pixel(scene: &Scene, x: u32, y: u32) -> RayTree {
        Recording::of_pixel(scene, x, y).tree
    }

    /// Every node, parents before children, in the order the tracer began them.
    pub fn nodes(&self) -> Vec<&RayNode> {
        let mut out = Vec::new();
        self.root.walk(&mut out);
        out
    }

    /// The node with this id.
    pub fn node(&self, id: usize) -> Option<&RayNode> {
        self.root.find(id)
    }

    /// The name of object `index` ("?" for none), safe to print: every text form of the
    /// tree names objects through here, so no control character in a name reaches a
    /// terminal or a figure (the JSON form keeps names as they are).
    pub fn object_name(&self, index: usize) -> Cow<'_, str> {
        self.objects
            .get(index)
            .map_or(Cow::Borrowed("?"), |name| printable::line(name))
    }

    /// The name of an object, or of a mesh's triangle (`terrain[41]`), safe to print.
    pub fn part_name(&self, object: usize, triangle: Option<u32>) -> Cow<'_, str> {
        match triangle {
            None => self.object_name(object),
            Some(k) => Cow::Owned(format!("{}[{k}]", self.object_name(object))),
        }
    }

    /// The name of light `index` ("?" for none), safe to print like
    /// [`RayTree::object_name`].
    pub fn light_name(&self, index: usize) -> Cow<'_, str> {
        self.lights
            .get(index)
            .map_or(Cow::Borrowed("?"), |name| printable::line(name))
    }
}

impl RayNode {
    /// For a shadow ray, the share of its light that arrives: the product of what each
    /// blocker lets through (1 with no blocker).
    pub fn visibility(&self) -> f64 {
        self.blockers.iter().map(|b| b.transmission).product()
    }

    /// The mesh triangles this ray met, as (object, triangle): the one it hit, or for a
    /// shadow ray those in the way of its light, in the order met.
    pub fn mesh_triangles(&self) -> impl Iterator<Item = (usize, u32)> + '_ {
        let hit = self.hit.map(|h| (h.object, h.triangle));
        let blockers = self.blockers.iter().map(|b| (b.object, b.triangle));
        hit.into_iter()
            .chain(blockers)
            .filter_map(|(object, triangle)| Some((object, triangle?)))
    }

    /// For a ray that hit no mesh triangle (not a shadow ray, whose own surface is
    /// among those it tests), the triangles it was tested against, all missed, as
    /// (object, triangle), in the order tested: where it went through a mesh's hole,
    /// between its triangles, or past its edge (or hit an object before them all).
    pub fn mesh_triangles_missed(&self) -> impl Iterator<Item = (usize, u32)> + '_ {
        let looked = self.kind != RayKind::Shadow && self.mesh_triangles().next().is_none();
        self.tests
            .iter()
            .filter(move |_| looked)
            .filter_map(|t| Some((t.object, t.triangle?)))
    }

    /// The children in the order they were traced: shadow rays, reflected, refracted.
    pub fn children(&self) -> impl Iterator<Item = &RayNode> {
        self.shadows
            .iter()
            .chain(self.reflected.as_deref())
            .chain(self.refracted.as_deref())
    }

    fn walk<'a>(&'a self, out: &mut Vec<&'a RayNode>) {
        out.push(self);
        for child in self.children() {
            child.walk(out);
        }
    }

    fn find(&self, id: usize) -> Option<&RayNode> {
        if self.id == id {
            return Some(self);
        }
        // Ids grow in pre-order: the subtree holding `id` is the last child starting at or before it.
        self.children()
            .take_while(|c| c.id <= id)
            .last()
            .and_then(|c| c.find(id))
    }
}
