//! Numbers of a scene file, checked while they are read so that a bad value is
//! reported at its own line and column.

use super::limits::MAX_TEXT_BYTES;
use glam::DVec3;
use serde::de::{Deserializer, Error, IgnoredAny, SeqAccess, Visitor};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::marker::PhantomData;

/// The largest magnitude any scene number may have. Squares and products of such
/// numbers (the sphere quadratic squares distances) stay far from f64 overflow.
pub const MAX_MAGNITUDE: f64 = 1e9;

/// Read a `T`, then reject it with `check`'s message.
fn checked<'de, D, T>(
    deserializer: D,
    check: impl Fn(&T) -> Result<(), String>,
) -> Result<T, D::Error>
where
    D: Deserializer<'de>,
    T: Deserialize<'de>,
{
    let value = T::deserialize(deserializer)?;
    check(&value).map_err(D::Error::custom)?;
    Ok(value)
}

/// `N` values in brackets, no more and no fewer: read as serde's `[T; N]`, the `toml`
/// crate gives the first `N` of a longer list and passes over the rest, which would read
/// `color = [1, 0, 0, 1]` as red (the plain reader refused them: the two now agree).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Exactly<T, const N: usize>(pub [T; N]);

impl<'de, T: Deserialize<'de>, const N: usize> Deserialize<'de> for Exactly<T, N> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct List<T, const N: usize>(PhantomData<T>);
        impl<'de, T: Deserialize<'de>, const N: usize> Visitor<'de> for List<T, N> {
            type Value = [T; N];
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                write!(f, "an array of length {N}")
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut list: A) -> Result<[T; N], A::Error> {
                // On the stack: a scene of 100,000 spheres reads 100,000 of these.
                let mut values: [Option<T>; N] = std::array::from_fn(|_| None);
                let mut found = 0;
                for value in &mut values {
                    *value = list.next_element()?;
                    found += usize::from(value.is_some());
                }
                while list.next_element::<IgnoredAny>()?.is_some() {
                    found += 1;
                }
                if found != N {
                    return Err(A::Error::invalid_length(found, &self));
                }
                Ok(values.map(|v| v.expect("all N read")))
            }
        }
        d.deserialize_seq(List(PhantomData)).map(Exactly)
    }
}

fn finite(x: f64) -> Result<(), String> {
    if x.is_nan() {
        Err("expected a number, found NaN".into())
    } else if x.is_infinite() {
        Err("expected a finite number, found an infinity".into())
    } else if x.abs() > MAX_MAGNITUDE {
        Err(format!(
            "expected a number of magnitude at most {MAX_MAGNITUDE:e}, found {x:e}"
        ))
    } else {
        Ok(())
    }
}

fn finite_vector(v: &[f64; 3]) -> Result<(), String> {
    v.iter().try_for_each(|&x| finite(x))
}

/// A coefficient or other quantity that may be zero but not negative.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct NonNegative(pub f64);

impl<'de> Deserialize<'de> for NonNegative {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        checked(d, |&x: &f64| {
            finite(x)?;
            if x < 0.0 {
                return Err(format!("expected a number >= 0, found {x}"));
            }
            Ok(())
        })
        .map(NonNegative)
    }
}

/// A share of something: a number from 0 to 1.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Fraction(pub f64);

impl<'de> Deserialize<'de> for Fraction {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        checked(d, |&x: &f64| {
            finite(x)?;
            if !(0.0..=1.0).contains(&x) {
                return Err(format!("expected a number from 0 to 1, found {x}"));
            }
            Ok(())
        })
        .map(Fraction)
    }
}

/// A size, radius or index of refraction: strictly positive.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Positive(pub f64);

impl From<f64> for Positive {
    fn from(x: f64) -> Self {
        Positive(x)
    }
}

impl From<f64> for NonNegative {
    fn from(x: f64) -> Self {
        NonNegative(x)
    }
}

impl<'de> Deserialize<'de> for Positive {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        checked(d, |&x: &f64| {
            finite(x)?;
            if x <= 0.0 {
                return Err(format!("expected a number > 0, found {x}"));
            }
            Ok(())
        })
        .map(Positive)
    }
}

/// A point or offset: three finite numbers `[x, y, z]`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Point(pub DVec3);

impl<'de> Deserialize<'de> for Point {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        checked(d, |Exactly(v): &Exactly<f64, 3>| finite_vector(v))
            .map(|v| Point(DVec3::from_array(v.0)))
    }
}

/// A direction: three finite numbers, not all zero. Kept as given; normalise on use.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Direction(pub DVec3);

impl<'de> Deserialize<'de> for Direction {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        checked(d, |Exactly(v): &Exactly<f64, 3>| {
            finite_vector(v)?;
            let length_squared = DVec3::from_array(*v).length_squared();
            if v.iter().all(|&c| c == 0.0) {
                return Err("expected a direction, found the zero vector [0, 0, 0]".into());
            }
            // Below this the length's square is not a normal number and cannot be
            // normalised reliably (for [1e-300, 0, 0] it is 0).
            if length_squared < f64::MIN_POSITIVE {
                return Err(format!(
                    "expected a direction, found [{:?}, {:?}, {:?}], too short to normalise (its length must be at least 1.5e-154)",
                    v[0], v[1], v[2]
                ));
            }
            Ok(())
        })
        .map(|v| Direction(DVec3::from_array(v.0)))
    }
}

/// A colour `[r, g, b]`, each channel finite and >= 0 (1 is full intensity; more is allowed
/// for bright lights).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Rgb(pub DVec3);

impl<'de> Deserialize<'de> for Rgb {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        checked(d, |Exactly(v): &Exactly<f64, 3>| {
            finite_vector(v)?;
            if v.iter().any(|&c| c < 0.0) {
                return Err(format!(
                    "expected colour channels >= 0, found [{}, {}, {}]",
                    v[0], v[1], v[2]
                ));
            }
            Ok(())
        })
        .map(|v| Rgb(DVec3::from_array(v.0)))
    }
}

/// A name (of an object, a light or a material): one line of printable text. A scene
/// file is something students download, and names reach the terminal: a control
/// character (an escape sequence that sets the title or the clipboard) is refused here.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Serialize)]
pub struct Name(pub String);

impl<'de> Deserialize<'de> for Name {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        checked(d, |s: &String| {
            if s.is_empty() {
                return Err("expected a name, found an empty string".into());
            }
            refuse_controls(s, "a name", false)
        })
        .map(Name)
    }
}

/// A lesson title: one line of printable text.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Title(pub String);

impl<'de> Deserialize<'de> for Title {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        checked(d, |s: &String| {
            refuse_controls(s, "a one-line title", false)
        })
        .map(Title)
    }
}

/// Lesson text, a probe's note or an exercise: printable text in lines (tabs allowed).
/// Windows line ends are read as plain ones.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Text(pub String);

impl<'de> Deserialize<'de> for Text {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let text = String::deserialize(d)?.replace("\r\n", "\n");
        if text.len() > MAX_TEXT_BYTES {
            return Err(D::Error::custom(format!(
                "expected text of at most {} KiB, found {} KiB",
                MAX_TEXT_BYTES / 1024,
                text.len().div_ceil(1024)
            )));
        }
        refuse_controls(&text, "text", true).map_err(D::Error::custom)?;
        Ok(Text(text))
    }
}

/// Refuse every control character but, in multi-line `text`, line feeds and tabs.
fn refuse_controls(s: &str, what: &str, lines: bool) -> Result<(), String> {
    let allowed = |c: char| lines && (c == '\n' || c == '\t');
    match s.chars().find(|&c| c.is_control() && !allowed(c)) {
        None => Ok(()),
        Some(c) => Err(format!(
            "expected {what} without control characters, found {} in \"{}\"",
            crate::printable::describe(c),
            crate::printable::line(s)
        )),
    }
}

/// An unsigned integer in `MIN..=MAX`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct Bounded<const MIN: u32, const MAX: u32>(pub u32);

impl<'de, const MIN: u32, const MAX: u32> Deserialize<'de> for Bounded<MIN, MAX> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        // Read as i64 so that a negative or huge value gets this message, not serde's.
        checked(d, |&n: &i64| {
            if (i64::from(MIN)..=i64::from(MAX)).contains(&n) {
                Ok(())
            } else {
                Err(format!(
                    "expected a whole number from {MIN} to {MAX}, found {n}"
                ))
            }
        })
        .map(|n| Bounded(n as u32))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Deserialize, Debug)]
    struct Probe {
        #[serde(default)]
        radius: Option<Positive>,
        #[serde(default)]
        normal: Option<Direction>,
        #[serde(default)]
        depth: Option<Bounded<1, 16>>,
    }

    fn error(text: &str) -> String {
        toml::from_str::<Probe>(text)
            .unwrap_err()
            .message()
            .to_string()
    }

    #[test]
    fn rejects_bad_values_with_their_reason() {
        assert_eq!(error("radius = -1"), "expected a number > 0, found -1");
        assert_eq!(error("radius = nan"), "expected a number, found NaN");
        assert_eq!(
            error("radius = inf"),
            "expected a finite number, found an infinity"
        );
        assert!(error("radius = 1e300").contains("magnitude at most"));
        assert!(error("normal = [0, 0, 0]").contains("zero vector"));
        assert_eq!(
            error("normal = [1e-300, 0, 0]"),
            "expected a direction, found [1e-300, 0.0, 0.0], too short to normalise (its length must be at least 1.5e-154)"
        );
        let p: Probe = toml::from_str("normal = [1e-150, 0, 0]").unwrap();
        assert!(p.normal.unwrap().0.normalize().is_finite());
        assert!(error("depth = 17").contains("from 1 to 16"));
        let p: Probe = toml::from_str("depth = 16").unwrap();
        assert_eq!(p.depth, Some(Bounded(16)));
    }

    #[test]
    fn errors_point_at_the_value() {
        let err = toml::from_str::<Probe>("\nradius = 0\n").unwrap_err();
        assert_eq!(err.span(), Some(10..11));
    }

    #[test]
    fn integers_read_as_numbers() {
        let p: Probe = toml::from_str("radius = 2\nnormal = [0, 1, 0]").unwrap();
        assert_eq!(p.radius, Some(Positive(2.0)));
        assert_eq!(p.normal, Some(Direction(DVec3::Y)));
    }
}
