//! The inspector's app: it owns the shared state and the panels, routes each event to the
//! overlay, the focused panel or the global keys, and applies what the panels ask for.
//! Nothing here draws pixels or computes optics: trees come from the tracer's recorder
//! and the preview from the preview tracer, when an event asks for them.

mod editing;
mod input;
mod quizzing;
mod reloading;
mod saving;
mod views;
mod work;

use super::component::Context;
use super::focus::{Focus, Tab};
use super::jobs::TREE_BUDGET;
use super::layout::{Areas, Arrangement, inner};
use super::message::{Effect, Msg};
use super::panels::diagram::{DiagramLayout, DiagramPanel};
use super::panels::notes::{Notes, NotesPanel};
use super::panels::overlay::Overlay;
use super::panels::scroll::Scroll;
use super::panels::{Panels, status};
use super::screen::Screen;
use super::state::State;
use crate::app::preview::ColorMode;
use crate::app::source::SceneSource;
use crate::scene::Scene;
use ratatui::crossterm::event::{Event, KeyEvent, MouseButton, MouseEventKind};
use ratatui::layout::{Position, Rect};

/// The inspector.
pub struct App {
    state: State,
    panels: Panels,
    focus: Focus,
    /// What the tabbed panel shows.
    tab: Tab,
    /// What it showed before the comparison, to go back to when the tree is unpinned.
    before_compare: Tab,
    /// Whether the focused panel takes the whole screen (for a projector).
    zoom: bool,
    /// Whether the diagram takes the preview's place.
    diagram: bool,
    /// The overlay open (the help, the messages), and how far it is scrolled.
    overlay: Option<(Overlay, Scroll)>,
    /// Expand every ray of the next tree that arrives (a probe's).
    open_everything: bool,
    /// The pinned tree is the one from before the edits, pinned by them (not the user).
    auto_pinned: bool,
    /// `q` was pressed once with edits unsaved: the next one quits.
    quit_asked: bool,
    /// The edit panel was opened or an edit made: its tab shows from then on, not for an
    /// editor begun only for the command line's completion.
    editing: bool,
    /// The terminal's size.
    screen: Rect,
    effects: Vec<Effect>,
}

impl App {
    /// The inspector on `scene`, on `pixel` (default: the image's centre). Its first
    /// effect asks for the pixel's tree; the preview is asked for once the size is known.
    pub fn new(
        source: SceneSource,
        scene: Scene,
        pixel: Option<(u32, u32)>,
        color_mode: ColorMode,
    ) -> App {
        let tab = if scene.lesson.is_some() {
            Tab::Lesson
        } else {
            Tab::Steps
        };
        let mut app = App {
            state: State::new(source, scene, pixel, color_mode),
            panels: Panels {
                preview: Default::default(),
                diagram: Default::default(),
                tree: Default::default(),
                details: NotesPanel::showing(Notes::Details),
                lesson: NotesPanel::showing(Notes::Lesson),
                compare: NotesPanel::showing(Notes::Comparison),
                steps: Default::default(),
                edit: Default::default(),
            },
            focus: Focus::Preview,
            tab,
            before_compare: tab,
            zoom: false,
            diagram: false,
            overlay: None,
            open_everything: false,
            auto_pinned: false,
            quit_asked: false,
            editing: false,
            screen: Rect::default(),
            effects: Vec::new(),
        };
        app.warn_about_meshes();
        app.trace_tree(Some(TREE_BUDGET));
        app
    }

    /// The shared state: the scene, the picked pixel and its recording.
    pub fn state(&self) -> &State {
        &self.state
    }

    /// Say `text` in the status line (and keep it among the recent messages).
    pub fn say(&mut self, text: impl Into<String>) {
        self.state.say(text);
    }

    /// The panel that has the keys.
    pub fn focus(&self) -> Focus {
        self.focus
    }

    /// What the tabbed panel shows.
    pub fn tab(&self) -> Tab {
        self.tab
    }

    /// Whether the focused panel takes the whole screen.
    pub fn zoomed(&self) -> bool {
        self.zoom
    }

    /// The ray selected in the tree.
    pub fn selected_ray(&self) -> usize {
        self.panels.selected(&self.state)
    }

    /// The step of the computation shown.
    pub fn step(&self) -> usize {
        self.panels.steps.step
    }

    /// Whether the help is open.
    pub fn help_open(&self) -> bool {
        self.overlay().is_some_and(|o| o == Overlay::Help)
    }

    /// The overlay open, if any.
    pub fn overlay(&self) -> Option<Overlay> {
        self.overlay.map(|(overlay, _)| overlay)
    }

    /// Whether the diagram takes the preview's place.
    pub fn diagram_shown(&self) -> bool {
        self.diagram
    }

    /// The diagram panel's view state.
    pub fn diagram(&self) -> &DiagramPanel {
        &self.panels.diagram
    }

    /// What the layout depends on besides the screen's size.
    fn arrangement(&self) -> Arrangement {
        let camera = &self.state.scene.camera;
        Arrangement {
            aspect: f64::from(camera.width) / f64::from(camera.height),
            tab: self.tab,
            zoomed: self.zoom.then_some(self.focus),
            status_rows: status::rows(&self.state, self.screen.width),
            compare_rows: self
                .state
                .comparison
                .as_ref()
                .map_or(0, |c| c.line_count() as u16 + 2),
            tree_rows: self.panels.tree.rows_wanted(&self.state),
        }
    }

    /// The panels' areas on the screen, when it is large enough.
    pub fn areas(&self) -> Option<Areas> {
        Areas::of(self.screen, self.arrangement())
    }

    /// Whether the details have a panel of their own on this screen (else they are a
    /// tab), zoomed or not.
    fn details_apart(&self) -> bool {
        let unzoomed = Arrangement {
            zoomed: None,
            ..self.arrangement()
        };
        Areas::of(self.screen, unzoomed).is_none_or(|a| a.details_apart())
    }

    /// Where the diagram's figures go in its panel, as drawn now.
    pub fn diagram_layout(&self) -> Option<DiagramLayout> {
        let area = self.areas()?.preview;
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
                let at = Position::new(mouse.column, mouse.row);
                match mouse.kind {
                    MouseEventKind::Down(MouseButton::Left) => self.on_click(at),
                    MouseEventKind::ScrollDown => self.on_wheel(at, true),
                    MouseEventKind::ScrollUp => self.on_wheel(at, false),
                    _ => {}
                }
            }
            Msg::Input(Event::Resize(width, height)) => self.resize(width, height),
            Msg::Input(_) => {}
            Msg::Rereading { source } => self.state.rereading = source == self.state.source,
            Msg::Reloaded { source, result } => {
                // A reload of a lesson the student has left since is of no interest.
                if source != self.state.source {
                    return;
                }
                self.state.rereading = false;
                match result {
                    Ok(scene) => self.reloaded(*scene),
                    Err(e) => {
                        self.state.reload_failed(e.to_string());
                        // The mesh files shown may be those that changed.
                        self.look_faces_up_again();
                    }
                }
            }
            Msg::Opened { source, result } => match result {
                Ok(scene) => self.switch_to(source, *scene),
                Err(e) => self.state.say(e.to_string()),
            },
            Msg::TreeTraced {
                id,
                recording,
                faces,
            } => self.tree_traced(id, *recording, faces),
            Msg::PreviewTraced { id, pixels } => {
                if self.state.preview_job.is_some_and(|(job, _)| job == id) {
                    self.state.preview_job = None;
                    self.state.preview = Some(*pixels);
                    self.repaint();
                }
            }
            Msg::Compared { id, result } => self.take_difference(id, *result),
            Msg::TreeProgress(rays) => {
                if let Some((_, traced)) = &mut self.state.tree_job {
                    *traced = rays;
                }
            }
            Msg::PreviewProgress(share) => {
                if let Some((_, done)) = &mut self.state.preview_job {
                    *done = share;
                }
            }
            // The event loop handles signals; the app only hears of them in tests.
            Msg::Signal(_) => self.effects.push(Effect::Quit),
            Msg::RenderProgress(fraction) => self.state.render_progress = Some(fraction),
            Msg::Rendered(result) => {
                self.state.render_progress = None;
                self.state.say(match result {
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
        self.trace_preview(false);
    }

    /// Show `tab` in the tabbed panel.
    fn show_tab(&mut self, tab: Tab) {
        if tab == Tab::Compare && self.tab != Tab::Compare {
            self.before_compare = self.tab;
        }
        self.tab = tab;
        // The comparison takes the full width; a zoomed panel may change size.
        self.trace_preview(false);
    }

    /// The tabs there are to show now: the lesson's only in a lesson, the comparison's
    /// only with a pinned tree, the details only when they have no panel of their own.
    fn tabs(&self) -> Vec<Tab> {
        let details_apart = self.details_apart();
        [
            Tab::Details,
            Tab::Steps,
            Tab::Lesson,
            Tab::Compare,
            Tab::Edit,
        ]
        .into_iter()
        .filter(|tab| match tab {
            Tab::Steps => true,
            Tab::Lesson => self.state.scene.lesson.is_some(),
            Tab::Compare => self.state.pinned.is_some(),
            Tab::Details => !details_apart,
            Tab::Edit => self.editing && self.state.editor.is_some(),
        })
        .collect()
    }

    /// Details are of the selected ray: another ray's start at their top.
    fn scroll_details_up(&mut self) {
        self.panels.details.scroll = Scroll::default();
    }

    fn start_render(&mut self) {
        if let Some(effect) = self.state.render_request() {
            self.effects.push(effect);
        }
    }

    /// Leave this lesson for the one `step` away (-1: previous, 1: next).
    fn change_lesson(&mut self, step: i64) {
        let Some(source) = self.state.source.neighbour(step) else {
            self.state.say(match self.state.source {
                SceneSource::Lesson(_) => "no more lessons that way".to_string(),
                SceneSource::File(_) => {
                    "[ and ] move between lessons: open one with `raytree lesson N`".to_string()
                }
            });
            return;
        };
        self.state
            .say(format!("opening {}…", source.path().display()));
        self.effects.push(Effect::Open(source));
    }

    /// Switch to a scene that was opened: a fresh start on it, keeping the session's
    /// running render and focus.
    fn switch_to(&mut self, source: SceneSource, scene: Scene) {
        let mut fresh = App::new(source.clone(), scene, None, self.state.color_mode);
        fresh.state.render_progress = self.state.render_progress;
        fresh.focus = self.focus;
        fresh
            .effects
            .splice(0..0, std::mem::take(&mut self.effects));
        fresh.effects.push(Effect::Watch(source));
        fresh.resize(self.screen.width, self.screen.height);
        *self = fresh;
    }

    fn toggle_pin(&mut self) {
        self.auto_pinned = false;
        if self.state.toggle_pin() {
            self.show_tab(Tab::Compare);
        } else if self.tab == Tab::Compare {
            let back = self.before_compare;
            self.show_tab(if self.tabs().contains(&back) {
                back
            } else {
                Tab::Steps
            });
        }
    }

    /// Jump to the lesson's next probe pixel, with its tree open: its note talks of rays
    /// anywhere in it.
    fn next_probe(&mut self, forward: bool) {
        if let Some((index, (x, y))) = self.state.next_probe(forward) {
            // The user moves on, as with any pick: the last message was about the pixel
            // left, and the probe's note takes its room.
            self.state.message = None;
            self.pick(x, y);
            self.state.probe = Some(index);
            self.open_everything = true;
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
            tab: self.tab,
            tabs: self.tabs(),
            arrangement: self.arrangement(),
            diagram: self.diagram,
            overlay: self.overlay,
        };
        frame.render_widget(screen, frame.area());
    }
}

/// What a panel is given: the state, and the selection the tree panel holds.
fn context<'a>(state: &'a State, panels: &Panels, focused: bool) -> Context<'a> {
    Context {
        state,
        selected: panels.selected(state),
        selected_row: panels.selected_row(state),
        focused,
        number: None,
    }
}
