//! What the edit panel edits: the targets (the object the picked pixel shows, its
//! material, the lights, the render settings, the camera), their values as the scene
//! has them, and the edit a step of a value makes.

use super::value::{Field, Value};
use crate::app::tui::state::State;
use crate::geometry::Shape;
use crate::scene::{LISTS, SceneDocument, ShadowPolicy};
use crate::trace::ToneMap;
use glam::DVec3;

/// What can be edited, in the order ← and → go through them.
pub(super) fn targets(state: &State) -> Vec<String> {
    let scene = &state.scene;
    let mut out = Vec::new();
    if let Some(object) = hit_object(state) {
        out.push(object_key(state, object));
        if let Some(material) = material_key(state, object) {
            out.push(material);
        }
    }
    out.extend((0..scene.lights.len()).map(|i| format!("lights.{i}")));
    out.push("render".into());
    out.push("camera".into());
    out
}

/// The object the picked pixel's primary ray hit; none while a question waits that
/// keeps what the primary ray met (the object offered would say it hit).
///
/// The tree shown is of the scene before a reload or an edit until its pixel is traced
/// again: its object is offered only where the scene on screen has one of its name at
/// its place (a file saved without the sphere shown, say, has none).
fn hit_object(state: &State) -> Option<usize> {
    let tree = &state.recording.as_ref()?.tree;
    let object = tree.root.hit.filter(|_| !met_kept(state))?.object;
    let name = state.scene.name_of(object);
    (name.is_some() && name == tree.objects.get(object).map(String::as_str)).then_some(object)
}

/// Whether a waiting question keeps what the picked pixel's primary ray met, hit or
/// miss: the panel then offers no object, and says so whichever it was.
pub(super) fn met_kept(state: &State) -> bool {
    let root = state.recording.as_ref().map(|r| r.tree.root.id);
    root.is_some_and(|id| state.kept(id).row())
}

/// `spheres.2`: an object's key in the scene file, from its place among its kind (a
/// mesh, counted after the objects: `meshes.0`).
fn object_key(state: &State, object: usize) -> String {
    if let Some(mesh) = object.checked_sub(state.scene.objects.len()) {
        return format!("meshes.{mesh}");
    }
    let objects = &state.scene.objects;
    let mine = list_of(&objects[object].shape);
    let index = objects[..object]
        .iter()
        .filter(|o| list_of(&o.shape) == mine)
        .count();
    format!("{}.{index}", LISTS[mine].0)
}

/// The index in [`LISTS`] of the list a shape is written in.
fn list_of(shape: &Shape) -> usize {
    (LISTS.iter().position(|(_, kind)| *kind == shape.kind()))
        .expect("every kind of shape has its list")
}

/// The key of an object's material: `materials.NAME`, the object's inline table, or
/// None for the default material (which no key holds).
fn material_key(state: &State, object: usize) -> Option<String> {
    let scene = &state.scene;
    let name = &scene.materials[scene.material_index(object)].name;
    let key = object_key(state, object);
    let label = format!("{}.material", scene.object_name(object));
    if *name == label {
        Some(format!("{key}.material"))
    } else if name == "(default)" {
        None
    } else {
        Some(format!("materials.{name}"))
    }
}

/// The rows of `target`, their values as the scene has them.
pub(super) fn fields(state: &State, doc: &SceneDocument, target: &str) -> (String, Vec<Field>) {
    let scene = &state.scene;
    let mut rows = Vec::new();
    let mut number = |label: &str, key: String, value: f64, step: f64| {
        rows.push(Field {
            label: label.into(),
            key,
            value: Value::Number(value, step),
        });
    };
    let mut vectors: Vec<(&str, String, DVec3, f64, [&str; 3])> = Vec::new();
    let xyz = ["x", "y", "z"];
    let rgb = ["r", "g", "b"];
    let title;
    if let Some(index) = target
        .strip_prefix("lights.")
        .and_then(|i| i.parse::<usize>().ok())
    {
        let light = &scene.lights[index];
        title = format!("light {}", light.name);
        vectors.push((
            "position",
            format!("{target}.position"),
            light.position,
            0.1,
            xyz,
        ));
        let color = doc
            .get(&format!("{target}.color"))
            .and_then(|t| vector(&t))
            .unwrap_or(DVec3::ONE);
        vectors.push(("color", format!("{target}.color"), color, 0.05, rgb));
        let intensity = doc
            .get(&format!("{target}.intensity"))
            .and_then(|t| t.parse().ok())
            .unwrap_or(1.0);
        number("intensity", format!("{target}.intensity"), intensity, 0.1);
    } else if target == "render" {
        title = "render settings".into();
        let s = &scene.settings;
        rows.push(Field {
            label: "max_depth".into(),
            key: "render.max_depth".into(),
            value: Value::Whole(i64::from(s.max_depth)),
        });
        let at = match s.shadows {
            ShadowPolicy::Attenuate => 0,
            ShadowPolicy::Opaque => 1,
            ShadowPolicy::Off => 2,
        };
        rows.push(Field {
            label: "shadows".into(),
            key: "render.shadows".into(),
            value: Value::Choice(at, &["attenuate", "opaque", "off"]),
        });
        rows.push(Field {
            label: "epsilon".into(),
            key: "render.epsilon".into(),
            value: Value::Scale(s.epsilon),
        });
        rows.push(Field {
            label: "min_weight".into(),
            key: "render.min_weight".into(),
            value: Value::Scale(s.min_weight),
        });
        let tone = ToneMap::ALL.iter().position(|&m| m == s.tone.map);
        rows.push(Field {
            label: "tone".into(),
            key: "render.tone".into(),
            value: Value::Choice(tone.unwrap_or(0), &ToneMap::NAMES),
        });
        rows.push(Field {
            label: "gamma".into(),
            key: "render.gamma".into(),
            value: Value::Number(s.tone.gamma, 0.1),
        });
        vectors.push(("ambient", "render.ambient".into(), s.ambient, 0.05, rgb));
        vectors.push((
            "background",
            "render.background".into(),
            s.background,
            0.05,
            rgb,
        ));
    } else if target == "camera" {
        title = "camera".into();
        let get = |key: &str, default: DVec3| {
            doc.get(&format!("camera.{key}"))
                .and_then(|t| vector(&t))
                .unwrap_or(default)
        };
        vectors.push(("eye", "camera.eye".into(), scene.camera.eye, 0.1, xyz));
        vectors.push((
            "look_at",
            "camera.look_at".into(),
            get("look_at", DVec3::ZERO),
            0.1,
            xyz,
        ));
        vectors.push(("up", "camera.up".into(), get("up", DVec3::Y), 0.1, xyz));
        let fov = doc
            .get("camera.fov")
            .and_then(|t| t.parse().ok())
            .unwrap_or(45.0);
        number("fov", "camera.fov".into(), fov, 1.0);
    } else if let Some(material) = material_of(state, target) {
        let m = &scene.materials[material];
        title = format!("material {}", m.name);
        vectors.push(("color", format!("{target}.color"), m.color, 0.05, rgb));
        for (label, value, step) in [
            ("ambient", m.ambient, 0.05),
            ("diffuse", m.diffuse, 0.05),
            ("specular", m.specular, 0.05),
            ("shininess", m.shininess, 1.0),
            ("reflection", m.reflection, 0.05),
            ("transmission", m.transmission, 0.05),
            ("ior", m.ior, 0.05),
        ] {
            number(label, format!("{target}.{label}"), value, step);
        }
        rows.push(Field {
            label: "fresnel".into(),
            key: format!("{target}.fresnel"),
            value: Value::Switch(m.fresnel),
        });
    } else if let Some(mesh) = object_at(state, target)
        .and_then(|object| scene.meshes.get(object.checked_sub(scene.objects.len())?))
    {
        title = format!("mesh {}", mesh.name);
        let uniform = doc
            .get(&format!("{target}.scale"))
            .and_then(|t| t.parse().ok());
        match uniform {
            Some(scale) => number("scale", format!("{target}.scale"), scale, 0.1),
            None => vectors.push(("scale", format!("{target}.scale"), DVec3::ONE, 0.1, xyz)),
        }
        vectors.push(("rotate", format!("{target}.rotate"), DVec3::ZERO, 5.0, xyz));
        vectors.push((
            "translate",
            format!("{target}.translate"),
            DVec3::ZERO,
            0.1,
            xyz,
        ));
        let smooth = doc.get(&format!("{target}.smooth"));
        rows.push(Field {
            label: "smooth".into(),
            key: format!("{target}.smooth"),
            value: Value::Switch(smooth.as_deref() == Some("true")),
        });
        rows.push(Field {
            label: "material".into(),
            key: format!("{target}.material"),
            value: Value::Text(scene.materials[mesh.material].name.clone()),
        });
    } else if let Some(object) = object_at(state, target) {
        let o = &scene.objects[object];
        title = format!("{} {}", o.shape.kind(), o.name);
        match &o.shape {
            Shape::Sphere(s) => {
                let step = size_step(s.radius);
                vectors.push(("center", format!("{target}.center"), s.center, step, xyz));
                number("radius", format!("{target}.radius"), s.radius, step);
            }
            Shape::Disc(d) => {
                let step = size_step(d.radius);
                vectors.push(("center", format!("{target}.center"), d.center, step, xyz));
                vectors.push(("normal", format!("{target}.normal"), d.normal, 0.1, xyz));
                number("radius", format!("{target}.radius"), d.radius, step);
            }
            Shape::Plane(p) => {
                vectors.push(("point", format!("{target}.point"), p.point, 0.1, xyz));
                vectors.push(("normal", format!("{target}.normal"), p.normal, 0.1, xyz));
            }
            Shape::Quad(q) => {
                vectors.push(("corner", format!("{target}.corner"), q.corner(), 0.1, xyz));
                vectors.push(("edge_u", format!("{target}.edge_u"), q.edge_u(), 0.1, xyz));
                vectors.push(("edge_v", format!("{target}.edge_v"), q.edge_v(), 0.1, xyz));
            }
            Shape::Triangle(t) => {
                for (label, vertex) in ["a", "b", "c"].into_iter().zip(t.vertices) {
                    vectors.push((label, format!("{target}.{label}"), vertex, 0.1, xyz));
                }
            }
        }
        rows.push(Field {
            label: "material".into(),
            key: format!("{target}.material"),
            value: Value::Text(scene.materials[o.material].name.clone()),
        });
    } else {
        return (format!("{target}: not in the scene now"), Vec::new());
    }
    // The file's own values where it has them (a normal as written, not normalised),
    // else what the scene made of it (the defaults).
    for field in &mut rows {
        if let Value::Number(v, _) = &mut field.value
            && let Some(own) = doc.get(&field.key).and_then(|t| t.parse::<f64>().ok())
        {
            *v = own;
        }
    }
    // Each vector is a row per component, before the numbers that follow it.
    let mut out: Vec<Field> = Vec::new();
    for (label, key, v, step, names) in vectors {
        let v = doc.get(&key).and_then(|t| vector(&t)).unwrap_or(v);
        for (i, name) in names.iter().enumerate() {
            out.push(Field {
                label: format!("{label} {name}"),
                key: key.clone(),
                value: Value::Component(v.to_array(), i, step),
            });
        }
    }
    out.extend(rows);
    (title, out)
}

/// The step for the radius and centre of a round object: the power of ten nearest
/// below a fifth of its radius (0.1 for radii from 0.5 to 5), so that a step moves or
/// grows a grain of sand and a planet alike by a few per cent of their size.
fn size_step(radius: f64) -> f64 {
    let exponent = (radius / 5.0).log10().floor();
    if exponent.is_finite() {
        10f64.powi(exponent.clamp(-9.0, 9.0) as i32)
    } else {
        0.1
    }
}

/// Whether `target` names an object or material of the scene.
pub(super) fn exists(state: &State, target: &str) -> bool {
    object_at(state, target).is_some() || material_of(state, target).is_some()
}

/// The scene's object whose key is `target` (`spheres.3`, `meshes.0`): one pass over
/// the objects, however many the scene has.
fn object_at(state: &State, target: &str) -> Option<usize> {
    let (list, index) = target.split_once('.')?;
    let index: usize = index.parse().ok()?;
    let scene = &state.scene;
    if list == "meshes" {
        return (index < scene.meshes.len()).then(|| scene.objects.len() + index);
    }
    let mine = LISTS.iter().position(|(name, _)| *name == list)?;
    let found = scene
        .objects
        .iter()
        .enumerate()
        .filter(|(_, o)| list_of(&o.shape) == mine);
    found.map(|(i, _)| i).nth(index)
}

/// The scene's material whose key is `target`.
fn material_of(state: &State, target: &str) -> Option<usize> {
    if let Some(name) = target.strip_prefix("materials.") {
        return state.scene.materials.iter().position(|m| m.name == name);
    }
    let object = target.strip_suffix(".material")?;
    let object = object_at(state, object)?;
    Some(state.scene.material_index(object))
}

/// A vector of three numbers from its TOML text.
fn vector(text: &str) -> Option<DVec3> {
    let value: toml_edit::Value = text.parse().ok()?;
    let items: Vec<f64> = value
        .as_array()?
        .iter()
        .map(|v| v.as_float().or_else(|| v.as_integer().map(|i| i as f64)))
        .collect::<Option<_>>()?;
    (items.len() == 3).then(|| DVec3::new(items[0], items[1], items[2]))
}

#[cfg(test)]
mod tests {
    use super::size_step;

    #[test]
    fn a_round_objects_step_is_a_power_of_ten_below_a_fifth_of_its_radius() {
        for (radius, step) in [
            (0.8, 0.1),
            (0.5, 0.1),
            (4.9, 0.1),
            (5.0, 1.0),
            (0.0174, 0.001),
        ] {
            assert_eq!(size_step(radius), step, "radius {radius}");
        }
    }
}
