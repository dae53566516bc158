use std::fmt;
use std::ops::Range;
use std::path::{Path, PathBuf};

/// A scene file that could not be read or understood, with the place to look.
#[derive(Debug, thiserror::Error)]
pub enum SceneError {
    #[error("{}: cannot read the scene: {source}", file.display())]
    Read {
        file: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("{}: {reason}", file.display())]
    File { file: PathBuf, reason: String },
    #[error("{0}")]
    Invalid(Located),
    #[error("--set {setting}: {reason}")]
    Override { setting: String, reason: String },
    #[error("there is no lesson {number}; the lessons are {valid} (see `raytree lessons`)")]
    NoLesson { number: u32, valid: String },
}

/// A message tied to a line and column of a scene file, shown with that line.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Located {
    pub file: PathBuf,
    /// 1-based line.
    pub line: usize,
    /// 1-based column, in characters.
    pub column: usize,
    pub message: String,
    /// The text of the offending line, for the caret display.
    pub source_line: String,
}

impl Located {
    /// Place `message` at the byte offset `span.start` of `text`.
    pub fn new(file: &Path, text: &str, span: Range<usize>, message: impl Into<String>) -> Self {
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
            file: file.to_path_buf(),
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
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "{}:{}:{}: {}",
            self.file.display(),
            self.line,
            self.column,
            self.message
        )?;
        let gutter = self.line.to_string().len();
        writeln!(f, "{:gutter$} |", "")?;
        writeln!(f, "{} | {}", self.line, self.source_line)?;
        write!(f, "{:gutter$} | {:>col$}", "", "^", col = self.column)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn offsets_become_lines_and_columns() {
        let text = "a = 1\nbé = 2\n";
        let at = Located::new(Path::new("s.toml"), text, 11..12, "bad");
        assert_eq!((at.line, at.column), (2, 5));
        assert_eq!(at.source_line, "bé = 2");
        assert_eq!(
            at.to_string(),
            "s.toml:2:5: bad\n  |\n2 | bé = 2\n  |     ^"
        );
    }
}
