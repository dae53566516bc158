//! How the numbers of a tree are written, the same in every text form: the inspector,
//! the text tree, `diff` and the SVG figures.
//!
//! Four significant digits, so that a small number keeps its digits: the shadow ray that
//! hits its own surface at t = 3.250e-16 says so, where four decimals would print 0.0000.
//! Below 1e-3 in magnitude a number is written in scientific notation, and from 1e6 up
//! too, where more digits would be the binary fraction's noise (`4.000e12`, not
//! `4000000000000`). The JSON form keeps every digit.

use glam::DVec3;

/// Significant digits shown.
const DIGITS: i32 = 4;

/// A number to four significant digits: `3.810`, `-10.02`, `132.6`, `12346`, `0.09840`,
/// `3.250e-16`, `1.235e6`; zero as `0`, with no `-0`.
pub fn number(x: f64) -> String {
    if x == 0.0 {
        return "0".to_string();
    }
    if !x.is_finite() {
        return x.to_string();
    }
    // The exponent of the number as rounded, so that 9.99996 counts as 10.00.
    let scientific = format!("{:.*e}", (DIGITS - 1) as usize, x);
    let exponent: i32 = scientific
        .split_once('e')
        .and_then(|(_, e)| e.parse().ok())
        .unwrap_or(0);
    if !(-3..6).contains(&exponent) {
        return scientific;
    }
    let decimals = (DIGITS - 1 - exponent).max(0) as usize;
    format!("{x:.decimals$}")
}

/// `x` to twelve significant digits, where it is given whole (a quiz's answer): more
/// are the binary fraction's noise, as -1.3299999999999998 is for a -1.33 a lesson sets.
pub fn precise(x: f64) -> f64 {
    format!("{x:.11e}").parse().unwrap_or(x)
}

/// A vector as `(x, y, z)`.
pub fn vector(v: DVec3) -> String {
    format!("({}, {}, {})", number(v.x), number(v.y), number(v.z))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn four_significant_digits_and_small_numbers_in_scientific_notation() {
        assert_eq!(number(3.8102), "3.810");
        assert_eq!(number(-10.0199), "-10.02");
        assert_eq!(number(132.6253), "132.6");
        assert_eq!(number(12345.678), "12346");
        assert_eq!(number(654_321.0), "654321");
        assert_eq!(number(999_999.0), "1.000e6");
        assert_eq!(number(1_234_567.0), "1.235e6");
        assert_eq!(number(-4e12), "-4.000e12");
        assert_eq!(number(0.0984), "0.09840");
        assert_eq!(number(0.001), "0.001000");
        assert_eq!(number(0.000999), "9.990e-4");
        assert_eq!(number(3.250349275676584e-16), "3.250e-16");
        assert_eq!(number(-1.5543122344752192e-15), "-1.554e-15");
        assert_eq!(number(1.0), "1.000");
        assert_eq!(
            number(9.99996),
            "10.00",
            "rounding that reaches the next power"
        );
        assert_eq!(number(0.0), "0");
        assert_eq!(number(-0.0), "0", "no negative zero");
        assert_eq!(vector(DVec3::new(0.0, 1.6, -0.9036)), "(0, 1.600, -0.9036)");
        assert_eq!(precise(-1.3299999999999998).to_string(), "-1.33");
        assert_eq!(precise(4.606945976890913).to_string(), "4.60694597689");
    }
}
