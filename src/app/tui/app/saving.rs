//! Leaving the edits: the scene written to its file (not over a newer one on disk) or to
//! another, and quitting with edits unsaved.

use super::App;
use crate::app::edit::Editor;
use crate::app::output::OutputPath;
use crate::app::source::SceneSource;
use crate::app::tui::message::Effect;
use crate::printable;
use std::path::PathBuf;
use std::sync::atomic::AtomicBool;

impl App {
    /// Write the scene to its file (or to `path`), its comments and layout kept. A
    /// built-in lesson has no file: the command line offers where its copy goes. The
    /// scene's own file is not written over when it changed on disk since it was read
    /// (unless `force`): a change that does not load left the edits on the text before
    /// it, and writing them would lose it.
    pub(super) fn write(&mut self, path: Option<PathBuf>, force: bool) {
        // No edits unsaved, and the file holds the scene shown: nothing to write.
        let own = self.state.source.path();
        let unchanged = || {
            let read = self.state.source.read();
            read.is_ok_and(|read| Some(read.text.as_ref()) == self.state.text.as_deref())
        };
        let unsaved = self.state.editor.as_ref().is_some_and(Editor::unsaved);
        if path.is_none() && !unsaved && !self.state.built_in && unchanged() {
            return self.state.say(format!(
                "nothing to write: no edits, and {} holds the scene shown",
                printable::line(&own.display().to_string())
            ));
        }
        let (text, base) = match self.editor() {
            Ok(editor) => (editor.text(), editor.base().to_string()),
            Err(why) => return self.state.say(why),
        };
        let target = match path {
            Some(path) => path,
            None if self.state.built_in => {
                let shown = own.display().to_string();
                self.prompt(&format!("write {shown}"));
                return self.state.say(format!(
                    "the lesson is built in: Enter writes an editable copy to {shown} (or type another path)"
                ));
            }
            None => own.clone(),
        };
        let is_own = target == own;
        let changed = || self.state.source.read().is_ok_and(|read| read.text != base);
        if is_own && !force && changed() {
            let loads = if self.state.reload_error.is_some() {
                ", and does not load"
            } else {
                ""
            };
            return self.state.say(format!(
                "not written: {} changed on disk since it was read{loads}; fix it there (your edits are applied to it again), or :write! to replace it with the scene shown",
                printable::line(&own.display().to_string())
            ));
        }
        // A lesson's copy goes to ./lessons/, made if it is missing.
        if is_own && let (SceneSource::Lesson(_), Some(folder)) = (&self.state.source, own.parent())
        {
            let _ = std::fs::create_dir_all(folder);
        }
        let written = OutputPath::new(&target, "toml")
            .and_then(|output| output.write(text.as_bytes(), &AtomicBool::new(false)));
        if let Err(e) = written {
            return self.state.say(format!("cannot write: {e}"));
        }
        if !is_own {
            return self.state.say(format!(
                "wrote {}; the scene's own file keeps its text",
                target.display()
            ));
        }
        // The file's text is the scene shown's now.
        self.state.text = Some(text);
        let built_in = std::mem::take(&mut self.state.built_in);
        if let Some(editor) = self.state.editor.as_mut() {
            editor.saved();
            if built_in {
                // Errors name the copy from now on, as a reading of it would.
                editor.rename(&own.display().to_string());
            }
        }
        if built_in {
            // Its copy is the lesson now: watch it for edits.
            self.effects.push(Effect::Watch(self.state.source.clone()));
        }
        self.state.say(format!("wrote {}", target.display()));
    }

    /// Leave, unless edits are unsaved: then say so once, and leave the second time.
    pub(super) fn quit(&mut self, force: bool) {
        let unsaved = self.state.editor.as_ref().is_some_and(Editor::unsaved);
        if unsaved && !force && !std::mem::replace(&mut self.quit_asked, true) {
            return self
                .state
                .say("edits not saved: :write saves them, q again (or :q!) quits without saving");
        }
        self.effects.push(Effect::Quit);
    }
}
