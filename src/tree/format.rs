//! How the numbers of a tree are written, the same in every text form.

use glam::DVec3;

/// Digits after the decimal point: enough to follow the arithmetic, few enough that
/// the text is the same on every machine.
const DECIMALS: usize = 4;

/// A number to the fixed precision, with no "-0.0000".
pub fn fixed(x: f64) -> String {
    let text = format!("{x:.DECIMALS$}");
    match text.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
        _ => text,
    }
}

/// A vector as `(x, y, z)`.
pub fn vector(v: DVec3) -> String {
    format!("({}, {}, {})", fixed(v.x), fixed(v.y), fixed(v.z))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fixed_precision_has_no_negative_zero() {
        assert_eq!(fixed(-0.00001), "0.0000");
        assert_eq!(fixed(-1.5), "-1.5000");
        assert_eq!(fixed(2.0), "2.0000");
    }
}
