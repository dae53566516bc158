//! A lesson's prose wrapped to a panel: at spaces, as any text, but not at the spaces
//! of a formula written in it (`x = x1 + i t`, `(x − l)² + (y − m)²`), which a student
//! reads as one thing; a formula wider than the panel breaks before an `=` where it
//! can, else at its other spaces.

use super::fit::width;

/// The tokens on either side of which a space belongs to a formula.
const OPERATORS: [&str; 15] = [
    "=", "+", "−", "-", "×", "·", "/", "<", ">", "≤", "≥", "→", "∓", "±", "≈",
];

/// `line` wrapped to lines of at most `room` columns (a word wider than that alone on
/// its line, whole).
pub fn wrap(line: &str, room: usize) -> Vec<String> {
    let mut out = Vec::new();
    let mut current = String::new();
    for group in groups(line) {
        for piece in fitted(&group, room) {
            let joined = if current.is_empty() {
                piece.clone()
            } else {
                format!("{current} {piece}")
            };
            if width(&joined) <= room || current.is_empty() {
                current = joined;
            } else {
                out.push(std::mem::replace(&mut current, piece));
            }
        }
    }
    out.push(current);
    out
}

/// The words of `line`, those joined by a formula's spaces kept together, each group
/// as its words. A space is a formula's beside an operator, and between two short
/// terms next to one (`+ b t +`, `a t² +`: a product); never after a comma, semicolon,
/// colon or full stop, which end a formula in a sentence.
fn groups(line: &str) -> Vec<Vec<&str>> {
    let words: Vec<&str> = line.split(' ').filter(|w| !w.is_empty()).collect();
    let operator = |i: usize| words.get(i).is_some_and(|w| OPERATORS.contains(w));
    // A term of a product: a letter at most, with digits, exponents, brackets (`t²`,
    // `x1`, `(x`); not a word of the sentence.
    let term = |w: &str| w.chars().filter(|c| c.is_alphabetic()).count() <= 1;
    let mut groups: Vec<Vec<&str>> = Vec::new();
    for (i, &word) in words.iter().enumerate() {
        let joins = i > 0 && !words[i - 1].ends_with([',', ';', ':', '.']) && {
            let product = term(words[i - 1])
                && term(word)
                && ((i >= 2 && operator(i - 2)) || operator(i + 1));
            operator(i - 1) || operator(i) || product
        };
        match groups.last_mut() {
            Some(group) if joins => group.push(word),
            _ => groups.push(vec![word]),
        }
    }
    groups
}

/// A group of words as the pieces it is put in lines as: whole where it fits in `room`,
/// else broken before each `=` and, where a part is still too wide, at every space.
fn fitted(group: &[&str], room: usize) -> Vec<String> {
    let whole = group.join(" ");
    if width(&whole) <= room {
        return vec![whole];
    }
    let mut parts: Vec<Vec<&str>> = vec![Vec::new()];
    for &word in group {
        if word == "=" && parts.last().is_some_and(|p| !p.is_empty()) {
            parts.push(Vec::new());
        }
        parts.last_mut().expect("begun with one").push(word);
    }
    parts
        .into_iter()
        .flat_map(|part| {
            let joined = part.join(" ");
            if width(&joined) <= room {
                vec![joined]
            } else {
                part.into_iter().map(str::to_string).collect()
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::wrap;

    #[test]
    fn a_formula_in_prose_stays_on_one_line() {
        let line = "and the sphere as (x − l)² + (y − m)² = r² with centre c";
        assert_eq!(
            wrap(line, 30),
            [
                "and the sphere as",
                "(x − l)² + (y − m)² = r² with",
                "centre c"
            ]
        );
        // Formulas a comma ends are apart, each whole; a product's space holds too.
        assert_eq!(
            wrap("as x = x1 + i t, y = y1 + j t, and", 15),
            ["as", "x = x1 + i t,", "y = y1 + j t,", "and"]
        );
        // Prose alone wraps at its spaces.
        assert_eq!(wrap("one two three", 8), ["one two", "three"]);
        assert_eq!(wrap("short", 40), ["short"]);
    }

    #[test]
    fn a_formula_wider_than_the_room_breaks_before_its_equals_sign() {
        assert_eq!(
            wrap("so a t² + b t + c = 0 holds", 14),
            ["so", "a t² + b t + c", "= 0 holds"]
        );
        // A part still too wide breaks at its spaces; a word wider than the room stays
        // whole on its line.
        assert_eq!(wrap("x = aaaa + bbbb", 6), ["x =", "aaaa +", "bbbb"]);
        assert_eq!(wrap("abcdefghij k", 4), ["abcdefghij", "k"]);
    }
}
