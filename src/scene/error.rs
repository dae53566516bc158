use crate::printable;
use std::fmt;
use std::ops::Range;

/// Scene text that could not be understood, with the place to look.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum SceneError {
    /// A value, key or the syntax at a line and column of the text.
    #[error("{0}")]
    Invalid(Located),
    /// Several values, each at its line and column, in the order of the text: at most
    /// [`MAX_FAULTS`](crate::scene::MAX_FAULTS), and whether more were found.
    #[error("{}", several(faults, *more))]
    Several {
        /// The faults said.
        faults: Vec<Located>,
        /// Whether there are more than these.
        more: bool,
    },
    /// A `--set KEY=VALUE` setting that cannot be applied to the text.
    #[error("--set {}: {}", printable::line(setting), printable::line(reason))]
    Override {
        /// The setting as the user wrote it.
        setting: String,
        /// Why it cannot be applied.
        reason: String,
    },
}

/// A message tied to a line and column of a scene's text, shown with that line.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Located {
    /// The name the text was given: its file's path, or a label.
    pub name: String,
    /// 1-based line.
    pub line: usize,
    /// 1-based column, in characters.
    pub column: usize,
    /// What is wrong and what was expected.
    pub message: String,
    /// The text of the offending line, for the caret display.
    pub source_line: String,
}

impl Located {
    /// Place `message` at the byte offset `span.start` of `text`.
    pub fn new(name: &str, text: &str, span: Range<usize>, message: impl Into<String>) -> Self {
        let start = floor_char_boundary(text, span.start.min(text.len()));
        let before = &text[..start];
        let line = before.matches('\n').count() + 1;
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        let column = text[line_start..start].chars().count() + 1;
        let source_line = text[line_start..]
            .lines()
            .next()
            .unwrap_or_default()
            .to_string();
        Located {
            name: name.to_string(),
            line,
            column,
            message: message.into(),
            source_line,
        }
    }
}

impl Located {
    /// `name:line:column: message` on one line, without the line shown (for a warning
    /// among others).
    pub fn brief(&self) -> String {
        format!(
            "{}:{}:{}: {}",
            printable::line(&self.name),
            self.line,
            self.column,
            printable::line(&self.message)
        )
    }
}

impl SceneError {
    /// The error on one line: a located one without its line shown, the first of
    /// several with the count of the others.
    pub fn brief(&self) -> String {
        match self {
            SceneError::Invalid(at) => at.brief(),
            SceneError::Several { faults, more } => format!(
                "{} (and {}{} more)",
                faults[0].brief(),
                if *more { "over " } else { "" },
                faults.len() - 1
            ),
            other => other.to_string(),
        }
    }

    /// Each place of the error, in the order of the text.
    pub fn places(&self) -> &[Located] {
        match self {
            SceneError::Invalid(at) => std::slice::from_ref(at),
            SceneError::Several { faults, .. } => faults,
            SceneError::Override { .. } => &[],
        }
    }
}

/// Several faults, each with its line shown, then how many and what may follow.
fn several(faults: &[Located], more: bool) -> String {
    let each: Vec<String> = faults.iter().map(Located::to_string).collect();
    let n = faults.len();
    let count = if more {
        format!("the first {n} errors; there are more, said once these are fixed")
    } else {
        format!("{n} errors; fixing them may show more: a table with an error is not read further")
    };
    format!("{}\n\n{count}", each.join("\n\n"))
}

fn floor_char_boundary(text: &str, mut index: usize) -> usize {
    while !text.is_char_boundary(index) {
        index -= 1;
    }
    index
}

/// The most characters of the offending line an error shows: a long line (a whole
/// scene on one line) is cut to a window around the column.
const SHOWN: usize = 100;

impl fmt::Display for Located {
    /// `name:line:column: message`, then the line with a caret under the column. Every
    /// part that comes from the text is escaped: the line may hold a control character.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "{}", self.brief())?;
        // The window of the line shown: all of it, or SHOWN characters around the column.
        let chars: Vec<char> = self.source_line.chars().collect();
        let at = (self.column - 1).min(chars.len());
        let start = at
            .saturating_sub(SHOWN / 2)
            .min(chars.len().saturating_sub(SHOWN));
        let end = (start + SHOWN).min(chars.len());
        // A tab is shown as one space (a terminal would widen it past the caret's column);
        // every other control character as its escape.
        let cut = |from: usize, to: usize| -> String {
            let spaced = chars[from..to].iter();
            spaced.map(|&c| if c == '\t' { ' ' } else { c }).collect()
        };
        let (lead, tail) = (
            if start > 0 { "…" } else { "" },
            if end < chars.len() { "…" } else { "" },
        );
        let before = format!("{lead}{}", printable::line(&cut(start, at)));
        let shown = format!("{before}{}{tail}", printable::line(&cut(at, end)));
        // The caret goes under the column as printed, after escapes widened the line.
        let caret = " ".repeat(before.chars().count());
        let gutter = " ".repeat(self.line.to_string().len());
        writeln!(f, "{gutter} |")?;
        writeln!(f, "{} | {shown}", self.line)?;
        write!(f, "{gutter} | {caret}^")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn offsets_become_lines_and_columns() {
        let text = "a = 1\nbé = 2\n";
        let at = Located::new("s.toml", text, 11..12, "bad");
        assert_eq!((at.line, at.column), (2, 5));
        assert_eq!(at.source_line, "bé = 2");
        assert_eq!(
            at.to_string(),
            "s.toml:2:5: bad\n  |\n2 | bé = 2\n  |     ^"
        );
    }

    #[test]
    fn a_long_line_is_shown_around_the_column() {
        let text = format!("x = [{}9]", "0, ".repeat(2_000_000));
        let at = Located::new("s.toml", &text, text.len() - 2..text.len() - 1, "bad");
        assert_eq!(at.column, text.len() - 1);
        let shown = at.to_string();
        let lines: Vec<&str> = shown.lines().collect();
        assert!(lines[2].chars().count() < 120, "{}", lines[2]);
        assert!(
            lines[2].starts_with("1 | …") && lines[2].ends_with("9]"),
            "{}",
            lines[2]
        );
        let caret = lines[3].chars().position(|c| c == '^').unwrap();
        assert_eq!(lines[2].chars().nth(caret), Some('9'), "{shown}");
    }

    #[test]
    fn a_tab_in_the_line_is_a_space_and_the_caret_stays_under_the_column() {
        let text = "[camera]\n\teye =\t\"x\"\n";
        let at = Located::new("t.toml", text, 16..19, "expected a point");
        let shown = at.to_string();
        let lines: Vec<&str> = shown.lines().collect();
        assert_eq!(lines[2], "2 |  eye = \"x\"", "{shown}");
        let caret = lines[3].find('^').unwrap();
        assert_eq!(&lines[2][caret..caret + 1], "\"", "{shown}");
    }

    #[test]
    fn control_characters_in_the_line_are_escaped_and_the_caret_follows() {
        let text = "name = \"a\u{1b}]0;x\u{7}\" x";
        let at = Located::new("s.toml", text, 17..18, "bad");
        let shown = at.to_string();
        assert!(
            !shown.chars().any(|c| c.is_control() && c != '\n'),
            "{shown}"
        );
        let lines: Vec<&str> = shown.lines().collect();
        let caret = lines[3].find('^').unwrap();
        assert_eq!(&lines[2][caret..], "x", "{shown}");
    }
}
