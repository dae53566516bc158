//! A value of the edit panel: how it is shown, typed on the command line, and stepped
//! with `+` and `-` into the edit that sets it.

use crate::app::edit::Edit;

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
