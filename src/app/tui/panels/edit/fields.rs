//! What the edit panel edits: the targets (the object the picked pixel shows, its
//! material, the lights, the render settings, the camera), their values as the scene
//! has them, and the edit a step of a value makes.

use crate::app::edit::Edit;
use crate::app::tui::state::State;
use crate::geometry::Shape;
use crate::scene::{LISTS, SceneDocument, ShadowPolicy};
use crate::trace::ToneMap;
use glam::DVec3;

/// A value of the scene file as the panel shows and steps it.
#[derive(Clone, Debug, PartialEq)]
pub(super) enum Value {
    /// A number, stepped by `step` (ten steps with `>` `<`).
    Number(f64, f64),
    /// A whole number, stepped by one.
    Whole(i64),
    /// One component of a vector (the whole vector is written), stepped by `step`.
    Component([f64; 3], usize, f64),
    /// A number stepped by factors of ten (epsilon).
    Scale(f64),
    /// One of a few words.
    Choice(usize, &'static [&'static str]),
    /// On or off, stepped either way.
    Switch(bool),
    /// Text, typed on the command line only.
    Text(String),
}

/// One row: a label, the key it sets and its value.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Field {
    pub(super) label: String,
    pub(super) key: String,
    pub(super) value: Value,
}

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

/// The object the picked pixel's primary ray hit.
fn hit_object(state: &State) -> Option<usize> {
    state.recording.as_ref()?.tree.root.hit.map(|h| h.object)
}

/// `spheres.2`: an object's key in the scene file, from its place among its kind.
fn object_key(state: &State, object: usize) -> String {
    let kind = |shape: &Shape| match shape {
        Shape::Sphere(_) => 0,
        Shape::Disc(_) => 1,
        Shape::Plane(_) => 2,
        Shape::Quad(_) => 3,
        Shape::Triangle(_) => 4,
    };
    let objects = &state.scene.objects;
    let mine = kind(&objects[object].shape);
    let index = objects[..object]
        .iter()
        .filter(|o| kind(&o.shape) == mine)
        .count();
    format!("{}.{index}", LISTS[mine].0)
}

/// The key of an object's material: `materials.NAME`, the object's inline table, or
/// None for the default material (which no key holds).
fn material_key(state: &State, object: usize) -> Option<String> {
    let scene = &state.scene;
    let name = &scene.materials[scene.objects[object].material].name;
    let key = object_key(state, object);
    let label = format!("{}.material", scene.objects[object].name);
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
    } else if let Some(object) = object_at(state, target) {
        let o = &scene.objects[object];
        title = format!("{} {}", o.shape.kind(), o.name);
        match &o.shape {
            Shape::Sphere(s) => {
                vectors.push(("center", format!("{target}.center"), s.center, 0.1, xyz));
                number("radius", format!("{target}.radius"), s.radius, 0.1);
            }
            Shape::Disc(d) => {
                vectors.push(("center", format!("{target}.center"), d.center, 0.1, xyz));
                vectors.push(("normal", format!("{target}.normal"), d.normal, 0.1, xyz));
                number("radius", format!("{target}.radius"), d.radius, 0.1);
            }
            Shape::Plane(p) => {
                vectors.push(("point", format!("{target}.point"), p.point, 0.1, xyz));
                vectors.push(("normal", format!("{target}.normal"), p.normal, 0.1, xyz));
            }
            Shape::Quad(q) => {
                vectors.push(("corner", format!("{target}.corner"), q.corner, 0.1, xyz));
                vectors.push(("edge_u", format!("{target}.edge_u"), q.edge_u, 0.1, xyz));
                vectors.push(("edge_v", format!("{target}.edge_v"), q.edge_v, 0.1, xyz));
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

/// The scene's object whose key is `target`.
fn object_at(state: &State, target: &str) -> Option<usize> {
    (0..state.scene.objects.len()).find(|&i| object_key(state, i) == target)
}

/// The scene's material whose key is `target`.
fn material_of(state: &State, target: &str) -> Option<usize> {
    if let Some(name) = target.strip_prefix("materials.") {
        return state.scene.materials.iter().position(|m| m.name == name);
    }
    let object = target.strip_suffix(".material")?;
    let object = object_at(state, object)?;
    Some(state.scene.objects[object].material)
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

/// A number as the scene file is to hold it: no more than six decimals, no float noise.
pub fn number_text(value: f64) -> String {
    let rounded = (value * 1e6).round() / 1e6;
    if rounded == 0.0 {
        "0".to_string()
    } else {
        format!("{rounded}")
    }
}

/// A tiny number as the scene file is to hold it: 1e-7, not 0 (twelve digits at most).
fn scale_text(value: f64) -> String {
    let text = format!("{value:.12e}");
    let (mantissa, exponent) = text.split_once('e').unwrap_or((&text, "0"));
    let mantissa = mantissa.trim_end_matches('0').trim_end_matches('.');
    format!("{mantissa}e{exponent}")
}

/// The edit that steps `field` by `steps` (negative: down).
pub(super) fn stepped(field: &Field, steps: i32) -> Option<Edit> {
    let by = f64::from(steps);
    let value = match &field.value {
        Value::Number(v, step) => number_text(v + by * step),
        Value::Whole(v) => (v + i64::from(steps.signum())).to_string(),
        Value::Component(v, i, step) => {
            let mut v = *v;
            v[*i] += by * step;
            format!("[{}]", v.map(number_text).join(", "))
        }
        Value::Scale(v) => scale_text(v * 10f64.powi(steps.signum())),
        Value::Choice(at, words) => {
            let n = words.len() as i32;
            format!(
                "\"{}\"",
                words[(*at as i32 + steps.signum()).rem_euclid(n) as usize]
            )
        }
        Value::Switch(on) => (!on).to_string(),
        Value::Text(_) => return None,
    };
    Some(Edit::Set {
        key: field.key.clone(),
        value,
    })
}

/// The value as the row shows it, and as the command line starts with it.
pub(super) fn shown(value: &Value) -> String {
    match value {
        Value::Number(v, _) => number_text(*v),
        Value::Scale(v) => scale_text(*v),
        Value::Whole(v) => v.to_string(),
        Value::Component(v, i, _) => number_text(v[*i]),
        Value::Choice(at, words) => words[*at].to_string(),
        Value::Switch(on) => on.to_string(),
        Value::Text(t) => t.clone(),
    }
}

/// The value as `set` is to take it for the whole key (a vector whole).
pub(super) fn typed(value: &Value) -> String {
    match value {
        Value::Component(v, _, _) => format!("[{}]", v.map(number_text).join(", ")),
        Value::Text(t) => format!("\"{t}\""),
        other => shown(other),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_written_without_float_noise() {
        assert_eq!(number_text(0.1 + 0.2), "0.3");
        assert_eq!(number_text(1.0), "1");
        assert_eq!(number_text(-0.0), "0");
        assert_eq!(number_text(1e-7), "0");
        assert_eq!(number_text(2.5e-6), "0.000003");
    }

    #[test]
    fn a_step_writes_the_whole_value() {
        let field = |value| Field {
            label: "x".into(),
            key: "spheres.0.center".into(),
            value,
        };
        let set = |f: &Field, steps| match stepped(f, steps) {
            Some(Edit::Set { value, .. }) => value,
            other => panic!("{other:?}"),
        };
        assert_eq!(
            set(&field(Value::Component([0.0, 1.0, 2.0], 1, 0.1)), 1),
            "[0, 1.1, 2]"
        );
        assert_eq!(set(&field(Value::Number(0.8, 0.1)), -10), "-0.2");
        assert_eq!(set(&field(Value::Whole(3)), -1), "2");
        assert_eq!(set(&field(Value::Scale(1e-6)), 1), "1e-5");
        assert_eq!(set(&field(Value::Scale(1e-6)), -1), "1e-7");
        let shadows = Value::Choice(2, &["attenuate", "opaque", "off"]);
        assert_eq!(set(&field(shadows), 1), "\"attenuate\"");
        assert!(stepped(&field(Value::Text("glass".into())), 1).is_none());
    }
}
