use super::step::line;
use super::{ObjectTest, Outcome, RayNode, RayTree, Recording, Step, StepEvent};
use crate::geometry::{Ray, ShapeTest};
use crate::scene::{LightShape, Scene};
use crate::trace::{Blocker, Cutoff, Hit, LightTerm, RayKind, Recorder, Refraction};
use glam::DVec3;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

/// The most rays one tree keeps. Past it the tracer goes on (the colour stays exact)
/// but the tree is marked truncated. Depth 16 with a mirror and a glass surface at every
/// hit could otherwise ask for 2^17 rays and their shadow rays.
pub const MAX_NODES: usize = 20_000;

/// The most object tests one tree keeps, over all its rays: a ray in a large scene whose
/// objects all overlap could otherwise record every object at every depth.
pub const MAX_TESTS: usize = 200_000;

/// Limits on the work of one recording, and a way to follow it and call it off from
/// another thread (the inspector's worker): a pixel whose tree would take minutes stops
/// at its budget instead.
#[derive(Clone, Copy, Debug, Default)]
pub struct Work<'a> {
    /// The most rays to trace, shadow rays included; None: no limit.
    pub budget: Option<u64>,
    /// Set from outside to stop the tracer before its next ray.
    pub cancel: Option<&'a AtomicBool>,
    /// The rays traced so far, brought up to date every few thousand rays.
    pub traced: Option<&'a AtomicU64>,
}

/// How often the rays traced are published to [`Work::traced`].
const PUBLISH_EVERY: u64 = 4096;

/// Builds the ray tree of one pixel from the tracer's calls.
pub struct TreeRecorder<'s> {
    scene: &'s Scene,
    work: Work<'s>,
    /// Rays begun, shadow rays included.
    rays: u64,
    /// The tracer was told to stop: the budget was spent or the work called off.
    stopped: bool,
    /// The rays begun and not yet ended, innermost last.
    open: Vec<RayNode>,
    root: Option<RayNode>,
    next_id: usize,
    steps: Vec<Step>,
    tests: usize,
    /// How many begun rays are being skipped because the tree is full.
    skipping: usize,
    truncated: bool,
}

impl<'s> TreeRecorder<'s> {
    /// A recorder for a pixel of `scene`, with no limit on its work.
    pub fn new(scene: &'s Scene) -> Self {
        TreeRecorder::within(scene, Work::default())
    }

    /// A recorder that stops the tracer once `work` says so.
    pub fn within(scene: &'s Scene, work: Work<'s>) -> Self {
        TreeRecorder {
            scene,
            work,
            rays: 0,
            stopped: false,
            open: Vec::new(),
            root: None,
            next_id: 0,
            steps: Vec::new(),
            tests: 0,
            skipping: 0,
            truncated: false,
        }
    }

    /// The finished tree of `pixel`. Call after the tracer returned.
    pub fn finish(mut self, pixel: [u32; 2]) -> Recording {
        let root = self
            .root
            .take()
            .expect("the tracer ends every ray it begins");
        self.steps.push(Step {
            node: root.id,
            line: line::PIXEL,
            event: StepEvent::Pixel,
        });
        let scene = self.scene;
        let tree = RayTree {
            pixel,
            image: [scene.camera.width, scene.camera.height],
            objects: (0..scene.object_count())
                .map(|i| scene.object_name(i).to_string())
                .collect(),
            lights: scene.lights.iter().map(|l| l.name.clone()).collect(),
            max_depth: scene.settings.max_depth,
            min_weight: scene.settings.min_weight,
            shadows: scene.settings.shadows,
            truncated: self.truncated,
            unfinished: self.stopped,
            sample: None,
            root,
        };
        Recording {
            shares: tree.shares(),
            tree,
            steps: self.steps,
        }
    }

    fn step(&mut self, line: usize, event: StepEvent) {
        if let Some(node) = self.open.last() {
            let node = node.id;
            self.steps.push(Step { node, line, event });
        }
    }

    /// The innermost open ray, unless the tree is full and rays are being skipped.
    fn current(&mut self) -> Option<&mut RayNode> {
        if self.skipping > 0 {
            return None;
        }
        self.open.last_mut()
    }

    fn new_node(&mut self, kind: RayKind, depth: u32, weight: f64) -> RayNode {
        let id = self.next_id;
        self.next_id += 1;
        let above = self.open.last().map_or(1.0, |parent| parent.path_weight);
        RayNode {
            id,
            kind,
            depth,
            weight,
            path_weight: above * weight,
            origin: None,
            direction: None,
            light: None,
            sample: None,
            tests: Vec::new(),
            boxes: None,
            outcome: Outcome::Miss,
            hit: None,
            corner_normals: None,
            shaded_flat: false,
            ambient: None,
            lighting: Vec::new(),
            shadows: Vec::new(),
            blockers: Vec::new(),
            refraction: None,
            inside: Vec::new(),
            reflected: None,
            refracted: None,
            color: DVec3::ZERO,
        }
    }

    /// Hang a finished ray on the ray now innermost, or make it the root.
    fn attach(&mut self, node: RayNode) {
        let Some(parent) = self.open.last_mut() else {
            self.root = Some(node);
            return;
        };
        match node.kind {
            RayKind::Shadow => parent.shadows.push(node),
            RayKind::Reflected => parent.reflected = Some(Box::new(node)),
            RayKind::Refracted => parent.refracted = Some(Box::new(node)),
            RayKind::Primary => unreachable!("a primary ray has no parent"),
        }
    }

    fn full(&self) -> bool {
        self.next_id >= MAX_NODES
    }
}

impl Recorder for TreeRecorder<'_> {
    fn keep_going(&mut self) -> bool {
        if !self.stopped {
            let spent = self.work.budget.is_some_and(|b| self.rays >= b);
            let called_off = self.work.cancel.is_some_and(|c| c.load(Ordering::Relaxed));
            self.stopped = spent || called_off;
        }
        !self.stopped
    }

    fn begin_ray(&mut self, kind: RayKind, depth: u32, ray: &Ray, weight: f64) {
        self.rays += 1;
        if let Some(traced) = self.work.traced
            && self.rays.is_multiple_of(PUBLISH_EVERY)
        {
            traced.store(self.rays, Ordering::Relaxed);
        }
        if self.skipping > 0 || self.full() {
            self.skipping += 1;
            self.truncated = true;
            return;
        }
        let mut node = self.new_node(kind, depth, weight);
        node.origin = Some(ray.origin);
        node.direction = Some(ray.direction);
        if kind == RayKind::Shadow {
            let parent = self.open.last();
            let light = parent
                .and_then(|parent| parent.lighting.last())
                .map(|term| term.light);
            // A distributed light's shadow rays are numbered in the order they were cast.
            node.sample = light
                .filter(|&l| self.scene.lights[l].shape != LightShape::Point)
                .map(|l| {
                    let cast = parent.map_or(0, |p| {
                        p.shadows.iter().filter(|s| s.light == Some(l)).count()
                    });
                    cast as u32
                });
            node.light = light;
            node.outcome = Outcome::Clear;
        }
        let id = node.id;
        let spawn_line = match kind {
            RayKind::Reflected => Some(line::REFLECTED_RAY),
            RayKind::Refracted => Some(line::REFRACTED_RAY),
            _ => None,
        };
        self.open.push(node);
        if let Some(spawn_line) = spawn_line {
            self.steps.push(Step {
                node: id,
                line: spawn_line,
                event: StepEvent::Spawn,
            });
        }
        // A shadow ray is built at line 12 (`sRay = ...`, the light's step) and traced
        // by line 14, which computes how much of the light it lets through.
        let begin_line = if kind == RayKind::Shadow {
            line::BLOCKED
        } else {
            line::TRACE
        };
        self.step(begin_line, StepEvent::Begin);
    }

    fn object_test(&mut self, object: usize, triangle: Option<u32>, test: &ShapeTest) {
        if self.skipping > 0 {
            return;
        }
        if self.tests >= MAX_TESTS {
            self.truncated = true;
            return;
        }
        self.tests += 1;
        let Some(node) = self.current() else { return };
        node.tests.push(ObjectTest {
            object,
            triangle,
            test: *test,
        });
        let (index, shadow) = (node.tests.len() - 1, node.kind == RayKind::Shadow);
        let test_line = if shadow { line::BLOCKED } else { line::NEAREST };
        self.step(test_line, StepEvent::Test(index));
    }

    fn boxes(&mut self, count: u32) {
        if let Some(node) = self.current() {
            node.boxes = Some(count);
        }
    }

    fn nearest(&mut self, hit: Option<&Hit>) {
        let scene = self.scene;
        let Some(node) = self.current() else { return };
        node.hit = hit.copied();
        node.corner_normals = hit
            .filter(|hit| hit.face_normal.is_some())
            .and_then(|hit| scene.corner_normals(hit.object, hit.triangle?));
        node.shaded_flat = hit.is_some_and(|hit| {
            hit.triangle
                .is_some_and(|k| scene.shaded_flat(hit.object, k))
        });
        node.outcome = if hit.is_some() {
            Outcome::Hit
        } else {
            Outcome::Miss
        };
        let nearest_line = if hit.is_some() {
            line::NORMAL
        } else {
            line::BACKGROUND
        };
        self.step(nearest_line, StepEvent::Nearest);
    }

    fn ambient(&mut self, term: DVec3) {
        let Some(node) = self.current() else { return };
        node.ambient = Some(term);
        self.step(line::AMBIENT, StepEvent::Ambient);
    }

    fn light_start(&mut self, light: usize, n_dot_l: f64, face_n_dot_l: Option<f64>) {
        let distributed = self.scene.lights[light].shape != LightShape::Point;
        let samples = self.scene.lights[light].shadow_rays();
        let Some(node) = self.current() else { return };
        // Filled in by `light` when the light faces the point.
        node.lighting.push(LightTerm {
            light,
            n_dot_l,
            face_n_dot_l,
            visibility: 0.0,
            samples,
            r_dot_v: 0.0,
            diffuse: DVec3::ZERO,
            specular: DVec3::ZERO,
        });
        let index = node.lighting.len() - 1;
        // The tracer builds the direction to the light (the pseudo-code's sRay), then
        // tests it against the normal: two lines, in the pseudo-code's order.
        let ray_line = if distributed {
            line::LIGHT_SAMPLES
        } else {
            line::SHADOW_RAY
        };
        self.step(ray_line, StepEvent::LightRay(index));
        self.step(line::FACING, StepEvent::Facing(index));
    }

    fn blocker(&mut self, blocker: &Blocker) {
        let Some(node) = self.current() else { return };
        node.blockers.push(*blocker);
        let visibility = node.visibility();
        // Named by what arrives: a blocker that lets all light through leaves it clear.
        node.outcome = if visibility == 0.0 {
            Outcome::Blocked
        } else if visibility < 1.0 {
            Outcome::Attenuated
        } else {
            Outcome::Clear
        };
        let index = node.blockers.len() - 1;
        self.step(line::BLOCKED, StepEvent::Blocker(index));
    }

    fn light(&mut self, term: &LightTerm) {
        let Some(node) = self.current() else { return };
        let Some(slot) = node.lighting.last_mut() else {
            return;
        };
        *slot = *term;
        let index = node.lighting.len() - 1;
        self.step(line::LIGHT_TERMS, StepEvent::LightTerms(index));
    }

    fn refraction(&mut self, bend: &Refraction, inside: &[usize]) {
        let Some(node) = self.current() else { return };
        node.refraction = Some(*bend);
        node.inside = inside.to_vec();
        self.step(line::SNELL, StepEvent::Snell);
    }

    fn cut(&mut self, kind: RayKind, depth: u32, weight: f64, cutoff: Cutoff) {
        if self.current().is_none() || self.full() {
            self.truncated |= self.full();
            return;
        }
        let mut node = self.new_node(kind, depth, weight);
        let (outcome, cut_line) = match cutoff {
            Cutoff::Depth => (Outcome::Cut, line::DEPTH_LIMIT),
            Cutoff::Weight => (Outcome::Pruned, line::WEIGHT_LIMIT),
        };
        node.outcome = outcome;
        self.steps.push(Step {
            node: node.id,
            line: cut_line,
            event: StepEvent::Cut,
        });
        self.attach(node);
    }

    fn end_ray(&mut self, color: DVec3) {
        if self.skipping > 0 {
            self.skipping -= 1;
            return;
        }
        let Some(mut node) = self.open.pop() else {
            return;
        };
        node.color = color;
        let return_line = match node.outcome {
            Outcome::Miss => line::BACKGROUND,
            Outcome::Hit => line::RETURN,
            _ => line::BLOCKED,
        };
        let (id, kind) = (node.id, node.kind);
        self.steps.push(Step {
            node: id,
            line: return_line,
            event: StepEvent::Return,
        });
        let add_line = match kind {
            RayKind::Reflected => Some(line::ADD_REFLECTED),
            RayKind::Refracted => Some(line::ADD_REFRACTED),
            _ => None,
        };
        // The parent adds the child's share: the step is the parent's.
        if let Some(add_line) = add_line
            && let Some(parent) = self.open.last()
        {
            self.steps.push(Step {
                node: parent.id,
                line: add_line,
                event: StepEvent::Accumulate(id),
            });
        }
        self.attach(node);
    }
}
