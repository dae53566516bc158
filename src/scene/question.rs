//! A lesson's predict-then-reveal questions, as the file asks them: a pixel, a ray of
//! its tree, a quantity of that ray, changes to make first. The answer is never in the
//! file: the tracer computes it when asked (`raytree::quiz`).

use super::overrides::Override;
use super::read::Locator;
use super::spec::QuestionSpec;
use super::{Light, SceneError};
use std::fmt;
use std::ops::Range;
use std::str::FromStr;

/// One question of a lesson.
#[derive(Clone, Debug, PartialEq)]
pub struct Question {
    /// Its number among the lesson's questions as written, from 1 (one left out counts;
    /// 0 for a question a quoted number makes). The quiz numbers those it asks anew.
    pub number: usize,
    /// The question in words, as the student reads it.
    pub ask: String,
    /// The pixel whose tree holds the ray.
    pub pixel: (u32, u32),
    /// The ray, by its path from the primary ray.
    pub ray: RayPathSpec,
    /// What of the ray is asked for.
    pub quantity: Quantity,
    /// For a quantity of an object test (a root, the discriminant...), the object
    /// tested; None: the object the ray hit (for a shadow ray, its first blocker).
    pub object: Option<String>,
    /// For a quantity of a light's terms at the ray's hit (N·L, visibility...), the
    /// light; None for a shadow ray, whose own light it is.
    pub light: Option<String>,
    /// Changes made to the scene before tracing, in `--set` form.
    pub set: Vec<Override>,
    /// How far a numeric answer may be from the tracer's; None: 1% of it (at least
    /// 1e-6).
    pub tolerance: Option<f64>,
    /// Where its `ray` (or, without one, its `pixel`) is written in the scene's text, for
    /// a message that the tracer cannot answer it; empty for a question a quoted number
    /// of a lesson's text makes.
    pub written: Range<usize>,
}

/// A ray named by its path: `primary.refracted.shadow[sun]`, `primary.reflected`,
/// `primary.shadow[tube#3]` (the fourth of a distributed light's rays).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RayPathSpec(pub Vec<PathStep>);

/// One branch of a [`RayPathSpec`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum PathStep {
    /// The reflected child.
    Reflected,
    /// The refracted child.
    Refracted,
    /// The shadow ray to the light of this name, and which of a distributed light's.
    Shadow(String, Option<u32>),
}

impl FromStr for RayPathSpec {
    type Err = String;

    fn from_str(text: &str) -> Result<Self, String> {
        let mut parts = text.split('.');
        if parts.next() != Some("primary") {
            return Err(format!(
                "expected a ray path starting at primary, such as primary.refracted.shadow[sun], found \"{text}\""
            ));
        }
        let steps = parts
            .map(|part| match part {
                "reflected" => Ok(PathStep::Reflected),
                "refracted" => Ok(PathStep::Refracted),
                _ => {
                    let light = part
                        .strip_prefix("shadow[")
                        .and_then(|rest| rest.strip_suffix(']'))
                        .filter(|name| !name.is_empty())
                        .ok_or_else(|| {
                            format!(
                                "expected reflected, refracted or shadow[LIGHT] in a ray path, found \"{part}\""
                            )
                        })?;
                    Ok(match light.rsplit_once('#') {
                        Some((name, k)) if k.parse::<u32>().is_ok() => {
                            PathStep::Shadow(name.to_string(), k.parse().ok())
                        }
                        _ => PathStep::Shadow(light.to_string(), None),
                    })
                }
            })
            .collect::<Result<Vec<_>, String>>()?;
        if steps
            .iter()
            .rev()
            .skip(1)
            .any(|s| matches!(s, PathStep::Shadow(..)))
        {
            return Err(format!(
                "expected a shadow ray only at the end of a ray path (it has no children), found \"{text}\""
            ));
        }
        Ok(RayPathSpec(steps))
    }
}

impl fmt::Display for RayPathSpec {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("primary")?;
        for step in &self.0 {
            match step {
                PathStep::Reflected => f.write_str(".reflected")?,
                PathStep::Refracted => f.write_str(".refracted")?,
                PathStep::Shadow(light, None) => write!(f, ".shadow[{light}]")?,
                PathStep::Shadow(light, Some(k)) => write!(f, ".shadow[{light}#{k}]")?,
            }
        }
        Ok(())
    }
}

/// What a question asks of a ray.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    /// The hit's t (a shadow ray: its first blocker's).
    T,
    /// The sphere quadratic's a = d·d.
    A,
    /// b = 2 d·(o − c).
    B,
    /// c = |o − c|² − r².
    C,
    /// b² − 4ac.
    Discriminant,
    /// The smaller root.
    T0,
    /// The larger root.
    T1,
    /// The root the test kept.
    Kept,
    /// d·n of a flat object's test.
    DDotN,
    /// A disc test's distance of the plane's crossing from the centre.
    Distance,
    /// A quad test's α: the crossing is corner + α edge_u + β edge_v.
    Alpha,
    /// A quad test's β.
    Beta,
    /// A triangle test's determinant e1·(d × e2).
    Determinant,
    /// A triangle test's u, the barycentric weight of corner b.
    U,
    /// A triangle test's v, the weight of corner c.
    V,
    /// N·L of a light at the hit.
    NDotL,
    /// R·V of a light at the hit.
    RDotV,
    /// What reaches the hit of a light (a shadow ray: what it lets through).
    Visibility,
    /// cos θi at a transparent hit.
    CosI,
    /// sin² θt at a transparent hit.
    Sin2T,
    /// The index the ray comes from.
    N1,
    /// The index it goes into.
    N2,
    /// Schlick's R with Fresnel.
    Reflectance,
    /// The coefficient the parent scales the ray's colour by.
    Weight,
    /// The product of the weights from the primary ray.
    PathWeight,
    /// The red channel of the colour the ray returns.
    Red,
    /// Its green channel.
    Green,
    /// Its blue channel.
    Blue,
    /// What became of the ray, in words: hit, miss, clear, blocked...
    Outcome,
    /// The rays in the pixel's tree.
    Rays,
    /// The pixel's primary rays (1 without anti-aliasing).
    Samples,
    /// The share of the pixel's colour the tree's primary ray brings (1 without
    /// anti-aliasing).
    SampleWeight,
    /// A light's diffuse term at the hit, by channel (0 red, 1 green, 2 blue).
    Diffuse(usize),
    /// A light's specular term at the hit, by channel.
    Specular(usize),
    /// The ray's direction as traced, by axis (0 x, 1 y, 2 z).
    Direction(usize),
    /// The bounding-volume boxes the ray was tested against.
    Boxes,
}

impl Quantity {
    /// Every quantity, with the name files write it by.
    pub const NAMES: [(&'static str, Quantity); 42] = [
        ("t", Quantity::T),
        ("a", Quantity::A),
        ("b", Quantity::B),
        ("c", Quantity::C),
        ("discriminant", Quantity::Discriminant),
        ("t0", Quantity::T0),
        ("t1", Quantity::T1),
        ("kept", Quantity::Kept),
        ("d_dot_n", Quantity::DDotN),
        ("distance", Quantity::Distance),
        ("alpha", Quantity::Alpha),
        ("beta", Quantity::Beta),
        ("determinant", Quantity::Determinant),
        ("u", Quantity::U),
        ("v", Quantity::V),
        ("n_dot_l", Quantity::NDotL),
        ("r_dot_v", Quantity::RDotV),
        ("visibility", Quantity::Visibility),
        ("cos_i", Quantity::CosI),
        ("sin2_t", Quantity::Sin2T),
        ("n1", Quantity::N1),
        ("n2", Quantity::N2),
        ("reflectance", Quantity::Reflectance),
        ("weight", Quantity::Weight),
        ("path_weight", Quantity::PathWeight),
        ("red", Quantity::Red),
        ("green", Quantity::Green),
        ("blue", Quantity::Blue),
        ("outcome", Quantity::Outcome),
        ("rays", Quantity::Rays),
        ("samples", Quantity::Samples),
        ("sample_weight", Quantity::SampleWeight),
        ("diffuse_red", Quantity::Diffuse(0)),
        ("diffuse_green", Quantity::Diffuse(1)),
        ("diffuse_blue", Quantity::Diffuse(2)),
        ("specular_red", Quantity::Specular(0)),
        ("specular_green", Quantity::Specular(1)),
        ("specular_blue", Quantity::Specular(2)),
        ("direction_x", Quantity::Direction(0)),
        ("direction_y", Quantity::Direction(1)),
        ("direction_z", Quantity::Direction(2)),
        ("boxes", Quantity::Boxes),
    ];

    /// Whether it counts something (rays, primary rays, boxes): a whole number, which a
    /// prediction gives exactly.
    pub fn counts(self) -> bool {
        matches!(self, Quantity::Rays | Quantity::Samples | Quantity::Boxes)
    }

    /// The name files write.
    pub fn name(self) -> &'static str {
        Self::NAMES
            .iter()
            .find(|(_, q)| *q == self)
            .map_or("?", |(name, _)| name)
    }

    /// Whether the answer is a word rather than a number.
    pub fn is_word(self) -> bool {
        self == Quantity::Outcome
    }
}

impl FromStr for Quantity {
    type Err = String;

    fn from_str(text: &str) -> Result<Self, String> {
        Self::NAMES
            .iter()
            .find(|(name, _)| *name == text)
            .map(|(_, q)| *q)
            .ok_or_else(|| {
                let names: Vec<&str> = Self::NAMES.iter().map(|(n, _)| *n).collect();
                format!(
                    "expected a quantity, one of {}, found \"{text}\"",
                    names.join(", ")
                )
            })
    }
}

/// Question `number` of the file, its path, quantity, names and changes checked.
pub(super) fn build(
    here: &Locator,
    number: usize,
    spec: QuestionSpec,
    (objects, lights): (&[&str], &[Light]),
) -> Result<Question, SceneError> {
    let [x, y] = spec.pixel.get_ref().0;
    let ray = match &spec.ray {
        Some(ray) => ray.get_ref().parse().map_err(|e| here.at(ray.span(), e))?,
        None => RayPathSpec(Vec::new()),
    };
    let quantity = spec
        .quantity
        .get_ref()
        .parse()
        .map_err(|e| here.at(spec.quantity.span(), e))?;
    if let Some(name) = &spec.object
        && !objects.contains(&name.get_ref().0.as_str())
    {
        return Err(here.at(
            name.span(),
            format!(
                "expected the name of an object of the scene, found \"{}\"",
                name.get_ref().0
            ),
        ));
    }
    let mut light_names: Vec<&str> = ray
        .0
        .iter()
        .filter_map(|s| match s {
            PathStep::Shadow(name, _) => Some(name.as_str()),
            _ => None,
        })
        .collect();
    light_names.extend(spec.light.as_ref().map(|l| l.get_ref().0.as_str()));
    if let Some(unknown) = light_names
        .iter()
        .find(|&&name| !lights.iter().any(|l| l.name == name))
    {
        let span = spec
            .light
            .as_ref()
            .filter(|l| l.get_ref().0 == *unknown)
            .map_or_else(
                || spec.ray.as_ref().map_or(0..0, |r| r.span()),
                |l| l.span(),
            );
        return Err(here.at(
            span,
            format!("expected the name of a light of the scene, found \"{unknown}\""),
        ));
    }
    let set = spec
        .set
        .iter()
        .map(|s| {
            s.get_ref()
                .parse::<Override>()
                .map_err(|e| here.at(s.span(), e))
        })
        .collect::<Result<_, _>>()?;
    Ok(Question {
        number,
        ask: spec.ask.0,
        pixel: (x, y),
        ray,
        quantity,
        object: spec.object.map(|o| o.into_inner().0),
        light: spec.light.map(|l| l.into_inner().0),
        set,
        tolerance: spec.tolerance.map(|t| t.0),
        written: spec
            .ray
            .as_ref()
            .map_or_else(|| spec.pixel.span(), |r| r.span()),
    })
}
