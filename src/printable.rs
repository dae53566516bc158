//! Text from a scene file made safe to print.
//!
//! Names, lesson text and the source lines quoted in errors come from files that students
//! download; a control character among them (ESC starting a sequence that sets the
//! terminal's title or writes the clipboard, BEL, a C1 code) must never reach a terminal
//! raw. Everything that echoes such text to a terminal or into a figure passes it through
//! here, which shows each control character as a visible `\u{..}` escape; so are the
//! characters that reorder the text around them (the bidirectional overrides and
//! isolates) and those that show as nothing (a byte order mark, a zero-width space), with
//! which a name could show as another.

use std::borrow::Cow;
use std::fmt::Write;

/// `text` as one line: every control character escaped, line breaks and tabs included.
pub fn line(text: &str) -> Cow<'_, str> {
    escape(text, |_| false)
}

/// `text` as lines: line feeds and tabs are kept, every other control character escaped.
pub fn text(text: &str) -> Cow<'_, str> {
    escape(text, |c| c == '\n' || c == '\t')
}

/// How a refused character is named in a message: `U+001B`.
pub fn describe(c: char) -> String {
    format!("the control character U+{:04X}", u32::from(c))
}

fn escape(text: &str, keep: impl Fn(char) -> bool) -> Cow<'_, str> {
    let unsafe_char = |c: char| (c.is_control() || reorders(c) || invisible(c)) && !keep(c);
    if !text.chars().any(unsafe_char) {
        return Cow::Borrowed(text);
    }
    let mut out = String::with_capacity(text.len() + 8);
    for c in text.chars() {
        if unsafe_char(c) {
            let _ = write!(out, "\\u{{{:x}}}", u32::from(c));
        } else {
            out.push(c);
        }
    }
    Cow::Owned(out)
}

/// Whether `c` changes the order in which the text around it is shown: the embeddings
/// and overrides (U+202A–U+202E) and the isolates (U+2066–U+2069).
fn reorders(c: char) -> bool {
    matches!(c, '\u{202a}'..='\u{202e}' | '\u{2066}'..='\u{2069}')
}

/// Whether `c` shows as nothing where a name or a quoted line would hide it: the byte
/// order mark (U+FEFF), the zero-width space (U+200B), the word joiner (U+2060) and the
/// left-to-right and right-to-left marks (U+200E, U+200F). The joiners U+200C and
/// U+200D stay: some scripts need them inside words.
fn invisible(c: char) -> bool {
    matches!(
        c,
        '\u{feff}' | '\u{200b}' | '\u{2060}' | '\u{200e}' | '\u{200f}'
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn control_characters_become_visible_escapes() {
        assert_eq!(line("l\u{1b}]0;pwned\u{7}"), "l\\u{1b}]0;pwned\\u{7}");
        assert_eq!(line("a\u{9b}2J"), "a\\u{9b}2J", "C1 CSI");
        assert_eq!(line("two\nlines"), "two\\u{a}lines");
        assert_eq!(text("two\nlines\tand\r"), "two\nlines\tand\\u{d}");
        assert!(matches!(line("plain · text"), Cow::Borrowed(_)));
        // A right-to-left override would show "lamp\u{202e}gnp" as "lamppng".
        assert_eq!(line("lamp\u{202e}gnp"), "lamp\\u{202e}gnp");
        // A byte order mark or a zero-width space would hide in a name or an excerpt.
        assert_eq!(line("\u{feff}[camera]"), "\\u{feff}[camera]");
        assert_eq!(line("lamp\u{200b}"), "lamp\\u{200b}");
        assert_eq!(line("क्\u{200d}ष"), "क्\u{200d}ष", "a joiner stays");
        assert_eq!(text("a\u{2066}b\n"), "a\\u{2066}b\n");
    }
}
