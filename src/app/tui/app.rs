//! The inspector's app: it owns the shared state and the panels, routes each event to the
//! overlay, the focused panel or the global keys, and applies what the panels ask for.
//! Nothing here draws pixels or computes optics: trees come from the tracer's recorder
//! and the preview from the preview tracer, when an event asks for them.

use super::component::{Action, Component, Context, Handled};
use super::focus::Focus;
use super::layout::{Areas, inner};
use super::message::{Effect, Msg};
use super::panels::Panels;
use super::panels::diagram::{DiagramLayout, DiagramPanel};
use super::panels::notes::{Notes, NotesPanel};
use super::panels::scroll::Scroll;
use super::panels::steps::StepsPanel;
use super::panels::tree::TreePanel;
use super::screen::Screen;
use super::state::State;
use crate::app::preview::{self, ColorMode};
use crate::app::source::SceneSource;
use crate::scene::Scene;
use crate::tree::Recording;
use ratatui::crossterm::event::{
    Event, KeyCode, KeyEvent, KeyEventKind, KeyModifiers, MouseButton, MouseEventKind,
};
use ratatui::layout::{Position, Rect};

/// The inspector.
pub struct App {
    state: State,
    panels: Panels,
    focus: Focus,
    /// Whether the diagram takes the preview's place.
    diagram: bool,
    /// The help, when open, and how far it is scrolled.
    help: Option<Scroll>,
    /// The terminal's size, and the panels' areas in it (None: too small).
    screen: Rect,
    areas: Option<Areas>,
    effects: Vec<Effect>,
}

impl App {
    /// The inspector on `scene`, on `pixel` (default: the image's centre).
    pub fn new(
        source: SceneSource,
        scene: Scene,
        pixel: Option<(u32, u32)>,
        color_mode: ColorMode,
    ) -> App {
        let notes = if scene.lesson.is_some() {
            Notes::Lesson
        } else {
            Notes::Details
        };
        App {
            state: State::new(source, scene, pixel, color_mode),
            panels: Panels {
                preview: Default::default(),
                diagram: Default::default(),
                tree: Default::default(),
                notes: NotesPanel::showing(notes),
                steps: Default::default(),
            },
            focus: Focus::Preview,
            diagram: false,
            help: None,
            screen: Rect::default(),
            areas: None,
            effects: Vec::new(),
        }
    }

    /// The shared state: the scene, the picked pixel and its recording.
    pub fn state(&self) -> &State {
        &self.state
    }

    /// The panel that has the keys.
    pub fn focus(&self) -> Focus {
        self.focus
    }

    /// What the bottom-left panel shows.
    pub fn notes(&self) -> Notes {
        self.panels.notes.shows
    }

    /// The ray selected in the tree.
    pub fn selected_ray(&self) -> usize {
        self.panels.tree.view.selected
    }

    /// The step of the computation shown.
    pub fn step(&self) -> usize {
        self.panels.steps.step
    }

    /// Whether the help is open.
    pub fn help_open(&self) -> bool {
        self.help.is_some()
    }

    /// Whether the diagram takes the preview's place.
    pub fn diagram_shown(&self) -> bool {
        self.diagram
    }

    /// The diagram panel's view state.
    pub fn diagram(&self) -> &DiagramPanel {
        &self.panels.diagram
    }

    /// The panels' areas on the screen, when it is large enough.
    pub fn areas(&self) -> Option<Areas> {
        self.areas
    }

    /// Where the diagram's figures go in its panel, as drawn now.
    pub fn diagram_layout(&self) -> Option<DiagramLayout> {
        let area = self.areas?.preview;
        Some(
            self.panels
                .diagram
                .layout(&self.context(false), inner(area)),
        )
    }

    /// What the app asks of the background, since it was last asked.
    pub fn take_effects(&mut self) -> Vec<Effect> {
        std::mem::take(&mut self.effects)
    }

    /// Take in a message: input, or the result of background work.
    pub fn handle(&mut self, msg: Msg) {
        match msg {
            Msg::Input(Event::Key(key)) => self.on_key(key),
            Msg::Input(Event::Mouse(mouse)) => {
                if mouse.kind == MouseEventKind::Down(MouseButton::Left) {
                    self.on_click(Position::new(mouse.column, mouse.row));
                }
            }
            Msg::Input(Event::Resize(width, height)) => self.resize(width, height),
            Msg::Input(_) => {}
            Msg::Reloaded { source, result } => {
                // A reload of a lesson the student has left since is of no interest.
                if source != self.state.source {
                    return;
                }
                match result {
                    Ok(scene) => {
                        self.state.replace_scene(*scene);
                        self.after_new_scene();
                        self.state.message = Some(format!("reloaded {}", self.state.path_shown()));
                    }
                    Err(e) => self.state.reload_error = Some(e.to_string()),
                }
            }
            Msg::RenderProgress(fraction) => self.state.render_progress = Some(fraction),
            Msg::Rendered(result) => {
                self.state.render_progress = None;
                self.state.message = Some(match result {
                    Ok(path) => format!("saved {}", path.display()),
                    Err(e) => format!("render failed: {e}"),
                });
            }
        }
    }

    /// A key event: the help first, then the focused panel, then the global keys.
    pub fn key(&mut self, key: KeyEvent) {
        self.handle(Msg::Input(Event::Key(key)));
    }

    /// The terminal has a new size: lay the panels out and trace the preview to fit.
    pub fn resize(&mut self, width: u16, height: u16) {
        self.screen = Rect::new(0, 0, width, height);
        self.areas = Areas::of(self.screen);
        self.refresh_preview();
    }

    fn on_key(&mut self, key: KeyEvent) {
        if key.kind == KeyEventKind::Release {
            return;
        }
        if let Some(scroll) = &mut self.help {
            // The help scrolls; any other key closes it, and q still quits.
            if scroll.on_key(key) == Handled::No {
                self.help = None;
                if key.code == KeyCode::Char('q') {
                    self.effects.push(Effect::Quit);
                }
            }
            return;
        }
        let ctx = context(&self.state, &self.panels, true);
        let handled = match self.focus {
            Focus::Preview if self.diagram => self.panels.diagram.on_key(key, &ctx),
            Focus::Preview => self.panels.preview.on_key(key, &ctx),
            Focus::Tree => self.panels.tree.on_key(key, &ctx),
            Focus::Notes => self.panels.notes.on_key(key, &ctx),
            Focus::Steps => self.panels.steps.on_key(key, &ctx),
        };
        match handled {
            Handled::No => self.global_key(key),
            Handled::Yes => {}
            Handled::Do(action) => self.act(action),
        }
    }

    fn global_key(&mut self, key: KeyEvent) {
        let ctx = self.context(false);
        let step = |by| self.panels.steps.go(by, &ctx);
        let action = match key.code {
            KeyCode::Char('n') => Some(step(1)),
            KeyCode::Char('p') => Some(step(-1)),
            KeyCode::Home => Some(Action::GoToStep(0)),
            KeyCode::End => Some(step(isize::MAX)),
            _ => None,
        };
        if let Some(action) = action {
            return self.act(action);
        }
        match key.code {
            KeyCode::Char('q') | KeyCode::Esc => self.effects.push(Effect::Quit),
            KeyCode::Char('c') if key.modifiers.contains(KeyModifiers::CONTROL) => {
                self.effects.push(Effect::Quit)
            }
            KeyCode::Char('?') => self.help = Some(Scroll::default()),
            KeyCode::Tab => self.focus = self.focus.next(1),
            KeyCode::BackTab => self.focus = self.focus.next(-1),
            KeyCode::Char('r') => self.start_render(),
            KeyCode::Char('[') => self.change_lesson(-1),
            KeyCode::Char(']') => self.change_lesson(1),
            KeyCode::Char('g') => self.next_probe(),
            KeyCode::Char('d') => {
                self.diagram = !self.diagram;
                self.refresh_preview();
            }
            KeyCode::Char('P') => self.toggle_pin(),
            KeyCode::Char('t') => {
                let lesson = self.state.scene.lesson.is_some();
                self.show_notes(match self.notes() {
                    Notes::Details if lesson => Notes::Lesson,
                    _ => Notes::Details,
                });
            }
            _ => {}
        }
    }

    /// A click selects the panel under it and hands it the click.
    fn on_click(&mut self, at: Position) {
        let Some(areas) = self.areas else { return };
        let ctx = context(&self.state, &self.panels, true);
        let handled = if areas.preview.contains(at) {
            self.focus = Focus::Preview;
            if self.diagram {
                self.panels.diagram.on_click(at, areas.preview, &ctx)
            } else {
                self.panels.preview.on_click(at, areas.preview, &ctx)
            }
        } else if areas.tree.contains(at) {
            self.focus = Focus::Tree;
            self.panels.tree.on_click(at, areas.tree, &ctx)
        } else {
            Handled::No
        };
        if let Handled::Do(action) = handled {
            self.act(action);
        }
    }

    /// Do what a panel asks: pick a pixel, select a ray, go to a step.
    pub fn act(&mut self, action: Action) {
        match action {
            Action::Pick(x, y) => self.pick(x, y),
            Action::SelectRay(node) => {
                self.panels
                    .tree
                    .view
                    .reveal(&self.state.recording.tree, node);
                self.scroll_details_up();
            }
            Action::GoToStep(index) => {
                self.panels.steps.step = index;
                if let Some(step) = self.state.recording.steps.get(index) {
                    let node = step.node;
                    self.act(Action::SelectRay(node));
                }
            }
        }
    }

    /// Pick a full-resolution pixel: its tree, from the top.
    fn pick(&mut self, x: u32, y: u32) {
        self.state.pick(x, y);
        self.panels.tree = TreePanel::default();
        self.panels.steps = StepsPanel::default();
        self.scroll_details_up();
    }

    /// After the scene changed under the same pixel: keep what the student looked at
    /// where it still exists, and show what a pinned tree says of the change.
    fn after_new_scene(&mut self) {
        let recording: &Recording = &self.state.recording;
        self.panels.tree.view.retain(&recording.tree);
        self.panels.steps.step = self
            .panels
            .steps
            .step
            .min(recording.steps.len().saturating_sub(1));
        if self.state.pinned.is_some() {
            self.show_notes(Notes::Comparison);
        }
        self.refresh_preview();
    }

    /// Trace the preview for its panel, when it shows.
    fn refresh_preview(&mut self) {
        let Some(areas) = self.areas.filter(|_| !self.diagram) else {
            return;
        };
        let inside = inner(areas.preview);
        let (w, h) = preview::fit(
            &self.state.scene,
            u32::from(inside.width),
            u32::from(inside.height),
        );
        self.state.trace_preview(w, h);
    }

    /// Show `notes` in the bottom-left panel, from the top.
    fn show_notes(&mut self, notes: Notes) {
        self.panels.notes = NotesPanel::showing(notes);
    }

    /// Details are of the selected ray: another ray's start at their top.
    fn scroll_details_up(&mut self) {
        if self.notes() == Notes::Details {
            self.show_notes(Notes::Details);
        }
    }

    fn start_render(&mut self) {
        if let Some(effect) = self.state.render_request() {
            self.effects.push(effect);
        }
    }

    /// Leave this lesson for the one `step` away (-1: previous, 1: next).
    fn change_lesson(&mut self, step: i64) {
        let Some(source) = self.state.source.neighbour(step) else {
            self.state.message = Some(match self.state.source {
                SceneSource::Lesson(_) => "no more lessons that way".to_string(),
                SceneSource::File(_) => {
                    "[ and ] move between lessons: open one with `raytree lesson N`".to_string()
                }
            });
            return;
        };
        match source.load() {
            Ok(scene) => {
                let mut fresh = App::new(source.clone(), scene, None, self.state.color_mode);
                // The running render and the focus belong to the session, not the scene.
                fresh.state.render_progress = self.state.render_progress;
                fresh.focus = self.focus;
                fresh.effects = std::mem::take(&mut self.effects);
                fresh.effects.push(Effect::Watch(source));
                fresh.resize(self.screen.width, self.screen.height);
                *self = fresh;
            }
            Err(e) => self.state.message = Some(e.to_string()),
        }
    }

    fn toggle_pin(&mut self) {
        let pinned = self.state.toggle_pin();
        self.show_notes(if pinned {
            Notes::Comparison
        } else {
            Notes::Details
        });
    }

    fn next_probe(&mut self) {
        if let Some((index, (x, y))) = self.state.next_probe() {
            self.pick(x, y);
            self.state.probe = Some(index);
        }
    }

    fn context(&self, focused: bool) -> Context<'_> {
        context(&self.state, &self.panels, focused)
    }

    /// Draw a frame from the state as it is: nothing is traced here.
    pub fn draw(&self, frame: &mut ratatui::Frame) {
        let screen = Screen {
            state: &self.state,
            panels: &self.panels,
            focus: self.focus,
            diagram: self.diagram,
            help: self.help,
        };
        frame.render_widget(screen, frame.area());
    }
}

/// What a panel is given: the state, and the selection the tree panel holds.
fn context<'a>(state: &'a State, panels: &Panels, focused: bool) -> Context<'a> {
    Context {
        state,
        selected: panels.tree.view.selected,
        focused,
    }
}
