//! Predict, then reveal: the answers to a lesson's questions, computed by the tracer when
//! asked (never written in the lesson file), and how close a student's guess came.

mod quote;
mod verdict;

pub use quote::{BadQuote, Quote, check_lesson, plain, plain_keeping, quotes, stale_in};

use crate::geometry::ShapeTest;
use crate::scene::{PathStep, Quantity, Question, Scene};
use crate::tree::{Outcome, RayNode, RayTree, Recording, Step, StepEvent, number, step_text};
use std::fmt;

/// The tracer's answer to a question.
#[derive(Clone, Debug, PartialEq)]
pub struct Answer {
    /// The number or word asked for.
    pub value: Value,
    /// Where it comes from: the step of the computation that produced it (1-based, as
    /// the step-through counts), and what that step did.
    pub step: Option<(usize, String)>,
}

/// An answer's value.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// A number, at full precision.
    Number(f64),
    /// A word: an outcome's name, such as `blocked` or `cut`.
    Word(String),
}

impl fmt::Display for Value {
    /// Full precision for numbers, so that a key read back is the answer itself.
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        match self {
            Value::Number(x) => write!(f, "{x}"),
            Value::Word(w) => f.write_str(w),
        }
    }
}

/// Why a question has no answer: the file asks for what its tree does not have.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("question about pixel {x},{y}, ray {ray}, {quantity}: {why}")]
pub struct Unanswerable {
    /// The question's pixel.
    pub x: u32,
    /// Its row.
    pub y: u32,
    /// The ray's path as written.
    pub ray: String,
    /// The quantity's name.
    pub quantity: &'static str,
    /// What is missing.
    pub why: String,
}

/// How a guess compares with the answer.
#[derive(Clone, Debug, PartialEq)]
pub enum Judgement {
    /// Within the tolerance (a word: the same word).
    Right,
    /// Outside it: by how much (None for words).
    Wrong(Option<f64>),
    /// The guess is not a number where a number was asked for.
    NotANumber,
    /// The guess is none of the words a ray's outcome is told in.
    NotAWord,
    /// The student asked for the answer without a prediction ([`NO_PREDICTION`]).
    NoPrediction,
}

/// What an answer shows as while it is kept: one width for every number and word, whose
/// length would tell 4.607 from 0.4607 and 9.623e-4, and hit from miss.
pub const BLANK: &str = "▒▒▒▒▒▒";

/// What a student types to see the answer without predicting it: a question that has
/// them stuck need not stop the quiz. It counts as not right.
pub const NO_PREDICTION: &str = "?";

/// The answer to `question`, traced in `scene` (the lesson's scene with the question's
/// `set` changes already made).
pub fn answer(scene: &Scene, question: &Question) -> Result<Answer, Unanswerable> {
    let (x, y) = question.pixel;
    answer_in(&Recording::of_pixel(scene, x, y), question)
}

/// The answer to `question` in `recording`, the tree of its pixel (of its first sample,
/// traced in full) already traced.
pub fn answer_in(recording: &Recording, question: &Question) -> Result<Answer, Unanswerable> {
    let (x, y) = question.pixel;
    let missing = |why: String| Unanswerable {
        x,
        y,
        ray: question.ray.to_string(),
        quantity: question.quantity.name(),
        why,
    };
    let node = find(&recording.tree, question).map_err(missing)?;
    let (value, event) = value(&recording.tree, node, question).map_err(missing)?;
    let step = step_of(recording, node.id, event);
    Ok(Answer {
        value,
        step: step.map(|(i, s)| (i + 1, step_text(&recording.tree, s))),
    })
}

impl Answer {
    /// How far a guess may be: the question's tolerance, or 1% of the answer (at least
    /// 1e-6), or none for a count.
    pub fn tolerance(&self, question: &Question) -> f64 {
        match (&self.value, question.tolerance) {
            (_, Some(t)) => t,
            (Value::Number(_), None) if question.quantity.counts() => 0.0,
            (Value::Number(x), None) => (x.abs() * verdict::DEFAULT_SHARE).max(1e-6),
            (Value::Word(_), None) => 0.0,
        }
    }

    /// The answer as the student reads it: four significant digits, and twelve; once,
    /// where the four give it whole (4 rays, a weight of 0.0625).
    pub fn shown(&self) -> String {
        match &self.value {
            Value::Number(x) => {
                let whole = crate::tree::precise(*x);
                verdict::exact(whole).unwrap_or_else(|| format!("{} ({whole})", number(*x)))
            }
            Value::Word(w) => w.clone(),
        }
    }
}

/// The ray the question names, in `tree`; what is missing if the tree does not have it.
pub fn find<'t>(tree: &'t RayTree, question: &Question) -> Result<&'t RayNode, String> {
    let mut node = &tree.root;
    for (depth, step) in question.ray.0.iter().enumerate() {
        let next = match step {
            PathStep::Reflected => node.reflected.as_deref(),
            PathStep::Refracted => node.refracted.as_deref(),
            PathStep::Shadow(name, sample) => {
                let light = tree.lights.iter().position(|l| l == name);
                node.shadows
                    .iter()
                    .find(|s| s.light == light && (s.sample == *sample || sample.is_none()))
            }
        };
        node = next.ok_or_else(|| {
            let path = crate::scene::RayPathSpec(question.ray.0[..=depth].to_vec());
            format!("the tree has no ray {path}")
        })?;
    }
    Ok(node)
}

/// The event of the step that computes each kind of quantity.
#[derive(Clone, Copy)]
enum Source {
    Test(usize),
    Nearest,
    Blocker(usize),
    Facing(usize),
    Light(usize),
    Snell,
    Spawn,
    Return,
    Pixel,
}

/// The value asked for, and the step it comes from.
fn value(tree: &RayTree, node: &RayNode, q: &Question) -> Result<(Value, Source), String> {
    use Quantity as Q;
    let number = |x: f64, source| Ok((Value::Number(x), source));
    match q.quantity {
        // With an object named: where the ray meets that object's plane (a flat object,
        // hit or not) or the root its test kept (a sphere).
        Q::T if q.object.is_some() => {
            let (index, test) = object_test(tree, node, q)?;
            let t = match test {
                ShapeTest::Plane(p) => p.t,
                ShapeTest::Disc(d) => d.plane.t,
                ShapeTest::Quad(quad) => quad.plane.t,
                ShapeTest::Triangle(tri) => tri.t,
                ShapeTest::Sphere(s) => s.t(),
            };
            t.map_or_else(
                || Err("the test found no t".into()),
                |t| number(t, Source::Test(index)),
            )
        }
        Q::T => match (&node.hit, first_blocker(node)) {
            (Some(hit), _) => number(hit.t, Source::Nearest),
            (None, Some((t, _))) => {
                let index = node.blockers.iter().position(|b| b.t == t).unwrap_or(0);
                number(t, Source::Blocker(index))
            }
            (None, None) => Err("the ray hit nothing and met no blocker".into()),
        },
        Q::A
        | Q::B
        | Q::C
        | Q::Discriminant
        | Q::T0
        | Q::T1
        | Q::Kept
        | Q::DDotN
        | Q::Distance
        | Q::Alpha
        | Q::Beta
        | Q::Determinant
        | Q::U
        | Q::V => {
            let (index, test) = object_test(tree, node, q)?;
            let source = Source::Test(index);
            let plane = match test {
                ShapeTest::Plane(p) => Some(p),
                ShapeTest::Disc(d) => Some(d.plane),
                ShapeTest::Quad(quad) => Some(quad.plane),
                ShapeTest::Sphere(_) | ShapeTest::Triangle(_) => None,
            };
            match (q.quantity, test, plane) {
                (Q::A, ShapeTest::Sphere(s), _) => number(s.a, source),
                (Q::B, ShapeTest::Sphere(s), _) => number(s.b, source),
                (Q::C, ShapeTest::Sphere(s), _) => number(s.c, source),
                (Q::Discriminant, ShapeTest::Sphere(s), _) => number(s.discriminant, source),
                (Q::T0 | Q::T1, ShapeTest::Sphere(s), _) => match s.roots {
                    Some([t0, t1]) => number(if q.quantity == Q::T0 { t0 } else { t1 }, source),
                    None => Err("the quadratic has no real roots (a miss)".into()),
                },
                (Q::Kept, ShapeTest::Sphere(s), _) => match (s.roots, s.kept) {
                    (Some(roots), Some(k)) => number(roots[k], source),
                    _ => Err("the test kept no root".into()),
                },
                (Q::Kept, ShapeTest::Triangle(tri), _) => tri
                    .accepted()
                    .map_or_else(|| Err("the test kept no t".into()), |t| number(t, source)),
                (Q::Determinant, ShapeTest::Triangle(tri), _) => number(tri.determinant, source),
                (Q::U | Q::V, ShapeTest::Triangle(tri), _) => {
                    let coordinate = if q.quantity == Q::U { tri.u } else { tri.v };
                    coordinate.map_or_else(
                        || Err(format!("the test stopped before {}", q.quantity.name())),
                        |x| number(x, source),
                    )
                }
                (Q::Kept, _, Some(p)) => p
                    .accepted()
                    .map_or_else(|| Err("the test kept no t".into()), |t| number(t, source)),
                (Q::DDotN, _, Some(p)) => number(p.d_dot_n, source),
                (Q::Distance, ShapeTest::Disc(d), _) => d.distance.map_or_else(
                    || Err("the ray is parallel to the disc".into()),
                    |x| number(x, source),
                ),
                (Q::Alpha | Q::Beta, ShapeTest::Quad(quad), _) => match quad.edges {
                    Some([alpha, beta]) => {
                        number(if q.quantity == Q::Alpha { alpha } else { beta }, source)
                    }
                    None => Err("the ray is parallel to the quad".into()),
                },
                _ => Err(format!(
                    "a {} test has no {}",
                    test.kind(),
                    q.quantity.name()
                )),
            }
        }
        Q::NDotL | Q::RDotV | Q::Visibility | Q::Diffuse(_) | Q::Specular(_)
            if node.kind == crate::trace::RayKind::Shadow =>
        {
            match q.quantity {
                Q::Visibility => number(node.visibility(), Source::Return),
                _ => {
                    Err("ask it of the ray whose hit the light shines on (with light = ...)".into())
                }
            }
        }
        Q::NDotL | Q::RDotV | Q::Visibility | Q::Diffuse(_) | Q::Specular(_) => {
            let name = q.light.as_deref().ok_or("name the light (light = ...)")?;
            let light = tree.lights.iter().position(|l| l == name);
            let (i, term) = node
                .lighting
                .iter()
                .enumerate()
                .find(|(_, t)| Some(t.light) == light)
                .ok_or_else(|| format!("the ray's hit has no terms of light {name}"))?;
            match q.quantity {
                // N·L is computed at the facing test, before (and whether or not) the terms.
                Q::NDotL => number(term.n_dot_l, Source::Facing(i)),
                Q::RDotV => number(term.r_dot_v, Source::Light(i)),
                Q::Diffuse(c) => number(term.diffuse[c], Source::Light(i)),
                Q::Specular(c) => number(term.specular[c], Source::Light(i)),
                _ => number(term.visibility, Source::Light(i)),
            }
        }
        Q::CosI | Q::Sin2T | Q::N1 | Q::N2 | Q::Reflectance => {
            let r = node
                .refraction
                .ok_or("the ray's hit is not transparent: no Snell's law")?;
            let x = match q.quantity {
                Q::CosI => r.cos_i,
                Q::Sin2T => r.sin2_t,
                Q::N1 => r.n1,
                Q::N2 => r.n2,
                _ => r
                    .reflectance
                    .ok_or("the material has no Fresnel (fresnel = true)")?,
            };
            number(x, Source::Snell)
        }
        Q::Direction(axis) => node.direction.map_or_else(
            || Err("the ray was not traced".into()),
            |d| number(d[axis], Source::Spawn),
        ),
        Q::Weight => number(node.weight, Source::Spawn),
        Q::PathWeight => number(node.path_weight, Source::Spawn),
        Q::Red => number(node.color.x, Source::Return),
        Q::Green => number(node.color.y, Source::Return),
        Q::Blue => number(node.color.z, Source::Return),
        // The step that decided it: the nearest hit (or none), the blocker that
        // stopped or dimmed the light last, else the ray's return.
        Q::Outcome => {
            let source = match node.outcome {
                Outcome::Hit | Outcome::Miss => Source::Nearest,
                Outcome::Blocked | Outcome::Attenuated if !node.blockers.is_empty() => {
                    Source::Blocker(node.blockers.len() - 1)
                }
                _ => Source::Return,
            };
            Ok((Value::Word(node.outcome.name().to_string()), source))
        }
        Q::Rays => number(tree.nodes().len() as f64, Source::Pixel),
        Q::Samples => number(tree.sample.map_or(1, |s| s.count) as f64, Source::Pixel),
        Q::SampleWeight => number(tree.sample.map_or(1.0, |s| s.place.weight), Source::Pixel),
        Q::Boxes => node.boxes.map_or_else(
            || Err("the scene is small: no boxes were tested".into()),
            |b| number(f64::from(b), Source::Nearest),
        ),
    }
}

/// A shadow ray's nearest blocker: its t and object.
fn first_blocker(node: &RayNode) -> Option<(f64, usize)> {
    node.blockers
        .iter()
        .map(|b| (b.t, b.object))
        .min_by(|a, b| a.0.total_cmp(&b.0))
}

/// The test of the question's object (by default the one the ray hit, or a shadow
/// ray's first blocker): the last one the ray made of it.
fn object_test(tree: &RayTree, node: &RayNode, q: &Question) -> Result<(usize, ShapeTest), String> {
    let object = match &q.object {
        Some(name) => tree.objects.iter().position(|o| o == name),
        None => node
            .hit
            .map(|h| h.object)
            .or_else(|| first_blocker(node).map(|(_, o)| o)),
    }
    .ok_or("the ray hit nothing: name the object (object = ...)")?;
    node.tests
        .iter()
        .enumerate()
        .rev()
        .find(|(_, t)| t.object == object)
        .map(|(i, t)| (i, t.test))
        .ok_or_else(|| format!("the ray made no test of {}", tree.object_name(object)))
}

/// The step of `node` that computed the quantity (of the whole tree, for its size).
fn step_of(recording: &Recording, node: usize, source: Source) -> Option<(usize, &Step)> {
    let computes = |event: StepEvent| match (source, event) {
        (Source::Test(i), StepEvent::Test(j))
        | (Source::Blocker(i), StepEvent::Blocker(j))
        | (Source::Facing(i), StepEvent::Facing(j))
        | (Source::Light(i), StepEvent::LightTerms(j)) => i == j,
        (Source::Nearest, StepEvent::Nearest)
        | (Source::Snell, StepEvent::Snell)
        | (Source::Spawn, StepEvent::Spawn | StepEvent::Begin)
        | (Source::Return, StepEvent::Return | StepEvent::Cut)
        | (Source::Pixel, StepEvent::Pixel) => true,
        _ => false,
    };
    recording
        .steps
        .iter()
        .enumerate()
        .find(|(_, s)| (s.node == node || matches!(source, Source::Pixel)) && computes(s.event))
}

/// Whether the number `written` (a decimal, perhaps with an exponent) is `x` rounded to
/// the digits written: within half its last digit. A whole number without decimals
/// stands for many things, so it must be `x` exactly.
pub fn rounds_to(written: &str, x: f64) -> bool {
    let Ok(value) = written.parse::<f64>() else {
        return false;
    };
    let mantissa = written.split(['e', 'E']).next().unwrap_or(written);
    let decimals = mantissa.split('.').nth(1).map_or(0, str::len) as i32;
    let exponent: i32 = written
        .split(['e', 'E'])
        .nth(1)
        .and_then(|e| e.parse().ok())
        .unwrap_or(0);
    if decimals == 0 && exponent == 0 {
        return value == x;
    }
    let half_digit = 0.5 * 10f64.powi(exponent - decimals);
    (value - x).abs() <= half_digit * (1.0 + 1e-9)
}
