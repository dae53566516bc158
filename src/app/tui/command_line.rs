//! The command line `:` opens at the bottom of the screen: a line of text with a cursor,
//! its history, and completion of its last word.

use crate::app::edit::complete;
use crate::scene::SceneDocument;
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

/// The most lines the history keeps.
const HISTORY: usize = 100;

/// A line being typed.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct CommandLine {
    /// The text, without the `:`.
    pub text: String,
    /// The cursor, in characters from the start.
    pub cursor: usize,
    /// The completions of the last word offered by the last Tab, and which one shows.
    pub completions: Vec<String>,
    completion: usize,
    /// The history line shown (counted back from the newest), while going through it.
    recalled: Option<usize>,
    /// What the line answers, shown before it in place of `:`: a quiz's question.
    pub prompt: Option<&'static str>,
}

/// What a key did to the command line.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Typed {
    /// Still typing.
    Editing,
    /// Enter: run this line.
    Run(String),
    /// Esc: the line is dropped.
    Cancelled,
}

impl CommandLine {
    /// An empty line that answers `prompt` rather than running a command.
    pub fn answering(prompt: &'static str) -> CommandLine {
        CommandLine {
            prompt: Some(prompt),
            ..CommandLine::default()
        }
    }

    /// A line holding `text`, the cursor at its end.
    pub fn with(text: &str) -> CommandLine {
        CommandLine {
            text: text.to_string(),
            cursor: text.chars().count(),
            ..CommandLine::default()
        }
    }

    /// Take a key; `history` is the lines run before, oldest first, and `doc` what
    /// completion draws keys and names from.
    pub fn key(&mut self, key: KeyEvent, history: &[String], doc: Option<&SceneDocument>) -> Typed {
        if key.code != KeyCode::Tab {
            self.completions.clear();
        }
        let len = self.text.chars().count();
        match key.code {
            KeyCode::Enter => return Typed::Run(self.text.trim().to_string()),
            KeyCode::Esc => return Typed::Cancelled,
            // The line-editing keys of a shell; other control keys type nothing. (AltGr,
            // which types `[` or `@` on many keyboards, comes as Ctrl and Alt together.)
            KeyCode::Char(c)
                if key.modifiers.contains(KeyModifiers::CONTROL)
                    && !key.modifiers.contains(KeyModifiers::ALT) =>
            {
                match c {
                    'c' => return Typed::Cancelled,
                    'a' => self.cursor = 0,
                    'e' => self.cursor = len,
                    'u' => {
                        let at = self.byte(self.cursor);
                        self.text.replace_range(..at, "");
                        self.cursor = 0;
                    }
                    'k' => {
                        let at = self.byte(self.cursor);
                        self.text.truncate(at);
                    }
                    'w' => {
                        let before: Vec<char> = self.text.chars().take(self.cursor).collect();
                        let spaces = before
                            .iter()
                            .rev()
                            .take_while(|c| c.is_whitespace())
                            .count();
                        let word = before[..before.len() - spaces]
                            .iter()
                            .rev()
                            .take_while(|c| !c.is_whitespace())
                            .count();
                        let from = self.byte(self.cursor - spaces - word);
                        let to = self.byte(self.cursor);
                        self.text.replace_range(from..to, "");
                        self.cursor -= spaces + word;
                    }
                    _ => {}
                }
            }
            KeyCode::Backspace if self.text.is_empty() => return Typed::Cancelled,
            KeyCode::Backspace if self.cursor > 0 => {
                self.cursor -= 1;
                self.remove_at(self.cursor);
            }
            KeyCode::Delete if self.cursor < len => self.remove_at(self.cursor),
            KeyCode::Left => self.cursor = self.cursor.saturating_sub(1),
            KeyCode::Right => self.cursor = (self.cursor + 1).min(len),
            KeyCode::Home => self.cursor = 0,
            KeyCode::End => self.cursor = len,
            KeyCode::Up => self.recall(history, 1),
            KeyCode::Down => self.recall(history, -1),
            KeyCode::Tab => self.complete(doc),
            KeyCode::Char(c) => {
                let at = self.byte(self.cursor);
                self.text.insert(at, c);
                self.cursor += 1;
            }
            _ => {}
        }
        Typed::Editing
    }

    /// The next completion of the last word (the first Tab lists them all).
    fn complete(&mut self, doc: Option<&SceneDocument>) {
        if self.completions.is_empty() {
            let Some(doc) = doc else { return };
            self.completions = complete(&self.text, doc);
            self.completion = 0;
            // One completion, or a prefix they all share, is taken at once.
            if let Some(shared) = shared_prefix(&self.completions)
                && shared.len() > self.text.len()
            {
                self.set_text(&shared);
                if self.completions.len() == 1 {
                    self.completions.clear();
                }
                return;
            }
        } else {
            self.completion = (self.completion + 1) % self.completions.len();
        }
        if let Some(line) = self.completions.get(self.completion).cloned() {
            self.set_text(&line);
        }
    }

    /// An older (`by` 1) or newer (-1) line of the history.
    fn recall(&mut self, history: &[String], by: isize) {
        let back = match (self.recalled, by) {
            (None, 1) => Some(0),
            (None, _) => None,
            (Some(i), 1) => Some((i + 1).min(history.len().saturating_sub(1))),
            (Some(0), _) => None,
            (Some(i), _) => Some(i - 1),
        };
        self.recalled = back.filter(|&i| i < history.len());
        let text = match self.recalled {
            Some(i) => history[history.len() - 1 - i].clone(),
            None => String::new(),
        };
        self.set_text(&text);
    }

    fn set_text(&mut self, text: &str) {
        self.text = text.to_string();
        self.cursor = text.chars().count();
    }

    fn remove_at(&mut self, index: usize) {
        let at = self.byte(index);
        self.text.remove(at);
    }

    fn byte(&self, index: usize) -> usize {
        self.text
            .char_indices()
            .nth(index)
            .map_or(self.text.len(), |(i, _)| i)
    }
}

/// Keep `line` at the end of the history (once, the newest last).
pub fn remember(history: &mut Vec<String>, line: &str) {
    if line.is_empty() || history.last().is_some_and(|l| l == line) {
        return;
    }
    if history.len() == HISTORY {
        history.remove(0);
    }
    history.push(line.to_string());
}

/// The longest start all of `lines` share.
fn shared_prefix(lines: &[String]) -> Option<String> {
    let first = lines.first()?;
    let mut end = first.len();
    for line in &lines[1..] {
        end = end.min(
            first
                .char_indices()
                .zip(line.chars())
                .take_while(|((_, a), b)| a == b)
                .last()
                .map_or(0, |((i, a), _)| i + a.len_utf8()),
        );
    }
    Some(first[..end].to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn typed(line: &mut CommandLine, keys: &str, doc: Option<&SceneDocument>) {
        for c in keys.chars() {
            let code = match c {
                '\t' => KeyCode::Tab,
                '<' => KeyCode::Backspace,
                c => KeyCode::Char(c),
            };
            line.key(KeyEvent::new(code, KeyModifiers::NONE), &[], doc);
        }
    }

    #[test]
    fn typing_editing_and_running_a_line() {
        let mut line = CommandLine::default();
        typed(&mut line, "set x<y 1", None);
        assert_eq!(line.text, "set y 1");
        line.key(KeyEvent::new(KeyCode::Home, KeyModifiers::NONE), &[], None);
        typed(&mut line, "  ", None);
        assert_eq!(line.text, "  set y 1");
        let run = line.key(KeyEvent::new(KeyCode::Enter, KeyModifiers::NONE), &[], None);
        assert_eq!(run, Typed::Run("set y 1".into()));
    }

    #[test]
    fn the_shells_line_editing_keys_edit_and_other_control_keys_type_nothing() {
        let control = |line: &mut CommandLine, c: char| {
            line.key(
                KeyEvent::new(KeyCode::Char(c), KeyModifiers::CONTROL),
                &[],
                None,
            )
        };
        let mut line = CommandLine::default();
        typed(&mut line, "set render.max_depth  2", None);
        control(&mut line, 'w');
        assert_eq!(line.text, "set render.max_depth  ");
        control(&mut line, 'w');
        assert_eq!(line.text, "set ");
        control(&mut line, 'x');
        assert_eq!(line.text, "set ", "an unknown control key types nothing");
        control(&mut line, 'a');
        typed(&mut line, ":", None);
        assert_eq!((line.text.as_str(), line.cursor), (":set ", 1));
        control(&mut line, 'k');
        assert_eq!(line.text, ":");
        control(&mut line, 'e');
        typed(&mut line, "cut", None);
        control(&mut line, 'u');
        assert_eq!((line.text.as_str(), line.cursor), ("", 0));
        // Words of more than one byte a character, the cursor inside the line.
        typed(&mut line, "set lights.ışık.intensity 2", None);
        for _ in 0..12 {
            line.key(KeyEvent::new(KeyCode::Left, KeyModifiers::NONE), &[], None);
        }
        control(&mut line, 'w');
        assert_eq!((line.text.as_str(), line.cursor), ("set .intensity 2", 4));
        control(&mut line, 'k');
        assert_eq!(line.text, "set ");
        // AltGr is Ctrl and Alt together: it types.
        let altgr = KeyModifiers::CONTROL | KeyModifiers::ALT;
        line.key(KeyEvent::new(KeyCode::Char('['), altgr), &[], None);
        assert_eq!(line.text, "set [");
        assert_eq!(control(&mut line, 'c'), Typed::Cancelled);
    }

    #[test]
    fn tab_completes_and_cycles() {
        let doc =
            SceneDocument::parse("[render]\nmax_depth = 3\n[[spheres]]\nradius = 1\n").unwrap();
        let mut line = CommandLine::default();
        typed(&mut line, "se\t", Some(&doc));
        assert_eq!(line.text, "set", "one command starts so");
        typed(&mut line, " sp\t", Some(&doc));
        assert_eq!(line.text, "set spheres.0.radius");
        typed(&mut line, " \t", Some(&doc));
        assert_eq!(line.text, "set spheres.0.radius 1", "its value now");
        let mut line = CommandLine::with("re");
        typed(&mut line, "\t", Some(&doc));
        assert_eq!(line.completions, ["redo", "remove", "reset"]);
        assert_eq!(line.text, "redo");
        typed(&mut line, "\t", Some(&doc));
        assert_eq!(line.text, "remove");
    }

    #[test]
    fn up_and_down_go_through_the_history() {
        let mut history = Vec::new();
        for l in ["undo", "set a 1", "set a 1", "write"] {
            remember(&mut history, l);
        }
        assert_eq!(history, ["undo", "set a 1", "write"]);
        let mut line = CommandLine::default();
        let up = KeyEvent::new(KeyCode::Up, KeyModifiers::NONE);
        let down = KeyEvent::new(KeyCode::Down, KeyModifiers::NONE);
        line.key(up, &history, None);
        assert_eq!(line.text, "write");
        line.key(up, &history, None);
        line.key(up, &history, None);
        line.key(up, &history, None);
        assert_eq!(line.text, "undo", "the oldest, and no further");
        line.key(down, &history, None);
        assert_eq!(line.text, "set a 1");
        line.key(down, &history, None);
        line.key(down, &history, None);
        assert_eq!(line.text, "", "past the newest: an empty line");
    }
}
