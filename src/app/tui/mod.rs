//! The inspector: a terminal UI to pick a pixel and step through its ray tree.
//!
//! The [`App`] owns the shared state and the panels (each a [`Component`] with its own
//! view state, keys and drawing) and turns messages into state and effects; the
//! background threads render and watch the scene file; the event loop here carries
//! messages between them and draws a frame after each batch.

mod app;
mod background;
mod command_line;
mod component;
pub(crate) mod fit;
mod focus;
mod jobs;
mod kept;
mod layout;
mod message;
mod panels;
mod picture;
mod prose;
mod quiz;
mod screen;
mod state;
mod terminal;
mod theme;
mod tree_list;
mod watch;

pub use app::App;
pub use component::{Action, Component, Context, Handled, Hint};
pub use focus::{Focus, Tab};
pub use jobs::{DifferenceJob, PREVIEW_BUDGET, PreviewJob, Progress, TREE_BUDGET, TreeJob};
pub use layout::{Areas, MIN_HEIGHT, MIN_WIDTH, inner};
pub use message::{Effect, Msg};
pub use panels::diagram::{DiagramLayout, DiagramPanel};
pub use picture::{Picture, Shows};
pub use state::State;
pub use tree_list::{Row, TreeView};
pub use watch::FileWatch;

use crate::app::preview::ColorMode;
use crate::app::reference::ReferenceImage;
use crate::app::source::SceneSource;
use crate::scene::Override;
use crate::scene::Scene;
use background::Background;
use ratatui::crossterm::event;
use signal_hook::consts::{SIGHUP, SIGINT, SIGQUIT, SIGTERM};
use signal_hook::iterator::Signals;
use std::io::IsTerminal;
use std::sync::mpsc::{Receiver, Sender, channel};
use std::time::Duration;

/// Why the inspector could not run.
#[derive(Debug, thiserror::Error)]
pub enum InspectError {
    /// Standard input or output is a pipe or a file.
    #[error(
        "the inspector needs a terminal, and standard input or output is not one.\n\
         For piped output use `raytree tree SCENE --pixel X,Y` (one pixel's ray tree) \
         or `raytree preview SCENE` (the picture)"
    )]
    NotATerminal,
    /// The terminal could not be used.
    #[error("terminal: {0}")]
    Terminal(#[from] std::io::Error),
}

/// A test-only switch: set, the inspector panics after its first frame, so that a test
/// can check that the terminal is restored (tests/terminal.rs).
const TEST_PANIC: &str = "RAYTREE_TEST_PANIC";

/// The signals that end the inspector as `q` does: the terminal is given back first.
const ENDING: [i32; 4] = [SIGTERM, SIGHUP, SIGINT, SIGQUIT];

/// How long the event loop has to end after a signal before the signal's thread gives
/// the terminal back itself and exits.
const SIGNAL_GRACE: Duration = Duration::from_secs(3);

/// How the inspector starts, besides its scene.
#[derive(Debug, Default)]
pub struct Start {
    /// The pixel picked first (default: the image's centre).
    pub pixel: Option<(u32, u32)>,
    /// How colours reach the terminal.
    pub color_mode: ColorMode,
    /// Another renderer's image to compare raytree's with.
    pub reference: Option<ReferenceImage>,
    /// `--set` settings, made as the first edits (not saved until `:write`).
    pub settings: Vec<Override>,
}

/// Run the inspector on `scene` until the user quits, or a signal (SIGTERM, SIGHUP,
/// SIGINT, SIGQUIT) ends it: then the signal's number. The terminal is restored on
/// every way out, including a panic.
pub fn run(source: SceneSource, scene: Scene, start: Start) -> Result<Option<i32>, InspectError> {
    if !std::io::stdin().is_terminal() || !std::io::stdout().is_terminal() {
        return Err(InspectError::NotATerminal);
    }
    let (tx, rx) = channel();
    catch_signals(tx.clone())?;
    let mut terminal = terminal::enter()?;
    let mut background = Background::start(tx.clone(), &source);
    read_input(tx);
    let mut app = App::new(source, scene, start.pixel, start.color_mode);
    app.apply_settings(&start.settings);
    if app.state().built_in && start.settings.is_empty() {
        let path = app.state().path.display().to_string();
        app.say(format!(
            "this lesson is built in: :write makes an editable copy at {path} (raytree lessons --export DIR writes them all)"
        ));
    }
    if let Some(reference) = start.reference {
        app.compare_with(reference);
    }
    let result = terminal
        .size()
        .map_err(InspectError::from)
        .and_then(|size| {
            app.resize(size.width, size.height);
            event_loop(&mut terminal, &mut app, &mut background, &rx)
        });
    terminal::leave();
    background.stop();
    // A signal ends the inspector without asking: edits it had not saved are said, so
    // that they are not lost unnoticed (`q` asks first).
    if let Ok(Some(_)) = result
        && let Some(editor) = app.state().editor.as_ref().filter(|e| e.unsaved())
    {
        let (edits, them) = match editor.edits().len() {
            1 => ("1 edit".to_string(), "it"),
            n => (format!("{n} edits"), "them"),
        };
        eprintln!(
            "warning: {edits} to {} not written (:write saves {them})",
            app.state().path_shown()
        );
    }
    result
}

/// The ending signals become messages; should the loop not end within the grace time,
/// the signal's thread restores the terminal and exits with 128 + the signal.
fn catch_signals(tx: Sender<Msg>) -> Result<(), InspectError> {
    let mut signals = Signals::new(ENDING)?;
    std::thread::spawn(move || {
        if let Some(signal) = signals.forever().next() {
            let _ = tx.send(Msg::Signal(signal));
            std::thread::sleep(SIGNAL_GRACE);
            terminal::leave();
            std::process::exit(128 + signal);
        }
    });
    Ok(())
}

/// Terminal input on a thread of its own, so that the event loop waits on one channel
/// for input and background results alike, and never polls.
fn read_input(tx: Sender<Msg>) {
    std::thread::spawn(move || {
        while let Ok(event) = event::read() {
            if tx.send(Msg::Input(event)).is_err() {
                return;
            }
        }
    });
}

/// Draw, wait for messages, hand them to the app and its effects to the background,
/// until the app quits (None) or a signal ends it (its number).
fn event_loop(
    terminal: &mut terminal::Terminal,
    app: &mut App,
    background: &mut Background,
    rx: &Receiver<Msg>,
) -> Result<Option<i32>, InspectError> {
    let test_panic = std::env::var_os(TEST_PANIC).is_some();
    loop {
        for effect in app.take_effects() {
            match effect {
                Effect::Quit => return Ok(None),
                other => background.perform(other),
            }
        }
        terminal.draw(|frame| app.draw(frame))?;
        if test_panic {
            panic!("{TEST_PANIC} is set: the inspector panics on purpose after its first frame");
        }
        // Wait for something to happen, then take whatever else is waiting before the
        // next frame: a burst of keys or resizes is drawn once.
        let Ok(first) = rx.recv() else {
            return Ok(None);
        };
        for msg in std::iter::once(first).chain(rx.try_iter()) {
            if let Msg::Signal(signal) = msg {
                return Ok(Some(signal));
            }
            app.handle(msg);
        }
    }
}
