use crate::printable;
use std::fmt;
use std::ops::Range;

/// Scene text that could not be understood, with the place to look.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum SceneError {
    /// A value, key or the syntax at a line and column of the text.
    #[error("{0}")]
    Invalid(Located),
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

fn floor_char_boundary(text: &str, mut index: usize) -> usize {
    while !text.is_char_boundary(index) {
        index -= 1;
    }
    index
}

impl fmt::Display for Located {
    /// `name:line:column: message`, then the line with a caret under the column. Every
    /// part that comes from the text is escaped: the line may hold a control character.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "{}:{}:{}: {}",
            printable::line(&self.name),
            self.line,
            self.column,
            printable::line(&self.message)
        )?;
        let gutter = self.line.to_string().len();
        // The caret goes under the column as printed, after escapes widened the line.
        let before: String = self.source_line.chars().take(self.column - 1).collect();
        let column = printable::line(&before).chars().count() + 1;
        writeln!(f, "{:gutter$} |", "")?;
        writeln!(f, "{} | {}", self.line, printable::line(&self.source_line))?;
        write!(f, "{:gutter$} | {:>column$}", "", "^")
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
