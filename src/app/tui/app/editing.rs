//! Changing the scene from the inspector: the command line, edits with undo and redo, a
//! sphere put where the pixel looks, and the scene read again after a change on disk.

use super::App;
use crate::app::commands::check_pixel;
use crate::app::edit::{Command, Edit, Editor};
use crate::app::source::SceneText;
use crate::app::tui::command_line::{CommandLine, Typed, remember};
use crate::app::tui::component::Action;
use crate::app::tui::focus::{Focus, Tab};
use crate::app::tui::panels::edit::number_text;
use crate::app::tui::panels::overlay::Overlay;
use crate::app::tui::panels::scroll::Scroll;
use crate::geometry::Shape;
use crate::scene::{Override, Reuse, Scene};
use ratatui::crossterm::event::KeyEvent;
use std::sync::Arc;

impl App {
    /// Start with `--set` settings applied: edits of the scene not yet saved.
    pub fn apply_settings(&mut self, settings: &[Override]) {
        for setting in settings {
            let set = Edit::Set {
                key: setting.key.clone(),
                value: setting.value.clone(),
            };
            self.edit(set, false);
        }
    }

    /// Open the command line holding `text`.
    pub(super) fn prompt(&mut self, text: &str) {
        // Completion draws on the file's keys and names.
        let _ = self.editor();
        self.state.command = Some(CommandLine::with(text));
    }

    /// A key while the command line is open.
    pub(super) fn command_key(&mut self, key: KeyEvent) {
        let doc = self.state.editor.as_ref().map(|e| e.document());
        let Some(line) = self.state.command.as_mut() else {
            return;
        };
        match line.key(key, &self.state.history, doc) {
            Typed::Editing => {}
            Typed::Cancelled => {
                let answering = line.prompt.is_some();
                self.state.command = None;
                // The question stays said, without the prediction line's keys: the
                // status line says first that Q brings it back.
                if answering && let Some(run) = self.state.quiz.as_ref().filter(|q| q.hiding()) {
                    self.state.message = Some(run.question_line());
                }
            }
            // A prediction for the question asked, not a command.
            Typed::Run(text) if line.prompt.is_some() => {
                self.state.command = None;
                self.quiz_answer(&text);
            }
            Typed::Run(text) => {
                self.state.command = None;
                remember(&mut self.state.history, &text);
                self.run_command(&text);
            }
        }
    }

    /// Do what a command line says.
    pub fn run_command(&mut self, line: &str) {
        let command = match Command::parse(line) {
            Ok(command) => command,
            Err(why) => return self.state.say(why),
        };
        match command {
            Command::Edit(edit) => self.edit(edit, false),
            Command::Undo => self.undo(),
            Command::Redo => self.redo(),
            Command::Write { path, force } => self.write(path, force),
            Command::Reset => self.reset(),
            Command::Quit { force } => self.quit(force),
            Command::Help => self.overlay = Some((Overlay::Help, Scroll::default())),
            Command::Pixel { x, y } => match check_pixel(&self.state.scene, (x, y)) {
                Ok(()) => self.act(Action::Pick(x, y)),
                Err(outside) => self.state.say(outside.to_string()),
            },
        }
    }

    /// Change the scene: the edit is checked as the file would be, and refused with the
    /// loader's own message if it does not load. The tree before it stays pinned, to
    /// compare with. With `step` (the edit panel's + and −), a new value for the key the
    /// last edit set replaces that edit, and the tree pinned before it stays.
    pub fn edit(&mut self, edit: Edit, step: bool) {
        if self.question_waits(true, "the scene can be changed") {
            return;
        }
        let merging =
            step && (self.state.editor.as_ref()).is_some_and(|editor| editor.steps_last(&edit));
        let mut what = edit.to_string();
        let result = match self.editor() {
            Ok(editor) => {
                // A name may be an object's and a material's: say which one goes.
                if let Edit::Remove { name } = &edit
                    && let Some(key) = editor.document().find(name)
                {
                    what += &format!(" ({key})");
                }
                editor.apply(edit, step)
            }
            Err(why) => return self.state.say(why),
        };
        match result {
            Ok(scene) => {
                if !merging {
                    self.pin_before_change();
                }
                self.show_edited(scene, &what);
            }
            Err(refused) => self.state.say(format!("refused: {refused}")),
        }
    }

    /// Whether a question waits for its prediction, said if so with what `then` can be
    /// done once it is answered. The scene is not changed meanwhile (`with_set`: also for
    /// a question with --set, which asks what its change does), nor another tree or view
    /// shown: the tree of a change, of a pixel or ray beside the question's, a debug
    /// view's scale, would show the answer or nearly.
    pub(super) fn question_waits(&mut self, with_set: bool, then: &str) -> bool {
        let waits = self
            .state
            .quiz
            .as_ref()
            .is_some_and(|q| q.hiding() && (with_set || q.kept_back().is_some()));
        if waits {
            self.state.say(format!(
                "a question waits for your prediction: Q, then type it; {then} once it is answered"
            ));
        }
        waits
    }

    /// Undo the last edit.
    pub(super) fn undo(&mut self) {
        if self.question_waits(true, "the scene can be changed") {
            return;
        }
        let undone = self
            .state
            .editor
            .as_ref()
            .and_then(|e| e.edits().last())
            .map(Edit::to_string);
        match self.state.editor.as_mut().and_then(Editor::undo) {
            Some(scene) => {
                self.show_edited(scene, &format!("undid {}", undone.unwrap_or_default()))
            }
            None => self.state.say("nothing to undo"),
        }
    }

    /// Redo the last edit undone.
    pub(super) fn redo(&mut self) {
        if self.question_waits(true, "the scene can be changed") {
            return;
        }
        match self.state.editor.as_mut().and_then(Editor::redo) {
            Some(Ok(scene)) => {
                let redone = self
                    .state
                    .editor
                    .as_ref()
                    .and_then(|e| e.edits().last())
                    .map(Edit::to_string);
                self.show_edited(scene, &format!("redid {}", redone.unwrap_or_default()));
            }
            Some(Err(refused)) => self.state.say(format!("refused: {refused}")),
            None => self.state.say("nothing to redo"),
        }
    }

    /// Drop every edit: the file as saved.
    fn reset(&mut self) {
        if self.question_waits(true, "the scene can be changed") {
            return;
        }
        match self.state.editor.as_mut() {
            Some(editor) if editor.unsaved() => {
                let scene = editor.reset();
                self.show_edited(scene, "reset to the file as saved");
            }
            _ => self.state.say("no edits to drop"),
        }
    }

    /// Put a sphere where the picked pixel's ray meets a surface, resting on it, and open
    /// it in the edit panel.
    pub(super) fn add_sphere_here(&mut self) {
        let hit = self.state.recording.as_ref().and_then(|r| r.tree.root.hit);
        let Some(hit) = hit else {
            return self
                .state
                .say("the picked pixel shows no surface: pick one to put a sphere on");
        };
        // A size that looks the same whatever the scene's scale: a twentieth of the way
        // from the eye.
        let distance = (hit.point - self.state.scene.camera.eye).length();
        let radius = (distance * 0.05 * 100.0).round().max(1.0) / 100.0;
        let center = hit.point + hit.normal * radius;
        let spheres = |scene: &Scene| {
            scene
                .objects
                .iter()
                .filter(|o| matches!(o.shape, Shape::Sphere(_)))
                .count()
        };
        let before = spheres(&self.state.scene);
        let add = Edit::Add {
            kind: "sphere".into(),
            name: None,
            fields: vec![
                (
                    "center".into(),
                    format!("[{}]", center.to_array().map(number_text).join(", ")),
                ),
                ("radius".into(), number_text(radius)),
            ],
        };
        self.edit(add, false);
        if spheres(&self.state.scene) > before {
            self.open_edit(Some(format!("spheres.{before}")));
        }
    }

    /// The edit panel, on `target` (None: what the picked pixel shows).
    pub(super) fn open_edit(&mut self, target: Option<String>) {
        if let Err(why) = self.editor() {
            return self.state.say(why);
        }
        let panel = &mut self.panels.edit;
        // Coming back to the same target keeps the row chosen on it.
        if panel.target != target {
            panel.row = 0;
        }
        panel.pixel = target.as_ref().map(|_| self.state.cursor);
        panel.target = target;
        self.editing = true;
        self.show_tab(Tab::Edit);
        self.focus = Focus::Tabs;
    }

    /// The editor of the scene's file, read now if there is none yet.
    pub(super) fn editor(&mut self) -> Result<&mut Editor, String> {
        if self.state.editor.is_none() {
            let path = self.state.source.path();
            let text = match &self.state.text {
                // The file was deleted or moved away (a lesson's copy too, which would
                // read as the built-in lesson): the editor starts from the text of the
                // scene shown, so that `:write` can put it back.
                Some(shown) if !self.state.built_in && !path.exists() => SceneText {
                    name: path.to_string_lossy().into_owned(),
                    text: shown.clone().into(),
                    folder: self.state.source.folder(),
                },
                _ => self.state.source.read().map_err(|e| e.to_string())?,
            };
            let shown = Reuse::of(&self.state.scene);
            let editor = Editor::new(&text.name, &text.text, &text.folder, shown).map_err(|e| {
                format!("the scene file does not load as it is, so it cannot be edited here: {e}")
            })?;
            self.state.editor = Some(editor);
        }
        Ok(self.state.editor.as_mut().expect("made above"))
    }

    /// The tree before an edit or a reload, pinned to compare with (unless the user
    /// pinned one).
    pub(super) fn pin_before_change(&mut self) {
        if self.state.pinned.is_some() && !self.auto_pinned {
            return;
        }
        if let Some(recording) = &self.state.recording {
            self.state.pinned = Some(recording.clone());
            self.auto_pinned = true;
        }
    }

    /// Show the edited scene: the same pixel's tree, a new preview.
    fn show_edited(&mut self, scene: Scene, what: &str) {
        self.editing = true;
        let before = std::mem::replace(&mut self.state.scene, Arc::new(scene));
        let (x, y) = self.state.cursor;
        self.pick(x, y);
        self.trace_preview(true);
        self.compare();
        self.quit_asked = false;
        let edited = self
            .state
            .editor
            .as_ref()
            .is_some_and(|e| !e.edits().is_empty());
        self.state.say(if edited {
            format!("{what} · u undoes, :write saves, 6 compares with before")
        } else {
            // Every edit undone: there is nothing to save.
            format!("{what} · as in the file again, Ctrl-R redoes")
        });
        self.warn_of(Scene::warnings, Some(&before));
        self.watch_meshes_shown();
    }
}
