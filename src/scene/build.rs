//! From the TOML form to a [`Scene`] (`read` gets the form from the text): the checks
//! that need more than one value (the image size, the camera frame, material names, quad
//! edges, probes inside the image).

use super::limits::{MAX_EXERCISES, MAX_LIGHTS, MAX_PROBES, MAX_QUESTIONS};
use super::read::Locator;
use super::reuse::Outside;
use super::spec::{CameraSpec, LessonSpec, MAX_PIXELS, MaterialRef, MaterialSpec, SceneFile};
use super::values::{Exactly, Name};
use super::warnings::named_twice;
use super::{
    Antialias, Camera, Checker, Lesson, Light, Material, Object, Primitive, Probe, Scene,
    SceneError, Settings,
};
use crate::geometry::{Accel, Disc, Plane, Quad, Shape, Sphere, Triangle};
use crate::printable;
use crate::trace::Tone;
use std::collections::BTreeMap;
use std::ops::Range;
use toml::Spanned;

/// The checks after reading, whichever reader read the text: both give the same spans,
/// so an error is located the same.
pub(super) fn build(
    here: &Locator,
    file: SceneFile,
    outside: Outside,
) -> Result<Scene, SceneError> {
    let camera = camera(here, &file.camera)?;
    let settings = Settings {
        max_depth: file.render.max_depth.0,
        background: file.render.background.0,
        ambient: file.render.ambient.0,
        shadows: file.render.shadows,
        epsilon: file.render.epsilon.0,
        min_weight: file.render.min_weight.0,
        tone: Tone {
            map: file.render.tone,
            gamma: file.render.gamma.0,
        },
        antialias: match &file.render.antialias {
            Some(spec) => super::antialias::antialias(spec),
            None => Antialias::Single,
        },
    };
    if let Some(extra) = file.lights.get(MAX_LIGHTS) {
        return Err(here.at(
            extra.span(),
            format!(
                "expected at most {MAX_LIGHTS} lights, found {}",
                file.lights.len()
            ),
        ));
    }
    let lights: Vec<Light> = file
        .lights
        .iter()
        .enumerate()
        .map(|(i, l)| super::light::light(here, i, l))
        .collect::<Result<_, _>>()?;
    let mut materials = Materials::new(here, &file.materials);
    let (objects, mut written) = objects(here, &file, &mut materials)?;
    let mut primitives: Vec<Primitive> = objects
        .iter()
        .enumerate()
        .map(|(i, o)| Primitive {
            shape: o.shape.clone(),
            object: i as u32,
            part: 0,
        })
        .collect();
    let meshes = super::mesh::meshes(
        here,
        &file.meshes,
        outside,
        |i, spec| materials.resolve(|| name_or(&spec.name, "mesh", i), &spec.material),
        &mut primitives,
        objects.len(),
    )?;
    let names: Vec<&str> = objects
        .iter()
        .map(|o| o.name.as_str())
        .chain(meshes.iter().map(|m| m.name.as_str()))
        .collect();
    // Where each name was written, in the order of `names` (an unnamed one was not).
    written.extend(file.meshes.iter().map(|m| written_at(&m.name)));
    let mut names_twice = named_twice(here, "objects", names.iter().copied().zip(written));
    let light_names = lights.iter().map(|l| l.name.as_str());
    let written = file.lights.iter().map(|l| written_at(&l.get_ref().name));
    names_twice.extend(named_twice(here, "lights", light_names.zip(written)));
    names_twice.sort_by_key(|&(at, _)| at);
    let names_twice = names_twice.into_iter().map(|(_, said)| said).collect();
    let lesson = file
        .lesson
        .map(|spec| lesson(here, spec, (camera.width, camera.height), (&names, &lights)))
        .transpose()?;
    Ok(Scene {
        camera,
        settings,
        lights,
        materials: materials.list,
        accel: match outside.reuse {
            Some(reuse) => reuse.accel(&primitives, objects.len()),
            None => Accel::build(primitives.iter().map(|p| &p.shape)),
        },
        objects,
        meshes,
        primitives,
        lesson,
        names_twice,
    })
}

/// Where a name is written, if it is.
fn written_at(name: &Option<Spanned<Name>>) -> Option<usize> {
    name.as_ref().map(|n| n.span().start)
}

/// The given name, or the kind and 1-based position: `sphere#2`.
pub(super) fn name_or(name: &Option<Spanned<Name>>, kind: &str, index: usize) -> String {
    name.as_ref().map_or_else(
        || format!("{kind}#{}", index + 1),
        |n| n.get_ref().0.clone(),
    )
}

fn camera(here: &Locator, spec: &Spanned<CameraSpec>) -> Result<Camera, SceneError> {
    let camera_span = spec.span();
    let spec = spec.get_ref();
    // A default has no span of its own: point at the [camera] table then.
    let or_camera = |span: Range<usize>| {
        if span.is_empty() {
            camera_span.clone()
        } else {
            span
        }
    };
    let (width, height) = (spec.width.get_ref().0, spec.height.0);
    if u64::from(width) * u64::from(height) > MAX_PIXELS {
        return Err(here.at(
            or_camera(spec.width.span()),
            format!("the image {width}x{height} has more than {MAX_PIXELS} pixels"),
        ));
    }
    Camera::new(
        spec.eye.0,
        spec.look_at.0,
        spec.up.get_ref().0,
        spec.fov.0,
        width,
        height,
    )
    .ok_or_else(|| {
        here.at(
            or_camera(spec.up.span()),
            "expected up not parallel to the view direction look_at - eye, and look_at apart from eye".into(),
        )
    })
}

/// The scene's materials: the named ones of `[materials]`, then inline ones and the
/// default as objects ask for them.
struct Materials<'s> {
    here: &'s Locator<'s>,
    named: &'s BTreeMap<Name, MaterialSpec>,
    list: Vec<Material>,
    /// Where the default material went, once an object used it (a user's material may
    /// have any name, "(default)" too, so it is found by index).
    default: Option<usize>,
}

impl<'s> Materials<'s> {
    fn new(here: &'s Locator<'s>, named: &'s BTreeMap<Name, MaterialSpec>) -> Self {
        let list = named
            .iter()
            .map(|(name, spec)| material(spec, name.0.clone()))
            .collect();
        Materials {
            here,
            named,
            list,
            default: None,
        }
    }

    /// The index of the material an object asks for; `object` names it for inline ones,
    /// called only for those (a scene of 100,000 spheres of named materials needs none).
    fn resolve(
        &mut self,
        object: impl FnOnce() -> String,
        reference: &Option<Spanned<MaterialRef>>,
    ) -> Result<usize, SceneError> {
        let Some(reference) = reference else {
            return Ok(self.default_material());
        };
        match reference.get_ref() {
            MaterialRef::Named(name) => self
                .named
                .keys()
                .position(|k| k.0 == *name)
                .ok_or_else(|| self.unknown(name, reference.span())),
            MaterialRef::Inline(spec) => {
                self.list
                    .push(material(spec, format!("{}.material", object())));
                Ok(self.list.len() - 1)
            }
        }
    }

    fn unknown(&self, name: &str, span: Range<usize>) -> SceneError {
        let known: Vec<&str> = self.named.keys().map(|k| k.0.as_str()).collect();
        let listed = if known.is_empty() {
            " (there are none)".to_string()
        } else {
            format!(": {}", known.join(", "))
        };
        self.here.at(
            span,
            format!(
                "unknown material \"{}\"; expected one of the [materials] tables{listed}",
                printable::line(name)
            ),
        )
    }

    /// Matte white, added once, on first use.
    fn default_material(&mut self) -> usize {
        *self.default.get_or_insert_with(|| {
            let spec: MaterialSpec =
                toml::from_str("").expect("an empty material table takes every default");
            self.list.push(material(&spec, "(default)".to_string()));
            self.list.len() - 1
        })
    }
}

fn material(spec: &MaterialSpec, name: String) -> Material {
    Material {
        name,
        color: spec.color.0,
        ambient: spec.ambient.0,
        diffuse: spec.diffuse.0,
        specular: spec.specular.0,
        shininess: spec.shininess.0,
        reflection: spec.reflection.0,
        transmission: spec.transmission.0,
        ior: spec.ior.0,
        fresnel: spec.fresnel,
        checker: spec.checker.as_ref().map(|c| Checker {
            colors: c.colors.0.map(|c| c.0),
            size: c.size.0,
        }),
    }
}

/// The objects in the order spheres, discs, planes, quads, triangles, each kind in file
/// order.
fn objects(
    here: &Locator,
    file: &SceneFile,
    materials: &mut Materials,
) -> Result<(Vec<Object>, Vec<Option<usize>>), SceneError> {
    let (mut objects, mut written) = (Vec::new(), Vec::new());
    let mut add = |kind: &str,
                   index: usize,
                   name: &Option<Spanned<Name>>,
                   shape: Shape,
                   material: &Option<Spanned<MaterialRef>>|
     -> Result<(), SceneError> {
        written.push(written_at(name));
        let name = name_or(name, kind, index);
        let material = materials.resolve(|| name.clone(), material)?;
        objects.push(Object {
            name,
            shape,
            material,
        });
        Ok(())
    };
    for (i, s) in file.spheres.iter().enumerate() {
        let sphere = Sphere {
            center: s.center.0,
            radius: s.radius.0,
        };
        add("sphere", i, &s.name, Shape::Sphere(sphere), &s.material)?;
    }
    for (i, d) in file.discs.iter().enumerate() {
        let disc = Disc {
            center: d.center.0,
            normal: d.normal.0.normalize(),
            radius: d.radius.0,
        };
        add("disc", i, &d.name, Shape::Disc(disc), &d.material)?;
    }
    for (i, p) in file.planes.iter().enumerate() {
        let plane = Plane {
            point: p.point.0,
            normal: p.normal.0.normalize(),
        };
        add("plane", i, &p.name, Shape::Plane(plane), &p.material)?;
    }
    for (i, q) in file.quads.iter().enumerate() {
        let (u, v) = (q.edge_u.0, q.edge_v.get_ref().0);
        if u.cross(v).length() <= 1e-12 * u.length() * v.length() {
            return Err(here.at(
                q.edge_v.span(),
                "expected edge_v not parallel to edge_u (the quad would be a line)".into(),
            ));
        }
        let quad = Quad::new(q.corner.0, u, v);
        add("quad", i, &q.name, Shape::Quad(Box::new(quad)), &q.material)?;
    }
    for (i, t) in file.triangles.iter().enumerate() {
        let vertices = [t.a.0, t.b.0, t.c.get_ref().0];
        let (e1, e2) = (vertices[1] - vertices[0], vertices[2] - vertices[0]);
        if e1.cross(e2).length() <= 1e-12 * e1.length() * e2.length() || e1 == e2 {
            return Err(here.at(
                t.c.span(),
                "expected c off the line through a and b (the triangle would have no area)".into(),
            ));
        }
        let triangle = Triangle { vertices };
        add(
            "triangle",
            i,
            &t.name,
            Shape::Triangle(triangle),
            &t.material,
        )?;
    }
    Ok((objects, written))
}

fn lesson(
    here: &Locator,
    spec: LessonSpec,
    (width, height): (u32, u32),
    (objects, lights): (&[&str], &[Light]),
) -> Result<Lesson, SceneError> {
    if let Some(extra) = spec.probes.get(MAX_PROBES) {
        return Err(here.at(
            extra.pixel.span(),
            format!(
                "expected at most {MAX_PROBES} probe pixels, found {}",
                spec.probes.len()
            ),
        ));
    }
    if let Some(extra) = spec.exercises.get(MAX_EXERCISES) {
        return Err(here.at(
            extra.span(),
            format!(
                "expected at most {MAX_EXERCISES} exercises, found {}",
                spec.exercises.len()
            ),
        ));
    }
    // A pixel outside the image (a copy of a lesson made smaller) is left out, and said:
    // the lesson's table does not stop its scene from being drawn.
    let mut left_out = Vec::new();
    let mut inside = |what: &str, pixel: &Spanned<Exactly<u32, 2>>| {
        let [x, y] = pixel.get_ref().0;
        let fits = x < width && y < height;
        if !fits {
            let why = format!(
                "{what} pixel {x},{y} is outside the {width}x{height} image: left out (a lesson's pixels are of the image it was written for: keep its camera.width and camera.height, and --width and --height draw another size with them)"
            );
            left_out.push(here.at(pixel.span(), why).brief());
        }
        fits
    };
    let mut probes = Vec::new();
    for (i, probe) in spec.probes.into_iter().enumerate() {
        if inside("probe", &probe.pixel) {
            let [x, y] = probe.pixel.into_inner().0;
            probes.push(Probe {
                number: i + 1,
                pixel: (x, y),
                note: probe.note.0,
            });
        }
    }
    if let Some(extra) = spec.questions.get(MAX_QUESTIONS) {
        return Err(here.at(
            extra.span(),
            format!(
                "expected at most {MAX_QUESTIONS} questions, found {}",
                spec.questions.len()
            ),
        ));
    }
    // Each question is checked whole, inside the image or not.
    let (mut questions, mut questions_left_out) = (Vec::new(), 0);
    for (i, q) in spec.questions.into_iter().enumerate() {
        let q = q.into_inner();
        let pixel = q.pixel.clone();
        let question = super::question::build(here, i + 1, q, (objects, lights))?;
        if inside("question", &pixel) {
            questions.push(question);
        } else {
            questions_left_out += 1;
        }
    }
    Ok(Lesson {
        number: spec.number.0,
        title: spec.title.0,
        text: spec.text.0,
        probes,
        questions,
        left_out,
        questions_left_out,
        exercises: spec
            .exercises
            .into_iter()
            .map(|e| e.into_inner().0)
            .collect(),
    })
}
